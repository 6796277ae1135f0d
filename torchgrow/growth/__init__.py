"""Incremental modular growth (thesis 5.6): the loop, its modules, stages, records and observers.

* ``loop``: ``grow_network``, the loop itself, top to bottom;
* ``module``: one module's start, generations, restarts and freezing;
* ``stage``: a curriculum stage's entry and exit (deconstraint, 5.5);
* ``parts``: earlier stages' networks as the parts of a body built on them (8.3);
* ``records``: ``ModuleRecord``, ``StageRecord``, ``ModuleProgress``,
  ``GrowthState``, each with its checkpoint form;
* ``observer``: ``GrowthObserver``, the events the loop reports.
"""

from torchgrow.growth.loop import grow_network
from torchgrow.growth.module import FITNESS_RTOL, at_maximum
from torchgrow.growth.observer import EVENTS, GrowthObserver, Hooks, Observers
from torchgrow.growth.records import GrowthState, ModuleProgress, ModuleRecord, StageRecord

__all__ = [
    "EVENTS",
    "FITNESS_RTOL",
    "GrowthObserver",
    "GrowthState",
    "Hooks",
    "ModuleProgress",
    "ModuleRecord",
    "Observers",
    "StageRecord",
    "at_maximum",
    "grow_network",
]
