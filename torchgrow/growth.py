"""The growth loop: add a module, evolve it, freeze it, repeat (thesis 5.6, Fig. 5-13).

1. Start with an empty network on the body.
2. Add a module of the next planned size; evolve only it with the (mu + lambda)
   ES for up to ``generations`` generations, or until the body's maximum fitness
   is reached (or, with ``module_patience``, until it stops improving).
3. Freeze it.  If it raised the best fitness, growth goes on; after ``patience``
   modules in a row without gain, or at the maximum, or at the end of the plan,
   growth stops.

Fitness never falls when a module is added: the first population contains the
genome whose connections are all off, which leaves the frozen network exactly as
it was (free and rear placement).  Under front placement the outputs move to the
new module, so no genome is guaranteed to keep the old behaviour; a front module
whose best is below the network's best is discarded instead of frozen in.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import torch

from torchgrow.config import Settings
from torchgrow.engine import evaluate
from torchgrow.es import ESState
from torchgrow.genome import GenomeSpec
from torchgrow.network import ModularNetwork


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


@dataclass
class GrowthResult:
    """The grown network and its history."""

    network: ModularNetwork
    best_fitness: float
    max_fitness: float
    modules: list[ModuleRecord] = field(default_factory=list)
    generations: int = 0
    evaluations: int = 0
    wall_s: float = 0.0


GenerationHook = Callable[[int, int, ESState, torch.Tensor, float], None]
ModuleHook = Callable[[ModuleRecord, ModularNetwork], None]


def evolve_module(
    settings: Settings,
    network: ModularNetwork,
    size: int,
    generator: torch.Generator,
    *,
    on_generation: GenerationHook | None = None,
    global_generation: int = 0,
) -> tuple[GenomeSpec, ESState, int, int]:
    """Evolve one new module of ``size`` neurons on top of ``network`` (5.3, 5.6 step 2).

    Returns the genome spec, the final ES state, the generations run and the
    evaluations spent.  ``on_generation(global_gen, module_gen, state, fitness, evals_per_s)``
    sees every generation's fitness.
    """
    body, es, plan = settings.body, settings.es, settings.growth
    device = torch.device(settings.device)
    spec = GenomeSpec(network, settings.placement, size, body.n_actuators).with_init(settings.init_ranges)
    pop = es.init(spec, generator, device)
    t0 = time.perf_counter()
    fitness = evaluate(spec, pop, body)
    state = es.tell(None, pop, fitness)
    evaluations = len(pop)
    if on_generation:
        on_generation(global_generation, 0, state, fitness, len(pop) / max(time.perf_counter() - t0, 1e-9))
    stale, best = 0, state.best_fitness
    generations = 0
    while generations < plan.generations and state.best_fitness < body.max_fitness:
        t0 = time.perf_counter()
        children = es.ask(state, spec, generator)
        fitness = evaluate(spec, children, body)
        state = es.tell(state, children, fitness)
        generations += 1
        evaluations += len(children)
        if on_generation:
            on_generation(
                global_generation + generations,
                generations,
                state,
                fitness,
                len(children) / max(time.perf_counter() - t0, 1e-9),
            )
        stale = 0 if state.best_fitness > best else stale + 1
        best = max(best, state.best_fitness)
        if plan.module_patience is not None and stale >= plan.module_patience:
            break
    return spec, state, generations, evaluations


def grow_network(
    settings: Settings,
    *,
    on_generation: GenerationHook | None = None,
    on_module: ModuleHook | None = None,
    network: ModularNetwork | None = None,
) -> GrowthResult:
    """Grow a controller for ``settings.body`` module by module (thesis 5.6).

    Every random draw comes from one generator seeded with ``settings.seed``.
    ``network`` continues growth on top of an existing (frozen) network.
    """
    start = time.perf_counter()
    body, plan = settings.body, settings.growth
    generator = torch.Generator(device=settings.device).manual_seed(settings.seed)
    if network is None:
        network = ModularNetwork(neuron=settings.neuron.name, n_sensors=body.n_sensors)
    result = GrowthResult(network=network, best_fitness=-float("inf"), max_fitness=body.max_fitness)
    no_gain = 0
    for index in range(plan.n_modules):
        if result.best_fitness >= body.max_fitness or no_gain >= plan.patience:
            break
        size = plan.size_of(index)
        t0 = time.perf_counter()
        spec, state, gens, evals = evolve_module(
            settings,
            network,
            size,
            generator,
            on_generation=on_generation,
            global_generation=result.generations + index,
        )
        best = state.best_fitness
        kept = best >= result.best_fitness or not network.growth_modules
        if kept:
            network.add_module(spec.to_module(state.parents, 0).freeze(), outputs=spec.outputs)
        gain = best > result.best_fitness
        no_gain = 0 if gain else no_gain + 1
        result.best_fitness = max(result.best_fitness, best)
        result.generations += gens + 1
        result.evaluations += evals
        record = ModuleRecord(len(result.modules) + 1, size, best, gens + 1, evals, kept, time.perf_counter() - t0)
        result.modules.append(record)
        if on_module:
            on_module(record, network)
    result.wall_s = time.perf_counter() - start
    return result


def run_dir_is_fresh(path: Path) -> bool:
    """Whether ``path`` holds no earlier run's results (nothing is ever overwritten)."""
    return not (path / "summary.json").exists() and not (path / "network.json").exists()
