"""The results page's engine speed, from ``scripts/bench.py --json`` (beyond the thesis: a 5.3 ES generation timed)."""

from __future__ import annotations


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
