"""Check that a change leaves every quick experiment's results byte for byte (issues 15, 16).

``python scripts/regress.py record MANIFEST [--seeds 0 1] [--jobs 2] [EXPERIMENT ...]``
runs each experiment (default: the quick ones below) on each seed with
``scripts/grow.py +experiment=NAME seed=S`` and writes MANIFEST: per run the
SHA-256 of ``network.json`` and of ``summary.json`` less its ``wall_s`` (keys
sorted).  ``record --from RUNS`` hashes finished runs laid out as ``RUNS/EXPERIMENT/seedS``
(``scripts/reproduce.py``'s layout) instead.  ``python scripts/regress.py check MANIFEST`` reruns the manifest's
runs and lists every one whose hashes differ; it exits 1 if any does.

Record before a refactor, check after it: a refactor that changes no number
passes.  The hashes hold on one machine and torch build (floating-point
reductions may differ elsewhere).  Runs go to a temporary directory, removed
afterwards; nothing of the project is written but MANIFEST, which ``record``
refuses to overwrite.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
EXPERIMENTS = sorted(p.stem for p in (ROOT / "conf" / "experiment").glob("*.yaml"))
QUICK = [
    "biped_walk",
    "biped_walk_front",
    "biped_walk_full",
    "biped_walk_mmm_1",
    "biped_walk_mmm_2",
    "biped_jump",
    "biped_jump_paste",
    "copy_paste",
    "placement_rear_then_front",
    "quadruped_pronk",
    "quadruped_pronk_paste",
    "biped_2dof",
    "dual_gait",
]
"""The experiments whose seeds 0-1 run in about a minute or less each on an idle 2-core machine."""


def digest(run_dir: Path) -> dict[str, str]:
    """SHA-256 of a run's ``network.json`` and of its ``summary.json`` less ``wall_s``."""
    summary = json.loads((run_dir / "summary.json").read_text())
    summary.pop("wall_s", None)
    return {
        "network": hashlib.sha256((run_dir / "network.json").read_bytes()).hexdigest(),
        "summary": hashlib.sha256(json.dumps(summary, sort_keys=True).encode()).hexdigest(),
    }


def run_one(key: str, scratch: Path) -> dict[str, str]:
    """Run ``EXPERIMENT/seedS`` into ``scratch`` and return its digest."""
    name, seed = key.split("/seed")
    out = scratch / name / f"seed{seed}"
    cmd = [
        sys.executable,
        str(ROOT / "scripts" / "grow.py"),
        f"+experiment={name}",
        f"seed={seed}",
        "quiet=true",
        "film=false",
        f"hydra.run.dir={out}",
    ]
    start = time.perf_counter()
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{key} failed with exit status {proc.returncode}:\n{proc.stderr[-2000:]}")
    print(f"{key}: {time.perf_counter() - start:.0f} s", flush=True)
    return digest(out)


def run_all(keys: list[str], jobs: int) -> dict[str, dict[str, str]]:
    """Digests of the runs ``keys`` (``EXPERIMENT/seedS``), ``jobs`` at a time."""
    with tempfile.TemporaryDirectory(prefix="torchgrow-regress-") as scratch:
        with ThreadPoolExecutor(max_workers=jobs) as pool:
            digests = list(pool.map(lambda k: run_one(k, Path(scratch)), keys))
    return dict(zip(keys, digests, strict=True))


def main() -> None:
    """Record or check a manifest of run digests."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mode", choices=["record", "check"])
    ap.add_argument("manifest", type=Path)
    ap.add_argument("experiments", nargs="*", metavar="EXPERIMENT", help="record only; default: the quick ones")
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument(
        "--from",
        dest="runs",
        type=Path,
        help="record only: hash the finished runs RUNS/EXPERIMENT/seedS (scripts/reproduce.py's) instead",
    )
    args = ap.parse_intermixed_args()
    if args.mode == "record":
        unknown = sorted(set(args.experiments) - set(EXPERIMENTS))
        if unknown:
            ap.error(f"unknown experiment {unknown[0]!r}; expected one of: {', '.join(EXPERIMENTS)}")
        if args.manifest.exists():
            ap.error(f"{args.manifest} exists; record refuses to overwrite it (check it, or name a new file)")
        keys = [f"{n}/seed{s}" for n in args.experiments or QUICK for s in args.seeds]
        if args.runs is not None:
            missing = [k for k in keys if not (args.runs / k / "summary.json").is_file()]
            if missing:
                ap.error(
                    f"--from {args.runs}: no finished run {missing[0]} (expected {args.runs}/{missing[0]}/summary.json)"
                )
            digests = {k: digest(args.runs / k) for k in keys}
        else:
            digests = run_all(keys, args.jobs)
        args.manifest.write_text(json.dumps(digests, indent=1, sort_keys=True) + "\n")
        print(f"recorded {len(keys)} runs into {args.manifest}")
        return
    if not args.manifest.is_file():
        ap.error(f"{args.manifest}: no such manifest; expected one written by 'regress.py record'")
    want = json.loads(args.manifest.read_text())
    got = run_all(sorted(want), args.jobs)
    changed = [k for k in sorted(want) if got[k] != want[k]]
    for key in changed:
        parts = [p for p in ("network", "summary") if got[key][p] != want[key][p]]
        print(f"changed: {key} ({', '.join(parts)})")
    print(f"{len(want) - len(changed)} of {len(want)} runs unchanged")
    sys.exit(1 if changed else 0)


if __name__ == "__main__":
    main()
