"""Gait metrics of one candidate's hip trace on a step-counting legged body: stride or shuffle (thesis 5.4, 6.2, 6.3).

From ``positions`` (T, legs), the hip position after each step, and with 2 DOF
``down`` (T, legs), the foot on the ground: ``strokes`` (maximal runs of back
moves inside the contact band ``lo``-``hi``), ``mean_stroke``,
``duty_factor``, ``phase_offset`` (group 2's lag in cycles, from the moves'
auto- and cross-correlation), ``word`` (``"stride"`` when ``mean_stroke >=
STRIDE``, else ``"shuffle"``) and ``groups``.

Definitions, rounding and the phase-offset algorithm: docs/strides.md ("Gait metrics").
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import torch

STRIDE = 5
"""The shortest mean stroke, in positions, of a gait called a stride (below it: a shuffle)."""


def _array(values: torch.Tensor | np.ndarray, dtype: type) -> np.ndarray:
    if isinstance(values, torch.Tensor):
        values = values.detach().cpu().numpy()
    return np.asarray(values).astype(dtype)


def _runs(flags: np.ndarray) -> list[tuple[int, int]]:
    """The maximal runs of True in the 1-D ``flags``, as (start, end) with ``end`` exclusive."""
    edges = np.diff(np.concatenate(([0], flags.astype(np.int8), [0])))
    return list(zip(np.flatnonzero(edges == 1).tolist(), np.flatnonzero(edges == -1).tolist(), strict=True))


def leg_strokes(inside: np.ndarray) -> list[int]:
    """The lengths of one leg's strokes: the runs of its back moves ``inside`` (T,) the band (5.4)."""
    return [end - start for start, end in _runs(inside)]


def _period(x: np.ndarray) -> int | None:
    """The first positive local maximum of the autocorrelation of ``x`` at lags 2 .. len(x) // 2, or None."""
    top = len(x) // 2
    if top < 2:
        return None
    r = np.array([float(np.mean(x[: len(x) - lag] * x[lag:])) for lag in range(top + 2)])
    for lag in range(2, top + 1):
        if r[lag] > 1e-12 and r[lag] > r[lag - 1] + 1e-12 and r[lag] >= r[lag + 1] - 1e-12:
            return lag
    return None


def phase_offset(first: np.ndarray, second: np.ndarray) -> float | None:
    """How far the hip trace ``second`` lags ``first``, in cycles in [0, 1), or None without a period (6.2, 6.3).

    Both traces (T,) start from 0 before the first step; they are compared by
    their moves (the position change on each step), less the mean move.
    """
    a, b = (np.diff(trace, prepend=0.0) for trace in (first, second))
    a, b = a - a.mean(), b - b.mean()
    period = _period(a)
    if period is None:
        return None
    cross = [float(np.mean(a[: len(a) - lag] * b[lag:])) for lag in range(period)]
    lag = int(np.argmax(np.round(cross, 12)))
    return round(lag / period, 3) % 1.0


def gait_metrics(
    positions: torch.Tensor | np.ndarray,
    *,
    legs: Sequence[str],
    groups: Sequence[Sequence[str]],
    contact: tuple[int, int],
    down: torch.Tensor | np.ndarray | None = None,
) -> dict[str, Any]:
    """Strokes, duty factors, the groups' phase offset and stride or shuffle of one hip trace (5.4, 6.2, 6.3).

    ``positions`` (T, legs) is one candidate's hip position after each step (all
    0 before the first); ``down`` (T, legs) bool, with 2 DOF, the foot on the
    ground on each step.  The definitions are the module's.
    """
    pos = np.rint(_array(positions, np.float64)).astype(np.int64)
    if pos.ndim != 2 or pos.shape[1] != len(legs):
        raise ValueError(f"positions of shape {tuple(pos.shape)}: expected (steps, {len(legs)}) for legs {list(legs)}")
    before = np.zeros_like(pos)  # the positions before each step: 0 before the first
    before[1:] = pos[:-1]
    back = pos - before == 1
    if down is not None:
        feet = _array(down, bool)
        if feet.shape != pos.shape:
            raise ValueError(f"down of shape {tuple(feet.shape)}: expected {tuple(pos.shape)}, as the positions")
        back &= feet
    lo, hi = contact
    inside = back & (before >= lo) & (before + 1 <= hi)
    lengths = [leg_strokes(inside[:, j]) for j in range(len(legs))]
    flat = [n for leg in lengths for n in leg]
    mean_stroke = round(float(np.mean(flat)), 2) if flat else 0.0
    steps = max(len(pos), 1)
    column = {leg: j for j, leg in enumerate(legs)}
    offset = None
    if len(groups) == 2 and len(pos):
        traces = [pos[:, [column[leg] for leg in group]].mean(1) for group in groups]
        offset = phase_offset(traces[0], traces[1])
    return {
        "word": "stride" if mean_stroke >= STRIDE else "shuffle",
        "mean_stroke": mean_stroke,
        "strokes": {leg: len(n) for leg, n in zip(legs, lengths, strict=True)},
        "duty_factor": {leg: round(int(inside[:, j].sum()) / steps, 3) for j, leg in enumerate(legs)},
        "phase_offset": offset,
        "groups": [list(group) for group in groups],
    }


def combined_metrics(reports: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """One report for several gaits of the same legs, each scored in its own evaluation (7.5's walk and jump).

    ``reports`` maps each gait's name to its ``gait_metrics``.  ``strokes`` sums
    each leg's strokes over the gaits; ``mean_stroke`` is the mean length over
    every gait's strokes (each gait's mean weighted by its number of strokes,
    2 decimals); ``duty_factor`` is each leg's share of all the gaits' steps in
    stance (the mean over gaits of equal length); ``phase_offset`` is None (each
    gait's own is under ``gaits``); ``word`` is ``"stride"`` only when every gait
    strides: a network that walks in strides and jumps in a shuffle has not
    learned to stride.
    """
    if not reports:
        raise ValueError("no gait reports to combine: expected one per gait")
    first = next(iter(reports.values()))
    legs = list(first["strokes"])
    counts = {name: sum(r["strokes"].values()) for name, r in reports.items()}
    total = sum(counts.values())
    mean = sum(r["mean_stroke"] * counts[name] for name, r in reports.items()) / total if total else 0.0
    return {
        "word": "stride" if all(r["word"] == "stride" for r in reports.values()) else "shuffle",
        "mean_stroke": round(mean, 2),
        "strokes": {leg: sum(r["strokes"][leg] for r in reports.values()) for leg in legs},
        "duty_factor": {
            leg: round(float(np.mean([r["duty_factor"][leg] for r in reports.values()])), 3) for leg in legs
        },
        "phase_offset": None,
        "gaits": dict(reports),
    }
