"""Acrobot-v1 (``gymnasium/envs/classic_control/acrobot.py``, the "book" dynamics), n copies in numpy."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy import cos, pi, sin

from torchgrow.bodies.gym.classic.base import ClassicBatch, scalar_square

DT = 0.2
LINK_LENGTH_1 = 1.0
LINK_MASS_1, LINK_MASS_2 = 1.0, 1.0
LINK_COM_POS_1, LINK_COM_POS_2 = 0.5, 0.5
LINK_MOI = 1.0
MAX_VEL_1, MAX_VEL_2 = 4 * pi, 9 * pi
AVAIL_TORQUE = np.array([-1.0, 0.0, +1])


def dsdt(s_augmented: np.ndarray) -> np.ndarray:
    """The state's derivative (n, 5) of ``s_augmented`` (n, 5: the state and the torque), ``AcrobotEnv._dsdt``."""
    m1, m2, l1 = LINK_MASS_1, LINK_MASS_2, LINK_LENGTH_1
    lc1, lc2, I1, I2 = LINK_COM_POS_1, LINK_COM_POS_2, LINK_MOI, LINK_MOI
    g = 9.8
    a = s_augmented[:, -1]
    theta1, theta2, dtheta1, dtheta2 = s_augmented[:, 0], s_augmented[:, 1], s_augmented[:, 2], s_augmented[:, 3]
    d1 = m1 * lc1**2 + m2 * (l1**2 + lc2**2 + 2 * l1 * lc2 * cos(theta2)) + I1 + I2
    d2 = m2 * (lc2**2 + l1 * lc2 * cos(theta2)) + I2
    phi2 = m2 * lc2 * g * cos(theta1 + theta2 - pi / 2.0)
    phi1 = (
        -m2 * l1 * lc2 * scalar_square(dtheta2) * sin(theta2)
        - 2 * m2 * l1 * lc2 * dtheta2 * dtheta1 * sin(theta2)
        + (m1 * lc1 + m2 * l1) * g * cos(theta1 - pi / 2)
        + phi2
    )
    ddtheta2 = (a + d2 / d1 * phi1 - m2 * l1 * lc2 * scalar_square(dtheta1) * sin(theta2) - phi2) / (
        m2 * lc2**2 + I2 - scalar_square(d2) / d1
    )
    ddtheta1 = -(d2 * ddtheta2 + phi1) / d1
    return np.stack([dtheta1, dtheta2, ddtheta1, ddtheta2, np.zeros_like(a)], axis=1)


def rk4_step(y0: np.ndarray, dt: float) -> np.ndarray:
    """One step of gymnasium's ``rk4`` over ``[0, dt]`` for every copy (n, 5)."""
    dt2 = dt / 2.0
    k1 = dsdt(y0)
    k2 = dsdt(y0 + dt2 * k1)
    k3 = dsdt(y0 + dt2 * k2)
    k4 = dsdt(y0 + dt * k3)
    return y0 + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)


def wrap(x: np.ndarray, m: float, M: float) -> np.ndarray:
    """``x`` wrapped into [m, M] by whole turns, as gymnasium's ``wrap`` loops."""
    diff = M - m
    x = x.copy()
    while (above := x > M).any():
        x[above] = x[above] - diff
    while (below := x < m).any():
        x[below] = x[below] + diff
    return x


class Acrobot(ClassicBatch):
    """Acrobot-v1: torques -1, 0, +1 on the second joint; reward -1 a step until the tip rises a link high."""

    env_id = "Acrobot-v1"

    def __init__(self, n: int) -> None:
        super().__init__(n)
        self.state: np.ndarray = np.zeros((self.n, 4), dtype=np.float32)

    def draw_start(self, rng: np.random.Generator) -> tuple[np.ndarray, ...]:
        """``uniform(-0.1, 0.1, size=4)`` as float32, as ``AcrobotEnv.reset`` without options."""
        return (rng.uniform(low=-0.1, high=0.1, size=(4,)).astype(np.float32),)

    def set_state(self, state: np.ndarray) -> np.ndarray:
        """Every copy at ``state`` (n, 4): the two angles and their velocities; the observations (n, 6) float32."""
        self.state = self._state(state, 4)
        return self._obs()

    def _obs(self) -> np.ndarray:
        s = self.state
        parts = [cos(s[:, 0]), sin(s[:, 0]), cos(s[:, 1]), sin(s[:, 1]), s[:, 2], s[:, 3]]
        return np.stack(parts, axis=1).astype(np.float32)

    def step(self, action: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        """``AcrobotEnv.step`` for every copy: one RK4 step of 0.2 s, angles wrapped, velocities bounded."""
        torque = AVAIL_TORQUE[self._action(action, (self.n,))]
        s_augmented = np.concatenate([self.state, torque[:, None]], axis=1)
        ns = rk4_step(s_augmented, DT)[:, :4]
        ns[:, 0] = wrap(ns[:, 0], -pi, pi)
        ns[:, 1] = wrap(ns[:, 1], -pi, pi)
        ns[:, 2] = np.clip(ns[:, 2], -MAX_VEL_1, MAX_VEL_1)
        ns[:, 3] = np.clip(ns[:, 3], -MAX_VEL_2, MAX_VEL_2)
        self.state = ns
        terminated = -cos(ns[:, 0]) - cos(ns[:, 1] + ns[:, 0]) > 1.0
        return self._obs(), np.where(terminated, 0.0, -1.0), terminated, {}
