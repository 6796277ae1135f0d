"""Gait metrics of hand-built hip traces, every number worked out by hand (thesis 5.4, 6.2, 6.3)."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from torchgrow.bodies import Biped
from torchgrow.bodies.legged.gait import combined_metrics, gait_metrics

BAND = (10, 40)  # the 50-position actuator's ground contact (5.4, Fig. 5-8)
WALK = (("left",), ("right",))
JUMP = (("left", "right"),)


def _stride(t: int) -> int:
    """A full stride 0 -> 40 -> 0 of period 80, like Fig. 6-3's: the hip position after step t (from 1)."""
    return t % 80 if t % 80 <= 40 else 80 - t % 80


def _shuffle(t: int) -> int:
    """Walk into the band (1..10 after steps 1..10), then step 10 <-> 11 at its front edge (11 after odd steps)."""
    return t if t <= 10 else (11 if t % 2 else 10)


def _trace(*legs: list[int]) -> np.ndarray:
    return np.array(legs, dtype=float).T


def test_a_one_position_shuffle_at_the_band_edge_is_a_shuffle():
    steps = 50
    left = [_shuffle(t) for t in range(1, steps + 1)]
    right = [0, *left[:-1]]  # one step behind: forward at the stop on step 1, then the same
    got = gait_metrics(_trace(left, right), legs=("left", "right"), groups=WALK, contact=BAND)
    # left: the walk 0 -> 10 (steps 1-10) moves in front of the band, no stroke; then a stroke of 1
    # (10 -> 11) on step 11 and each odd step 13..49: 20; right the same one step later: all of length 1.
    # In stance: left on steps 11, 13, .., 49 (20 of 50), right on 12, 14, .., 50 (20).  Period 2, lag 1.
    assert got == {
        "word": "shuffle",
        "mean_stroke": 1.0,
        "strokes": {"left": 20, "right": 20},
        "duty_factor": {"left": 0.4, "right": 0.4},
        "phase_offset": 0.5,
        "groups": [["left"], ["right"]],
    }
    long = [_shuffle(t) for t in range(1, 501)]  # 500 steps: 245 strokes of 1
    got = gait_metrics(_trace(long, [0, *long[:-1]]), legs=("left", "right"), groups=WALK, contact=BAND)
    assert got["mean_stroke"] == 1.0 and got["word"] == "shuffle" and got["strokes"] == {"left": 245, "right": 245}


def test_full_strides_in_anti_phase_are_a_stride_half_a_cycle_apart():
    steps = 400
    left = [_stride(t) for t in range(1, steps + 1)]
    right = [0 if t <= 40 else _stride(t - 40) for t in range(1, steps + 1)]  # swings forward (at the stop) first
    got = gait_metrics(_trace(left, right), legs=("left", "right"), groups=WALK, contact=BAND)
    # left moves back on steps 1-40, 81-120, .., 321-360 and right on 41-80, .., 361-400; 30 of each of those
    # runs' moves (from 10 .. 39) are inside the band: 5 strokes of 30 positions each, 150 of 400 steps in stance.
    assert got == {
        "word": "stride",
        "mean_stroke": 30.0,
        "strokes": {"left": 5, "right": 5},
        "duty_factor": {"left": 0.375, "right": 0.375},
        "phase_offset": 0.5,
        "groups": [["left"], ["right"]],
    }
    swapped = gait_metrics(_trace(right, left), legs=("left", "right"), groups=WALK, contact=BAND)
    assert swapped["phase_offset"] == 0.5
    quarter = [0 if t <= 20 else _stride(t - 20) for t in range(1, steps + 1)]  # 20 of 80 steps behind
    lagged = gait_metrics(_trace(left, quarter), legs=("left", "right"), groups=WALK, contact=BAND)
    assert lagged["phase_offset"] == 0.25
    same = gait_metrics(_trace(left, left), legs=("left", "right"), groups=WALK, contact=BAND)
    assert same["phase_offset"] == 0.0


def test_the_metrics_read_a_biped_rollout_as_the_hand_built_trace():
    steps = 400
    left = [_stride(t) for t in range(1, steps + 1)]
    right = [0 if t <= 40 else _stride(t - 40) for t in range(1, steps + 1)]
    trace = torch.tensor(_trace(left, right))
    before = torch.cat([torch.zeros(1, 2, dtype=trace.dtype), trace[:-1]])
    fire = (trace > before).unsqueeze(1)  # back when the trace rises, forward otherwise (at the stop: stays 0)
    body = Biped(actuator=50, steps=steps)
    positions = body.rollout(fire).positions[:, 0]
    assert torch.equal(positions, trace.float())
    got = gait_metrics(positions, legs=body.legs.names, groups=body.legs.groups, contact=body.actuator.contact)
    assert got == gait_metrics(_trace(left, right), legs=("left", "right"), groups=WALK, contact=BAND)
    assert got["mean_stroke"] == 30.0 and got["phase_offset"] == 0.5


def test_back_moves_outside_the_band_make_no_stroke():
    steps = 44
    left = [t % 20 if t % 20 <= 10 else 20 - t % 20 for t in range(1, steps + 1)]  # 0 <-> 10: moves from 0..9
    right = [t % 22 if t % 22 <= 11 else 22 - t % 22 for t in range(1, steps + 1)]  # 0 <-> 11: 10 -> 11 inside
    got = gait_metrics(_trace(left, right), legs=("left", "right"), groups=JUMP, contact=BAND)
    # right moves inside the band only on steps 11 and 33 (10 -> 11): 2 strokes of 1, 2 of 44 steps in stance
    assert got["strokes"] == {"left": 0, "right": 2}
    assert got["mean_stroke"] == 1.0 and got["duty_factor"] == {"left": 0.0, "right": 0.045}
    rear = list(range(1, 51)) + [*range(49, 39, -1), *range(41, 51), *range(49, 39, -1), *range(41, 51)]
    got = gait_metrics(_trace(rear), legs=("leg",), groups=(("leg",),), contact=BAND)
    # 0 -> 50 holds one stroke of 30 (the moves from 10 .. 39); the swings 40 -> 50 behind the band are none
    assert len(rear) == 90 and got["strokes"] == {"leg": 1} and got["mean_stroke"] == 30.0
    assert got["duty_factor"] == {"leg": 0.333} and got["phase_offset"] is None


def test_with_two_dof_a_back_move_with_the_foot_up_is_no_stroke():
    steps = 150
    trace = _trace([_stride(t) for t in range(1, steps + 1)])  # strokes on steps 1-40 and 81-120, then 39 -> 10
    kw = {"legs": ("leg",), "groups": (("leg",),), "contact": BAND}
    plain = gait_metrics(trace, **kw)
    assert plain["strokes"] == {"leg": 2} and plain["mean_stroke"] == 30.0 and plain["duty_factor"] == {"leg": 0.4}
    down = np.ones((steps, 1), bool)
    down[40:80] = False  # the foot up on the forward swing (steps 41-80): nothing changes
    assert gait_metrics(trace, down=down, **kw) == plain
    down[19] = False  # up on step 20 (19 -> 20): the first stroke splits into 9 (steps 11-19) and 20 (21-40)
    down[80:120] = False  # up through the second stroke: gone
    got = gait_metrics(trace, down=torch.tensor(down), **kw)
    # 9 + 20 positions in 2 strokes: 14.5; in stance on steps 11-40 but 20: 29 of 150 = 0.1933
    assert got["strokes"] == {"leg": 2} and got["mean_stroke"] == 14.5 and got["word"] == "stride"
    assert got["duty_factor"] == {"leg": 0.193}


def test_one_group_or_a_constant_trace_has_no_phase_offset():
    steps = 400
    both = [_stride(t) for t in range(1, steps + 1)]
    got = gait_metrics(_trace(both, both), legs=("left", "right"), groups=JUMP, contact=BAND)
    assert got == {
        "word": "stride",
        "mean_stroke": 30.0,
        "strokes": {"left": 5, "right": 5},
        "duty_factor": {"left": 0.375, "right": 0.375},
        "phase_offset": None,
        "groups": [["left", "right"]],
    }
    still = gait_metrics(np.zeros((30, 2)), legs=("left", "right"), groups=WALK, contact=BAND)
    assert still["phase_offset"] is None and still["mean_stroke"] == 0.0 and still["word"] == "shuffle"
    assert still["strokes"] == {"left": 0, "right": 0} and still["duty_factor"] == {"left": 0.0, "right": 0.0}


def test_shapes_must_match_the_legs():
    with pytest.raises(ValueError, match=r"expected \(steps, 2\)"):
        gait_metrics(np.zeros((10, 3)), legs=("left", "right"), groups=WALK, contact=BAND)
    with pytest.raises(ValueError, match="down of shape"):
        gait_metrics(np.zeros((10, 2)), legs=("left", "right"), groups=WALK, contact=BAND, down=np.ones((9, 2), bool))


def test_gaits_scored_apart_combine_into_one_report_that_strides_only_when_every_gait_does():
    steps = 400
    left = [_stride(t) for t in range(1, steps + 1)]
    right = [0 if t <= 40 else _stride(t - 40) for t in range(1, steps + 1)]
    walk = gait_metrics(_trace(left, right), legs=("left", "right"), groups=WALK, contact=BAND)
    jitter = [_shuffle(t) for t in range(1, steps + 1)]  # both legs 10 <-> 11: 195 strokes of 1 each
    jump = gait_metrics(_trace(jitter, jitter), legs=("left", "right"), groups=JUMP, contact=BAND)
    got = combined_metrics({"walk": walk, "jump": jump})
    # strokes: walk 5 + 5, jump 195 + 195; mean (30 * 10 + 1 * 390) / 400 = 1.725 -> 1.72 (2 decimals, half to even
    # in binary); duty: walk 150/400 = 0.375, jump 195/400 = 0.4875 -> 0.487 a leg: their mean 0.431.
    assert jump["strokes"] == {"left": 195, "right": 195} and jump["duty_factor"]["left"] == 0.487
    assert got["word"] == "shuffle" and got["strokes"] == {"left": 200, "right": 200}
    assert got["mean_stroke"] == round(1.725, 2) and got["duty_factor"] == {"left": 0.431, "right": 0.431}
    assert got["phase_offset"] is None and got["gaits"] == {"walk": walk, "jump": jump}
    both = combined_metrics({"walk": walk, "again": walk})
    assert both["word"] == "stride" and both["mean_stroke"] == 30.0 and both["strokes"] == {"left": 10, "right": 10}
    with pytest.raises(ValueError, match="no gait reports"):
        combined_metrics({})
