"""What the growth loop tells whoever watches it: one observer protocol (thesis 5.6).

``grow_network(settings, observers=[...])`` calls ``stage_started``, ``module_started``,
``generation``, ``module_finished`` and ``checkpoint``.  ``GrowthObserver`` implements
every event as a no-op, so an observer overrides only what it watches: ``Dashboard``
(TensorBoard), ``Progress`` (the console) and ``Checkpointer`` (checkpoints) are the
run's three; ``Hooks`` makes one of plain callables for a script, ``Observers`` makes
several one.

The events, their arguments and their order: docs/architecture.md, Growth, module by module.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

import torch

if TYPE_CHECKING:
    from torchgrow.config.validation import Stage
    from torchgrow.evolve.es import ESState
    from torchgrow.growth.records import GrowthState, ModuleRecord
    from torchgrow.network.modular import ModularNetwork


class GrowthObserver:
    """The growth loop's events, each a no-op here (see the module docstring for when each comes)."""

    def stage_started(self, index: int, stage: Stage) -> None:
        """Stage ``index`` starts (or a resumed run continues in it)."""

    def module_started(self, index: int, size: int, generations: int) -> None:
        """Module ``index`` (1-based) of ``size`` neurons starts, with ``generations`` generations at most."""

    def generation(
        self, step: int, module_generation: int, es: ESState, fitness: torch.Tensor, evals_per_s: float
    ) -> None:
        """A population was evaluated: run-wide ``step``, the module's generation, its ES state and fitness."""

    def module_finished(self, record: ModuleRecord, network: ModularNetwork) -> None:
        """A module is finished: its record and the network it left (5.6)."""

    def checkpoint(self, state: GrowthState, generator: torch.Generator) -> None:
        """The run may be continued from here: its whole state and the generator."""


EVENTS = ("stage_started", "module_started", "generation", "module_finished", "checkpoint")
"""The events of ``GrowthObserver``, in the order a module sees them."""


class Hooks(GrowthObserver):
    """An observer made of plain callables, one per event it watches: ``Hooks(module_finished=print)``."""

    def __init__(self, **hooks: Callable[..., None]) -> None:
        unknown = sorted(set(hooks) - set(EVENTS))
        if unknown:
            raise TypeError(f"Hooks({unknown[0]}=...): unknown event; expected one of: {', '.join(EVENTS)}")
        for name, hook in hooks.items():
            setattr(self, name, hook)  # the instance's callable stands in for the no-op method


class Observers(GrowthObserver):
    """Several observers as one: every event goes to each, in order."""

    def __init__(self, observers: Sequence[GrowthObserver]) -> None:
        self.observers = list(observers)
        for name in EVENTS:
            setattr(self, name, self._fan_out([getattr(obs, name) for obs in self.observers]))

    @staticmethod
    def _fan_out(methods: list[Callable[..., None]]) -> Callable[..., None]:
        def call(*args: Any) -> None:
            for method in methods:
                method(*args)

        return call
