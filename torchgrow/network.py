"""ModularNetwork: the ordered modules of a grown controller (thesis 5.6, appendix E).

Neurons are numbered in order of addition (Table 1 of 6.2 numbers them from 1; we
number from 0).  Sensors are the network's inputs; ``outputs[a]`` is the neuron
that drives actuator ``a``.  Simulation uses the dense view: ``W_s`` (N, S) from
sensors and ``W_n`` (N, N) from neurons, where ``W[i, j]`` is the weight from
source ``j`` into neuron ``i``.  All neurons update synchronously: the input at
step k is the sensors at k and every neuron's output at k - 1.
"""

from __future__ import annotations

import torch
from torch import nn

from torchgrow.module import GrowthModule
from torchgrow.neurons import NeuronModel, get_neuron


class ModularNetwork(nn.Module):
    """Ordered GrowthModules plus sensors and the output map (thesis 5.6, appendix E)."""

    def __init__(self, *, neuron: str, n_sensors: int = 0, outputs: list[int] | None = None) -> None:
        super().__init__()
        self.neuron = get_neuron(neuron).name
        if n_sensors < 0:
            raise ValueError(f"n_sensors must be >= 0, got {n_sensors}")
        self.n_sensors = n_sensors
        self.growth_modules = nn.ModuleList()
        self.outputs: list[int] = list(outputs or [])

    @property
    def model(self) -> NeuronModel:
        """The neuron model every module of this network uses."""
        return get_neuron(self.neuron)

    @property
    def n_neurons(self) -> int:
        """Total number of neurons."""
        return sum(m.size for m in self.growth_modules)

    @property
    def module_sizes(self) -> list[int]:
        """Neurons per module, in order (the thesis' x:y:z)."""
        return [m.size for m in self.growth_modules]

    def module_bounds(self) -> list[tuple[int, int]]:
        """``(start, end)`` neuron index range of each module."""
        return [(m.start, m.end) for m in self.growth_modules]

    def n_connections(self) -> int:
        """How many connections exist across all modules."""
        return sum(m.n_connections() for m in self.growth_modules)

    def add_module(self, module: GrowthModule, *, outputs: list[int] | None = None) -> GrowthModule:
        """Append ``module`` (thesis 5.6 step 3); every earlier module must be frozen.

        ``outputs`` replaces the output map (front placement moves it, 6.4).
        """
        if module.neuron != self.neuron:
            raise ValueError(f"module uses neuron {module.neuron!r}, network uses {self.neuron!r}")
        if module.start != self.n_neurons:
            raise ValueError(f"module starts at neuron {module.start}, network has {self.n_neurons}")
        if module.n_sensors > self.n_sensors:
            raise ValueError(f"module hears {module.n_sensors} sensors, network has {self.n_sensors}")
        unfrozen = [i for i, m in enumerate(self.growth_modules) if not m.frozen]
        if unfrozen:
            raise ValueError(f"modules {unfrozen} are not frozen; freeze before growing further")
        self.growth_modules.append(module)
        if outputs is not None:
            self.outputs = list(outputs)
        bad = [o for o in self.outputs if not 0 <= o < self.n_neurons]
        if bad:
            raise ValueError(f"output neurons {bad} do not exist (network has {self.n_neurons})")
        return module

    def dense(self) -> tuple[torch.Tensor, torch.Tensor, dict[str, torch.Tensor]]:
        """``(W_s (N, S), W_n (N, N), params)``: the whole network as dense tensors."""
        n, s = self.n_neurons, self.n_sensors
        ref = self._reference()
        w_s = torch.zeros(n, s, dtype=ref.dtype, device=ref.device)
        w_n = torch.zeros(n, n, dtype=ref.dtype, device=ref.device)
        for m in self.growth_modules:
            w_in = m.effective_in()
            w_s[m.start : m.end, : m.n_sensors] = w_in[:, : m.n_sensors]
            w_n[m.start : m.end, : m.end] = w_in[:, m.n_sensors :]
            w_n[: m.start, m.start : m.end] += m.effective_out()
        params = {
            spec.name: torch.cat([m.params()[spec.name] for m in self.growth_modules])
            if len(self.growth_modules)
            else torch.zeros(0, dtype=ref.dtype, device=ref.device)
            for spec in self.model.params
        }
        return w_s, w_n, params

    def _reference(self) -> torch.Tensor:
        for m in self.growth_modules:
            return m.w_in
        return torch.zeros(0)
