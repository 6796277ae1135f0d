"""body=gym's refusals: one line naming the value and what was expected, exit status 2, nothing written."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import gymnasium
import numpy as np
import pytest
from gymnasium import spaces

from tests.conftest import HANG_GUARD_S
from torchgrow.bodies import make_body

ROOT = Path(__file__).resolve().parents[3]
GROW = str(ROOT / "scripts" / "grow.py")


class _Odd(gymnasium.Env):
    """A tiny env whose observation or action space body=gym cannot drive."""

    def __init__(self, observation_space, action_space):
        self.observation_space, self.action_space = observation_space, action_space

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        return self.observation_space.sample(), {}

    def step(self, action):
        return self.observation_space.sample(), 0.0, True, False, {}


BOX = spaces.Box(-1.0, 1.0, (3,), np.float32)
ODD = {
    "TorchgrowDictObs-v0": (spaces.Dict({"a": BOX}), spaces.Discrete(2)),
    "TorchgrowImageObs-v0": (spaces.Box(0, 255, (8, 8, 3), np.uint8), spaces.Discrete(2)),
    "TorchgrowTupleAct-v0": (BOX, spaces.Tuple((spaces.Discrete(2), spaces.Discrete(3)))),
    "TorchgrowPlain-v0": (BOX, BOX),  # drivable, but no batch of torchgrow's reproduces it
}


@pytest.fixture
def odd_envs():
    for env_id, (obs, act) in ODD.items():
        gymnasium.register(env_id, entry_point=lambda obs=obs, act=act: _Odd(obs, act), max_episode_steps=10)
    yield
    for env_id in ODD:
        gymnasium.registry.pop(env_id)


@pytest.mark.parametrize(
    ("settings", "line"),
    [
        ({"env_id": "Nope-v9"}, "env_id='Nope-v9': no such Gymnasium environment ("),
        ({"env_id": "TorchgrowDictObs-v0"}, "observation space Dict; expected a flat Box (one value per sensor)"),
        ({"env_id": "TorchgrowImageObs-v0"}, "observation space Box(8, 8, 3); expected a flat Box"),
        ({"env_id": "TorchgrowTupleAct-v0"}, "action space Tuple; expected Discrete or a flat Box"),
        ({"env_id": "CartPole-v1", "ticks": 0}, "ticks=0: expected an integer >= 1"),
        ({"env_id": ""}, "env_id='': expected a Gymnasium environment id"),
        (
            {"env_id": "CartPole-v1", "obs_norm": "bounds"},
            "obs_norm=bounds: CartPole-v1's observation bounds are "
            "infinite in dimensions [1, 3]; expected finite bounds",
        ),
        ({"env_id": "CartPole-v1", "max_steps": 501}, "max_steps=501: expected at most CartPole-v1's own limit, 500"),
        ({"env_id": "Pendulum-v1", "decode": "pwm"}, "decode='pwm': expected one of counter, rate"),
        (
            {"env_id": "Acrobot-v1", "vectorization": "vector_entry_point"},
            "vectorization=vector_entry_point: Acrobot-v1 has none; expected sync",
        ),
        (
            {"env_id": "TorchgrowPlain-v0", "vectorization": "batch"},
            "vectorization=batch: TorchgrowPlain-v0 is not an env torchgrow reproduces in a batch; "
            "expected one of Swimmer-v5, Hopper-v5, HalfCheetah-v5, Walker2d-v5, Ant-v5, CartPole-v1, Acrobot-v1, "
            "Pendulum-v1, MountainCar-v0, MountainCarContinuous-v0 (or vectorization sync or auto)",
        ),
        (
            {"env_id": "Swimmer-v5", "vectorization": "threads"},
            "vectorization='threads': expected one of auto, sync, vector_entry_point, batch",
        ),
    ],
)
def test_a_body_it_cannot_build_is_refused_in_one_line(odd_envs, settings, line):
    with pytest.raises(ValueError) as err:
        make_body("gym", **settings)
    assert line in str(err.value) and "\n" not in str(err.value)


def test_without_gymnasium_the_body_says_how_to_install_it(monkeypatch):
    monkeypatch.setitem(sys.modules, "gymnasium", None)  # `import gymnasium` raises ImportError
    with pytest.raises(ValueError, match=r"^body=gym needs Gymnasium: pip install -e '\.\[gym\]'$"):
        make_body("gym", env_id="CartPole-v1")


def test_the_grow_command_refuses_a_dict_observation_in_one_line_and_writes_nothing(
    odd_envs, tmp_path, monkeypatch, capsys
):
    from torchgrow.cli import grow

    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "argv", ["grow.py", "body=gym", "body.env_id=TorchgrowDictObs-v0"])
    with pytest.raises(SystemExit) as ended:
        grow.run()
    assert ended.value.code == 2
    err = capsys.readouterr().err
    assert err.startswith("error: body 'gym': env_id='TorchgrowDictObs-v0': observation space Dict")
    assert len(err.splitlines()) == 1
    assert list(tmp_path.iterdir()) == []


@pytest.mark.integration
@pytest.mark.parametrize(
    ("args", "line"),
    [
        (["body.env_id=Nope-v9"], "error: body 'gym': env_id='Nope-v9': no such Gymnasium environment"),
        (["body.env_id=CartPole-v1", "body.ticks=0"], "error: body 'gym': ticks=0: expected an integer >= 1"),
        (["body.env_id=Blackjack-v1"], "error: body 'gym': env_id='Blackjack-v1': observation space Tuple;"),
    ],
)
def test_scripts_grow_refuses_in_one_line_with_status_2_and_writes_nothing(args, line, tmp_path):
    proc = subprocess.run(
        [sys.executable, GROW, "body=gym", *args], capture_output=True, text=True, cwd=tmp_path, timeout=HANG_GUARD_S
    )
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.startswith(line) and len(proc.stderr.splitlines()) == 1, proc.stderr
    assert proc.stdout == "" and list(tmp_path.iterdir()) == []
