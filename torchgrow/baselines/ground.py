"""The ground a comparison trains and scores on: one fixed environment, or drawn rough terrains and held-out ones (5.5).

A body on rough ground (``body.terrain``, ``torchgrow/bodies/mujoco/terrain.py``)
scores a generation on ``terrain.episodes`` terrains drawn from the run's
generator (``Body.vary``), the same for every candidate; a candidate's fitness
is its mean distance over them.  The body itself, un-varied, stands on the
``terrain.holdout`` held-out terrains (seeds 2^31 + i), which no draw can give.
On such a body (``task=mujoco_trot_rough``) the comparison:

* scores every generation of every method on a fresh draw, as growth's rough
  stage does (``Draws``; growth and the ES peers draw from the ES' generator,
  CMA-ES, the CPG and NEAT from a torch generator of their own, seeded with the
  run's seed);
* counts the budget in **episodes**: a candidate scored on 4 terrains costs 4,
  one on flat ground 1 (``Ground.episodes``, ``Recorder``);
* scores every method's final controller on the held-out terrains: the
  un-varied body (``torchgrow.baselines.controller``).

Every other body draws nothing (``vary`` returns the body itself): one
episode a candidate, and the final score is the training one.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from torchgrow.bodies.base import Body


@dataclass(frozen=True)
class Ground:
    """How a body scores a candidate in training: ``episodes`` a candidate, ``drawn`` anew each generation (5.5)."""

    episodes: int
    drawn: bool


def ground_of(body: Body) -> Ground:
    """``body``'s training ground, read from one draw of ``vary`` on a generator of its own (the run's is untouched)."""
    scored = body.vary(torch.Generator())
    return Ground(scored.episodes, scored is not body)


class Draws:
    """Each generation's body: ``body.vary(generator)``, on rough ground new terrains from ``generator`` (5.5)."""

    def __init__(self, body: Body, seed: int) -> None:
        self.body = body
        self.generator = torch.Generator().manual_seed(seed)

    def __call__(self) -> Body:
        """The body the next generation is scored on (the body itself where it draws nothing)."""
        return self.body.vary(self.generator)
