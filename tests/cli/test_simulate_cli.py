"""``scripts/simulate.py``: a saved network re-simulates to the fitness of its run's summary (appendix E)."""

from __future__ import annotations

import io
import json
import runpy
import sys
from pathlib import Path

import pytest

from torchgrow.cli.simulate import free_path, parse_overrides, run

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def grown_run(tmp_path_factory) -> Path:
    """A real (tiny) run directory with summary.json and network.json."""
    from tests.conftest import tiny_config
    from torchgrow.run.runner import grow

    run_dir = tmp_path_factory.mktemp("sim") / "run"
    grow(tiny_config(**{"growth.module_sizes": [2, 2], "growth.generations": 3}), run_dir, stream=io.StringIO())
    return run_dir


def _run(*argv: str) -> tuple[int, str]:
    out = io.StringIO()
    return run(list(argv), stream=out), out.getvalue()


def _fitness(text: str) -> float:
    line = next(line for line in text.splitlines() if line.startswith("fitness: "))
    return float(line.split()[1])


def test_script_reproduces_the_fitness_of_the_summary_and_writes_the_leg_trace(grown_run, monkeypatch, capsys):
    summary = json.loads((grown_run / "summary.json").read_text())
    network = grown_run / summary["network_file"]
    monkeypatch.setattr(sys, "argv", ["simulate.py", str(network)])
    with pytest.raises(SystemExit) as exit_info:
        runpy.run_path(str(ROOT / "scripts" / "simulate.py"), run_name="__main__")
    out, err = capsys.readouterr()
    assert exit_info.value.code == 0, err
    assert _fitness(out) == summary["best_fitness"]
    assert f"/ {summary['max_fitness']:g}" in out and "warning" not in err
    legs = grown_run / "network_legs.png"
    assert f"legs: {legs}" in out and legs.read_bytes()[:4] == b"\x89PNG"


def test_existing_figures_are_never_overwritten(grown_run, tmp_path):
    network = str(grown_run / "network.json")
    code, text = _run(network)
    code2, text2 = _run(network)
    first, second = (t.split("legs: ")[1].strip() for t in (text, text2))
    assert code == code2 == 0 and first != second and Path(second).exists()
    out = tmp_path / "mine.png"
    out.write_bytes(b"keep")
    code, _ = _run(network, "--out", str(out))
    assert code == 2 and out.read_bytes() == b"keep"


def test_body_overrides_change_the_simulation(grown_run, tmp_path):
    network = str(grown_run / "network.json")
    code, text = _run(network, "body.actuator=50", "steps=100", "--out", str(tmp_path / "a50.png"))
    assert code == 0 and "'actuator': 50" in text and "'steps': 100" in text
    assert text.splitlines()[2].split("/")[1].split()[0] == "89"  # the 50-position biped's maximum over 100 steps
    assert (tmp_path / "a50.png").exists()


@pytest.mark.parametrize(
    "args,message",
    [
        (["body.actuator=7"], "body 'biped': unknown actuator model actuator=7"),
        (["wings=2"], "unknown body key 'wings'; body 'biped' accepts: "),
        (["steps"], "expected body.KEY=VALUE"),
        (["body.name=tripod"], "unknown body; expected one of: biped"),
    ],
)
def test_bad_overrides_exit_2_with_one_line(grown_run, capsys, args, message):
    code, out = _run(str(grown_run / "network.json"), *args)
    err = capsys.readouterr().err
    assert code == 2 and out == "" and message in err and err.count("\n") == 1


def test_missing_file_exits_2_from_the_entry_point(tmp_path, capsys):
    from torchgrow.cli.simulate import main

    with pytest.raises(SystemExit) as exit_info:
        main([str(tmp_path / "none.json")])
    err = capsys.readouterr().err
    assert exit_info.value.code == 2 and "no such network file" in err and err.count("\n") == 1


def test_overrides_are_read_as_yaml_and_free_path_counts_up(tmp_path):
    assert parse_overrides(["body.actuator=50", "steps=1000", "name=biped"]) == {
        "actuator": 50,
        "steps": 1000,
        "name": "biped",
    }
    target = tmp_path / "n_legs.png"
    assert free_path(target) == target
    target.touch()
    (tmp_path / "n_legs_2.png").touch()
    assert free_path(target) == tmp_path / "n_legs_3.png"
