"""Batched evaluation: every candidate of a generation simulated at once (thesis 5.3, 5.4).

One time loop over the evaluation's steps; inside it only whole-population tensor
ops (no Python loop over candidates or neurons): one batched matrix product for
the recurrent input, the neuron model's step, written straight into a
preallocated output record.  At step k each neuron's input is
``W_n y(k-1) + W_s x(k)`` (every neuron's output of the previous step and the
sensors of this step; the sensor drive of all steps is one product before the
loop).  The output neurons' spikes (output > 0.5) are then handed to the body,
which scores the whole command sequence (bodies are open loop, see
``torchgrow.bodies.base``).
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from torchgrow.bodies.base import Body
from torchgrow.genome import Candidates, GenomeSpec, Population
from torchgrow.network import ModularNetwork
from torchgrow.neurons import FIRING_LEVEL, NeuronModel


class FitnessError(RuntimeError):
    """A body produced a non-finite fitness (NaN or infinity)."""


@dataclass(frozen=True)
class Simulation:
    """Result of simulating P candidates: fitness (P,), outputs (T, P, N), joint positions (T, P, J)."""

    fitness: torch.Tensor
    outputs: torch.Tensor
    positions: torch.Tensor


def _output_selector(outputs: list[int]) -> slice | list[int]:
    """A slice when the output neurons are consecutive (a view instead of a gather)."""
    if outputs and outputs == list(range(outputs[0], outputs[0] + len(outputs))):
        return slice(outputs[0], outputs[0] + len(outputs))
    return outputs


def run_network(cand: Candidates, model: NeuronModel, steps: int, sensors: torch.Tensor | None) -> torch.Tensor:
    """Every neuron's output at every step, (T, P, N), for the candidates' networks (5.2)."""
    w_n, w_s = cand.w_n, cand.w_s
    p, n = w_n.shape[0], w_n.shape[1]
    dev, dt = w_n.device, w_n.dtype
    w_t = w_n.transpose(1, 2).contiguous()
    record = torch.empty(steps + 1, p, 1, n, device=dev, dtype=dt)
    record[0].fill_(model.rest_output)
    drive = None
    if sensors is not None and w_s.shape[2] > 0:
        drive = torch.einsum("tps,pns->tpn", sensors.to(dt), w_s).unsqueeze(2).contiguous()
    s = torch.empty(p, 1, n, device=dev, dtype=dt)
    state = model.init_state((p, 1, n), s)
    params = {k: v.unsqueeze(1) for k, v in cand.params.items()}
    ys = record.unbind(0)  # per-step views, made once: indexing inside the loop costs more
    if drive is None:
        for k in range(steps):
            torch.bmm(ys[k], w_t, out=s)
            _, state = model.step(s, params, state, out=ys[k + 1])
    else:
        drives = drive.unbind(0)
        for k in range(steps):
            torch.baddbmm(drives[k], ys[k], w_t, out=s)
            _, state = model.step(s, params, state, out=ys[k + 1])
    return record[1:, :, 0]


def simulate(cand: Candidates, model: NeuronModel, body: Body, *, steps: int | None = None) -> Simulation:
    """Simulate every candidate network driving its own copy of ``body``."""
    steps = body.steps if steps is None else steps
    p = cand.w_n.shape[0]
    if len(cand.outputs) != body.n_actuators:
        raise ValueError(f"network drives {len(cand.outputs)} outputs, body {body.name!r} has {body.n_actuators}")
    if cand.w_s.shape[2] != body.n_sensors:
        raise ValueError(f"network hears {cand.w_s.shape[2]} sensors, body {body.name!r} has {body.n_sensors}")
    sensors = body.sensor_inputs(p, device=cand.w_n.device, dtype=cand.w_n.dtype)
    outputs = run_network(cand, model, steps, sensors)
    fire = outputs[:, :, _output_selector(cand.outputs)] > FIRING_LEVEL
    roll = body.rollout(fire)
    finite = torch.isfinite(roll.fitness)
    if not bool(finite.all()):
        bad = int((~finite).nonzero()[0])
        raise FitnessError(f"body {body.name!r} gave non-finite fitness {float(roll.fitness[bad])} to candidate {bad}")
    return Simulation(roll.fitness, outputs, roll.positions)


def evaluate(spec: GenomeSpec, pop: Population, body: Body) -> torch.Tensor:
    """Fitness (P,) of every genome in ``pop`` as the new module of ``spec.network``."""
    return simulate(spec.decode(pop), spec.model, body).fitness


def network_candidates(network: ModularNetwork, *, device: torch.device | str = "cpu") -> Candidates:
    """A finished network as a batch of one candidate."""
    w_s, w_n, params = network.dense()
    return Candidates(
        w_s.unsqueeze(0).to(device),
        w_n.unsqueeze(0).to(device),
        {k: v.unsqueeze(0).to(device) for k, v in params.items()},
        list(network.outputs),
    )


def simulate_network(
    network: ModularNetwork, body: Body, *, steps: int | None = None, device: torch.device | str = "cpu"
) -> Simulation:
    """Simulate one saved or grown network on ``body`` (appendix E "Simulate Network")."""
    return simulate(network_candidates(network, device=device), network.model, body, steps=steps)
