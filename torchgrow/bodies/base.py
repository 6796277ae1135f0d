"""The batched body protocol every robot and environment follows (thesis 5.4, 5.5).

The thesis' controllers are open loop: the gait networks are self-oscillating
(6.5: "generating an output without an input signal") and the vision and switch
inputs are fixed patterns, not read back from the body.  A body therefore gives
its sensor inputs for a whole evaluation up front and scores the whole sequence
of actuator commands at once:

* ``sensor_inputs(batch)`` -> (T, P, n_sensors) tensor, or None without sensors;
* ``rollout(fire)`` with ``fire`` a bool (T, P, n_actuators) tensor (True = the
  output fired, 5.4) -> ``Rollout(fitness (P,), positions (T, P, n_joints))``;
* ``max_fitness``: the largest fitness the body allows over ``steps`` steps.

Every tensor is batch first after the time dimension; P copies are independent.

Two optional traits, both off for the legged bodies:

* ``n_patterns`` K > 0: every candidate is evaluated on K input patterns, each an
  independent evaluation with fresh state (8.2's visual patterns, 7.5's switch
  positions).  The patterns are one more batch dimension: sensors are
  (T, P, K, n_sensors), commands (T, P, K, n_actuators).
* ``sweep``: within a time step the modules are updated one after another in the
  order signals flow (``ModularNetwork.sweep_order``), each hearing the current
  output of the modules updated before it, instead of all neurons at once.  A
  1-step evaluation (8.2) needs it: synchronously, only the module that hears
  the sensors could reach the outputs within the step.

Closed-loop bodies (``stepwise``, the physics bodies of ``torchgrow.bodies.mujoco``)
are stepped instead: ``start(batch)`` gives an ``Episode`` whose ``sensors``
(P, n_sensors) the network hears at its first step; then the engine alternates
one batched network step and ``Episode.step(fire)`` (P, n_actuators) bool, which
advances the body and returns the sensors of the next step, and
``Episode.finish()`` gives the ``Rollout``.  ``Episode.done`` (P,) marks the
copies whose episode has ended: they stop scoring, and the engine stops once
all are done.  ``rollout(fire)`` of such a body (the base class's) plays a
whole command sequence through an episode, open loop.

A body may also change with the growth of a stage (``for_module``: 8.2's patterns
are presented one more per module) or be built on the networks of earlier
stages (``parts`` and ``bind``: 8.3's integration).
"""

from __future__ import annotations

import dataclasses
from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import torch


@dataclass(frozen=True)
class Rollout:
    """What a body made of a command sequence: fitness (P,) and joint positions (T, P, J).

    A body with patterns may give positions with the pattern dimension, (T, P, K, J).
    ``extras``: per-candidate measurements a body adds (a physics body's
    ``flipped`` and ``speed``), each (P,).
    """

    fitness: torch.Tensor
    positions: torch.Tensor
    extras: dict[str, torch.Tensor] = field(default_factory=dict)


@dataclass(frozen=True)
class Part:
    """A frozen network of an earlier stage as a body built on it uses it (8.3's integration, ``Body.bind``).

    ``play(body, steps)``: with a body, the positions (T, [K,] J) of the network's one
    simulation on it; with None, the outputs it fires (T, n_outputs) bool running
    free for ``steps`` steps.  ``record``: the network as its file records it, for
    the settings of a body built on it.  ``network`` is the network itself.
    ``torchgrow.growth.parts`` makes parts; the bodies never call the engine.
    """

    network: Any
    n_sensors: int
    n_outputs: int
    play: Callable[[Body | None, int], torch.Tensor]
    record: dict[str, Any]


class Episode(ABC):
    """One closed-loop evaluation of P copies of a stepwise body (``Body.start``)."""

    sensors: torch.Tensor | None
    """The sensor values (P, n_sensors) the network hears at its next step, or None."""

    done: torch.Tensor | None = None
    """(P,) bool, the copies whose episode has ended (a fall, a goal, a time limit), or None: none ends early.

    A finished copy stops scoring: the episode ignores its later commands.  The engine stops stepping
    once every copy is done; the outputs of the steps not run are the neurons' rest output.
    """

    @abstractmethod
    def step(self, fire: torch.Tensor) -> torch.Tensor | None:
        """Apply one step's commands (P, n_actuators) bool; return the next step's sensors."""

    @abstractmethod
    def finish(self) -> Rollout:
        """The episode's fitness, joint positions and extras."""


def pool_episodes(roll: Rollout, episodes: int) -> Rollout:
    """One candidate's ``episodes`` copies (interleaved: copy j of candidate c at ``c * episodes + j``) pooled.

    Fitness is the mean over the copies; the positions and extras are those of each candidate's first
    copy, and ``extras["episode_fitness"]`` holds every copy's fitness, (P, episodes).
    """
    if episodes == 1:
        return roll
    per = roll.fitness.view(-1, episodes)
    extras = {k: v[::episodes] for k, v in roll.extras.items()}
    extras["episode_fitness"] = per
    return Rollout(per.mean(1), roll.positions[:, ::episodes], extras=extras)


class Body(ABC):
    """A batched robot body and its environment (thesis 5.4, 5.5)."""

    name: str = "body"
    n_actuators: int = 0
    n_sensors: int = 0
    steps: int = 500
    n_patterns: int = 0
    sweep: bool = False
    parts: tuple[str, ...] = ()
    stepwise: bool = False
    legs: tuple[str, ...] = ()
    groups: tuple[tuple[str, ...], ...] = ()
    """The gait groups, legs that move in phase (5.4, 6.3): the leg traces' colours; none by default."""
    lift_pulse: int = 1
    """Bodies whose legs have a lift joint: the output level that lifts a foot (1 fired, 0 silent, 7.3)."""
    seconds_per_step: float | None = None
    """Simulated seconds per step for a body with a clock (physics), None for the step-counting bodies."""
    params: Any = None
    """The dataclass of the body's settings, for a body registered with one (``register_body``): it rebuilds it."""
    episodes: int = 1
    """Episodes that score one candidate (copies of the body in different environments, 5.5); fitness is their mean."""

    def vary(self, generator: torch.Generator) -> Body:
        """The body whose environments score the next generation, drawn from the run's generator (5.5).

        The default is the body itself, drawing nothing: one fixed environment.  A body on rough ground
        returns a copy on ``episodes`` new terrains, the same for every candidate of the generation.
        """
        return self

    def state_dict(self) -> dict[str, Any]:
        """What the body carries from generation to generation (``vary``), for the run's checkpoint; none by default.

        A body whose next generation depends on the states it visited (``body=gym``'s running observation
        statistics) returns them as plain data, so that a resumed run continues to the same bytes.
        """
        return {}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Take back what ``state_dict`` gave (a resumed run); an empty dict: the body as built (a fresh run)."""
        if state:
            raise ValueError(f"body {self.name!r} carries nothing across generations; got state {sorted(state)}")

    def sensor_inputs(self, batch: int, *, device: torch.device, dtype: torch.dtype) -> torch.Tensor | None:
        """Sensor values (T, P, n_sensors) over the evaluation, or None without sensors."""
        return None

    def rollout(self, fire: torch.Tensor) -> Rollout:
        """Score the commands ``fire`` (T, P, n_actuators) bool of P independent copies.

        An open-loop body implements it.  A stepwise body's default plays the commands open loop
        through an episode, once per environment (``episodes``, pooled), until every copy is done.
        """
        if not self.stepwise:
            raise NotImplementedError(f"body {self.name!r} implements neither rollout nor start")
        k = self.episodes
        fire = fire if k == 1 else fire.repeat_interleave(k, 1)
        steps, batch, _ = fire.shape
        ep = self.start(batch, device=fire.device, dtype=torch.float32)
        for t in range(steps):
            ep.step(fire[t])
            if ep.done is not None and bool(ep.done.all()):
                break
        return pool_episodes(ep.finish(), k)

    @property
    @abstractmethod
    def max_fitness(self) -> float | None:
        """The theoretical maximum fitness over ``steps`` steps, or None where none is known (physics)."""

    def start(self, batch: int, *, device: torch.device, dtype: torch.dtype) -> Episode:
        """A closed-loop episode of ``batch`` copies (``stepwise`` bodies only)."""
        raise NotImplementedError(f"body {self.name!r} is open loop: it has no step-wise episode")

    def leg_range(self) -> tuple[int, int] | None:
        """The hip positions in which a foot pushes on the ground (the leg traces' band), or None."""
        return None

    def full_range(self) -> int | None:
        """The largest hip position (the leg traces' scale), or None."""
        return None

    def figure(self, positions: torch.Tensor, title: str = "") -> Any:
        """A figure of one candidate's positions drawn the body's own way, or None for the leg trace."""
        return None

    def settings(self) -> dict[str, Any]:
        """The keyword arguments that rebuild this body (``make_body(name, **settings)``): its ``params``' fields."""
        if self.params is not None:
            return dataclasses.asdict(self.params)
        return {"steps": self.steps}

    def film(self, fire: torch.Tensor, png: Any, gif: Any = None, *, title: str = "") -> str | None:
        """Render one candidate's commands ``fire`` (T, n_actuators) as a filmstrip PNG (and GIF).

        Returns None when written, else a one-line reason why not (a body with
        no scene to render, or no OpenGL context); never raises for either.
        """
        return f"body {self.name!r} has no physics scene to render"

    @property
    def has_scene(self) -> bool:
        """Whether the body can render a filmstrip: it overrides ``film`` (the physics bodies do)."""
        return type(self).film is not Body.film

    def report(self, positions: torch.Tensor, extras: dict[str, torch.Tensor]) -> dict[str, Any]:
        """Measurements of one candidate's episode for its summary (``positions`` (T, J)); none by default."""
        return {}

    def for_module(self, best: float) -> Body:
        """The body the next module of a stage is evolved on, given the stage's best fitness so far.

        The default is the body itself; a body whose task grows with the network
        (8.2: one more visual pattern per module) returns a reduced copy.
        """
        return self

    def bind(self, parts: dict[str, Part]) -> None:
        """Build the body on the networks of earlier stages (``parts``: stage name -> ``Part``), 8.3.

        Called when the body's stage starts, for a body that names ``parts``.
        """
        if self.parts:
            raise NotImplementedError(f"body {self.name!r} names parts {list(self.parts)} but cannot bind them")

    def describe(self) -> dict:
        """A JSON-able description of the body (for summaries and network files)."""
        return {"name": self.name, "n_actuators": self.n_actuators, "n_sensors": self.n_sensors, "steps": self.steps}
