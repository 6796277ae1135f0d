"""The growth loop (thesis 5.6): monotone fitness, stopping rules, determinism."""

from __future__ import annotations

import json

import torch

from tests.conftest import grow_and_resume, tiny_config
from torchgrow.growth import at_maximum, grow_network
from torchgrow.network.file import network_to_dict


def test_best_fitness_never_falls_when_modules_are_added(tiny_settings):
    for placement in ("free", "rear", "front"):
        result = grow_network(
            tiny_settings(**{"placement.name": placement, "growth.module_sizes": [2, 2, 2, 2], "growth.patience": 5})
        )
        best = [m.best_fitness for m in result.modules if m.kept]
        assert best == sorted(best), (placement, best)
        assert result.best_fitness == max(m.best_fitness for m in result.modules)


def test_same_seed_same_network_different_seed_differs(tiny_settings):
    a = network_to_dict(grow_network(tiny_settings()).network)
    b = network_to_dict(grow_network(tiny_settings()).network)
    c = network_to_dict(grow_network(tiny_settings(seed=1)).network)
    assert json.dumps(a) == json.dumps(b)
    assert json.dumps(a) != json.dumps(c)


def test_growth_stops_at_the_maximum_and_after_patience(tiny_settings):
    # a 5-step episode is mastered at once: max fitness 0 (no leg reaches the band)
    result = grow_network(tiny_settings(**{"body.steps": 5}))
    assert result.max_fitness == 0 and len(result.modules) == 1
    # with no gain possible past the first module, patience 1 stops after the second
    result = grow_network(
        tiny_settings(
            **{"body.steps": 47, "growth.module_sizes": [2, 2, 2, 2], "growth.patience": 1, "growth.generations": 0}
        )
    )
    assert len(result.modules) <= 4
    gains = [b.best_fitness > a.best_fitness for a, b in zip(result.modules, result.modules[1:], strict=False)]
    if len(result.modules) < 4:
        assert not gains[-1]


def test_plan_beyond_the_list_uses_default_size(tiny_settings):
    settings = tiny_settings(
        **{
            "growth.module_sizes": [2],
            "growth.max_modules": 3,
            "growth.default_size": 1,
            "growth.patience": 5,
            "growth.generations": 1,
        }
    )
    result = grow_network(settings)
    assert [m.size for m in result.modules] == [2, 1, 1]
    assert result.network.module_sizes == [2, 1, 1]
    assert result.evaluations == sum(m.evaluations for m in result.modules) == 3 * (50 + 40)


def test_front_modules_need_one_neuron_per_actuator(tiny_settings):
    import pytest

    with pytest.raises(ValueError, match="under front placement every module drives the body's 2 actuators"):
        grow_network(tiny_settings(**{"placement.name": "front", "growth.module_sizes": [2, 1]}))


def test_outputs_follow_the_placement(tiny_settings):
    free = grow_network(tiny_settings(**{"growth.module_sizes": [2, 2], "growth.patience": 5})).network
    front = grow_network(
        tiny_settings(
            **{"placement.name": "front", "growth.module_sizes": [2, 3], "growth.patience": 5, "body.actuator": 50}
        )
    ).network
    assert free.outputs == [0, 1]
    if len(front.growth_modules) == 2:
        assert front.outputs == [2, 3]
    assert torch.is_tensor(free.growth_modules[0].w_in)
    assert tiny_config()["growth"]["generations"] == 3


def test_library_use_as_in_the_readme(tmp_path):
    import torchgrow

    settings = torchgrow.validate(
        {
            "body": {"name": "biped", "actuator": 180},
            "neuron": {"name": "sadm"},
            "placement": {"name": "free"},
            "es": {"mu": 10, "lam": 30},
            "growth": {"module_sizes": [2, 2], "generations": 2},
            "seed": 0,
        }
    )
    result = torchgrow.grow_network(settings)
    torchgrow.save_network(tmp_path / "net.json", result.network)
    net, _ = torchgrow.load_network(tmp_path / "net.json")
    assert torchgrow.simulate_network(net, settings.body).fitness.item() == result.best_fitness


def test_a_fractional_maximum_is_reached_up_to_float32_rounding():
    # the trot's maximum 454 2/3 (float64) as float32 fitness sums it: 454.66665649...
    trot_max = 454 + 2 / 3
    as_float32 = float(torch.tensor(trot_max, dtype=torch.float32))
    assert as_float32 < trot_max and at_maximum(as_float32, trot_max)
    assert at_maximum(trot_max, trot_max) and at_maximum(455.0, trot_max)
    assert not at_maximum(454.5, trot_max) and not at_maximum(271.99, 272.0)


def test_restarts_start_afresh_and_keep_the_best_attempt(tiny_settings):
    base = {"growth.module_sizes": [2], "growth.generations": 2, "body.gait": "jump"}
    single = grow_network(tiny_settings(**base))
    restarted = grow_network(tiny_settings(**base, **{"growth.restarts": 3}))
    (one,), (many,) = single.modules, restarted.modules
    assert one.attempts == 1 and many.attempts == 4
    # every attempt: a fresh population (generation 0) and 2 generations of 40 children
    assert many.generations == 4 * 3 and many.evaluations == 4 * (50 + 2 * 40)
    # the first attempt draws exactly what the single run drew, so the best can only rise
    assert many.best_fitness >= one.best_fitness
    assert restarted.best_fitness == many.best_fitness
    frozen = restarted.network.growth_modules[0]
    from torchgrow.engine import simulate_network

    body = tiny_settings(**base).body
    assert float(simulate_network(restarted.network, body).fitness[0]) == many.best_fitness
    assert frozen.size == 2


def test_restarts_stop_at_the_maximum(tiny_settings):
    # a 5-step episode is mastered by the first population: no restart is spent
    result = grow_network(tiny_settings(**{"body.steps": 5, "growth.restarts": 4}))
    assert [m.attempts for m in result.modules] == [1]


def test_restarts_resume_exactly_from_a_checkpoint_inside_a_later_attempt(tiny_settings):
    settings = tiny_settings(**{"growth.module_sizes": [2, 2], "growth.generations": 2, "growth.restarts": 2})

    def in_second_attempt(state):
        return state.current is not None and state.current.attempt == 1 and state.current.held is not None

    full, resumed = grow_and_resume(settings, in_second_attempt)
    assert json.dumps(network_to_dict(resumed.network)) == json.dumps(network_to_dict(full.network))
    untimed = [{k: v for k, v in vars(m).items() if k != "wall_s"} for m in full.modules]
    assert [{k: v for k, v in vars(m).items() if k != "wall_s"} for m in resumed.modules] == untimed
