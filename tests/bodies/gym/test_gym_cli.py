"""scripts/grow.py on body=gym with a tiny budget, then scripts/simulate.py and scripts/held_out.py on its file."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import HANG_GUARD_S
from torchgrow.cli.held_out import held_out_return, held_out_returns

ROOT = Path(__file__).resolve().parents[3]


def _script(name: str, *args: str, cwd: Path) -> subprocess.CompletedProcess:
    cmd = [sys.executable, str(ROOT / "scripts" / name), *args]
    return subprocess.run(cmd, capture_output=True, text=True, cwd=cwd, timeout=HANG_GUARD_S)


@pytest.mark.integration
def test_a_tiny_cartpole_run_replays_exactly_and_scores_on_held_out_episodes(tmp_path):
    run = tmp_path / "run"
    tiny = ["+experiment=gym_cartpole", "body.max_steps=40", "es.mu=4", "es.lam=12", "growth.generations=2"]
    tiny += ["growth.module_sizes=[2]", "growth.restarts=0", "film=false", "quiet=true", f"hydra.run.dir={run}"]
    proc = _script("grow.py", *tiny, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    data = json.loads((run / "network.json").read_text())
    body = data["body"]["settings"]
    assert body["env_id"] == "CartPole-v1" and len(body["seeds"]) == 3 and len(body["obs_std"]) == 4
    summary = json.loads((run / "summary.json").read_text())
    assert summary["body"]["seeds"] == body["seeds"]

    replay = _script("simulate.py", str(run / "network.json"), cwd=tmp_path)
    assert replay.returncode == 0, replay.stderr
    assert f"(the file records {data['meta']['fitness']:g})" in replay.stdout
    assert "differs" not in replay.stderr  # the recorded seeds and statistics give the recorded fitness

    returns = held_out_returns(run / "network.json", episodes=5)
    assert len(returns) == 5 and all(0 < r <= 40 for r in returns)
    assert held_out_return(run / "network.json", episodes=5) == pytest.approx(sum(returns) / 5)
    scored = _script("held_out.py", str(run / "network.json"), "--episodes", "5", cwd=tmp_path)
    assert scored.returncode == 0 and scored.stdout.startswith("held-out return: "), scored.stderr
