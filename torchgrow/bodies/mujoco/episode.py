"""One closed-loop episode of a physics body: P simulations stepped together (thesis 5.4, 7.3).

Each step the hip counters (and, with 2 DOF, the lift counters) move one
position as the commands say and become the servos' targets
(``PhysicsLegged``); the physics then advances ``substeps`` steps.  A torso
tilted past 60 degrees has flipped and keeps the displacement it had then.
The sensors the body names are read after every step.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
import torch

from torchgrow.bodies.base import Episode, Rollout
from torchgrow.bodies.mujoco.actuator import PulseActuators

if TYPE_CHECKING:
    from torchgrow.bodies.mujoco.body import PhysicsLegged

FLIP_COS = math.cos(math.radians(60.0))
"""A torso whose up axis has a vertical component below this (tilted past 60 degrees) has flipped."""


class PhysicsEpisode(Episode):
    """One closed-loop episode of a physics body: P simulations stepped together (5.4)."""

    def __init__(self, body: PhysicsLegged, batch: int, *, device: torch.device, dtype: torch.dtype) -> None:
        self.body, self.device, self.dtype = body, device, dtype
        m = body.model
        self.sim = body.batch(batch)
        self.qpos, self.ctrl = self.sim.bind("qpos"), self.sim.bind("ctrl")
        self.xmat = self.sim.bind("xmat")
        self.touch = self.sim.bind("sensordata") if "contact" in body.sensors else None
        self.up = body.up(batch)
        self.sim.forward()
        self.hip_adr = np.array([m.joint(f"{leg}_hip").qposadr[0] for leg in body.legs.names])
        self.touch_adr = np.array([m.sensor(f"{leg}_touch").adr[0] for leg in body.legs.names])
        self.torso = m.body("torso").id
        self.actuators = PulseActuators(body, batch)
        self.x0 = self.qpos[:, 0].copy()
        self.frozen = np.full(batch, np.nan)
        self.angles: list[np.ndarray] = []
        self.sensors = self._sensors()

    @property
    def counter(self) -> np.ndarray:
        """The hip counters (P, legs)."""
        return self.actuators.counter

    @property
    def lift_counter(self) -> np.ndarray:
        """The lift counters (P, legs), 2 DOF."""
        return self.actuators.lift_counter

    def _sensors(self) -> torch.Tensor | None:
        body = self.body
        if not body.sensors:
            return None
        parts = []
        for name in body.sensors:
            if name == "hip":
                parts.append(np.clip(self.qpos[:, self.hip_adr] / body.hip_range, -1.0, 1.0))
            elif name == "contact":  # the foot's touch sensor: any force on it, from any ground
                parts.append(np.where(self.touch[:, self.touch_adr] > 0, 1.0, -1.0))
            else:  # tilt: the torso's x axis' part along up, against gravity (pitch), and its y axis' (roll)
                mat = self.xmat[:, self.torso]
                pitch = -(mat[:, [0, 3, 6]] * self.up).sum(1)
                parts.append(np.stack([pitch, (mat[:, [1, 4, 7]] * self.up).sum(1)], axis=1))
        return torch.from_numpy(np.concatenate(parts, axis=1)).to(self.device, self.dtype)

    def step(self, fire: torch.Tensor) -> torch.Tensor | None:
        """Apply one step's commands (P, n_actuators) bool, advance the physics, return the sensors."""
        body = self.body
        self.actuators.step(fire.detach().to("cpu").numpy(), self.ctrl)
        self.sim.step(nstep=body.substeps)
        up = (self.xmat[:, self.torso][:, [2, 5, 8]] * self.up).sum(1)
        flipping = (up < FLIP_COS) & np.isnan(self.frozen)
        self.frozen[flipping] = self.qpos[flipping, 0] - self.x0[flipping]
        self.angles.append(self.qpos[:, self.hip_adr].copy())
        return self._sensors()

    def finish(self) -> Rollout:
        """Fitness (P,) in metres, hip traces (T, P, legs) on the counter's scale, extras."""
        body = self.body
        moved = self.qpos[:, 0] - self.x0
        flipped = ~np.isnan(self.frozen)
        fitness = np.where(flipped, self.frozen, moved)
        angles = np.stack(self.angles) if self.angles else np.zeros((0, len(self.x0), len(body.legs.names)))
        scale = (angles + body.hip_range) * (body.positions / (2.0 * body.hip_range))
        seconds = max(len(self.angles), 1) * body.seconds_per_step
        f = torch.from_numpy(fitness.astype(np.float32)).to(self.device)
        return Rollout(
            f,
            torch.from_numpy(scale.astype(np.float32)).to(self.device),
            extras={
                "flipped": torch.from_numpy(flipped).to(self.device),
                "distance": torch.from_numpy(moved.astype(np.float32)).to(self.device),
                "speed": f / seconds,
            },
        )
