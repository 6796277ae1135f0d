"""Sweeps: a joblib multirun of scripts/grow.py, then ``sweep_summary.py`` over it; the launcher configs."""

from __future__ import annotations

import csv
import io
import json
import os
import signal
import subprocess
import sys
from pathlib import Path
from subprocess import PIPE

import pytest
import yaml

from tests.conftest import HANG_GUARD_S
from torchgrow.cli.sweep_summary import OUTPUTS, run

pytestmark = pytest.mark.integration  # a Hydra multirun of scripts/grow.py in a subprocess

ROOT = Path(__file__).resolve().parents[2]
LAUNCHERS = ROOT / "conf" / "hydra" / "launcher"


@pytest.fixture(scope="module")
def sweep(tmp_path_factory) -> Path:
    """A real 2-point sweep over module plans, run in parallel by Hydra's joblib launcher."""
    sweep_dir = tmp_path_factory.mktemp("sweep") / "multirun"
    args = [
        sys.executable,
        str(ROOT / "scripts" / "grow.py"),
        "-m",
        "hydra/launcher=joblib",
        "hydra.launcher.n_jobs=2",
        "es.mu=10",
        "es.lam=30",
        "growth.generations=2",
        "growth.module_sizes=[2],[2,2]",
        "quiet=true",
        f"hydra.sweep.dir={sweep_dir}",
    ]
    with subprocess.Popen(args, cwd=ROOT, stdout=PIPE, stderr=PIPE, text=True, start_new_session=True) as proc:
        try:
            stdout, stderr = proc.communicate(timeout=HANG_GUARD_S)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)  # the launcher and its joblib workers
            stdout, stderr = proc.communicate()
            pytest.fail(f"the joblib sweep did not finish in 240 s:\n{stdout}\n{stderr}")
    assert proc.returncode == 0, stderr
    assert "Joblib" in stdout + stderr  # the joblib launcher ran the jobs
    return sweep_dir


def _run(*argv: str) -> tuple[int, str]:
    out = io.StringIO()
    return run(list(argv), stream=out), out.getvalue()


def test_summary_has_one_row_per_run_with_the_swept_values_and_results(sweep):
    code, text = _run(str(sweep))
    assert code == 0 and "2 runs (0 without results)" in text
    rows = list(csv.DictReader((sweep / "sweep_summary.csv").open()))
    assert [r["run"] for r in rows] == ["0", "1"]
    assert [r["growth.module_sizes"] for r in rows] == ["[2]", "[2,2]"]
    assert "es.mu" not in rows[0]  # shared by every run: not a swept value
    for r in rows:
        summary = json.loads((sweep / r["run"] / "summary.json").read_text())
        assert float(r["best_fitness"]) == summary["best_fitness"] and r["max_fitness"] == "454"
        assert int(r["neurons"]) == summary["neurons"] and int(r["evaluations"]) == summary["evaluations"]
        assert r["module_sizes"] == ":".join(map(str, summary["module_sizes"])) and r["status"] == "ok"
    markdown = (sweep / "sweep_summary.md").read_text()
    assert "common overrides: es.mu=10 es.lam=30 growth.generations=2 quiet=True" in markdown
    assert "| 1 | [2,2] |" in markdown
    assert (sweep / "sweep_summary.png").read_bytes()[:4] == b"\x89PNG"
    # a second summary does not silently replace the first
    before = (sweep / "sweep_summary.csv").read_bytes()
    assert _run(str(sweep))[0] == 2 and (sweep / "sweep_summary.csv").read_bytes() == before
    assert _run(str(sweep), "--force")[0] == 0


def test_every_run_of_the_sweep_fills_the_hparams_plugin_with_its_swept_value(sweep):
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator
    from tensorboard.plugins.hparams import plugin_data_pb2

    plans = []
    for run_dir in sorted(p for p in sweep.iterdir() if (p / "tb").is_dir()):
        acc = EventAccumulator(str(run_dir / "tb"))
        acc.Reload()
        content = acc.PluginTagToContent("hparams")["_hparams_/session_start_info"]
        hparams = plugin_data_pb2.HParamsPluginData.FromString(content).session_start_info.hparams
        plans.append(hparams["growth.module_sizes"].string_value)
    assert plans == ["2", "2:2"]  # one HPARAMS row per run, in one `tensorboard --logdir <sweep dir>` view


def _fake_run(root: Path, name: str, overrides: list[str], summary: dict | None) -> None:
    run_dir = root / name
    (run_dir / ".hydra").mkdir(parents=True)
    (run_dir / ".hydra" / "overrides.yaml").write_text(yaml.safe_dump(overrides))
    if summary is not None:
        (run_dir / "summary.json").write_text(json.dumps(summary))


def test_failed_runs_are_rows_too_and_numeric_sweeps_sort_naturally(tmp_path):
    result = {"best_fitness": 300.0, "max_fitness": 454.0, "neurons": 4, "module_sizes": [2, 2], "wall_s": 1.5}
    for k in range(11):
        _fake_run(tmp_path, str(k), [f"seed={k}", "es.mu=10"], result if k != 3 else None)
    code, text = _run(str(tmp_path))
    assert code == 0 and "11 runs (1 without results)" in text
    rows = list(csv.DictReader((tmp_path / "sweep_summary.csv").open()))
    assert [r["run"] for r in rows] == [str(k) for k in range(11)]
    assert rows[3]["status"].startswith("no summary.json") and rows[3]["best_fitness"] == ""
    assert rows[10]["seed"] == "10" and rows[10]["module_sizes"] == "2:2" and rows[10]["wall_s"] == "1.5"


def test_bad_multirun_dirs_exit_2_with_one_line(tmp_path, capsys):
    for path in (tmp_path / "missing", tmp_path):
        code, out = _run(str(path))
        err = capsys.readouterr().err
        assert code == 2 and out == "" and err.startswith("error: ") and err.count("\n") == 1
    assert not any((tmp_path / name).exists() for name in OUTPUTS)


def _compose(launcher: str):
    from hydra import compose, initialize_config_dir

    import torchgrow.config.validation  # noqa: F401  (registers the config schemas with Hydra)

    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base=None):
        return compose("config", overrides=[f"hydra/launcher={launcher}"], return_hydra_config=True)


def test_local_launcher_config_selects_joblib():
    cfg = _compose("local")
    assert cfg.hydra.launcher._target_ == "hydra_plugins.hydra_joblib_launcher.joblib_launcher.JoblibLauncher"
    assert cfg.hydra.launcher.n_jobs == -1


@pytest.mark.parametrize(
    "name,plugin_config,package",
    [("slurm", "submitit_slurm", "hydra-submitit-launcher"), ("ray_cluster", "ray", "hydra-ray-launcher")],
)
def test_cluster_launcher_configs_extend_the_hydra_plugins_configs(name, plugin_config, package):
    text = (LAUNCHERS / f"{name}.yaml").read_text()
    data = yaml.safe_load(text)
    assert data["defaults"] == [plugin_config, "_self_"] and f"pip install {package}" in text
    try:
        cfg = _compose(name)
    except Exception as err:  # the plugin is not installed here: composing names its missing config
        assert f"hydra/launcher/{plugin_config}" in str(err)
    else:  # the plugin is installed: our values sit on its schema
        assert "hydra_plugins" in cfg.hydra.launcher._target_
