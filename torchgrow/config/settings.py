"""The validated settings of a run: its resolved stages and run-wide flags (thesis 5.3-5.6).

``torchgrow.config.validation.validate`` builds them from a composed config; the growth
loop, the run, the baselines and the reports read them.  Frozen dataclasses
with every field filled: a stage that names no ES or neuron ranges of its own
carries the run's.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

from torchgrow.bodies.base import Body
from torchgrow.config.flags import RunFlags
from torchgrow.config.plans import CheckpointPlan, GrowthPlan
from torchgrow.evaluator.plan import EvaluatorPlan
from torchgrow.evolve.es import MuPlusLambda
from torchgrow.network.neurons import NeuronModel
from torchgrow.network.placement import Placement


@dataclass(frozen=True)
class Stage:
    """One stage of a deconstraint curriculum, fully resolved: its body, placement, plan and ES (5.5, 5.6).

    Every field is filled by ``validate``: a stage entry that names no ``es`` or
    ``neuron`` ranges has the run's.  ``es``: the stage's (mu + lambda) ES (the
    run's, merged with the entry's own ``es``; 8.3 evolved its interface modules
    1500 generations each).  ``init_ranges``: the initial neuron parameter
    ranges (the run's, or the entry's own ``neuron`` ranges; the model stays the
    run's).  ``isolated``: the stage grows a new controlling network (8.2: "a new
    controlling network was evolved at each stage. Connections were not allowed
    between the different stages"); the network grown so far is kept as a part,
    under its last stage's name, for later bodies (8.3) and the run's files.
    ``source``: the stage starts from this saved network file (frozen) instead of
    an empty network (it needs ``isolated`` or to be the first stage).
    ``copies``: the stage starts from this many copies of its starting network
    (7.4, "copy and paste"); the actuators are the copies' outputs in order.
    """

    name: str
    body: Body
    placement: Placement
    growth: GrowthPlan
    es: MuPlusLambda
    init_ranges: dict[str, tuple[float, float]]
    isolated: bool = False
    source: str | None = None
    copies: int = 1


class _FirstStage:
    """A read-only view of the first stage's field of the same name (``Settings.body`` is ``stages[0].body``)."""

    def __set_name__(self, owner: type, name: str) -> None:
        self.name = name

    def __get__(self, settings: Settings | None, owner: type | None = None) -> Any:
        if settings is None:
            return self
        return getattr(settings.stages[0], self.name)


@dataclass(frozen=True)
class Settings:
    """A validated run configuration: its stages resolved, its objects built.

    ``stages`` is the whole curriculum (one stage, ``main``, when the config
    names none); ``body``, ``placement``, ``growth``, ``es`` and ``init_ranges``
    are the first stage's; ``for_stage(k)`` is stage k alone as a one-stage run.
    ``evaluator``: where each generation is scored (``local``, or ``ray`` actors).
    The run-wide flags' defaults are ``RunFlags``' (``config/flags.py``), which checks them.
    """

    neuron: NeuronModel
    stages: tuple[Stage, ...]
    seed: int = RunFlags.seed
    device: str = RunFlags.device
    quiet: bool = RunFlags.quiet
    checkpoint: CheckpointPlan = CheckpointPlan()
    film: bool = RunFlags.film
    evaluator: EvaluatorPlan = EvaluatorPlan()

    body = _FirstStage()
    placement = _FirstStage()
    growth = _FirstStage()
    es = _FirstStage()
    init_ranges = _FirstStage()

    def for_stage(self, index: int) -> Settings:
        """Stage ``index`` alone: the settings of a one-stage run on its body, plan and ES."""
        return replace(self, stages=(self.stages[index],))
