"""Write the physics runs' tables into docs/physics.md and docs/results.md (generated, never by hand).

``python scripts/physics_tables.py RUNS_DIR [--compare DIR ...] [--img docs/img/physics]
[--bench bench.json]``

RUNS_DIR holds ``<experiment>_s<seed>/`` run directories of ``mujoco_trot``,
``mujoco_trot_2dof`` and ``mujoco_biped``.  The median run's network file is
rendered again (filmstrip and GIF) and its leg trace copied beside the pages.
"""

from __future__ import annotations

import argparse
import csv
import json
import shutil
import statistics
from pathlib import Path

from torchgrow.baselines.task import load_task
from torchgrow.bodies import body_film, make_body
from torchgrow.engine import simulate_network
from torchgrow.network.file import load_network
from torchgrow.network.neurons import FIRING_LEVEL
from torchgrow.report.physics import (
    bench_lines,
    combined_table,
    equal_evaluations,
    held_out,
    load_runs,
    replace_block,
    run_table,
)

ROOT = Path(__file__).resolve().parents[1]
EXPERIMENTS = ("mujoco_trot", "mujoco_trot_fast", "mujoco_trot_rough", "mujoco_trot_2dof", "mujoco_biped")


def _median_run(runs: list[dict]) -> dict:
    med = statistics.median_low([r["best_fitness"] for r in runs])
    return next(r for r in runs if r["best_fitness"] == med)


def film(network_file: Path, png: Path) -> str | None:
    """Render the saved network on its recorded body again: ``png`` and its GIF, or the reason why not."""
    net, data = load_network(network_file)
    body = make_body(data["body"]["name"], **data["body"]["settings"])
    sim = simulate_network(net, body)
    fire = sim.outputs[:, 0][:, list(net.outputs)] > FIRING_LEVEL
    return body_film(body, fire, png, png.with_suffix(".gif"), title=f"{network_file.parent.name}: {net.module_sizes}")


def task_of(compare: Path) -> str:
    """The task a comparison directory ran (its ``compare.csv``'s first row)."""
    with (compare / "compare.csv").open() as fh:
        return next(csv.DictReader(fh))["task"]


def on_drawn_ground(compares: list[Path]) -> str:
    """The equal-evaluations captions' qualifier where a comparison scores on held-out terrains (5.5)."""
    for compare in compares:
        with (compare / "compare.csv").open() as fh:
            if any(held_out(row) for row in csv.DictReader(fh)):
                return " on its training terrains (the curves hold no held-out scores)"
    return ""


def ceiling_of(task: str) -> float | None:
    """The kinematic ceiling (m) of the task's body, None for a body without one."""
    return load_task(task).ceiling


def compare_section(compare: Path, img: Path) -> list[str]:
    """A comparison directory's table, each method at growth's evaluations, and its plot."""
    table = compare / "compare.md"
    if not table.exists():
        return []
    text = "\n".join(line for line in table.read_text().strip().split("\n") if not line.startswith("# "))
    lines = [f"### Peers on {task_of(compare)} (scripts/compare.py, {compare.name})", "", text.strip(), ""]
    curves = compare / "compare_curves.csv"
    if curves.exists():
        lines += [
            f"At equal evaluations: each method's best distance{on_drawn_ground([compare])} after as many "
            "evaluations as growth spent in that seed (growth stops by its own patience, before the budget):",
            "",
            *equal_evaluations(curves),
            "",
        ]
    plot = compare / "compare.png"
    if plot.exists():
        shutil.copyfile(plot, img / f"{compare.name}_compare.png")
        lines += [f"![comparison {compare.name}](img/physics/{compare.name}_compare.png)", ""]
    return lines


def main() -> None:
    """Build the tables and copy the median runs' pictures."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", type=Path)
    ap.add_argument("--compare", type=Path, nargs="+", default=[ROOT / "docs" / "compare" / "mujoco_trot"])
    ap.add_argument("--img", type=Path, default=ROOT / "docs" / "img" / "physics")
    ap.add_argument("--bench", type=Path, default=None, help="the JSON of scripts/bench.py --json")
    args = ap.parse_args()
    args.img.mkdir(parents=True, exist_ok=True)
    block: list[str] = []
    missing = [name for name in EXPERIMENTS if not load_runs(args.runs, name)]
    if missing:
        block += [f"No `grow.py` runs on this physics (in {args.runs.name}/) of: {', '.join(missing)}.", ""]
    for name in EXPERIMENTS:
        runs = load_runs(args.runs, name)
        if not runs:
            continue
        block += run_table(name, runs)
        med = _median_run(runs)
        pics = []
        shutil.copyfile(Path(med["run_dir"]) / "legs.png", args.img / f"{name}_legs.png")
        reason = film(Path(med["run_dir"]) / "network.json", args.img / f"{name}_film.png")
        if reason is None:
            pics += [f"![{name} filmstrip](img/physics/{name}_film.png)", f"![{name} GIF](img/physics/{name}_film.gif)"]
        else:
            print(f"{name}: no filmstrip: {reason}")
        pics.append(f"![{name} hip traces](img/physics/{name}_legs.png)")
        block += [f"Median run (seed {med['seed']}, {med['best_fitness']:.3f} m):", "", *pics, ""]
    for compare in args.compare:
        block += compare_section(compare, args.img)
    tasks: dict[str, list[Path]] = {}
    for compare in args.compare:
        tasks.setdefault(task_of(compare), []).append(compare)
    for task, compares in tasks.items():
        names = ", ".join(c.name for c in compares)
        block += [
            f"### All comparisons on {task} together ({names})",
            "",
            "Each method and seed from the last comparison listed that ran it (a method rerun under a changed "
            "config replaces its earlier rows):",
            "",
            *combined_table([c / "compare.csv" for c in compares], ceiling_of(task)),
            "",
            f"At equal evaluations, each method's best distance{on_drawn_ground(compares)} after as many "
            "evaluations as growth spent in that seed:",
            "",
            *equal_evaluations([c / "compare_curves.csv" for c in compares]),
            "",
        ]
    if args.bench is not None:
        block += ["### Speed (scripts/bench.py)", "", *bench_lines(json.loads(args.bench.read_text())), ""]
    for page in (ROOT / "docs" / "physics.md", ROOT / "docs" / "results.md"):
        replace_block(page, ["## Physics bodies (generated)", "", *block])
        print(f"wrote {page}")


if __name__ == "__main__":
    main()
