"""The thesis' pulse actuator on a physics body's servos, for P copies at once (thesis 5.4, Fig. 5-9).

Each hip has a position counter of ``positions`` positions, 0 fully forward to
N fully back, moved ``slew`` positions back on a step its output fires and
``slew`` forward otherwise, clipped at both ends (``slew`` 1 is the thesis'
actuator).  The counter is the target of the hip's position servo, mapped
linearly onto ``[-hip_range, +hip_range]``.  With 2 DOF each lift has its own
counter of ``lift_positions`` positions, moved ``slew`` up on a step its output
says so (``lift_pulse``: 1 lifts on a fired output, 0 on a silent one) and down
otherwise; the lift servo's target is the counter's share of the full lift.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from torchgrow.bodies.mujoco.body import PhysicsLegged


class PulseActuators:
    """The hip (and lift) counters of ``batch`` copies of ``body``, and the servo targets they give (5.4)."""

    def __init__(self, body: PhysicsLegged, batch: int) -> None:
        self.body = body
        n = len(body.legs.names)
        self.counter = np.zeros((batch, n), dtype=np.int64)
        self.lift_counter = np.zeros((batch, n), dtype=np.int64)
        side = np.array([1.0 if leg.y >= 0 else -1.0 for leg in body.spec.legs])
        self.lift_target = side * body.spec.lift

    def step(self, cmd: np.ndarray, ctrl: np.ndarray) -> None:
        """Move the counters by one step's commands ``cmd`` (P, n_actuators) bool; write the targets into ``ctrl``."""
        body = self.body
        n, s = len(body.legs.names), body.slew
        self.counter += np.where(cmd[:, :n], s, -s)
        np.clip(self.counter, 0, body.positions, out=self.counter)
        ctrl[:, :n] = self.counter * (2.0 * body.hip_range / body.positions) - body.hip_range
        if body.dof == 2:
            lifted = cmd[:, n:] if body.legs.lift_pulse == 1 else ~cmd[:, n:]
            self.lift_counter += np.where(lifted, s, -s)
            np.clip(self.lift_counter, 0, body.lift_positions, out=self.lift_counter)
            ctrl[:, n:] = self.lift_counter * (self.lift_target / body.lift_positions)
