"""Fitness after each module beside the thesis' figures, and the median (range) cells of the results page (6.2)."""

from __future__ import annotations

import statistics

MODULE_THESIS = {  # the thesis' fitness after module k (1-based), where its text gives one
    "biped_walk": {1: 261, 2: 350, 3: 440},
    "biped_walk_front": {1: 240, 2: 450, 3: 480},
    "biped_walk_mmm_1": {1: 341, 3: 373, 6: 377},
    "biped_walk_mmm_2": {1: 358, 2: 389, 3: 394, 4: 396},
}


def module_table(name: str, runs: list[dict]) -> list[str]:
    """Fitness after each module, median (range) over the seeds that grew it, beside the thesis' (6.2)."""
    most = max(len(r.get("module_fitness", [])) for r in runs)
    if most < 2:
        return []
    thesis = MODULE_THESIS.get(name, {})
    lines = ["Best fitness after each module (seeds that grew it):", ""]
    lines += ["| module | ours | seeds | thesis |", "|---|---|---|---|"]
    for k in range(most):
        got = [r["module_fitness"][k] for r in runs if len(r.get("module_fitness", [])) > k]
        lines.append(f"| {k + 1} | {span(got)} | {len(got)} | {thesis.get(k + 1, '')} |")
    return [*lines, ""]


def span(values: list[float], fmt: str = "{:.0f}") -> str:
    med = statistics.median(values)
    return f"{fmt.format(med)} ({fmt.format(min(values))}-{fmt.format(max(values))})"
