"""A hand-built network with the connections of the thesis' Table 2 of 6.2 (modules 2:2:3, 7 neurons).

The thesis numbers neurons from 1; the network (like every network file) numbers
them from 0.  Parameters and weights are arbitrary but fixed, so the inspect
output is a stable golden text.
"""

from __future__ import annotations

import torch

from torchgrow.network.modular import ModularNetwork
from torchgrow.network.module import GrowthModule

SIZES = (2, 2, 3)

TABLE_1 = {1: [1, 2], 2: [3, 4], 3: [5, 6, 7]}
"""Table 1 of 6.2: module number -> neuron ids (from 1)."""

TABLE_2 = {
    1: [2, 4, 5, 7],
    2: [1, 2, 3, 5, 7],
    3: [2, 4, 5, 6, 7],
    4: [1, 3, 4],
    5: [1, 2, 4, 7],
    6: [1, 2, 4],
    7: [1, 2, 3, 4, 5, 6, 7],
}
"""Table 2 of 6.2: neuron id -> the neuron ids it has a connection from (ids from 1)."""


def _weight(target: int, source: int) -> float:
    return round(0.25 * (target - source) + 0.125, 3)


def thesis_network(sizes: tuple[int, ...] = SIZES, table: dict[int, list[int]] | None = None) -> ModularNetwork:
    """The network of Tables 1 and 2 (free placement: every connection permitted), SADM neurons."""
    table = TABLE_2 if table is None else table
    edges = {(t - 1, s - 1) for t, sources in table.items() for s in sources}
    network = ModularNetwork(neuron="sadm", n_sensors=0)
    start = 0
    for size in sizes:
        end = start + size
        w_in = torch.tensor([[_weight(start + i, j) for j in range(end)] for i in range(size)])
        on_in = torch.tensor([[(start + i, j) in edges for j in range(end)] for i in range(size)], dtype=torch.bool)
        w_out = torch.tensor([[_weight(i, start + j) for j in range(size)] for i in range(start)]).reshape(start, size)
        on_out = torch.tensor(
            [[(i, start + j) in edges for j in range(size)] for i in range(start)], dtype=torch.bool
        ).reshape(start, size)
        ids = torch.arange(start, end, dtype=torch.float32)
        module = GrowthModule(
            neuron="sadm",
            start=start,
            n_sensors=0,
            params={"T": -1.0 + 0.25 * ids, "P": 0.5 - 0.125 * ids, "alpha": 0.1 * (ids + 1)},
            w_in=w_in,
            status_in=on_in,
            permit_in=torch.ones(size, end, dtype=torch.bool),
            w_out=w_out,
            status_out=on_out,
            permit_out=torch.ones(start, size, dtype=torch.bool),
        )
        network.add_module(module.freeze(), outputs=[0, 1])
        start = end
    return network
