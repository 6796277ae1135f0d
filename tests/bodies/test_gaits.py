"""Gaits, leg counts and the 2-DOF actuator (thesis 5.4, 6.3, 7.3, appendix C)."""

from __future__ import annotations

import itertools

import pytest
import torch

from torchgrow.bodies import GAITS, LeggedBody, Quadruped, gait_max_fitness, make_body
from torchgrow.bodies.legged import Actuator


def _tiny(body: LeggedBody, positions: int = 4, contact=(1, 3), steps: int = 5) -> LeggedBody:
    body.actuator = Actuator(positions=positions, contact=contact)
    body.steps = steps
    return body


def _all_sequences(n_outputs: int, steps: int) -> torch.Tensor:
    """Every command sequence of ``n_outputs`` outputs over ``steps`` steps, as (T, P, A) bool."""
    per_step = torch.tensor(list(itertools.product([False, True], repeat=n_outputs)))
    idx = torch.tensor(list(itertools.product(range(len(per_step)), repeat=steps)))
    return per_step[idx].permute(1, 0, 2)


@pytest.mark.parametrize("gait", ["trot", "pronk"])
def test_quadruped_maximum_matches_brute_force_over_all_legs(gait):
    body = _tiny(Quadruped(gait=gait), steps=5)
    fire = _all_sequences(4, 5)  # 16^5 sequences
    best = float(body.rollout(fire).fitness.max())
    sizes = tuple(len(g) for g in GAITS[gait])
    assert best == pytest.approx(body.max_fitness) and body.max_fitness == gait_max_fitness(4, 1, 3, 5, sizes)


@pytest.mark.parametrize("gait", ["walk", "jump"])
def test_two_dof_biped_maximum_matches_brute_force_over_hips_and_lifts(gait):
    body = _tiny(make_body("biped", gait=gait, dof=2), steps=5)
    fire = _all_sequences(4, 5)  # 2 hips + 2 lifts
    assert float(body.rollout(fire).fitness.max()) == pytest.approx(body.max_fitness)


def test_trot_scores_a_group_pushing_while_the_other_swings():
    body = _tiny(Quadruped(gait="trot"), positions=10, contact=(3, 9), steps=5)
    # FL, FR, RL, RR: all four walk back to 3 (below the band: no score), then FL+RR push while FR+RL swing
    seq = [(1, 1, 1, 1)] * 3 + [(1, 0, 0, 1)] * 2
    fire = torch.tensor(seq, dtype=torch.bool).unsqueeze(1)
    assert float(body.rollout(fire).fitness[0]) == 2.0


def test_partial_phase_relations_give_partial_credit():
    body = _tiny(Quadruped(gait="trot"), positions=10, contact=(3, 9), steps=4)
    # all legs to 3; then FL strokes alone: FR and RL swing forward (hold), RR swings instead of pushing (fails)
    seq = [(1, 1, 1, 1)] * 3 + [(1, 0, 0, 0)]
    fire = torch.tensor(seq, dtype=torch.bool).unsqueeze(1)
    assert float(body.rollout(fire).fitness[0]) == pytest.approx((2 / 3) / 2)
    # all four pushing in the band: each keeps only its partner's relation
    body.steps = 4
    fire = torch.tensor([(1, 1, 1, 1)] * 4, dtype=torch.bool).unsqueeze(1)
    body.actuator = Actuator(positions=10, contact=(0, 9))
    assert float(body.rollout(fire).fitness[0]) == pytest.approx(4 * (4 * (1 / 3)) / 2)


def test_two_dof_stroke_needs_the_foot_down_and_the_swing_needs_it_up():
    body = _tiny(make_body("biped", dof=2), positions=10, contact=(2, 8), steps=4)
    hips = [(1, 1), (1, 1), (1, 1), (1, 0)]  # both to 3, then left strokes while right swings
    for lifts, expected in [((0, 1), 1.0), ((1, 1), 0.0), ((0, 0), 0.0)]:
        seq = [h + ((0, 0) if k < 3 else lifts) for k, h in enumerate(hips)]
        fire = torch.tensor(seq, dtype=torch.bool).unsqueeze(1)
        assert float(body.rollout(fire).fitness[0]) == expected, lifts


def test_gait_and_leg_errors_are_named():
    with pytest.raises(ValueError, match="unknown gait 'gallop'"):
        Quadruped(gait="gallop")
    with pytest.raises(ValueError, match="exactly once"):
        Quadruped(gait=[["FL", "FR"], ["RL"]])
    with pytest.raises(ValueError, match="max_fitness"):
        LeggedBody(legs=["a", "b", "c"], gait=[["a"], ["b"], ["c"]])
    body = LeggedBody(legs=["a", "b", "c"], gait=[["a"], ["b"], ["c"]], max_fitness=100)
    assert body.max_fitness == 100 and body.n_actuators == 3


def test_a_new_gait_needs_only_a_config_entry():
    body = make_body("legged", legs=["FL", "FR", "RL", "RR"], gait=[["FL", "RL"], ["FR", "RR"]], actuator=180)
    assert body.max_fitness == make_body("quadruped").max_fitness and body.n_actuators == 4  # a pace


def test_maxima_of_the_thesis_bodies():
    assert make_body("biped").max_fitness == 454
    assert make_body("biped", actuator=50).max_fitness == 489
    assert make_body("biped", range=2, dof=2).max_fitness == 436
    # one more step than 454: the split step into anti-phase earns the partners' 2/3 (rule in legged.py)
    assert make_body("quadruped").max_fitness == pytest.approx(454 + 2 / 3)
    assert make_body("quadruped", range=2, dof=2).max_fitness == pytest.approx(436 + 2 / 3)
    jump = make_body("biped", gait="jump").max_fitness
    pronk = make_body("quadruped", gait="pronk").max_fitness
    assert jump == pronk == 500 - 45 - 1 - (500 - 135 - 1) // 2  # 90 strokes to 135, then push/recover pairs


def test_each_lift_joint_earns_its_own_credit():
    """A foot on the ground during a forward swing drags the body back, so each lift is rewarded alone."""
    body = _tiny(make_body("biped", dof=2), positions=10, contact=(2, 8), steps=9)
    hips = [(1, 1)] * 3 + [(1, 0), (0, 1)] * 3  # both to 3, then alternate: every step one leg strokes

    def score(lifts):
        seq = [h + (ll if k >= 3 else (0, 0)) for k, (h, ll) in enumerate(zip(hips, lifts, strict=True))]
        return float(body.rollout(torch.tensor(seq, dtype=torch.bool).unsqueeze(1)).fitness[0])

    lifts_right = [(0, 1) if h == (1, 0) else (1, 0) for h in hips]  # lift the swinging leg: correct
    both_down = [(0, 0)] * 9
    only_left = [(0, 0) if h == (1, 0) else (1, 0) for h in hips]  # left lifts on its swings, right never
    assert score(lifts_right) == 6.0
    assert score(both_down) == 0.0  # every stroke cancelled by the other foot dragging
    assert 0.0 < score(only_left) < 6.0  # one lift right: part of the distance


@pytest.mark.parametrize("body_name", ["biped", "quadruped"])
def test_lift_pulse_zero_is_the_inverted_lift_command(body_name):
    """``lift_pulse: 0`` (the quadruped of 7.3: a zero pulse lifts) scores exactly the inverted lift outputs."""
    gen = torch.Generator().manual_seed(3)
    one = make_body(body_name, range=2, dof=2)
    zero = make_body(body_name, range=2, dof=2, lift_pulse=0)
    n = len(one.legs)
    fire = torch.rand(500, 64, 2 * n, generator=gen) < 0.6
    inverted = fire.clone()
    inverted[..., n:] = ~fire[..., n:]
    assert torch.equal(zero.rollout(inverted).fitness, one.rollout(fire).fitness)
    assert not torch.equal(zero.rollout(fire).fitness, one.rollout(fire).fitness)
    assert zero.max_fitness == one.max_fitness
    assert zero.settings()["lift_pulse"] == 0 and make_body(body_name, **zero.settings()).lift_pulse == 0


def test_lift_pulse_must_be_zero_or_one():
    with pytest.raises(ValueError, match=r"lift_pulse=2: expected 1 \(a \+1 pulse lifts the foot"):
        make_body("quadruped", dof=2, lift_pulse=2)
