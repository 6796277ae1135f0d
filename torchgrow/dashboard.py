"""TensorBoard dashboard of a growth run: namespaced scalars, the config, figures.

Tags (CleanRL style): ``fitness/best`` and ``fitness/mean`` per generation,
``perf/evals_per_s`` per generation, ``fitness/module_best``, ``network/neurons``
and ``network/connections`` per module, the config as a text table, and the leg
trace of the best network at the end of every module as an image.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import torch
from matplotlib.figure import Figure
from torch.utils.tensorboard import SummaryWriter

from torchgrow.es import ESState
from torchgrow.growth import ModuleRecord
from torchgrow.network import ModularNetwork


def _table(flat: dict[str, Any]) -> str:
    rows = "\n".join(f"| {k} | {v} |" for k, v in flat.items())
    return "| key | value |\n|---|---|\n" + rows


def _flatten(cfg: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in cfg.items():
        if isinstance(v, dict):
            out.update(_flatten(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = v
    return out


class Dashboard:
    """Writes a run's TensorBoard events (thesis figures as a live dashboard)."""

    def __init__(self, log_dir: str | Path, config: dict[str, Any]) -> None:
        self.writer = SummaryWriter(log_dir=str(log_dir))
        self.writer.add_text("config", _table(_flatten(config)), 0)

    def generation(
        self, step: int, _module_gen: int, state: ESState, fitness: torch.Tensor, evals_per_s: float
    ) -> None:
        """Log one generation's best and mean fitness and the evaluation rate."""
        self.writer.add_scalar("fitness/best", state.best_fitness, step)
        self.writer.add_scalar("fitness/mean", float(fitness.mean()), step)
        self.writer.add_scalar("perf/evals_per_s", evals_per_s, step)

    def module(self, record: ModuleRecord, network: ModularNetwork, figure: Figure | None = None) -> None:
        """Log the best fitness and network size after a module, and its leg trace."""
        self.writer.add_scalar("fitness/module_best", record.best_fitness, record.index)
        self.writer.add_scalar("network/neurons", network.n_neurons, record.index)
        self.writer.add_scalar("network/connections", network.n_connections(), record.index)
        if figure is not None:
            self.writer.add_figure("legs/best", figure, record.index)

    def close(self) -> None:
        """Flush and close the event file."""
        self.writer.close()
