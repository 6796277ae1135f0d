"""Actions read from the output neurons' spikes, for P copies at once (thesis 5.4; docs/gym.md).

Each decoder hears one network step's spikes (``push``, (P, n_outputs) bool) and
gives the action at the end of a block of ``ticks`` steps (``action``):
``WinnerDecoder`` (Discrete: the most-fired output, ties to the lowest index),
``CounterDecoder`` (Box: the thesis' pulse actuator of N positions mapped onto
[low, high]) and ``RateDecoder`` (Box: the firing share over the last W steps).
Their rules in the thesis' terms: docs/gym.md, Actions out.
"""

from __future__ import annotations

import numpy as np


class WinnerDecoder:
    """A Discrete action: the output that fired most over the block of steps (ties: the lowest index)."""

    def __init__(self, batch: int, n: int) -> None:
        self.counts = np.zeros((batch, n), dtype=np.int64)

    def push(self, fire: np.ndarray) -> None:
        """One network step's spikes (P, n) bool."""
        self.counts += fire

    def action(self) -> np.ndarray:
        """The action of each copy (P,) int64 (``argmax`` gives the first of the maxima); the counts restart."""
        chosen = self.counts.argmax(1)
        self.counts[:] = 0
        return chosen


class CounterDecoder:
    """A Box action per dimension on the thesis' pulse actuator of ``positions`` positions (5.4)."""

    def __init__(self, batch: int, low: np.ndarray, high: np.ndarray, positions: int) -> None:
        self.low, self.span, self.n = low.astype(np.float64), (high - low).astype(np.float64), positions
        self.counter = np.full((batch, len(low)), positions // 2, dtype=np.int64)

    def push(self, fire: np.ndarray) -> None:
        """One network step's spikes (P, D) bool: each counter one up on a spike, one down otherwise."""
        self.counter += np.where(fire, 1, -1)
        np.clip(self.counter, 0, self.n, out=self.counter)

    def action(self) -> np.ndarray:
        """The action (P, D): each counter's position mapped onto [low, high]."""
        return self.low + self.span * (self.counter / self.n)


class RateDecoder:
    """A Box action per dimension from its output's spike rate over the last ``window`` steps."""

    def __init__(self, batch: int, low: np.ndarray, high: np.ndarray, window: int) -> None:
        self.low, self.span, self.w = low.astype(np.float64), (high - low).astype(np.float64), window
        self.recent = np.zeros((window, batch, len(low)), dtype=np.int64)
        self.t = 0

    def push(self, fire: np.ndarray) -> None:
        """One network step's spikes (P, D) bool, replacing the oldest of the window."""
        self.recent[self.t % self.w] = fire
        self.t += 1

    def action(self) -> np.ndarray:
        """The action (P, D): the spikes of the last ``window`` steps over ``window``, onto [low, high]."""
        return self.low + self.span * (self.recent.sum(0) / self.w)
