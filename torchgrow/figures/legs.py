"""Leg positions against time: one candidate's leg trace (Figs. 6-3 to 6-18) and the per-pattern panels (Fig. 7-12)."""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib.pyplot as plt
import torch
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator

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


def _zoom_panel(
    ax: Axes,
    inset: Axes,
    pos: torch.Tensor,
    styles: list[tuple[str, str]],
    contact: tuple[int, int] | None,
    zoom: int,
) -> None:
    """The last ``zoom`` steps of the trace drawn again on ``inset``, scaled to their own range (issue 15).

    The zoomed steps are shaded grey on the main axes ``ax``.
    """
    steps, joints = pos.shape
    t = torch.arange(1, steps + 1)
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
        _zoom_panel(ax, inset, pos, styles, contact, zoom)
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
