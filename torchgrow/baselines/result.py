"""What every method of the comparison returns, and the evaluation budget it runs under (thesis 6.5).

Generations of different algorithms hold different numbers of candidates, so the
comparison counts evaluations (simulated candidates): every method gets the same budget,
evaluates whole batches, never exceeds it, and stops early at the body's maximum.  On
rough ground the budget counts episodes (``Recorder(episodes=...)``) and the final
controller is scored on the held-out terrains (``held_out``).  ``Recorder`` keeps the
curve of (evaluations so far, best fitness so far) after every batch; ``BaselineResult``
is the finished run.

The budget rule: docs/baselines.md, The budget rule.
"""

from __future__ import annotations

import statistics
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from torchgrow.baselines.controller import Controller

REACHED_SHARE = 0.95
"""A run has mastered the task once its best fitness reaches this share of the maximum."""


class BudgetSpent(Exception):
    """Raised inside a method's callback to stop it: its evaluation budget is spent."""


@dataclass(frozen=True)
class BaselineResult:
    """One run of one method on one task with one seed.

    ``curve`` holds ``(evaluations, best fitness so far)`` after every batch;
    ``evaluations`` is the total used (<= ``budget``); ``generations`` the
    batches evaluated; ``neurons`` and ``connections`` describe the best
    network (``connections`` None where a method cannot say); ``extra`` holds
    method-specific counts (restarts, species, ...).  On rough ground
    ``best_fitness`` and ``curve`` are means over the drawn training terrains,
    ``evaluations`` and ``budget`` count episodes, and ``held_out`` is the final
    controller's mean fitness on the held-out terrains (each in
    ``extra["held_out"]``); None where the training score is the final one.
    ``controller``: that final controller, to be scored again (not written to
    the CSV; None where there is no held-out score).
    """

    method: str
    task: str
    seed: int
    budget: int
    max_fitness: float | None
    curve: list[tuple[int, float]]
    evaluations: int
    generations: int
    best_fitness: float
    neurons: int
    connections: int | None
    wall_s: float
    extra: dict[str, Any] = field(default_factory=dict)
    held_out: float | None = None
    controller: Controller | None = field(default=None, compare=False, repr=False)

    @property
    def final_fitness(self) -> float:
        """The final controller's score: on the held-out terrains where there are some, else the best fitness."""
        return self.best_fitness if self.held_out is None else self.held_out

    @property
    def has_max(self) -> bool:
        """Whether the body has a known maximum fitness (the 95% criterion applies)."""
        return self.max_fitness is not None

    @property
    def share_of_max(self) -> float | None:
        """Best fitness as a share of the maximum, None without a known maximum."""
        if self.max_fitness is None:
            return None
        return self.best_fitness / self.max_fitness if self.max_fitness else 1.0

    @property
    def evals_to_reached(self) -> int | None:
        """Evaluations after which the best first reached 95% of the maximum.

        None if it never did, or if there is no known maximum (see ``has_max``).
        """
        if self.max_fitness is None:
            return None
        target = REACHED_SHARE * self.max_fitness
        return next((e for e, f in self.curve if f >= target), None)


class Recorder:
    """Counts evaluations against the budget and keeps the best-so-far curve.

    ``max_fitness`` None (no known maximum): the run is never ``solved`` early, only the budget stops it.
    ``episodes``: what one candidate costs, in episodes (a candidate on 4 drawn terrains costs 4; settable
    between batches, as growth moves from flat to rough ground); None: the budget counts candidates.
    """

    def __init__(self, *, budget: int, max_fitness: float | None, episodes: int | None = None) -> None:
        if isinstance(budget, bool) or not isinstance(budget, int) or budget < 1:
            raise ValueError(f"budget={budget!r}: expected a whole number of evaluations >= 1")
        self.budget = budget
        self.max_fitness = None if max_fitness is None else float(max_fitness)
        self.counts_episodes = episodes is not None
        self.episodes = episodes or 1
        self.evaluations = 0
        self.candidates = 0
        self.generations = 0
        self.best = -float("inf")
        self.curve: list[tuple[int, float]] = []

    @property
    def unit(self) -> str:
        """What the budget counts: "episodes" or "evaluations"."""
        return "episodes" if self.counts_episodes else "evaluations"

    @property
    def remaining(self) -> int:
        """Budget still allowed (evaluations, or episodes)."""
        return self.budget - self.evaluations

    @property
    def candidates_left(self) -> int:
        """Candidates that still fit in the budget at the present cost a candidate."""
        return self.remaining // self.episodes

    def cost(self, batch: int) -> int:
        """A batch of ``batch`` candidates in the budget's unit."""
        return batch * self.episodes

    @property
    def solved(self) -> bool:
        """Whether the best reached the body's maximum fitness (never, without a known maximum)."""
        return self.max_fitness is not None and self.best >= self.max_fitness

    def room_for(self, batch: int) -> bool:
        """Whether a batch of ``batch`` candidates may still be evaluated (budget left, maximum not reached)."""
        return not self.solved and self.cost(batch) <= self.remaining

    def spend(self, batch: int) -> None:
        """Count a batch of ``batch`` candidates scored where the task's fitness is not measured (growth's earlier
        curriculum stages, on other ground): it costs budget and a generation, and puts no point on the curve."""
        cost = self.cost(batch)
        if cost > self.remaining:
            raise BudgetSpent(f"a batch of {cost} {self.unit} exceeds the {self.remaining} left of {self.budget}")
        self.evaluations += cost
        self.candidates += batch
        self.generations += 1

    def record(self, batch: int, batch_best: float) -> None:
        """Count a batch of ``batch`` candidates whose best fitness was ``batch_best``."""
        self.spend(batch)
        self.best = max(self.best, float(batch_best))
        self.curve.append((self.evaluations, self.best))

    def result(
        self,
        *,
        method: str,
        task: str,
        seed: int,
        neurons: int,
        connections: int | None,
        wall_s: float,
        extra: dict[str, Any] | None = None,
        held_out: Sequence[float] | None = None,
        controller: Controller | None = None,
    ) -> BaselineResult:
        """The finished run; ``held_out``: the final ``controller``'s fitness on each held-out terrain."""
        more = dict(extra or {})
        if self.counts_episodes:
            more["candidates"] = self.candidates
        if held_out is not None:
            more["held_out"] = [round(float(d), 4) for d in held_out]
        return BaselineResult(
            method=method,
            task=task,
            seed=seed,
            budget=self.budget,
            max_fitness=self.max_fitness,
            curve=list(self.curve),
            evaluations=self.evaluations,
            generations=self.generations,
            best_fitness=self.best,
            neurons=neurons,
            connections=connections,
            wall_s=wall_s,
            extra=more,
            held_out=None if held_out is None else statistics.fmean(held_out),
            controller=controller,
        )
