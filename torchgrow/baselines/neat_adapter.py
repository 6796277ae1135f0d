"""``neat``: NEAT (the ``neat-python`` package) with recurrent networks, run on torchgrow's bodies (thesis 6.5).

NEAT evolves topology and weights together, starting small and adding nodes
and connections; it is the usual peer of growth methods.  neat-python breeds
the genomes; this adapter turns every generation's genomes into one batch of
dense ``Candidates`` and scores them all in one batched ``simulate`` call on the
task's body.

**Neuron model: neat-python's own recurrent unit, exactly.**  Every node is a
discrete-time unit with NEAT's sigmoid, ``y(k) = sigmoid(5 (bias + response *
sum_j w_j x_j(k)))`` (``neat.activations.sigmoid_activation``, its argument
clamped to [-60, 60]), where the sum runs over the node's enabled incoming
connections and every source value is that of the previous step, as in
``neat.nn.RecurrentNetwork.activate``.  Nodes with no expressed incoming
connection are never evaluated by neat-python and stay at 0; so do they here
(the ``live`` parameter).  Every value starts at 0.  The tests check the
adapter against ``neat.nn.RecurrentNetwork`` step by step.

**Inputs.**  The gait bodies have no sensors and the thesis' networks are
self-oscillating (6.5), but a NEAT genome without inputs could never add its
first connection (a connection may not leave an output node).  So the genome
gets one *tonic* input fixed at 1 (McMinn's CPGs had one, 6.5) after the body's
sensors (input keys -1 .. -S are the sensors, -(S+1) the tonic input), and
starts ``full_direct``: the tonic input to every output and a self-connection on
every output.

**Outputs.**  NEAT's output nodes 0 .. A-1 drive actuators 0 .. A-1; an actuator
fires (moves its leg back, 5.4) when its output is above 0.5, like every
torchgrow output.  Hidden nodes are numbered after the outputs.

**Budget.**  neat-python's ``Population.run`` calls the fitness function once a
generation; the adapter refuses (and stops the run) once the next generation
would exceed the evaluation budget, and neat-python itself stops at the
fitness threshold, the body's maximum.  Configuration: the bundled
``neat.cfg`` (neat-python's usual recurrent settings), filled in from the task.
**Seeding.** neat-python draws from Python's ``random`` module; the adapter seeds
it with the run's seed just before ``neat.Population`` is made and restores the
module's previous state afterwards.
"""

from __future__ import annotations

import random
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch

from torchgrow.baselines.result import BaselineResult, BudgetSpent, Recorder
from torchgrow.baselines.task import Task
from torchgrow.engine import simulate
from torchgrow.genome import Candidates
from torchgrow.neurons import NeuronModel, Params, ParamSpec, State

CONFIG_TEMPLATE = Path(__file__).with_name("neat.cfg")
POP_SIZE = 150
"""neat-python's usual population size (its examples')."""


def neat_sigmoid_step(
    s: torch.Tensor, params: Params, state: State, out: torch.Tensor | None = None
) -> tuple[torch.Tensor, State]:
    """One step of neat-python's recurrent sigmoid node: live * sigmoid(5 (bias + response (s + tonic))).

    The parameters come folded: ``offset`` = 5 (bias + response tonic), ``gain`` = 5 response.
    """
    y = torch.addcmul(params["offset"], params["gain"], s).clamp_(-60.0, 60.0).sigmoid_().mul_(params["live"])
    if out is not None:
        y = out.copy_(y)
    return y, state


NEAT_SIGMOID = NeuronModel(
    name="neat_sigmoid",
    params=(
        ParamSpec("offset", init=(-300.0, 300.0), bounds=(-1e4, 1e4)),
        ParamSpec("gain", init=(-150.0, 150.0), bounds=(-150.0, 150.0)),
        ParamSpec("live", init=(0.0, 1.0), bounds=(0.0, 1.0)),
    ),
    weight_init=(-30.0, 30.0),
    weight_bounds=(-30.0, 30.0),
    rest_output=0.0,
    step=neat_sigmoid_step,
    n_state=0,
)
"""neat-python's recurrent node as a torchgrow neuron model (used by this adapter only, not registered)."""


def neat_config(*, pop_size: int, n_sensors: int, n_actuators: int, max_fitness: float, template: Path | None = None):
    """A ``neat.Config`` from the bundled template, filled in for a body (neat-python reads configs from files)."""
    import neat

    text = (
        (template or CONFIG_TEMPLATE)
        .read_text()
        .format(
            pop_size=pop_size,
            num_inputs=n_sensors + 1,
            num_outputs=n_actuators,
            fitness_threshold=repr(float(max_fitness)),
        )
    )
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "neat.cfg"
        path.write_text(text)
        config = neat.Config(
            neat.DefaultGenome, neat.DefaultReproduction, neat.DefaultSpeciesSet, neat.DefaultStagnation, str(path)
        )
    gc = config.genome_config
    if gc.activation_options != ["sigmoid"] or gc.aggregation_options != ["sum"]:
        raise ValueError("the neat adapter runs sigmoid nodes with sum aggregation only; fix the NEAT config")
    return config


def genomes_to_candidates(
    genomes: list[Any], config: Any, *, dtype: torch.dtype = torch.float64, device: torch.device | str = "cpu"
) -> Candidates:
    """NEAT genomes as one batch of dense networks: nodes -> neurons, enabled connections -> weights.

    Follows ``neat.nn.RecurrentNetwork.create``: only connections touching a
    node required for the outputs are expressed, and a node is evaluated
    (``live``) only if some expressed connection enters it.  Input keys -1 .. -S
    are the sensors (columns of ``w_s``), -(S+1) the tonic input (``tonic``).
    """
    from neat.graphs import required_for_output

    gc = config.genome_config
    n_out = gc.num_outputs
    n_sensors = gc.num_inputs - 1
    tonic_key = -gc.num_inputs
    orders = []
    for g in genomes:
        hidden = sorted(k for k in g.nodes if k >= n_out)
        orders.append({**{k: k for k in range(n_out)}, **{k: n_out + i for i, k in enumerate(hidden)}})
    n = max([n_out, *(len(o) for o in orders)])
    p = len(genomes)
    w_n = np.zeros((p, n, n))
    w_s = np.zeros((p, n, n_sensors))
    bias, response, tonic, live = (np.zeros((p, n)) for _ in range(4))
    for c, (g, index) in enumerate(zip(genomes, orders, strict=True)):
        required = required_for_output(gc.input_keys, gc.output_keys, g.connections)
        for key, node in g.nodes.items():
            bias[c, index[key]] = node.bias
            response[c, index[key]] = node.response
        for cg in g.connections.values():
            i, o = cg.key
            if not cg.enabled or (o not in required and i not in required):
                continue
            row = index[o]
            live[c, row] = 1.0
            if i == tonic_key:
                tonic[c, row] += cg.weight
            elif i < 0:
                w_s[c, row, -i - 1] += cg.weight
            else:
                w_n[c, row, index[i]] += cg.weight
    params = {"offset": 5.0 * (bias + response * tonic), "gain": 5.0 * response, "live": live}

    def put(a: np.ndarray) -> torch.Tensor:
        return torch.from_numpy(a).to(device=device, dtype=dtype)

    return Candidates(put(w_s), put(w_n), {k: put(v) for k, v in params.items()}, list(range(n_out)))


def run_neat(
    task: Task, *, seed: int, budget: int, pop_size: int = POP_SIZE, template: Path | None = None, method: str = "neat"
) -> BaselineResult:
    """Evolve recurrent NEAT networks on ``task`` for ``budget`` evaluations, each generation one batch (6.5)."""
    import neat

    if pop_size < 2:
        raise ValueError(f"pop_size={pop_size}: NEAT needs at least 2 genomes")
    t0 = time.perf_counter()
    body = task.body
    config = neat_config(
        pop_size=pop_size,
        n_sensors=body.n_sensors,
        n_actuators=body.n_actuators,
        max_fitness=task.max_fitness,
        template=template,
    )
    rec = Recorder(budget=budget, max_fitness=task.max_fitness)
    if not rec.room_for(pop_size):
        raise ValueError(f"budget={budget}: one NEAT generation needs {pop_size} evaluations")
    device = torch.device(task.settings.device)
    best: list[Any] = [None]

    def fitness_function(genomes: list[tuple[int, Any]], cfg: Any) -> None:
        if not rec.room_for(len(genomes)):
            raise BudgetSpent(f"{rec.remaining} evaluations left, a generation needs {len(genomes)}")
        batch = [g for _, g in genomes]
        fitness = simulate(genomes_to_candidates(batch, cfg, device=device), NEAT_SIGMOID, body).fitness
        values = fitness.double().cpu().tolist()
        for g, f in zip(batch, values, strict=True):
            g.fitness = f
        top = max(range(len(batch)), key=values.__getitem__)
        if best[0] is None or values[top] > best[0].fitness:
            best[0] = batch[top]
        rec.record(len(batch), values[top])

    saved = random.getstate()
    try:
        random.seed(seed)  # neat-python < 2 has no seed argument; 2.x reseeds only when given one
        population = neat.Population(config)
        try:
            population.run(fitness_function, None)
        except BudgetSpent:
            pass
        species = len(population.species.species)
    finally:
        random.setstate(saved)
    genome = best[0]
    return rec.result(
        method=method,
        task=task.name,
        seed=seed,
        neurons=len(genome.nodes),
        connections=sum(1 for cg in genome.connections.values() if cg.enabled),
        wall_s=time.perf_counter() - t0,
        extra={"pop_size": pop_size, "species": species},
    )
