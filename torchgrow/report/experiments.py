"""One experiment's section of the results page: its runs over seeds beside the thesis' claim (6.2-8.3).

Read from ``<experiment>/seed<S>/summary.json`` run directories (``scripts/reproduce.py``):
a row per stage (median and range over seeds), the whole network, the fitness
after each module, how the run searched, its gait, and the median run's figures.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

from torchgrow.growth import at_maximum
from torchgrow.report.claims import claim
from torchgrow.report.gaits import gait_section
from torchgrow.report.legs import stage_legs
from torchgrow.report.modules import module_table, span
from torchgrow.report.notes import es_line, placement_line
from torchgrow.report.physics import run_table
from torchgrow.report.strides import stride_lines


def load_runs(exp_dir: Path) -> list[dict]:
    """The summaries of ``exp_dir/*/summary.json``, by directory name, each with its run dir as ``_dir``."""
    runs = []
    for path in sorted(exp_dir.glob("*/summary.json")):
        data = json.loads(path.read_text())
        data["_dir"] = path.parent
        runs.append(data)
    return runs


def stage_rows(runs: list[dict]) -> list[str]:
    """A table row per stage: best fitness, share of the maximum, runs at it, modules, generations (5.5)."""
    lines = []
    for k in range(len(runs[0]["stages"])):
        st = [r["stages"][k] for r in runs]
        best = [s["best_fitness"] for s in st]
        mx = st[0]["max_fitness"]
        pct = [100 * b / mx if mx else 100.0 for b in best]
        order = sorted(range(len(runs)), key=lambda i: best[i])
        med = st[order[len(order) // 2]]
        at_max = sum(at_maximum(b, mx) for b in best)
        lines.append(
            f"| {st[0]['name']} | {span(best)} | {mx:.1f} | {span(pct, '{:.1f}')} | {at_max}/{len(best)} | "
            f"{':'.join(map(str, med['module_sizes']))} | {span([s['generations'] for s in st])} | "
            f"{span([s['evaluations'] for s in st])} |"
        )
    return lines


def experiment_section(name: str, runs: list[dict], img_dir: Path, doc_dir: Path) -> list[str]:
    """Markdown lines for one experiment: a row per stage and the median run's figures (6.2-8.3).

    The heading and the ``Thesis:`` line are the claims table's (``Claim.where``,
    ``Claim.text``).  A physics experiment (no known maximum: metres, not a share
    of one) gets the physics table of ``torchgrow.report.physics``, every seed a row.
    """
    if runs[0]["max_fitness"] is None:
        return run_table(name, [{**r, "run_dir": str(r["_dir"])} for r in runs])
    found = claim(name)
    where, text = (found.where, found.text) if found else ("", "")
    seeds = [r["seed"] for r in runs]
    lines = [f"### `{name}` (thesis {where})", "", f"Thesis: {text}.", ""]
    lines += [f"Ours, seeds {', '.join(map(str, seeds))}: median (range).", ""]
    lines += [
        "| stage | best fitness | max | % of max | at max | modules (median run) | generations | evaluations |",
        "|---|---|---|---|---|---|---|---|",
        *stage_rows(runs),
    ]
    final = [r["best_fitness"] for r in runs]
    lines += [
        "",
        f"Whole network: {span([r['neurons'] for r in runs])} neurons; final best {span(final, '{:.1f}')} of "
        f"{runs[0]['max_fitness']:.1f}; wall_s {span([r['wall_s'] for r in runs], '{:.1f}')} per run.",
        "",
    ]
    lines += module_table(name, runs)
    for note in (es_line(runs[0]), placement_line(runs[0])):
        if note:
            lines += [note, ""]
    order = sorted(range(len(runs)), key=lambda i: final[i])
    median_run = runs[order[len(order) // 2]]
    lines += stride_lines(runs, median_run)
    lines += gait_section(name, median_run)
    img_dir.mkdir(parents=True, exist_ok=True)
    lines += stage_legs(name, median_run, img_dir, doc_dir)
    lines += median_figures(name, median_run, img_dir, doc_dir)
    return [*lines, ""]


def median_figures(name: str, run: dict, img_dir: Path, doc_dir: Path) -> list[str]:
    """Copy the median run's leg trace and fitness-per-module figures next to the page; their image lines."""
    lines = []
    for fig in ("legs.png", "fitness.png"):
        src = run["_dir"] / fig
        if src.exists():
            dst = img_dir / f"{name}_{fig}"
            shutil.copyfile(src, dst)
            lines.append(f"![{name} {fig[:-4]} (seed {run['seed']})]({dst.relative_to(doc_dir).as_posix()})")
    return lines
