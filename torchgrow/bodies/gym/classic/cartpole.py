"""CartPole-v1 (``gymnasium/envs/classic_control/cartpole.py``), n copies in numpy."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from torchgrow.bodies.gym.classic.base import ClassicBatch

GRAVITY, MASSCART, MASSPOLE = 9.8, 1.0, 0.1
TOTAL_MASS = MASSPOLE + MASSCART
LENGTH = 0.5  # half the pole's length
POLEMASS_LENGTH = MASSPOLE * LENGTH
FORCE_MAG, TAU = 10.0, 0.02
THETA_THRESHOLD = 12 * 2 * math.pi / 360
X_THRESHOLD = 2.4


class CartPole(ClassicBatch):
    """CartPole-v1 with its Euler integrator and its reward of 1 a step up to and including the first fall."""

    env_id = "CartPole-v1"

    def __init__(self, n: int) -> None:
        super().__init__(n)
        self.state = np.zeros((self.n, 4))
        self.fallen = np.zeros(self.n, dtype=bool)

    def draw_start(self, rng: np.random.Generator) -> tuple[np.ndarray, ...]:
        """``uniform(-0.05, 0.05, size=4)``, as ``CartPoleEnv.reset`` without options."""
        return (rng.uniform(low=-0.05, high=0.05, size=(4,)),)

    def set_state(self, state: np.ndarray) -> np.ndarray:
        """Every copy at ``state`` (n, 4): x, x_dot, theta, theta_dot; the observations (n, 4) float32."""
        self.state = self._state(state, 4).astype(np.float64)
        self.fallen = np.zeros(self.n, dtype=bool)
        return self.state.astype(np.float32)

    def step(self, action: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        """``CartPoleEnv.step`` for every copy (actions 0 push left, 1 right); after a fall the reward is 0."""
        action = self._action(action, (self.n,))
        x, x_dot, theta, theta_dot = self.state.T
        force = np.where(action == 1, FORCE_MAG, -FORCE_MAG)
        costheta, sintheta = np.cos(theta), np.sin(theta)
        temp = (force + POLEMASS_LENGTH * np.square(theta_dot) * sintheta) / TOTAL_MASS
        thetaacc = (GRAVITY * sintheta - costheta * temp) / (
            LENGTH * (4.0 / 3.0 - MASSPOLE * np.square(costheta) / TOTAL_MASS)
        )
        xacc = temp - POLEMASS_LENGTH * thetaacc * costheta / TOTAL_MASS
        x = x + TAU * x_dot
        x_dot = x_dot + TAU * xacc
        theta = theta + TAU * theta_dot
        theta_dot = theta_dot + TAU * thetaacc
        self.state = np.stack([x, x_dot, theta, theta_dot], axis=1)
        terminated = (x < -X_THRESHOLD) | (x > X_THRESHOLD) | (theta < -THETA_THRESHOLD) | (theta > THETA_THRESHOLD)
        reward = np.where(~terminated | ~self.fallen, 1.0, 0.0)
        self.fallen |= terminated
        return self.state.astype(np.float32), reward, terminated, {}
