"""GenomeSpec: the gene layout of one new module (thesis 5.2 Fig. 5-7, 5.3, 6.2).

Only the newest module is evolved (5.6).  Its genome has

* real genes: every neuron parameter of every new neuron (param-major), then one
  weight per permitted incoming connection, then one per permitted outgoing one;
* status genes (bool): one per permitted connection, in the same order as its
  weight, saying whether the connection exists (6.2: letting the ES delete
  connections is essential).

The spec maps a population ``(real (P, G), status (P, C))`` to batched dense tensors
of the whole network, the frozen part shared by every candidate, and a single
genome to a ``GrowthModule``.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from torchgrow.network.modular import ModularNetwork
from torchgrow.network.module import GrowthModule
from torchgrow.network.placement import Placement


@dataclass(frozen=True)
class Population:
    """A batch of genomes: real genes (P, G) and status genes (P, C)."""

    real: torch.Tensor
    status: torch.Tensor

    def __len__(self) -> int:
        return int(self.real.shape[0])

    def take(self, index: torch.Tensor) -> Population:
        """The genomes at ``index`` (a 1-D index tensor)."""
        return Population(self.real[index], self.status[index])

    @staticmethod
    def cat(parts: list[Population]) -> Population:
        """Concatenate populations along the candidate dimension."""
        return Population(torch.cat([p.real for p in parts]), torch.cat([p.status for p in parts]))


@dataclass(frozen=True)
class Candidates:
    """A population decoded to dense tensors of the whole network (batch first)."""

    w_s: torch.Tensor  # (P, N, S)
    w_n: torch.Tensor  # (P, N, N)
    params: dict[str, torch.Tensor]  # each (P, N)
    outputs: list[int]
    sweep: tuple[tuple[int, int], ...] = ()  # module neuron ranges in sweep order (ModularNetwork.sweep_order)


def check_module_size(network: ModularNetwork, placement: Placement, n: int, n_actuators: int) -> int:
    """The body's new actuators for a module of ``n`` neurons, checked: an output module needs one per actuator (7.3).

    A deconstrained body (7.3) can have more actuators than the network drives;
    the first module placed on it wires the new ones.  Returns their count.
    """
    if n < 1:
        raise ValueError(f"a module needs at least one neuron, got {n}")
    first = not network.growth_modules
    wired = len(network.outputs)
    if not first and wired > n_actuators:
        raise ValueError(f"the network drives {wired} actuators, the body has only {n_actuators}")
    extra = 0 if first else n_actuators - wired  # new actuators of a deconstrained body (7.3)
    if (first or placement.outputs_from_new) and n < n_actuators:
        where = "the first module" if first else f"a {placement.name}-placed module"
        raise ValueError(f"{where} drives the outputs and needs >= {n_actuators} neurons (one per actuator), got {n}")
    if extra and n < extra:
        raise ValueError(
            f"the body has {extra} new actuators: the first module on it needs >= {extra} neurons "
            f"(one per new actuator), got {n}"
        )
    return extra


class GenomeSpec:
    """Genes of a new module of ``n`` neurons on top of ``network`` (thesis 5.3, 6.4).

    ``fixed_sensors``: the first module of a network hears every sensor through
    connections that are always present (8.2: "the vision sensors are fully
    connected to the first module"); their weights evolve, their status genes
    are ignored.  ``hear_sensors``: the module may hear every sensor whatever the
    placement (8.2: "connections to other modules are determined by the EA").
    ``listen``: the module drives no earlier neuron (8.3: "the ES is not allowed
    to form connections from the new module to the previously evolved networks";
    ``GrowthPlan.listen_first``).
    """

    def __init__(
        self,
        network: ModularNetwork,
        placement: Placement,
        n: int,
        n_actuators: int,
        *,
        fixed_sensors: bool = False,
        hear_sensors: bool = False,
        listen: bool = False,
    ) -> None:
        """The gene layout of the module; ValueError if ``n`` neurons cannot drive the outputs they must (7.3)."""
        first = not network.growth_modules
        extra = check_module_size(network, placement, n, n_actuators)
        self.network = network
        self.placement = placement
        self.n = n
        self.start = network.n_neurons
        self.n_sensors = network.n_sensors
        self.model = network.model
        self._permit(hear_sensors=hear_sensors, listen=listen, fixed_sensors=fixed_sensors and first)
        drives = bool(self.permit_out.any())
        order = list(network.sweep_order())
        new = (self.start, self.start + n)
        self.sweep = tuple([new, *order] if drives else [*order, new])
        self.n_param_genes = len(self.model.params) * n
        if first or placement.outputs_from_new:
            self.outputs = list(range(self.start, self.start + n_actuators))
        else:  # earlier outputs stay; new actuators are wired to this module's first neurons
            self.outputs = list(network.outputs) + list(range(self.start, self.start + extra))
        self._gene_bounds()
        self.overridden: frozenset[str] = frozenset()
        self._dense: tuple[torch.Tensor, torch.Tensor, dict[str, torch.Tensor]] | None = None
        self._dense_neurons = -1

    def _permit(self, *, hear_sensors: bool, listen: bool, fixed_sensors: bool) -> None:
        """The permitted connections (the placement's masks, 5.3, 8.2, 8.3), their gene order and fixed status."""
        self.permit_in, self.permit_out = self.placement.masks(
            module_bounds=self.network.module_bounds(), n_sensors=self.n_sensors, n=self.n
        )
        if hear_sensors:
            self.permit_in[:, : self.n_sensors] = True
        if listen:
            self.permit_out[:] = False
        self.in_idx = self.permit_in.nonzero(as_tuple=True)
        self.out_idx = self.permit_out.nonzero(as_tuple=True)
        self.n_in, self.n_out = int(self.in_idx[0].numel()), int(self.out_idx[0].numel())
        self.fixed = torch.zeros(self.n_in + self.n_out, dtype=torch.bool)  # status genes forced on
        if fixed_sensors:
            self.fixed[: self.n_in] = self.in_idx[1] < self.n_sensors

    def _gene_bounds(self) -> None:
        """Hard bounds and initial ranges of the real genes: neuron parameters (param-major), then weights (5.2)."""
        n = self.n
        lo, hi, ilo, ihi = [], [], [], []
        for spec in self.model.params:
            lo += [spec.bounds[0]] * n
            hi += [spec.high] * n
            ilo += [spec.init[0]] * n
            ihi += [min(spec.init[1], spec.high)] * n
        wl, wh = self.model.weight_bounds
        il, ih = self.model.weight_init
        n_w = self.n_in + self.n_out
        self.lower = torch.tensor(lo + [wl] * n_w)
        self.upper = torch.tensor(hi + [wh] * n_w)
        self.init_lower = torch.tensor(ilo + [il] * n_w)
        self.init_upper = torch.tensor(ihi + [ih] * n_w)

    @property
    def n_real(self) -> int:
        """Number of real-valued genes."""
        return int(self.lower.numel())

    @property
    def n_status(self) -> int:
        """Number of status (connection) genes."""
        return self.n_in + self.n_out

    def with_init(self, overrides: dict[str, tuple[float, float]]) -> GenomeSpec:
        """Replace the initial range of named neuron parameters (config overrides).

        A range that differs from the model's default is *overridden*: the model's
        sampling hook leaves it alone (an MMM t1 range set by the user is not
        mixed with sigmoid units).
        """
        changed = {p.name for p in self.model.params if p.name in overrides and tuple(overrides[p.name]) != p.init}
        self.overridden = self.overridden | changed
        for k, spec in enumerate(self.model.params):
            if spec.name in overrides:
                lo, hi = overrides[spec.name]
                sl = slice(k * self.n, (k + 1) * self.n)
                self.init_lower[sl], self.init_upper[sl] = lo, hi
        return self

    def sample(self, size: int, generator: torch.Generator, *, status_p: float, device: torch.device) -> Population:
        """``size`` random genomes: real genes uniform in their initial ranges (5.2)."""
        lo, hi = self.init_lower.to(device), self.init_upper.to(device)
        u = torch.rand(size, self.n_real, generator=generator, device=device)
        real = lo + (hi - lo) * u
        if self.model.sample_hook is not None and self.n_param_genes:
            params = self._split_params(real)
            params = self.model.sample_hook(params, generator, self.overridden)
            real = torch.cat(
                [torch.stack([params[s.name] for s in self.model.params], 1).flatten(1), real[:, self.n_param_genes :]],
                1,
            )
        status = torch.rand(size, self.n_status, generator=generator, device=device) < status_p
        return Population(real, status)

    def clamp(self, real: torch.Tensor) -> torch.Tensor:
        """Keep real genes within their bounds (5.3)."""
        return torch.minimum(torch.maximum(real, self.lower.to(real.device)), self.upper.to(real.device))

    def _split_params(self, real: torch.Tensor) -> dict[str, torch.Tensor]:
        block = real[:, : self.n_param_genes].reshape(real.shape[0], len(self.model.params), self.n)
        return {spec.name: block[:, k] for k, spec in enumerate(self.model.params)}

    def _weights(self, pop: Population) -> tuple[torch.Tensor, torch.Tensor]:
        """Effective (status-masked) weights: w_in (P, n, S+start+n), w_out (P, start, n)."""
        p = len(pop)
        dev = pop.real.device
        status = pop.status | self.fixed.to(dev)
        g = pop.real[:, self.n_param_genes :] * status.to(pop.real.dtype)
        i_in = [i.to(dev) for i in self.in_idx]
        i_out = [i.to(dev) for i in self.out_idx]
        w_in = pop.real.new_zeros(p, *self.permit_in.shape)
        w_in[:, i_in[0], i_in[1]] = g[:, : self.n_in]
        w_out = pop.real.new_zeros(p, *self.permit_out.shape)
        w_out[:, i_out[0], i_out[1]] = g[:, self.n_in :]
        return w_in, w_out

    def decode(self, pop: Population) -> Candidates:
        """Dense whole-network tensors for every candidate; the frozen part is shared."""
        p = len(pop)
        w_s0, w_n0, params0 = self._frozen_dense()
        dev, dt = pop.real.device, pop.real.dtype
        n_total, s, st = self.start + self.n, self.n_sensors, self.start
        w_in, w_out = self._weights(pop)
        w_n = torch.zeros(p, n_total, n_total, dtype=dt, device=dev)
        w_n[:, :st, :st] = w_n0.to(dev)
        w_n[:, st:, :] = w_in[:, :, s:]
        w_n[:, :st, st:] = w_out
        w_s = torch.zeros(p, n_total, s, dtype=dt, device=dev)
        w_s[:, :st, :] = w_s0.to(dev)
        w_s[:, st:, :] = w_in[:, :, :s]
        new = self._split_params(pop.real)
        params = {k: torch.cat([params0[k].to(dev).expand(p, st), new[k]], 1) for k in new}
        return Candidates(w_s, w_n, params, self.outputs, self.sweep)

    def _frozen_dense(self) -> tuple[torch.Tensor, torch.Tensor, dict[str, torch.Tensor]]:
        """The frozen network's dense view, computed once: it cannot change while this module evolves."""
        if self._dense is None or self._dense_neurons != self.network.n_neurons:
            self._dense = self.network.dense()
            self._dense_neurons = self.network.n_neurons
        return self._dense

    def to_module(self, pop: Population, index: int = 0) -> GrowthModule:
        """The GrowthModule of genome ``index`` (raw weight genes kept, status applied as mask)."""
        one = pop.take(torch.tensor([index], device=pop.real.device))
        raw = Population(one.real, torch.ones_like(one.status))
        w_in, w_out = self._weights(raw)
        status = one.status[0].cpu() | self.fixed
        st_in = torch.zeros(self.permit_in.shape, dtype=torch.bool)
        st_in[self.in_idx] = status[: self.n_in]
        st_out = torch.zeros(self.permit_out.shape, dtype=torch.bool)
        st_out[self.out_idx] = status[self.n_in :]
        params = {k: v[0].cpu() for k, v in self._split_params(one.real).items()}
        return GrowthModule(
            neuron=self.model.name,
            start=self.start,
            n_sensors=self.n_sensors,
            params=params,
            w_in=w_in[0].cpu(),
            status_in=st_in,
            permit_in=self.permit_in,
            w_out=w_out[0].cpu(),
            status_out=st_out,
            permit_out=self.permit_out,
        )
