"""Pendulum-v1 (``gymnasium/envs/classic_control/pendulum.py``), n copies in numpy."""

from __future__ import annotations

from typing import Any

import numpy as np

from torchgrow.bodies.gym.classic.base import ClassicBatch, scalar_square

G, M, L, DT = 10.0, 1.0, 1.0, 0.05
"""The env's defaults: gravity, mass, length, seconds a step."""
MAX_SPEED, MAX_TORQUE = 8, 2.0


def angle_normalize(x: np.ndarray) -> np.ndarray:
    """The angle in [-pi, pi), as gymnasium's ``angle_normalize``."""
    return ((x + np.pi) % (2 * np.pi)) - np.pi


class Pendulum(ClassicBatch):
    """Pendulum-v1: the state (theta, theta_dot) float64, the torque float32 as the action space gives it."""

    env_id = "Pendulum-v1"

    def __init__(self, n: int) -> None:
        super().__init__(n)
        self.state = np.zeros((self.n, 2))

    def draw_start(self, rng: np.random.Generator) -> tuple[np.ndarray, ...]:
        """``uniform([-pi, -1], [pi, 1])``, as ``PendulumEnv.reset`` without options."""
        high = np.array([np.pi, 1.0])
        return (rng.uniform(low=-high, high=high),)

    def set_state(self, state: np.ndarray) -> np.ndarray:
        """Every copy at ``state`` (n, 2); the observations ``(cos, sin, theta_dot)`` (n, 3) float32."""
        self.state = self._state(state, 2)
        return self._obs()

    def _obs(self) -> np.ndarray:
        th, thdot = self.state[:, 0], self.state[:, 1]
        return np.stack([np.cos(th), np.sin(th), thdot], axis=1).astype(np.float32)

    def step(self, action: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        """``PendulumEnv.step`` for every copy: the cost in its dtypes (the torque's term in float32)."""
        u = np.clip(self._action(action, (self.n, 1)), -MAX_TORQUE, MAX_TORQUE)[:, 0]
        th, thdot = self.state[:, 0], self.state[:, 1]
        costs = scalar_square(angle_normalize(th)) + 0.1 * scalar_square(thdot) + 0.001 * scalar_square(u)
        newthdot = thdot + (3 * G / (2 * L) * np.sin(th) + 3.0 / (M * L**2) * u) * DT
        newthdot = np.clip(newthdot, -MAX_SPEED, MAX_SPEED)
        newth = th + newthdot * DT
        self.state = np.stack([newth, newthdot], axis=1)
        return self._obs(), -costs, np.zeros(self.n, dtype=bool), {}
