"""The batched classic-control envs reproduce Gymnasium's (``gymnasium.make``) bit for bit.

For each of the five envs, three gymnasium envs are reset with seeds 0, 1 and 2 and one batch of n=3 with
the same seeds (``SeededVector``, each copy's start drawn from ``seeding.np_random(seed)``).  Each copy
plays its own actions for the env's whole ``max_episode_steps``: copy 0 draws them uniform (Box actions
from 1.25 times the bounds, so that the env's clipping is played too), copies 1 and 2 pump energy from the
observation (push with the velocity, one of them with random steps mixed in), so that episodes reach their
goals and terminate.  Observation, reward, termination and truncation are compared at every step with
``assert_array_equal``: **exact**, not within a tolerance.  Exact is what to expect: each update is the
env's own expression on arrays in place of scalars, in its order and dtypes (NumPy's elementwise
arithmetic is correctly rounded and its transcendental loops give the scalar calls' bits here), and the
starts come from the same generator.  Gymnasium's env keeps stepping after a termination, as the batch
does, and both are compared there too.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
import torch

gymnasium = pytest.importorskip("gymnasium")

from tests.bodies.gym.candidates import scores  # noqa: E402
from torchgrow.bodies.gym.classic import CLASSIC  # noqa: E402
from torchgrow.bodies.gym.classic.base import scalar_square  # noqa: E402
from torchgrow.bodies.gym.vector import SeededVector, batched_vector  # noqa: E402

SEEDS = (0, 1, 2)


def _policy(env_id: str, obs: np.ndarray, i: int, rng: np.random.Generator, space) -> np.ndarray:
    """Copy ``i``'s action on ``obs``: random (copy 0), or pushing with the motion (copies 1, 2)."""
    if i == 0 or (i == 2 and rng.random() < 0.3):
        if hasattr(space, "n"):
            return np.int64(rng.integers(space.n))
        return (1.25 * rng.uniform(space.low, space.high)).astype(space.dtype)
    column = {"CartPole-v1": 2, "Acrobot-v1": 5, "Pendulum-v1": 2}.get(env_id, 1)
    velocity = -obs[column] if env_id == "CartPole-v1" else obs[column]  # CartPole: push the pole over
    if hasattr(space, "n"):
        return np.int64(space.n - 1 if velocity >= 0 else 0)
    return np.full(space.shape, space.high if velocity >= 0 else space.low, dtype=space.dtype)


@pytest.mark.parametrize("env_id", list(CLASSIC))
def test_every_step_of_an_episode_is_gymnasiums_bits(env_id: str) -> None:
    envs = [gymnasium.make(env_id) for _ in SEEDS]
    want = np.stack([env.reset(seed=s)[0] for env, s in zip(envs, SEEDS, strict=True)])
    vec = batched_vector(env_id, len(SEEDS))
    obs, _ = vec.reset(seed=list(SEEDS))
    np.testing.assert_array_equal(obs, want)
    assert obs.dtype == want.dtype
    space, steps = envs[0].action_space, envs[0].spec.max_episode_steps
    rng = np.random.default_rng(1234)
    ended, clipped = np.full(len(SEEDS), -1), 0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # gymnasium warns of steps after a termination
        for t in range(steps):
            actions = [_policy(env_id, obs[i], i, rng, space) for i in range(len(SEEDS))]
            if not hasattr(space, "n"):
                clipped += int(sum(bool((np.abs(a) > space.high).any()) for a in actions))
            results = [env.step(a) for env, a in zip(envs, actions, strict=True)]
            obs, reward, terminated, truncated, _ = vec.step(np.stack(actions))
            where = f"{env_id} step {t}"
            np.testing.assert_array_equal(obs, np.stack([r[0] for r in results]), err_msg=where)
            np.testing.assert_array_equal(reward, np.array([r[1] for r in results], dtype=np.float64), err_msg=where)
            np.testing.assert_array_equal(terminated, np.array([r[2] for r in results]), err_msg=where)
            np.testing.assert_array_equal(truncated, np.array([r[3] for r in results]), err_msg=where)
            ended[(ended < 0) & terminated] = t
    assert bool(truncated.all()), f"{env_id}: not truncated at its limit, {steps}"
    if env_id != "Pendulum-v1":  # Pendulum never terminates; every other env must end an episode here
        assert bool((ended >= 0).any()), f"{env_id}: no copy terminated in {steps} steps"
    if not hasattr(space, "n"):
        assert clipped > 0, f"{env_id}: no action beyond the bounds was played"


@pytest.mark.parametrize("env_id", list(CLASSIC))
def test_a_reset_seed_gives_gymnasiums_start(env_id: str) -> None:
    vec = batched_vector(env_id, 3)
    obs, _ = vec.reset(seed=[7, 0, 7])
    for i, s in enumerate((7, 0, 7)):
        np.testing.assert_array_equal(obs[i], gymnasium.make(env_id).reset(seed=s)[0])


def test_a_wrong_seed_list_or_action_shape_is_refused_in_one_line() -> None:
    vec = batched_vector("Pendulum-v1", 2)
    assert isinstance(vec, SeededVector)
    with pytest.raises(ValueError, match=r"^seed=3: expected 2 integer reset seeds \(one per copy\)$"):
        vec.reset(seed=3)
    vec.reset(seed=[1, 2])
    with pytest.raises(ValueError, match=r"^Pendulum-v1: action has shape \(2,\), expected \(2, 1\)$"):
        vec.step(np.zeros(2, dtype=np.float32))
    with pytest.raises(ValueError, match=r"^n must be a positive int \(the number of copies\), got 0$"):
        CLASSIC["Acrobot-v1"](0)


@pytest.mark.parametrize(
    ("env_id", "settings"),
    [
        ("CartPole-v1", {"episodes": 2, "seeds": [4, 9]}),
        ("Acrobot-v1", {"max_steps": 200, "episodes": 2, "seeds": [1, 2], "ticks": 2}),
        ("Pendulum-v1", {"episodes": 2, "seeds": [5, 6], "decode": "rate", "window": 4, "neurons": 8}),
        ("MountainCar-v0", {"seeds": [3], "obs_norm": "bounds"}),
        (
            "MountainCarContinuous-v0",
            {"max_steps": 300, "seeds": [8], "decode": "counter", "positions": 5, "neurons": 8},
        ),
    ],
)
def test_a_gym_body_scores_the_same_candidates_in_the_batch_exactly_as_in_sync(env_id, settings):
    got, got_len = scores(env_id, "batch", **settings)
    want, want_len = scores(env_id, "sync", **settings)
    assert torch.equal(got, want) and torch.equal(got_len, want_len)
    assert len(set(got.tolist())) > 1 or env_id == "MountainCar-v0"  # the candidates differ (MountainCar: all -200)


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_scalar_square_is_numpy_s_scalar_power_where_the_array_square_is_not(dtype) -> None:
    x = np.random.default_rng(0).uniform(-10.0, 10.0, 20_000).astype(dtype)
    if dtype is np.float64:  # the C library's pow, through Python's math
        want = np.array([math.pow(t, 2.0) for t in x.tolist()])
    else:  # numpy's float32 scalar arithmetic on one value at a time
        want = np.array([np.float32(t) ** np.float32(2.0) for t in x.tolist()], dtype=np.float32)
    got = scalar_square(x)
    assert got.dtype == dtype and np.array_equal(got, want)
    assert (x * x != want).any()  # the array square differs somewhere: why the envs need scalar_square
