"""Figures drawn like the thesis': leg positions over time (Figs. 6-3 to 6-18),
fitness against modules (Figs. 6-3 d, 6-10 d) and the connection graph (Fig. 6-11)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import torch  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.patches import Circle, FancyArrowPatch, Patch, Rectangle  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

from torchgrow.bodies.base import Body  # noqa: E402
from torchgrow.inspection import connections, module_colour  # noqa: E402
from torchgrow.network import ModularNetwork  # noqa: E402

LEG_NAMES = {2: ("left leg", "right leg"), 4: ("front left", "front right", "rear left", "rear right")}


ZOOM = 40
"""Steps shown in a leg trace's zoom panel: enough to see a one-position alternation (issue 15)."""

_STYLES = ("-", "--", ":", "-.")


def _leg_styles(joints: int, groups: Sequence[Sequence[int]] | None) -> list[tuple[str, str]]:
    """(colour, line style) per leg: one colour per gait group, the legs of a group told apart by line style."""
    if not groups:
        return [(f"C{j}", "-") for j in range(joints)]
    styles = [(f"C{joints + j}", "-") for j in range(joints)]  # a leg of no group: a colour of its own
    for k, members in enumerate(groups):
        for i, j in enumerate(members):
            styles[j] = (f"C{k}", _STYLES[i % len(_STYLES)])
    return styles


def leg_trace_figure(
    positions: torch.Tensor,
    *,
    contact: tuple[int, int] | None = None,
    full_range: int | None = None,
    title: str = "",
    labels: Sequence[str] | None = None,
    groups: Sequence[Sequence[int]] | None = None,
    group_names: Sequence[str] | None = None,
    zoom: int | None = ZOOM,
) -> Figure:
    """Leg position against time step, one line per leg, ground-contact band shaded (Figs. 6-3 to 6-18, 5.4).

    ``positions`` is (T, J) for one network; position 0 is fully forward.
    ``groups`` (lists of leg indices) colours the legs by gait group, the legs
    of a group in one colour with their own line styles, and ``group_names``
    name them in the legend's title.  ``zoom`` steps (default 40) of the end of
    the trace are drawn again in a panel beside it, scaled to their own range,
    so that a one-position alternation shows; None or a trace no longer than
    ``zoom`` draws none.  The main axes are ``fig.axes[0]``, the zoom ``fig.axes[1]``.
    """
    pos = positions.detach().cpu().float()
    steps, joints = pos.shape
    labels = list(labels or LEG_NAMES.get(joints, [f"leg {j + 1}" for j in range(joints)]))
    styles = _leg_styles(joints, groups)
    zoomed = zoom is not None and 0 < zoom < steps
    if zoomed:
        fig, (ax, inset) = plt.subplots(1, 2, figsize=(10.5, 3.2), dpi=100, width_ratios=(3, 1))
    else:
        fig, ax = plt.subplots(figsize=(8, 3.2), dpi=100)
    if contact is not None:
        ax.axhspan(contact[0], contact[1], color="tab:green", alpha=0.12, label="ground contact")
    t = torch.arange(1, steps + 1)
    for j in range(joints):
        colour, style = styles[j]
        ax.plot(t, pos[:, j], lw=1.2, color=colour, ls=style, label=labels[j])
    ax.set_xlabel("time step")
    ax.set_ylabel("leg position")
    if full_range is not None:
        ax.set_ylim(-2, full_range + 2)
    ax.set_xlim(0, steps)
    ax.set_title(title, fontsize=10)
    legend_title = "gait groups: " + " | ".join(group_names) if group_names else None
    ax.legend(loc="upper right", fontsize=8, ncol=joints + 1, title=legend_title, title_fontsize=8)
    if zoomed:
        first = steps - zoom
        window = pos[first:]
        lo, hi = float(window.min()), float(window.max())
        if contact is not None:
            inset.axhspan(contact[0], contact[1], color="tab:green", alpha=0.12)
        for j in range(joints):
            colour, style = styles[j]
            inset.step(t[first:], window[:, j], where="post", lw=1.2, color=colour, ls=style)
        inset.set_xlim(first + 1, steps)
        inset.set_ylim(lo - 1.5, hi + 1.5)
        inset.yaxis.set_major_locator(MaxNLocator(integer=True))
        inset.set_title(f"zoom: steps {first + 1}-{steps}", fontsize=9)
        inset.set_xlabel("time step")
        ax.axvspan(first + 1, steps, color="grey", alpha=0.15, lw=0)
    fig.tight_layout()
    return fig


def body_legs_figure(body: Body, positions: torch.Tensor, *, title: str = "") -> Figure:
    """The body's own figure of one candidate (``Body.figure``), or ``leg_trace_figure`` with its band (5.4).

    The traces are named by the body's legs and coloured by its gait groups (``Body.groups``).
    """
    own = body.figure(positions, title=title)
    if own is not None:
        return own
    legs = list(body.legs)
    named = len(legs) == positions.shape[-1]
    labels = [f"{leg} leg" for leg in legs] if named else None
    groups, names = None, None
    if named and body.groups and all(leg in legs for group in body.groups for leg in group):
        groups = [[legs.index(leg) for leg in group] for group in body.groups]
        names = ["+".join(group) for group in body.groups]
    return leg_trace_figure(
        positions,
        contact=body.leg_range(),
        full_range=body.full_range(),
        title=title,
        labels=labels,
        groups=groups,
        group_names=names,
    )


def fitness_per_module_figure(
    sizes: Sequence[int],
    fitness: Sequence[float],
    *,
    max_fitness: float | None = None,
    kept: Sequence[bool] | None = None,
) -> Figure:
    """Best fitness after each module, labelled with the module plan x:y:z (Figs. 6-3 d, 6-10 d).

    ``kept`` marks modules that were frozen in; a discarded one (front placement,
    below the network's best) is drawn as a hollow point.
    """
    fig, ax = plt.subplots(figsize=(5, 3.2), dpi=100)
    x = list(range(1, len(fitness) + 1))
    ax.plot(x, fitness, marker="o", color="tab:blue", label="best fitness")
    if kept is not None and not all(kept):
        lost = [i for i, k in zip(x, kept, strict=True) if not k]
        ax.plot(lost, [fitness[i - 1] for i in lost], "o", mfc="white", color="tab:blue", label="discarded module")
    if max_fitness is not None:
        ax.axhline(max_fitness, color="grey", ls="--", lw=1, label=f"maximum {max_fitness:g}")
        if min(fitness, default=0.0) >= 0:
            ax.set_ylim(0, 1.05 * max_fitness)  # the whole scale, as the thesis plots distance
    ax.set_xticks(x, [":".join(map(str, sizes[:i])) for i in x], fontsize=8)
    ax.set_xlabel("modules")
    ax.set_ylabel("best fitness (distance)")
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    return fig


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


def _arrow(ax, a: tuple[float, float], b: tuple[float, float], r: float, **style) -> None:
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


def sweep_figure(
    labels: Sequence[str],
    fitness: Sequence[float],
    neurons: Sequence[float],
    *,
    max_fitness: float | None = None,
    xlabel: str = "run",
) -> Figure:
    """Best fitness and network size against the swept values of a multirun (the comparisons of 6.3-6.5).

    ``labels`` name each run's swept values; all-numeric labels are placed on a
    numeric axis, others one per tick in the given order.
    """
    try:
        xs: list[float] = [float(v) for v in labels]
        numeric = len(labels) > 0
    except ValueError:
        xs, numeric = [float(i) for i in range(len(labels))], False
    order = sorted(range(len(labels)), key=lambda i: xs[i]) if numeric else list(range(len(labels)))
    x = [xs[i] for i in order]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(max(5.0, 0.9 * len(labels) + 2.5), 5.0), dpi=100, sharex=True)
    top.plot(x, [fitness[i] for i in order], "o-", color="tab:blue")
    if max_fitness is not None:
        top.axhline(max_fitness, color="grey", ls="--", lw=1, label=f"maximum {max_fitness:g}")
        top.legend(fontsize=8, loc="lower right")
    top.set_ylim(0, 1.08 * max_fitness if max_fitness is not None else None)
    top.set_ylabel("best fitness")
    bottom.plot(x, [neurons[i] for i in order], "s-", color="tab:orange")
    bottom.set_ylabel("neurons")
    bottom.yaxis.set_major_locator(MaxNLocator(integer=True))
    bottom.set_xlabel(xlabel)
    if not numeric:
        bottom.set_xticks(x, [labels[i] for i in order], fontsize=8, rotation=20 if len(labels) > 4 else 0)
    for ax in (top, bottom):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def gait_panels_figure(
    positions: torch.Tensor,
    names: Sequence[str],
    *,
    contact: tuple[int, int] | None = None,
    full_range: int | None = None,
    legs: Sequence[str] = (),
    title: str = "",
) -> Figure:
    """Leg positions against time, one panel per input pattern (the gaits of Fig. 7-12, 8-12).

    ``positions`` is (T, K, J) for one network: K patterns (switch positions), J legs.
    """
    pos = positions.detach().cpu().float()
    steps, k, joints = pos.shape
    fig, axes = plt.subplots(k, 1, figsize=(8, 2.4 * k + 0.4), dpi=100, sharex=True, squeeze=False)
    t = torch.arange(1, steps + 1)
    labels = [f"{leg} leg" for leg in legs] if len(legs) == joints else [f"leg {j + 1}" for j in range(joints)]
    for i in range(k):
        ax = axes[i][0]
        if contact is not None:
            ax.axhspan(contact[0], contact[1], color="tab:green", alpha=0.12, label="ground contact")
        for j in range(joints):
            ax.plot(t, pos[:, i, j], lw=1.2, label=labels[j])
        if full_range is not None:
            ax.set_ylim(-2, full_range + 2)
        ax.set_xlim(0, steps)
        ax.set_ylabel("leg position")
        ax.set_title(names[i], fontsize=9)
        ax.legend(loc="upper right", fontsize=7, ncol=joints + 1)
    axes[-1][0].set_xlabel("time step")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return fig


def relay_figure(
    fired: torch.Tensor, targets: torch.Tensor, names: Sequence[str], *, title: str = "", steps: int = 120
) -> Figure:
    """The outputs' spikes against the selected gait network's, one panel per pattern (Figs. 8-11, 8-12, 8.3).

    ``fired`` and ``targets`` are (T, K, 2) bool; the first ``steps`` steps are drawn,
    each output as a raster line, a red tick where it does not relay its target.
    """
    fired, targets = fired.detach().cpu().bool(), targets.detach().cpu().bool()
    t_max, k, outs = fired.shape
    steps = min(steps, t_max)
    fig, axes = plt.subplots(k, 1, figsize=(8, 1.6 * k + 0.8), dpi=100, sharex=True, squeeze=False)
    t = torch.arange(1, steps + 1)
    for i in range(k):
        ax = axes[i][0]
        for o in range(outs):
            base = 3 * (outs - 1 - o)
            ax.step(t, base + 1.2 * targets[:steps, i, o].float(), where="mid", color="grey", lw=2.5, alpha=0.5)
            ax.step(t, base + 1.2 * fired[:steps, i, o].float(), where="mid", color="tab:blue", lw=1)
            wrong = (fired[:steps, i, o] != targets[:steps, i, o]).nonzero().flatten()
            ax.plot(t[wrong], [base - 0.4] * len(wrong), "|", color="tab:red", ms=6)
        right = int((fired[:, i] == targets[:, i]).sum())
        ax.set_title(f"{names[i]}: {right} of {t_max * outs} relayed", fontsize=9)
        ax.set_yticks([3 * (outs - 1 - o) + 0.6 for o in range(outs)], [f"out {o}" for o in range(outs)])
    axes[-1][0].set_xlabel("time step (grey: the selected gait network, blue: the interface output)")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return fig


def vision_figure(body: object, fired: torch.Tensor, *, title: str = "") -> Figure:
    """Each visual pattern beside the leg pattern the network produced and the target (thesis Figs. 8-4, 8-8, 8-9).

    ``body`` is a ``VisionBody``; ``fired`` (K, 4) bool holds the output legs that fired
    for each of its shown patterns.  A leg square is filled when the leg fires;
    a label says whether the whole leg pattern is correct.
    """
    from torchgrow.bodies.vision import LEGS, pixel_values, sensor_order

    patterns = body.patterns[: body.shown]  # type: ignore[attr-defined]
    k = len(patterns)
    fig, axes = plt.subplots(2, k, figsize=(1.7 * k + 0.6, 3.6), dpi=100, squeeze=False)
    fired = fired.detach().cpu().bool()
    for j, pat in enumerate(patterns):
        g = len(pat.pixels)
        img = torch.ones(g, g)
        off = (5 - g) // 2
        for v, (r, q) in zip(pixel_values(pat), sensor_order()[: g * g], strict=True):
            img[r - off, q - off] = 0.0 if v > 0 else 1.0
        top = axes[0][j]
        top.imshow(img, cmap="gray", vmin=0, vmax=1)
        top.set_xticks([])
        top.set_yticks([])
        top.set_title(pat.name, fontsize=9)
        bottom = axes[1][j]
        target = [c == "1" for c in pat.legs]
        for i, leg in enumerate(LEGS):
            x, y = i % 2, 1 - i // 2
            on = bool(fired[j, i])
            colour = "tab:green" if on == target[i] else "tab:red"
            bottom.add_patch(Rectangle((x + 0.1, y + 0.1), 0.8, 0.8, fc=colour if on else "white", ec=colour, lw=2))
            bottom.text(x + 0.5, y + 0.5, leg, ha="center", va="center", fontsize=8, color="black")
        ok = bool((fired[j] == torch.tensor(target)).all())
        bottom.set_title(f"{pat.legs}: {'correct' if ok else 'wrong'}", fontsize=8, color="black" if ok else "tab:red")
        bottom.set_xlim(0, 2)
        bottom.set_ylim(0, 2)
        bottom.set_aspect("equal")
        bottom.axis("off")
    fig.suptitle(title or "visual patterns and the leg patterns produced (filled: fires)", fontsize=10)
    fig.tight_layout()
    return fig


def save_figure(fig: Figure, path: str | Path) -> Path:
    """Write ``fig`` as a PNG and close it."""
    path = Path(path)
    fig.savefig(path)
    plt.close(fig)
    return path
