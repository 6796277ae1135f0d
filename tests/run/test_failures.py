"""Failures never lose work: a non-finite fitness stops the run with a clear error, the
checkpoints stay, and the message says how to resume (issue: reliability)."""

from __future__ import annotations

import pytest
import torch
from omegaconf import OmegaConf

from tests.conftest import tiny_config
from torchgrow import bodies
from torchgrow.bodies import Biped, Rollout
from torchgrow.engine import FitnessError
from torchgrow.growth import grow_network
from torchgrow.run.runner import RunError, grow


class NanBiped(Biped):
    """A biped whose sensors break in the third generation: fitness NaN for candidate 5."""

    name = "nanbiped"
    calls = 0

    def rollout(self, fire: torch.Tensor) -> Rollout:
        roll = super().rollout(fire)
        type(self).calls += 1
        if type(self).calls >= 3:
            roll.fitness[5] = float("nan")
        return roll


@pytest.fixture
def nan_body(monkeypatch):
    NanBiped.calls = 0
    monkeypatch.setitem(bodies.BODIES, "nanbiped", NanBiped)
    return tiny_config(**{"body.name": "nanbiped", "growth.generations": 5, "checkpoint": {"every": 1, "keep": 3}})


def test_non_finite_fitness_names_candidate_module_and_generation(nan_body):
    from torchgrow.config.validation import validate

    with pytest.raises(FitnessError, match=r"candidate 5 \(module 1, generation 2\)"):
        grow_network(validate(OmegaConf.create(nan_body)))


def test_a_failed_run_keeps_its_checkpoints_and_says_how_to_resume(nan_body, tmp_path):
    with pytest.raises(RunError, match=f"resume={tmp_path}") as info:
        grow(nan_body, tmp_path)
    assert "non-finite fitness" in str(info.value)
    assert sorted(p.name for p in (tmp_path / "checkpoints").glob("ckpt-*.pt"))  # kept
    assert not (tmp_path / "summary.json").exists()
