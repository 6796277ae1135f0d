"""Inspection of a grown network: the thesis' module and connection tables and a graph export (thesis 6.2).

Section 6.2 describes a grown controller by two tables: Table 1 lists each
module's number and the ids of its neurons, Table 2 lists for every neuron the
neurons it receives a connection *from*.  ``module_table``, ``parameter_table``
and ``connection_table`` print the same layout as plain text; ``to_dot`` writes
the connection graph (modules as coloured clusters, like Fig. 6-11) for Graphviz.

Neuron ids are those of the network file, numbered from 0 in order of addition;
the thesis numbers from 1 (pass ``first_id=1`` to print its numbering).  Only
connections whose status gene is on are listed: a connection that is off
contributes nothing.  Sources are neurons (their id) or sensors (``sK``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from torchgrow.network.modular import ModularNetwork

MODULE_COLOURS = (
    "#1f77b4",
    "#ff7f0e",
    "#2ca02c",
    "#d62728",
    "#9467bd",
    "#8c564b",
    "#e377c2",
    "#7f7f7f",
    "#bcbd22",
    "#17becf",
)
"""One colour per module (matplotlib's tab10), shared by the DOT export and the graph figure."""


@dataclass(frozen=True)
class Connection:
    """One connection that is on: ``source`` (neuron id, or sensor index) into neuron ``target``.

    ``module`` is the number (from 1) of the module whose evolution made the
    connection; ``later`` is true when that module is newer than the target's
    (a newer module driving an earlier neuron, shown in bold in the thesis' Table 2).
    """

    target: int
    source: int
    sensor: bool
    weight: float
    module: int
    later: bool


def module_colour(module: int) -> str:
    """The colour of module number ``module`` (from 1)."""
    return MODULE_COLOURS[(module - 1) % len(MODULE_COLOURS)]


def module_of(network: ModularNetwork) -> list[int]:
    """The module number (from 1) of every neuron, in neuron order (Table 1 of 6.2)."""
    return [k + 1 for k, m in enumerate(network.growth_modules) for _ in range(m.size)]


def connections(network: ModularNetwork) -> list[Connection]:
    """Every connection that is on, sorted by target then source (sensors first), thesis Table 2."""
    owner = module_of(network)
    found: list[Connection] = []
    for k, m in enumerate(network.growth_modules):
        number = k + 1
        w_in, on_in = m.w_in.tolist(), (m.status_in & m.permit_in).tolist()
        for i, row in enumerate(on_in):
            for j, on in enumerate(row):
                if on:
                    sensor = j < m.n_sensors
                    source = j if sensor else j - m.n_sensors
                    found.append(Connection(m.start + i, source, sensor, w_in[i][j], number, False))
        w_out, on_out = m.w_out.tolist(), (m.status_out & m.permit_out).tolist()
        for i, row in enumerate(on_out):
            for j, on in enumerate(row):
                if on:
                    found.append(Connection(i, m.start + j, False, w_out[i][j], number, number > owner[i]))
    return sorted(found, key=lambda c: (c.target, not c.sensor, c.source))


def _render(headers: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    widths = [max(len(h), *(len(r[c]) for r in rows)) if rows else len(h) for c, h in enumerate(headers)]
    lines = ["  ".join(h.ljust(w) for h, w in zip(headers, widths, strict=True)).rstrip()]
    lines.append("  ".join("-" * w for w in widths))
    lines += ["  ".join(v.ljust(w) for v, w in zip(r, widths, strict=True)).rstrip() for r in rows]
    return "\n".join(lines)


def _ids(values: Sequence[int], first_id: int) -> str:
    return ", ".join(str(v + first_id) for v in values)


def _number(value: float) -> str:
    """The shortest text that reads back as the same float32 (so 0.99999994 never shows as 1)."""
    return np.format_float_positional(np.float32(value + 0.0), unique=True, trim="-")


def module_table(network: ModularNetwork, *, first_id: int = 0) -> str:
    """Table 1 of 6.2: module number, its neuron ids and neuron model, one row per module."""
    rows = [
        [str(k + 1), _ids(range(m.start, m.end), first_id), m.neuron, str(m.size)]
        for k, m in enumerate(network.growth_modules)
    ]
    return "Table 1  Module number and neuron ids\n" + _render(
        ["Module number", "Neuron ids", "Neuron model", "Neurons"], rows
    )


def parameter_table(network: ModularNetwork, *, first_id: int = 0) -> str:
    """Every neuron's evolved parameters (the neuron model's, thesis 5.2), with its module number."""
    names = [spec.name for spec in network.model.params]
    rows = []
    for k, m in enumerate(network.growth_modules):
        params = {name: v.tolist() for name, v in m.params().items()}
        for i in range(m.size):
            rows.append([str(m.start + i + first_id), str(k + 1), *(_number(params[n][i]) for n in names)])
    title = f"Neuron parameters ({network.neuron}: {', '.join(names) or 'no parameters, only weights evolve'})"
    return title + "\n" + _render(["Neuron id", "Module", *names], rows)


def connection_table(network: ModularNetwork, *, first_id: int = 0, weights: bool = False) -> str:
    """Table 2 of 6.2: for every neuron, the neuron (and sensor) ids it has a connection from.

    A ``*`` marks a connection evolved with a later module than the neuron's own
    (the thesis' bold entries); ``weights`` adds each connection's weight.
    """
    by_target: dict[int, list[Connection]] = {i: [] for i in range(network.n_neurons)}
    for c in connections(network):
        by_target[c.target].append(c)
    owner = module_of(network)

    def entry(c: Connection) -> str:
        name = f"s{c.source + first_id}" if c.sensor else str(c.source + first_id)
        mark = "*" if c.later else ""
        return f"{name}{mark} ({c.weight:+.3f})" if weights else f"{name}{mark}"

    rows = [
        [str(i + first_id), str(owner[i]), ", ".join(entry(c) for c in by_target[i]) or "-"]
        for i in range(network.n_neurons)
    ]
    table = _render(["Neuron id", "Module", "Connections from neuron ids"], rows)
    note = "* evolved with a later module than the neuron's own (bold in the thesis' Table 2)"
    if network.n_sensors:
        note += f"; sK is sensor K (sensors numbered from {first_id})"
    return "Table 2  Evolved connections to neurons (status on)\n" + table + "\n" + note


def describe(network: ModularNetwork, *, first_id: int = 0) -> str:
    """A one-paragraph header: neuron model, modules, neurons, connections, sensors and outputs."""
    plan = ":".join(map(str, network.module_sizes)) or "-"
    outs = ", ".join(f"actuator {a} <- neuron {o + first_id}" for a, o in enumerate(network.outputs)) or "none"
    return (
        f"{len(network.growth_modules)} modules ({plan}), {network.n_neurons} neurons, "
        f"{network.n_connections()} connections on, {network.n_sensors} sensors, neuron model {network.neuron}\n"
        f"outputs: {outs}\n"
        f"neuron ids numbered from {first_id}"
        + (" as in the network file (the thesis numbers from 1)" if first_id == 0 else " as in the thesis")
    )


def report(network: ModularNetwork, *, first_id: int = 0, weights: bool = False) -> str:
    """The header, Table 1, the parameter table and Table 2 of a network, as printed by ``scripts/tables.py``."""
    parts = [
        describe(network, first_id=first_id),
        module_table(network, first_id=first_id),
        parameter_table(network, first_id=first_id),
        connection_table(network, first_id=first_id, weights=weights),
    ]
    return "\n\n".join(parts) + "\n"


def to_dot(network: ModularNetwork, *, first_id: int = 0, name: str = "network") -> str:
    """The connection graph in Graphviz DOT: one coloured cluster per module, outputs doubled (Fig. 6-11)."""
    lines = [f'digraph "{name}" {{', '  node [shape=circle, style=filled, fontcolor="white"];']
    for s in range(network.n_sensors):
        lines.append(f'  s{s} [label="s{s + first_id}", shape=box, fillcolor="#555555"];')
    outputs = set(network.outputs)
    for k, m in enumerate(network.growth_modules):
        colour = module_colour(k + 1)
        lines.append(f"  subgraph cluster_{k + 1} {{")
        lines.append(f'    label="module {k + 1}"; color="{colour}";')
        for i in range(m.start, m.end):
            shape = ", shape=doublecircle" if i in outputs else ""
            lines.append(f'    n{i} [label="{i + first_id}", fillcolor="{colour}"{shape}];')
        lines.append("  }")
    for a, o in enumerate(network.outputs):
        lines.append(f'  a{a} [label="actuator {a}", shape=plaintext, style="", fontcolor="black"];')
        lines.append(f"  n{o} -> a{a} [style=dashed];")
    for c in connections(network):
        src = f"s{c.source}" if c.sensor else f"n{c.source}"
        style = ", penwidth=2" if c.later else ""
        lines.append(f'  {src} -> n{c.target} [label="{c.weight:+.2f}", color="{module_colour(c.module)}"{style}];')
    lines.append("}")
    return "\n".join(lines) + "\n"
