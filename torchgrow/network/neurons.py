"""Neuron models of the thesis (sections 5.2 and 8.2) as pure batched step functions.

Every model works on tensors whose leading dimensions are the batch (candidates,
patterns, ...) and whose last dimension is the neuron.  A step takes the summed weighted
input ``s`` of each neuron (sum_j W_ij X_j), the per-neuron parameters and the previous
state (a tuple of tensors; the models hold no hidden simulation state), and returns the
output and the new state.  The models: ``SADM`` (5.2, Fig. 5-5), ``MMM`` (5.2, Fig. 5-1)
and ``MP`` (8.2, Fig. 8-7), registered in ``NEURONS`` (``get_neuron``).  An output fires
when it is above ``FIRING_LEVEL``.

The update rules and parameters: docs/network-format.md, How a network runs.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import torch

State = tuple[torch.Tensor, ...]
Params = dict[str, torch.Tensor]

FIRING_LEVEL = 0.5
"""An output above this level counts as a spike (5.4: output 1 moves the leg back)."""


@dataclass(frozen=True)
class ParamSpec:
    """One evolvable neuron parameter: its name, initial range and hard bounds.

    ``init`` is the closed range new values are drawn from; ``bounds`` is the closed
    range every value is kept within by the ES (thesis 5.2, Figs. 5-3 and 5-7).
    ``upper_open`` marks a bound that may not be reached (alpha < 1).
    """

    name: str
    init: tuple[float, float]
    bounds: tuple[float, float]
    upper_open: bool = False

    @property
    def high(self) -> float:
        """The largest value the parameter may take."""
        lo, hi = self.bounds
        return float(torch.nextafter(torch.tensor(hi), torch.tensor(lo))) if self.upper_open else hi

    def describe_bounds(self) -> str:
        """The bounds in interval notation, e.g. ``[0, 1)``."""
        lo, hi = self.bounds
        return f"[{lo:g}, {hi:g}{')' if self.upper_open else ']'}"


@dataclass(frozen=True)
class NeuronModel:
    """A neuron model: parameter specs, weight initialisation and a batched step.

    ``step(s, params, state, out=None) -> (output, state)`` (``out``, if given,
    receives the output); ``init_state(shape, like)`` gives
    the rest state; ``rest_output`` is the output every neuron shows before the
    first step (the value its neighbours hear at k = 0).
    """

    name: str
    params: tuple[ParamSpec, ...]
    weight_init: tuple[float, float]
    weight_bounds: tuple[float, float]
    rest_output: float
    step: Callable[..., tuple[torch.Tensor, State]]
    n_state: int
    sample_hook: Callable[[Params, torch.Generator, frozenset[str]], Params] | None = field(default=None)

    def param(self, name: str) -> ParamSpec:
        """The spec of parameter ``name``; raises KeyError naming the known ones."""
        for spec in self.params:
            if spec.name == name:
                return spec
        known = ", ".join(s.name for s in self.params) or "none"
        raise KeyError(f"neuron model {self.name!r} has no parameter {name!r} (it has: {known})")

    def init_state(self, shape: tuple[int, ...], like: torch.Tensor) -> State:
        """The rest state: zeros of ``shape`` for each state tensor."""
        return tuple(torch.zeros(shape, dtype=like.dtype, device=like.device) for _ in range(self.n_state))


def sadm_step(
    s: torch.Tensor, params: Params, state: State, out: torch.Tensor | None = None
) -> tuple[torch.Tensor, State]:
    """One SADM step (thesis 5.2, Fig. 5-5): leaky accumulation, threshold, delta reset."""
    (v,) = state
    u = torch.addcmul(s, params["alpha"], v)
    y = torch.gt(u, params["T"], out=out) if out is not None else (u > params["T"]).to(s.dtype)
    v = torch.addcmul(u, params["P"], y, value=-1.0)
    return y, (v,)


def mmm_step(
    s: torch.Tensor, params: Params, state: State, out: torch.Tensor | None = None
) -> tuple[torch.Tensor, State]:
    """One MMM step (thesis 5.2, Figs. 5-1 to 5-4): leaky integrator driving a pulse.

    State: activity ``A``, remaining on-steps and remaining off-steps.
    """
    a, on_left, off_left = state
    a = torch.addcmul(s, params["K"], a)
    t1, t2 = params["t1"], params["t2"]
    pulse_unit = t1 >= 1.0
    idle = (on_left <= 0) & (off_left <= 0)
    trigger = pulse_unit & idle & (a > params["theta"])
    on_left = torch.where(trigger, torch.floor(t1), on_left)
    off_left = torch.where(trigger, torch.floor(t2), off_left)
    on = on_left > 0
    off = (~on) & (off_left > 0)
    pulse = torch.where(on, 1.0, -1.0).to(s.dtype)
    on_left = on_left - on.to(s.dtype)
    off_left = off_left - off.to(s.dtype)
    y = torch.where(pulse_unit, pulse, torch.sigmoid(a))
    if out is not None:
        y = out.copy_(y)
    return y, (a, on_left, off_left)


def mp_step(
    s: torch.Tensor, params: Params, state: State, out: torch.Tensor | None = None
) -> tuple[torch.Tensor, State]:
    """One McCulloch-Pitts threshold step (thesis 8.2, Fig. 8-7): +1 if sigmoid(s) > 0.5."""
    y = torch.gt(s, 0, out=out) if out is not None else (s > 0).to(s.dtype)
    return y.mul_(2).sub_(1), state


def _mmm_sigmoid_share(
    params: Params, generator: torch.Generator, overridden: frozenset[str] = frozenset(), share: float = 0.1
) -> Params:
    """Make about ``share`` of freshly drawn MMM units sigmoid units (5.2: "10 percent").

    Redraws t1 in [-10, 1) for those units, leaving the others' t1 in [1, 100];
    a t1 range given in the config (``overridden``) is left as it is.
    """
    if "t1" in overridden:
        return params
    t1 = params["t1"]
    pick = torch.rand(t1.shape, generator=generator, device=t1.device, dtype=t1.dtype) < share
    low = -10.0 + 11.0 * torch.rand(t1.shape, generator=generator, device=t1.device, dtype=t1.dtype)
    return {**params, "t1": torch.where(pick, low.clamp(max=0.999), t1)}


SADM = NeuronModel(
    name="sadm",
    params=(
        ParamSpec("T", init=(-5.0, 1.0), bounds=(-10.0, 10.0)),
        ParamSpec("P", init=(-5.0, 1.0), bounds=(-10.0, 10.0)),
        ParamSpec("alpha", init=(0.0, 0.99), bounds=(0.0, 1.0), upper_open=True),
    ),
    weight_init=(-0.5, 0.5),
    weight_bounds=(-10.0, 10.0),
    rest_output=0.0,
    step=sadm_step,
    n_state=1,
)

MMM = NeuronModel(
    name="mmm",
    params=(
        ParamSpec("K", init=(0.0, 1.0), bounds=(0.0, 1.0)),
        ParamSpec("t1", init=(1.0, 100.0), bounds=(-10.0, 100.0)),
        ParamSpec("t2", init=(0.0, 100.0), bounds=(0.0, 100.0)),
        ParamSpec("theta", init=(0.0, 0.5), bounds=(-10.0, 10.0)),
    ),
    weight_init=(-1.0, 1.0),
    weight_bounds=(-10.0, 10.0),
    rest_output=-1.0,
    step=mmm_step,
    n_state=3,
    sample_hook=_mmm_sigmoid_share,
)

MP = NeuronModel(
    name="mp",
    params=(),
    weight_init=(-1.0, 1.0),
    weight_bounds=(-10.0, 10.0),
    rest_output=-1.0,
    step=mp_step,
    n_state=0,
)

NEURONS: dict[str, NeuronModel] = {m.name: m for m in (SADM, MMM, MP)}


def get_neuron(name: str) -> NeuronModel:
    """The neuron model registered as ``name``; the error lists the registered names."""
    try:
        return NEURONS[name]
    except KeyError:
        raise KeyError(f"unknown neuron model {name!r}; expected one of: {', '.join(NEURONS)}") from None
