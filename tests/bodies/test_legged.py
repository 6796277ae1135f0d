"""The biped body (thesis 5.4, 6.2): movement, the walking fitness rule and its maximum."""

from __future__ import annotations

import itertools

import pytest
import torch

from torchgrow.bodies import Biped, make_body, walk_max_fitness
from torchgrow.bodies.legged.body import ACTUATORS, Actuator


def _fire(seq: list[tuple[int, int]]) -> torch.Tensor:
    return torch.tensor(seq, dtype=torch.bool).unsqueeze(1)  # (T, 1, 2)


def _brute_force(positions: int, lo: int, hi: int, steps: int) -> int:
    """Best fitness over every command sequence, scored by a plain re-statement of the rule."""
    best = 0
    for seq in itertools.product([(1, 0), (0, 1), (1, 1), (0, 0)], repeat=steps):
        pos, fit = [0, 0], 0
        for f in seq:
            for leg in (0, 1):
                other = 1 - leg
                if f[leg] and not f[other] and lo <= pos[leg] < hi and pos[other] > 0:
                    fit += 1
            pos = [min(positions, p + 1) if x else max(0, p - 1) for p, x in zip(pos, f, strict=False)]
        best = max(best, fit)
    return best


def test_legs_move_one_position_and_stop_at_the_ends():
    body = Biped(actuator=50, steps=4)
    roll = body.rollout(_fire([(1, 0), (1, 0), (0, 0), (0, 0)]))
    assert roll.positions[:, 0].tolist() == [[1, 0], [2, 0], [1, 0], [0, 0]]


def test_a_stroke_scores_only_in_band_and_in_anti_phase():
    body = Biped(actuator=50, steps=30)
    # left walks back from 0 to 12 while right stays parked at 0: no score (right not moving)
    seq = [(1, 0)] * 12
    # right steps back twice (to 2), left keeps going back too: same direction, no score
    seq += [(1, 1)] * 2
    # now left (at 14, in band 10-40) moves back while right (at 2) moves forward: 2 points
    seq += [(1, 0)] * 2
    # right at 0 again: left's strokes do not count
    seq += [(1, 0)] * 3
    roll = body.rollout(_fire(seq))
    assert float(roll.fitness[0]) == 2.0


def test_stroke_must_start_and_end_inside_the_band():
    body = Biped(actuator=50, steps=100)
    # left back to 40 (the rear contact point), right first gets to 20 and then walks forward
    seq = [(1, 1)] * 20 + [(1, 0)] * 20 + [(1, 0)] * 5
    roll = body.rollout(_fire(seq))
    # strokes from 20..39 with right moving forward from 20 to 0: right moves at positions 20..1
    # (20 strokes: 20->21 .. 39->40), then left at 40+ is beyond the band
    assert float(roll.fitness[0]) == 20.0


@pytest.mark.parametrize("positions,lo,hi,steps", [(6, 2, 4, 7), (5, 1, 4, 8), (8, 3, 6, 8)])
def test_dynamic_programming_maximum_matches_brute_force(positions, lo, hi, steps):
    assert walk_max_fitness(positions, lo, hi, steps) == _brute_force(positions, lo, hi, steps)


def test_rollout_scores_like_the_brute_force_rule():
    g = torch.Generator().manual_seed(3)
    fire = torch.rand(60, 50, 2, generator=g) < 0.5
    body = Biped(actuator=50, steps=60)
    got = body.rollout(fire).fitness
    for p in range(50):
        pos, fit = [0, 0], 0
        for f in fire[:, p].tolist():
            for leg in (0, 1):
                if f[leg] and not f[1 - leg] and 10 <= pos[leg] < 40 and pos[1 - leg] > 0:
                    fit += 1
            pos = [min(50, q + 1) if x else max(0, q - 1) for q, x in zip(pos, f, strict=False)]
        assert float(got[p]) == fit


def test_maximum_follows_the_closed_form_steps_minus_lo_minus_one():
    assert Biped(actuator=180).max_fitness == 500 - 45 - 1 == 454
    assert Biped(actuator=50).max_fitness == 500 - 10 - 1 == 489


def test_maximum_is_reachable_by_an_explicit_gait():
    """Walk both legs to lo + 1, then alternate every step, each stroke scoring: steps - lo - 1."""
    body = Biped(actuator=180, steps=500)
    seq = [(1, 1)] * 46 + [(0, 1), (1, 0)] * 227
    assert len(seq) == 500
    assert float(body.rollout(_fire(seq)).fitness[0]) == body.max_fitness


def test_actuator_models_of_section_5_4():
    assert ACTUATORS[(50, 1)] == Actuator(positions=50, contact=(10, 40))
    assert ACTUATORS[(180, 1)] == Actuator(positions=180, contact=(45, 135))
    assert ACTUATORS[(180, 2)] == Actuator(positions=180, contact=(63, 117))
    with pytest.raises(ValueError, match="contact"):
        Actuator(positions=10, contact=(5, 20))


def test_unknown_body_and_actuator_are_named():
    with pytest.raises(KeyError, match="biped"):
        make_body("nosuch")
    with pytest.raises(ValueError, match="actuator=50 range=1, actuator=180 range=1, actuator=180 range=2"):
        Biped(actuator=70)
