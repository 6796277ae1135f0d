"""Figures drawn like the thesis': leg positions over time (Figs. 6-3 to 6-18) and
fitness against modules (Figs. 6-3 d, 6-10 d)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import torch  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

LEG_NAMES = {2: ("left leg", "right leg"), 4: ("front left", "front right", "rear left", "rear right")}


def leg_trace_figure(
    positions: torch.Tensor,
    *,
    contact: tuple[int, int] | None = None,
    full_range: int | None = None,
    title: str = "",
    labels: Sequence[str] | None = None,
) -> Figure:
    """Leg position against time step, one line per leg, ground-contact band shaded.

    ``positions`` is (T, J) for one network; position 0 is fully forward.
    """
    pos = positions.detach().cpu().float()
    steps, joints = pos.shape
    labels = list(labels or LEG_NAMES.get(joints, [f"leg {j + 1}" for j in range(joints)]))
    fig, ax = plt.subplots(figsize=(8, 3.2), dpi=100)
    if contact is not None:
        ax.axhspan(contact[0], contact[1], color="tab:green", alpha=0.12, label="ground contact")
    t = torch.arange(1, steps + 1)
    for j in range(joints):
        ax.plot(t, pos[:, j], lw=1.2, label=labels[j])
    ax.set_xlabel("time step")
    ax.set_ylabel("leg position")
    if full_range is not None:
        ax.set_ylim(-2, full_range + 2)
    ax.set_xlim(0, steps)
    ax.set_title(title, fontsize=10)
    ax.legend(loc="upper right", fontsize=8, ncol=joints + 1)
    fig.tight_layout()
    return fig


def fitness_per_module_figure(sizes: Sequence[int], fitness: Sequence[float], *, max_fitness: float) -> Figure:
    """Best fitness after each module, labelled with the module plan (x:y:z)."""
    fig, ax = plt.subplots(figsize=(5, 3.2), dpi=100)
    x = list(range(1, len(fitness) + 1))
    ax.plot(x, fitness, marker="o")
    ax.axhline(max_fitness, color="grey", ls="--", lw=1, label=f"maximum {max_fitness:g}")
    ax.set_xticks(x, [":".join(map(str, sizes[:i])) for i in x], fontsize=8)
    ax.set_xlabel("modules")
    ax.set_ylabel("best fitness (distance)")
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    return fig


def save_figure(fig: Figure, path: str | Path) -> Path:
    """Write ``fig`` as a PNG and close it."""
    path = Path(path)
    fig.savefig(path)
    plt.close(fig)
    return path
