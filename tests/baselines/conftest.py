"""Shared helpers of the baseline tests: small tasks whose body counts what it simulates."""

from __future__ import annotations

from dataclasses import replace

import pytest
import torch

from torchgrow.baselines import METHODS, BaselineResult, Task, load_task
from torchgrow.bodies.base import Body, Rollout


class CountingBody(Body):
    """A body that scores like ``inner`` and counts the candidates it was asked to score."""

    def __init__(self, inner: Body) -> None:
        self.inner = inner
        self.name, self.steps = inner.name, inner.steps
        self.n_actuators, self.n_sensors = inner.n_actuators, inner.n_sensors
        self.calls = 0
        self.evaluated = 0

    def sensor_inputs(self, batch: int, *, device: torch.device, dtype: torch.dtype) -> torch.Tensor | None:
        return self.inner.sensor_inputs(batch, device=device, dtype=dtype)

    def rollout(self, fire: torch.Tensor) -> Rollout:
        self.calls += 1
        self.evaluated += int(fire.shape[1])
        return self.inner.rollout(fire)

    @property
    def max_fitness(self) -> float:
        return self.inner.max_fitness


def counted(task: Task) -> tuple[Task, CountingBody]:
    """``task`` on a counting copy of its body (in the settings and in every stage)."""
    body = CountingBody(task.settings.body)
    stages = tuple(replace(st, body=body) for st in task.settings.stages)
    return Task(task.name, replace(task.settings, stages=stages)), body


@pytest.fixture(scope="session")
def small_biped() -> Task:
    """The biped walk task with a small ES (mu 10, lambda 40) and 3 generations per module."""
    return load_task("biped_walk", overrides=["es.mu=10", "es.lam=40", "growth.generations=3"])


ROUGH = [
    "es.mu=4",
    "es.lam=8",
    "body.steps=40",
    "body.threads=1",
    "stages.0.growth.generations=2",
    "stages.0.growth.max_modules=1",
    "stages.0.growth.module_sizes=[4]",
    "stages.0.growth.restarts=0",
    "stages.1.growth.generations=2",
    "stages.1.growth.max_modules=1",
    "stages.1.growth.module_sizes=[2]",
    "stages.1.body.terrain.episodes=2",
    "stages.1.body.terrain.holdout=2",
]
"""``mujoco_trot_rough`` cut down: mu 4, lambda 8, 40 steps; one flat module of 4 and one rough module of 2, two
generations each; 2 drawn terrains a candidate, 2 held out."""


@pytest.fixture(scope="session")
def small_rough() -> Task:
    """The reduced rough task (``ROUGH``): its plan costs 28 flat episodes and 72 rough ones, 100 in all."""
    pytest.importorskip("mujoco")
    return load_task("mujoco_trot_rough", overrides=ROUGH)


@pytest.fixture
def drawn(monkeypatch) -> list[tuple[int, ...]]:
    """The terrains of every body a physics body's ``vary`` draws while the test runs, in order."""
    from torchgrow.bodies.mujoco import PhysicsLegged

    seen: list[tuple[int, ...]] = []
    vary = PhysicsLegged.vary

    def spy(self, generator):
        body = vary(self, generator)
        if body is not self:
            seen.append(body.terrains)
        return body

    monkeypatch.setattr(PhysicsLegged, "vary", spy)
    return seen


ROUGH_BUDGETS = {"grow": 100, "fixed_es": 100, "fixed_es_2n": 100, "cmaes": 400, "neat": 600, "cpg": 100}
"""Each method's budget (episodes) on the reduced rough task: the plan's for growth, two generations or more else."""


@pytest.fixture(scope="session")
def rough_runs(small_rough) -> dict[str, BaselineResult]:
    """Seed 0 of every method on the reduced rough task, each within its ``ROUGH_BUDGETS``."""
    pytest.importorskip("cma")
    pytest.importorskip("neat")
    return {m: METHODS[m](small_rough, seed=0, budget=b) for m, b in ROUGH_BUDGETS.items()}
