"""Fitness after each module beside the thesis' figures, and the median (range) cells of the results page (6.2)."""

from __future__ import annotations

import statistics

from torchgrow.report.claims import claim


def module_table(name: str, runs: list[dict]) -> list[str]:
    """Fitness after each module, median (range) over the seeds that grew it, beside the thesis' (6.2).

    The thesis' figure after module k is the claims table's (``Claim.modules``).
    """
    most = max(len(r.get("module_fitness", [])) for r in runs)
    if most < 2:
        return []
    found = claim(name)
    thesis = found.modules if found else {}
    lines = ["Best fitness after each module (seeds that grew it):", ""]
    lines += ["| module | ours | seeds | thesis |", "|---|---|---|---|"]
    for k in range(most):
        got = [r["module_fitness"][k] for r in runs if len(r.get("module_fitness", [])) > k]
        figure = thesis.get(k + 1)
        cell = "" if figure is None else f"{figure:g}"
        lines.append(f"| {k + 1} | {span(got)} | {len(got)} | {cell} |")
    return [*lines, ""]


def span(values: list[float], fmt: str = "{:.0f}") -> str:
    """``median (min-max)`` of ``values`` in ``fmt``: a cell of the results page's tables (6.2)."""
    med = statistics.median(values)
    return f"{fmt.format(med)} ({fmt.format(min(values))}-{fmt.format(max(values))})"
