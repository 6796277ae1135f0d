"""Benchmark one generation of the batched engine against a pure-Python evaluation.

``python scripts/bench.py [--json] [--candidates 700] [--python-candidates 14]``

For networks of 7 (2:2:3), 23 (5:3:2:4:4:5) and 35 (5 x 7) SADM neurons on the
180-position biped, it times one generation -- decoding and simulating 700
candidate new modules for 500 steps -- with ``torchgrow.engine.evaluate``, and in
the same run a straightforward per-candidate pure-Python evaluation of the same
genomes (nested loops over steps, neurons and inputs).  The Python evaluation
is timed on a subset of the candidates and scaled linearly to the full
population (each candidate costs the same); its fitness is checked against the
engine's on that subset.  Prints a table, or with ``--json`` a JSON object with
``ms_per_generation`` and ``ratio_vs_python`` per size.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

import torch

from torchgrow.bodies import Biped
from torchgrow.engine import evaluate
from torchgrow.es import MuPlusLambda
from torchgrow.genome import GenomeSpec, Population
from torchgrow.network import ModularNetwork
from torchgrow.placement import Placement

PLANS = {7: [2, 2, 3], 23: [5, 3, 2, 4, 4, 5], 35: [5] * 7}


def build(plan: list[int], candidates: int, seed: int) -> tuple[GenomeSpec, Population]:
    """A network of frozen random modules plus a population for its last module."""
    g = torch.Generator().manual_seed(seed)
    es = MuPlusLambda(mu=1, lam=candidates - 1, status_init_p=0.3)
    net = ModularNetwork(neuron="sadm")
    for size in plan[:-1]:
        spec = GenomeSpec(net, Placement("free"), size, 2)
        net.add_module(
            spec.to_module(spec.sample(1, g, status_p=0.3, device=torch.device("cpu"))).freeze(), outputs=spec.outputs
        )
    spec = GenomeSpec(net, Placement("free"), plan[-1], 2)
    return spec, es.init(spec, g, torch.device("cpu"))


def python_fitness(spec: GenomeSpec, pop: Population, index: int, body: Biped) -> float:
    """One candidate simulated with plain Python lists and loops (the reference)."""
    cand = spec.decode(pop.take(torch.tensor([index])))
    w = cand.w_n[0].tolist()
    t_, p_, a_ = (cand.params[k][0].tolist() for k in ("T", "P", "alpha"))
    n = len(w)
    y, v = [0.0] * n, [0.0] * n
    lo, hi = body.actuator.contact
    top = body.actuator.positions
    pos = [0, 0]
    fitness = 0.0
    outs = cand.outputs
    for _ in range(body.steps):
        new_y = [0.0] * n
        for i in range(n):
            s = 0.0
            row = w[i]
            for j in range(n):
                s += row[j] * y[j]
            u = s + a_[i] * v[i]
            new_y[i] = 1.0 if u > t_[i] else 0.0
            v[i] = u - p_[i] * new_y[i]
        y = new_y
        fire = [y[o] > 0.5 for o in outs]
        for leg in (0, 1):
            other = 1 - leg
            if fire[leg] and not fire[other] and lo <= pos[leg] <= hi - 1 and pos[other] > 0:
                fitness += 1.0
        pos = [min(top, p + 1) if f else max(0, p - 1) for p, f in zip(pos, fire, strict=False)]
    return fitness


def bench(size: int, candidates: int, py_candidates: int, repeats: int) -> dict:
    """Time the engine and the Python reference on one network size."""
    spec, pop = build(PLANS[size], candidates, seed=size)
    body = Biped(actuator=180)
    evaluate(spec, pop, body)  # warm-up
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fitness = evaluate(spec, pop, body)
        times.append(time.perf_counter() - t0)
    engine_s = statistics.median(times)
    t0 = time.perf_counter()
    ref = [python_fitness(spec, pop, i, body) for i in range(py_candidates)]
    py_s = (time.perf_counter() - t0) / py_candidates * candidates
    agree = sum(float(fitness[i]) == ref[i] for i in range(py_candidates))
    return {
        "neurons": size,
        "ms_per_generation": engine_s * 1e3,
        "python_ms_per_generation": py_s * 1e3,
        "ratio_vs_python": py_s / engine_s,
        "python_agrees": f"{agree}/{py_candidates}",
    }


def main() -> None:
    """Parse arguments, run every size, print the table or JSON."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="print a JSON object instead of a table")
    ap.add_argument("--candidates", type=int, default=700)
    ap.add_argument("--python-candidates", type=int, default=14, help="candidates the Python reference runs")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--sizes", type=int, nargs="+", default=sorted(PLANS), choices=sorted(PLANS))
    args = ap.parse_args()
    rows = [bench(s, args.candidates, args.python_candidates, args.repeats) for s in args.sizes]
    result = {
        "candidates": args.candidates,
        "steps": 500,
        "threads": torch.get_num_threads(),
        "torch": torch.__version__,
        "ms_per_generation": {str(r["neurons"]): round(r["ms_per_generation"], 2) for r in rows},
        "python_ms_per_generation": {str(r["neurons"]): round(r["python_ms_per_generation"], 1) for r in rows},
        "ratio_vs_python": {str(r["neurons"]): round(r["ratio_vs_python"], 1) for r in rows},
        "python_agrees": {str(r["neurons"]): r["python_agrees"] for r in rows},
    }
    if args.json:
        print(json.dumps(result, indent=1))
        return
    print(f"one generation: {args.candidates} candidates x 500 steps, biped 180, SADM, {result['threads']} threads")
    print(f"{'neurons':>8} {'engine ms':>10} {'python ms':>11} {'ratio':>7} {'agree':>7}")
    for r in rows:
        print(
            f"{r['neurons']:>8} {r['ms_per_generation']:>10.1f} {r['python_ms_per_generation']:>11.0f} "
            f"{r['ratio_vs_python']:>7.0f} {r['python_agrees']:>7}"
        )


if __name__ == "__main__":
    main()
