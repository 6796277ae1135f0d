"""scripts/results.py builds the results page from run summaries (issue: bodies and deconstraint, item 5)."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _results_module():
    spec = importlib.util.spec_from_file_location("results_script", ROOT / "scripts" / "results.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _run(dir_: Path, seed: int, best: float, top: float, sigma: float) -> None:
    dir_.mkdir(parents=True)
    stage = {
        "name": "main",
        "best_fitness": best,
        "max_fitness": top,
        "module_sizes": [2, 2],
        "generations": 10 * (seed + 1),
        "evaluations": 700 * (seed + 1),
    }
    summary = {"seed": seed, "best_fitness": best, "max_fitness": top, "neurons": 4, "wall_s": 1.5, "stages": [stage]}
    (dir_ / "summary.json").write_text(json.dumps(summary))
    (dir_ / ".hydra").mkdir()
    (dir_ / ".hydra" / "config.yaml").write_text(f"es:\n  mu: 100\n  lam: 600\n  sigma: {sigma}\n")


def test_page_counts_runs_at_a_fractional_maximum_and_names_the_es(tmp_path):
    top = 454 + 2 / 3
    bests = [454.6666564941406, 454.3333435058594, 327.0]  # the first is the maximum in float32
    for seed, best in enumerate(bests):
        _run(tmp_path / "runs" / "quadruped_trot" / f"seed{seed}", seed, best, top, 0.5)
    lines = _results_module().experiment_section(
        "quadruped_trot", _results_module()._runs(tmp_path / "runs" / "quadruped_trot"), tmp_path / "img", tmp_path
    )
    row = next(line for line in lines if line.startswith("| main |"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[1] == "454 (327-455)" and cells[4] == "1/3", row
    assert cells[6] == "20 (10-30)", row
    assert any(line.startswith("ES: (100 + 600)") and "sigma 0.5" in line for line in lines)
