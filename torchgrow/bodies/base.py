"""The batched body protocol every robot and environment follows (thesis 5.4, 5.5).

The thesis' controllers are open loop: the gait networks are self-oscillating
(6.5: "generating an output without an input signal") and the vision and switch
inputs are fixed patterns, not read back from the body.  A body therefore gives
its sensor inputs for a whole evaluation up front and scores the whole sequence
of actuator commands at once:

* ``sensor_inputs(batch)`` -> (T, P, n_sensors) tensor, or None without sensors;
* ``rollout(fire)`` with ``fire`` a bool (T, P, n_actuators) tensor (True = the
  output fired, 5.4) -> ``Rollout(fitness (P,), positions (T, P, n_joints))``;
* ``max_fitness``: the largest fitness the body allows over ``steps`` steps.

Every tensor is batch first after the time dimension; P copies are independent.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass

import torch


@dataclass(frozen=True)
class Rollout:
    """What a body made of a command sequence: fitness (P,) and joint positions (T, P, J)."""

    fitness: torch.Tensor
    positions: torch.Tensor


class Body(ABC):
    """A batched robot body and its environment (thesis 5.4, 5.5)."""

    name: str = "body"
    n_actuators: int = 0
    n_sensors: int = 0
    steps: int = 500

    def sensor_inputs(self, batch: int, *, device: torch.device, dtype: torch.dtype) -> torch.Tensor | None:
        """Sensor values (T, P, n_sensors) over the evaluation, or None without sensors."""
        return None

    @abstractmethod
    def rollout(self, fire: torch.Tensor) -> Rollout:
        """Score the commands ``fire`` (T, P, n_actuators) bool of P independent copies."""

    @property
    @abstractmethod
    def max_fitness(self) -> float:
        """The theoretical maximum fitness over ``steps`` steps."""

    def describe(self) -> dict:
        """A JSON-able description of the body (for summaries and network files)."""
        return {"name": self.name, "n_actuators": self.n_actuators, "n_sensors": self.n_sensors, "steps": self.steps}
