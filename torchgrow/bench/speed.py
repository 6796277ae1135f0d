"""One generation of the batched engine, timed against its references (``scripts/bench.py``).

Three comparisons, each a ratio of times taken in the same run: **pure Python** (every
candidate simulated with nested loops, its fitness checked against the engine's),
**neat-python** (every candidate run as ``neat.nn.RecurrentNetwork``; only its time
counts) and **physics** (``mujoco_quadruped``: the engine's closed-loop generation beside
the raw ``mujoco.batch`` time of the same controls, as an overhead against
``TARGET_OVERHEAD``).  The Python references are timed on a subset of the candidates and
scaled linearly to the population.

What each reference runs and what is checked: README.md, Benchmark.
"""

from __future__ import annotations

import statistics
import time
from typing import Any

import numpy as np
import torch

from torchgrow.bodies import Biped, PhysicsLegged, make_body
from torchgrow.bodies.mujoco.actuator import PulseActuators
from torchgrow.engine import evaluate, simulate
from torchgrow.evolve.es import MuPlusLambda
from torchgrow.evolve.genome import Candidates, GenomeSpec, Population
from torchgrow.network.modular import ModularNetwork
from torchgrow.network.neurons import FIRING_LEVEL
from torchgrow.network.placement import Placement

PLANS = {7: [2, 2, 3], 23: [5, 3, 2, 4, 4, 5], 35: [5] * 7}
"""Module sizes of the biped networks (2 actuators)."""
PHYSICS_PLANS = {7: [4, 3], 23: [5, 3, 2, 4, 4, 5], 35: [5] * 7}
"""Module sizes of the quadruped networks (4 actuators: the first module needs >= 4 neurons)."""
PHYSICS_BODY = "mujoco_quadruped"
TARGET_OVERHEAD = 0.25
"""The physics generation may cost at most this much more than the raw physics."""


def build(plan: list[int], candidates: int, seed: int, n_actuators: int = 2) -> tuple[GenomeSpec, Population]:
    """A network of frozen random modules plus a population for its last module."""
    g = torch.Generator().manual_seed(seed)
    es = MuPlusLambda(mu=1, lam=candidates - 1, status_init_p=0.3)
    net = ModularNetwork(neuron="sadm")
    for size in plan[:-1]:
        spec = GenomeSpec(net, Placement("free"), size, n_actuators)
        net.add_module(
            spec.to_module(spec.sample(1, g, status_p=0.3, device=torch.device("cpu"))).freeze(), outputs=spec.outputs
        )
    spec = GenomeSpec(net, Placement("free"), plan[-1], n_actuators)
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
        gain, pos = walk_step([y[o] > 0.5 for o in outs], pos, lo, hi, top)
        fitness += gain
    return fitness


def walk_step(fire: list[bool], pos: list[int], lo: int, hi: int, top: int) -> tuple[float, list[int]]:
    """One step of the biped's walking rule (5.4) in plain Python: the distance gained and the new positions."""
    gain = 0.0
    for leg in (0, 1):
        other = 1 - leg
        if fire[leg] and not fire[other] and lo <= pos[leg] <= hi - 1 and pos[other] > 0:
            gain += 1.0
    return gain, [min(top, p + 1) if f else max(0, p - 1) for p, f in zip(pos, fire, strict=False)]


def neat_network(cand: Candidates, index: int = 0) -> Any:
    """Candidate ``index`` as a ``neat.nn.RecurrentNetwork``: a sigmoid node per neuron, a link per nonzero weight.

    Node ``i`` computes ``sigmoid(5 (-T_i + sum_j w_ij y_j))``: it is above one half
    where the SADM neuron's input exceeds its threshold (no leak, no feedback:
    neat-python's nodes have no state).  Every neuron is a node, linked or not.
    """
    from neat.activations import sigmoid_activation
    from neat.aggregations import sum_aggregation
    from neat.nn import RecurrentNetwork

    w = cand.w_n[index].tolist()
    thresholds = cand.params["T"][index].tolist()
    node_evals = [
        (i, sigmoid_activation, sum_aggregation, -t, 1.0, [(j, x) for j, x in enumerate(row) if x != 0.0])
        for i, (row, t) in enumerate(zip(w, thresholds, strict=True))
    ]
    return RecurrentNetwork([], list(cand.outputs), node_evals)


def neat_fitness(spec: GenomeSpec, pop: Population, index: int, body: Biped) -> float:
    """One candidate built and run as neat-python's RecurrentNetwork on the step-counting biped."""
    net = neat_network(spec.decode(pop.take(torch.tensor([index]))))
    lo, hi = body.actuator.contact
    top = body.actuator.positions
    pos = [0, 0]
    fitness = 0.0
    for _ in range(body.steps):
        gain, pos = walk_step([o > FIRING_LEVEL for o in net.activate([])], pos, lo, hi, top)
        fitness += gain
    return fitness


def bench(
    size: int, candidates: int, py_candidates: int, repeats: int, *, neat_candidates: int = 14, steps: int = 500
) -> dict:
    """Time the engine, the Python reference and neat-python on one biped network size."""
    spec, pop = build(PLANS[size], candidates, seed=size)
    body = Biped(actuator=180, steps=steps)
    evaluate(spec, pop, body)  # warm-up
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fitness = evaluate(spec, pop, body)
        times.append(time.perf_counter() - t0)
    engine_s = statistics.median(times)
    py_candidates, neat_candidates = min(py_candidates, candidates), min(neat_candidates, candidates)
    t0 = time.perf_counter()
    ref = [python_fitness(spec, pop, i, body) for i in range(py_candidates)]
    py_s = (time.perf_counter() - t0) / py_candidates * candidates
    agree = sum(float(fitness[i]) == ref[i] for i in range(py_candidates))
    neat_network(spec.decode(pop.take(torch.tensor([0]))))  # warm-up: imports neat-python
    t0 = time.perf_counter()
    for i in range(neat_candidates):
        neat_fitness(spec, pop, i, body)
    neat_s = (time.perf_counter() - t0) / neat_candidates * candidates
    links = spec.decode(pop.take(torch.arange(neat_candidates))).w_n.ne(0).sum((1, 2)).double().mean()
    return {
        "neurons": size,
        "ms_per_generation": engine_s * 1e3,
        "python_ms_per_generation": py_s * 1e3,
        "ratio_vs_python": py_s / engine_s,
        "python_agrees": f"{agree}/{py_candidates}",
        "neat_ms_per_generation": neat_s * 1e3,
        "ratio_vs_neat": neat_s / engine_s,
        "neat_connections": float(links),
    }


def physics_body(steps: int = 500, threads: int = 2) -> PhysicsLegged:
    """The benchmark's physics body: ``mujoco_quadruped``, dof 1, its default substeps."""
    return make_body(PHYSICS_BODY, dof=1, steps=steps, threads=threads)


def ctrl_sequence(body: PhysicsLegged, fire: torch.Tensor) -> np.ndarray:
    """The controls (T, P, n_actuators) that ``PhysicsEpisode.step`` writes for the commands ``fire``."""
    cmd = fire.detach().cpu().numpy()
    steps, p, _ = cmd.shape
    actuators = PulseActuators(body, p)
    ctrl = np.zeros((steps, p, body.model.nu))
    for k in range(steps):
        actuators.step(cmd[k], ctrl[k])
    return ctrl


def raw_physics(model: Any, ctrl: np.ndarray, substeps: int, threads: int) -> tuple[float, np.ndarray]:
    """Seconds to play ``ctrl`` (T, P, nu) through a fresh ``mujoco.batch.Batch``, and its torso displacements (P,)."""
    from mujoco import batch as mj_batch

    steps, p, _ = ctrl.shape
    b = mj_batch.Batch(model, p, nthread=min(threads, p))
    view, qpos = b.bind("ctrl"), b.bind("qpos")
    t0 = time.perf_counter()
    b.reset(keyframe=0)
    x0 = qpos[:, 0].copy()
    for k in range(steps):
        view[:] = ctrl[k]
        b.step(nstep=substeps)
    seconds = time.perf_counter() - t0
    return seconds, qpos[:, 0] - x0


def bench_physics(size: int, candidates: int, repeats: int, *, steps: int = 500, threads: int = 2) -> dict:
    """Time a closed-loop generation on the physics body and the raw physics of the same controls, alternately."""
    body = physics_body(steps, threads)
    spec, pop = build(PHYSICS_PLANS[size], candidates, seed=size, n_actuators=body.n_actuators)
    simulate(spec.decode(pop), spec.model, body, steps=min(steps, 5))  # warm-up: builds the model and the batch
    gen, raw = [], []
    ctrl = displacement = sim = None
    for _ in range(repeats):
        t0 = time.perf_counter()
        run = simulate(spec.decode(pop), spec.model, body)
        gen.append(time.perf_counter() - t0)
        if sim is None:
            sim = run
            ctrl = ctrl_sequence(body, sim.outputs[..., spec.outputs] > FIRING_LEVEL)
        elif not torch.equal(run.fitness, sim.fitness):
            raise RuntimeError("the physics generation gave different fitness on a repeat")
        seconds, displacement = raw_physics(body.model, ctrl, body.substeps, threads)
        raw.append(seconds)
    gen_s, raw_s = statistics.median(gen), statistics.median(raw)
    flipped = sim.extras["flipped"].numpy()
    same = torch.from_numpy(displacement.astype(np.float32)).eq(sim.fitness).numpy()
    return {
        "neurons": size,
        "physics_ms_per_generation": gen_s * 1e3,
        "raw_physics_ms": raw_s * 1e3,
        "physics_overhead": (gen_s - raw_s) / raw_s,
        "physics_overhead_best": (min(gen) - min(raw)) / min(raw),
        "physics_agrees": f"{int(same[~flipped].sum())}/{int((~flipped).sum())}",
        "flipped": int(flipped.sum()),
    }


def run(
    *,
    sizes: list[int],
    candidates: int = 700,
    python_candidates: int = 14,
    neat_candidates: int = 14,
    repeats: int = 5,
    steps: int = 500,
    physics: bool = True,
    threads: int = 2,
    physics_repeats: int = 3,
) -> dict:
    """Every benchmark on every size: the JSON object ``scripts/bench.py --json`` prints."""
    rows = [
        bench(s, candidates, python_candidates, repeats, neat_candidates=neat_candidates, steps=steps) for s in sizes
    ]

    def per_size(rs: list[dict], key: str, digits: int | None) -> dict:
        return {str(r["neurons"]): r[key] if digits is None else round(r[key], digits) for r in rs}

    result: dict[str, Any] = {
        "candidates": candidates,
        "steps": steps,
        "threads": torch.get_num_threads(),
        "torch": torch.__version__,
        "ms_per_generation": per_size(rows, "ms_per_generation", 2),
        "python_ms_per_generation": per_size(rows, "python_ms_per_generation", 1),
        "ratio_vs_python": per_size(rows, "ratio_vs_python", 1),
        "python_agrees": per_size(rows, "python_agrees", None),
        "neat_candidates": min(neat_candidates, candidates),
        "neat_ms_per_generation": per_size(rows, "neat_ms_per_generation", 1),
        "ratio_vs_neat": per_size(rows, "ratio_vs_neat", 1),
        "neat_connections": per_size(rows, "neat_connections", 1),
    }
    if physics:
        import mujoco

        prs = [bench_physics(s, candidates, physics_repeats, steps=steps, threads=threads) for s in sizes]
        result |= {
            "physics_body": PHYSICS_BODY,
            "physics_dof": 1,
            "physics_substeps": physics_body(steps=1, threads=1).substeps,
            "physics_threads": threads,
            "mujoco": mujoco.__version__,
            "physics_ms_per_generation": per_size(prs, "physics_ms_per_generation", 1),
            "raw_physics_ms": per_size(prs, "raw_physics_ms", 1),
            "physics_overhead_pct": per_size([{**r, "pct": 100 * r["physics_overhead"]} for r in prs], "pct", 2),
            "physics_overhead_best_pct": per_size(
                [{**r, "pct": 100 * r["physics_overhead_best"]} for r in prs], "pct", 2
            ),
            "physics_agrees": per_size(prs, "physics_agrees", None),
            "physics_flipped": per_size(prs, "flipped", None),
            "target_overhead_pct": 100 * TARGET_OVERHEAD,
            "target_holds": all(r["physics_overhead"] <= TARGET_OVERHEAD for r in prs),
        }
    return result


def table(result: dict) -> str:
    """The benchmark's result as a plain-text table."""
    sizes = list(result["ms_per_generation"])
    lines = [
        f"one generation: {result['candidates']} candidates x {result['steps']} steps, biped 180, SADM, "
        f"{result['threads']} threads",
        f"{'neurons':>8} {'engine ms':>10} {'python ms':>11} {'ratio':>7} {'agree':>7} {'neat ms':>10} {'vs neat':>8}",
    ]
    for s in sizes:
        lines.append(
            f"{s:>8} {result['ms_per_generation'][s]:>10.1f} {result['python_ms_per_generation'][s]:>11.0f} "
            f"{result['ratio_vs_python'][s]:>7.0f} {result['python_agrees'][s]:>7} "
            f"{result['neat_ms_per_generation'][s]:>10.0f} {result['ratio_vs_neat'][s]:>8.1f}"
        )
    if "physics_ms_per_generation" in result:
        lines += [
            "",
            f"physics: {result['physics_body']} dof {result['physics_dof']}, {result['physics_substeps']} substeps, "
            f"{result['physics_threads']} threads, mujoco {result['mujoco']}",
            f"{'neurons':>8} {'generation ms':>14} {'physics ms':>11} {'overhead':>9} {'best-of':>8} {'agree':>9}",
        ]
        for s in sizes:
            lines.append(
                f"{s:>8} {result['physics_ms_per_generation'][s]:>14.1f} {result['raw_physics_ms'][s]:>11.1f} "
                f"{result['physics_overhead_pct'][s]:>8.1f}% {result['physics_overhead_best_pct'][s]:>7.1f}% "
                f"{result['physics_agrees'][s]:>9}"
            )
        verdict = "holds" if result["target_holds"] else "does NOT hold"
        lines.append(f"target overhead (medians) <= {result['target_overhead_pct']:g}%: {verdict}")
    return "\n".join(lines)
