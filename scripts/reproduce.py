"""Run the thesis reproductions: every experiment config over seeds 0..4 (Hydra multirun).

``python scripts/reproduce.py [--out runs/reproduce] [--seeds 0 1 2 3 4] [EXPERIMENT ...]``

Each experiment's runs land in ``OUT/EXPERIMENT/<n>/`` (summary.json, network.json,
figures).  An experiment whose directory exists is skipped, never overwritten.
Then build the results page with ``python scripts/results.py OUT``.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
EXPERIMENTS = sorted(p.stem for p in (ROOT / "conf" / "experiment").glob("*.yaml"))


def main() -> None:
    """Run the named (default: all) experiments over the seeds."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("experiments", nargs="*", metavar="EXPERIMENT", help=f"default: all of {', '.join(EXPERIMENTS)}")
    ap.add_argument("--out", type=Path, default=ROOT / "runs" / "reproduce")
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2, 3, 4])
    args = ap.parse_args()
    unknown = sorted(set(args.experiments) - set(EXPERIMENTS))
    if unknown:
        ap.error(f"unknown experiment {unknown[0]!r}; expected one of: {', '.join(EXPERIMENTS)}")
    for name in args.experiments or EXPERIMENTS:
        out = args.out / name
        if out.exists():
            print(f"{name}: {out} exists, skipped", flush=True)
            continue
        seeds = ",".join(map(str, args.seeds))
        cmd = [
            sys.executable,
            str(ROOT / "scripts" / "grow.py"),
            "-m",
            f"+experiment={name}",
            f"seed={seeds}",
            "quiet=true",
            f"hydra.sweep.dir={out}",
            "hydra.sweep.subdir=seed${seed}",
        ]
        print(f"{name}: {' '.join(cmd[2:])}", flush=True)
        proc = subprocess.run(cmd, cwd=ROOT)
        if proc.returncode != 0:
            sys.exit(f"{name} failed with exit status {proc.returncode}")


if __name__ == "__main__":
    main()
