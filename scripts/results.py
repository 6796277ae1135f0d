"""Build ``docs/results.md`` from reproduction runs (``scripts/reproduce.py``), never by hand.

``python scripts/results.py RUNS_DIR [--doc docs/results.md] [--img docs/img/results]``

For each experiment directory in RUNS_DIR (``<experiment>/seed<S>/summary.json``)
it tabulates, per stage, the median and range over seeds of the best fitness,
its share of the maximum, neurons, modules, generations, evaluations and wall
time, beside the thesis' own figures, and copies the leg trace and
fitness-per-module figures of the median run next to the page.  A legged
experiment also gets its gaits, stride or shuffle (``torchgrow.bodies.gait``):
each run's ``gait`` from its summary, or, for a summary written before there
was one, recomputed by simulating its ``network.json`` again.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
from pathlib import Path

from torchgrow.cli.run_notes import es_line, placement_line
from torchgrow.figures import save_figure
from torchgrow.growth import at_maximum
from torchgrow.physics_report import BLOCKS, physics_block, replace_block, run_table
from torchgrow.report.modules import module_table, span
from torchgrow.report.strides import stride_lines

ROOT = Path(__file__).resolve().parents[1]

THESIS = {
    "biped_walk": ("6.2, Fig. 6-10", "261, 350, 440 after 2, 2:2, 2:2:3; 7 neurons, < 100 generations"),
    "biped_walk_mmm_1": (
        "6.2, Figs. 6-1 to 6-3",
        "MMM, knee-lock reset, 2 then modules of 1: 341 after module 1, 373 after module 3, 377 with six modules "
        '(of its maximum 430, "14.25 complete strides"); legs between 0 and 40',
    ),
    "biped_walk_mmm_2": (
        "6.2, Fig. 6-4",
        "MMM, knee-lock reset, modules of 2: 358 after module 1, 389 after module 2, then +5, +2: 396 at most",
    ),
    "biped_walk_stride": ("beyond 6.2", "no figure: the thesis' SADM walk (biped_walk) under the knee-lock reset"),
    "quadruped_trot_stride": ("beyond 6.3", "no figure: the thesis' trot (quadruped_trot) under the knee-lock reset"),
    "biped_2dof_stride": ("beyond 7.3", "no figure: the 2-DOF deconstraint (biped_2dof) under the stride rules"),
    "legged_hexapod": (
        "beyond 6.3",
        "no figure: `body=legged` (a hexapod, tripod gait) grown from the command line with the plan of "
        "docs/strides.md, the thesis' rule, hearing its hips",
    ),
    "biped_walk_full": ("6.2, Figs. 6-6, 6-7", "fully connected growth slows or stops; fitness fell with modules"),
    "biped_walk_front": ("6.4, Fig. 6-16", "240, 450, 480 (the maximum) after 2, 2:2, 2:2:2; 6 neurons"),
    "placement_rear_then_front": ("6.4, Figs. 6-17, 6-18", "rear 2:2:4, then front 2:5: 450 of 480; 15 neurons"),
    "biped_2dof": ("7.3, C.3", "2:2:3, then 2:1:1 (2:2:3:2:1 shown); 11 neurons"),
    "quadruped_trot": ("6.3, Fig. 6-13, C.1", "5:3:2:4:4:5, 23 neurons, maximum after 104 generations"),
    "quadruped_trot_2dof": ("7.3, C.4", "+ 4:3:2:1:2: 35 neurons in 11 modules"),
    "biped_jump": ("C.2", "2:2:2, 6 neurons"),
    "quadruped_pronk": ("C.2", "4:1:1:1, 7 neurons"),
    "biped_jump_paste": (
        "7.4 on C.2",
        'copy and paste "may be useful" for a jump (no figure); the jump of C.2 grew 2:2:2, 6 neurons',
    ),
    "quadruped_pronk_paste": (
        "7.4 on C.2",
        'copy and paste "may be useful" for a pronk (no figure); the pronk of C.2 grew 4:1:1:1, 7 neurons',
    ),
    "vision_sadm": (
        "8.2, Figs. 8-3 to 8-5",
        "SADM, free placement: 1x1 mastered with 4:2 (20 of 20); 3x3 reached 20 of 40 with 4:3 (go right, go left) "
        "and stalled there through modules of 2, 3, 4 and 5 neurons",
    ),
    "vision_sadm_drift": (
        "8.2, Figs. 8-3 to 8-5",
        "the thesis' SADM run (vision_sadm) stalled at 20 of 40 in 3x3; this one changes only the search "
        "(sigma 0.5, neutral drift)",
    ),
    "vision_3x3": ("8.2, Fig. 8-8", "McCulloch-Pitts neurons, front placement: all 4 patterns with 4 modules of 4"),
    "vision": (
        "8.2, Figs. 8-6 to 8-9",
        "McCulloch-Pitts neurons, front placement: 3x3 mastered (all 4 patterns) with 4 modules of 4 neurons; "
        "stages 1 and 3 mastered",
    ),
    "dual_gait": ("7.5, Fig. 7-12", "a first module of 4 neurons failed to switch gaits, 5 succeeded; 5:3:2:1"),
    "copy_paste": ("7.4, Fig. 7-10", "hop 2:3, then translation modules 2:2:3: 17 neurons (the direct walk needs 7)"),
    "integration": (
        "8.3, Figs. 8-11, 8-12, Table 2",
        "interface 2:4:3:5:2 reached 1997 of 2000 (walk 998, jump 999) with 1500 generations per module",
    ),
}

THESIS_GAIT_TABLE = {  # 8.3, Table 2: per interface module, fitness for walking, jumping, total
    "integration": [(882, 755, 1637), (910, 840, 1750), (903, 900, 1803), (953, 948, 1901), (998, 999, 1997)],
}


def _runs(exp_dir: Path) -> list[dict]:
    runs = []
    for path in sorted(exp_dir.glob("*/summary.json")):
        data = json.loads(path.read_text())
        data["_dir"] = path.parent
        runs.append(data)
    return runs


def stage_legs(name: str, run: dict, img_dir: Path, doc_dir: Path) -> list[str]:
    """Leg traces of the run's earlier stages (5.5): the network as each stage left it, on that stage's body.

    Drawn for the leading stages that grow on the network carried so far and keep
    its outputs (not isolated, no source or copies, no front placement) on a legged
    body; the network is the first modules of the run's network file, and a trace
    is drawn only if it scores the stage's recorded best fitness.  The last stage's
    trace is the run's own ``legs.png``.
    """
    from omegaconf import OmegaConf

    from torchgrow.config import validate
    from torchgrow.io import load_network
    from torchgrow.network import ModularNetwork
    from torchgrow.run import _legs

    cfg_path, net_path = run["_dir"] / ".hydra" / "config.yaml", run["_dir"] / "network.json"
    records = run.get("stages") or []
    if len(records) < 2 or not cfg_path.exists() or not net_path.exists():
        return []
    settings = validate(OmegaConf.load(cfg_path))
    network, _ = load_network(net_path)
    lines, count = [], 0
    for k, (stage, record) in enumerate(zip(settings.stages[:-1], records[:-1], strict=False)):
        carried = not (stage.isolated or stage.source or stage.copies > 1 or stage.placement.outputs_from_new)
        if not carried or not hasattr(stage.body, "legs"):
            break
        count += len(record["module_sizes"])
        if len(network.outputs) < stage.body.n_actuators or count > len(network.growth_modules):
            break
        part = ModularNetwork(neuron=network.neuron, n_sensors=network.n_sensors)
        for module in network.growth_modules[:count]:
            part.add_module(module)
        part.outputs = list(network.outputs[: stage.body.n_actuators])
        if any(o >= part.n_neurons for o in part.outputs):  # a later stage moved the outputs (front placement)
            break
        title = f"stage {stage.name}: {count} modules, {':'.join(map(str, part.module_sizes))}"
        sim, fig = _legs(settings.for_stage(k), part, f"{title}, distance {record['best_fitness']:g}")
        if abs(float(sim.fitness[0]) - record["best_fitness"]) > 1e-3 * max(1.0, abs(record["best_fitness"])):
            break  # not the network the stage left: draw nothing rather than a wrong trace
        dst = img_dir / f"{name}_legs_{stage.name}.png"
        img_dir.mkdir(parents=True, exist_ok=True)
        save_figure(fig, dst)
        lines.append(f"![{name} legs, stage {stage.name} (seed {run['seed']})]({dst.relative_to(doc_dir).as_posix()})")
    return lines


def experiment_section(name: str, runs: list[dict], img_dir: Path, doc_dir: Path) -> list[str]:
    """Markdown lines for one experiment: a row per stage and the median run's figures.

    A physics experiment (no known maximum: metres, not a share of one) gets
    the physics table of ``torchgrow.physics_report``, every seed a row.
    """
    if runs[0]["max_fitness"] is None:
        return run_table(name, [{**r, "run_dir": str(r["_dir"])} for r in runs])
    where, claim = THESIS.get(name, ("", ""))
    seeds = [r["seed"] for r in runs]
    lines = [
        f"### `{name}` (thesis {where})",
        "",
        f"Thesis: {claim}.",
        "",
        f"Ours, seeds {', '.join(map(str, seeds))}: median (range).",
        "",
        "| stage | best fitness | max | % of max | at max | modules (median run) | generations | evaluations |",
        "|---|---|---|---|---|---|---|---|",
    ]
    n_stages = len(runs[0]["stages"])
    for k in range(n_stages):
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
    neurons = [r["neurons"] for r in runs]
    wall = [r["wall_s"] for r in runs]
    final = [r["best_fitness"] for r in runs]
    lines += [
        "",
        f"Whole network: {span(neurons)} neurons; final best {span(final, '{:.1f}')} of "
        f"{runs[0]['max_fitness']:.1f}; wall_s {span(wall, '{:.1f}')} per run.",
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
    for fig in ("legs.png", "fitness.png"):
        src = median_run["_dir"] / fig
        if src.exists():
            dst = img_dir / f"{name}_{fig}"
            shutil.copyfile(src, dst)
            lines.append(f"![{name} {fig[:-4]} (seed {median_run['seed']})]({dst.relative_to(doc_dir).as_posix()})")
    lines.append("")
    return lines


def gait_rows(run_dir: Path) -> list[tuple[str, dict[str, float]]]:
    """Each gait's fitness after each module of the last stage (8.3's Table 2), from the run's network file.

    The network after module m is its first m modules (growth only adds frozen
    modules), resimulated on the body that ``network.json`` records; only for
    bodies that score several gaits (``gait_fitness``).  Empty otherwise.
    """
    path = run_dir / "network.json"
    if not path.exists():
        return []
    from torchgrow.bodies import BODIES, make_body
    from torchgrow.engine import simulate_network
    from torchgrow.io import network_from_dict

    data = json.loads(path.read_text())
    info = data.get("body") or {}
    if info.get("name") not in BODIES:
        return []
    body = make_body(info["name"], **info.get("settings", {}))
    if not hasattr(body, "gait_fitness"):
        return []
    rows = []
    for m in range(1, len(data["modules"]) + 1):
        net = network_from_dict({**data, "modules": data["modules"][:m], "outputs": []}, source=str(path))
        if any(o >= net.n_neurons for o in data["outputs"]):
            continue  # the outputs are on a later module (front placement)
        net.outputs = list(data["outputs"])
        sim = simulate_network(net, body)
        fire = sim.outputs[..., net.outputs] > 0.5
        sizes = ":".join(str(mod["size"]) for mod in data["modules"][:m])
        rows.append((sizes, {g: float(v[0]) for g, v in body.gait_fitness(fire).items()}))
    return rows


def gait_section(name: str, run: dict) -> list[str]:
    """Markdown table of each gait's fitness per module of the median run, beside the thesis' (Table 2 of 8.3)."""
    rows = gait_rows(run["_dir"])
    if not rows:
        return []
    gaits = list(rows[0][1])
    thesis = THESIS_GAIT_TABLE.get(name, [])
    head = "| modules | " + " | ".join(gaits) + " | total |"
    if thesis:
        head += " thesis (" + ", ".join(gaits) + ", total) |"
    lines = [
        f"Per-gait fitness after each module (seed {run['seed']}, the median run):",
        "",
        head,
        "|" + "---|" * (len(gaits) + 2 + (1 if thesis else 0)),
    ]
    for k, (sizes, fit) in enumerate(rows):
        cells = " | ".join(f"{fit[g]:g}" for g in gaits)
        ref = f" {', '.join(map(str, thesis[k]))} |" if k < len(thesis) else (" |" if thesis else "")
        lines.append(f"| {sizes} | {cells} | {sum(fit.values()):g} |{ref}")
    return [*lines, ""]


def bench_section(data: dict) -> list[str]:
    """Markdown lines for the engine benchmark (``scripts/bench.py --json > RUNS_DIR/bench.json``)."""
    lines = [
        "## Engine speed (generated from `bench.json`)",
        "",
        f"`python scripts/bench.py --json`: one generation, {data['candidates']} candidates x {data['steps']} "
        f"steps, biped 180, SADM, {data['threads']} threads, torch {data['torch']}, against a pure-Python "
        "per-candidate evaluation of the same genomes (timed on a subset and scaled; fitness agreement shown).",
        "",
        "| neurons | engine ms / generation | pure Python ms / generation | ratio | Python agrees |",
        "|---|---|---|---|---|",
    ]
    for size, ms in data["ms_per_generation"].items():
        lines.append(
            f"| {size} | {ms:.1f} | {data['python_ms_per_generation'][size]:.0f} | "
            f"{data['ratio_vs_python'][size]:.0f} | {data['python_agrees'][size]} |"
        )
    if "ratio_vs_neat" in data:
        lines += ["", "| neurons | neat-python RecurrentNetwork ms / generation | ratio |", "|---|---|---|"]
        lines += [
            f"| {size} | {data['neat_ms_per_generation'][size]:.0f} | {ratio:.0f} |"
            for size, ratio in data["ratio_vs_neat"].items()
        ]
    if "physics_ms_per_generation" in data:
        lines += [
            "",
            "| neurons | mujoco_quadruped generation ms | raw mujoco.batch ms | network + adapter overhead |",
            "|---|---|---|---|",
        ]
        lines += [
            f"| {size} | {ms:.0f} | {data['raw_physics_ms'][size]:.0f} | {data['physics_overhead_pct'][size]:.1f}% |"
            for size, ms in data["physics_ms_per_generation"].items()
        ]
    return [*lines, ""]


THESIS_BASELINE_CLAIMS = {  # 6.5, 8.2: what growth needed against a fixed network
    "biped_walk": "6.2, 6.5: growth walked in under 100 generations; McMinn's fixed network needed 1000",
    "quadruped_trot": "6.3, 6.5: growth trotted at the maximum after 104 generations; McMinn's needed 1500",
    "vision_3x3": "8.2: Reddipogu's fixed network (EARL) needed more than 13,000 generations for the patterns",
}


def baselines_section(compare_dir: Path, doc_dir: Path) -> list[str]:
    """Markdown lines for the baseline comparisons (``scripts/compare.py``) found under ``compare_dir``.

    Each task's table is copied from its generated ``compare.md``, beside the thesis' claim (6.5).
    """
    found = sorted(d for d in compare_dir.iterdir() if (d / "compare.md").exists()) if compare_dir.is_dir() else []
    if not found:
        return []
    lines = [
        "## Baselines (generated by `scripts/compare.py`, see [baselines.md](baselines.md))",
        "",
        "Every method with the same evaluation budget and seeds 0-4; `evaluations to 95%` counts simulated "
        "candidates until the best first reached 95% of the maximum (`n.r.`: not reached).",
        "",
    ]
    for d in found:
        md = (d / "compare.md").read_text().splitlines()
        setting = next((line for line in md[1:] if line.strip()), "")  # the line under the title: task, budget
        lines += [f"### `{d.name}`", ""]
        claim = THESIS_BASELINE_CLAIMS.get(d.name)
        if claim:
            lines += [f"Thesis: {claim}.", ""]
        if setting:
            lines += [setting, ""]
        lines += [line for line in md if line.startswith("|")]
        lines.append("")
        if (d / "compare.png").exists():
            rel = Path(os.path.relpath(d / "compare.png", doc_dir)).as_posix()
            lines += [f"![{d.name} comparison]({rel})", ""]
    return lines


def main() -> None:
    """Read every experiment under RUNS_DIR and write the results page."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", type=Path)
    ap.add_argument("--doc", type=Path, default=ROOT / "docs" / "results.md")
    ap.add_argument("--img", type=Path, default=ROOT / "docs" / "img" / "results")
    ap.add_argument(
        "--preamble",
        type=Path,
        default=ROOT / "docs" / "results_preamble.md",
        help="hand-written text placed before the generated tables",
    )
    ap.add_argument(
        "--compare",
        type=Path,
        default=ROOT / "docs" / "compare",
        help="where the baseline comparisons are (scripts/compare.py out=DIR/<task>)",
    )
    ap.add_argument(
        "--block",
        choices=["strides"],
        help="write RUNS' experiments into this generated block of the page and leave the rest as it is",
    )
    args = ap.parse_args()
    exps = [d for d in sorted(args.runs.iterdir()) if d.is_dir() and _runs(d)]
    if not exps:
        raise SystemExit(f"error: no runs with summary.json under {args.runs}")
    if args.block:
        block = [f"## Stride rules (generated by `scripts/results.py {args.runs.name} --block {args.block}`)", ""]
        for d in exps:
            block += experiment_section(d.name, _runs(d), args.img, args.doc.parent)
        replace_block(args.doc, block, args.block)
        print(f"wrote the {args.block} block of {args.doc} ({len(exps)} experiments)")
        return
    lines = [args.preamble.read_text().rstrip(), ""] if args.preamble.exists() else []
    lines += [
        "## Reproductions (generated by `scripts/results.py`)",
        "",
        "Every row: `python scripts/reproduce.py` (seeds 0-4, each experiment's config in "
        "`conf/experiment/`), then `python scripts/results.py runs/reproduce`.",
        "",
    ]
    for d in exps:
        lines += experiment_section(d.name, _runs(d), args.img, args.doc.parent)
    lines += baselines_section(args.compare, args.doc.parent)
    bench = args.runs / "bench.json"
    if bench.exists():
        lines += bench_section(json.loads(bench.read_text()))
    old = args.doc.read_text() if args.doc.exists() else ""
    kept = {name: physics_block(old, name) for name in BLOCKS}
    args.doc.write_text("\n".join(lines) + "\n")
    for name, block in kept.items():  # blocks generated from other runs (physics, strides): keep them
        if block is not None:
            replace_block(args.doc, block, name)
    print(f"wrote {args.doc} ({len(exps)} experiments)")


if __name__ == "__main__":
    main()
