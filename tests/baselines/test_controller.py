"""Every method's final score on rough ground is its final controller's on the held-out terrains, re-scored here."""

from __future__ import annotations

import statistics

import pytest
import torch

from tests.baselines.conftest import ROUGH_BUDGETS
from torchgrow.engine import simulate_network
from torchgrow.growth import grow_network

pytest.importorskip("mujoco")

from torchgrow.bodies.mujoco.terrain import HOLDOUT_BASE  # noqa: E402

pytestmark = pytest.mark.integration  # MuJoCo physics


@pytest.mark.parametrize("method", list(ROUGH_BUDGETS))
def test_the_final_score_is_the_controllers_on_the_held_out_terrains(method, small_rough, rough_runs):
    body = small_rough.body
    assert body.terrains == (HOLDOUT_BASE, HOLDOUT_BASE + 1)  # the un-varied body stands on the held-out terrains
    r = rough_runs[method]
    again = r.controller.score(body)
    assert len(again) == 2 and r.extra["held_out"] == [round(d, 4) for d in again]
    assert r.held_out == statistics.fmean(again) == r.final_fitness
    drawn = r.controller.score(body.vary(torch.Generator().manual_seed(9)))
    assert drawn != again  # other ground: the held-out score is not a training terrain's


def test_growths_held_out_score_is_its_grown_networks_scored_directly(small_rough, rough_runs):
    """The whole curriculum (flat stage, then rough) as grow_network runs it; its network on the held-out terrains."""
    r = rough_runs["grow"]
    assert r.budget == small_rough.plan_budget
    state = grow_network(small_rough.with_seed(0))
    assert [st.name for st in state.stages] == ["flat", "rough"] and state.network.n_sensors == 10
    sim = simulate_network(state.network, small_rough.body)
    assert r.extra["held_out"] == [round(float(d), 4) for d in sim.extras["episode_fitness"][0]]
    assert (r.neurons, r.connections) == (state.network.n_neurons, state.network.n_connections())
    assert r.neurons == 4 + 2  # the flat module and the rough one
    assert not r.extra["cut_by_budget"] and r.extra["stage"] == "rough"
