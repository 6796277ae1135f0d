"""Modules and networks (thesis 5.6): frozen modules stay bit-identical through growth."""

from __future__ import annotations

import pytest
import torch

from torchgrow.evolve.genome import GenomeSpec
from torchgrow.network.modular import ModularNetwork
from torchgrow.network.module import GrowthModule
from torchgrow.network.placement import Placement


def _snapshot(module: GrowthModule) -> dict[str, torch.Tensor]:
    return {k: v.clone() for k, v in module.state_dict().items()}


@pytest.mark.parametrize("placement", ["free", "rear", "front"])
def test_frozen_modules_stay_bit_identical_through_later_growth(placement, tiny_settings):
    from torchgrow.growth import Hooks, grow_network

    snaps: list[dict[str, torch.Tensor]] = []
    mids: list[list[dict[str, torch.Tensor]]] = []

    def on_module(record, network):
        mids.append([_snapshot(m) for m in network.growth_modules])

    settings = tiny_settings(**{"placement.name": placement, "growth.module_sizes": [2, 2, 3, 2]})
    result = grow_network(settings, observers=[Hooks(module_finished=on_module)])
    snaps = [_snapshot(m) for m in result.network.growth_modules]
    assert len(result.network.growth_modules) >= 2
    for later in mids:
        for i, snap in enumerate(later):
            if i < len(snaps):
                for key, tensor in snap.items():
                    assert torch.equal(tensor, snaps[i][key]), f"module {i} {key} changed"
    for m in result.network.growth_modules:
        assert m.frozen
        assert not any(p.requires_grad for p in m.parameters())


def test_adding_on_top_of_an_unfrozen_module_is_refused():
    g = torch.Generator().manual_seed(0)
    net = ModularNetwork(neuron="sadm")
    spec = GenomeSpec(net, Placement("free"), 2, 2)
    net.add_module(spec.to_module(spec.sample(1, g, status_p=0.5, device=torch.device("cpu"))), outputs=[0, 1])
    spec2 = GenomeSpec(net, Placement("free"), 2, 2)
    with pytest.raises(ValueError, match="not frozen"):
        net.add_module(spec2.to_module(spec2.sample(1, g, status_p=0.5, device=torch.device("cpu"))))


def test_dense_view_places_each_module_block():
    g = torch.Generator().manual_seed(1)
    net = ModularNetwork(neuron="sadm")
    for size in (2, 3):
        spec = GenomeSpec(net, Placement("free"), size, 2)
        net.add_module(
            spec.to_module(spec.sample(1, g, status_p=1.0, device=torch.device("cpu"))).freeze(), outputs=spec.outputs
        )
    w_s, w_n, params = net.dense()
    first, second = net.growth_modules
    assert w_n.shape == (5, 5) and w_s.shape == (5, 0)
    assert torch.equal(w_n[0:2, 0:2], first.effective_in())
    assert torch.equal(w_n[2:5, :], second.effective_in())
    assert torch.equal(w_n[0:2, 2:5], second.effective_out())
    assert torch.equal(params["T"], torch.cat([first.param_T, second.param_T]))
    assert net.module_sizes == [2, 3] and net.module_bounds() == [(0, 2), (2, 5)]


def test_module_rejects_connections_the_placement_forbids():
    permit = torch.zeros(2, 2, dtype=torch.bool)
    with pytest.raises(ValueError, match="does not permit"):
        GrowthModule(
            neuron="sadm",
            start=0,
            n_sensors=0,
            params={k: torch.zeros(2) for k in ("T", "P", "alpha")},
            w_in=torch.zeros(2, 2),
            status_in=torch.ones(2, 2, dtype=torch.bool),
            permit_in=permit,
            w_out=torch.zeros(0, 2),
            status_out=torch.zeros(0, 2, dtype=torch.bool),
            permit_out=torch.zeros(0, 2, dtype=torch.bool),
        )
