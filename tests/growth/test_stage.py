"""Stage options (thesis 8.2, 7.4, 8.3): isolated stages, networks loaded from files, copies, parts."""

from __future__ import annotations

import json

import pytest
import torch
from omegaconf import OmegaConf

from tests.conftest import tiny_config
from torchgrow.config.validation import ConfigError, validate
from torchgrow.growth import GrowthState, grow_network
from torchgrow.network.file import load_network, network_to_dict, save_network
from torchgrow.run.runner import grow

VISION = [
    {"name": "1x1", "body": {"name": "vision", "grid": 1}, "growth": {"module_sizes": [4, 4]}},
    {"name": "3x3", "isolated": True, "body": {"name": "vision", "grid": 3}, "growth": {"module_sizes": [4, 4]}},
]


def _vision(stages=VISION, **over):
    cfg = tiny_config(**{"neuron.name": "mp", "placement.name": "front", "growth.patience": 5, **over})
    cfg["body"] = {"name": "vision"}
    cfg["growth"].update(full_sensors=True, hear_sensors=True)
    cfg["stages"] = stages
    return cfg


def test_an_isolated_stage_grows_a_new_network_and_keeps_the_old_one_as_a_part():
    result = grow_network(validate(OmegaConf.create(_vision())))
    assert list(result.parts) == ["1x1"]
    first, second = result.parts["1x1"], result.network
    assert first.n_sensors == 1 and second.n_sensors == 9
    assert first.module_sizes == result.stages[0].module_sizes
    assert second.module_sizes == result.stages[1].module_sizes
    assert second.outputs == [second.n_neurons - 4 + i for i in range(4)]  # front: the newest module's
    w_s, _, _ = second.dense()
    assert bool((w_s[:4] != 0).all())  # the stage's first module hears every pixel, always


def test_the_run_writes_each_part_and_a_checkpoint_carries_them(tmp_path):
    summary = grow(OmegaConf.create(_vision(**{"growth.generations": 1})), tmp_path, stream=open("/dev/null", "w"))
    assert summary["parts"] == {"1x1": "parts/1x1.json"}
    part, data = load_network(tmp_path / "parts" / "1x1.json")
    assert data["meta"]["stage"] == "1x1" and part.n_sensors == 1
    assert len(summary["stages"]) == 2 and summary["body"]["name"] == "vision"
    assert (tmp_path / "legs.png").exists()
    state = grow_network(validate(OmegaConf.create(_vision(**{"growth.generations": 0}))))
    again = GrowthState.from_dict(state.to_dict(), "cpu")
    assert json.dumps(network_to_dict(again.parts["1x1"])) == json.dumps(network_to_dict(state.parts["1x1"]))


def test_a_stage_can_start_from_a_saved_network_and_ends_at_once_when_it_masters_the_body(tmp_path):
    done = grow_network(validate(OmegaConf.create(_vision(VISION[:1], **{"growth.generations": 30}))))
    assert done.best_fitness == 20  # mp front masters the 1x1 stage within this budget
    path = save_network(tmp_path / "vision.json", done.network)
    loaded = [{**VISION[0], "source": str(path)}, VISION[1]]
    result = grow_network(validate(OmegaConf.create(_vision(loaded))))
    assert result.stages[0].module_sizes == [] and result.stages[0].generations == 0
    assert result.stages[0].best_fitness == 20
    before = network_to_dict(load_network(path)[0])
    assert json.dumps(network_to_dict(result.parts["1x1"])) == json.dumps(before)


def test_stage_options_are_checked(tmp_path):
    with pytest.raises(ConfigError, match=r"stages\[0\].source='nowhere.json': no such network file"):
        validate(OmegaConf.create(_vision([{**VISION[0], "source": "nowhere.json"}])))
    path = tmp_path / "n.json"
    path.write_text("{}")
    with pytest.raises(ConfigError, match="set isolated: true"):
        validate(OmegaConf.create(_vision([VISION[0], {**VISION[1], "isolated": False, "source": str(path)}])))
    with pytest.raises(ConfigError, match="copies=2: nothing to copy"):
        validate(OmegaConf.create(_vision([{**VISION[0], "copies": 2}])))
    bad = _vision()
    bad["growth"]["full_sensors"] = "yes"
    with pytest.raises(ConfigError, match="growth.full_sensors='yes'"):
        validate(OmegaConf.create(bad))


def test_a_stage_may_name_another_body_without_inheriting_the_top_level_settings():
    stages = [VISION[0], {"name": "walk", "isolated": True, "body": {"name": "biped"}, "growth": {"module_sizes": [2]}}]
    settings = validate(OmegaConf.create(_vision(stages)))
    assert settings.stages[1].body.name == "biped" and settings.stages[1].body.n_actuators == 2
    result = grow_network(settings)
    assert result.network.n_sensors == 0 and result.parts["1x1"].n_sensors == 1
    assert torch.is_tensor(result.network.dense()[1])
