"""``BatchedLocomotion`` reproduces Gymnasium's MuJoCo v5 locomotion envs bit for bit (``gymnasium.make``).

For each of the five envs, three gymnasium envs are reset with seeds 0, 1 and 2; their start qpos/qvel are
set in one batched env of n=3 copies, and each copy plays its own action sequence (1,000 steps drawn
uniform in the action space from a seeded numpy generator, times a per-env scale, as float32 like the
action space) in both.  Observation, reward, termination and every info entry are compared at every step
with ``assert_array_equal``: **exact**, not within a tolerance.  Exact is what to expect: the model is
compiled from the same XML file, each copy's ``mj_step`` calls start from its complete integration state
(``mujoco.batch`` loads each copy's state row, warm start included, into an MjData: its bits are those of one
MjData per copy), the terms are computed in gymnasium's order and dtypes (``terms.py``), and Ant's
``cfrc_ext`` comes from ``mj_rnePostConstraint`` on each copy's own MjData after the step, as gymnasium's
(``forces.py``).

Hopper, Walker2d and Ant terminate when they fall.  Both sides must flag the same copies at the same steps,
and since gymnasium's env keeps stepping after it (nothing stops it), both go on to 1,000 steps and are
compared there too: 3,000 compared steps per env, fallen bodies and their contacts included.  Within the
episodes (up to and including each copy's first termination) the scales are chosen so that at least 200
steps are compared per env (``SCALES``: Hopper at 0.05 compares 286, Walker2d at 0.02 248, Ant at 0.7 1,182,
Swimmer and HalfCheetah, which never terminate, all 3,000; at full scale Hopper and Walker2d fall within some
20 steps and Ant's three copies within 198 steps together).  A second test replays 200 steps of each env
with non-default v5 keywords, and a third checks that the batched reset draws gymnasium's start states from
the same generator.
"""

from __future__ import annotations

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")
pytest.importorskip("mujoco")

from torchgrow.bodies.gym.locomotion import ENV_IDS, BatchedLocomotion  # noqa: E402

pytestmark = pytest.mark.integration  # MuJoCo physics

SEEDS = (0, 1, 2)
STEPS = 1000
SCALES = {"Swimmer-v5": 1.0, "Hopper-v5": 0.05, "HalfCheetah-v5": 1.0, "Walker2d-v5": 0.02, "Ant-v5": 0.7}
"""Each env's action scale, so that at least ``MIN_IN_EPISODE`` steps are compared within episodes."""
MIN_IN_EPISODE = 200

OVERRIDES = {
    "Swimmer-v5": {
        "forward_reward_weight": 2.0,
        "ctrl_cost_weight": 0.01,
        "reset_noise_scale": 0.3,
        "exclude_current_positions_from_observation": False,
        "frame_skip": 2,
    },
    "Hopper-v5": {
        "terminate_when_unhealthy": False,
        "healthy_reward": 0.5,
        "healthy_z_range": (0.5, float("inf")),
        "healthy_angle_range": (-0.5, 0.5),
        "healthy_state_range": (-50.0, 50.0),
        "ctrl_cost_weight": 0.01,
    },
    "HalfCheetah-v5": {
        "forward_reward_weight": 0.5,
        "ctrl_cost_weight": 0.5,
        "exclude_current_positions_from_observation": False,
    },
    "Walker2d-v5": {
        "xml_file": "walker2d.xml",
        "terminate_when_unhealthy": False,
        "healthy_z_range": (0.5, 2.5),
        "healthy_angle_range": (-1.5, 1.5),
    },
    "Ant-v5": {
        "include_cfrc_ext_in_observation": False,
        "contact_cost_weight": 1e-3,
        "contact_force_range": (-0.5, 0.5),
        "main_body": "torso",
        "healthy_z_range": (0.3, 1.0),
        "terminate_when_unhealthy": False,
        "exclude_current_positions_from_observation": False,
    },
}
"""Non-default v5 keywords for each env (Walker2d on the v4 model file, ``walker2d.xml``)."""


@pytest.fixture(autouse=True)
def _log_elsewhere(tmp_path, monkeypatch):
    """Run in a temporary folder: MuJoCo writes its warnings (half_cheetah.xml's deprecated ``settotalmass``) to
    ``MUJOCO_LOG.TXT`` in the working directory, which would otherwise be the checkout."""
    monkeypatch.chdir(tmp_path)


def _replay(env_id: str, steps: int, scale: float, **v5_kwargs) -> int:
    """Play ``steps`` steps in gymnasium and in the batch, asserting equality; the steps compared within episodes."""
    envs = [gymnasium.make(env_id, **v5_kwargs) for _ in SEEDS]
    start = np.stack([env.reset(seed=seed)[0] for env, seed in zip(envs, SEEDS, strict=True)])
    qpos = np.stack([env.unwrapped.data.qpos.copy() for env in envs])
    qvel = np.stack([env.unwrapped.data.qvel.copy() for env in envs])
    batched = BatchedLocomotion(env_id, len(SEEDS), **v5_kwargs)
    np.testing.assert_array_equal(batched.set_state(qpos, qvel), start)
    space = envs[0].action_space
    rng = np.random.default_rng(1234)
    actions = (scale * rng.uniform(space.low, space.high, size=(len(SEEDS), steps, space.shape[0]))).astype(space.dtype)
    ended = np.full(len(SEEDS), -1)
    for t in range(steps):
        results = [env.step(actions[i, t]) for i, env in enumerate(envs)]
        obs, reward, terminated, info = batched.step(actions[:, t])
        where = f"{env_id} step {t}"
        np.testing.assert_array_equal(obs, np.stack([r[0] for r in results]), err_msg=where)
        np.testing.assert_array_equal(reward, np.array([r[1] for r in results]), err_msg=where)
        np.testing.assert_array_equal(terminated, np.array([r[2] for r in results]), err_msg=where)
        assert list(info) == list(results[0][4]), where
        for key in info:
            np.testing.assert_array_equal(info[key], np.array([r[4][key] for r in results]), err_msg=f"{where} {key}")
        ended[(ended < 0) & terminated] = t
    for env in envs:
        env.close()
    return int(np.where(ended < 0, steps, ended + 1).sum())


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_thousand_steps_are_gymnasiums_bits(env_id: str) -> None:
    """Obs, reward, termination and info are gymnasium's exactly at each of 1,000 steps of three copies."""
    in_episode = _replay(env_id, STEPS, SCALES[env_id])
    assert in_episode >= MIN_IN_EPISODE, f"{env_id}: only {in_episode} steps within episodes"


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_v5_keywords_are_reproduced(env_id: str) -> None:
    """Non-default v5 keywords change the batch as they change ``gymnasium.make(env_id, **kwargs)``: exactly."""
    _replay(env_id, 200, SCALES[env_id], **OVERRIDES[env_id])


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_reset_draws_gymnasiums_start_states(env_id: str) -> None:
    """Copy i of ``reset(default_rng(s))`` is gymnasium's (i+1)-th reset after ``reset(seed=s)``: same noise.

    gymnasium's env is stepped between its resets (a step draws nothing from its generator): its reset
    observation is still the batch's, Ant's contact forces included (zero after ``mj_resetData``).
    """
    env = gymnasium.make(env_id)
    batched = BatchedLocomotion(env_id, 3)
    obs = batched.reset(np.random.default_rng(7))
    for i in range(3):
        expected, _ = env.reset(seed=7) if i == 0 else env.reset()
        np.testing.assert_array_equal(obs[i], expected)
        np.testing.assert_array_equal(batched.qpos[i], env.unwrapped.data.qpos)
        np.testing.assert_array_equal(batched.qvel[i], env.unwrapped.data.qvel)
        for _ in range(20):  # the next reset follows steps
            env.step(env.action_space.high)
    env.close()


def test_max_episode_steps_is_the_registrys() -> None:
    """``max_episode_steps`` is the TimeLimit gymnasium's registry gives each env (1,000 for all five)."""
    for env_id in ENV_IDS:
        assert BatchedLocomotion(env_id, 1).max_episode_steps == gymnasium.spec(env_id).max_episode_steps == 1000
