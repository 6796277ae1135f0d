"""Memory a run's plan needs, checked before any file is written (a plan that cannot fit is refused).

The estimate is the dense tensors of one evaluation of the largest network the
plan can reach: every candidate of the first population (``mu + lambda``)
holds its neuron-to-neuron weights twice (``w_n`` and its transpose), its
sensor weights, and every neuron's output at every step (for every input
pattern), all in float32 (``torchgrow.evolve.genome.Candidates``, ``torchgrow.engine``).
It leaves out what is smaller (parameters, the ES state, the body's own
buffers), so a plan it refuses cannot run.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import torch

from torchgrow.bodies.base import Curriculum
from torchgrow.config.settings import Settings, Stage

FLOAT_BYTES = 4


@dataclass(frozen=True)
class Estimate:
    """The largest evaluation of a plan: its stage, candidates, neurons and bytes."""

    stage: str
    candidates: int
    neurons: int
    bytes: int


def stage_bytes(stage: Stage, neurons: int) -> int:
    """Bytes of one evaluation of ``stage``'s population on a network of ``neurons`` neurons.

    A body scoring each candidate on several environments (rough ground, 5.5) simulates that many
    copies of every candidate at once (``engine.repeat_candidates``): the ``episodes`` of a generation's
    drawn body (``Body.vary``; the draw here uses a generator of its own, not the run's).
    """
    body = stage.body
    copies = body.vary(torch.Generator().manual_seed(0)).episodes
    per_candidate = 2 * neurons * neurons + neurons * body.n_sensors
    patterns = body.n_patterns if isinstance(body, Curriculum) else 0
    per_candidate += (body.steps + 1) * max(patterns, 1) * neurons
    return FLOAT_BYTES * (stage.es.mu + stage.es.lam) * copies * per_candidate


def largest_evaluation(settings: Settings) -> Estimate:
    """The stage whose planned network, at its last module, needs the most memory to evaluate."""
    best, neurons = None, 0
    for stage in settings.stages:
        plan = stage.growth
        grown = sum(plan.size_of(i) for i in range(plan.n_modules))
        fresh = stage.isolated or stage.source is not None or best is None
        neurons = grown + (0 if fresh else stage.copies * neurons)
        guess = Estimate(stage.name, stage.es.mu + stage.es.lam, neurons, stage_bytes(stage, neurons))
        if best is None or guess.bytes > best.bytes:
            best = guess
    assert best is not None
    return best


def available_bytes(device: str) -> int | None:
    """Memory free for the run's tensors on ``device`` (CUDA: the card's free memory), or None if unknown."""
    if device.startswith("cuda"):
        import torch

        return int(torch.cuda.mem_get_info(torch.device(device))[0])
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError):
        return None


def human(n: float) -> str:
    """A byte count in the largest unit that keeps it >= 1 (B, KB, MB, GB, TB, PB, EB; powers of 1000)."""
    for unit in ("B", "KB", "MB", "GB", "TB", "PB"):
        if n < 1000:
            return f"{n:.3g} {unit}"
        n /= 1000
    return f"{n:.3g} EB"


def memory_problem(settings: Settings) -> str | None:
    """Why the plan cannot fit in memory (the estimate and the memory available), or None if it can."""
    est = largest_evaluation(settings)
    free = available_bytes(settings.device)
    if free is None or est.bytes <= free:
        return None
    return (
        f"growth.module_sizes: the plan's largest network ({est.neurons} neurons, stage {est.stage}) needs about "
        f"{human(est.bytes)} to evaluate its {est.candidates} candidates, more than the {human(free)} of memory "
        f"available on {settings.device}; plan smaller modules (or a smaller es.lam)"
    )
