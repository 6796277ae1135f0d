"""GrowthModule: one module of neurons in a growing network (thesis 5.6, Fig. 5-13).

A module owns its neurons' parameters (as buffers) and two masked weight blocks:

* ``w_in``  (n, n_sensors + end): weights *into* its neurons from the sensors it
  may hear and from every neuron up to and including itself (recurrent);
* ``w_out`` (start, n): weights *from* its neurons into earlier neurons.

``permit_*`` masks say which connections the placement policy allows (6.4);
``status_*`` masks say which of those exist (the ES's status genes, 6.2). A weight
whose status is off contributes nothing.  ``freeze()`` fixes the module for good:
``requires_grad_(False)`` and a ``frozen`` flag that every later change checks.
"""

from __future__ import annotations

import torch
from torch import nn

from torchgrow.network.neurons import get_neuron


class GrowthModule(nn.Module):
    """One module's neurons, their parameters and masked connections (thesis 5.6)."""

    def __init__(
        self,
        *,
        neuron: str,
        start: int,
        n_sensors: int,
        params: dict[str, torch.Tensor],
        w_in: torch.Tensor,
        status_in: torch.Tensor,
        permit_in: torch.Tensor,
        w_out: torch.Tensor,
        status_out: torch.Tensor,
        permit_out: torch.Tensor,
    ) -> None:
        super().__init__()
        model = get_neuron(neuron)
        n = w_in.shape[0]
        if w_in.shape != (n, n_sensors + start + n):
            raise ValueError(f"w_in has shape {tuple(w_in.shape)}, expected {(n, n_sensors + start + n)}")
        if w_out.shape != (start, n):
            raise ValueError(f"w_out has shape {tuple(w_out.shape)}, expected {(start, n)}")
        for name, mask, like in (("in", status_in, permit_in), ("out", status_out, permit_out)):
            if mask.shape != like.shape:
                raise ValueError(f"status_{name} shape {tuple(mask.shape)} != permit_{name} {tuple(like.shape)}")
            if bool((mask & ~like).any()):
                raise ValueError(f"status_{name} switches on a connection the placement does not permit")
        self.neuron = model.name
        self.start = start
        self.n_sensors = n_sensors
        self.frozen = False
        self.w_in = nn.Parameter(w_in.detach().clone(), requires_grad=False)
        self.w_out = nn.Parameter(w_out.detach().clone(), requires_grad=False)
        self.register_buffer("status_in", status_in.detach().clone().bool())
        self.register_buffer("permit_in", permit_in.detach().clone().bool())
        self.register_buffer("status_out", status_out.detach().clone().bool())
        self.register_buffer("permit_out", permit_out.detach().clone().bool())
        for spec in model.params:
            value = params[spec.name].detach().clone()
            if value.shape != (n,):
                raise ValueError(f"parameter {spec.name} has shape {tuple(value.shape)}, expected {(n,)}")
            self.register_buffer(f"param_{spec.name}", value)

    @property
    def size(self) -> int:
        """Number of neurons in the module."""
        return int(self.w_in.shape[0])

    @property
    def end(self) -> int:
        """Index one past the module's last neuron."""
        return self.start + self.size

    def params(self) -> dict[str, torch.Tensor]:
        """The neuron parameters by name, each of shape (n,)."""
        return {spec.name: getattr(self, f"param_{spec.name}") for spec in get_neuron(self.neuron).params}

    def effective_in(self) -> torch.Tensor:
        """Incoming weights with absent connections zeroed, (n, n_sensors + end)."""
        return self.w_in * self.status_in

    def effective_out(self) -> torch.Tensor:
        """Outgoing weights into earlier neurons with absent connections zeroed, (start, n)."""
        return self.w_out * self.status_out

    def n_connections(self) -> int:
        """How many connections (in and out) exist."""
        return int(self.status_in.sum()) + int(self.status_out.sum())

    def freeze(self) -> GrowthModule:
        """Fix the module for good (thesis 5.6 step 2): no later change may touch it."""
        self.requires_grad_(False)
        self.frozen = True
        return self
