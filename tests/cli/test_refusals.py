"""Every refusal of scripts/grow.py is one line, exit status 2, and creates or changes nothing (issue 26)."""

from __future__ import annotations

import hashlib
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import HANG_GUARD_S
from torchgrow.run.resources import largest_evaluation, memory_problem

ROOT = Path(__file__).resolve().parents[2]
GROW = str(ROOT / "scripts" / "grow.py")

REFUSED = [
    (["body=nope"], "body=nope: no such option 'nope' in conf/body/; body accepts: biped,"),
    (["neuron=nope"], "neuron accepts: mmm, mp, sadm"),
    (["+experiment=nope"], "+experiment=nope: no such option 'nope' in conf/experiment/; experiment accepts:"),
    (["seed=abc"], "seed=abc: Value 'abc' of type 'str' could not be converted to Integer"),
    (["foo=1"], "foo=1: unknown key 'foo'; the config accepts: body,"),
    (["growth.module_sizes=abc"], "growth.module_sizes=abc: Invalid value assigned: str is not a ListConfig"),
    (["growth.module_sizes=[2,"], "growth.module_sizes=[2,: not a valid override"),
    (["es.mu=0"], "es.mu=0: must be >= 1"),
    (["seed=0,1"], "seed=0,1: a sweep of values needs -m (--multirun)"),
    (["growth.module_sizes=[1000000]"], "growth.module_sizes: the plan's largest network (1000000 neurons"),
    (["-m", "seed=0,1", "es.mu=0"], "es.mu=0: must be >= 1"),
    (["body=quadruped", "growth.module_sizes=[2,2]"], "the first module has 2 neurons, but it drives the body's 4"),
]


def _tree(where: Path) -> dict[str, str]:
    """Every path under ``where`` with its content's checksum (directories: '')."""
    return {
        p.relative_to(where).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest() if p.is_file() else ""
        for p in sorted(where.rglob("*"))
    }


def _refused(args: list[str], cwd: Path) -> subprocess.CompletedProcess:
    proc = subprocess.run([sys.executable, GROW, *args], capture_output=True, text=True, cwd=cwd, timeout=HANG_GUARD_S)
    assert proc.returncode == 2, proc.stderr
    assert len(proc.stderr.splitlines()) == 1 and proc.stderr.startswith("error: "), proc.stderr
    assert proc.stdout == ""
    return proc


@pytest.mark.integration
@pytest.mark.parametrize(("args", "line"), REFUSED, ids=[" ".join(a) for a, _ in REFUSED])
def test_a_refusal_is_one_line_and_creates_nothing(args, line, tmp_path):
    assert line in _refused(args, tmp_path).stderr  # the default run dir, runs/<date>, would be created here
    assert list(tmp_path.iterdir()) == []


@pytest.mark.integration
def test_a_run_directory_that_holds_a_run_is_refused_and_left_byte_for_byte(tmp_path):
    run = tmp_path / "run"
    tiny = ["es.mu=2", "es.lam=4", "growth.generations=1", "quiet=true", f"hydra.run.dir={run}"]
    assert subprocess.run([sys.executable, GROW, *tiny], cwd=tmp_path, timeout=HANG_GUARD_S).returncode == 0
    before = _tree(tmp_path)
    assert "already holds a run's results" in _refused(tiny, tmp_path).stderr
    assert _tree(tmp_path) == before


@pytest.mark.integration
def test_a_slurm_sweep_without_slurm_is_refused(tmp_path):
    if shutil.which("sbatch") is not None:
        pytest.skip("Slurm is installed here: the launcher can start")
    proc = _refused(["-m", "hydra/launcher=slurm", "seed=0,1"], tmp_path)
    assert "hydra/launcher=slurm: Slurm's sbatch is not on this machine's PATH" in proc.stderr
    assert list(tmp_path.iterdir()) == []


@pytest.fixture
def read_only(tmp_path):
    """A read-only mount of a directory holding one file (root: a read-only bind mount; else: chmod)."""
    src = tmp_path / "src"
    src.mkdir()
    (src / "keep.txt").write_text("kept\n")
    ro = tmp_path / "ro"
    ro.mkdir()
    mounted = subprocess.run(["mount", "--bind", str(src), str(ro)], capture_output=True).returncode == 0
    if mounted:
        if subprocess.run(["mount", "-o", "remount,bind,ro", str(ro)], capture_output=True).returncode != 0:
            subprocess.run(["umount", str(ro)], check=True)
            mounted = False
    if not mounted:
        ro.rmdir()
        ro = src
        ro.chmod(0o555)
    try:
        probe = ro / "probe"
        try:
            probe.mkdir()
            probe.rmdir()
            pytest.skip("cannot make a read-only directory here (root without mount)")
        except OSError:
            pass
        yield ro
    finally:
        if mounted:
            subprocess.run(["umount", str(ro)], check=True)
        else:
            ro.chmod(0o755)


@pytest.mark.integration
def test_a_read_only_run_directory_is_refused_in_one_line(read_only, tmp_path):
    before = _tree(read_only)
    proc = _refused([f"hydra.run.dir={read_only / 'run'}"], tmp_path)
    assert f"hydra.run.dir={read_only / 'run'}: cannot write the run there" in proc.stderr
    assert _tree(read_only) == before


def test_the_memory_estimate_names_the_plan_and_fits_the_default(tiny_settings):
    huge = tiny_settings(**{"growth.module_sizes": [1000000]})
    est = largest_evaluation(huge)
    assert est.neurons == 1000000 and est.candidates == 50 and est.bytes > 8 * 50 * 10**12
    problem = memory_problem(huge)
    assert problem is not None and "1000000 neurons" in problem and "of memory available" in problem
    assert memory_problem(tiny_settings()) is None
