"""Dataclass schemas of every config group, registered in Hydra's ConfigStore.

Hydra merges each YAML option onto its schema, so an unknown key or a value of
the wrong type fails at composition, before any work, with Hydra's message
naming the key and the value.  Ranges and cross-field rules (alpha < 1, more
children than zero, ...) are checked next by ``torchgrow.config.validate``.
The schemas live in the ConfigStore group ``schema/`` (``schema/body/legged``,
``schema/neuron/{sadm,mmm,mp}``, ``schema/placement/placement``, ``schema/es/es``),
so they do not show up as options of the groups they check; each YAML option
names its schema in its defaults list (``- /schema/body/biped@_here_``), and
``torchgrow_schema`` types the top level (``growth``, ``checkpoint``, ``seed``,
``device``, ``quiet``, ``resume``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, List, Optional  # noqa: UP035 -- OmegaConf needs typing generics

from hydra.core.config_store import ConfigStore
from omegaconf import MISSING


@dataclass
class LeggedSchema:
    """``body=biped|quadruped|legged``: legs, gait, actuator model (5.4, 6.3, 7.3)."""

    name: str = "biped"
    legs: Any = 2
    gait: Any = "walk"
    actuator: int = 180
    range: int = 1
    dof: int = 1
    steps: int = 500
    max_fitness: Optional[float] = None  # noqa: UP045


@dataclass
class SadmSchema:
    """``neuron=sadm``: initial ranges (a number or [low, high]) of T, P, alpha (5.2)."""

    name: str = "sadm"
    T: Any = field(default_factory=lambda: [-5.0, 1.0])
    P: Any = field(default_factory=lambda: [-5.0, 1.0])
    alpha: Any = field(default_factory=lambda: [0.0, 0.99])


@dataclass
class MmmSchema:
    """``neuron=mmm``: initial ranges of K, t1, t2, theta (5.2, Fig. 5-3)."""

    name: str = "mmm"
    K: Any = field(default_factory=lambda: [0.0, 1.0])
    t1: Any = field(default_factory=lambda: [1.0, 100.0])
    t2: Any = field(default_factory=lambda: [0.0, 100.0])
    theta: Any = field(default_factory=lambda: [0.0, 0.5])


@dataclass
class MpSchema:
    """``neuron=mp``: no evolvable parameters (8.2)."""

    name: str = "mp"


@dataclass
class PlacementSchema:
    """``placement=free|rear|front`` (6.4)."""

    name: str = "free"


@dataclass
class ESSchema:
    """``es=default``: the (mu + lambda) ES (5.3)."""

    mu: int = 100
    lam: int = 600
    crossover_p: float = 0.85
    mutation_p: float = 0.25
    sigma: float = 0.05
    status_flip_p: float = 0.05
    status_init_p: float = 0.2


@dataclass
class GrowthSchema:
    """``growth``: the module plan and stopping rules (5.6)."""

    module_sizes: List[int] = field(default_factory=lambda: [2, 2, 3])  # noqa: UP006
    max_modules: Optional[int] = None  # noqa: UP045
    default_size: int = 2
    generations: int = 50
    patience: int = 2
    module_patience: Optional[int] = None  # noqa: UP045


@dataclass
class CheckpointSchema:
    """``checkpoint``: how often to checkpoint and how many to keep."""

    every: int = 10
    keep: int = 3


@dataclass
class TorchgrowSchema:
    """The top level of ``conf/config.yaml``."""

    body: Any = MISSING
    neuron: Any = MISSING
    placement: Any = MISSING
    es: Any = MISSING
    growth: GrowthSchema = field(default_factory=GrowthSchema)
    checkpoint: CheckpointSchema = field(default_factory=CheckpointSchema)
    seed: int = 0
    device: str = "cpu"
    quiet: bool = False
    resume: Optional[str] = None  # noqa: UP045
    stages: Optional[List[Any]] = None  # noqa: UP006, UP045 -- a deconstraint curriculum (see config.py)


def register() -> None:
    """Store every schema in Hydra's ConfigStore (idempotent)."""
    cs = ConfigStore.instance()
    cs.store(name="torchgrow_schema", node=TorchgrowSchema)
    cs.store(group="schema/body", name="legged", node=LeggedSchema)
    cs.store(group="schema/neuron", name="sadm", node=SadmSchema)
    cs.store(group="schema/neuron", name="mmm", node=MmmSchema)
    cs.store(group="schema/neuron", name="mp", node=MpSchema)
    cs.store(group="schema/placement", name="placement", node=PlacementSchema)
    cs.store(group="schema/es", name="es", node=ESSchema)


register()
