"""Growth on the MuJoCo bodies: determinism, threads, resume, the 2-DOF deconstraint, the CLI (5.4-5.6, 7.3)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import torch
from hydra import compose, initialize_config_dir

pytest.importorskip("mujoco")

from tests.conftest import HANG_GUARD_S, grow_and_resume  # noqa: E402
from torchgrow.config.validation import validate  # noqa: E402
from torchgrow.growth import Hooks, grow_network  # noqa: E402
from torchgrow.network.file import network_to_json  # noqa: E402
from torchgrow.run.runner import grow  # noqa: E402

pytestmark = pytest.mark.integration  # MuJoCo growth runs

ROOT = Path(__file__).resolve().parents[2]
CONF = ROOT / "conf"
TINY = ["es.mu=4", "es.lam=12", "body.steps=60", "quiet=true", "film=false"]


def _settings(experiment: str, *over: str):
    with initialize_config_dir(config_dir=str(CONF), version_base=None):
        cfg = compose(config_name="config", overrides=[f"+experiment={experiment}", *TINY, *over])
    from omegaconf import OmegaConf

    data = OmegaConf.to_container(cfg, resolve=True)
    for stage in data.get("stages") or []:
        stage["growth"].update(generations=3, max_modules=2)
        stage["body"]["steps"] = 60
    return validate(OmegaConf.create(data))


def _net(result) -> str:
    return network_to_json(result.network)


def test_same_seed_same_network_and_fitness_and_threads_do_not_matter():
    over = ("growth.generations=3", "growth.max_modules=2")
    a = grow_network(_settings("mujoco_trot", *over, "body.threads=1"))
    b = grow_network(_settings("mujoco_trot", *over, "body.threads=1"))
    c = grow_network(_settings("mujoco_trot", *over, "body.threads=2"))
    assert _net(a) == _net(b) == _net(c)
    assert [m.best_fitness for m in a.modules] == [m.best_fitness for m in c.modules]
    assert a.max_fitness is None and a.best_fitness > 0
    d = grow_network(_settings("mujoco_trot", *over, "seed=1"))
    assert _net(d) != _net(a)


def test_a_resumed_physics_run_gives_the_same_network():
    settings = _settings("mujoco_trot", "growth.generations=3", "growth.max_modules=2")
    full, resumed = grow_and_resume(settings, lambda st: st.current is not None and st.current.generations == 2)
    assert _net(full) == _net(resumed)
    assert [m.best_fitness for m in full.modules] == [m.best_fitness for m in resumed.modules]


def test_the_2dof_stage_keeps_the_stage_1_modules_bit_identical_and_wires_the_lifts():
    settings = _settings("mujoco_trot_2dof")
    snaps = {}

    def on_module(record, network):
        if record.stage == 0:
            snaps.update(
                {i: {k: v.clone() for k, v in m.state_dict().items()} for i, m in enumerate(network.growth_modules)}
            )

    result = grow_network(settings, observers=[Hooks(module_finished=on_module)])
    first = len(snaps)
    assert first >= 1 and len(result.stages) == 2
    for i, snap in snaps.items():
        now = result.network.growth_modules[i].state_dict()
        assert all(torch.equal(now[k], v) for k, v in snap.items()), f"stage-1 module {i} changed"
    lifts = result.network.outputs[4:]
    assert len(result.network.outputs) == 8
    start = sum(result.network.module_sizes[:first])
    assert all(start <= n < start + 4 for n in lifts)  # the lift servos hear the stage's first module


def test_cli_physics_run_writes_gait_and_filmstrips_or_says_why_not(tmp_path):
    run = tmp_path / "run"
    args = [
        "+experiment=mujoco_trot",
        "es.mu=4",
        "es.lam=8",
        "body.steps=40",
        "growth.generations=1",
        "growth.max_modules=1",
        "body.threads=1",
        f"hydra.run.dir={run}",
    ]
    proc = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "grow.py"), *args],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=HANG_GUARD_S,
    )
    assert proc.returncode == 0, proc.stderr
    assert "no known maximum" in proc.stdout and " m with " in proc.stdout and "gait: " in proc.stdout
    summary = json.loads((run / "summary.json").read_text())
    assert summary["max_fitness"] is None
    assert {"distance_m", "speed_m_s", "flipped", "strokes", "strides"} <= set(summary["gait"])
    from torchgrow.bodies.mujoco.render import gl_unavailable_reason

    reason = gl_unavailable_reason()
    if reason is None:
        assert (run / "film.png").stat().st_size > 0 and (run / "film" / "module_01.gif").stat().st_size > 0
    else:
        assert f"no filmstrip: {reason}" in proc.stdout and not (run / "film.png").exists()
    sim = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "simulate.py"), str(run / "network.json")],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=HANG_GUARD_S,
    )
    assert sim.returncode == 0, sim.stderr
    assert f"fitness: {summary['best_fitness']:g} m" in sim.stdout and "gait: " in sim.stdout
    assert ("film: " in sim.stdout) == (reason is None)


def test_a_refused_physics_run_dir_keeps_the_old_run(tmp_path):
    settings_cfg = ["+experiment=mujoco_biped", *TINY, "growth.generations=1", "growth.max_modules=1"]
    with initialize_config_dir(config_dir=str(CONF), version_base=None):
        cfg = compose(config_name="config", overrides=settings_cfg)
    grow(cfg, tmp_path)
    before = (tmp_path / "summary.json").read_bytes()
    with pytest.raises(Exception, match="already holds a run"):
        grow(cfg, tmp_path)
    assert (tmp_path / "summary.json").read_bytes() == before


def test_a_killed_physics_run_resumed_gives_the_same_bytes(tmp_path):
    import os
    import signal

    args = [
        "+experiment=mujoco_trot",
        "es.mu=4",
        "es.lam=8",
        "body.steps=40",
        "growth.generations=3",
        "growth.max_modules=2",
        "checkpoint.every=1",
        "quiet=true",
        "film=false",
    ]
    grow_py = [sys.executable, str(ROOT / "scripts" / "grow.py")]
    whole, killed = tmp_path / "whole", tmp_path / "killed"
    proc = subprocess.run(
        [*grow_py, *args, f"hydra.run.dir={whole}"], capture_output=True, text=True, cwd=ROOT, timeout=HANG_GUARD_S
    )
    assert proc.returncode == 0, proc.stderr
    env = {**os.environ, "TORCHGROW_FAULT": "checkpoint:4"}
    proc = subprocess.run(
        [*grow_py, *args, f"hydra.run.dir={killed}"],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=HANG_GUARD_S,
        env=env,
    )
    assert proc.returncode == -signal.SIGKILL
    proc = subprocess.run(
        [*grow_py, f"resume={killed}"], capture_output=True, text=True, cwd=ROOT, timeout=HANG_GUARD_S
    )
    assert proc.returncode == 0, proc.stderr
    assert (killed / "network.json").read_bytes() == (whole / "network.json").read_bytes()
    drop = {"wall_s"}
    a, b = (json.loads((d / "summary.json").read_text()) for d in (whole, killed))
    assert {k: v for k, v in a.items() if k not in drop} == {k: v for k, v in b.items() if k not in drop}
