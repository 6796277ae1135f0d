"""Benchmark one generation of the batched engine against pure Python, neat-python and raw MuJoCo.

``python scripts/bench.py [--json] [--candidates 700] [--steps 500] [--python-candidates 14]
[--neat-candidates 14] [--physics/--no-physics] [--threads 2]``

For networks of 7, 23 and 35 SADM neurons it times one generation -- decoding
and simulating ``--candidates`` candidate new modules for ``--steps`` steps --
with ``torchgrow.engine``:

* on the 180-position biped, beside a pure-Python per-candidate evaluation of
  the same genomes (fitness checked) and neat-python's ``RecurrentNetwork`` on
  the same neurons and connections (both timed on a subset and scaled);
* with ``--physics`` (the default), closed loop on ``mujoco_quadruped`` (dof 1,
  2 substeps, ``--threads`` MuJoCo threads), beside the raw ``mujoco.batch``
  time of the same controls, as the overhead ``(generation - physics) / physics``
  (target <= 25%).

Prints a table, or with ``--json`` a JSON object (``torchgrow.bench.run``).
The logic lives in ``torchgrow.bench``.
"""

from __future__ import annotations

import argparse
import json

from torchgrow.bench import PLANS, build, python_fitness, run, table

__all__ = ["PLANS", "build", "main", "python_fitness"]


def main() -> None:
    """Parse arguments, run every size, print the table or JSON."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="print a JSON object instead of a table")
    ap.add_argument("--candidates", type=int, default=700)
    ap.add_argument("--steps", type=int, default=500)
    ap.add_argument("--python-candidates", type=int, default=14, help="candidates the Python reference runs")
    ap.add_argument("--neat-candidates", type=int, default=14, help="candidates neat-python runs")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--physics", action=argparse.BooleanOptionalAction, default=True, help="time the physics body")
    ap.add_argument("--threads", type=int, default=2, help="MuJoCo threads of the physics body")
    ap.add_argument("--physics-repeats", type=int, default=3, help="timed physics generations (and raw runs)")
    ap.add_argument("--sizes", type=int, nargs="+", default=sorted(PLANS), choices=sorted(PLANS))
    args = ap.parse_args()
    result = run(
        sizes=args.sizes,
        candidates=args.candidates,
        python_candidates=args.python_candidates,
        neat_candidates=args.neat_candidates,
        repeats=args.repeats,
        steps=args.steps,
        physics=args.physics,
        threads=args.threads,
        physics_repeats=args.physics_repeats,
    )
    print(json.dumps(result, indent=1) if args.json else table(result))


if __name__ == "__main__":
    main()
