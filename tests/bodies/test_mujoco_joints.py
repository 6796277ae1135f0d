"""The physics bodies' joints and contacts, the speed ceiling and the slew (thesis 5.4; issue: physics that ranks)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

pytest.importorskip("mujoco")

from tests.bodies.test_mujoco import trot  # noqa: E402
from torchgrow.bodies import body_report, make_body  # noqa: E402
from torchgrow.bodies.mujoco.model import FOOT_RADIUS, leg_reach  # noqa: E402

pytestmark = pytest.mark.integration  # MuJoCo physics

CPU = torch.device("cpu")


def _settled(body, steps: int = 100):
    ep = body.start(1, device=CPU, dtype=torch.float32)
    xpos = ep.sim.bind("geom_xpos")
    for _ in range(steps):
        ep.step(torch.zeros(1, body.n_actuators, dtype=torch.bool))
    return ep, xpos


def test_the_ceiling_is_the_hips_fastest_turn_times_the_stance_lever():
    body = make_body("mujoco_quadruped", threads=1)
    t, s = body.spec.thigh, body.spec.shank
    reach = math.sqrt(t * t + s * s + 2 * t * s * math.cos(body.spec.knee_rest)) + FOOT_RADIUS
    assert leg_reach(body.spec) == pytest.approx(reach)
    omega = 2 * 0.5 / 50 / 0.01  # one position of 0.02 rad a 0.01 s step: 2 rad/s
    assert body.speed_limit == pytest.approx(omega * reach)
    assert body.distance_limit == pytest.approx(omega * reach * 5.0)  # 500 steps of 0.01 s
    fast = make_body("mujoco_quadruped", threads=1, slew=4)
    assert fast.speed_limit == pytest.approx(4 * body.speed_limit)


@pytest.mark.parametrize(("slew", "half"), [(1, 25), (2, 12)])
def test_a_scripted_trot_at_full_slew_reaches_the_ceiling(slew, half):
    """Every step of the trot moves each hip ``slew`` positions: it runs at the ceiling, within 10%.

    Measured: 1.209 m of 1.169 (103%) at slew 1, 2.255 of 2.338 (96%) at slew 2.
    """
    body = make_body("mujoco_quadruped", threads=1, slew=slew)
    roll = body.rollout(trot(500, half=half))
    share = float(roll.fitness[0]) / body.distance_limit
    assert 0.9 <= share <= 1.1
    gait = body_report(body, roll.positions[:, 0], {k: v[:1] for k, v in roll.extras.items()})
    assert gait["ceiling_m"] == pytest.approx(body.distance_limit, abs=1e-4)
    assert gait["share_of_ceiling"] == pytest.approx(share, abs=1e-4)


def test_a_foot_sinks_under_2_mm_and_the_knee_stays_on_its_stop():
    body = make_body("mujoco_quadruped", threads=1)
    ep, xpos = _settled(body)
    m = body.model
    feet = [m.geom(f"{leg}_foot").id for leg in body.legs.names]
    knees = [m.joint(f"{leg}_knee").qposadr[0] for leg in body.legs.names]
    sink = FOOT_RADIUS - xpos[0, feet, 2]
    assert float(sink.max()) < 0.002  # standing: measured 0.02 mm (0.45 mm with the old soft contacts)
    assert float(np.abs(ep.qpos[0, knees] - body.spec.knee_rest).max()) < 0.005
    fire = trot(500, half=25)
    deepest, lowest = 0.0, 1.0
    for k in range(500):  # walking: measured 1.5 mm deepest (7.2 mm before) and the knee 0.289 (0.257 before)
        ep.step(fire[k])
        deepest = max(deepest, float((FOOT_RADIUS - xpos[0, feet, 2]).max()))
        lowest = min(lowest, float(ep.qpos[0, knees].min()))
    assert deepest < 0.002 and lowest > body.spec.knee_rest - 0.02


def test_the_passive_knee_has_no_armature_and_the_servos_do():
    m = make_body("mujoco_quadruped", threads=1).model
    for leg in ("FL", "FR", "RL", "RR"):
        assert m.dof_armature[m.joint(f"{leg}_knee").dofadr[0]] == 0.0  # no motor, no rotor: no reflected inertia
        assert m.dof_armature[m.joint(f"{leg}_hip").dofadr[0]] > 0.0  # a geared servo's rotor


def test_vibration_does_not_move_the_body_and_short_strokes_move_it_less_than_strides():
    """Half-periods of 1-2 steps (a vibration) move the body under 5 cm; 3-7 steps are short strokes.

    Measured at half 1..7: -0.001, 0.005, 0.061, 0.110, 0.207, 0.313, 0.428 m, against 1.209 m for the
    25-step trot: with the real knee a short stroke is a short stride, its distance growing with it.
    """
    body = make_body("mujoco_quadruped", threads=1)
    moved = body.rollout(torch.cat([trot(500, half=h) for h in range(1, 8)], 1)).fitness.tolist()
    assert all(abs(d) < 0.05 for d in moved[:2])
    assert all(d < 0.4 * body.distance_limit for d in moved)
    assert moved[2:] == sorted(moved[2:])
    assert float(body.rollout(trot(500, half=25)).fitness[0]) > 2.5 * moved[-1]


def test_the_slew_moves_the_counter_several_positions_a_step_and_is_checked():
    body = make_body("mujoco_quadruped", steps=20, threads=1, slew=3)
    ep = body.start(1, device=CPU, dtype=torch.float32)
    for _ in range(4):
        ep.step(torch.tensor([[True, False, True, False]]))
    assert ep.counter.tolist() == [[12, 0, 12, 0]]
    for _ in range(20):
        ep.step(torch.tensor([[True, False, False, False]]))
    assert ep.counter.tolist() == [[50, 0, 0, 0]]  # clipped at N
    for bad in (0, 51, 1.5, True):
        with pytest.raises(ValueError, match="slew="):
            make_body("mujoco_quadruped", slew=bad)


def test_at_the_headroom_setting_the_servo_not_the_counter_binds_a_scripted_trot():
    """mujoco_trot_fast's body (slew 4, a 1 N m hip servo): the best scripted trot stays far under the ceiling.

    Measured over half-periods 3-13: at most 2.49 m (half 8) of the 4.675 m ceiling, 53%; with the 5 N m
    servo 3.68 m (79%), and at slew 1 the 25-step trot 103%.
    """
    body = make_body("mujoco_quadruped", threads=1, slew=4, hip_force=1.0)
    moved = body.rollout(torch.cat([trot(500, half=h) for h in range(3, 14)], 1)).fitness
    assert body.distance_limit == pytest.approx(4 * make_body("mujoco_quadruped").distance_limit)
    assert 0.3 * body.distance_limit < float(moved.max()) < 0.6 * body.distance_limit
