"""The TensorBoard dashboard, read back with TensorBoard's own reader (thesis figures as a live dashboard)."""

from __future__ import annotations

import pytest
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator
from tensorboard.plugins.hparams import plugin_data_pb2

from torchgrow.engine import simulate_network
from torchgrow.figures import body_legs_figure
from torchgrow.growth import Hooks, grow_network
from torchgrow.run.dashboard import Dashboard, hparam_values, key_hparams

SCALARS = {
    "fitness/best",
    "fitness/mean",
    "fitness/module_best",
    "perf/evals_per_s",
    "network/neurons",
    "network/connections",
}
IMAGES = {"legs/best", "figures/fitness_per_module", "network/graph"}


@pytest.fixture(scope="module")
def logged(tmp_path_factory):
    from omegaconf import OmegaConf

    from tests.conftest import tiny_config
    from torchgrow.config.validation import validate

    config = tiny_config(**{"growth.module_sizes": [2, 2], "growth.generations": 2})
    settings = validate(OmegaConf.create(config))
    log_dir = tmp_path_factory.mktemp("tb")
    dash = Dashboard(log_dir, config, max_fitness=settings.body.max_fitness)

    def on_module(record, network):
        sim = simulate_network(network, settings.body)
        dash.module(record, network, body_legs_figure(settings.body, sim.positions[:, 0], title="legs"))

    result = grow_network(settings, observers=[Hooks(generation=dash.generation, module_finished=on_module)])
    dash.close(
        hparams=config,
        metrics={"final/best_fitness": result.best_fitness, "final/neurons": result.network.n_neurons},
    )
    acc = EventAccumulator(str(log_dir), size_guidance={"images": 0, "scalars": 0, "tensors": 0})
    acc.Reload()
    return acc, result


def test_every_scalar_and_image_tag_is_in_the_event_file(logged):
    acc, result = logged
    tags = acc.Tags()
    assert SCALARS <= set(tags["scalars"]), SCALARS - set(tags["scalars"])
    assert IMAGES <= set(tags["images"]), IMAGES - set(tags["images"])
    assert "config/text_summary" in tags["tensors"]  # the config as a text table


def test_scalars_run_against_generation_and_against_module(logged):
    acc, result = logged
    best = acc.Scalars("fitness/best")
    assert len(best) == result.generations and best[-1].value == result.best_fitness
    assert [e.step for e in best] == sorted(e.step for e in best)
    modules = len(result.modules)
    for tag in ("fitness/module_best", "network/neurons", "network/connections", "module/generations"):
        assert [e.step for e in acc.Scalars(tag)] == list(range(1, modules + 1)), tag
    assert [e.value for e in acc.Scalars("fitness/module_best")] == [m.best_fitness for m in result.modules]
    assert acc.Scalars("network/neurons")[-1].value == result.network.n_neurons


def test_one_image_of_each_figure_per_module_as_png(logged):
    acc, result = logged
    for tag in IMAGES:
        images = acc.Images(tag)
        assert [i.step for i in images] == [m.index for m in result.modules], tag
        assert images[-1].encoded_image_string[:8] == b"\x89PNG\r\n\x1a\n" and images[-1].width > 200


def test_hparams_plugin_holds_the_config_and_the_final_metrics_in_the_run_itself(logged):
    acc, result = logged
    content = acc.PluginTagToContent("hparams")
    start = plugin_data_pb2.HParamsPluginData.FromString(content["_hparams_/session_start_info"])
    hp = start.session_start_info.hparams
    assert hp["growth.module_sizes"].string_value == "2:2" and hp["es.mu"].number_value == 10
    assert hp["body.name"].string_value == "biped"
    experiment = plugin_data_pb2.HParamsPluginData.FromString(content["_hparams_/experiment"]).experiment
    assert {m.name.tag for m in experiment.metric_infos} == {"final/best_fitness", "final/neurons"}
    assert acc.Scalars("final/best_fitness")[-1].value == result.best_fitness


def test_hparam_values_flattens_configs_to_plugin_types():
    flat = hparam_values({"growth": {"module_sizes": [2, 2, 3], "max_modules": None}, "seed": 3, "quiet": True})
    assert flat == {"growth.module_sizes": "2:2:3", "growth.max_modules": "null", "seed": 3, "quiet": True}


def test_key_hparams_keeps_the_settings_experiments_vary_plus_extra_keys():
    config = {"neuron": {"name": "mmm", "K": [0, 1]}, "es": {"mu": 10, "sigma": 0.05}, "seed": 2, "quiet": True}
    assert key_hparams(config) == {"neuron.name": "mmm", "es.mu": 10, "seed": 2}
    assert key_hparams(config, extra=["es.sigma", "+quiet"]) == {
        "neuron.name": "mmm",
        "es.mu": 10,
        "seed": 2,
        "es.sigma": 0.05,
        "quiet": True,
    }


def test_close_without_hparams_writes_no_hparams(tmp_path):
    dash = Dashboard(tmp_path, {"seed": 0})
    dash.close()
    acc = EventAccumulator(str(tmp_path))
    acc.Reload()
    with pytest.raises(KeyError):
        acc.PluginTagToContent("hparams")
    assert acc.Tags()["tensors"] == ["config/text_summary"]


def test_a_resumed_dashboard_writes_no_second_config_and_keeps_the_module_history(tmp_path):
    from torchgrow.growth import ModuleRecord
    from torchgrow.network.modular import ModularNetwork

    first = ModuleRecord(index=1, size=2, best_fitness=300.0, generations=5, evaluations=50, kept=True, wall_s=0.1)
    dash = Dashboard(tmp_path, {"seed": 0}, resumed=True, max_fitness=454, history=[first])
    second = ModuleRecord(index=2, size=2, best_fitness=320.0, generations=5, evaluations=50, kept=True, wall_s=0.1)
    dash.module(second, ModularNetwork(neuron="sadm"))
    assert [r.index for r in dash.records] == [1, 2]
    dash.close()
    acc = EventAccumulator(str(tmp_path), size_guidance={"images": 0})
    acc.Reload()
    assert "config/text_summary" not in acc.Tags()["tensors"]
    assert [i.step for i in acc.Images("figures/fitness_per_module")] == [2]
