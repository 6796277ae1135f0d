"""ModularNetwork: the ordered modules of a grown controller (thesis 5.6, appendix E).

Neurons are numbered in order of addition (Table 1 of 6.2 numbers them from 1; we
number from 0).  Sensors are the network's inputs; ``outputs[a]`` is the neuron
that drives actuator ``a``.  Simulation uses the dense view: ``W_s`` (N, S) from
sensors and ``W_n`` (N, N) from neurons, where ``W[i, j]`` is the weight from
source ``j`` into neuron ``i``.  All neurons update synchronously: the input at
step k is the sensors at k and every neuron's output at k - 1 (a body that
sweeps updates the modules one after another instead, see ``sweep_order``).

``paste`` reuses a network as a frozen sub-unit (7.4, "copy and paste"): its
modules are appended as copies with the same frozen parameters, each copy with
neurons (so state) of its own, hearing the same sensors.
"""

from __future__ import annotations

import torch
from torch import nn

from torchgrow.network.module import GrowthModule
from torchgrow.network.neurons import NeuronModel, get_neuron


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

    def sweep_order(self) -> tuple[tuple[int, int], ...]:
        """Module neuron ranges in the order a sweep updates them within a step (thesis 8.2).

        Signals flow from a module that may drive earlier neurons (free and rear
        placement, 6.4) into them, so it is updated before every earlier module;
        a module that drives none (a network's first module, front placement)
        hears the modules before it, so it is updated after them.
        """
        order: list[tuple[int, int]] = []
        for m in self.growth_modules:
            if bool(m.permit_out.any()):
                order.insert(0, (m.start, m.end))
            else:
                order.append((m.start, m.end))
        return tuple(order)

    def paste(self, source: ModularNetwork) -> list[int]:
        """Append a frozen copy of ``source``'s modules (thesis 7.4); return the copy's output neurons.

        The copy's parameters and connections are those of ``source``, shifted to
        the copy's own neurons, so the copy keeps its own state; it hears the
        network's first ``source.n_sensors`` sensors and nothing else.
        """
        if source.neuron != self.neuron:
            raise ValueError(f"cannot paste a {source.neuron!r} network into a {self.neuron!r} network")
        if source.n_sensors > self.n_sensors:
            raise ValueError(f"the pasted network hears {source.n_sensors} sensors, this network has {self.n_sensors}")
        offset = self.n_neurons
        for m in list(source.growth_modules):
            ms, start, n = m.n_sensors, offset + m.start, m.size

            def widen(block: torch.Tensor, ms: int = ms, start: int = start, n: int = n) -> torch.Tensor:
                out = block.new_zeros(n, ms + start + n)
                out[:, :ms] = block[:, :ms]
                out[:, ms + offset :] = block[:, ms:]
                return out

            def lift(block: torch.Tensor, start: int = start, n: int = n) -> torch.Tensor:
                out = block.new_zeros(start, n)
                out[offset:] = block
                return out

            copy = GrowthModule(
                neuron=m.neuron,
                start=start,
                n_sensors=ms,
                params=m.params(),
                w_in=widen(m.w_in.detach()),
                status_in=widen(m.status_in),
                permit_in=widen(m.permit_in),
                w_out=lift(m.w_out.detach()),
                status_out=lift(m.status_out),
                permit_out=lift(m.permit_out),
            )
            self.add_module(copy.freeze())
        return [o + offset for o in source.outputs]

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
