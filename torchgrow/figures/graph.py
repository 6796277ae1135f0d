"""The connection graph of a grown network, its modules coloured (Fig. 6-11, 6.2)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import matplotlib.pyplot as plt
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Circle, FancyArrowPatch, Patch, Rectangle

from torchgrow.figures.legs import LEG_NAMES
from torchgrow.network.modular import ModularNetwork
from torchgrow.network.tables import connections, module_colour


def _graph_layout(network: ModularNetwork) -> tuple[dict[str, tuple[float, float]], float]:
    """Node positions: module 1 (the output module, next to the body) at the bottom, later modules above."""
    pos: dict[str, tuple[float, float]] = {}
    for k, m in enumerate(network.growth_modules):
        for i in range(m.size):
            pos[f"n{m.start + i}"] = (1.2 * (i - (m.size - 1) / 2), 1.6 * k)
    top = 1.6 * len(network.growth_modules)
    for s in range(network.n_sensors):
        pos[f"s{s}"] = (1.2 * (s - (network.n_sensors - 1) / 2), top)
    for a in range(len(network.outputs)):
        pos[f"a{a}"] = (1.6 * (a - (len(network.outputs) - 1) / 2), -1.2)
    return pos, 0.3


def _arrow(ax: Axes, a: tuple[float, float], b: tuple[float, float], r: float, **style: Any) -> None:
    """One connection from node ``a`` to node ``b`` (radius ``r``); a neuron's connection to itself is a loop."""
    (x0, y0), (x1, y1) = a, b
    if a == b:  # a neuron's connection to itself: a small loop above it
        ax.add_patch(
            FancyArrowPatch(
                (x0 - 0.5 * r, y0 + 0.85 * r), (x0 + 0.5 * r, y0 + 0.85 * r), connectionstyle="arc3,rad=-1.8", **style
            )
        )
        return
    d = max(((x1 - x0) ** 2 + (y1 - y0) ** 2) ** 0.5, 1e-9)
    ux, uy = (x1 - x0) / d, (y1 - y0) / d
    start, end = (x0 + r * ux, y0 + r * uy), (x1 - r * ux, y1 - r * uy)
    ax.add_patch(FancyArrowPatch(start, end, connectionstyle="arc3,rad=0.2", **style))


def network_graph_figure(
    network: ModularNetwork, *, title: str = "", labels: Sequence[str] | None = None, first_id: int = 0
) -> Figure:
    """The connection graph of a grown network with its modules coloured, like Fig. 6-11 (6.2).

    Module 1 sits at the bottom next to the actuators it drives, later modules
    above it; each arrow is a connection that is on, coloured by the module whose
    evolution made it (thick: a later module driving an earlier neuron).
    ``labels`` name the actuators (default: the biped's legs for two outputs,
    else ``actuator k``); ``first_id`` is the first neuron id shown (the thesis: 1).
    """
    pos, r = _graph_layout(network)
    xs = [p[0] for p in pos.values()] or [0.0]
    ys = [p[1] for p in pos.values()] or [0.0]
    xlim, ylim = (min(xs) - 1.0, max(xs) + 3.2), (min(ys) - 0.6, max(ys) + 0.9)
    scale = min(1.0, 12 / (xlim[1] - xlim[0]), 11 / (ylim[1] - ylim[0]))
    size = (scale * (xlim[1] - xlim[0]) + 0.3, scale * (ylim[1] - ylim[0]) + 0.6)
    fig, ax = plt.subplots(figsize=size, dpi=100)
    for c in connections(network):
        src = pos[f"s{c.source}" if c.sensor else f"n{c.source}"]
        style = {"arrowstyle": "-|>", "mutation_scale": 9, "color": module_colour(c.module), "alpha": 0.75}
        _arrow(ax, src, pos[f"n{c.target}"], r, lw=2.0 if c.later else 0.9, **style)
    joints = len(network.outputs)
    names = list(labels or (LEG_NAMES[2] if joints == 2 else [f"actuator {a}" for a in range(joints)]))
    for a, o in enumerate(network.outputs):
        (x0, y0), (x1, y1) = pos[f"n{o}"], pos[f"a{a}"]
        ax.annotate("", (x1, y1 + 0.25), (x0, y0 - r), arrowprops={"arrowstyle": "-|>", "ls": "--", "color": "black"})
        ax.text(x1, y1, names[a], ha="center", va="top", fontsize=9)
    outputs = set(network.outputs)
    for k, m in enumerate(network.growth_modules):
        for i in range(m.start, m.end):
            x, y = pos[f"n{i}"]
            ax.add_patch(Circle((x, y), r, color=module_colour(k + 1), ec="black", lw=2.2 if i in outputs else 0.6))
            ax.text(x, y, str(i + first_id), ha="center", va="center", color="white", fontsize=9, weight="bold")
    for s in range(network.n_sensors):
        x, y = pos[f"s{s}"]
        ax.add_patch(Rectangle((x - r, y - r), 2 * r, 2 * r, color="#555555"))
        ax.text(x, y, f"s{s + first_id}", ha="center", va="center", color="white", fontsize=8)
    handles = [
        Patch(color=module_colour(k + 1), label=f"module {k + 1} ({m.size})")
        for k, m in enumerate(network.growth_modules)
    ]
    handles.append(Patch(color="white", label="thick arrow: from a later module"))
    ax.legend(handles=handles, loc="upper right", fontsize=8, frameon=False)
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_aspect("equal")
    ax.axis("off")
    ax.set_title(title or f"neuron ids from {first_id}; {network.n_connections()} connections on", fontsize=10)
    fig.tight_layout()
    return fig
