"""The vector API ``body=gym`` steps, over torchgrow's own batched envs (``vectorization: batch``).

``GymEpisode`` (``body.py``) drives Gymnasium's sync vector env: ``reset(seed=[...])`` with one seed per copy
and ``step(action)`` -> ``(obs, reward, terminated, truncated, info)``.  ``SeededVector`` gives the same over
a batch of copies stepped together (the MuJoCo locomotion envs on ``mujoco.batch``, the classic-control envs
in numpy): copy i reset with seed s starts from ``gymnasium.utils.seeding.np_random(s)``, the generator
``gymnasium.make(env_id).reset(seed=s)`` gives the env, so it starts where that env starts and then steps as
it does.  Truncation is flagged once ``max_episode_steps`` steps have passed since the reset (the registry's
``TimeLimit``).  There is no autoreset: a copy that ended keeps stepping, and its caller ignores it (as
``GymEpisode`` ignores everything after a copy's first end).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from torchgrow.bodies.gym.classic import CLASSIC


class SeededVector:
    """A batch of copies (``envs``: ``n``, ``draw_start``, ``set_state``, ``step``) with the Gymnasium vector API."""

    def __init__(self, envs: Any) -> None:
        """The vector over ``envs``, whose ``draw_start(rng)`` gives one copy's start as a tuple of arrays."""
        self.envs = envs
        self.num_envs = envs.n
        self.t = 0

    def reset(self, *, seed: Sequence[int]) -> tuple[np.ndarray, dict[str, Any]]:
        """Start copy i as ``gymnasium.make(env_id).reset(seed=seed[i])`` does; the observations (n, obs_dim).

        Beyond the thesis: ``seed`` must give one seed (an int >= 0) per copy; anything else is a ValueError.
        """
        from gymnasium.utils import seeding

        seeds = list(seed) if isinstance(seed, Sequence) and not isinstance(seed, str) else None
        if seeds is None or len(seeds) != self.num_envs or any(not isinstance(s, int | np.integer) for s in seeds):
            raise ValueError(f"seed={seed!r}: expected {self.num_envs} integer reset seeds (one per copy)")
        starts = [self.envs.draw_start(seeding.np_random(int(s))[0]) for s in seeds]  # reset only: one per copy
        self.t = 0
        return self.envs.set_state(*(np.stack(part) for part in zip(*starts, strict=True))), {}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        """One step of every copy: ``(obs, reward, terminated, truncated, info)``, each batch-first (beyond the thesis).

        ``truncated`` is True for every copy once ``max_episode_steps`` steps have passed since ``reset``.
        """
        obs, reward, terminated, info = self.envs.step(action)
        self.t += 1
        limit = self.envs.max_episode_steps
        truncated = np.full(self.num_envs, limit is not None and self.t >= limit)
        return obs, reward, terminated, truncated, info

    def close(self) -> None:
        """Nothing to release: the batch is freed with the object."""


def batched_vector(env_id: str, n: int) -> SeededVector:
    """``n`` copies of ``env_id`` behind the vector API: numpy for the classic-control ids, else ``mujoco.batch``."""
    if env_id in CLASSIC:
        return SeededVector(CLASSIC[env_id](n))
    from torchgrow.bodies.gym.locomotion.batched import BatchedLocomotion  # imports MuJoCo

    return SeededVector(BatchedLocomotion(env_id, n))
