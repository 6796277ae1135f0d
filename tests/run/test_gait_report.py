"""A body's gait report in the run's printed line, summary, simulate's line and the dashboard (issue 15, item 5)."""

from __future__ import annotations

import io
import json

import pytest
from omegaconf import OmegaConf
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

from tests.conftest import tiny_config
from torchgrow.run.dashboard import gait_scalars
from torchgrow.run.progress import gait_line

LEGGED = {
    "word": "stride",
    "mean_stroke": 31.25,
    "strokes": {"left": 7, "right": 7},
    "duty_factor": {"left": 0.42, "right": 0.408},
    "phase_offset": 0.5,
    "groups": [["left"], ["right"]],
}
PHYSICS = {"speed_m_s": 0.1234, "strokes": {"FL": 3, "FR": 2}, "strides": True, "flipped": False, "mean_stroke": 40}


def test_the_gait_line_reads_a_legged_and_a_physics_report():
    assert gait_line(LEGGED) == (
        "gait: stride, mean stroke 31.2 positions, strokes left 7, right 7, duty 0.42/0.41, phase offset 0.50"
    )
    jump = {**LEGGED, "word": "shuffle", "mean_stroke": 1.0, "phase_offset": None}
    assert gait_line(jump).endswith(
        "shuffle, mean stroke 1.0 positions, strokes left 7, right 7, duty 0.42/0.41, no phase offset"
    )
    assert gait_line(PHYSICS) == "gait: 0.123 m/s, power strokes FL 3, FR 2, strides"
    assert gait_line({**PHYSICS, "strides": False, "flipped": True}).endswith("does not stride, flipped")
    assert gait_line({"height_m": 0.2}) == "gait: height_m 0.2"


def test_gait_scalars_take_the_mean_stroke_and_the_legs_mean_duty_factor():
    assert gait_scalars(LEGGED) == {"gait/mean_stroke": 31.25, "gait/duty_factor": pytest.approx(0.414)}
    assert gait_scalars(PHYSICS) == {"gait/mean_stroke": 40.0}
    assert gait_scalars({}) == {}


def test_a_run_prints_records_and_logs_the_legged_gait(tmp_path):
    from torchgrow.cli.simulate import run as simulate
    from torchgrow.run.runner import grow

    cfg = tiny_config(**{"growth.module_sizes": [2, 2], "growth.generations": 2, "quiet": False})
    out = io.StringIO()
    summary = grow(OmegaConf.create(cfg), tmp_path / "run", stream=out)
    gait = summary["gait"]
    assert set(gait) == {"word", "mean_stroke", "strokes", "duty_factor", "phase_offset", "groups"}
    assert gait["groups"] == [["left"], ["right"]]
    assert json.loads((tmp_path / "run" / "summary.json").read_text())["gait"] == gait
    line = next(x for x in out.getvalue().splitlines() if x.startswith("gait: "))
    assert line == gait_line(gait) and f"mean stroke {gait['mean_stroke']:.1f} positions" in line
    acc = EventAccumulator(str(tmp_path / "run" / "tb"), size_guidance={"scalars": 0})
    acc.Reload()
    strokes = acc.Scalars("gait/mean_stroke")
    assert [e.step for e in strokes] == [1, 2] and strokes[-1].value == pytest.approx(gait["mean_stroke"])
    duty = sum(gait["duty_factor"].values()) / 2
    assert acc.Scalars("gait/duty_factor")[-1].value == pytest.approx(duty)
    printed = io.StringIO()
    assert simulate([str(tmp_path / "run" / "network.json"), "--out", str(tmp_path / "legs.png")], stream=printed) == 0
    assert gait_line(gait) in printed.getvalue().splitlines()
