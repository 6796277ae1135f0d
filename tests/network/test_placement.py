"""Placement policies (thesis 6.4, Figs. 6-14 and 6-15) and how GenomeSpec uses them."""

from __future__ import annotations

import pytest
import torch

from torchgrow.evolve.genome import GenomeSpec
from torchgrow.network.modular import ModularNetwork
from torchgrow.network.placement import PLACEMENTS, Placement

T, F = True, False

# Two earlier modules: neurons 0-1 and 2-3; one sensor; a new module of 3 neurons.
# permit_in columns: [sensor 0 | neuron 0, 1 (module 1) | neuron 2, 3 (module 2) | new 4, 5, 6]
BOUNDS = [(0, 2), (2, 4)]


def _masks(name: str, bounds=BOUNDS, n_sensors: int = 1, n: int = 3):
    return Placement(name).masks(module_bounds=bounds, n_sensors=n_sensors, n=n)


def _bool(rows):
    return torch.tensor(rows, dtype=torch.bool)


def test_registry():
    assert PLACEMENTS == ("free", "rear", "front")
    for name in PLACEMENTS:
        assert Placement(name).name == name


def test_unknown_placement_lists_names():
    with pytest.raises(ValueError, match="sideways") as err:
        Placement("sideways")
    assert "free, rear, front" in str(err.value)


def test_outputs_from_new_only_for_front():
    assert Placement("front").outputs_from_new
    assert not Placement("free").outputs_from_new
    assert not Placement("rear").outputs_from_new


@pytest.mark.parametrize("name", PLACEMENTS)
def test_first_module_hears_sensors_and_itself_drives_nothing(name):
    permit_in, permit_out = Placement(name).masks(module_bounds=[], n_sensors=2, n=3)
    assert permit_in.dtype == torch.bool and permit_out.dtype == torch.bool
    assert permit_in.shape == (3, 2 + 0 + 3)
    assert permit_out.shape == (0, 3)
    assert bool(permit_in.all())


@pytest.mark.parametrize("name", PLACEMENTS)
def test_first_module_without_sensors(name):
    permit_in, permit_out = Placement(name).masks(module_bounds=[], n_sensors=0, n=2)
    assert torch.equal(permit_in, torch.ones(2, 2, dtype=torch.bool))
    assert permit_out.shape == (0, 2)


def test_free_hears_everything_and_drives_every_earlier_neuron():
    permit_in, permit_out = _masks("free")
    assert permit_in.shape == (3, 1 + 4 + 3)
    assert permit_out.shape == (4, 3)
    assert bool(permit_in.all())
    assert bool(permit_out.all())


def test_rear_only_previous_module_and_itself():
    permit_in, permit_out = _masks("rear")
    row = [F, F, F, T, T, T, T, T]  # no sensor, not module 1, module 2, itself
    assert torch.equal(permit_in, _bool([row, row, row]))
    # drives module 2 (neurons 2, 3) only
    assert torch.equal(permit_out, _bool([[F, F, F], [F, F, F], [T, T, T], [T, T, T]]))


def test_front_hears_previous_module_and_itself_drives_nothing():
    permit_in, permit_out = _masks("front")
    row = [F, F, F, T, T, T, T, T]
    assert torch.equal(permit_in, _bool([row, row, row]))
    assert permit_out.shape == (4, 3)
    assert not bool(permit_out.any())


def test_rear_and_front_on_one_earlier_module():
    # previous module = first module (neurons 0, 1); no sensors heard even so
    for name in ("rear", "front"):
        permit_in, permit_out = _masks(name, bounds=[(0, 2)], n_sensors=2, n=1)
        assert torch.equal(permit_in, _bool([[F, F, T, T, T]]))
        assert permit_out.shape == (2, 1)
        assert bool(permit_out.all()) == (name == "rear")


@pytest.mark.parametrize("name", PLACEMENTS)
def test_recurrent_block_always_permitted(name):
    permit_in, _ = _masks(name)
    assert bool(permit_in[:, 1 + 4 :].all())


# --------------------------------------------------------------------------- GenomeSpec and placement


def _grown(n_sensors: int = 1, sizes=(2,), n_actuators: int = 2) -> ModularNetwork:
    """A network of frozen modules with the given sizes (free placement after the first)."""
    g = torch.Generator().manual_seed(0)
    net = ModularNetwork(neuron="sadm", n_sensors=n_sensors)
    for size in sizes:
        spec = GenomeSpec(net, Placement("free"), size, n_actuators)
        pop = spec.sample(1, g, status_p=0.5, device=torch.device("cpu"))
        net.add_module(spec.to_module(pop, 0).freeze(), outputs=spec.outputs)
    return net


@pytest.mark.parametrize("name", PLACEMENTS)
def test_first_module_needs_one_neuron_per_actuator(name):
    net = ModularNetwork(neuron="sadm", n_sensors=1)
    with pytest.raises(ValueError, match="first module"):
        GenomeSpec(net, Placement(name), 1, 2)
    spec = GenomeSpec(net, Placement(name), 2, 2)
    assert spec.outputs == [0, 1]


def test_zero_neurons_rejected():
    with pytest.raises(ValueError, match="at least one neuron"):
        GenomeSpec(ModularNetwork(neuron="sadm"), Placement("free"), 0, 0)


def test_front_module_needs_one_neuron_per_actuator():
    net = _grown()
    with pytest.raises(ValueError, match="front"):
        GenomeSpec(net, Placement("front"), 1, 2)
    # free and rear modules do not drive the outputs, so they may be smaller
    assert GenomeSpec(net, Placement("free"), 1, 2).outputs == [0, 1]
    assert GenomeSpec(net, Placement("rear"), 1, 2).outputs == [0, 1]


def test_outputs_free_rear_keep_front_moves_to_new_module():
    net = _grown(sizes=(2, 2))  # neurons 0-3, outputs on module 1: [0, 1]
    assert net.outputs == [0, 1]
    assert GenomeSpec(net, Placement("free"), 3, 2).outputs == [0, 1]
    assert GenomeSpec(net, Placement("rear"), 3, 2).outputs == [0, 1]
    assert GenomeSpec(net, Placement("front"), 3, 2).outputs == [4, 5]


def test_spec_uses_the_network_module_bounds():
    net = _grown(sizes=(2, 2))
    for name in PLACEMENTS:
        spec = GenomeSpec(net, Placement(name), 3, 2)
        want_in, want_out = _masks(name)
        assert torch.equal(spec.permit_in, want_in)
        assert torch.equal(spec.permit_out, want_out)
        assert spec.start == 4
