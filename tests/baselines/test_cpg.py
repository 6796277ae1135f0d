"""cpg: the pulse actuator chases the CPG's target exactly as the body moves it; the family holds the scripted trot."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
import torch

from torchgrow.baselines import METHODS, BaselineResult, Task, load_task
from torchgrow.baselines.cpg import (
    SHARPNESS,
    Layout,
    bounds,
    cpg_fire,
    decode,
    follow,
    layout,
    run_cpg,
    unsupported,
)
from torchgrow.bodies import make_body
from torchgrow.bodies.base import Body, Rollout
from torchgrow.bodies.layout import LegLayout

T, F = True, False


class FlatLegs(Body):
    """Two legs whose every command scores 0: CMA-ES sees a flat landscape and stops at once."""

    name, legs, n_actuators, steps = "flat_legs", LegLayout(("L", "R"), full_range=10), 2, 5

    def rollout(self, fire: torch.Tensor) -> Rollout:
        return Rollout(torch.zeros(fire.shape[1]), fire.float())

    @property
    def max_fitness(self) -> float | None:
        return None


class FastFlatLegs(FlatLegs):
    """The same legs, their counters moving two positions a step (a body naming ``slew``)."""

    def describe(self) -> dict:
        return {**super().describe(), "slew": 2}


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


def test_a_counter_of_slew_two_moves_two_positions_a_step_and_clips():
    target = torch.tensor(
        [[5.0, 10.0], [5.0, 10.0], [5.0, 10.0], [5.0, -1.0], [5.0, -1.0], [5.0, -1.0]], dtype=torch.float64
    ).unsqueeze(1)  # (T 6, P 1, L 2), actuator of 5 positions
    fire, counter = follow(target, 5, slew=2)
    assert fire[:, 0, 0].tolist() == [T, T, T, F, T, F]
    assert counter[:, 0, 0].tolist() == [2, 4, 5, 3, 5, 3]  # clipped at N, then dithers 2 either way
    assert fire[:, 0, 1].tolist() == [T, T, T, F, F, F]
    assert counter[:, 0, 1].tolist() == [2, 4, 5, 3, 1, 0]  # clipped at 0


def test_the_counter_is_the_step_counting_legs_own_hip_position():
    body = make_body("biped", steps=60)
    target = torch.rand(60, 5, 2, generator=torch.Generator().manual_seed(0), dtype=torch.float64) * 200 - 10
    fire, counter = follow(target, body.legs.full_range)
    assert torch.equal(body.rollout(fire).positions, counter.float())


def test_cpg_commands_for_a_known_parameter_vector():
    """Quarter turns a step (a 0.04 s period at 0.01 s): phase pi/4 puts sin at +-0.707 on every step."""
    lay = Layout(legs=2, positions=10, lifts=True, lift_pulse=1, seconds_per_step=0.01, steps=6)
    q = math.pi / 4
    params = torch.tensor(
        [
            # period (s), sharpness; phase, centre, amplitude per leg; lift offset
            [0.04, SHARPNESS[0], q, q, 5.0, 5.0, 5.0, 0.0, 0.0],
            [0.04, SHARPNESS[1], q, 5 * q, 5.0, 2.0, 5.0, 5.0, 2 * q],
        ],
        dtype=torch.float64,
    )
    fire = cpg_fire(params, lay)
    assert fire.shape == (6, 2, 4) and fire.dtype == torch.bool
    # candidate 0, a sine: leg 0 chases 8.54, 8.54, 1.46, 1.46, ... from 0 (counter 1 2 1 2 3 4); leg 1 holds 5
    assert fire[:, 0, 0].tolist() == [T, T, F, T, T, T]
    assert fire[:, 0, 1].tolist() == [T, T, T, T, T, F]
    # candidate 1, a square: leg 0 chases 10, 10, 0, 0, 10, 10; leg 1 half a turn on, 2 - 5 clipped to 0, then 7
    assert fire[:, 1, 0].tolist() == [T, T, F, F, T, T]
    assert fire[:, 1, 1].tolist() == [F, F, T, T, F, F]
    # lifts: candidate 0 lifted while cos(theta) < 0 (the target falling), candidate 1 while cos(theta + pi/2) < 0
    assert fire[:, 0, 2].tolist() == [F, T, T, F, F, T] and fire[:, 0, 3].tolist() == [F, T, T, F, F, T]
    assert fire[:, 1, 2].tolist() == [T, T, F, F, T, T] and fire[:, 1, 3].tolist() == [F, F, T, T, F, F]
    silent_lifts = cpg_fire(params, replace(lay, lift_pulse=0))  # a silent lift output lifts the leg
    assert torch.equal(silent_lifts[..., :2], fire[..., :2]) and torch.equal(silent_lifts[..., 2:], ~fire[..., 2:])
    hips_only = cpg_fire(params[:, :8], replace(lay, lifts=False))
    assert torch.equal(hips_only, fire[..., :2])
    fast = cpg_fire(params, replace(lay, slew=2))  # two positions a step: candidate 0's leg 1 reaches 5 sooner
    assert fast[:, 0, 1].tolist() == [T, T, T, F, T, F]


def test_the_family_holds_the_tests_scripted_trot_bit_for_bit():
    """trot(500, half=25): a 0.5 s square wave, pairs {FL, RR} and {FR, RL} half a turn apart, band [0, 25]."""
    pytest.importorskip("mujoco")
    from tests.bodies.test_mujoco import trot  # the scripted gait the body's own tests walk

    lay = layout(make_body("mujoco_quadruped", steps=500, threads=1))
    assert (lay.legs, lay.positions, lay.slew, lay.seconds_per_step, lay.lifts) == (4, 50, 1, 0.01, False)
    assert lay.period == (0.25, 2.0)
    a, b = 0.01, 0.51  # phases in turns: half a step after the zero crossing, so sin is never 0 on a step
    # period z 1/3: 0.25 s x 8^(1/3) = 0.5 s; sharpness z 1: beta 30; centres 12.5, amplitudes 25
    z = np.array([[1 / 3, 1.0, a, b, b, a, 0.25, 0.25, 0.25, 0.25, 1.0, 1.0, 1.0, 1.0]])
    params = decode(z, lay)
    assert params[0, 0] == pytest.approx(0.5) and params[0, 1] == SHARPNESS[1]
    fire = cpg_fire(params, lay)
    assert fire.dtype == torch.bool and torch.equal(fire, trot(500, half=25))
    lay2 = layout(make_body("mujoco_quadruped", steps=500, dof=2, threads=1))
    lifted = cpg_fire(decode(np.append(z, [[0.75]], axis=1), lay2), lay2)  # psi 3 pi / 2: lifted while silent
    assert lay2.genes == 15 and torch.equal(lifted, trot(500, half=25, dof=2))
    sine = z.copy()
    sine[0, 1] = 0.0  # the same clock as a sine: the counter turns short of the square's corners
    assert not torch.equal(cpg_fire(decode(sine, lay), lay), fire)


def test_decode_maps_cma_coordinates_into_the_parameter_ranges():
    lay = Layout(legs=2, positions=10, lifts=True, lift_pulse=1, seconds_per_step=0.01, steps=1)
    assert lay.genes == 9 and lay.period == pytest.approx((0.05, 0.4))  # a sweep of 10 positions is 0.1 s
    got = decode(
        np.array(
            [
                [0.0, 0.0, 0.25, -0.25, 1.2, -0.1, 0.5, 1.5, 1.25],
                [1.0, 1.0, 1.5, 0.0, 0.5, 0.3, 0.0, -1.0, -0.5],
                [0.5, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            ]
        ),
        lay,
    )
    pi = math.pi
    expected = [
        [0.05, 0.1, pi / 2, 3 * pi / 2, 10.0, 0.0, 2.5, 5.0, pi / 2],
        [0.4, 30.0, pi, 0.0, 5.0, 3.0, 0.0, 0.0, pi],
        [math.sqrt(0.05 * 0.4), math.sqrt(3.0), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],  # log scale: geometric mean
    ]
    assert torch.allclose(got, torch.tensor(expected, dtype=torch.float64))
    lower, upper = bounds(lay)
    assert lower == [0.0, 0.0, None, None, 0.0, 0.0, 0.0, 0.0, None]
    assert upper == [1.0, 1.0, None, None, 1.0, 1.0, 1.0, 1.0, None]
    assert replace(lay, slew=2).period == pytest.approx((0.025, 0.2))  # a faster counter sweeps in half the time


def test_the_layout_reads_the_bodys_slew_and_defaults_to_one():
    assert layout(FlatLegs()).slew == 1 and layout(FlatLegs()).period == pytest.approx((0.05, 0.4))
    fast = layout(FastFlatLegs())
    assert fast.slew == 2 and fast.period == pytest.approx((0.025, 0.2))


def test_the_cpg_refuses_a_body_without_legs_naming_itself():
    body = make_body("vision", grid=3)
    assert "no legs" in unsupported(body)
    with pytest.raises(ValueError, match="method 'cpg'"):
        layout(body)
    assert unsupported(FlatLegs()) is None


@pytest.mark.integration  # MuJoCo physics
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
    assert r.generations == len(r.curve) and r.extra["genes"] == 14 and r.extra["popsizes"][0] == 11
    best = r.extra["best"]
    assert r.curve[-1][1] == r.best_fitness and len(best["centre"]) == 4 and "lift_offset" not in best
    assert 0.25 <= best["period_s"] <= 2.0 and SHARPNESS[0] <= best["sharpness"] <= SHARPNESS[1]
    assert all(0 <= c <= 50 for c in best["centre"]) and all(0 <= a <= 25 for a in best["amplitude"])
    again = run_cpg(task, seed=0, budget=300)
    assert (again.curve, again.best_fitness, again.extra) == (r.curve, r.best_fitness, r.extra)
    other = run_cpg(task, seed=1, budget=300)
    assert other.extra["best"] != r.extra["best"]  # the seed draws the start point
    assert METHODS["cpg"].first_batch(task) == 11 and METHODS["cpg"].unsupported(task) is None


def test_a_converged_search_restarts_with_twice_the_population(small_biped):
    pytest.importorskip("cma")
    task = Task(
        "flat", replace(small_biped.settings, stages=(replace(small_biped.settings.stages[0], body=FlatLegs()),))
    )
    r = run_cpg(task, seed=1, budget=400)
    pops = r.extra["popsizes"]
    assert pops[0] == 10 and r.extra["restarts"] == len(pops) - 1 >= 2  # 8 genes: 4 + 3 ln 8
    assert pops[:-1] == [10 * 2**k for k in range(len(pops) - 1)] and pops[-1] <= 10 * 2 ** (len(pops) - 1)
    assert r.evaluations <= 400 and r.best_fitness == 0.0
