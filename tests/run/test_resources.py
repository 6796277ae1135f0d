"""``torchgrow.run.resources``: the memory one evaluation needs, every simulated copy counted (issue 26, 23)."""

from __future__ import annotations

from dataclasses import replace

import pytest

from torchgrow.bodies import make_body
from torchgrow.run.resources import FLOAT_BYTES, stage_bytes


def test_a_body_of_several_episodes_multiplies_the_estimate_by_its_copies(tiny_settings):
    pytest.importorskip("mujoco")
    stage = tiny_settings().stages[0]
    flat = make_body("mujoco_quadruped", steps=20)
    rough = make_body("mujoco_quadruped", steps=20, terrain={"bumps": 0.01, "episodes": 3, "holdout": 2})
    assert rough.episodes == 2 and flat.episodes == 1  # the undrawn body stands on its 2 held-out terrains
    one = stage_bytes(replace(stage, body=flat), 10)
    assert one == FLOAT_BYTES * (stage.es.mu + stage.es.lam) * (2 * 100 + 10 * flat.n_sensors + 21 * 10)
    assert stage_bytes(replace(stage, body=rough), 10) == 3 * one  # a generation: 3 drawn terrains a candidate
