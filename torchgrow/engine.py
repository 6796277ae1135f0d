"""Batched evaluation: every candidate of a generation simulated at once (thesis 5.3, 5.4).

One time loop over the evaluation's steps, inside it only whole-population
tensor ops: one batched matrix product for the input ``W_n y(k-1) + W_s x(k)``
and the neuron model's step, written into a preallocated output record; the
output spikes (output > 0.5) go to the body.  Input patterns (8.2) are one more
batch dimension, a sweeping body's modules are updated one after another, and
a ``stepwise`` body is stepped each network step (``run_closed_loop``).

The shapes and rules: docs/architecture.md ("Shapes and rules").
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import torch

from torchgrow.bodies.base import Body, Curriculum, Episode, pool_episodes
from torchgrow.bodies.present import body_report
from torchgrow.evolve.genome import Candidates, GenomeSpec, Population
from torchgrow.network.modular import ModularNetwork
from torchgrow.network.neurons import FIRING_LEVEL, NeuronModel


class FitnessError(RuntimeError):
    """A body produced a non-finite fitness (NaN or infinity)."""


@dataclass(frozen=True)
class Simulation:
    """Result of simulating P candidates: fitness (P,), outputs (T, P, N), joint positions (T, P, J).

    For a body with K patterns, outputs are (T, P, K, N) (positions as the body gives them).
    """

    fitness: torch.Tensor
    outputs: torch.Tensor
    positions: torch.Tensor
    extras: dict[str, torch.Tensor] = field(default_factory=dict)

    def report(self, body: Body, index: int = 0) -> dict[str, Any]:
        """The body's measurements of candidate ``index`` (``body_report``): its gait, or {}."""
        one = {k: v[index : index + 1] for k, v in self.extras.items()}
        return body_report(body, self.positions[:, index], one)


def _output_selector(outputs: list[int]) -> slice | list[int]:
    """A slice when the output neurons are consecutive (a view instead of a gather)."""
    if outputs and outputs == list(range(outputs[0], outputs[0] + len(outputs))):
        return slice(outputs[0], outputs[0] + len(outputs))
    return outputs


def _sweep_steps(
    ys: tuple[torch.Tensor, ...],
    drive: torch.Tensor | None,
    w_n: torch.Tensor,
    model: NeuronModel,
    params: dict[str, torch.Tensor],
    state: tuple[torch.Tensor, ...],
    sweep: tuple[tuple[int, int], ...],
) -> None:
    """Time steps that update the modules one after another (``Curriculum.sweep``, thesis 8.2).

    Each module hears the sensors of this step, the current output of every
    module updated before it in ``sweep`` and the previous output of the others
    (itself included).  A short Python loop over the modules, whole-population
    tensors inside it; every view is made once, before the time loop.
    """
    steps = len(ys) - 1
    blocks = []
    for a, b in sweep:
        w_ab = w_n[:, a:b, :].transpose(1, 2).contiguous()
        p_ab = {k: v[..., a:b] for k, v in params.items()}
        st_ab = tuple(st[..., a:b] for st in state)
        drives = drive[..., a:b].unbind(0) if drive is not None else None
        outs = tuple(y[..., a:b] for y in ys[1:])
        blocks.append((w_ab, p_ab, st_ab, drives, outs))
    for k in range(steps):
        y = ys[k + 1]
        y.copy_(ys[k])
        for w_ab, p_ab, st_ab, drives, outs in blocks:
            s_ab = torch.bmm(y, w_ab) if drives is None else torch.baddbmm(drives[k], y, w_ab)
            _, new = model.step(s_ab, p_ab, st_ab, out=outs[k])
            for st, nw in zip(st_ab, new, strict=True):
                st.copy_(nw)


def run_network(
    cand: Candidates,
    model: NeuronModel,
    steps: int,
    sensors: torch.Tensor | None,
    *,
    patterns: int = 0,
    sweep: tuple[tuple[int, int], ...] | None = None,
) -> torch.Tensor:
    """Every neuron's output at every step, (T, P, N), for the candidates' networks (5.2).

    With ``patterns`` K > 0 each candidate runs on K input patterns at once (fresh
    state each, 8.2): ``sensors`` is (T, P, K, S) and the result (T, P, K, N); the
    patterns are the row dimension of the batched products.  ``sweep`` (module
    neuron ranges) updates the modules one after another within a step.
    """
    w_n, w_s = cand.w_n, cand.w_s
    p, n = w_n.shape[0], w_n.shape[1]
    k_pat = max(patterns, 1)
    dev, dt = w_n.device, w_n.dtype
    w_t = w_n.transpose(1, 2).contiguous()
    record = torch.empty(steps + 1, p, k_pat, n, device=dev, dtype=dt)
    record[0].fill_(model.rest_output)
    drive = None
    if sensors is not None and w_s.shape[2] > 0:
        x = sensors if patterns else sensors.unsqueeze(2)
        if x.shape[:3] != (steps, p, k_pat):
            raise ValueError(f"sensor inputs have shape {tuple(sensors.shape)}: expected {steps} steps, {p} candidates")
        drive = torch.einsum("tpks,pns->tpkn", x.to(dt), w_s).contiguous()
    s = torch.empty(p, k_pat, n, device=dev, dtype=dt)
    state = model.init_state((p, k_pat, n), s)
    params = {k: v.unsqueeze(1) for k, v in cand.params.items()}
    ys = record.unbind(0)  # per-step views, made once: indexing inside the loop costs more
    if sweep is not None:
        _sweep_steps(ys, drive, w_n, model, params, state, sweep)
    elif drive is None:
        for k in range(steps):
            torch.bmm(ys[k], w_t, out=s)
            _, state = model.step(s, params, state, out=ys[k + 1])
    else:
        drives = drive.unbind(0)
        for k in range(steps):
            torch.baddbmm(drives[k], ys[k], w_t, out=s)
            _, state = model.step(s, params, state, out=ys[k + 1])
    return record[1:] if patterns else record[1:, :, 0]


def run_closed_loop(cand: Candidates, model: NeuronModel, steps: int, episode: Episode) -> torch.Tensor:
    """Every neuron's output at every step, (T, P, N), the network and the body stepped in turn (5.4).

    At step k each neuron hears ``W_n y(k-1) + W_s x(k)`` with ``x(k)`` the
    sensors the episode gave after its step k-1 (at k = 0 its start sensors);
    the output neurons' spikes of step k then drive the episode's step k.
    Whole-population tensor ops inside the loop, as in ``run_network``, on one
    CPU thread (restored after): more would contend with the body's own threads.
    The loop ends early once every copy's episode is done (``Episode.done``).
    """
    w_n, w_s = cand.w_n, cand.w_s
    p, n = w_n.shape[0], w_n.shape[1]
    dev, dt = w_n.device, w_n.dtype
    w_t = w_n.transpose(1, 2).contiguous()
    ws_t = w_s.transpose(1, 2).contiguous() if w_s.shape[2] > 0 else None
    record = torch.empty(steps + 1, p, 1, n, device=dev, dtype=dt)
    record[0].fill_(model.rest_output)
    s = torch.empty(p, 1, n, device=dev, dtype=dt)
    state = model.init_state((p, 1, n), s)
    params = {k: v.unsqueeze(1) for k, v in cand.params.items()}
    ys = record.unbind(0)
    sel = _output_selector(cand.outputs)
    x = episode.sensors
    threads = torch.get_num_threads()
    torch.set_num_threads(1)  # small per-step ops: torch's idle workers would spin on the cores the body's physics uses
    try:
        for k in range(steps):
            if ws_t is None or x is None:
                torch.bmm(ys[k], w_t, out=s)
            else:
                torch.baddbmm(torch.bmm(x.to(dt).unsqueeze(1), ws_t), ys[k], w_t, out=s)
            _, state = model.step(s, params, state, out=ys[k + 1])
            x = episode.step(ys[k + 1][:, 0, sel] > FIRING_LEVEL)
            if episode.done is not None and bool(episode.done.all()):  # every copy has finished
                record[k + 2 :].fill_(model.rest_output)
                break
    finally:
        torch.set_num_threads(threads)
    return record[1:, :, 0]


def repeat_candidates(cand: Candidates, k: int) -> Candidates:
    """Each candidate ``k`` times in a row (copy j of candidate c at ``c * k + j``): one per episode (5.5)."""
    return Candidates(
        cand.w_s.repeat_interleave(k, 0),
        cand.w_n.repeat_interleave(k, 0),
        {name: v.repeat_interleave(k, 0) for name, v in cand.params.items()},
        cand.outputs,
        cand.sweep,
    )


def simulate(cand: Candidates, model: NeuronModel, body: Body, *, steps: int | None = None) -> Simulation:
    """Simulate every candidate network driving its own copy of ``body``."""
    steps = body.steps if steps is None else steps
    p = cand.w_n.shape[0]
    if len(cand.outputs) != body.n_actuators:
        raise ValueError(f"network drives {len(cand.outputs)} outputs, body {body.name!r} has {body.n_actuators}")
    if cand.w_s.shape[2] != body.n_sensors:
        raise ValueError(f"network hears {cand.w_s.shape[2]} sensors, body {body.name!r} has {body.n_sensors}")
    if body.stepwise:
        k = body.episodes
        copies = cand if k == 1 else repeat_candidates(cand, k)
        episode = body.start(p * k, device=cand.w_n.device, dtype=cand.w_n.dtype)
        outputs = run_closed_loop(copies, model, steps, episode)[:, ::k]
        roll = pool_episodes(episode.finish(), k)
    else:
        sensors = body.sensor_inputs(p, device=cand.w_n.device, dtype=cand.w_n.dtype)
        staged = isinstance(body, Curriculum)
        sweep = (cand.sweep or None) if staged and body.sweep else None
        patterns = body.n_patterns if staged else 0
        outputs = run_network(cand, model, steps, sensors, patterns=patterns, sweep=sweep)
        roll = body.rollout(outputs[..., _output_selector(cand.outputs)] > FIRING_LEVEL)
    finite = torch.isfinite(roll.fitness)
    if not bool(finite.all()):
        bad = int((~finite).nonzero()[0])
        raise FitnessError(f"body {body.name!r} gave non-finite fitness {float(roll.fitness[bad])} to candidate {bad}")
    return Simulation(roll.fitness, outputs, roll.positions, roll.extras)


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
        network.sweep_order(),
    )


def simulate_network(
    network: ModularNetwork, body: Body, *, steps: int | None = None, device: torch.device | str = "cpu"
) -> Simulation:
    """Simulate one saved or grown network on ``body`` (appendix E "Simulate Network")."""
    return simulate(network_candidates(network, device=device), network.model, body, steps=steps)
