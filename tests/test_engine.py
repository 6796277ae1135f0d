"""Batched evaluation (thesis 5.3, 5.4): batching changes nothing, the reference agrees."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest
import torch

from torchgrow.bodies import Biped, Body, Episode, Rollout
from torchgrow.engine import FitnessError, evaluate, network_candidates, simulate, simulate_network
from torchgrow.evolve.es import MuPlusLambda
from torchgrow.evolve.genome import GenomeSpec
from torchgrow.network.modular import ModularNetwork
from torchgrow.network.placement import Placement

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))
from bench import python_fitness  # noqa: E402


def _grown(seed: int = 0, plan=(2, 3), neuron: str = "sadm") -> tuple[ModularNetwork, torch.Generator]:
    g = torch.Generator().manual_seed(seed)
    net = ModularNetwork(neuron=neuron)
    for size in plan:
        spec = GenomeSpec(net, Placement("free"), size, 2)
        net.add_module(
            spec.to_module(spec.sample(1, g, status_p=0.5, device=torch.device("cpu"))).freeze(), outputs=spec.outputs
        )
    return net, g


@pytest.mark.parametrize("neuron", ["sadm", "mmm", "mp"])
def test_batched_fitness_equals_one_candidate_at_a_time(neuron):
    net, g = _grown(neuron=neuron)
    spec = GenomeSpec(net, Placement("free"), 2, 2)
    pop = MuPlusLambda(mu=4, lam=12).init(spec, g, torch.device("cpu"))
    body = Biped(actuator=180)
    batched = evaluate(spec, pop, body)
    single = torch.cat([evaluate(spec, pop.take(torch.tensor([i])), body) for i in range(len(pop))])
    assert torch.equal(batched, single)


def test_engine_agrees_with_pure_python_reference():
    body = Biped(actuator=180)
    es = MuPlusLambda(mu=8, lam=40)
    g = torch.Generator().manual_seed(2)
    net = ModularNetwork(neuron="sadm")
    for size in (3, 2):  # grow a walking 3:2 network so the check is not trivially all zero
        spec = GenomeSpec(net, Placement("free"), size, 2)
        pop = es.init(spec, g, torch.device("cpu"))
        state = es.tell(None, pop, evaluate(spec, pop, body))
        for _ in range(3):
            children = es.ask(state, spec, g)
            state = es.tell(state, children, evaluate(spec, children, body))
        net.add_module(spec.to_module(state.parents, 0).freeze(), outputs=spec.outputs)
    assert state.best_fitness > 0
    spec = GenomeSpec(net, Placement("free"), 2, 2)
    pop = es.init(spec, g, torch.device("cpu")).take(torch.arange(10))
    fitness = evaluate(spec, pop, body)
    for i in range(len(pop)):
        assert float(fitness[i]) == python_fitness(spec, pop, i, body)


def test_all_off_candidate_leaves_the_network_unchanged():
    net, g = _grown()
    body = Biped(actuator=180)
    before = simulate_network(net, body)
    spec = GenomeSpec(net, Placement("free"), 3, 2)
    pop = MuPlusLambda(mu=2, lam=5).init(spec, g, torch.device("cpu"))
    sim = simulate(spec.decode(pop), spec.model, body)
    assert float(sim.fitness[0]) == float(before.fitness[0])
    assert torch.equal(sim.outputs[:, 0, : net.n_neurons], before.outputs[:, 0])


def test_recorded_positions_and_outputs_have_the_documented_shapes():
    net, _ = _grown()
    sim = simulate_network(net, Biped(actuator=50, steps=100))
    assert sim.positions.shape == (100, 1, 2)
    assert sim.outputs.shape == (100, 1, net.n_neurons)
    assert set(sim.outputs.unique().tolist()) <= {0.0, 1.0}


class _NanBody(Body):
    name = "nan"
    n_actuators = 2

    def rollout(self, fire):
        fit = torch.zeros(fire.shape[1])
        fit[3] = float("nan")
        return Rollout(fit, torch.zeros(fire.shape[0], fire.shape[1], 2))

    @property
    def max_fitness(self):
        return 1.0


def test_non_finite_fitness_is_an_error_naming_the_candidate():
    net, _ = _grown()
    cand = network_candidates(net)
    cand = type(cand)(
        cand.w_s.expand(5, -1, -1),
        cand.w_n.expand(5, -1, -1),
        {k: v.expand(5, -1) for k, v in cand.params.items()},
        cand.outputs,
    )
    with pytest.raises(FitnessError, match="candidate 3"):
        simulate(cand, net.model, _NanBody())


def test_output_and_sensor_counts_must_match_the_body():
    net, _ = _grown()
    net.outputs = [0]
    with pytest.raises(ValueError, match="outputs"):
        simulate_network(net, Biped())


class _Countdown(Episode):
    """Copy i's episode ends after ``ends[i]`` steps; it scores the commands it fired before then."""

    def __init__(self, ends: list[int]) -> None:
        self.ends = torch.tensor(ends)
        self.k, self.calls = 0, 0
        self.score = torch.zeros(len(ends))
        self.sensors = None
        self.done = torch.zeros(len(ends), dtype=torch.bool)

    def step(self, fire: torch.Tensor) -> None:
        self.calls += 1
        self.score += (fire[:, 0] & ~self.done).float()  # a finished copy's commands are ignored
        self.k += 1
        self.done = self.k >= self.ends
        return None

    def finish(self) -> Rollout:
        return Rollout(self.score, torch.zeros(0))


def test_the_closed_loop_stops_once_every_copy_is_done_and_a_done_copy_stops_scoring():
    from torchgrow.engine import run_closed_loop
    from torchgrow.evolve.genome import Candidates
    from torchgrow.network.neurons import MP

    # one MP neuron inhibiting itself: it fires at steps 0, 2, 4, ... (rest output -1, so s(0) = +1)
    cand = Candidates(torch.zeros(3, 1, 0), -torch.ones(3, 1, 1), {}, [0])
    episode = _Countdown([2, 5, 9])
    out = run_closed_loop(cand, MP, 20, episode)
    assert episode.calls == 9  # the longest episode's steps, not 20
    assert episode.finish().fitness.tolist() == [1.0, 3.0, 5.0]  # fired at 0 | 0, 2, 4 | 0, 2, 4, 6, 8
    assert out[:9, 0, 0].tolist() == [1.0, -1.0] * 4 + [1.0]
    assert bool((out[9:] == MP.rest_output).all())  # the steps not run: the rest output
