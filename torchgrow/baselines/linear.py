"""The linear policy of the random-search peers on a Gymnasium body (Mania et al. 2018, ARS; Salimans et al. 2017).

``action = W x + b`` with ``x`` the observation scaled as growth scales it (``obs_norm``:
ARS V2's running statistics, the space's bounds, or none; ``normalise.py``); a Box action
is clipped to its bounds, a Discrete one is the argmax.  ``rollout`` plays a whole
population of policies on the body's Gymnasium vector environment at once (P x episodes
copies, copy j of candidate c at ``c * episodes + j``, reset as ``GymEpisode`` resets
them): one batched matrix product per environment step, nothing per candidate in Python.
A copy stops scoring at its first termination or truncation, as on ``GymBody``.

The peers, their budget and the held-out score: docs/gym.md, Peers.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from torchgrow.baselines.controller import Controller
from torchgrow.bodies.base import Body
from torchgrow.bodies.gym.body import GymBody
from torchgrow.bodies.gym.normalise import RunningStats, scale_bounds, scale_running


def policy_size(body: GymBody) -> int:
    """Genes of one linear policy on ``body``: ``W`` (actions x sensors) and ``b`` (actions)."""
    return body.n_actuators * (body.n_sensors + 1)


def split(genes: torch.Tensor, body: GymBody) -> tuple[torch.Tensor, torch.Tensor]:
    """Flat genes (P, policy_size) as ``W`` (P, actions, sensors) and ``b`` (P, actions)."""
    a, s = body.n_actuators, body.n_sensors
    return genes[:, : a * s].reshape(-1, a, s), genes[:, a * s :]


def _scaled(obs: np.ndarray, body: GymBody, mean: np.ndarray, std: np.ndarray) -> torch.Tensor:
    norm = body.params.obs_norm
    if norm == "running":
        x = scale_running(obs, mean, std)
    elif norm == "bounds":
        x = scale_bounds(obs, body.obs_low, body.obs_high)
    else:
        x = obs
    return torch.from_numpy(x).float()


def rollout(
    genes: torch.Tensor,
    body: GymBody,
    mean: np.ndarray,
    std: np.ndarray,
    stats: RunningStats | None = None,
) -> torch.Tensor:
    """Each policy's return on each of ``body``'s episodes (P, episodes), the policies (P, policy_size) at once.

    ``mean``, ``std``: the frozen running statistics the observations are scaled by (``obs_norm: running``);
    ``stats``: where the live copies' states are gathered for the next fold (None: not gathered).
    """
    w, b = split(genes.detach().float().cpu(), body)
    p, e = len(w), body.episodes
    env, last = body.reset_vector(p * e)
    ended = np.zeros(p * e, dtype=bool)
    returns = np.zeros(p * e)
    if stats is not None:
        stats.observe(last, ~ended)
    for _ in range(body.max_steps):
        x = _scaled(last, body, mean, std).view(p, e, -1)
        y = torch.baddbmm(b[:, None, :], x, w.transpose(1, 2)).reshape(p * e, -1)
        if body.discrete:
            action = (y.argmax(1).numpy() + body.act_start).astype(np.int64)
        else:
            action = np.clip(y.double().numpy(), body.act_low, body.act_high).astype(body.act_dtype)
        obs, reward, terminated, truncated, _ = env.step(action)
        live = ~ended
        returns += np.where(live, np.asarray(reward, dtype=np.float64), 0.0)
        ended |= np.asarray(terminated) | np.asarray(truncated)
        obs = np.asarray(obs, dtype=np.float64)
        last = np.where((live & ~ended)[:, None], obs, last)
        if stats is not None:
            stats.observe(obs, live & ~ended)
        if ended.all():
            break
    return torch.from_numpy(returns).view(p, e)


@dataclass(frozen=True)
class Linear(Controller):
    """One linear policy with the observation statistics it was trained with, scored again on a Gymnasium body."""

    genes: torch.Tensor
    mean: np.ndarray
    std: np.ndarray

    def score(self, body: Body) -> list[float]:
        """Its return on each of ``body``'s episodes (the held-out ones), one episode a reset seed."""
        if not isinstance(body, GymBody):
            raise ValueError(f"a linear policy is scored on body=gym, got body {body.name!r}")
        return [float(r) for r in rollout(self.genes[None], body, self.mean, self.std)[0]]
