"""The stroke count of a physics body's report: backward hip swings, stride or shuffle (thesis 5.4, 6.2).

Under physics there is no ground-contact band to count strokes in, so the
report (``PhysicsLegged.report``) reads them off the measured hip traces: a
backward swing between two turning points that covers at least
``STRIDE_SHARE`` of the hip's range is a stroke, and a gait strides when every
leg makes ``MIN_STROKES`` of them.
"""

from __future__ import annotations

import numpy as np

STRIDE_SHARE = 0.25
"""A backward hip swing counts as a stroke when it covers at least this share of the range (less is a shuffle)."""
MIN_STROKES = 2
"""A gait strides when every leg makes at least this many strokes in the episode (one is a lunge)."""


def power_strokes(trace: np.ndarray, least: float) -> list[float]:
    """The backward swings of a hip trace (positions, 0 forward) of at least ``least`` positions (5.4).

    Turning points are found with a hysteresis of ``least / 2`` so that jitter
    does not split a swing; each swing from a low turning point to the next high
    one is a stroke if it covers ``least`` or more.  Returns the stroke lengths.
    """
    if len(trace) == 0:
        return []
    hyst = least / 2
    out: list[float] = []
    low = high = float(trace[0])
    rising = True
    for v in map(float, trace[1:]):
        if rising:
            if v > high:
                high = v
            elif high - v >= hyst:  # turned forward: the backward swing low -> high ended
                if high - low >= least:
                    out.append(high - low)
                rising, low = False, v
        else:
            if v < low:
                low = v
            elif v - low >= hyst:  # turned back
                rising, high = True, v
    if rising and high - low >= least:
        out.append(high - low)
    return out
