"""The ground a comparison trains and scores on: one fixed environment, or drawn rough terrains and held-out ones (5.5).

On a body whose terrains are drawn (``Body.vary``; ``task=mujoco_trot_rough``) every
generation of every method is scored on a fresh draw (``Draws``), the budget counts
episodes (``Ground.episodes``, ``Recorder``), and every final controller is scored on the
un-varied body, its held-out terrains (``torchgrow.baselines.controller``).  Every other
body draws nothing: one episode a candidate, and the final score is the training one.

Draws, episodes and the held-out score: docs/baselines.md, Rough ground.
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
