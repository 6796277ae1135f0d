"""The budget: evaluations, or on rough ground episodes (candidates times the terrains each is scored on)."""

from __future__ import annotations

import pytest

from tests.baselines.conftest import ROUGH_BUDGETS
from torchgrow.baselines import BudgetSpent, Recorder


def test_a_recorder_counting_episodes_charges_each_candidate_its_terrains():
    rec = Recorder(budget=20, max_fitness=None, episodes=4)
    assert rec.unit == "episodes" and rec.room_for(5) and not rec.room_for(6) and rec.candidates_left == 5
    rec.spend(2)  # another stage's ground: budget and a generation, no point on the curve
    rec.record(3, 0.5)
    assert (rec.evaluations, rec.candidates, rec.generations, rec.curve) == (20, 5, 2, [(20, 0.5)])
    with pytest.raises(BudgetSpent, match="a batch of 4 episodes exceeds the 0 left of 20"):
        rec.record(1, 1.0)
    r = rec.result(method="m", task="t", seed=0, neurons=1, connections=None, wall_s=0.0, held_out=[0.25, 0.5])
    assert r.extra == {"candidates": 5, "held_out": [0.25, 0.5]} and r.held_out == 0.375 == r.final_fitness
    plain = Recorder(budget=20, max_fitness=None)  # the budget counts candidates, as on every other task
    plain.record(3, 0.5)
    assert plain.unit == "evaluations" and plain.evaluations == plain.candidates == 3
    r = plain.result(method="m", task="t", seed=0, neurons=1, connections=None, wall_s=0.0)
    assert r.extra == {} and r.held_out is None and r.final_fitness == 0.5


@pytest.mark.integration  # MuJoCo physics
@pytest.mark.parametrize("method", [m for m in ROUGH_BUDGETS if m != "grow"])
def test_every_peer_on_rough_ground_spends_episodes_within_its_budget(method, small_rough, rough_runs):
    """A peer's candidate costs its 2 drawn terrains; the run stops when its next generation would not fit."""
    r, budget = rough_runs[method], ROUGH_BUDGETS[method]
    candidates = r.extra["candidates"]
    assert r.evaluations == 2 * candidates <= budget == r.budget and r.curve[-1][0] == r.evaluations
    es = small_rough.settings.es
    generation = {"fixed_es": es.mu + es.lam, "fixed_es_2n": es.mu + es.lam, "cmaes": 100, "neat": 150}
    if method in generation:  # the ES' elite is scored again on each draw beside its lambda children
        assert candidates == generation[method] * r.generations
        assert budget - r.evaluations < 2 * generation[method]
