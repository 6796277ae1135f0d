"""The comparison's result, tables and curve sampling."""

from __future__ import annotations

import csv
import io

import numpy as np
import pytest

from torchgrow.baselines import BudgetSpent, Recorder
from torchgrow.baselines.figure import best_on_grid
from torchgrow.baselines.report import RUN_COLUMNS, runs_csv, span, summary_rows


def _result(method: str, seed: int, bests: list[float], *, top: float = 100.0):
    rec = Recorder(budget=10 * len(bests), max_fitness=top)
    for b in bests:
        rec.record(10, b)
    return rec.result(method=method, task="t", seed=seed, neurons=3, connections=None, wall_s=1.0)


def test_recorder_keeps_the_best_so_far_and_the_evaluations_to_95_percent():
    r = _result("m", 0, [10, 96, 50, 100])
    assert r.curve == [(10, 10.0), (20, 96.0), (30, 96.0), (40, 100.0)]
    assert r.evals_to_reached == 20 and r.best_fitness == 100.0 and r.generations == 4
    assert _result("m", 0, [10, 94.9]).evals_to_reached is None


def test_recorder_refuses_a_batch_past_the_budget_and_bad_budgets():
    rec = Recorder(budget=25, max_fitness=1.0)
    assert rec.room_for(25) and not rec.room_for(26)
    rec.record(20, 0.5)
    with pytest.raises(BudgetSpent):
        rec.record(10, 0.5)
    for bad in (0, -3, 2.5, True):
        with pytest.raises(ValueError, match="budget"):
            Recorder(budget=bad, max_fitness=1.0)


def test_summary_counts_unreached_seeds_above_every_number():
    runs = [_result("a", s, b) for s, b in enumerate([[96], [10, 10, 96], [10, 10]])]
    (row,) = summary_rows(runs, {"a": "desc"})
    assert row[3] == "2/3" and row[4] == "30 (10-n.r.)"
    assert span([float("inf")] * 3) == "n.r." and span([1.0, 2.0, 3.0]) == "2 (1-3)"
    rows = list(csv.reader(io.StringIO(runs_csv(runs))))
    assert tuple(rows[0]) == RUN_COLUMNS and len(rows) == 4 and rows[3][RUN_COLUMNS.index("evals_to_95")] == ""


def test_curve_on_a_grid_is_a_step_function_nan_before_the_first_batch():
    got = best_on_grid([(10, 1.0), (30, 5.0)], np.array([0, 10, 29, 30, 99]))
    assert np.isnan(got[0]) and list(got[1:]) == [1.0, 1.0, 5.0, 5.0]
