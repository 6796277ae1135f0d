"""Batched evaluation (thesis 5.3, 5.4): batching changes nothing, the reference agrees."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest
import torch

from torchgrow.bodies import Biped, Body, Rollout
from torchgrow.engine import FitnessError, evaluate, network_candidates, simulate, simulate_network
from torchgrow.es import MuPlusLambda
from torchgrow.genome import GenomeSpec
from torchgrow.network import ModularNetwork
from torchgrow.placement import Placement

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
