"""The growth loop's records and state, each with its own dict form for checkpoints (thesis 5.6).

``ModuleRecord`` and ``StageRecord`` are what a finished module or stage gave
(the points of the thesis' fitness-vs-modules plots); ``ModuleProgress`` is the
module being evolved, its ES state included; ``GrowthState`` is everything the
loop knows between two generations.  ``to_dict``/``from_dict`` give the plain
form ``torchgrow.run.checkpoint`` saves with ``torch.save`` (tensors and builtins
only, so it loads with ``weights_only=True``).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

from torchgrow.evolve.es import ESState
from torchgrow.evolve.genome import Population
from torchgrow.network.file import network_from_dict, network_to_dict
from torchgrow.network.modular import ModularNetwork


@dataclass
class ModuleRecord:
    """What growing one module gave (one point of the thesis' fitness-vs-modules plots)."""

    index: int
    size: int
    best_fitness: float
    generations: int
    evaluations: int
    kept: bool
    wall_s: float
    stage: int = 0
    attempts: int = 1


@dataclass
class StageRecord:
    """What one stage of the curriculum gave (5.5: a body mastered, then deconstrained)."""

    name: str
    best_fitness: float
    max_fitness: float | None
    module_sizes: list[int]
    generations: int
    evaluations: int
    wall_s: float


def elite_to_dict(es: ESState) -> dict[str, Any]:
    """An ES state's elite (parents, their fitness, the ES generation) as CPU tensors and ints."""
    return {
        "real": es.parents.real.cpu(),
        "status": es.parents.status.cpu(),
        "fitness": es.fitness.cpu(),
        "es_generation": es.generation,
    }


def elite_from_dict(data: dict[str, Any], device: str) -> ESState:
    """The ES state ``elite_to_dict`` wrote, on ``device``."""
    population = Population(data["real"].to(device), data["status"].to(device))
    return ESState(population, data["fitness"].to(device), data["es_generation"])


_PROGRESS_COUNTERS = ("index", "size", "generations", "evaluations", "stale", "best", "wall_s")
"""The plain counters of ``ModuleProgress``, in its checkpoint form's key order."""


@dataclass
class ModuleProgress:
    """The module being evolved: its plan position, ES state and counters."""

    index: int
    size: int
    es: ESState
    generations: int = 0
    evaluations: int = 0
    stale: int = 0
    best: float = -float("inf")
    wall_s: float = 0.0
    attempt: int = 0
    attempt_start: int = 0
    held: ESState | None = None

    def best_state(self) -> ESState:
        """The elite of the best attempt so far (an earlier attempt wins a tie)."""
        if self.held is not None and self.held.best_fitness >= self.es.best_fitness:
            return self.held
        return self.es

    def to_dict(self) -> dict[str, Any]:
        """The counters, the current attempt's elite (flat) and the held elite of an earlier attempt."""
        return {
            **{k: getattr(self, k) for k in _PROGRESS_COUNTERS},
            **elite_to_dict(self.es),
            "attempt": self.attempt,
            "attempt_start": self.attempt_start,
            "held": None if self.held is None else elite_to_dict(self.held),
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any], device: str) -> ModuleProgress:
        """The module progress ``to_dict`` wrote (checkpoints before restarts lack the attempt fields)."""
        held = data.get("held")
        return cls(
            es=elite_from_dict(data, device),
            attempt=data.get("attempt", 0),
            attempt_start=data.get("attempt_start", 0),
            held=None if held is None else elite_from_dict(held, device),
            **{k: data[k] for k in _PROGRESS_COUNTERS},
        )


@dataclass
class GrowthState:
    """Everything the growth loop knows between two generations; a finished run's result (5.6).

    ``network`` (its frozen modules), ``best_fitness`` and ``max_fitness`` of the
    current stage's body, the per-module and per-stage history, counters, the
    module being evolved (``current``) and the networks of earlier isolated
    stages (``parts``, 8.2).  ``body_state``: what the current stage's body carries from generation to
    generation (``Body.state_dict``, under ``state``, with its ``stage``), checkpointed with the rest.
    """

    network: ModularNetwork
    max_fitness: float | None
    modules: list[ModuleRecord] = field(default_factory=list)
    best_fitness: float = -float("inf")
    generations: int = 0
    evaluations: int = 0
    no_gain: int = 0
    current: ModuleProgress | None = None
    done: bool = False
    wall_s: float = 0.0
    stage: int = 0
    stages: list[StageRecord] = field(default_factory=list)
    parts: dict[str, ModularNetwork] = field(default_factory=dict)
    body_state: dict[str, Any] = field(default_factory=dict)

    def stage_modules(self) -> list[ModuleRecord]:
        """The records of the modules grown in the current stage."""
        return [m for m in self.modules if m.stage == self.stage]

    def to_dict(self) -> dict[str, Any]:
        """The state as plain data: networks as network-file dicts, records as dicts."""
        counters = ("best_fitness", "generations", "evaluations", "no_gain", "done", "wall_s")
        return {
            "network": network_to_dict(self.network),
            "max_fitness": self.max_fitness,
            "modules": [asdict(r) for r in self.modules],
            **{k: getattr(self, k) for k in counters},
            "current": None if self.current is None else self.current.to_dict(),
            "stage": self.stage,
            "stages": [asdict(r) for r in self.stages],
            "parts": {name: network_to_dict(net) for name, net in self.parts.items()},
            "body_state": self.body_state,
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any], device: str) -> GrowthState:
        """The state ``to_dict`` wrote, its ES tensors on ``device``."""
        counters = ("max_fitness", "best_fitness", "generations", "evaluations", "no_gain", "done", "wall_s", "stage")
        current = data["current"]
        return cls(
            network=network_from_dict(data["network"], source="checkpoint"),
            modules=[ModuleRecord(**r) for r in data["modules"]],
            stages=[StageRecord(**r) for r in data["stages"]],
            parts={k: network_from_dict(v, source=f"checkpoint part {k}") for k, v in data.get("parts", {}).items()},
            current=None if current is None else ModuleProgress.from_dict(current, device),
            body_state=data.get("body_state", {}),
            **{k: data[k] for k in counters},
        )
