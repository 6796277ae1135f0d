"""``scripts/rough_holdout.py``: a rough run's controllers scored on its held-out terrains (issue 23, 5.5)."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("mujoco")

pytestmark = pytest.mark.integration  # subprocesses, MuJoCo

ROOT = Path(__file__).resolve().parents[2]
TINY = [
    "es.mu=4",
    "es.lam=8",
    "stages.0.growth.generations=2",
    "stages.0.growth.max_modules=1",
    "stages.0.growth.module_sizes=[4]",
    "stages.1.growth.generations=2",
    "stages.1.growth.max_modules=1",
    "stages.1.growth.module_sizes=[2]",
    "body.steps=60",
    "+stages.0.body.steps=60",
    "+stages.1.body.steps=60",
    "stages.1.body.terrain.holdout=3",
    "stages.1.body.terrain.episodes=2",
    "quiet=true",
    "film=false",
]


def _script(name: str, *args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, str(ROOT / "scripts" / name), *args], cwd=cwd, capture_output=True, text=True
    )


def test_the_held_out_table_scores_the_grown_network_as_simulate_does_and_refuses_other_dirs(tmp_path):
    grown = _script("grow.py", "+experiment=mujoco_trot_rough", *TINY, "hydra.run.dir=run", cwd=tmp_path)
    assert grown.returncode == 0, grown.stderr
    table = _script("rough_holdout.py", "run", cwd=tmp_path)
    assert table.returncode == 0, table.stderr
    row = table.stdout.splitlines()[2]
    cells = re.findall(r"(-?\d+\.\d{3}) \((-?\d+\.\d{3})-(-?\d+\.\d{3})\)", row)
    assert row.startswith("| run |") and len(cells) == 3  # grown, flat stage, scripted trot
    for mean, low, high in cells:
        assert float(low) <= float(mean) <= float(high)
    sim = _script("simulate.py", "run/network.json", "--no-film", "--out", "legs.png", cwd=tmp_path)
    fitness = float(re.search(r"fitness: (-?[\d.]+) m", sim.stdout).group(1))
    assert f"{fitness:.3f}" == cells[0][0]  # the grown network on the same 3 held-out terrains
    missing = _script("rough_holdout.py", "nowhere", cwd=tmp_path)
    assert missing.returncode == 2 and missing.stderr == (
        "error: nowhere: no network.json; expected a finished mujoco_trot_rough run directory\n"
    )
    flat = tmp_path / "flat"
    shutil.copytree(tmp_path / "run", flat)
    data = json.loads((flat / "network.json").read_text())
    data["body"]["settings"]["terrain"]["holdout"] = 0
    (flat / "network.json").write_text(json.dumps(data))
    refused = _script("rough_holdout.py", "flat", cwd=tmp_path)
    assert refused.returncode == 2 and "no held-out terrains" in refused.stderr
