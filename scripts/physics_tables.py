"""Write the physics runs' tables into docs/physics.md and docs/results.md (generated, never by hand).

``python scripts/physics_tables.py RUNS_DIR [--compare docs/compare/mujoco_trot] [--img docs/img/physics]``

RUNS_DIR holds ``<experiment>_s<seed>/`` run directories of ``mujoco_trot``,
``mujoco_trot_2dof`` and ``mujoco_biped``.  The median run's filmstrip, GIF and
leg trace of each experiment are copied beside the pages.
"""

from __future__ import annotations

import argparse
import shutil
import statistics
from pathlib import Path

from torchgrow.physics_report import load_runs, replace_block, run_table

ROOT = Path(__file__).resolve().parents[1]
EXPERIMENTS = ("mujoco_trot", "mujoco_trot_2dof", "mujoco_biped")


def _median_run(runs: list[dict]) -> dict:
    med = statistics.median_low([r["best_fitness"] for r in runs])
    return next(r for r in runs if r["best_fitness"] == med)


def main() -> None:
    """Build the tables and copy the median runs' pictures."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", type=Path)
    ap.add_argument("--compare", type=Path, default=ROOT / "docs" / "compare" / "mujoco_trot")
    ap.add_argument("--img", type=Path, default=ROOT / "docs" / "img" / "physics")
    args = ap.parse_args()
    args.img.mkdir(parents=True, exist_ok=True)
    block: list[str] = []
    for name in EXPERIMENTS:
        runs = load_runs(args.runs, name)
        block += run_table(name, runs)
        if not runs:
            continue
        med = _median_run(runs)
        pics = []
        names = (("film.png", f"{name}_film.png"), ("film.gif", f"{name}.gif"), ("legs.png", f"{name}_legs.png"))
        for src, dst in names:
            path = Path(med["run_dir"]) / src
            if path.exists():
                shutil.copyfile(path, args.img / dst)
                pics.append(f"![{name} {src}](img/physics/{dst})")
        block += [f"Median run (seed {med['seed']}, {med['best_fitness']:.3f} m):", "", *pics, ""]
    table = args.compare / "compare.md"
    if table.exists():
        block += ["### Peers on mujoco_trot (scripts/compare.py)", "", table.read_text().strip(), ""]
        plot = args.compare / "compare.png"
        if plot.exists():
            shutil.copyfile(plot, args.img / "mujoco_trot_compare.png")
            block += ["![comparison](img/physics/mujoco_trot_compare.png)", ""]
    for page in (ROOT / "docs" / "physics.md", ROOT / "docs" / "results.md"):
        replace_block(page, ["## Physics bodies (generated)", "", *block])
        print(f"wrote {page}")


if __name__ == "__main__":
    main()
