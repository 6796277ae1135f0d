"""Kill a growth run at random moments (SIGKILL), resume it, and get the same bytes.

The resumed run's network file and summary (minus timings) must be
byte-identical to an uninterrupted run with the same seed, and its TensorBoard
curves must continue with no gap and no duplicate.
"""

from __future__ import annotations

import json
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.conftest import HANG_GUARD_S

pytestmark = pytest.mark.integration

ROOT = Path(__file__).resolve().parents[2]
CONFIG = [
    "es.mu=10",
    "es.lam=30",
    "growth.generations=4",
    "growth.module_sizes=[2,2,2]",
    "growth.patience=5",
    "checkpoint.every=1",
    "checkpoint.keep=2",
    "quiet=true",
]
TIMINGS = {"wall_s"}


def _cmd(*args: str) -> list[str]:
    return [sys.executable, str(ROOT / "scripts" / "grow.py"), *args]


def _summary(run: Path) -> dict:
    data = json.loads((run / "summary.json").read_text())
    return {k: v for k, v in data.items() if k not in TIMINGS}


def _scalars(run: Path) -> dict[str, list[tuple[int, float]]]:
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    acc = EventAccumulator(str(run / "tb"))
    acc.Reload()
    return {tag: [(e.step, e.value) for e in acc.Scalars(tag)] for tag in acc.Tags()["scalars"]}


def wait_for_a_checkpoint(proc: subprocess.Popen, run: Path) -> None:
    """Wait, however long a loaded machine takes, until the run has written a checkpoint; fail if it ended first.

    Every kill that follows is then a kill of a run with a checkpoint to resume from.
    """
    while not list((run / "checkpoints").glob("ckpt-*.pt")) and proc.poll() is None:
        time.sleep(0.02)
    assert list((run / "checkpoints").glob("ckpt-*.pt")), f"the run ended (status {proc.poll()}) with no checkpoint"


def _resume_until_done(run: Path) -> int:
    tries = 0
    while not (run / "summary.json").exists():
        tries += 1
        assert tries < 10, "resume does not finish"
        proc = subprocess.run(_cmd(f"resume={run}"), capture_output=True, text=True, cwd=ROOT, timeout=HANG_GUARD_S)
        assert proc.returncode == 0, proc.stderr
    return tries


@pytest.fixture(scope="module")
def baseline(tmp_path_factory) -> Path:
    run = tmp_path_factory.mktemp("baseline") / "run"
    proc = subprocess.run(
        _cmd(*CONFIG, f"hydra.run.dir={run}"), capture_output=True, text=True, cwd=ROOT, timeout=HANG_GUARD_S
    )
    assert proc.returncode == 0, proc.stderr
    return run


def _same_as_baseline(run: Path, baseline: Path) -> None:
    assert (run / "network.json").read_bytes() == (baseline / "network.json").read_bytes()
    assert _summary(run) == _summary(baseline)
    got, want = _scalars(run), _scalars(baseline)
    assert got.keys() == want.keys()
    for tag in ("fitness/best", "fitness/mean", "fitness/module_best"):
        assert [s for s, _ in got[tag]] == [s for s, _ in want[tag]], tag  # no gap, no duplicate
        assert [v for _, v in got[tag]] == [v for _, v in want[tag]], tag
    ckpts = sorted((run / "checkpoints").glob("ckpt-*.pt"))
    assert 1 <= len(ckpts) <= 2  # pruned to checkpoint.keep


@pytest.mark.parametrize("n", [1, 3, 8, 14])
def test_kill_during_a_checkpoint_write_then_resume(baseline, tmp_path, n):
    run = tmp_path / "run"
    env = {**os.environ, "TORCHGROW_FAULT": f"checkpoint:{n}"}
    proc = subprocess.run(
        _cmd(*CONFIG, f"hydra.run.dir={run}"), capture_output=True, text=True, cwd=ROOT, timeout=HANG_GUARD_S, env=env
    )
    assert proc.returncode == -signal.SIGKILL
    assert list((run / "checkpoints").glob(".ckpt-*.tmp")), "the kill left a half-written temporary file"
    if n == 1:  # killed while writing the very first checkpoint: nothing to resume, said plainly
        proc = subprocess.run(_cmd(f"resume={run}"), capture_output=True, text=True, cwd=ROOT, timeout=HANG_GUARD_S)
        assert proc.returncode == 2 and "no checkpoint to resume from" in proc.stderr
        return
    _resume_until_done(run)
    _same_as_baseline(run, baseline)


def test_sigkill_at_random_moments_then_resume(baseline, tmp_path):
    rng = random.Random(1234)
    for attempt in range(3):
        run = tmp_path / f"run{attempt}"
        proc = subprocess.Popen(
            _cmd(*CONFIG, f"hydra.run.dir={run}"), cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
        )
        wait_for_a_checkpoint(proc, run)
        time.sleep(rng.uniform(0.0, 1.5))
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        _resume_until_done(run)
        _same_as_baseline(run, baseline)


def test_a_finished_run_is_not_resumed_and_stays_untouched(baseline):
    before = (baseline / "summary.json").read_bytes()
    proc = subprocess.run(_cmd(f"resume={baseline}"), capture_output=True, text=True, cwd=ROOT, timeout=HANG_GUARD_S)
    assert proc.returncode == 2 and "is complete" in proc.stderr
    assert (baseline / "summary.json").read_bytes() == before


def test_resume_of_a_directory_without_checkpoints_says_so(tmp_path):
    proc = subprocess.run(_cmd(f"resume={tmp_path}"), capture_output=True, text=True, cwd=ROOT, timeout=HANG_GUARD_S)
    assert proc.returncode == 2 and "no checkpoint to resume from" in proc.stderr and "Traceback" not in proc.stderr


def test_resume_with_overrides_is_refused_naming_them_and_the_run_is_untouched(tmp_path):
    run = tmp_path / "run"
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    proc = subprocess.Popen(_cmd(*CONFIG, f"hydra.run.dir={run}"), cwd=ROOT, **quiet)
    wait_for_a_checkpoint(proc, run)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    before = {p: p.read_bytes() for p in sorted(run.rglob("*")) if p.is_file()}
    cmd = _cmd(f"resume={run}", "growth.module_sizes=[4,3,3]", "seed=7")
    refused = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, timeout=HANG_GUARD_S)
    assert refused.returncode == 2 and "Traceback" not in refused.stderr
    assert "these overrides cannot change it: growth.module_sizes=[4,3,3] seed=7" in refused.stderr
    assert {p: p.read_bytes() for p in sorted(run.rglob("*")) if p.is_file()} == before


def _killed_after_a_checkpoint(run: Path) -> None:
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    proc = subprocess.Popen(_cmd(*CONFIG, f"hydra.run.dir={run}"), cwd=ROOT, **quiet)
    wait_for_a_checkpoint(proc, run)
    proc.send_signal(signal.SIGKILL)
    proc.wait()


def test_resume_with_the_command_the_run_started_with_continues_it(baseline, tmp_path):
    run = tmp_path / "run"
    _killed_after_a_checkpoint(run)
    assert not (run / "summary.json").exists()
    proc = subprocess.run(
        _cmd(*CONFIG, f"resume={run}"), capture_output=True, text=True, cwd=ROOT, timeout=HANG_GUARD_S
    )
    assert proc.returncode == 0, proc.stderr
    _same_as_baseline(run, baseline)


def test_resume_refuses_only_the_override_that_differs_by_name(tmp_path):
    run = tmp_path / "run"
    _killed_after_a_checkpoint(run)
    before = {p: p.read_bytes() for p in sorted(run.rglob("*")) if p.is_file()}
    cmd = _cmd(*CONFIG, "seed=7", f"resume={run}")
    refused = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, timeout=HANG_GUARD_S)
    assert refused.returncode == 2 and len(refused.stderr.splitlines()) == 1
    assert "these overrides cannot change it: seed=7 (" in refused.stderr  # CONFIG's own overrides are not named
    assert {p: p.read_bytes() for p in sorted(run.rglob("*")) if p.is_file()} == before
