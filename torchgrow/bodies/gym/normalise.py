"""Observations scaled before they reach the sensor weights (docs/gym.md; Salimans et al. 2017, ARS V2).

* ``running``: ``(obs - mean) / std``, clipped to [-5, 5], with the mean and the
  standard deviation of every state the population visited in the generations
  so far.  The states of a generation are gathered while it is scored
  (``RunningStats.observe``) and folded in once, when the next generation's body
  is drawn (``fold``, from ``GymBody.vary``): within a generation the
  statistics are frozen, so every candidate is scaled alike.  Before the first
  fold they are mean 0, std 1.  A dimension whose std is below ``MIN_STD`` is
  divided by 1.
* ``bounds``: the space's finite bounds mapped onto [-1, 1].
* ``none``: the observation as the environment gives it.
"""

from __future__ import annotations

from typing import Any

import numpy as np

CLIP = 5.0
"""``running``: scaled observations are clipped to [-CLIP, CLIP] (Salimans et al. 2017)."""

MIN_STD = 1e-8
"""``running``: a dimension whose standard deviation is smaller is not scaled (divided by 1)."""


class RunningStats:
    """The running mean and std of the observations (n,) the population visited, in float64 sums."""

    def __init__(self, n: int) -> None:
        self.n = n
        self.count, self.total, self.squares = 0, np.zeros(n), np.zeros(n)
        self.new_count, self.new_total, self.new_squares = 0, np.zeros(n), np.zeros(n)

    def observe(self, obs: np.ndarray, live: np.ndarray) -> None:
        """Gather the states ``obs`` (P, n) of the copies ``live`` (P,) bool for the next fold."""
        seen = obs[live].astype(np.float64)
        self.new_count += len(seen)
        self.new_total += seen.sum(0)
        self.new_squares += (seen * seen).sum(0)

    def fold(self) -> None:
        """Add the states gathered since the last fold to the statistics (once a generation)."""
        self.count += self.new_count
        self.total += self.new_total
        self.squares += self.new_squares
        self.new_count, self.new_total, self.new_squares = 0, np.zeros(self.n), np.zeros(self.n)

    def mean_std(self) -> tuple[np.ndarray, np.ndarray]:
        """The folded mean and std (n,) each: 0 and 1 before any state is folded; a tiny std is 1."""
        if self.count == 0:
            return np.zeros(self.n), np.ones(self.n)
        mean = self.total / self.count
        std = np.sqrt(np.maximum(self.squares / self.count - mean * mean, 0.0))
        return mean, np.where(std < MIN_STD, 1.0, std)

    def state_dict(self) -> dict[str, Any]:
        """The sums as plain data (Python floats: exact), for the run's checkpoint."""
        return {
            "count": self.count,
            "total": self.total.tolist(),
            "squares": self.squares.tolist(),
            "new_count": self.new_count,
            "new_total": self.new_total.tolist(),
            "new_squares": self.new_squares.tolist(),
        }

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """The sums ``state_dict`` gave; an empty dict starts afresh."""
        if not state:
            self.__init__(self.n)
            return
        self.count, self.new_count = int(state["count"]), int(state["new_count"])
        for name in ("total", "squares", "new_total", "new_squares"):
            setattr(self, name, np.array(state[name], dtype=np.float64))


def scale_running(obs: np.ndarray, mean: np.ndarray, std: np.ndarray) -> np.ndarray:
    """``running``: ``(obs - mean) / std`` clipped to [-CLIP, CLIP], (P, n)."""
    return np.clip((obs - mean) / std, -CLIP, CLIP)


def scale_bounds(obs: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """``bounds``: the space's finite [low, high] onto [-1, 1], (P, n)."""
    return 2.0 * (obs - low) / (high - low) - 1.0
