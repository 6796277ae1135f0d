"""The units a NEAT genome is run as: neat-python's own sigmoid node, or the thesis' SADM neuron (5.2, 6.5).

``sigmoid`` (the ``neat`` baseline) is neat-python's recurrent node exactly, as
``neat.nn.RecurrentNetwork`` runs it (the tests check it step by step); nodes with no
expressed incoming connection stay at 0 (the ``live`` parameter).  ``sadm`` (the
``neat_sadm`` baseline) keeps NEAT's search but makes every node an SADM neuron (5.2).
Both read the tonic input as a per-neuron constant and the sensors as the columns of
``w_s``.  neat-python is imported only when a unit kind is built.

The node formula, genes and input keys: docs/baselines.md, The methods.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from typing import Any

import numpy as np
import torch

from torchgrow.evolve.genome import Candidates
from torchgrow.network.neurons import SADM, NeuronModel, Params, ParamSpec, State, sadm_step


def neat_sigmoid_step(
    s: torch.Tensor, params: Params, state: State, out: torch.Tensor | None = None
) -> tuple[torch.Tensor, State]:
    """One step of neat-python's recurrent sigmoid node: live * sigmoid(5 (bias + response (s + tonic))).

    The parameters come folded: ``offset`` = 5 (bias + response tonic), ``gain`` = 5 response.
    """
    y = torch.addcmul(params["offset"], params["gain"], s).clamp_(-60.0, 60.0).sigmoid_().mul_(params["live"])
    if out is not None:
        y = out.copy_(y)
    return y, state


def tonic_sadm_step(
    s: torch.Tensor, params: Params, state: State, out: torch.Tensor | None = None
) -> tuple[torch.Tensor, State]:
    """One SADM step (5.2) on the summed input plus the tonic input's constant drive."""
    return sadm_step(s + params["tonic"], params, state, out=out)


NEAT_SIGMOID = NeuronModel(
    name="neat_sigmoid",
    params=(
        ParamSpec("offset", init=(-300.0, 300.0), bounds=(-1e4, 1e4)),
        ParamSpec("gain", init=(-150.0, 150.0), bounds=(-150.0, 150.0)),
        ParamSpec("live", init=(0.0, 1.0), bounds=(0.0, 1.0)),
    ),
    weight_init=(-30.0, 30.0),
    weight_bounds=(-30.0, 30.0),
    rest_output=0.0,
    step=neat_sigmoid_step,
    n_state=0,
)
"""neat-python's recurrent node as a torchgrow neuron model (used by the adapter only, not registered)."""

TONIC_SADM = NeuronModel(
    name="neat_sadm",
    params=(*SADM.params, ParamSpec("tonic", init=(-10.0, 10.0), bounds=(-1e4, 1e4))),
    weight_init=SADM.weight_init,
    weight_bounds=SADM.weight_bounds,
    rest_output=SADM.rest_output,
    step=tonic_sadm_step,
    n_state=SADM.n_state,
)
"""SADM with the tonic input's drive as a parameter (used by the adapter only, not registered)."""

SADM_GENES = {"T": "threshold", "P": "feedback", "alpha": "leak"}
"""SADM parameter -> its NEAT node gene (configparser lower-cases option names, so no 'T')."""
SADM_SCALE = {SADM_GENES[s.name]: (s.init[1] - s.init[0]) / 2 for s in SADM.params}
"""Half-width of each SADM parameter's initial range: the unit of the node genes' compatibility distance."""


@dataclass(frozen=True)
class Units:
    """A unit kind: its NEAT genome class, its gene config lines, its neuron model and its decoder."""

    name: str
    genome_type: type
    node_genes: str
    weight_genes: str
    model: NeuronModel
    dtype: torch.dtype
    to_candidates: Callable[..., Candidates]


def _float_genes(name: str, lo: float, hi: float, init: tuple[float, float], power: float, rate: float = 0.7) -> str:
    """Config lines of a float gene drawn uniformly from ``init`` and kept in [lo, hi]."""
    mean, stdev = (init[0] + init[1]) / 2, (init[1] - init[0]) / 4  # neat's uniform init: mean -+ 2 stdev
    return "\n".join(
        [
            f"{name}_init_mean = {mean!r}",
            f"{name}_init_stdev = {stdev!r}",
            f"{name}_init_type = uniform",
            f"{name}_min_value = {lo!r}",
            f"{name}_max_value = {hi!r}",
            f"{name}_mutate_power = {power!r}",
            f"{name}_mutate_rate = {rate!r}",
            f"{name}_replace_rate = 0.1",
        ]
    )


SIGMOID_NODE_GENES = """activation_default = sigmoid
activation_mutate_rate = 0.0
activation_options = sigmoid
aggregation_default = sum
aggregation_mutate_rate = 0.0
aggregation_options = sum
bias_init_mean = 0.0
bias_init_stdev = 1.0
bias_init_type = gaussian
bias_max_value = 30.0
bias_min_value = -30.0
bias_mutate_power = 0.5
bias_mutate_rate = 0.7
bias_replace_rate = 0.1
response_init_mean = 1.0
response_init_stdev = 0.0
response_init_type = gaussian
response_max_value = 30.0
response_min_value = -30.0
response_mutate_power = 0.0
response_mutate_rate = 0.0
response_replace_rate = 0.0"""

SIGMOID_WEIGHT_GENES = """weight_init_mean = 0.0
weight_init_stdev = 1.0
weight_init_type = gaussian
weight_max_value = 30.0
weight_min_value = -30.0
weight_mutate_power = 0.5
weight_mutate_rate = 0.8
weight_replace_rate = 0.1"""


def _orders(genomes: list[Any], n_out: int) -> tuple[list[dict[int, int]], int]:
    """Each genome's node key -> neuron index (outputs first, then hidden nodes by key) and the widest network."""
    orders = []
    for g in genomes:
        hidden = sorted(k for k in g.nodes if k >= n_out)
        orders.append({**{k: k for k in range(n_out)}, **{k: n_out + i for i, k in enumerate(hidden)}})
    return orders, max([n_out, *(len(o) for o in orders)])


def _connections(g: Any, config: Any, *, expressed_only: bool):
    """The enabled connections of ``g`` (with ``expressed_only``, those neat.nn.RecurrentNetwork expresses)."""
    from neat.graphs import required_for_output

    gc = config.genome_config
    required = required_for_output(gc.input_keys, gc.output_keys, g.connections) if expressed_only else None
    for cg in g.connections.values():
        i, o = cg.key
        if cg.enabled and (required is None or o in required or i in required):
            yield i, o, cg.weight


def _wire(genomes: list[Any], config: Any, *, expressed_only: bool):
    """Dense weights (P, N, N), (P, N, S), tonic drive (P, N), incoming-connection flags (P, N), node orders."""
    gc = config.genome_config
    n_out, n_sensors, tonic_key = gc.num_outputs, gc.num_inputs - 1, -gc.num_inputs
    orders, n = _orders(genomes, n_out)
    p = len(genomes)
    w_n, w_s = np.zeros((p, n, n)), np.zeros((p, n, n_sensors))
    tonic, live = np.zeros((p, n)), np.zeros((p, n))
    for c, (g, index) in enumerate(zip(genomes, orders, strict=True)):
        for i, o, w in _connections(g, config, expressed_only=expressed_only):
            row = index[o]
            live[c, row] = 1.0
            if i == tonic_key:
                tonic[c, row] += w
            elif i < 0:
                w_s[c, row, -i - 1] += w
            else:
                w_n[c, row, index[i]] += w
    return w_n, w_s, tonic, live, orders, n


def _node_values(genomes: list[Any], orders: list[dict[int, int]], n: int, attrs: list[str]) -> list[np.ndarray]:
    values = [np.zeros((len(genomes), n)) for _ in attrs]
    for c, (g, index) in enumerate(zip(genomes, orders, strict=True)):
        for key, node in g.nodes.items():
            for v, attr in zip(values, attrs, strict=True):
                v[c, index[key]] = getattr(node, attr)
    return values


def _candidates(w_s, w_n, params, n_out: int, dtype: torch.dtype, device) -> Candidates:
    def put(a: np.ndarray) -> torch.Tensor:
        return torch.from_numpy(a).to(device=device, dtype=dtype)

    return Candidates(put(w_s), put(w_n), {k: put(v) for k, v in params.items()}, list(range(n_out)))


def sigmoid_candidates(
    genomes: list[Any], config: Any, *, dtype: torch.dtype = torch.float64, device: torch.device | str = "cpu"
) -> Candidates:
    """NEAT genomes as dense networks of neat-python's sigmoid nodes (``neat.nn.RecurrentNetwork.create``'s rules)."""
    w_n, w_s, tonic, live, orders, n = _wire(genomes, config, expressed_only=True)
    bias, response = _node_values(genomes, orders, n, ["bias", "response"])
    params = {"offset": 5.0 * (bias + response * tonic), "gain": 5.0 * response, "live": live}
    return _candidates(w_s, w_n, params, config.genome_config.num_outputs, dtype, device)


def sadm_candidates(
    genomes: list[Any], config: Any, *, dtype: torch.dtype = torch.float32, device: torch.device | str = "cpu"
) -> Candidates:
    """NEAT genomes as dense networks of SADM neurons (every enabled connection, every node evaluated)."""
    w_n, w_s, tonic, _, orders, n = _wire(genomes, config, expressed_only=False)
    values = _node_values(genomes, orders, n, [SADM_GENES[s.name] for s in SADM.params])
    params = {s.name: v for s, v in zip(SADM.params, values, strict=True)}
    params["tonic"] = tonic
    return _candidates(w_s, w_n, params, config.genome_config.num_outputs, dtype, device)


@cache
def _sadm_genome_type() -> type:
    """A neat-python genome whose node genes are SADM's threshold, feedback and leak."""
    from neat.attributes import FloatAttribute
    from neat.genes import DefaultConnectionGene, DefaultNodeGene
    from neat.genome import DefaultGenome, DefaultGenomeConfig

    class SADMNodeGene(DefaultNodeGene):
        """A node gene holding an SADM neuron's parameters (5.2)."""

        _gene_attributes = [FloatAttribute(SADM_GENES[s.name]) for s in SADM.params]

        def distance(self, other: Any, config: Any) -> float:
            """Parameter differences in units of each initial range's half-width (like NEAT's bias scale)."""
            d = sum(abs(getattr(self, a) - getattr(other, a)) / w for a, w in SADM_SCALE.items())
            return d * config.compatibility_weight_coefficient

    class SADMGenome(DefaultGenome):
        """NEAT's genome with SADM node genes."""

        @classmethod
        def parse_config(cls, param_dict: dict) -> Any:
            param_dict["node_gene_type"] = SADMNodeGene
            param_dict["connection_gene_type"] = DefaultConnectionGene
            return DefaultGenomeConfig(param_dict, cls.__name__)

    return SADMGenome


def units(name: str) -> Units:
    """The unit kind ``name`` (``sigmoid`` or ``sadm``)."""
    if name == "sigmoid":
        import neat

        return Units(
            "sigmoid",
            neat.DefaultGenome,
            SIGMOID_NODE_GENES,
            SIGMOID_WEIGHT_GENES,
            NEAT_SIGMOID,
            torch.float64,
            sigmoid_candidates,
        )
    if name == "sadm":
        node = "\n".join(
            _float_genes(SADM_GENES[s.name], s.bounds[0], s.high, s.init, 0.05 * (s.high - s.bounds[0]))
            for s in SADM.params
        )
        wl, wh = SADM.weight_bounds
        weight = _float_genes("weight", wl, wh, SADM.weight_init, 0.5, rate=0.8)
        return Units("sadm", _sadm_genome_type(), node, weight, TONIC_SADM, torch.float32, sadm_candidates)
    raise ValueError(f"unknown NEAT unit kind {name!r}; expected sigmoid or sadm")
