"""``grow``: torchgrow itself, the task's experiment config grown module by module (thesis 5.6, 6.2, 6.3).

``grow_network`` runs the task's validated settings unchanged (the thesis' ES,
module plan and stopping rules); hooks record the best fitness after every
generation against the evaluations spent.  Growth stops by its own rules (the
plan ends, ``patience`` modules bring no gain, or the maximum is reached) or
when the shared evaluation budget cannot hold its next generation: a module's
next lambda children (checked after each generation, while the module has
generations left and has not reached the maximum) or a new module's first
mu + lambda genomes (checked when the module is announced, before any of it is
evaluated).  With the default budget (the plan's own maximum,
``Task.plan_budget``) the budget never cuts growth short, unless the plan
restarts stalled modules (``growth.restarts``): a restart's fresh population is
not in the plan's budget, so growth then spends what the peers spend and no more
(the MuJoCo trot).

Neurons and connections are those of the grown network; a run cut by the budget
in the middle of a module counts that module's neurons (and its best genome's
connections) only if the module had already raised the best fitness.
"""

from __future__ import annotations

import time
from typing import Any

import torch

from torchgrow.baselines.result import BaselineResult, BudgetSpent, Recorder
from torchgrow.baselines.task import Task
from torchgrow.es import ESState
from torchgrow.growth import Hooks, ModuleRecord, grow_network
from torchgrow.network import ModularNetwork


def run_grow(task: Task, *, seed: int, budget: int, method: str = "grow") -> BaselineResult:
    """Grow a controller for ``task`` with its experiment config, within ``budget`` evaluations (5.6)."""
    t0 = time.perf_counter()
    settings = task.with_seed(seed)
    first, lam = settings.es.mu + settings.es.lam, settings.es.lam
    plan = settings.growth
    top = task.max_fitness
    rec = Recorder(budget=budget, max_fitness=top)
    if not rec.room_for(first):
        raise ValueError(f"budget={budget}: a module's first population alone needs {first} evaluations")
    frozen: dict[str, Any] = {"neurons": 0, "connections": 0, "best": -float("inf"), "modules": 0}
    current: dict[str, Any] = {"size": 0, "es": None}

    def on_module_start(index: int, size: int, generations: int) -> None:
        current["size"], current["es"] = size, None
        if rec.remaining < first:
            raise BudgetSpent(f"{rec.remaining} evaluations left, a new module needs {first}")

    def on_generation(step: int, module_gen: int, es: ESState, fitness: torch.Tensor, evals_per_s: float) -> None:
        current["es"] = es
        rec.record(len(fitness), max(float(fitness.max()), es.best_fitness))
        below_max = top is None or es.best_fitness < top  # no known maximum: only the plan ends a module
        goes_on = module_gen < plan.generations and below_max
        if goes_on and rec.remaining < lam:
            raise BudgetSpent(f"{rec.remaining} evaluations left, the next generation needs {lam}")

    def on_module(record: ModuleRecord, network: ModularNetwork) -> None:
        frozen.update(
            neurons=network.n_neurons,
            connections=network.n_connections(),
            best=max(frozen["best"], record.best_fitness),
            modules=len(network.growth_modules),
        )
        current["es"] = None

    cut = False
    try:
        hooks = Hooks(module_started=on_module_start, generation=on_generation, module_finished=on_module)
        grow_network(settings, observers=[hooks])
    except BudgetSpent:
        cut = True
    neurons, connections = frozen["neurons"], frozen["connections"]
    es = current["es"]
    if cut and es is not None and es.best_fitness > frozen["best"]:
        neurons += current["size"]
        connections += int(es.parents.status[0].sum())
    return rec.result(
        method=method,
        task=task.name,
        seed=seed,
        neurons=neurons,
        connections=connections,
        wall_s=time.perf_counter() - t0,
        extra={"modules": frozen["modules"] + (1 if neurons > frozen["neurons"] else 0), "cut_by_budget": cut},
    )
