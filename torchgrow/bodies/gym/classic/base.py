"""What every batched classic-control env shares: n copies, a start drawn per copy, one step for all."""

from __future__ import annotations

from typing import Any

import numpy as np

from torchgrow.bodies.gym.locomotion.assets import max_episode_steps


def scalar_square(x: np.ndarray) -> np.ndarray:
    """``x ** 2`` of every element (n,) as numpy squares one scalar, as gymnasium's classic envs do (5.4).

    On one numpy scalar ``**`` calls the C library's ``pow``; on an array with a scalar exponent numpy
    squares (``x * x``), which differs in the last bit about once in a thousand draws: enough for a copy's
    trajectory to leave gymnasium's after a few hundred steps. An array of exponents takes the ufunc's
    element-wise ``pow`` (``powf`` for float32, as on a float32 scalar), vectorized; the dtype is kept.
    """
    return np.power(x, np.full_like(x, 2))


class ClassicBatch:
    """``n`` copies of one classic-control env, batch-first, in the vector adapter's protocol (``vector.py``).

    A subclass names its ``env_id``, draws one copy's start from that copy's generator as the env's
    ``reset`` does (``draw_start``), starts every copy from the stacked starts (``set_state``) and steps them
    all (``step``).  Beyond the thesis: the envs of the thesis' bodies are its own; these are Gymnasium's.
    """

    env_id: str = ""

    def __init__(self, n: int) -> None:
        if isinstance(n, bool) or not isinstance(n, int | np.integer) or n < 1:
            raise ValueError(f"n must be a positive int (the number of copies), got {n!r}")
        self.n = int(n)
        self.max_episode_steps = max_episode_steps(self.env_id)

    def draw_start(self, rng: np.random.Generator) -> tuple[np.ndarray, ...]:
        """One copy's start state, drawn from ``rng`` as the env's ``reset`` draws it."""
        raise NotImplementedError

    def set_state(self, state: np.ndarray) -> np.ndarray:
        """Start every copy from ``state`` (n, state dims, the dtype ``draw_start`` gives); the observations."""
        raise NotImplementedError

    def step(self, action: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        """One step of every copy: ``(obs (n, obs_dim) float32, reward (n,) float64, terminated (n,) bool, {})``."""
        raise NotImplementedError

    def _state(self, state: np.ndarray, dims: int) -> np.ndarray:
        state = np.asarray(state)
        if state.shape != (self.n, dims):
            raise ValueError(f"{self.env_id}: state has shape {state.shape}, expected {(self.n, dims)}")
        return state.copy()

    def _action(self, action: np.ndarray, shape: tuple[int, ...]) -> np.ndarray:
        action = np.asarray(action)
        if action.shape != shape:
            raise ValueError(f"{self.env_id}: action has shape {action.shape}, expected {shape}")
        return action
