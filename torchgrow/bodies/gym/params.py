"""``body=gym``: a Gymnasium environment as a stepwise body, its params, defaults and checks (5.4, 5.5).

One place: the Hydra schema of ``body=gym`` is derived from ``GymParams``
(``torchgrow.config.schema``), ``conf/body/gym.yaml`` sets only its name, and the
body is built from it (``GymBody``).  What needs Gymnasium itself (the id, the
spaces) is checked when the body is built (``body.py``); these are the checks of
the values alone.  docs/gym.md describes every option.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

OBS_NORMS = ("running", "bounds", "none")
"""How observations are scaled before the sensor weights: ARS' running statistics, the space's bounds, or not."""

DECODES = ("counter", "rate")
"""How a Box action is read from its output's spikes: the thesis' pulse counter (5.4) or a spike rate."""

VECTORIZATIONS = ("auto", "sync", "vector_entry_point", "batch")
"""How the batch is built: ``auto`` (``batch`` for the MuJoCo v5 locomotion ids, else ``sync``), Gymnasium's sync
vector (a seed per copy), the env's own vector entry point (faster), or ``mujoco.batch`` (``vector.py``)."""

GROWTH_SEEDS = 2**30
"""Episode reset seeds drawn in growth lie in [0, 2**30); the held-out ones (``held_out_seeds``) above."""


def _whole(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def held_out_seeds(episodes: int, seed: int = 0) -> tuple[int, ...]:
    """``episodes`` reset seeds never drawn in growth (growth draws below ``GROWTH_SEEDS``), block ``seed``."""
    if not _whole(episodes) or episodes < 1 or not _whole(seed) or seed < 0:
        raise ValueError(f"held-out episodes={episodes!r}, seed={seed!r}: expected integers >= 1 and >= 0")
    start = GROWTH_SEEDS + seed * episodes
    return tuple(range(start, start + episodes))


@dataclass(frozen=True)
class GymParams:
    """A Gymnasium environment with a Box observation and a Box or Discrete action, stepped closed loop."""

    env_id: str = ""
    """The Gymnasium id (``CartPole-v1``); required."""
    episodes: int = 1
    """Episodes (reset seeds) that score one candidate; its fitness is their mean return (5.5)."""
    ticks: int = 1
    """Network steps per environment step: the observation is held and the outputs' spikes are read over them."""
    obs_norm: str = "running"
    """``running`` (mean and std of the states visited, updated once a generation), ``bounds``, ``none``."""
    decode: str = "counter"
    """Box actions: ``counter`` (the pulse actuator of ``positions`` positions) or ``rate`` (spikes over ``window``)."""
    window: int = 10
    """``rate``: the network steps over which an output's spikes are counted."""
    positions: int = 20
    """``counter``: the counter's positions, 0 at the action's low bound to ``positions`` at its high."""
    max_steps: int | None = None
    """Environment steps an episode lasts at most; None: the env spec's ``max_episode_steps``."""
    max_return: float | None = None
    """The best return a candidate can reach (CartPole-v1: 500): growth stops there; None: unknown."""
    vectorization: str = "auto"
    """``sync``: copy i reset with its own seed (every candidate on the same episodes; a replay is exact);
    ``vector_entry_point``: the env's own vector (CartPole's: 20x faster), one seed for the whole vector;
    ``batch``: the five MuJoCo v5 locomotion envs on ``mujoco.batch``, a seed per copy as ``sync`` (exact);
    ``auto``: ``batch`` where it applies, else ``sync`` (the body records the mode it resolved)."""
    seeds: tuple[int, ...] | None = field(default=None, metadata={"config": False})
    """The reset seeds of the episodes scored, one per episode (drawn by ``vary``); None: 0, 1, ...  Not a key."""
    obs_mean: tuple[float, ...] | None = field(default=None, metadata={"config": False})
    """``running``: the observation means the body scales by (as of the last generation); not a config key."""
    obs_std: tuple[float, ...] | None = field(default=None, metadata={"config": False})
    """``running``: the observation standard deviations, as ``obs_mean``; not a config key."""

    def __post_init__(self) -> None:
        if not isinstance(self.env_id, str) or not self.env_id:
            raise ValueError(f"env_id={self.env_id!r}: expected a Gymnasium environment id, e.g. CartPole-v1")
        for name, low in (("episodes", 1), ("ticks", 1), ("window", 1), ("positions", 1)):
            value = getattr(self, name)
            if not _whole(value) or value < low:
                raise ValueError(f"{name}={value!r}: expected an integer >= {low}")
        if self.max_steps is not None and (not _whole(self.max_steps) or self.max_steps < 1):
            raise ValueError(f"max_steps={self.max_steps!r}: expected an integer >= 1 or null (the env's own limit)")
        for name, allowed in (("obs_norm", OBS_NORMS), ("decode", DECODES), ("vectorization", VECTORIZATIONS)):
            if getattr(self, name) not in allowed:
                raise ValueError(f"{name}={getattr(self, name)!r}: expected one of {', '.join(allowed)}")
        if self.max_return is not None:
            object.__setattr__(self, "max_return", float(self.max_return))
        if self.seeds is not None:
            seeds = tuple(int(s) for s in self.seeds)
            if len(seeds) != self.episodes or any(s < 0 for s in seeds):
                raise ValueError(f"seeds={list(seeds)}: expected {self.episodes} reset seeds >= 0 (one per episode)")
            object.__setattr__(self, "seeds", seeds)
        if (self.obs_mean is None) != (self.obs_std is None):
            raise ValueError("obs_mean and obs_std: expected both or neither (the running statistics)")
        if self.obs_mean is not None:
            mean, std = tuple(float(v) for v in self.obs_mean), tuple(float(v) for v in self.obs_std)
            if self.obs_norm != "running" or len(mean) != len(std) or any(not s > 0 for s in std):
                raise ValueError(f"obs_mean/obs_std: expected equal lengths, std > 0, obs_norm=running; got {std}")
            object.__setattr__(self, "obs_mean", mean)
            object.__setattr__(self, "obs_std", std)

    @property
    def reset_seeds(self) -> tuple[int, ...]:
        """The reset seed of each episode: ``seeds``, else 0 .. episodes - 1."""
        return self.seeds if self.seeds is not None else tuple(range(self.episodes))
