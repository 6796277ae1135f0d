"""The biped with one active and one passive degree of freedom per leg (thesis 5.4, 6.2).

Actuator models (5.4):

* ``50``  (Fig. 5-8): 50 positions from fully forward (0) to fully back (50);
  the foot is on the ground with the knee locked between positions 10 and 40.
* ``180`` (Figs. 5-10, 5-11, range 1): 180 positions; ground contact between
  positions 45 and 135 (0.25 and 0.75 of the stroke).

Each step every leg moves one position: back when its output neuron fires
(output 1, 5.4 Fig. 5-9), forward otherwise, stopping at the ends (0 and N).
Both legs start fully forward, at position 0.

Fitness (5.4: "the robot was only allowed to move when the legs were moving in
opposite directions"; the distance "clocks up the steps taken as the leg moves
backwards" on the ground): a step scores 1 when exactly one leg fires and that
leg's stroke p -> p + 1 lies inside the ground-contact band, lo <= p and
p + 1 <= hi, while the other leg really moves forward (it is not resting at the
fully forward stop, position 0: a leg held there is not moving).  At most one
point a step, so the fitness is the distance in positions over 500 steps.
Without that last condition one leg parked at the stop lets the other score
alone, a degenerate one-legged optimum (about 250-270) in which growth stalls.

Theoretical maximum: no point can be scored before a leg has walked from 0 to
the band edge ``lo`` (lo steps) and the two legs have been split into
anti-phase (one more step); from then on every step can score.  Hence
max = steps - lo - 1: 454 for the 180-position actuator and 489 for the
50-position one (the thesis quotes 480 for the latter, 6.4).  ``max_fitness`` is
reached, for instance, by walking both legs to lo + 1 and then alternating
them every step: the rule, like the thesis', scores a short shuffle inside the
band exactly as it scores full strides.  ``max_fitness`` is
computed by exact dynamic programming over the joint leg positions, which a test
checks against brute-force enumeration and against this closed form.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import torch

from torchgrow.bodies.base import Body, Rollout


@dataclass(frozen=True)
class Actuator:
    """One leg's active joint: positions 0..``positions`` and the ground-contact band (5.4)."""

    positions: int
    contact: tuple[int, int]

    def __post_init__(self) -> None:
        lo, hi = self.contact
        if not 0 <= lo < hi <= self.positions:
            raise ValueError(f"ground contact {self.contact} must satisfy 0 <= lo < hi <= {self.positions}")


ACTUATORS: dict[int, Actuator] = {
    50: Actuator(positions=50, contact=(10, 40)),
    180: Actuator(positions=180, contact=(45, 135)),
}


@lru_cache(maxsize=32)
def walk_max_fitness(positions: int, lo: int, hi: int, steps: int) -> int:
    """Exact maximum of the biped walking fitness by dynamic programming (5.4).

    The state is the pair of leg positions; each step one of four commands
    (each leg back or forward) moves it and scores as ``Biped.step`` does.
    """
    pos = np.arange(positions + 1)
    left, right = np.meshgrid(pos, pos, indexing="ij")
    neg = np.iinfo(np.int64).min // 2
    best = np.full((positions + 1, positions + 1), neg, dtype=np.int64)
    best[0, 0] = 0
    moves = []
    for fl in (True, False):
        for fr in (True, False):
            nl = np.clip(left + (1 if fl else -1), 0, positions)
            nr = np.clip(right + (1 if fr else -1), 0, positions)
            score = np.zeros_like(left)
            if fl != fr:
                back, ahead = (left, right) if fl else (right, left)
                score = ((back >= lo) & (back + 1 <= hi) & (ahead > 0)).astype(np.int64)
            moves.append((nl.ravel(), nr.ravel(), score.ravel()))
    for _ in range(steps):
        new = np.full_like(best, neg)
        flat = best.ravel()
        for nl, nr, score in moves:
            np.maximum.at(new, (nl, nr), flat + score)
        best = new
    return int(best.max())


class Biped(Body):
    """Two legs, one active + one passive DOF each, walking gait (thesis 5.4, 6.2)."""

    name = "biped"
    n_actuators = 2
    n_sensors = 0

    def __init__(self, *, actuator: int = 180, steps: int = 500) -> None:
        if actuator not in ACTUATORS:
            raise ValueError(f"unknown actuator {actuator!r}; expected one of: {', '.join(map(str, ACTUATORS))}")
        if steps < 1:
            raise ValueError(f"steps must be >= 1, got {steps}")
        self.actuator = ACTUATORS[actuator]
        self.actuator_name = actuator
        self.steps = steps

    def rollout(self, fire: torch.Tensor) -> Rollout:
        """Walk the legs through the commands and score ground strokes in anti-phase (5.4).

        The positions need one clamped add per step (a short loop of two in-place
        ops over the (P, 2) legs); the scoring is one vectorized pass over time.
        """
        steps, batch, _ = fire.shape
        lo, hi = self.actuator.contact
        dtype = torch.float32
        move = fire.to(dtype).mul_(2).sub_(1)
        pos = torch.zeros(steps + 1, batch, 2, dtype=dtype, device=fire.device)
        top = self.actuator.positions
        ps, ms = pos.unbind(0), move.unbind(0)
        for k in range(steps):
            torch.add(ps[k], ms[k], out=ps[k + 1]).clamp_(0, top)
        before = pos[:-1]
        stroke = fire & (before >= lo) & (before <= hi - 1)
        forward = ~fire & (before > 0)
        reward = (stroke & forward.flip(2)).any(dim=2)
        return Rollout(reward.sum(0).to(dtype), pos[1:])

    @property
    def max_fitness(self) -> float:
        """Theoretical maximum (steps - lo - 1), computed exactly by dynamic programming."""
        lo, hi = self.actuator.contact
        return float(walk_max_fitness(self.actuator.positions, lo, hi, self.steps))

    def describe(self) -> dict:
        """Body description including the actuator model."""
        lo, hi = self.actuator.contact
        return {
            **super().describe(),
            "actuator": self.actuator_name,
            "positions": self.actuator.positions,
            "contact": [lo, hi],
        }
