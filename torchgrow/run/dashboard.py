"""TensorBoard dashboard of a growth run: namespaced scalars, the config, the thesis' figures (thesis 6.2-6.5).

``Dashboard`` is a growth observer: scalars against the generation (``fitness/*``,
``perf/evals_per_s``) and against the module (``network/*``, ``module/*``, ``gait/*``
where the body's report has them), one image per module (``legs/best``, drawn by the
caller's ``snapshot``; ``figures/fitness_per_module``; ``network/graph``) and the
``config`` text.  ``close(hparams, metrics)`` fills TensorBoard's hparams plugin in the
run's own event file, so that the runs of a sweep compare in one HPARAMS view
(``hparam_values``, ``key_hparams``).

Every tag and the calls: docs/dashboard.md, TensorBoard.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch
from matplotlib.figure import Figure
from torch.utils.tensorboard import SummaryWriter
from torch.utils.tensorboard.summary import hparams as hparams_summary

from torchgrow.bodies.present import fitness_name
from torchgrow.config.settings import Stage
from torchgrow.evolve.es import ESState
from torchgrow.figures import fitness_per_module_figure, network_graph_figure
from torchgrow.growth import GrowthObserver, ModuleRecord
from torchgrow.network.modular import ModularNetwork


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


def hparam_values(values: dict[str, Any]) -> dict[str, bool | int | float | str]:
    """Flatten a (nested) config to the scalar values the hparams plugin accepts.

    Nested keys are joined with dots; lists become ``2:2:3`` style strings (the
    thesis' module plan notation), ``None`` becomes ``"null"``.
    """
    out: dict[str, bool | int | float | str] = {}
    for key, value in _flatten(values).items():
        if isinstance(value, (bool, int, float, str)):
            out[key] = value
        elif value is None:
            out[key] = "null"
        elif isinstance(value, (list, tuple)):
            out[key] = ":".join(map(str, value)) if value else "-"
        else:
            out[key] = str(value)
    return out


KEY_HPARAMS = (
    "body.name",
    "body.actuator",
    "neuron.name",
    "placement.name",
    "es.mu",
    "es.lam",
    "growth.module_sizes",
    "growth.generations",
    "seed",
)
"""The settings the thesis' experiments vary (5.3-6.5): the HPARAMS columns ``key_hparams`` selects."""


def key_hparams(config: dict[str, Any], extra: Sequence[str] = ()) -> dict[str, bool | int | float | str]:
    """The ``KEY_HPARAMS`` of ``config`` plus the dotted keys ``extra`` (e.g. a sweep's overrides), flattened.

    A short list keeps TensorBoard's HPARAMS table readable; keys the config
    lacks are left out.
    """
    flat = hparam_values(config)
    keys = list(KEY_HPARAMS) + [k.lstrip("+~") for k in extra if k.lstrip("+~") not in KEY_HPARAMS]
    return {k: flat[k] for k in keys if k in flat}


def gait_scalars(gait: dict[str, Any]) -> dict[str, float]:
    """``gait/mean_stroke`` and ``gait/duty_factor`` (mean over the legs) of a body's report, where it has them.

    The report is ``body_report``'s of the best candidate; a legged body's holds
    the stroke lengths and duty factors of ``torchgrow.bodies.legged.gait`` (5.4, 6.2).
    """
    out: dict[str, float] = {}
    if isinstance(gait.get("mean_stroke"), (int, float)):
        out["gait/mean_stroke"] = float(gait["mean_stroke"])
    duty = gait.get("duty_factor")
    if isinstance(duty, dict) and duty:
        out["gait/duty_factor"] = float(np.mean([float(v) for v in duty.values()]))
    return out


Snapshot = Callable[[ModuleRecord, ModularNetwork], tuple[Figure | None, Path | None, dict[str, Any] | None]]
"""What a run shows of a finished module: its leg-trace figure, filmstrip PNG and gait report."""


class Dashboard(GrowthObserver):
    """Writes a run's TensorBoard events: the thesis' figures as a live dashboard (6.2-6.5).

    A growth observer (``generation``, ``module_finished``, ``stage_started``);
    ``snapshot(record, network)`` gives what the dashboard logs of each finished
    module beside its scalars (the run's leg trace, filmstrip and gait).

    ``max_fitness`` draws the body's maximum on the fitness-per-module figure;
    ``history`` gives the records of modules grown before (a resumed run), so that
    figure still starts at module 1; ``resumed`` (a run continued from a
    checkpoint, whose rewound event files hold the config) writes no config text.
    """

    def __init__(
        self,
        log_dir: str | Path,
        config: dict[str, Any],
        *,
        resumed: bool = False,
        max_fitness: float | None = None,
        history: Sequence[ModuleRecord] = (),
        snapshot: Snapshot | None = None,
    ) -> None:
        self.snapshot = snapshot
        self.writer = SummaryWriter(log_dir=str(log_dir))
        self.max_fitness = max_fitness
        self.fitness_name = "fitness"
        self.records: list[ModuleRecord] = list(history)
        if not resumed:  # a resumed run's event files hold the config already (checkpoint.rewind_events)
            self.writer.add_text("config", _table(_flatten(config)), 0)

    def stage_started(self, index: int, stage: Stage) -> None:
        """A stage starts: its body's maximum and fitness name are drawn on the fitness-per-module figure."""
        self.max_fitness, self.fitness_name = stage.body.max_fitness, fitness_name(stage.body)

    def module_finished(self, record: ModuleRecord, network: ModularNetwork) -> None:
        """The loop's event: log the module, with the ``snapshot``'s leg trace, filmstrip and gait if one is set."""
        if self.snapshot is None:
            self.module(record, network)
            return
        figure, film, gait = self.snapshot(record, network)
        self.module(record, network, figure, film=film, gait=gait)

    def generation(
        self, step: int, _module_gen: int, state: ESState, fitness: torch.Tensor, evals_per_s: float
    ) -> None:
        """Log one generation's best and mean fitness and the evaluation rate (against generation, 6.5)."""
        self.writer.add_scalar("fitness/best", state.best_fitness, step)
        self.writer.add_scalar("fitness/mean", float(fitness.mean()), step)
        self.writer.add_scalar("perf/evals_per_s", evals_per_s, step)

    def module(
        self,
        record: ModuleRecord,
        network: ModularNetwork,
        figure: Figure | None = None,
        *,
        film: Path | None = None,
        gait: dict[str, Any] | None = None,
    ) -> None:
        """Log a finished module against its number: scalars, the leg trace ``figure``, fitness and graph (6.2).

        ``figure`` (the caller's leg trace of the best network) is logged as
        ``legs/best`` and closed; ``film`` (a physics body's filmstrip PNG) as
        ``film/best`` beside it; the fitness-per-module and graph images are drawn here.
        ``gait`` (the body's report of the best network) adds ``gait_scalars``.
        """
        step = record.index
        self.records.append(record)
        scalars = {
            "fitness/module_best": record.best_fitness,
            "network/neurons": network.n_neurons,
            "network/connections": network.n_connections(),
            "module/size": record.size,
            "module/generations": record.generations,
            "module/evaluations": record.evaluations,
            "module/wall_s": record.wall_s,
            "module/kept": float(record.kept),
            "perf/module_evals_per_s": record.evaluations / max(record.wall_s, 1e-9),
            **gait_scalars(gait or {}),
        }
        for tag, value in scalars.items():
            self.writer.add_scalar(tag, value, step)
        if figure is not None:
            self.writer.add_figure("legs/best", figure, step)
        if film is not None:
            from PIL import Image

            with Image.open(film) as img:
                self.writer.add_image("film/best", np.asarray(img.convert("RGB")), step, dataformats="HWC")
        fitness = fitness_per_module_figure(
            [r.size for r in self.records],
            [r.best_fitness for r in self.records],
            max_fitness=self.max_fitness,
            kept=[r.kept for r in self.records],
            name=self.fitness_name,
        )
        self.writer.add_figure("figures/fitness_per_module", fitness, step)
        plan = ":".join(map(str, network.module_sizes)) or "-"
        graph = network_graph_figure(network, title=f"after module {step}: {plan}, {network.n_connections()} on")
        self.writer.add_figure("network/graph", graph, step)

    def close(self, hparams: dict[str, Any] | None = None, metrics: dict[str, float] | None = None) -> None:
        """Fill the hparams plugin (when ``hparams`` or ``metrics`` is given), then flush and close.

        ``hparams`` may be the nested config (see ``hparam_values``); ``metrics``
        maps tags such as ``final/best_fitness`` to the run's results.  They are
        written into this run's own event file (not a sub-run, as
        ``SummaryWriter.add_hparams`` does), so each run of a sweep is one row.
        """
        if hparams is not None or metrics is not None:
            values = hparam_values(hparams or {})
            metric_values = {k: float(v) for k, v in (metrics or {}).items()}
            step = self.records[-1].index if self.records else 0
            for summary in hparams_summary(values, metric_values):
                self.writer.file_writer.add_summary(summary, step)
            for tag, value in metric_values.items():
                self.writer.add_scalar(tag, value, step)
        self.writer.close()
