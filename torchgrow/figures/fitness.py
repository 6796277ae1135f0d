"""Fitness curves: best fitness after each module (Figs. 6-3 d, 6-10 d) and across a multirun's sweep (6.3-6.5)."""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib.pyplot as plt
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator


def fitness_per_module_figure(
    sizes: Sequence[int],
    fitness: Sequence[float],
    *,
    max_fitness: float | None = None,
    kept: Sequence[bool] | None = None,
    name: str = "fitness",
) -> Figure:
    """Best fitness after each module, labelled with the module plan x:y:z (Figs. 6-3 d, 6-10 d).

    ``kept`` marks modules that were frozen in; a discarded one (front placement,
    below the network's best) is drawn as a hollow point. ``name``: what the body's fitness is
    (``bodies.present.fitness_name``: a legged body's distance, a Gymnasium env's return).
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
    ax.set_ylabel("best fitness" if name == "fitness" else f"best fitness ({name})")
    ax.legend(fontsize=8, loc="lower right")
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
