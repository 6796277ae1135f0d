"""Full reproductions of the thesis' experiments (slow: run with ``pytest -m slow``).

Each experiment config grows over seeds 0..4; the median final-stage best
fitness must reach 95% of the body's maximum and at least the thesis' own
figure where it gives one (scaled to our maximum where the thesis' maximum
differed).  ``scripts/reproduce.py`` + ``scripts/results.py`` produce the same
runs and the results page.
"""

from __future__ import annotations

import statistics
from pathlib import Path

import pytest
from hydra import compose, initialize_config_dir

import torchgrow.config  # noqa: F401 -- registers the config schemas
from torchgrow.config import validate
from torchgrow.growth import at_maximum, grow_network

CONF = Path(__file__).resolve().parents[1] / "conf"
EXPERIMENTS = sorted(p.stem for p in (CONF / "experiment").glob("*.yaml"))
THESIS_FIGURE = {  # absolute, or share of max
    "biped_walk": 440.0,
    "placement_rear_then_front": 450.0 / 480.0,
    "integration": 1997.0,
}
EVERY_STAGE = {"vision", "vision_sadm_drift"}  # 8.2: every pattern of every stage mastered (median)
STALLS = {"vision_sadm": 1}  # 8.2: SADM masters stage 1 but stalls in stage 2 (index 1), the thesis' finding


def _grow(name: str, seed: int):
    with initialize_config_dir(config_dir=str(CONF), version_base=None):
        cfg = compose(config_name="config", overrides=[f"+experiment={name}", f"seed={seed}", "quiet=true"])
    return grow_network(validate(cfg))


def _median_stage(results, k: int) -> float:
    return statistics.median(r.stages[k].best_fitness for r in results)


@pytest.mark.slow
@pytest.mark.parametrize("name", EXPERIMENTS)
def test_experiment_reaches_95_percent_of_its_maximum(name):
    results = [_grow(name, seed) for seed in range(5)]
    if name in STALLS:
        stall = STALLS[name]
        assert _median_stage(results, 0) == results[0].stages[0].max_fitness, f"{name}: stage 1 not mastered"
        assert _median_stage(results, stall) < results[0].stages[stall].max_fitness, f"{name}: no stall"
        return
    for k in range(len(results[0].stages)) if name in EVERY_STAGE else ():
        top = results[0].stages[k].max_fitness
        assert _median_stage(results, k) == top, f"{name}: stage {k + 1} median below its maximum {top}"
    best = statistics.median(r.best_fitness for r in results)
    top = results[0].max_fitness
    assert best >= 0.95 * top, f"{name}: median {best} of max {top}"
    figure = THESIS_FIGURE.get(name)
    if figure is not None:
        assert best >= (figure if figure > 1 else figure * top), f"{name}: median {best} below the thesis' {figure}"


@pytest.mark.slow
def test_quadruped_trot_reaches_its_maximum():
    """6.3: the trot is grown to its exact maximum (seed 0: 10 modules, 510 generations; the thesis needed 104)."""
    result = _grow("quadruped_trot", 0)
    assert at_maximum(result.best_fitness, result.max_fitness), (result.best_fitness, result.max_fitness)
