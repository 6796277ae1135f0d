"""Growth on rough ground (thesis 5.5): a stage on top of the flat network, deterministic and resumable."""

from __future__ import annotations

import pytest

pytest.importorskip("mujoco")

from tests.conftest import grow_and_resume  # noqa: E402
from tests.growth.test_physics_growth import _net, _settings  # noqa: E402
from torchgrow.growth import grow_network  # noqa: E402
from torchgrow.network.file import network_to_dict  # noqa: E402

pytestmark = pytest.mark.integration  # MuJoCo growth runs

TINY_ROUGH = ("stages.1.body.terrain.holdout=3", "stages.1.body.terrain.episodes=2")


def test_the_rough_stage_grows_on_the_frozen_flat_network_the_same_every_time():
    a = grow_network(_settings("mujoco_trot_rough", *TINY_ROUGH))
    b = grow_network(_settings("mujoco_trot_rough", *TINY_ROUGH))
    assert _net(a) == _net(b)
    assert [m.best_fitness for m in a.modules] == [m.best_fitness for m in b.modules]
    net = a.network
    assert net.n_sensors == 4 + 4 + 2  # the rough stage's body adds the feet's touch and the torso's tilt
    heard = [m.n_sensors for m in net.growth_modules]
    assert heard[0] == 4 and heard[-1] == 10 and heard == sorted(heard)
    assert any(m.stage == 1 for m in a.modules)
    flat = grow_network(_settings("mujoco_trot", "growth.generations=3", "growth.max_modules=2"))
    k = len(flat.network.growth_modules)
    assert heard[:k] == [4] * k  # stage 1 is mujoco_trot's plan on the same draws: its modules, bit for bit
    assert network_to_dict(net)["modules"][:k] == network_to_dict(flat.network)["modules"]
    c = grow_network(_settings("mujoco_trot_rough", *TINY_ROUGH, "seed=1"))
    assert _net(c) != _net(a)


def test_a_run_resumed_in_the_rough_stage_gives_the_same_network():
    settings = _settings("mujoco_trot_rough", *TINY_ROUGH)
    full, resumed = grow_and_resume(
        settings, lambda st: st.stage == 1 and st.current is not None and st.current.generations == 2
    )
    assert _net(full) == _net(resumed)
    assert [m.best_fitness for m in full.modules] == [m.best_fitness for m in resumed.modules]
