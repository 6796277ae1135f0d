"""The interface network's outputs against the selected gait network's spikes (Figs. 8-11, 8-12, 8.3)."""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib.pyplot as plt
import torch
from matplotlib.figure import Figure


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
