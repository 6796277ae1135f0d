"""The growth loop: add a module, evolve it, freeze it, repeat (thesis 5.6, Fig. 5-13).

1. Start with an empty network on the body.
2. Add a module of the next planned size; evolve only it with the (mu + lambda)
   ES for up to ``generations`` generations, or until the body's maximum fitness
   is reached (or, with ``module_patience``, until it stops improving).  With
   ``restarts``, an attempt that ends below the maximum is followed by a fresh
   one from a new random population, up to ``restarts`` more; the module keeps
   the best genome of all its attempts.
3. Freeze it.  If it raised the best fitness, growth goes on; after ``patience``
   modules in a row without gain, or at the maximum, or at the end of the plan,
   growth stops.

Fitness never falls when a module is added: the first population contains the
genome whose connections are all off, which leaves the frozen network exactly as
it was (free and rear placement).  Under front placement the outputs move to the
new module, so no genome is guaranteed to keep the old behaviour; a front module
whose best is below the network's best is discarded instead of frozen in.

A stage may start a new network (``isolated``, 8.2), load a saved one
(``source``) or start from copies of its network (``copies``, 7.4); the earlier
networks of isolated stages are kept as ``parts``, which a later body may be
built on (``Body.bind``, 8.3).  A body may also change from module to module
within its stage (``Body.for_module``, 8.2's patterns presented one by one).

The whole loop state is a ``GrowthState`` (network, history, the module being
evolved with its ES state, counters); together with the generator's state it is
everything a checkpoint needs, and ``grow_network(resume=...)`` continues from it
exactly where the run stopped.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field

import torch

from torchgrow.bodies.base import Body
from torchgrow.config import Settings
from torchgrow.engine import FitnessError, evaluate, simulate_network
from torchgrow.es import ESState
from torchgrow.genome import GenomeSpec, Population
from torchgrow.io import load_network, network_from_dict, network_to_dict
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


@dataclass
class GrowthState:
    """Everything the growth loop knows between two generations."""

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

    def stage_modules(self) -> list[ModuleRecord]:
        """The records of the modules grown in the current stage."""
        return [m for m in self.modules if m.stage == self.stage]


GrowthResult = GrowthState
"""The final state of a finished run: network, best fitness, per-module history."""

GenerationHook = Callable[[int, int, ESState, torch.Tensor, float], None]
ModuleHook = Callable[[ModuleRecord, ModularNetwork], None]
CheckpointHook = Callable[[GrowthState, torch.Generator], None]
ModuleStartHook = Callable[[int, int, int, int], None]


def _evaluate(spec: GenomeSpec, pop: Population, body: Body, where: str) -> torch.Tensor:
    try:
        return evaluate(spec, pop, body)
    except FitnessError as err:
        raise FitnessError(f"{err} ({where})") from None


def _module_body(state: GrowthState, settings: Settings) -> Body:
    """The body the next module of the stage is evolved on (``Body.for_module``, 8.2)."""
    return settings.body.for_module(state.best_fitness)


def _first_population(
    spec: GenomeSpec, settings: Settings, body: Body, generator: torch.Generator, where: str
) -> tuple[Population, torch.Tensor, ESState]:
    """A fresh random population for ``spec``, evaluated on ``body``, and its elite (5.3)."""
    pop = settings.es.init(spec, generator, torch.device(settings.device))
    fitness = _evaluate(spec, pop, body, where)
    return pop, fitness, settings.es.tell(None, pop, fitness)


def _start_module(
    state: GrowthState, settings: Settings, generator: torch.Generator
) -> tuple[GenomeSpec, Population, torch.Tensor, Body]:
    index = len(state.modules)
    size = settings.growth.size_of(len(state.stage_modules()))
    body = _module_body(state, settings)
    spec = _spec(state, settings, size, body)
    pop, fitness, es = _first_population(spec, settings, body, generator, f"module {index + 1}, generation 0")
    state.current = ModuleProgress(index=index, size=size, es=es, evaluations=len(pop), best=es.best_fitness)
    return spec, pop, fitness, body


FITNESS_RTOL = 1e-5
"""Relative tolerance of ``at_maximum``: fitness is summed in float32, maxima are exact."""


def at_maximum(best: float, max_fitness: float | None) -> bool:
    """Whether ``best`` has reached the body's theoretical maximum (5.6: stop growing there).

    Fitness is accumulated in float32, so a fractional maximum (the trot's 454 2/3)
    is met up to float32 rounding: within ``FITNESS_RTOL`` of it.  A body without
    a known maximum (``None``, the physics bodies) is never at it: growth stops by
    patience and budget.
    """
    if max_fitness is None:
        return False
    return best >= max_fitness - FITNESS_RTOL * max(1.0, abs(max_fitness))


def _spec(state: GrowthState, settings: Settings, size: int, body: Body) -> GenomeSpec:
    plan = settings.growth
    spec = GenomeSpec(
        state.network,
        settings.placement,
        size,
        body.n_actuators,
        fixed_sensors=plan.full_sensors,
        hear_sensors=plan.hear_sensors,
        listen=plan.listen_first and not state.stage_modules(),
    )
    return spec.with_init(settings.init_ranges)


def _attempt_over(cur: ModuleProgress, settings: Settings, body: Body) -> bool:
    plan = settings.growth
    if cur.generations - cur.attempt_start >= plan.generations or at_maximum(cur.es.best_fitness, body.max_fitness):
        return True
    return plan.module_patience is not None and cur.stale >= plan.module_patience


def _module_finished(cur: ModuleProgress, settings: Settings, body: Body) -> bool:
    if not _attempt_over(cur, settings, body):
        return False
    return cur.attempt >= settings.growth.restarts or at_maximum(cur.es.best_fitness, body.max_fitness)


def _restart_module(
    cur: ModuleProgress, spec: GenomeSpec, settings: Settings, body: Body, generator: torch.Generator
) -> tuple[Population, torch.Tensor]:
    """Start the module's ES afresh (``growth.restarts``), holding the best elite so far aside.

    The new population's evaluation counts as one generation of the module.
    """
    cur.held = cur.best_state()
    cur.attempt += 1
    cur.generations += 1
    cur.attempt_start = cur.generations
    where = f"module {cur.index + 1}, attempt {cur.attempt + 1}, generation 0"
    pop, fitness, cur.es = _first_population(spec, settings, body, generator, where)
    cur.evaluations += len(pop)
    cur.stale, cur.best = 0, cur.es.best_fitness
    return pop, fitness


def _finish_module(state: GrowthState, spec: GenomeSpec) -> ModuleRecord:
    cur = state.current
    assert cur is not None
    elite = cur.best_state()
    best = elite.best_fitness
    kept = best >= state.best_fitness or not state.network.growth_modules
    if kept:
        state.network.add_module(spec.to_module(elite.parents, 0).freeze(), outputs=spec.outputs)
    state.no_gain = 0 if best > state.best_fitness else state.no_gain + 1
    state.best_fitness = max(state.best_fitness, best)
    state.generations += cur.generations + 1
    state.evaluations += cur.evaluations
    record = ModuleRecord(
        cur.index + 1,
        cur.size,
        best,
        cur.generations + 1,
        cur.evaluations,
        kept,
        cur.wall_s,
        state.stage,
        cur.attempt + 1,
    )
    state.modules.append(record)
    state.current = None
    return record


def _stage_over(state: GrowthState, settings: Settings) -> bool:
    return (
        len(state.stage_modules()) >= settings.growth.n_modules
        or at_maximum(state.best_fitness, settings.body.max_fitness)
        or state.no_gain >= settings.growth.patience
    )


def _finish_stage(state: GrowthState, settings: Settings) -> StageRecord:
    mods = state.stage_modules()
    record = StageRecord(
        name=settings.stages[state.stage].name if settings.stages else "main",
        best_fitness=state.best_fitness,
        max_fitness=settings.body.max_fitness,
        module_sizes=[m.size for m in mods if m.kept],
        generations=sum(m.generations for m in mods),
        evaluations=sum(m.evaluations for m in mods),
        wall_s=sum(m.wall_s for m in mods),
    )
    state.stages.append(record)
    return record


def _enter_stage(state: GrowthState, settings: Settings, k: int) -> None:
    """Set up stage ``k``'s network before its first module (8.2, 8.3, 7.4).

    An isolated stage keeps the network so far as a part (under the name of the
    last stage it grew in) and starts a new one; a body built on parts is bound
    to them; a ``source`` file is loaded as the starting network; ``copies``
    pastes the starting network that many times in all.  A network that starts a
    stage ready-made (loaded or copied) is scored on the stage's body first, so
    the stage ends at once if it already masters it.
    """
    if not settings.stages:
        return
    st = settings.stages[k]
    if k and st.isolated:
        state.parts[settings.stages[k - 1].name] = state.network
    if st.body.parts:
        st.body.bind(state.parts)
    if k and st.isolated:
        state.network = ModularNetwork(neuron=settings.neuron.name, n_sensors=st.body.n_sensors)
    if st.source is not None:
        if state.network.growth_modules:
            raise ValueError(f"stage {st.name!r} loads {st.source} but its network already has modules")
        loaded, _ = load_network(st.source)
        if loaded.neuron != settings.neuron.name:
            raise ValueError(f"{st.source}: a {loaded.neuron!r} network, the run grows {settings.neuron.name!r}")
        state.network = loaded
    if st.copies > 1:
        template = network_from_dict(network_to_dict(state.network), source=f"stage {st.name}")
        outputs = list(state.network.outputs)
        for _ in range(st.copies - 1):
            outputs += state.network.paste(template)
        state.network.outputs = outputs
    if st.source is not None or st.copies > 1:
        net = state.network
        if net.n_sensors != st.body.n_sensors or len(net.outputs) != st.body.n_actuators:
            raise ValueError(
                f"stage {st.name!r}: its starting network has {net.n_sensors} sensors and {len(net.outputs)} "
                f"outputs, the body {st.body.name!r} {st.body.n_sensors} sensors and {st.body.n_actuators} actuators"
            )
        state.best_fitness = float(simulate_network(net, st.body, device=settings.device).fitness[0])


def grow_network(
    settings: Settings,
    *,
    on_generation: GenerationHook | None = None,
    on_module: ModuleHook | None = None,
    on_checkpoint: CheckpointHook | None = None,
    on_module_start: ModuleStartHook | None = None,
    checkpoint_every: int = 0,
    network: ModularNetwork | None = None,
    resume: tuple[GrowthState, torch.Tensor] | None = None,
) -> GrowthResult:
    """Grow a controller for ``settings.body`` module by module (thesis 5.6).

    Every random draw comes from one generator seeded with ``settings.seed``.
    ``network`` continues growth on top of an existing (frozen) network.
    ``on_checkpoint(state, generator)`` is called after every module, every
    ``checkpoint_every`` generations (0: never mid-module) and when growth ends;
    ``resume=(state, generator_state)`` continues a checkpointed run exactly.
    ``on_module_start(index, size, generations, stage)`` announces each module
    (1-based index, its size, its generation budget, its stage).
    """
    generator = torch.Generator(device=settings.device).manual_seed(settings.seed)
    n_stages = max(len(settings.stages), 1)

    def staged(k: int) -> Settings:
        return settings.for_stage(k) if settings.stages else settings

    if resume is not None:
        state, rng = resume
        generator.set_state(rng)
        if settings.stages and settings.stages[state.stage].body.parts:
            settings.stages[state.stage].body.bind(state.parts)
    else:
        net = network or ModularNetwork(neuron=settings.neuron.name, n_sensors=settings.body.n_sensors)
        state = GrowthState(network=net, max_fitness=settings.body.max_fitness)  # stage 0's body
        _enter_stage(state, settings, 0)
        if on_checkpoint:  # a run killed at any point after this can be resumed
            on_checkpoint(state, generator)
    step = state.generations + (state.current.generations + 1 if state.current else 0)
    stage = staged(state.stage)
    body = _module_body(state, stage)
    spec = _spec(state, stage, state.current.size, body) if state.current else None
    if state.current is not None and on_module_start:  # resumed inside a module
        cur = state.current
        on_module_start(cur.index + 1, cur.size, stage.growth.generations, state.stage)
    while not state.done:
        t0 = time.perf_counter()
        stage = staged(state.stage)
        if state.current is None:
            if _stage_over(state, stage):
                _finish_stage(state, stage)
                if state.stage + 1 < n_stages:  # deconstrain: the next body, on top of the frozen network
                    state.stage += 1
                    state.best_fitness, state.no_gain = -float("inf"), 0
                    state.max_fitness = settings.stages[state.stage].body.max_fitness
                    _enter_stage(state, settings, state.stage)
                else:
                    state.done = True
                if on_checkpoint:
                    on_checkpoint(state, generator)
                continue
            if on_module_start:
                nxt = stage.growth.size_of(len(state.stage_modules()))
                on_module_start(len(state.modules) + 1, nxt, stage.growth.generations, state.stage)
            spec, pop, fitness, body = _start_module(state, stage, generator)
            evals = len(pop)
        elif _module_finished(state.current, stage, body):
            assert spec is not None
            record = _finish_module(state, spec)
            if on_module:
                on_module(record, state.network)
            if on_checkpoint:
                on_checkpoint(state, generator)
            continue
        elif _attempt_over(state.current, stage, body):
            assert spec is not None
            pop, fitness = _restart_module(state.current, spec, stage, body, generator)
            evals = len(pop)
        else:
            assert spec is not None
            cur = state.current
            children = stage.es.ask(cur.es, spec, generator)
            where = f"module {cur.index + 1}, generation {cur.generations + 1}"
            fitness = _evaluate(spec, children, body, where)
            cur.es = stage.es.tell(cur.es, children, fitness)
            cur.generations += 1
            cur.evaluations += len(children)
            cur.stale = 0 if cur.es.best_fitness > cur.best else cur.stale + 1
            cur.best = max(cur.best, cur.es.best_fitness)
            evals = len(children)
        cur = state.current
        assert cur is not None
        elapsed = time.perf_counter() - t0
        cur.wall_s += elapsed
        state.wall_s += elapsed
        if on_generation:
            on_generation(step, cur.generations, cur.es, fitness, evals / max(elapsed, 1e-9))
        step += 1
        mid = checkpoint_every and cur.generations and cur.generations % checkpoint_every == 0
        if on_checkpoint and mid and not _module_finished(cur, stage, body):
            on_checkpoint(state, generator)
    return state


def records_as_dicts(records: list[ModuleRecord] | list[StageRecord]) -> list[dict]:
    """Module or stage records as plain dicts (for checkpoints and summaries)."""
    return [asdict(r) for r in records]
