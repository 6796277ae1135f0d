"""The growth plan and the checkpoint plan: what a run grows and when it saves (thesis 5.6, 6.5).

Plain frozen dataclasses; ``torchgrow.config.validation`` fills them from a validated config
and ``torchgrow.config.schema`` derives the Hydra schemas of ``growth`` and
``checkpoint`` from them, so their fields and defaults live here only.
"""

from __future__ import annotations

from dataclasses import dataclass

BASE_PLAN = (2, 2, 3)
"""Fig. 6-10's 2:2:3: the plan of ``module_sizes: null``, before ``config.validation`` widens it to the body."""


@dataclass(frozen=True)
class GrowthPlan:
    """The module plan and stopping rules of the growth loop (thesis 5.6, 6.5).

    ``module_sizes``: neurons per module, in order; None (the default) is
    ``BASE_PLAN`` with every module that drives actuators widened to one neuron
    per actuator (``torchgrow.config.validation`` resolves it: 2:2:3 on the biped, 4:2:3 on
    the quadruped).  ``generations``: generations per *attempt* after its first
    population, which counts as one more (so an attempt spans up to
    ``generations + 1`` and a module with ``restarts`` up to
    ``(restarts + 1) * (generations + 1)``, its records' ``generations``).

    ``full_sensors``: the first module of a network hears every sensor through
    connections that are always present, only their weights evolve (8.2).
    ``hear_sensors``: every later module may hear the sensors too, whatever the
    placement (8.2: "connections to other modules are determined by the EA");
    by default only ``free`` placement lets a later module hear them.
    ``max_modules: 0`` grows nothing (a stage that only loads or pastes a network).
    ``restarts``: how many more times a module's ES starts afresh from a new random
    population when an attempt ends (its ``generations`` spent, or ``module_patience``
    generations without gain) below the body's maximum; the module keeps the best
    genome of all its attempts.  0 (the default) is the thesis' single run per module.
    ``listen_first``: the stage's first module hears the earlier network (as its
    placement permits) but drives none of it, so it cannot modify the frozen
    network's behaviour (8.3: "the ES is not allowed to form connections from the
    new module to the previously evolved networks").  Meant for the module wired
    to a deconstrained body's new actuators (7.3); later modules place as usual.
    """

    module_sizes: tuple[int, ...] | None = None
    max_modules: int | None = None
    default_size: int = 2
    generations: int = 50
    patience: int = 2
    module_patience: int | None = None
    restarts: int = 0
    listen_first: bool = False
    full_sensors: bool = False
    hear_sensors: bool = False

    def size_of(self, index: int) -> int:
        """Neurons in module ``index`` (0-based): the planned size, else ``default_size``."""
        sizes = self.planned
        return sizes[index] if index < len(sizes) else self.default_size

    @property
    def planned(self) -> tuple[int, ...]:
        """The listed module sizes (``BASE_PLAN`` while ``module_sizes`` is None, i.e. not yet fitted)."""
        return BASE_PLAN if self.module_sizes is None else self.module_sizes

    @property
    def n_modules(self) -> int:
        """How many modules the plan allows at most."""
        if self.max_modules is not None:
            return self.max_modules
        return len(self.planned) or 10


@dataclass(frozen=True)
class CheckpointPlan:
    """When to checkpoint and how many checkpoints to keep (see ``torchgrow.run.checkpoint``)."""

    every: int = 10
    keep: int = 3
