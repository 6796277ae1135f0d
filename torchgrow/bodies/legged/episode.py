"""The step-counting legs closed loop: the network hears its own hip positions (beyond the thesis, 5.4).

The thesis' gait networks are open loop (6.5: "generating an output without an
input signal").  With ``sensors: [hip]`` a legged body is stepped instead, as
the physics bodies are: each step the network hears every hip's position,
scaled from 0 (fully forward) .. N (fully back) onto -1 .. +1, the leg's
proprioception.  The hips move exactly as ``LeggedBody.rollout`` moves them, and
the finished episode is scored by ``rollout`` on the commands it was given, so a
closed-loop run and an open-loop replay of its commands agree bit for bit.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import torch

from torchgrow.bodies.base import Episode, Rollout

if TYPE_CHECKING:
    from torchgrow.bodies.legged.body import LeggedBody

SENSORS = ("hip",)
"""What a legged body can sense: ``hip``, each leg's hip position (one value per leg)."""


class LeggedEpisode(Episode):
    """P copies of a legged body stepped one network step at a time (``LeggedBody.start``)."""

    def __init__(self, body: LeggedBody, batch: int, *, device: torch.device, dtype: torch.dtype) -> None:
        self.body = body
        self.top = body.actuator.positions
        self.hips = torch.zeros(batch, len(body.legs.names), device=device, dtype=dtype)
        self.rule = body.rule
        self.armed = torch.ones(batch, len(body.legs.names), dtype=torch.bool, device=device)
        self.commands: list[torch.Tensor] = []
        self.sensors = self._sense()

    def _sense(self) -> torch.Tensor:
        return self.hips * (2.0 / self.top) - 1.0

    def step(self, fire: torch.Tensor) -> torch.Tensor:
        """Move each hip one position back (fired) or forward, clipped (5.4); return the hip positions."""
        self.commands.append(fire)
        back = fire[:, : self.hips.shape[1]]
        if self.rule is not None and self.rule.drive_from is not None:  # the modified actuator of Fig. 6-1
            _, self.hips, self.armed = self.rule.drive(self.hips, self.armed, back, self.top)
        else:
            self.hips = (self.hips + torch.where(back, 1.0, -1.0).to(self.hips.dtype)).clamp_(0, self.top)
        return self._sense()

    def finish(self) -> Rollout:
        """The episode scored by the body's rule on the commands it was given (5.4, 6.2)."""
        return self.body.rollout(torch.stack(self.commands))
