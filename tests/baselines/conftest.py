"""Shared helpers of the baseline tests: small tasks whose body counts what it simulates."""

from __future__ import annotations

from dataclasses import replace

import pytest
import torch

from torchgrow.baselines import Task, load_task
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
