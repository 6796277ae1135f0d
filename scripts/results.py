"""Build ``docs/results.md`` from reproduction runs (``scripts/reproduce.py``), never by hand.

``python scripts/results.py RUNS_DIR [--doc docs/results.md] [--img docs/img/results]``

For each experiment directory in RUNS_DIR (``<experiment>/seed<S>/summary.json``)
it tabulates, per stage, the median and range over seeds of the best fitness,
its share of the maximum, neurons, modules, generations, evaluations and wall
time, beside the thesis' own figures, and copies the leg trace and
fitness-per-module figures of the median run next to the page.  A legged
experiment also gets its gaits, stride or shuffle (``torchgrow.bodies.legged.gait``):
each run's ``gait`` from its summary, or, for a summary written before there
was one, recomputed by simulating its ``network.json`` again.  The page is
built by ``torchgrow.report.page``; the thesis' claims are ``torchgrow.report.claims``.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from torchgrow.report.page import write_baselines, write_block, write_page, write_sections

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    """Read every experiment under RUNS_DIR and write the results page (thesis chapters 6-8)."""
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
    ap.add_argument(
        "--sections",
        action="store_true",
        help="rewrite only the sections of RUNS' experiments in place and leave the rest of the page as it is",
    )
    ap.add_argument(
        "--baselines",
        action="store_true",
        help="rewrite only the baselines section from --compare (RUNS is not read) and leave the rest as it is",
    )
    args = ap.parse_args()
    if args.baselines:
        n = write_baselines(args.doc, args.compare)
        print(f"rewrote the baselines section of {args.doc} ({n} comparisons)")
        return
    if args.sections:
        n = write_sections(args.runs, args.doc, args.img)
        print(f"rewrote the sections of {n} experiments in {args.doc}")
        return
    if args.block:
        n = write_block(args.runs, args.doc, args.img, args.block)
        print(f"wrote the {args.block} block of {args.doc} ({n} experiments)")
        return
    n = write_page(args.runs, args.doc, args.img, args.preamble, args.compare)
    print(f"wrote {args.doc} ({n} experiments)")


if __name__ == "__main__":
    main()
