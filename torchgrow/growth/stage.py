"""A curriculum stage's entry and exit: deconstraint on top of the frozen network (thesis 5.5, 7.4, 8.2, 8.3).

A stage ends when its plan is spent, its body's maximum is reached or
``patience`` modules in a row brought no gain.  The next stage's body is then
grown on top of the frozen network (``enter_stage``): an isolated stage keeps
the network so far as a part and starts a new one (8.2), a body built on parts
is bound to them (8.3), a ``source`` file is loaded, ``copies`` pastes the
starting network (7.4).
"""

from __future__ import annotations

from torchgrow.bodies.base import Body, Curriculum
from torchgrow.config.settings import Settings, Stage
from torchgrow.engine import simulate_network
from torchgrow.growth.module import at_maximum
from torchgrow.growth.parts import bind_parts
from torchgrow.growth.records import GrowthState, StageRecord
from torchgrow.network.file import load_network, network_from_dict, network_to_dict
from torchgrow.network.modular import ModularNetwork


def module_body(state: GrowthState, stage: Stage) -> Body:
    """The body the next module of the stage is evolved on (``Curriculum.for_module``, 8.2): else the stage's."""
    body = stage.body
    return body.for_module(state.best_fitness) if isinstance(body, Curriculum) else body


def stage_over(state: GrowthState, stage: Stage) -> bool:
    """Whether the stage is over: its plan spent, its maximum reached, or ``patience`` modules without gain."""
    return (
        len(state.stage_modules()) >= stage.growth.n_modules
        or at_maximum(state.best_fitness, stage.body.max_fitness)
        or state.no_gain >= stage.growth.patience
    )


def finish_stage(state: GrowthState, stage: Stage) -> StageRecord:
    """Record what the stage gave: best fitness, the kept modules' sizes, generations, evaluations (5.5)."""
    mods = state.stage_modules()
    record = StageRecord(
        name=stage.name,
        best_fitness=state.best_fitness,
        max_fitness=stage.body.max_fitness,
        module_sizes=[m.size for m in mods if m.kept],
        generations=sum(m.generations for m in mods),
        evaluations=sum(m.evaluations for m in mods),
        wall_s=sum(m.wall_s for m in mods),
    )
    state.stages.append(record)
    return record


def next_stage(state: GrowthState, settings: Settings) -> bool:
    """Finish the current stage and enter the next (deconstraint, 5.5); False when it was the last."""
    finish_stage(state, settings.stages[state.stage])
    if state.stage + 1 >= len(settings.stages):
        state.done = True
        return False
    state.stage += 1
    state.best_fitness, state.no_gain = -float("inf"), 0
    state.max_fitness = settings.stages[state.stage].body.max_fitness
    enter_stage(state, settings, state.stage)
    return True


def enter_stage(state: GrowthState, settings: Settings, k: int) -> None:
    """Set up stage ``k``'s network before its first module (8.2, 8.3, 7.4).

    An isolated stage keeps the network so far as a part (under the name of the
    last stage it grew in) and starts a new one; a body built on parts is bound
    to them; a ``source`` file is loaded as the starting network; ``copies``
    pastes the starting network that many times in all.  A network that starts a
    stage ready-made (loaded or copied) is scored on the stage's body first, so
    the stage ends at once if it already masters it.
    """
    st = settings.stages[k]
    if k and st.isolated:
        state.parts[settings.stages[k - 1].name] = state.network
    if isinstance(st.body, Curriculum) and st.body.parts:
        bind_parts(st.body, state.parts)
    if k and st.isolated:
        state.network = ModularNetwork(neuron=settings.neuron.name, n_sensors=st.body.n_sensors)
    elif st.body.n_sensors > state.network.n_sensors and st.source is None:
        # a deconstrained body with more senses (5.5): the new sensors follow the old, which keep their
        # places; the frozen modules go on hearing only the sensors they were grown with
        state.network.n_sensors = st.body.n_sensors
    if st.source is not None:
        _load_source(state, st, settings.neuron.name)
    if st.copies > 1:
        _paste_copies(state, st)
    if st.source is not None or st.copies > 1:
        net = state.network
        if net.n_sensors != st.body.n_sensors or len(net.outputs) != st.body.n_actuators:
            raise ValueError(
                f"stage {st.name!r}: its starting network has {net.n_sensors} sensors and {len(net.outputs)} "
                f"outputs, the body {st.body.name!r} {st.body.n_sensors} sensors and {st.body.n_actuators} actuators"
            )
        state.best_fitness = float(simulate_network(net, st.body, device=settings.device).fitness[0])


def _load_source(state: GrowthState, st: Stage, neuron: str) -> None:
    """Start the stage from its saved network file (frozen)."""
    if state.network.growth_modules:
        raise ValueError(f"stage {st.name!r} loads {st.source} but its network already has modules")
    loaded, _ = load_network(st.source)
    if loaded.neuron != neuron:
        raise ValueError(f"{st.source}: a {loaded.neuron!r} network, the run grows {neuron!r}")
    state.network = loaded


def _paste_copies(state: GrowthState, st: Stage) -> None:
    """Paste the starting network until there are ``st.copies`` of it; the outputs are the copies' in order (7.4)."""
    template = network_from_dict(network_to_dict(state.network), source=f"stage {st.name}")
    outputs = list(state.network.outputs)
    for _ in range(st.copies - 1):
        outputs += state.network.paste(template)
    state.network.outputs = outputs
