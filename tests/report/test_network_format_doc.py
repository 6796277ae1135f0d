"""docs/network-format.md's update rule, checked on a network written in the documented format (5.2, 5.4)."""

from __future__ import annotations

from torchgrow.bodies import make_body
from torchgrow.engine import simulate_network
from torchgrow.network.file import network_from_dict


def _sadm(neuron: int, threshold: float) -> dict:
    return {"id": neuron, "T": threshold, "P": 0.0, "alpha": 0.0}


def _file(outputs: list[int]) -> dict:
    """n0 always fires (T < 0); n1 fires when n0 fired the step before; n2 never fires."""
    module = {
        "id": 1,
        "start": 0,
        "size": 3,
        "n_sensors": 0,
        "neurons": [_sadm(0, -1.0), _sadm(1, 0.5), _sadm(2, 5.0)],
        "inputs": [{"to": 1, "from": "n0", "weight": 1.0, "on": True}],
        "drives": [],
    }
    head = {"format": "torchgrow-network", "version": 1, "neuron": "sadm", "n_sensors": 0}
    return {**head, "outputs": outputs, "modules": [module]}


def test_every_neuron_hears_the_outputs_of_the_step_before():
    net = network_from_dict(_file([1, 2]), source="doc")
    sim = simulate_network(net, make_body("biped", actuator=180, range=1))
    y = sim.outputs[:, 0]
    assert y[:, 0].tolist() == [1.0] * 500  # n0 fires from step 0
    assert y[0, 1] == 0 and bool((y[1:, 1] == 1).all())  # n1 hears n0's step k - 1: silent at step 0 (rest 0)


def test_only_output_neurons_drive_the_hips_which_run_from_0_to_n_inclusive():
    body = make_body("biped", actuator=180, range=1)
    hips = simulate_network(network_from_dict(_file([1, 2]), source="doc"), body).positions[:, 0]
    assert hips[:3, 0].tolist() == [0.0, 1.0, 2.0]  # left follows n1 (one step late), not the hidden n0
    assert float(hips[:, 0].max()) == 180 == body.describe()["positions"] and float(hips[-1, 0]) == 180
    assert float(hips[:, 1].max()) == 0  # right: n2 never fires, the hip stays fully forward at 0
    hips = simulate_network(network_from_dict(_file([0, 2]), source="doc"), body).positions[:, 0]
    assert hips[:2, 0].tolist() == [1.0, 2.0]  # n0 as the output: back from step 0
