"""The command line (scripts/grow.py) as a user runs it, with a tiny budget."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import HANG_GUARD_S
from torchgrow.bodies import make_body
from torchgrow.engine import simulate_network
from torchgrow.network.file import load_network

pytestmark = pytest.mark.integration

ROOT = Path(__file__).resolve().parents[2]
TINY = ["es.mu=10", "es.lam=30", "growth.generations=2", "growth.module_sizes=[2,2]"]


def _grow(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "grow.py"), *args],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=HANG_GUARD_S,
    )


def test_tiny_run_writes_summary_network_figure_and_events(tmp_path):
    run = tmp_path / "run"
    proc = _grow(*TINY, f"hydra.run.dir={run}")
    assert proc.returncode == 0, proc.stderr
    assert "module 1: 2 neurons" in proc.stdout and f"run dir: {run}" in proc.stdout
    summary = json.loads((run / "summary.json").read_text())
    for key in (
        "best_fitness",
        "max_fitness",
        "module_sizes",
        "neurons",
        "generations",
        "evaluations",
        "wall_s",
        "seed",
        "network_file",
    ):
        assert key in summary, key
    assert summary["max_fitness"] == 454 and summary["seed"] == 0
    network, data = load_network(run / summary["network_file"])
    body = make_body("biped", **{k: data["body"][k] for k in ("actuator", "steps")})
    assert simulate_network(network, body).fitness.item() == summary["best_fitness"]
    assert (run / "legs.png").stat().st_size > 1000 and (run / "fitness.png").exists()

    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    acc = EventAccumulator(str(run / "tb"), size_guidance={"images": 0})
    acc.Reload()
    tags = set(acc.Tags()["scalars"])
    assert {"fitness/best", "fitness/mean", "fitness/module_best", "perf/evals_per_s"} <= tags
    assert len(acc.Scalars("fitness/best")) == summary["generations"]


def test_config_errors_exit_non_zero_with_a_clear_message_and_no_traceback(tmp_path):
    proc = _grow("neuron.alpha=1.5", f"hydra.run.dir={tmp_path / 'a'}")
    assert proc.returncode == 2
    assert "alpha must be in [0, 1)" in proc.stderr and "Traceback" not in proc.stderr
    assert not (tmp_path / "a" / "summary.json").exists()
    proc = _grow("body=nosuch", f"hydra.run.dir={tmp_path / 'b'}")
    assert proc.returncode != 0 and "biped" in proc.stderr and "nosuch" in proc.stderr


def _files(run: Path) -> dict[str, bytes]:
    return {p.relative_to(run).as_posix(): p.read_bytes() for p in sorted(run.rglob("*")) if p.is_file()}


def test_an_existing_run_is_never_overwritten_nor_its_record_touched(tmp_path):
    run = tmp_path / "run"
    assert _grow(*TINY, "growth.module_sizes=[2]", f"hydra.run.dir={run}").returncode == 0
    before = _files(run)
    assert ".hydra/config.yaml" in before and ".hydra/overrides.yaml" in before and "summary.json" in before
    assert b"growth.module_sizes=[2]" in before[".hydra/overrides.yaml"]
    proc = _grow(*TINY, "seed=1", f"hydra.run.dir={run}")
    assert proc.returncode == 2 and "already holds" in proc.stderr
    assert _files(run) == before  # every file byte for byte, none added: Hydra's record of the run included


def test_grow_log_carries_the_runs_lines(tmp_path):
    run = tmp_path / "run"
    proc = _grow(*TINY, f"hydra.run.dir={run}")
    assert proc.returncode == 0, proc.stderr
    log = (run / "grow.log").read_text()
    assert log == proc.stdout and "module 2: 2 neurons" in log and log.rstrip().endswith(f"run dir: {run}")


def test_multirun_sweeps_module_plans(tmp_path):
    proc = _grow("-m", *TINY[:3], "growth.module_sizes=[2],[2,1]", f"hydra.sweep.dir={tmp_path}")
    assert proc.returncode == 0, proc.stderr
    plans = sorted(json.loads((tmp_path / d / "summary.json").read_text())["modules_tried"] for d in ("0", "1"))
    assert plans == [[2], [2, 1]]
