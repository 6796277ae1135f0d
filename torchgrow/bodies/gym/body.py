"""``body=gym``: any Gymnasium environment with a Box observation and a Box or Discrete action (5.4, 5.5).

The population is one Gymnasium vector environment of P x ``episodes`` copies,
stepped closed loop: the network hears the scaled observation (``normalise.py``)
for ``ticks`` network steps, its spikes are decoded into one action
(``decode.py``), and the environment steps.  Fitness is the undiscounted return,
the mean over ``episodes`` episodes whose reset seeds ``vary`` draws once a
generation; a finished copy is done (``Episode.done``).  The loop, seeds, done
copies and every option: docs/gym.md.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
import torch

from torchgrow.bodies.base import Episode, Rollout, Stateful
from torchgrow.bodies.gym.classic import CLASSIC
from torchgrow.bodies.gym.decode import CounterDecoder, RateDecoder, WinnerDecoder
from torchgrow.bodies.gym.normalise import RunningStats, scale_bounds, scale_running
from torchgrow.bodies.gym.params import GROWTH_SEEDS, GymParams
from torchgrow.bodies.present import fitness_name

LOCOMOTION_IDS = ("Swimmer-v5", "Hopper-v5", "HalfCheetah-v5", "Walker2d-v5", "Ant-v5")
"""The MuJoCo ids ``vectorization: batch`` serves (``locomotion.ENV_IDS``, without importing MuJoCo)."""
BATCHED_IDS = LOCOMOTION_IDS + tuple(CLASSIC)
"""Every id ``vectorization: batch`` serves: the locomotion envs on ``mujoco.batch``, classic control in numpy."""

NEEDS = "body=gym needs Gymnasium: pip install -e '.[gym]'"


def _gymnasium() -> Any:
    import gymnasium

    return gymnasium


def resolve_vectorization(mode: str, env_id: str) -> str:
    """The vectorization ``mode`` means for ``env_id``: ``auto`` is ``batch`` for an id reproduced, else ``sync``.

    Beyond the thesis.  ``batch`` on any other id is refused in one line naming the ids it serves.
    """
    if mode == "auto":
        return "batch" if env_id in BATCHED_IDS else "sync"
    if mode == "batch" and env_id not in BATCHED_IDS:
        raise ValueError(
            f"vectorization=batch: {env_id} is not an env torchgrow reproduces in a batch; "
            f"expected one of {', '.join(BATCHED_IDS)} (or vectorization sync or auto)"
        )
    return mode


def _space(space: Any) -> str:
    return f"{type(space).__name__}{getattr(space, 'shape', '') or ''}"


@dataclass
class _Latest:
    """What every copy of one body shares: the running statistics and the params of the last draw."""

    stats: RunningStats
    params: GymParams


class GymBody(Stateful):
    """A Gymnasium environment as a stepwise body: observations in, spikes decoded into actions out (5.4)."""

    name = "gym"
    stepwise = True

    def __init__(self, params: GymParams | None = None, **kwargs: Any) -> None:
        """The body of ``params`` (or of the keyword arguments); a space it cannot drive is refused in one line."""
        if params is not None and kwargs:
            raise TypeError(f"body {self.name!r}: give its params or its keyword arguments, not both")
        p = params if params is not None else GymParams(**kwargs)
        try:
            gym = _gymnasium()
        except ImportError:
            raise ValueError(NEEDS) from None
        try:
            spec = gym.spec(p.env_id)
        except gym.error.Error as err:
            first = str(err).splitlines()[0] if str(err) else type(err).__name__
            raise ValueError(f"env_id={p.env_id!r}: no such Gymnasium environment ({first})") from None
        env = gym.make(p.env_id)
        obs_space, act_space = env.observation_space, env.action_space
        env.close()
        box = gym.spaces.Box
        if not isinstance(obs_space, box) or len(obs_space.shape) != 1:
            raise ValueError(
                f"env_id={p.env_id!r}: observation space {_space(obs_space)}; "
                "expected a flat Box (one value per sensor)"
            )
        self.obs_low = obs_space.low.astype(np.float64)
        self.obs_high = obs_space.high.astype(np.float64)
        if p.obs_norm == "bounds" and not (np.isfinite(self.obs_low).all() and np.isfinite(self.obs_high).all()):
            bad = [i for i in range(len(self.obs_low)) if not np.isfinite([self.obs_low[i], self.obs_high[i]]).all()]
            raise ValueError(
                f"obs_norm=bounds: {p.env_id}'s observation bounds are infinite in dimensions {bad}; "
                "expected finite bounds (use obs_norm=running)"
            )
        if isinstance(act_space, gym.spaces.Discrete):
            self.discrete, self.act_start = True, int(act_space.start)
            self.n_actuators = int(act_space.n)
        elif isinstance(act_space, box) and len(act_space.shape) == 1:
            self.discrete, self.act_start = False, 0
            self.act_low, self.act_high = act_space.low.astype(np.float64), act_space.high.astype(np.float64)
            self.act_dtype = act_space.dtype
            if not (np.isfinite(self.act_low).all() and np.isfinite(self.act_high).all()):
                raise ValueError(f"env_id={p.env_id!r}: action bounds are infinite; expected a Box with finite bounds")
            self.n_actuators = int(act_space.shape[0])
        else:
            raise ValueError(f"env_id={p.env_id!r}: action space {_space(act_space)}; expected Discrete or a flat Box")
        limit = spec.max_episode_steps
        if p.max_steps is None and limit is None:
            raise ValueError(f"max_steps=null: {p.env_id} has no max_episode_steps; expected max_steps set")
        if p.max_steps is not None and limit is not None and p.max_steps > limit:
            raise ValueError(f"max_steps={p.max_steps}: expected at most {p.env_id}'s own limit, {limit}")
        if p.obs_mean is not None and len(p.obs_mean) != obs_space.shape[0]:
            raise ValueError(f"obs_mean: {len(p.obs_mean)} values; expected {obs_space.shape[0]} (one per sensor)")
        self.max_steps = int(p.max_steps if p.max_steps is not None else limit)
        self.env_id, self.ticks = p.env_id, p.ticks
        self.n_sensors = int(obs_space.shape[0])
        self.steps = self.max_steps * self.ticks
        self.episodes = p.episodes
        if p.vectorization == "vector_entry_point" and spec.vector_entry_point is None:
            raise ValueError(f"vectorization=vector_entry_point: {p.env_id} has none; expected sync")
        p = replace(p, vectorization=resolve_vectorization(p.vectorization, p.env_id))
        self.mode = p.vectorization
        self._initial = p
        self._latest = _Latest(RunningStats(self.n_sensors), p)
        self._own: GymParams | None = None  # a drawn copy's params, frozen for its generation
        self._growth = False  # a copy ``vary`` drew: growth scores it, so its states count in the statistics
        self._envs: dict[int, Any] = {}

    # --- the params as of now: a drawn copy's own, else the last draw's (what the network file records) ---

    @property  # type: ignore[override]
    def params(self) -> GymParams:
        """A drawn copy's params (its seeds and statistics); the body's own: those of the last draw."""
        return self._own if self._own is not None else self._latest.params

    @params.setter
    def params(self, value: GymParams) -> None:
        self._own = value

    def vary(self, generator: torch.Generator) -> GymBody:
        """The body of the next generation: ``episodes`` reset seeds drawn from ``generator``, statistics folded.

        Once a generation (5.5): the states gathered while the last generation was scored are folded
        into the running statistics, which stay frozen in the copy returned; the seeds are the same for
        every candidate.  The seeds lie below ``GROWTH_SEEDS``; the held-out ones above.
        """
        drawn = torch.randint(0, GROWTH_SEEDS, (self.episodes,), generator=generator, device=generator.device)
        seeds = tuple(int(s) for s in drawn.tolist())
        latest = self._latest
        p = replace(latest.params, seeds=seeds)
        if p.obs_norm == "running":
            latest.stats.fold()
            if latest.stats.count:
                mean, std = latest.stats.mean_std()
                p = replace(p, obs_mean=tuple(mean.tolist()), obs_std=tuple(std.tolist()))
        latest.params = p
        body = copy.copy(self)
        body._own, body._growth = p, True
        return body

    def state_dict(self) -> dict[str, Any]:
        """The running statistics and the last draw's seeds and scaling, for the run's checkpoint."""
        p = self._latest.params
        return {
            "stats": self._latest.stats.state_dict(),
            "seeds": None if p.seeds is None else list(p.seeds),
            "obs_mean": None if p.obs_mean is None else list(p.obs_mean),
            "obs_std": None if p.obs_std is None else list(p.obs_std),
        }

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """The state ``state_dict`` gave (a resumed run); an empty dict: the body as built (a fresh run)."""
        self._latest.stats.load_state_dict(state.get("stats", {}))
        if not state:
            self._latest.params = self._initial
            return
        self._latest.params = replace(
            self._initial, seeds=state["seeds"], obs_mean=state["obs_mean"], obs_std=state["obs_std"]
        )

    def with_seeds(self, seeds: tuple[int, ...]) -> GymBody:
        """A copy scored on the reset seeds ``seeds`` (one episode each: the held-out score), ``sync`` or ``batch``.

        Both reset copy i with its own seed, so each episode is exactly ``gymnasium.make``'s.
        """
        seeds = tuple(int(s) for s in seeds)
        body = copy.copy(self)
        body._own = replace(self.params, episodes=len(seeds), seeds=seeds)
        mode = "batch" if self.mode == "batch" else "sync"
        body.episodes, body.mode, body._envs, body._growth = len(seeds), mode, {}, False
        return body

    def __getstate__(self) -> dict:
        state = dict(self.__dict__)
        state["_envs"] = {}
        return state

    def vector(self, batch: int) -> Any:
        """The body's Gymnasium vector environment of ``batch`` copies (built once per batch size)."""
        if batch not in self._envs:
            if self.mode == "batch":
                from torchgrow.bodies.gym.vector import batched_vector

                self._envs[batch] = batched_vector(self.env_id, batch)
            else:
                self._envs[batch] = _gymnasium().make_vec(self.env_id, num_envs=batch, vectorization_mode=self.mode)
        return self._envs[batch]

    def reset_vector(self, batch: int) -> tuple[Any, np.ndarray]:
        """The vector of ``batch`` copies, reset: copy i with seed ``i % episodes`` of the body's seeds (5.5).

        ``sync`` and ``batch`` take a seed per copy; the env's own vector (``vector_entry_point``) takes one
        seed for the whole vector, the first, and draws every copy's start from it. Returns (env, obs).
        """
        env, seeds = self.vector(batch), self.params.reset_seeds
        if self.mode in ("sync", "batch"):
            obs, _ = env.reset(seed=[seeds[i % len(seeds)] for i in range(batch)])
        else:
            obs, _ = env.reset(seed=seeds[0])
        return env, np.asarray(obs, dtype=np.float64)

    # --- the Body protocol ---

    @property
    def max_fitness(self) -> float | None:
        """``max_return``: the best return a candidate can reach, or None where not given."""
        return self.params.max_return

    def start(self, batch: int, *, device: torch.device, dtype: torch.dtype) -> GymEpisode:
        """A new episode of ``batch`` copies, reset with the body's seeds (copy i: seed ``i % episodes``)."""
        return GymEpisode(self, batch, device=device, dtype=dtype)

    def describe(self) -> dict:
        """Body description: the environment, its spaces' sizes, the decoding and the scaling."""
        p = self.params
        return {
            **super().describe(),
            "env_id": self.env_id,
            "action": "discrete" if self.discrete else "box",
            "decode": "winner" if self.discrete else p.decode,
            "ticks": self.ticks,
            "obs_norm": p.obs_norm,
            "episodes": self.episodes,
            "max_steps": self.max_steps,
            "vectorization": self.mode,
            "seeds": list(p.reset_seeds),
        }


class GymEpisode(Episode):
    """One closed-loop episode of P copies of a Gymnasium environment (``GymBody``)."""

    def __init__(self, body: GymBody, batch: int, *, device: torch.device, dtype: torch.dtype) -> None:
        self.body, self.device, self.dtype = body, device, dtype
        p = body.params
        self.p = p
        self.collect = body._growth and p.obs_norm == "running"
        self.mean = np.array(p.obs_mean) if p.obs_mean is not None else np.zeros(body.n_sensors)
        self.std = np.array(p.obs_std) if p.obs_std is not None else np.ones(body.n_sensors)
        if body.discrete:
            self.decoder: Any = WinnerDecoder(batch, body.n_actuators)
        elif p.decode == "counter":
            self.decoder = CounterDecoder(batch, body.act_low, body.act_high, p.positions)
        else:
            self.decoder = RateDecoder(batch, body.act_low, body.act_high, p.window)
        self.env, obs = body.reset_vector(batch)
        self.returns = np.zeros(batch)
        self.ended = np.zeros(batch, dtype=bool)
        self.lengths = np.zeros(batch, dtype=np.int64)
        self.tick, self.t = 0, 0
        self.actions: list[np.ndarray] = []
        self.last = obs
        self._hear(self.last, np.ones(batch, dtype=bool))
        self.done = torch.zeros(batch, dtype=torch.bool)

    def _hear(self, obs: np.ndarray, live: np.ndarray) -> None:
        """The sensors of the observations ``obs`` (P, n); the live copies' states are gathered (``running``)."""
        self.last = np.where(live[:, None], obs, self.last)
        if self.collect:
            self.body._latest.stats.observe(obs, live)
        norm = self.p.obs_norm
        if norm == "running":
            x = scale_running(self.last, self.mean, self.std)
        elif norm == "bounds":
            x = scale_bounds(self.last, self.body.obs_low, self.body.obs_high)
        else:
            x = self.last
        self.sensors = torch.from_numpy(x).to(self.device, self.dtype)

    def step(self, fire: torch.Tensor) -> torch.Tensor | None:
        """One network step's spikes (P, n_actuators) bool; every ``ticks``-th, the environment steps."""
        body = self.body
        self.decoder.push(fire.detach().to("cpu").numpy())
        self.tick += 1
        if self.tick < body.ticks:
            return self.sensors
        self.tick = 0
        chosen = self.decoder.action()
        if body.discrete:
            action = (chosen + body.act_start).astype(np.int64)
            self.actions.append(chosen[:, None].astype(np.float32))
        else:
            action = chosen.astype(body.act_dtype)
            self.actions.append(chosen.astype(np.float32))
        obs, reward, terminated, truncated, _ = self.env.step(action)
        live = ~self.ended
        self.returns += np.where(live, np.asarray(reward, dtype=np.float64), 0.0)
        self.lengths += live
        self.t += 1
        ends = np.asarray(terminated) | np.asarray(truncated) | (self.t >= body.max_steps)
        self.ended |= ends
        self._hear(np.asarray(obs, dtype=np.float64), live & ~ends)
        self.done = torch.from_numpy(self.ended.copy())
        return self.sensors

    def finish(self) -> Rollout:
        """Fitness (P,): each copy's return up to its first end; positions (T, P, dims): the actions taken."""
        batch = len(self.returns)
        dims = 1 if self.body.discrete else self.body.n_actuators
        acts = np.stack(self.actions) if self.actions else np.zeros((0, batch, dims), dtype=np.float32)
        return Rollout(
            torch.from_numpy(self.returns.astype(np.float32)).to(self.device),
            torch.from_numpy(acts).to(self.device),
            extras={"length": torch.from_numpy(self.lengths).to(self.device)},
        )


class GymLocomotion(GymBody):
    """``body=gym`` on one of the five MuJoCo v5 locomotion envs: a GymBody with a scene to film (5.4).

    Beyond the thesis: only its class differs, so that ``bodies.present.body_film`` dispatches on it
    (``torchgrow/bodies/gym/film.py``); the classic-control bodies stay without a filmstrip.
    """


@fitness_name.register(GymBody)
def _return(body: GymBody) -> str:
    return "return"  # the undiscounted return, mean over the episodes


def gym_body(params: GymParams | None = None, **kwargs: Any) -> GymBody:
    """The body ``body=gym`` builds: a ``GymLocomotion`` for the MuJoCo v5 locomotion ids, else a ``GymBody``."""
    env_id = params.env_id if params is not None else kwargs.get("env_id")
    cls = GymLocomotion if env_id in LOCOMOTION_IDS else GymBody
    return cls(params, **kwargs)
