"""body=gym on the MuJoCo v5 locomotion envs: ``vectorization: batch`` scores as Gymnasium's ``sync`` does."""

from __future__ import annotations

import numpy as np
import pytest
import torch

gymnasium = pytest.importorskip("gymnasium")
pytest.importorskip("mujoco")

from tests.bodies.gym.candidates import scores  # noqa: E402
from torchgrow.bodies import make_body  # noqa: E402
from torchgrow.bodies.gym.vector import batched_vector  # noqa: E402

pytestmark = pytest.mark.integration  # MuJoCo physics

CPU = torch.device("cpu")


@pytest.mark.parametrize(
    ("env_id", "settings"),
    [
        ("Swimmer-v5", {"max_steps": 60, "episodes": 2, "seeds": [4, 9], "ticks": 2}),
        ("Hopper-v5", {"max_steps": 150, "episodes": 2, "seeds": [1, 2], "decode": "rate", "window": 2, "ticks": 2}),
    ],
)
def test_batch_scores_the_same_candidates_on_the_same_seeds_exactly_as_sync(env_id, settings):
    got, got_len = scores(env_id, "batch", **settings)
    want, want_len = scores(env_id, "sync", **settings)
    assert torch.equal(got, want) and torch.equal(got_len, want_len)
    assert len(set(got.tolist())) > 1  # the candidates differ
    if env_id == "Hopper-v5":  # some episodes end by termination, before max_steps
        assert bool((got_len < settings["max_steps"]).any())


def test_auto_resolves_to_batch_for_the_envs_reproduced_and_sync_otherwise():
    assert make_body("gym", env_id="Swimmer-v5").describe()["vectorization"] == "batch"
    assert make_body("gym", env_id="Swimmer-v5").kwargs()["vectorization"] == "batch"
    assert make_body("gym", env_id="CartPole-v1").describe()["vectorization"] == "batch"
    assert make_body("gym", env_id="CartPole-v1", vectorization="sync").describe()["vectorization"] == "sync"
    assert make_body("gym", env_id="Swimmer-v5", vectorization="sync").describe()["vectorization"] == "sync"


def test_copy_i_starts_where_gymnasium_make_reset_with_its_seed_starts():
    vec = batched_vector("HalfCheetah-v5", 3)
    obs, _ = vec.reset(seed=[7, 0, 7])
    for i, s in enumerate((7, 0, 7)):
        want, _ = gymnasium.make("HalfCheetah-v5").reset(seed=s)
        np.testing.assert_array_equal(obs[i], want)
    with pytest.raises(ValueError, match=r"^seed=3: expected 3 integer reset seeds \(one per copy\)$"):
        vec.reset(seed=3)


def test_the_batch_flags_truncation_at_the_registrys_limit():
    vec = batched_vector("Swimmer-v5", 2)
    vec.reset(seed=[0, 1])
    action = np.zeros((2, 2), dtype=np.float32)
    flags = [bool(vec.step(action)[3].all()) for _ in range(1000)]
    assert flags == [False] * 999 + [True]


def test_halfcheetahs_deprecation_warning_leaves_no_log_file_in_the_working_directory(tmp_path, monkeypatch):
    """gymnasium's half_cheetah.xml sets MuJoCo 4's deprecated ``settotalmass``: the warning stays on the
    console, and nothing is appended to ``MUJOCO_LOG.TXT`` in the user's directory."""
    import mujoco

    from torchgrow.bodies.gym.locomotion.batched import BatchedLocomotion

    monkeypatch.chdir(tmp_path)
    BatchedLocomotion("HalfCheetah-v5", 2, threads=1)
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()
    assert mujoco.MjLogConfig.get().logto_file  # MuJoCo's own setting back as it was
    mujoco.MjModel.from_xml_path(f"{gymnasium.__path__[0]}/envs/mujoco/assets/half_cheetah.xml")
    assert (tmp_path / "MUJOCO_LOG.TXT").exists()  # the check can fail: a plain compile writes the file
