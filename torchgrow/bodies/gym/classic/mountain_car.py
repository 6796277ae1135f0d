"""MountainCar-v0 and MountainCarContinuous-v0 (``gymnasium/envs/classic_control/``), n copies in numpy.

The continuous env keeps its state as float64 until its first step and as float32 after it (the env
rounds its state into a float32 array each step); every update below runs in the dtype the env's own
scalars have at that point, so the rounding is the env's.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from torchgrow.bodies.gym.classic.base import ClassicBatch

MIN_POSITION, MAX_POSITION, MAX_SPEED = -1.2, 0.6, 0.07


def _start(rng: np.random.Generator) -> tuple[np.ndarray, ...]:
    return (np.array([rng.uniform(low=-0.6, high=-0.4), 0]),)


class MountainCar(ClassicBatch):
    """MountainCar-v0: push left, none or right (0, 1, 2); reward -1 a step until the car reaches x = 0.5."""

    env_id = "MountainCar-v0"
    FORCE, GRAVITY, GOAL = 0.001, 0.0025, 0.5

    def __init__(self, n: int) -> None:
        super().__init__(n)
        self.state = np.zeros((self.n, 2))

    def draw_start(self, rng: np.random.Generator) -> tuple[np.ndarray, ...]:
        """``[uniform(-0.6, -0.4), 0]``, as ``MountainCarEnv.reset`` without options."""
        return _start(rng)

    def set_state(self, state: np.ndarray) -> np.ndarray:
        """Every copy at ``state`` (n, 2): position, velocity; the observations (n, 2) float32."""
        self.state = self._state(state, 2).astype(np.float64)
        return self.state.astype(np.float32)

    def step(self, action: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        """``MountainCarEnv.step`` for every copy (all in float64, as the env's state stays)."""
        action = self._action(action, (self.n,))
        position, velocity = self.state[:, 0], self.state[:, 1]
        velocity = velocity + ((action - 1) * self.FORCE + np.cos(3 * position) * (-self.GRAVITY))
        velocity = np.clip(velocity, -MAX_SPEED, MAX_SPEED)
        position = np.clip(position + velocity, MIN_POSITION, MAX_POSITION)
        velocity = np.where((position == MIN_POSITION) & (velocity < 0), 0.0, velocity)
        terminated = (position >= self.GOAL) & (velocity >= 0)
        self.state = np.stack([position, velocity], axis=1)
        return self.state.astype(np.float32), np.full(self.n, -1.0), terminated, {}


class MountainCarContinuous(ClassicBatch):
    """MountainCarContinuous-v0: a force in [-1, 1]; reward 100 at x >= 0.45, less 0.1 force^2 every step."""

    env_id = "MountainCarContinuous-v0"
    POWER, GOAL = 0.0015, 0.45

    def __init__(self, n: int) -> None:
        super().__init__(n)
        self.state: np.ndarray = np.zeros((self.n, 2))

    def draw_start(self, rng: np.random.Generator) -> tuple[np.ndarray, ...]:
        """``[uniform(-0.6, -0.4), 0]`` float64, as ``Continuous_MountainCarEnv.reset`` without options."""
        return _start(rng)

    def set_state(self, state: np.ndarray) -> np.ndarray:
        """Every copy at ``state`` (n, 2), kept in its dtype (float64 from a reset); the observations float32."""
        self.state = self._state(state, 2)
        return self.state.astype(np.float32)

    def step(self, action: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        """``Continuous_MountainCarEnv.step`` for every copy, in the dtypes its scalars have.

        The force is float32 where the action lies in [-1, 1] and the env's Python float bound where it
        is clipped; the slope's term is a Python float (``math.cos``), rounded to float32 where it meets
        a float32 force, as NumPy rounds a Python float against a float32.
        """
        a = self._action(action, (self.n, 1))[:, 0]
        position, velocity = self.state[:, 0], self.state[:, 1]
        slope = 0.0025 * np.cos((3 * position).astype(np.float64))
        clipped = (a < -1.0) | (a > 1.0)
        push = np.where(clipped, np.clip(a.astype(np.float64), -1.0, 1.0) * self.POWER - slope, 0.0)
        if a.dtype == np.float32:  # the force's dtype, not the bound's: the difference in float32
            free = a * self.POWER - slope.astype(np.float32)
        else:
            free = a * self.POWER - slope
        velocity = np.where(clipped, velocity + push.astype(velocity.dtype), velocity + free.astype(velocity.dtype))
        velocity = np.clip(velocity, -MAX_SPEED, MAX_SPEED)
        position = position + velocity
        low = position < MIN_POSITION
        position = np.clip(position, MIN_POSITION, MAX_POSITION)
        velocity = np.where((low | (position == MIN_POSITION)) & (velocity < 0), 0, velocity)
        terminated = (position >= self.GOAL) & (velocity >= 0)
        reward = np.where(terminated, 100.0, 0.0) - np.square(a.astype(np.float64)) * 0.1
        self.state = np.stack([position, velocity], axis=1).astype(np.float32)
        return self.state.copy(), reward, terminated, {}
