"""``BatchedLocomotion``'s inputs: reset noise from the given generator only, and clear refusals of bad input.

The refusals of an unknown env id or keyword come before any model is built and need neither gymnasium nor
MuJoCo; the rest build an env (the XML is gymnasium's) and skip without them.
"""

from __future__ import annotations

import inspect

import numpy as np
import pytest

from torchgrow.bodies.gym.locomotion import ENV_IDS, SPECS, BatchedLocomotion
from torchgrow.bodies.gym.locomotion.specs import RENDERING


@pytest.fixture(autouse=True)
def _log_elsewhere(tmp_path, monkeypatch):
    """Run in a temporary folder: MuJoCo writes its warnings (half_cheetah.xml's deprecated ``settotalmass``) to
    ``MUJOCO_LOG.TXT`` in the working directory, which would otherwise be the checkout."""
    monkeypatch.chdir(tmp_path)


def _needs_physics() -> None:
    pytest.importorskip("gymnasium")
    pytest.importorskip("mujoco")


def test_unknown_env_id_is_refused_naming_it_and_the_ids() -> None:
    with pytest.raises(ValueError, match=r"'Humanoid-v5' is not reproduced: choose one of Swimmer-v5, Hopper-v5"):
        BatchedLocomotion("Humanoid-v5", 2)


def test_unknown_keyword_is_refused_naming_it_and_the_accepted_ones() -> None:
    with pytest.raises(ValueError, match=r"unknown keyword 'ctrl_weight'.* ctrl_cost_weight, reset_noise_scale"):
        BatchedLocomotion("HalfCheetah-v5", 2, ctrl_weight=0.2)
    with pytest.raises(ValueError, match=r"unknown keyword 'contact_cost_weight'"):  # an Ant keyword on Hopper
        BatchedLocomotion("Hopper-v5", 2, contact_cost_weight=0.1)
    with pytest.raises(ValueError, match=r"'render_mode' is a rendering option"):
        BatchedLocomotion("Ant-v5", 2, render_mode="rgb_array")
    with pytest.raises(ValueError, match=r"healthy_z_range must be a \(min, max\) pair, got \(0.5,\)"):
        BatchedLocomotion("Walker2d-v5", 2, healthy_z_range=(0.5,))


def test_defaults_are_the_v5_constructors() -> None:
    """Every keyword default is the v5 constructor's, and every constructor keyword but rendering's is accepted."""
    gymnasium = pytest.importorskip("gymnasium")
    for env_id, spec in SPECS.items():
        entry = gymnasium.spec(env_id).entry_point
        module, name = entry.split(":")
        assert spec.source == module.replace(".", "/") + ".py"
        params = inspect.signature(getattr(__import__(module, fromlist=[name]), name).__init__).parameters
        v5 = {k: p.default for k, p in params.items() if p.default is not inspect.Parameter.empty}
        assert {k: v for k, v in v5.items() if k not in RENDERING} == dict(spec.defaults), env_id


@pytest.mark.integration
def test_bad_shapes_and_counts_are_refused_naming_what_was_expected() -> None:
    _needs_physics()
    env = BatchedLocomotion("Ant-v5", 3, threads=1)
    with pytest.raises(ValueError, match=r"action has shape \(3, 6\), expected \(n, act_dim\) = \(3, 8\)"):
        env.step(np.zeros((3, 6)))
    with pytest.raises(ValueError, match=r"action has shape \(8,\), expected"):
        env.step(np.zeros(8))
    with pytest.raises(ValueError, match=r"qpos has shape \(3, 14\), expected \(3, 15\)"):
        env.set_state(np.zeros((3, 14)), np.zeros((3, 14)))
    with pytest.raises(ValueError, match=r"qvel has shape \(2, 14\), expected \(3, 14\)"):
        env.set_state(np.zeros((3, 15)), np.zeros((2, 14)))
    with pytest.raises(ValueError, match=r"n must be a positive int .* got 0"):
        BatchedLocomotion("Ant-v5", 0)
    with pytest.raises(ValueError, match=r"threads must be a positive int or None .* got 0"):
        BatchedLocomotion("Ant-v5", 2, threads=0)
    with pytest.raises(TypeError, match=r"rng must be a numpy.random.Generator"):
        env.reset(np.random.RandomState(0))
    with pytest.raises(TypeError, match=r"rng must be a numpy.random.Generator .* got 0"):
        env.reset(0)


@pytest.mark.integration
@pytest.mark.parametrize("env_id", ENV_IDS)
def test_reset_noise_comes_from_the_given_generator(env_id: str) -> None:
    """Same seed, same start states; another seed, others; the copies differ; numpy's global state is untouched."""
    _needs_physics()
    env = BatchedLocomotion(env_id, 4, threads=1)
    np.random.seed(0)
    global_state = np.random.get_state()[1].copy()
    first = env.reset(np.random.default_rng(3)), env.qpos, env.qvel
    again = env.reset(np.random.default_rng(3)), env.qpos, env.qvel
    other = env.reset(np.random.default_rng(4)), env.qpos, env.qvel
    np.testing.assert_array_equal(np.random.get_state()[1], global_state)
    for a, b in zip(first, again, strict=True):
        np.testing.assert_array_equal(a, b)
    assert not np.array_equal(first[0], other[0])
    for a, c in zip(first[1:], other[1:], strict=True):  # qpos, qvel: continuous noise, so no entry repeats
        assert not np.any(a == c)
        assert len(np.unique(a, axis=0)) == 4  # each copy its own draw
    scale = SPECS[env_id].defaults["reset_noise_scale"]
    qpos, qvel = first[1], first[2]
    assert np.all(np.abs(qpos - env.init_qpos) <= scale)
    if not SPECS[env_id].qvel_normal:
        assert np.all(np.abs(qvel) <= scale)
