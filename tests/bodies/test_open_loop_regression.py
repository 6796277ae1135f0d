"""Open-loop bodies keep their exact results after the closed-loop protocol (issue: physics bodies).

The golden files in ``tests/golden/open_loop/`` were written by commit 32d8256, before
the step-wise body protocol existed, with the configs below.  The same runs now
must give byte-identical network files and the same summaries (less wall time, and
less the ``gait`` metrics a legged summary has gained since: the stride-rule issue).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from hydra import compose, initialize_config_dir

from torchgrow.run.runner import grow

GOLDEN = Path(__file__).resolve().parents[1] / "golden" / "open_loop"
CONF = Path(__file__).resolve().parents[2] / "conf"
CASES = {
    "biped": ["growth.generations=4", "es.mu=10", "es.lam=60", "seed=3"],
    "trot": [
        "+experiment=quadruped_trot",
        "growth.generations=3",
        "es.mu=8",
        "es.lam=40",
        "seed=1",
        "growth.max_modules=2",
    ],
    "vision": [
        "+experiment=vision_3x3",
        "growth.generations=3",
        "es.mu=8",
        "es.lam=40",
        "seed=2",
        "growth.max_modules=2",
    ],
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_open_loop_runs_are_unchanged(case: str, tmp_path: Path) -> None:
    with initialize_config_dir(config_dir=str(CONF), version_base=None):
        cfg = compose(config_name="config", overrides=[*CASES[case], "quiet=true"])
    grow(cfg, tmp_path / case)
    assert (tmp_path / case / "network.json").read_bytes() == (GOLDEN / f"{case}.network.json").read_bytes()
    summary = json.loads((tmp_path / case / "summary.json").read_text())
    summary.pop("wall_s")
    gait = summary.pop("gait", None)
    assert (gait is not None) == (case != "vision")  # the legged bodies report their gait, the vision body none
    assert summary == json.loads((GOLDEN / f"{case}.summary.json").read_text())
