"""Sweeps through Hydra's Ray launcher (a private Ray) and submitit's local launcher write both summaries (issue 17)."""

from __future__ import annotations

import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import HANG_GUARD_S

pytestmark = pytest.mark.integration

ROOT = Path(__file__).resolve().parents[2]
TINY = ["growth.generations=1", "es.mu=2", "es.lam=4", "quiet=true", "seed=0,1"]


def _sweep(launcher: str, sweep_dir: Path, *extra: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [
            sys.executable,
            str(ROOT / "scripts" / "grow.py"),
            "-m",
            f"hydra/launcher={launcher}",
            *extra,
            *TINY,
            f"hydra.sweep.dir={sweep_dir}",
        ],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=HANG_GUARD_S,
    )


def _summaries(sweep_dir: Path) -> list[dict]:
    return [json.loads((sweep_dir / str(k) / "summary.json").read_text()) for k in (0, 1)]


@pytest.mark.parametrize(
    ("launcher", "plugin", "extra"),
    [
        ("ray_local", "hydra_plugins.hydra_ray_launcher", ()),
        ("submitit_local", "hydra_plugins.hydra_submitit_launcher", ("hydra.launcher.timeout_min=10",)),
    ],
)
def test_a_two_point_sweep_writes_both_summaries(launcher, plugin, extra, tmp_path):
    if importlib.util.find_spec(plugin) is None:
        pytest.skip(f"{plugin} is not installed (pip install -e '.[dev]' installs it)")
    proc = _sweep(launcher, tmp_path / "sweep", *extra)
    assert proc.returncode == 0, proc.stderr[-2000:]
    runs = _summaries(tmp_path / "sweep")
    assert [r["seed"] for r in runs] == [0, 1]
    assert all(r["evaluations"] > 0 and r["network_file"] == "network.json" for r in runs)
    assert all((tmp_path / "sweep" / str(k) / "network.json").is_file() for k in (0, 1))
