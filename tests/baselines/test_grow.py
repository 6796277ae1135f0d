"""grow: torchgrow through the comparison's hooks records exactly what grow_network does, within the budget."""

from __future__ import annotations

from tests.baselines.conftest import counted
from torchgrow.baselines import run_grow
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
