"""Placement policies: where a new module may connect (thesis 6.4, Figs. 6-14, 6-15).

A policy answers, for a network whose earlier modules span neurons ``[0, start)`` with
module boundaries ``bounds`` and a new module of ``n`` neurons, which sensors and neurons
it may hear (``permit_in``, (n, n_sensors + start + n)), which earlier neurons it may
drive (``permit_out``, (start, n)) and where the actuator outputs are read from.  The
policies: ``free`` (6.2), ``rear`` (Fig. 6-14) and ``front`` (Fig. 6-15, outputs on the
newest module).  The first module hears the sensors and itself under every policy.

What each policy permits: docs/architecture.md, Growth, module by module.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch


@dataclass(frozen=True)
class Placement:
    """A placement policy by name (``free``, ``rear`` or ``front``), thesis 6.4."""

    name: str

    def __post_init__(self) -> None:
        if self.name not in PLACEMENTS:
            raise ValueError(f"unknown placement {self.name!r}; expected one of: {', '.join(PLACEMENTS)}")

    @property
    def outputs_from_new(self) -> bool:
        """Whether the actuator outputs move to each new module (front placement)."""
        return self.name == "front"

    def masks(
        self, *, module_bounds: list[tuple[int, int]], n_sensors: int, n: int
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """``(permit_in, permit_out)`` for a new module of ``n`` neurons (6.4)."""
        start = module_bounds[-1][1] if module_bounds else 0
        permit_in = torch.zeros(n, n_sensors + start + n, dtype=torch.bool)
        permit_out = torch.zeros(start, n, dtype=torch.bool)
        permit_in[:, n_sensors + start :] = True  # recurrent connections within the module
        if not module_bounds:
            permit_in[:, :n_sensors] = True
            return permit_in, permit_out
        prev_lo, prev_hi = module_bounds[-1]
        if self.name == "free":
            permit_in[:, :] = True
            permit_out[:, :] = True
        elif self.name == "rear":
            permit_in[:, n_sensors + prev_lo : n_sensors + prev_hi] = True
            permit_out[prev_lo:prev_hi, :] = True
        else:  # front
            permit_in[:, n_sensors + prev_lo : n_sensors + prev_hi] = True
        return permit_in, permit_out


PLACEMENTS = ("free", "rear", "front")
