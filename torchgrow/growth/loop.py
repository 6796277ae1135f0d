"""The growth loop: add a module, evolve it, freeze it, repeat (thesis 5.6, Fig. 5-13).

``grow_network`` grows each stage's planned modules on that stage's body, evolving only
the newest with the (mu + lambda) ES (``torchgrow.growth.module``), freezing it, and
moving on to the next stage on top of the frozen network (``torchgrow.growth.stage``).
Fitness never falls when a module is added (the all-connections-off genome; under front
placement a module below the best is discarded).  The loop state is a ``GrowthState``:
with the generator's state it is all a checkpoint needs, and ``grow_network(resume=...)``
continues from it.  Observers (``GrowthObserver``) see every event.

When a module and a stage end: docs/architecture.md, Growth, module by module.
"""

from __future__ import annotations

import time
from collections.abc import Sequence

import torch

from torchgrow.bodies.base import Curriculum, body_state, restore_body_state
from torchgrow.config.settings import Settings
from torchgrow.evaluator import Scorer, open_evaluator
from torchgrow.evolve.genome import GenomeSpec
from torchgrow.growth.module import (
    attempt_over,
    finish_module,
    module_done,
    module_spec,
    next_generation,
    restart_module,
    start_module,
)
from torchgrow.growth.observer import GrowthObserver, Observers
from torchgrow.growth.parts import bind_parts
from torchgrow.growth.records import GrowthState
from torchgrow.growth.stage import enter_stage, module_body, next_stage, stage_over
from torchgrow.network.modular import ModularNetwork


def grow_network(
    settings: Settings,
    *,
    observers: Sequence[GrowthObserver] = (),
    checkpoint_every: int = 0,
    network: ModularNetwork | None = None,
    resume: tuple[GrowthState, torch.Tensor] | None = None,
) -> GrowthState:
    """Grow a controller for ``settings``' stages module by module (thesis 5.6); the final state.

    Every random draw comes from one generator seeded with ``settings.seed``.
    ``network`` continues growth on top of an existing (frozen) network.
    ``observers`` receive the loop's events (``torchgrow.growth.observer``); their
    ``checkpoint`` event comes at the start, every ``checkpoint_every``
    generations (0: never mid-module), after every module and stage, and at the
    end.  ``resume=(state, generator_state)`` continues a checkpointed run exactly.
    ``settings.evaluator`` says where each generation is scored (``evaluator=ray``:
    a Ray pool held for the whole call; the numbers are the local ones).
    """
    watch = Observers(observers)
    generator = torch.Generator(device=settings.device).manual_seed(settings.seed)
    state = _begin(settings, watch, generator, network, resume)
    with open_evaluator(settings.evaluator) as scorer:
        loop = _Loop(settings, state, watch, generator, checkpoint_every, scorer)
        while not state.done:
            loop.step()
    return state


def _begin(
    settings: Settings,
    watch: GrowthObserver,
    generator: torch.Generator,
    network: ModularNetwork | None,
    resume: tuple[GrowthState, torch.Tensor] | None,
) -> GrowthState:
    """The state to grow from: a resumed one (its stage's body bound again) or a fresh one on stage 0."""
    if resume is not None:
        state, rng = resume
        generator.set_state(rng)
        stage = settings.stages[state.stage]
        if isinstance(stage.body, Curriculum) and stage.body.parts:
            bind_parts(stage.body, state.parts)
        saved = state.body_state
        restore_body_state(stage.body, saved.get("state", {}) if saved.get("stage") == state.stage else {})
        watch.stage_started(state.stage, stage)
        return state
    for stage in settings.stages:  # a body reused from an earlier run starts as built
        restore_body_state(stage.body, {})
    net = network or ModularNetwork(neuron=settings.neuron.name, n_sensors=settings.body.n_sensors)
    state = GrowthState(network=net, max_fitness=settings.body.max_fitness)
    enter_stage(state, settings, 0)
    watch.checkpoint(state, generator)  # a run killed at any point after this can be resumed
    watch.stage_started(0, settings.stages[0])
    return state


class _Loop:
    """One pass of the loop a call: a stage ends, a module starts, finishes, restarts, or evolves a generation."""

    def __init__(
        self,
        settings: Settings,
        state: GrowthState,
        watch: GrowthObserver,
        generator: torch.Generator,
        every: int,
        scorer: Scorer | None = None,
    ) -> None:
        self.settings, self.state, self.watch, self.generator, self.every = settings, state, watch, generator, every
        self.scorer = scorer
        cur = state.current
        self.step_no = state.generations + (cur.generations + 1 if cur else 0)
        stage = settings.stages[state.stage]
        self.body = module_body(state, stage)
        self.spec: GenomeSpec | None = module_spec(state, stage, cur.size, self.body) if cur else None
        if cur is not None:  # resumed inside a module
            watch.module_started(cur.index + 1, cur.size, stage.growth.generations)

    def step(self) -> None:
        """Advance the loop by one event; a generation's population is scored, timed and reported."""
        state, settings, device = self.state, self.settings, self.settings.device
        stage = settings.stages[state.stage]
        t0 = time.perf_counter()
        cur = state.current
        if cur is None:
            if stage_over(state, stage):
                if next_stage(state, settings):
                    self.watch.stage_started(state.stage, settings.stages[state.stage])
                self.watch.checkpoint(state, self.generator)
                return
            size = stage.growth.size_of(len(state.stage_modules()))
            self.watch.module_started(len(state.modules) + 1, size, stage.growth.generations)
            self.body = module_body(state, stage)
            self.spec, fitness = start_module(state, stage, self.body, self.generator, device, self.scorer)
        elif module_done(cur, stage.growth, self.body):
            assert self.spec is not None
            record = finish_module(state, self.spec)
            self.watch.module_finished(record, state.network)
            self.watch.checkpoint(state, self.generator)
            return
        elif attempt_over(cur, stage.growth, self.body):
            assert self.spec is not None
            fitness = restart_module(cur, self.spec, stage, self.body, self.generator, device, self.scorer)
        else:
            assert self.spec is not None
            fitness = next_generation(cur, self.spec, stage, self.body, self.generator, self.scorer)
        self._report(fitness, time.perf_counter() - t0)

    def _report(self, fitness: torch.Tensor, elapsed: float) -> None:
        """Time the generation, tell the observers, checkpoint every ``every`` module generations."""
        state = self.state
        cur = state.current
        assert cur is not None
        cur.wall_s += elapsed
        state.wall_s += elapsed
        state.body_state = {"stage": state.stage, "state": body_state(self.body)}
        self.watch.generation(self.step_no, cur.generations, cur.es, fitness, len(fitness) / max(elapsed, 1e-9))
        self.step_no += 1
        stage = self.settings.stages[state.stage]
        mid = self.every and cur.generations and cur.generations % self.every == 0
        if mid and not module_done(cur, stage.growth, self.body):
            self.watch.checkpoint(state, self.generator)
