"""``torchgrow-sweep-summary`` / ``python scripts/sweep_summary.py MULTIRUN_DIR``: one table across a sweep.

A Hydra multirun (``python scripts/grow.py -m ...``) leaves one directory per run, each
with its ``summary.json`` and ``.hydra/overrides.yaml``.  This command reads them all and
writes ``sweep_summary.csv``, ``sweep_summary.md`` (one row per run: the swept overrides,
fitness, size, effort, status) and ``sweep_summary.png`` (the thesis' comparisons of
module plans and placements, 6.3-6.5) into the multirun directory.  ``--force`` replaces
an existing summary; errors print one line and exit with 2.

The columns and an example: docs/sweeps.md, The table across a sweep.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

import yaml

from torchgrow.figures import save_figure, sweep_figure

OUTPUTS = ("sweep_summary.csv", "sweep_summary.md", "sweep_summary.png")
METRICS = ("best_fitness", "max_fitness", "neurons", "module_sizes", "generations", "evaluations", "wall_s")


class SweepError(ValueError):
    """The multirun directory is missing, holds no runs, or its summaries exist already."""


@dataclass
class Run:
    """One run of a sweep: its directory (relative), overrides and results (empty when it has none)."""

    name: str
    overrides: dict[str, str]
    results: dict[str, Any] = field(default_factory=dict)
    status: str = "ok"


def _natural(name: str) -> list[Any]:
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", name)]


def _overrides(run_dir: Path) -> dict[str, str]:
    path = run_dir / ".hydra" / "overrides.yaml"
    if not path.exists():
        return {}
    try:
        items = yaml.safe_load(path.read_text()) or []
    except yaml.YAMLError:
        return {}
    out: dict[str, str] = {}
    for item in items if isinstance(items, list) else []:
        key, _, value = str(item).partition("=")
        out[key.lstrip("+~")] = value
    return out


def _results(run_dir: Path) -> tuple[dict[str, Any], str]:
    path = run_dir / "summary.json"
    if not path.exists():
        return {}, "no summary.json (failed or unfinished)"
    try:
        data = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError):
        return {}, "unreadable summary.json"
    if not isinstance(data, dict):
        return {}, "unreadable summary.json"
    return data, "ok"


def collect(multirun_dir: Path) -> list[Run]:
    """Every run under ``multirun_dir``: a directory with ``summary.json`` or ``.hydra/overrides.yaml``."""
    if not multirun_dir.is_dir():
        raise SweepError(f"{multirun_dir}: no such directory")
    dirs = {p.parent for p in multirun_dir.rglob("summary.json")}
    dirs |= {p.parent.parent for p in multirun_dir.rglob(".hydra/overrides.yaml")}
    dirs.discard(multirun_dir)  # a multirun dir's own .hydra (if any) is not a run
    runs = []
    for d in sorted(dirs, key=lambda p: _natural(str(p.relative_to(multirun_dir)))):
        results, status = _results(d)
        runs.append(Run(str(d.relative_to(multirun_dir)), _overrides(d), results, status))
    if not runs:
        raise SweepError(f"{multirun_dir}: no runs found (no */summary.json or */.hydra/overrides.yaml)")
    return runs


def swept_keys(runs: list[Run]) -> tuple[list[str], dict[str, str]]:
    """``(swept, common)``: override keys whose values differ between runs, and those shared by all."""
    keys: list[str] = []
    for r in runs:
        keys += [k for k in r.overrides if k not in keys]
    swept = [k for k in keys if len({r.overrides.get(k) for r in runs}) > 1 or len(runs) == 1]
    common = {k: runs[0].overrides[k] for k in keys if k not in swept}
    return swept, common


def _cell(key: str, value: Any) -> str:
    if value is None:
        return ""
    if key == "module_sizes" and isinstance(value, list):
        return ":".join(map(str, value)) or "-"
    return f"{value:g}" if isinstance(value, float) else str(value)


def table(runs: list[Run], swept: list[str]) -> tuple[list[str], list[list[str]]]:
    """The header and one row per run: run, swept overrides, the metrics, status."""
    header = ["run", *swept, *METRICS, "status"]
    rows = [
        [r.name, *(r.overrides.get(k, "") for k in swept), *(_cell(m, r.results.get(m)) for m in METRICS), r.status]
        for r in runs
    ]
    return header, rows


def to_csv(header: list[str], rows: list[list[str]]) -> str:
    """The table as CSV text."""
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(header)
    writer.writerows(rows)
    return buf.getvalue()


def to_markdown(header: list[str], rows: list[list[str]], *, title: str, common: dict[str, str]) -> str:
    """The table as a markdown page with a title and the overrides all runs share."""
    esc = [[v.replace("|", "\\|") for v in row] for row in [header, *rows]]
    lines = [f"# Sweep summary: {title}", ""]
    lines.append(f"{len(rows)} runs; common overrides: {' '.join(f'{k}={v}' for k, v in common.items()) or 'none'}")
    lines += ["", "| " + " | ".join(esc[0]) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in esc[1:]]
    return "\n".join(lines) + "\n"


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="torchgrow-sweep-summary",
        description="Tabulate and plot the runs of a Hydra multirun sweep (CSV, markdown, PNG).",
    )
    p.add_argument("multirun_dir", type=Path, help="the sweep's directory (hydra.sweep.dir, e.g. multirun/<date>)")
    p.add_argument("--force", action="store_true", help="replace sweep_summary.* files that exist already")
    return p


def summarize(multirun_dir: Path, *, force: bool = False) -> tuple[list[Path], list[Run]]:
    """Write the three summary files into ``multirun_dir``; return their paths and the runs."""
    paths = [multirun_dir / name for name in OUTPUTS]
    existing = [p for p in paths if p.exists()]
    if existing and not force:
        raise SweepError(f"{existing[0]} already exists; pass --force to replace the sweep's summary")
    runs = collect(multirun_dir)
    swept, common = swept_keys(runs)
    header, rows = table(runs, swept)
    paths[0].write_text(to_csv(header, rows))
    paths[1].write_text(to_markdown(header, rows, title=str(multirun_dir), common=common))
    ok = [r for r in runs if r.status == "ok"]
    if len(swept) == 1:
        labels = [r.overrides.get(swept[0], "") for r in ok]
    else:
        labels = [", ".join(f"{k}={r.overrides.get(k, '')}" for k in swept) or r.name for r in ok]
    max_fitness = next((r.results.get("max_fitness") for r in ok if r.results.get("max_fitness") is not None), None)
    fig = sweep_figure(
        labels,
        [float(r.results.get("best_fitness", float("nan"))) for r in ok],
        [float(r.results.get("neurons", float("nan"))) for r in ok],
        max_fitness=max_fitness,
        xlabel=", ".join(swept) or "run",
    )
    save_figure(fig, paths[2])
    return paths, runs


def run(argv: list[str] | None = None, *, stream: TextIO | None = None) -> int:
    """Run the command on ``argv``; return the exit status (0, or 2 after a one-line error)."""
    out = stream or sys.stdout
    args = _parser().parse_args(argv)
    try:
        paths, runs = summarize(args.multirun_dir, force=args.force)
    except (SweepError, OSError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    bad = [r for r in runs if r.status != "ok"]
    print(f"{len(runs)} runs ({len(bad)} without results) in {args.multirun_dir}", file=out)
    for path in paths:
        print(f"wrote {path}", file=out)
    return 0


def main(argv: list[str] | None = None) -> None:
    """Console entry point: exit with ``run``'s status."""
    sys.exit(run(argv))


if __name__ == "__main__":
    main()
