"""``cpg``: an open-loop sinusoidal CPG per leg, searched by CMA-ES, driving the same pulse actuator (thesis 6.5).

The thesis measures growth against fixed networks evolved whole (6.5: McMinn's
fully recurrent CPGs).  Every peer in ``METHODS`` so far is a neural network;
this one is the peer from outside the thesis, the standard baseline of legged
robotics: one sinusoidal oscillator per leg, open loop, with its frequency,
amplitude and phase searched by CMA-ES.  It asks what growth buys over simply
tuning a clock.

**Parameterisation.**  Per leg i, with t = step x ``body.seconds_per_step``
(seconds; a step-counting body has no clock, so a step there counts as
``STEP_SECONDS`` = 0.01 s, the physics bodies' default):

* hip target ``target_i(t) = N/2 + A_i N/2 sin(2 pi f_i t + phi_i)`` on the
  actuator's positions 0..N, with amplitude ``A_i`` in [0, 1], frequency
  ``f_i`` in ``FREQUENCY`` = [0.2, 4] Hz and phase ``phi_i`` in [0, 2 pi);
* with 2 DOF (``n_actuators`` = 2 x legs) one more gene per leg, the lift
  offset ``psi_i`` in [0, 2 pi): the leg is lifted while
  ``cos(2 pi f_i t + phi_i + psi_i) < 0``, a square wave of half duty at the
  leg's frequency.  ``psi_i = 0`` lifts it exactly while its target swings
  forward (the sinusoid's derivative < 0); the offset lets the search allow
  for the counter lagging a target faster than one position a step.  The lift
  output fires on a lifted step with ``lift_pulse`` 1, on a lowered one with 0.

Vector layout (``genes``): ``[A_0..A_{L-1}, f_0.., phi_0.., psi_0..]``, 3 L
genes (4 L with lifts).

**The actuator.**  The CPG drives the thesis' pulse actuator (5.4), not the
servo directly: each step a hip's output fires (the counter moves back one
position) when the counter is below the target, else it stays silent (the
counter moves forward one); the counter starts at 0 and is clipped to 0..N,
exactly as the body moves it.  ``follow`` simulates the counter for the whole
population at once (a loop over the steps only), and ``body.rollout(fire)``
scores the commands, open loop.  A body's sensors are not heard (the CPG is
open loop by definition; a stepwise body still plays the commands through its
episode).

**Search.**  CMA-ES (the ``cma`` package) in normalised coordinates ``z``:
amplitude and frequency map linearly from [0, 1] (cma's ``bounds``, handled
by its ``BoundTransform``); the phases are unbounded, z mod 1 of a turn.  The
start point is uniform in [0, 1] per gene, the step size ``SIGMA0`` = 0.3.
Each CMA generation is one batch of the ``Recorder``.  When cma's own criteria
stop a run (it converged or stalled) before the budget is spent it restarts
from a new random point with twice the population (IPOP-CMA-ES, Auger and
Hansen 2005), starting from cma's default population 4 + 3 ln(genes) (11 for
a 1-DOF quadruped); the last restart takes what is left of the budget if the
doubled population no longer fits.  **Seeding**: every start point and cma
``seed`` option is drawn from a ``numpy`` Generator seeded with the run's
seed (cma seeds are >= 1: it reads 0 as "seed from the clock"); cma's use of
numpy's global generator is saved and restored around the run.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch

from torchgrow.baselines.cmaes import cma_options, cma_run
from torchgrow.baselines.result import BaselineResult, Recorder
from torchgrow.baselines.task import Task
from torchgrow.bodies.base import Body
from torchgrow.engine import FitnessError

FREQUENCY = (0.2, 4.0)
"""The oscillators' frequency range in Hz."""
STEP_SECONDS = 0.01
"""Seconds per step of a body without a clock (the step-counting legs): the physics bodies' default."""
SIGMA0 = 0.3
"""Initial step size in z units (the amplitude and frequency ranges are [0, 1] in z)."""


@dataclass(frozen=True)
class Layout:
    """What the CPG needs of a body: legs, actuator positions, lifts, clock and steps."""

    legs: int
    positions: int
    lifts: bool
    lift_pulse: int
    seconds_per_step: float
    steps: int

    @property
    def genes(self) -> int:
        """Genes per candidate: amplitude, frequency, phase per leg, plus a lift offset per leg with lifts."""
        return self.legs * (4 if self.lifts else 3)

    @property
    def popsize(self) -> int:
        """cma's default population for the genes: 4 + 3 ln(genes)."""
        return 4 + int(3 * math.log(self.genes))


def unsupported(body: Body) -> str | None:
    """Why the CPG cannot drive ``body``, or None when it can."""
    legs = len(body.legs)
    if not legs:
        return f"body {body.name!r} has no legs: the CPG drives one oscillator per leg"
    if body.n_patterns or body.parts:
        return f"body {body.name!r} has input patterns or parts: the CPG is one open-loop gait"
    if body.n_actuators not in (legs, 2 * legs):
        return f"body {body.name!r} has {body.n_actuators} actuators for {legs} legs: expected hips (and lifts)"
    if not body.full_range():
        return f"body {body.name!r} names no actuator positions (full_range)"
    return None


def layout(body: Body) -> Layout:
    """The CPG's layout for ``body``; ValueError naming the ``cpg`` method if it cannot drive it."""
    why = unsupported(body)
    if why:
        raise ValueError(f"method 'cpg': {why}")
    legs = len(body.legs)
    return Layout(
        legs=legs,
        positions=int(body.full_range() or 0),
        lifts=body.n_actuators == 2 * legs,
        lift_pulse=int(body.lift_pulse),
        seconds_per_step=float(body.seconds_per_step or STEP_SECONDS),
        steps=body.steps,
    )


def follow(target: torch.Tensor, positions: int) -> tuple[torch.Tensor, torch.Tensor]:
    """The pulse actuator chasing ``target`` (T, P, L): ``(fire, counter)``, both (T, P, L).

    Each step the output fires (counter + 1, back) when the counter is below the target, else not
    (counter - 1, forward); the counter starts at 0 and is clipped to 0..``positions`` (5.4).
    ``counter[k]`` is its position after step k.  A loop over the steps; whole-population tensors in it.
    """
    steps = target.shape[0]
    fire = torch.empty(target.shape, dtype=torch.bool, device=target.device)
    counter = torch.empty(target.shape, dtype=target.dtype, device=target.device)
    c = torch.zeros(target.shape[1:], dtype=target.dtype, device=target.device)
    for k in range(steps):
        torch.lt(c, target[k], out=fire[k])
        c = (c + (fire[k].to(c.dtype) * 2 - 1)).clamp_(0, positions)
        counter[k] = c
    return fire, counter


def cpg_fire(params: torch.Tensor, lay: Layout) -> torch.Tensor:
    """The commands (T, P, n_actuators) bool of P CPGs with ``params`` (P, genes) in their own units."""
    n = lay.legs
    p = params.to(torch.float64)
    amplitude, frequency, phase = p[:, :n], p[:, n : 2 * n], p[:, 2 * n : 3 * n]
    t = torch.arange(lay.steps, dtype=torch.float64, device=p.device).view(-1, 1, 1) * lay.seconds_per_step
    angle = 2 * math.pi * frequency * t + phase  # (T, P, L)
    half = lay.positions / 2
    fire, _ = follow(half + amplitude * half * torch.sin(angle), lay.positions)
    if not lay.lifts:
        return fire
    lifted = torch.cos(angle + p[:, 3 * n : 4 * n]) < 0
    return torch.cat([fire, lifted if lay.lift_pulse == 1 else ~lifted], dim=2)


def decode(z: np.ndarray, lay: Layout) -> torch.Tensor:
    """CMA-ES coordinates (P, genes) -> parameters (P, genes): amplitude, Hz, radians (float64)."""
    n = lay.legs
    z = np.asarray(z, dtype=np.float64)
    lo, hi = FREQUENCY
    params = np.empty_like(z)
    params[:, :n] = np.clip(z[:, :n], 0.0, 1.0)
    params[:, n : 2 * n] = lo + (hi - lo) * np.clip(z[:, n : 2 * n], 0.0, 1.0)
    params[:, 2 * n :] = 2 * math.pi * np.mod(z[:, 2 * n :], 1.0)
    return torch.from_numpy(params)


def bounds(lay: Layout) -> list[list[float | None]]:
    """cma's ``bounds`` in z units: [0, 1] for amplitude and frequency, none for the phases."""
    free = [None] * (lay.genes - 2 * lay.legs)
    return [[0.0] * (2 * lay.legs) + free, [1.0] * (2 * lay.legs) + free]


def evaluate_cpg(params: torch.Tensor, lay: Layout, body: Body, *, device: torch.device | str = "cpu") -> torch.Tensor:
    """Fitness (P,) of P CPGs on ``body``: their commands played open loop by ``body.rollout``."""
    fitness = body.rollout(cpg_fire(params.to(device), lay)).fitness
    finite = torch.isfinite(fitness)
    if not bool(finite.all()):
        bad = int((~finite).nonzero()[0])
        raise FitnessError(f"body {body.name!r} gave non-finite fitness {float(fitness[bad])} to CPG {bad}")
    return fitness


def _named(params: torch.Tensor, lay: Layout) -> dict[str, list[float]]:
    n, v = lay.legs, [round(float(x), 4) for x in params]
    named = {"amplitude": v[:n], "frequency_hz": v[n : 2 * n], "phase": v[2 * n : 3 * n]}
    if lay.lifts:
        named["lift_offset"] = v[3 * n :]
    return named


class _Scorer:
    """CMA-ES's fitness function: CMA coordinates scored as CPGs on the body, the best parameters kept (6.5)."""

    def __init__(self, lay: Layout, body: Body, device: torch.device) -> None:
        self.lay, self.body, self.device = lay, body, device
        self.best: tuple[float, torch.Tensor | None] = (-float("inf"), None)

    def __call__(self, z: np.ndarray) -> torch.Tensor:
        """Fitness (P,) of the candidates ``z`` (P, genes) in CMA-ES coordinates."""
        params = decode(z, self.lay)
        fitness = evaluate_cpg(params, self.lay, self.body, device=self.device)
        top = int(fitness.argmax())
        if float(fitness[top]) > self.best[0]:
            self.best = (float(fitness[top]), params[top])
        return fitness


def _ipop(
    cma: Any, score: _Scorer, rng: np.random.Generator, rec: Recorder, base: int, sigma0: float
) -> tuple[list[int], dict[str, int]]:
    """IPOP-CMA-ES within the budget: restarts with twice the population, the last what fits (Auger, Hansen 2005).

    Each run draws its cma ``seed`` and then its start point from ``rng``.
    Returns every run's population and the count of each stop reason.
    """
    lay = score.lay
    pops: list[int] = []
    stops: dict[str, int] = {}
    while True:
        pop = min(base * 2 ** len(pops), rec.remaining)
        if pop < base or not rec.room_for(pop):
            break
        pops.append(pop)
        opts = cma_options(rng, pop, bounds(lay))
        x0 = rng.uniform(0.0, 1.0, lay.genes)
        cma_run(cma, x0, sigma0, opts, rec=rec, popsize=pop, score=score, stops=stops)
    return pops, stops


def run_cpg(
    task: Task,
    *,
    seed: int,
    budget: int,
    popsize: int | None = None,
    sigma0: float = SIGMA0,
    method: str = "cpg",
) -> BaselineResult:
    """Search an open-loop sinusoidal CPG per leg for ``task`` by IPOP-CMA-ES within ``budget`` evaluations."""
    import cma

    t0 = time.perf_counter()
    body = task.body
    lay = layout(body)
    base = lay.popsize if popsize is None else popsize
    if base < 2:
        raise ValueError(f"popsize={base}: CMA-ES needs at least 2 candidates a generation")
    rec = Recorder(budget=budget, max_fitness=task.max_fitness)
    if not rec.room_for(base):
        raise ValueError(f"budget={budget}: one CMA-ES generation of the CPG needs {base} evaluations")
    score = _Scorer(lay, body, torch.device(task.settings.device))
    rng = np.random.default_rng(seed)
    saved = np.random.get_state()
    try:
        pops, stops = _ipop(cma, score, rng, rec, base, sigma0)
    finally:
        np.random.set_state(saved)
    best = score.best[1]
    return rec.result(
        method=method,
        task=task.name,
        seed=seed,
        neurons=0,
        connections=None,
        wall_s=time.perf_counter() - t0,
        extra={
            "oscillators": lay.legs,
            "genes": lay.genes,
            "popsizes": pops,
            "restarts": len(pops) - 1,
            "stops": stops,
            "best": None if best is None else _named(best, lay),
        },
    )
