"""grow: torchgrow through the comparison's hooks records exactly what grow_network does, within the budget."""

from __future__ import annotations

import pytest

from tests.baselines.conftest import counted
from torchgrow.baselines import run_grow
from torchgrow.baselines.tables import summary_rows
from torchgrow.cli.compare import _line
from torchgrow.growth import grow_network


def test_grow_records_every_evaluation_of_an_uncut_run(small_biped):
    task, body = counted(small_biped)
    r = run_grow(task, seed=0, budget=small_biped.plan_budget)
    plain = grow_network(small_biped.with_seed(0))
    assert body.evaluated == r.evaluations == plain.evaluations
    assert r.best_fitness == plain.best_fitness and r.neurons == plain.network.n_neurons
    assert r.connections == plain.network.n_connections() and not r.extra["cut_by_budget"]
    assert r.best_fitness > r.curve[0][1]  # growth improves on its first generation


def test_grow_stops_before_a_batch_would_exceed_the_budget(small_biped):
    task, body = counted(small_biped)
    r = run_grow(task, seed=0, budget=260)  # 50 + 3 x 40 = 170 for module 1; module 2 needs 50 more, then 40s
    assert r.extra["cut_by_budget"] and body.evaluated == r.evaluations <= 260
    assert 260 - 40 < r.evaluations
    assert r.neurons >= 2


@pytest.mark.integration  # MuJoCo physics
def test_growth_on_rough_ground_spends_flat_episodes_then_rough_ones(small_rough, rough_runs):
    """Flat stage: 12 + 2 x 8 candidates of 1 episode; rough: (12 + 2 x 12) of 2, the elite rescored: the plan's 100."""
    r = rough_runs["grow"]
    state = grow_network(small_rough.with_seed(0))
    episodes = sum(m.evaluations * (1 if m.stage == 0 else 2) for m in state.modules)
    assert r.evaluations == episodes == small_rough.plan_budget == 28 + 2 * 36 and r.extra["candidates"] == 28 + 36
    assert [e for e, _ in r.curve] == [28 + 24, 28 + 48, 28 + 72]  # the curve is the rough stage's only


@pytest.mark.integration  # MuJoCo physics
def test_growth_cut_by_the_budget_keeps_its_cut_module_in_the_network_it_scores(small_rough):
    rough = run_grow(small_rough, seed=0, budget=80)  # the rough module's second generation does not fit
    assert rough.extra["cut_by_budget"] and rough.evaluations == 28 + 48 and rough.extra["stage"] == "rough"
    assert rough.neurons == 6 and len(rough.controller.score(small_rough.body)) == 2
    flat = run_grow(small_rough, seed=0, budget=20)  # cut in the flat stage: no point on rough ground
    assert flat.extra["cut_by_budget"] and flat.evaluations == 20 and flat.extra["stage"] == "flat"
    assert flat.curve == [] and flat.neurons == 4 and flat.held_out is not None  # its flat module on the held-out set
    assert summary_rows([flat], {})[0][5:7] == [f"{flat.held_out:.3f}", "none"]  # no best on drawn terrains
    assert "no generation on the last stage's ground" in _line(flat)
