"""Network files (appendix E "Save Network" / "Load Network"): round trip and validation."""

from __future__ import annotations

import json

import pytest
import torch

from torchgrow.bodies import Biped
from torchgrow.engine import simulate_network
from torchgrow.growth import grow_network
from torchgrow.network.file import FORMAT, VERSION, NetworkFileError, load_network, save_network


@pytest.fixture(scope="module")
def grown():
    from omegaconf import OmegaConf

    from tests.conftest import tiny_config
    from torchgrow.config.validation import validate

    settings = validate(OmegaConf.create(tiny_config(**{"growth.module_sizes": [2, 3]})))
    return grow_network(settings).network


def test_round_trip_is_exact_and_resimulates_to_the_same_fitness(grown, tmp_path):
    path = save_network(tmp_path / "net.json", grown, placement="free")
    loaded, data = load_network(path)
    assert data["format"] == FORMAT and data["version"] == VERSION and data["placement"] == "free"
    assert loaded.module_sizes == grown.module_sizes and loaded.outputs == grown.outputs
    for a, b in zip(grown.growth_modules, loaded.growth_modules, strict=False):
        for key, tensor in a.state_dict().items():
            assert torch.equal(tensor, b.state_dict()[key]), key
        assert b.frozen
    body = Biped(actuator=180)
    assert simulate_network(loaded, body).fitness.item() == simulate_network(grown, body).fitness.item()


def test_file_is_human_readable_json_with_neurons_and_connections(grown, tmp_path):
    path = save_network(tmp_path / "net.json", grown)
    data = json.loads(path.read_text())
    first = data["modules"][0]
    assert [n["id"] for n in first["neurons"]] == [0, 1]
    assert set(first["neurons"][0]) == {"id", "T", "P", "alpha"}
    assert all(set(c) == {"to", "from", "weight", "on"} for c in first["inputs"])
    assert path.read_text().count("\n") > 20  # indented, one field per line


def _mutate(tmp_path, grown, edit):
    path = save_network(tmp_path / "net.json", grown)
    data = json.loads(path.read_text())
    edit(data)
    path.write_text(json.dumps(data))
    return path


@pytest.mark.parametrize(
    "edit,message",
    [
        (lambda d: d.update(version=99), "version 99"),
        (lambda d: d.update(format="other"), "not a torchgrow-network"),
        (lambda d: d.update(neuron="nosuch"), "unknown neuron"),
        (lambda d: d["modules"][0]["neurons"][0].update(alpha=1.5), r"alpha must be in \[0, 1\)"),
        (lambda d: d["modules"][0]["neurons"][0].update(T=float("nan")), "finite"),
        (lambda d: d["modules"][1].update(start=7), "do not follow"),
        (lambda d: d["modules"][0]["inputs"][0].update({"from": "n9"}), "outside"),
        (lambda d: d["modules"][1]["drives"][0].update(to=5), "earlier neuron"),
        (lambda d: d.update(outputs=[0, 99]), "outputs"),
        (lambda d: d["modules"][0].pop("inputs"), "missing key 'inputs'"),
    ],
)
def test_invalid_files_raise_network_file_error_naming_the_file(grown, tmp_path, edit, message):
    path = _mutate(tmp_path, grown, edit)
    with pytest.raises(NetworkFileError, match=message) as info:
        load_network(path)
    assert str(path) in str(info.value)


def test_missing_and_truncated_files(grown, tmp_path):
    with pytest.raises(NetworkFileError, match="no such network file"):
        load_network(tmp_path / "absent.json")
    path = save_network(tmp_path / "net.json", grown)
    path.write_text(path.read_text()[:200])
    with pytest.raises(NetworkFileError, match="not a readable JSON"):
        load_network(path)


def test_a_body_given_to_save_network_is_recorded_and_rebuilds_from_the_file(grown, tmp_path):
    from torchgrow.bodies import make_body

    body = Biped(actuator=50, knee_reset=5)
    _, data = load_network(save_network(tmp_path / "net.json", grown, body=body))
    assert data["body"]["name"] == "biped" and data["body"]["settings"]["knee_reset"] == 5
    again = make_body(data["body"]["name"], **data["body"]["settings"])
    assert again.max_fitness == body.max_fitness == 417
    assert simulate_network(grown, again).fitness.item() == simulate_network(grown, body).fitness.item()
    _, raw = load_network(save_network(tmp_path / "raw.json", grown, body={"name": "mine"}))
    assert raw["body"] == {"name": "mine"}  # a dict is written as it is
