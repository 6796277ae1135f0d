"""cpg: the pulse actuator chases the sinusoid's target exactly as the body moves it; the search is seeded."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
import torch

from torchgrow.baselines import METHODS, BaselineResult, Task, load_task
from torchgrow.baselines.cpg import FREQUENCY, Layout, cpg_fire, decode, follow, layout, run_cpg, unsupported
from torchgrow.bodies import make_body
from torchgrow.bodies.base import Body, Rollout

T, F = True, False


class FlatLegs(Body):
    """Two legs whose every command scores 0: CMA-ES sees a flat landscape and stops at once."""

    name, legs, n_actuators, steps = "flat_legs", ("L", "R"), 2, 5

    def rollout(self, fire: torch.Tensor) -> Rollout:
        return Rollout(torch.zeros(fire.shape[1]), fire.float())

    @property
    def max_fitness(self) -> float | None:
        return None

    def full_range(self) -> int | None:
        return 10


def test_the_counter_fires_below_the_target_and_clips_at_both_ends():
    target = torch.tensor(
        [[2.5, 5.0], [2.5, 5.0], [2.5, 5.0], [2.5, 5.0], [2.5, -1.0], [2.5, -1.0], [2.5, -1.0], [2.5, -1.0]],
        dtype=torch.float64,
    ).unsqueeze(1)  # (T 8, P 1, L 2), actuator of 3 positions
    fire, counter = follow(target, 3)
    assert fire[:, 0, 0].tolist() == [T, T, T, F, T, F, T, F]  # up to the target, then dithers about it
    assert counter[:, 0, 0].tolist() == [1, 2, 3, 2, 3, 2, 3, 2]
    assert fire[:, 0, 1].tolist() == [T, T, T, T, F, F, F, F]  # target above N, then below 0
    assert counter[:, 0, 1].tolist() == [1, 2, 3, 3, 2, 1, 0, 0]  # clipped at N, then at 0


def test_the_counter_is_the_step_counting_legs_own_hip_position():
    body = make_body("biped", steps=60)
    target = torch.rand(60, 5, 2, generator=torch.Generator().manual_seed(0), dtype=torch.float64) * 200 - 10
    fire, counter = follow(target, body.full_range())
    assert torch.equal(body.rollout(fire).positions, counter.float())


def test_cpg_commands_for_a_known_parameter_vector():
    """Quarter turns a step (25 Hz at 0.01 s) make sin and cos easy: phi = pi/6 gives 7.5, 9.33, 2.5, 0.67, ..."""
    lay = Layout(legs=2, positions=10, lifts=True, lift_pulse=1, seconds_per_step=0.01, steps=6)
    params = torch.tensor(
        [
            # amplitude, frequency (Hz), phase, lift offset: per leg
            [1.0, 0.0, 25.0, 25.0, math.pi / 6, 0.0, 0.0, 5 * math.pi / 4],
            [0.0, 1.0, 25.0, 25.0, 0.0, math.pi / 6, math.pi / 4, 0.0],
        ],
        dtype=torch.float64,
    )
    fire = cpg_fire(params, lay)
    assert fire.shape == (6, 2, 4) and fire.dtype == torch.bool
    # candidate 0: leg 0 chases 7.5, 9.33, 2.5, 0.67, 7.5, 9.33 from 0 (counter 1 2 3 2 3 4); leg 1 holds 5
    assert fire[:, 0, 0].tolist() == [T, T, T, F, T, T]
    assert fire[:, 0, 1].tolist() == [T, T, T, T, T, F]
    # lifts: cos(k pi/2 + pi/6) < 0 (the target swinging forward), cos(k pi/2 + 5 pi/4) < 0
    assert fire[:, 0, 2].tolist() == [F, T, T, F, F, T]
    assert fire[:, 0, 3].tolist() == [T, F, F, T, T, F]
    # candidate 1: the legs swapped, leg 0's lift offset pi/4
    assert fire[:, 1, 0].tolist() == [T, T, T, T, T, F] and fire[:, 1, 1].tolist() == [T, T, T, F, T, T]
    assert fire[:, 1, 2].tolist() == [F, T, T, F, F, T] and fire[:, 1, 3].tolist() == [F, T, T, F, F, T]
    silent_lifts = cpg_fire(params, replace(lay, lift_pulse=0))  # a silent lift output lifts the leg
    assert torch.equal(silent_lifts[..., :2], fire[..., :2]) and torch.equal(silent_lifts[..., 2:], ~fire[..., 2:])
    hips_only = cpg_fire(params[:, :6], replace(lay, lifts=False))
    assert torch.equal(hips_only, fire[..., :2])


def test_decode_maps_cma_coordinates_into_the_parameter_ranges():
    lay = Layout(legs=1, positions=50, lifts=True, lift_pulse=1, seconds_per_step=0.01, steps=1)
    got = decode(np.array([[1.2, 0.0, 0.25, -0.25], [0.5, 1.0, 1.5, 2.0]]), lay)
    expected = [[1.0, FREQUENCY[0], math.pi / 2, 3 * math.pi / 2], [0.5, FREQUENCY[1], math.pi, 0.0]]
    assert torch.allclose(got, torch.tensor(expected, dtype=torch.float64))


def test_the_cpg_refuses_a_body_without_legs_naming_itself():
    body = make_body("vision", grid=3)
    assert "no legs" in unsupported(body)
    with pytest.raises(ValueError, match="method 'cpg'"):
        layout(body)
    assert unsupported(FlatLegs()) is None


def test_a_tiny_mujoco_run_is_finite_within_budget_and_seeded():
    pytest.importorskip("mujoco")
    pytest.importorskip("cma")
    task = load_task("mujoco_trot", overrides=["body.steps=50", "body.threads=1"])
    np.random.seed(5)
    before = np.random.get_state()[1].copy()
    r = run_cpg(task, seed=0, budget=300)
    assert (np.random.get_state()[1] == before).all()  # cma's use of numpy's global generator is isolated
    assert isinstance(r, BaselineResult) and r.method == "cpg" and r.max_fitness is None
    assert math.isfinite(r.best_fitness) and r.evals_to_reached is None and r.share_of_max is None
    evals = [e for e, _ in r.curve]
    assert evals == sorted(set(evals)) and evals[-1] == r.evaluations <= 300 and 300 - 11 < r.evaluations
    assert r.generations == len(r.curve) and r.extra["genes"] == 12 and r.extra["popsizes"][0] == 11
    assert r.curve[-1][1] == r.best_fitness and len(r.extra["best"]["frequency_hz"]) == 4
    again = run_cpg(task, seed=0, budget=300)
    assert (again.curve, again.best_fitness, again.extra) == (r.curve, r.best_fitness, r.extra)
    assert METHODS["cpg"].first_batch(task) == 11 and METHODS["cpg"].unsupported(task) is None


def test_a_converged_search_restarts_with_twice_the_population(small_biped):
    pytest.importorskip("cma")
    task = Task(
        "flat", replace(small_biped.settings, stages=(replace(small_biped.settings.stages[0], body=FlatLegs()),))
    )
    r = run_cpg(task, seed=1, budget=400)
    pops = r.extra["popsizes"]
    assert pops[0] == 9 and r.extra["restarts"] == len(pops) - 1 >= 2  # 6 genes: 4 + 3 ln 6
    assert pops[:-1] == [9 * 2**k for k in range(len(pops) - 1)] and pops[-1] <= 9 * 2 ** (len(pops) - 1)
    assert r.evaluations <= 400 and r.best_fitness == 0.0
