"""Copy and paste (thesis 7.4): a saved network reused as frozen sub-units, each with its own state."""

from __future__ import annotations

import json

import pytest
import torch
from omegaconf import OmegaConf

from tests.conftest import tiny_config
from torchgrow.bodies import LeggedBody
from torchgrow.config.validation import validate
from torchgrow.engine import network_candidates, run_network, simulate_network
from torchgrow.evolve.genome import GenomeSpec, Population
from torchgrow.growth import Hooks, grow_network
from torchgrow.network.file import network_from_dict, network_to_dict
from torchgrow.network.modular import ModularNetwork
from torchgrow.network.placement import Placement


def _random_module(net: ModularNetwork, n: int, n_actuators: int, seed: int, status_p: float = 0.6):
    spec = GenomeSpec(net, Placement("free"), n, n_actuators)
    g = torch.Generator().manual_seed(seed)
    pop = spec.sample(1, g, status_p=status_p, device=torch.device("cpu"))
    net.add_module(spec.to_module(pop).freeze(), outputs=spec.outputs)
    return spec, pop


def _hopper(seed: int = 0) -> ModularNetwork:
    net = ModularNetwork(neuron="sadm")
    _random_module(net, 2, 1, seed)
    _random_module(net, 3, 1, seed + 1)
    return net


def _outputs(net: ModularNetwork, steps: int = 60) -> torch.Tensor:
    return run_network(network_candidates(net), net.model, steps, None)[:, 0]


def test_pasted_copies_share_the_frozen_parameters_but_not_the_state():
    hop = _hopper()
    alone = _outputs(hop)
    net = network_from_dict(network_to_dict(hop))
    second = net.paste(hop)
    assert second == [o + 5 for o in hop.outputs] and net.module_sizes == [2, 3, 2, 3]
    assert all(m.frozen for m in net.growth_modules)
    w_s, w_n, params = net.dense()
    _, w_hop, p_hop = hop.dense()
    for lo in (0, 5):  # each copy's block is the source's, bit for bit; nothing links the copies
        assert torch.equal(w_n[lo : lo + 5, lo : lo + 5], w_hop)
        assert all(torch.equal(params[k][lo : lo + 5], p_hop[k]) for k in p_hop)
    assert not bool(w_n[:5, 5:].any()) and not bool(w_n[5:, :5].any())
    both = _outputs(net)
    assert torch.equal(both[:, :5], alone) and torch.equal(both[:, 5:], alone)
    # a module driving only the second copy changes that copy alone: each copy has its own state
    net.outputs = [hop.outputs[0], second[0]]
    spec = GenomeSpec(net, Placement("free"), 1, 2)
    genes = torch.zeros(1, spec.n_real)
    genes[0, 0] = -10.0  # T: the new neuron always fires
    status = torch.zeros(1, spec.n_status, dtype=torch.bool)
    for g, (i, _j) in enumerate(zip(*spec.out_idx, strict=True)):
        if i >= 5:  # drives every neuron of the second copy, strongly inhibiting it
            genes[0, spec.n_param_genes + spec.n_in + g] = -10.0
            status[0, spec.n_in + g] = True
    net.add_module(spec.to_module(Population(genes, status)).freeze())
    driven = _outputs(net)
    assert torch.equal(driven[:, :5], alone)
    assert not torch.equal(driven[:, 5:10], alone)
    assert torch.equal(net.dense()[1][:5, :5], w_hop) and torch.equal(net.dense()[1][5:10, 5:10], w_hop)
    assert w_s.shape == (10, 0)


def test_a_pasted_network_saves_and_loads_as_an_ordinary_network():
    net = _hopper(3)
    net.paste(_hopper(3))
    again = network_from_dict(json.loads(json.dumps(network_to_dict(net))))
    assert json.dumps(network_to_dict(again)) == json.dumps(network_to_dict(net))


def test_paste_checks_the_neuron_model_and_the_sensors():
    with pytest.raises(ValueError, match="cannot paste a 'mp' network into a 'sadm'"):
        ModularNetwork(neuron="sadm").paste(ModularNetwork(neuron="mp"))
    with pytest.raises(ValueError, match="hears 2 sensors, this network has 0"):
        ModularNetwork(neuron="sadm").paste(ModularNetwork(neuron="sadm", n_sensors=2))


def test_a_copies_stage_starts_from_two_copies_whose_legs_are_the_biped_legs():
    hop = {"name": "legged", "legs": ["leg"], "gait": "hop", "actuator": 180, "range": 2}
    cfg = tiny_config(**{"body.range": 2, "growth.patience": 5})
    cfg["stages"] = [
        {"name": "hop", "body": hop, "growth": {"module_sizes": [2]}},
        {"name": "walk", "copies": 2, "growth": {"module_sizes": [2]}},
    ]
    settings = validate(OmegaConf.create(cfg))
    snaps = []
    result = grow_network(
        settings, observers=[Hooks(module_finished=lambda rec, net: snaps.append(network_to_dict(net)))]
    )
    net = result.network
    assert net.module_sizes[:2] == [2, 2] and net.outputs == [0, 2]
    assert json.dumps(snaps[0]["modules"][0]["neurons"]) == json.dumps(network_to_dict(net)["modules"][0]["neurons"])
    copy = network_to_dict(net)["modules"][1]["neurons"]
    assert [{k: v for k, v in n.items() if k != "id"} for n in copy] == [
        {k: v for k, v in n.items() if k != "id"} for n in snaps[0]["modules"][0]["neurons"]
    ]
    body = LeggedBody(gait="walk", range=2)
    assert result.best_fitness == float(simulate_network(net, body).fitness[0])
