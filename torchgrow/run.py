"""A whole growth run from a composed config: validate, grow, log, save (thesis 5.6, appendix E).

The run directory receives ``summary.json``, ``network.json`` (the network file,
see ``torchgrow.io``), ``legs.png`` (the final network's leg positions, drawn like
the thesis' figures), ``fitness.png`` (best fitness after each module) and the
TensorBoard events under ``tb/``.  Nothing in an existing run's directory is ever
overwritten: a directory that already holds results is refused.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any, TextIO

import torch
from omegaconf import DictConfig, OmegaConf

from torchgrow.config import ConfigError, Settings, validate
from torchgrow.dashboard import Dashboard
from torchgrow.engine import simulate_network
from torchgrow.figures import fitness_per_module_figure, leg_trace_figure, save_figure
from torchgrow.growth import GrowthResult, ModuleRecord, grow_network, run_dir_is_fresh
from torchgrow.io import save_network
from torchgrow.network import ModularNetwork


def _legs(settings: Settings, network: ModularNetwork, title: str):
    sim = simulate_network(network, settings.body, device=settings.device)
    body = settings.body
    contact = getattr(getattr(body, "actuator", None), "contact", None)
    full = getattr(getattr(body, "actuator", None), "positions", None)
    return sim, leg_trace_figure(sim.positions[:, 0], contact=contact, full_range=full, title=title)


def _plan(sizes: list[int]) -> str:
    return ":".join(map(str, sizes)) or "-"


def grow(cfg: DictConfig | dict, run_dir: str | Path | None = None, *, stream: TextIO | None = None) -> dict[str, Any]:
    """Run growth as configured and write its outputs to ``run_dir``; return the summary.

    ``run_dir`` defaults to Hydra's output directory (or the working directory).
    Raises ``ConfigError`` before any work if a config value is bad.
    """
    out = stream or sys.stdout
    settings = validate(cfg)
    run_dir = Path(run_dir) if run_dir is not None else _hydra_dir()
    run_dir.mkdir(parents=True, exist_ok=True)
    if not run_dir_is_fresh(run_dir):
        raise ConfigError(f"run directory {run_dir} already holds a run's results; choose a new one")
    config = OmegaConf.to_container(cfg, resolve=True) if isinstance(cfg, DictConfig) else dict(cfg)
    config.pop("hydra", None)
    dash = Dashboard(run_dir / "tb", config)
    body = settings.body
    if not settings.quiet:
        print(
            f"torchgrow: body {body.name} {body.describe()}, neuron {settings.neuron.name}, "
            f"placement {settings.placement.name}, seed {settings.seed}; max fitness {body.max_fitness:g}",
            file=out,
            flush=True,
        )

    def on_module(record: ModuleRecord, network: ModularNetwork) -> None:
        _, fig = _legs(settings, network, f"{len(network.growth_modules)} modules, {_plan(network.module_sizes)}")
        dash.module(record, network, fig)
        if not settings.quiet:
            note = "" if record.kept else " (discarded: below the network's best)"
            print(
                f"module {record.index}: {record.size} neurons, best {record.best_fitness:g} / "
                f"{body.max_fitness:g}, {record.generations} generations, {record.wall_s:.1f} s{note}",
                file=out,
                flush=True,
            )

    try:
        torch.set_num_threads(max(1, torch.get_num_threads()))
        result = grow_network(settings, on_generation=dash.generation, on_module=on_module)
    finally:
        dash.close()
    return _finish(settings, result, run_dir, out)


def _finish(settings: Settings, result: GrowthResult, run_dir: Path, out: TextIO) -> dict[str, Any]:
    network, body = result.network, settings.body
    sim, fig = _legs(
        settings,
        network,
        f"{len(network.growth_modules)} modules, {_plan(network.module_sizes)}, distance {result.best_fitness:g}",
    )
    save_figure(fig, run_dir / "legs.png")
    save_figure(
        fitness_per_module_figure(
            [m.size for m in result.modules], [m.best_fitness for m in result.modules], max_fitness=result.max_fitness
        ),
        run_dir / "fitness.png",
    )
    network_file = save_network(
        run_dir / "network.json",
        network,
        placement=settings.placement.name,
        body=body.describe(),
        meta={"seed": settings.seed, "fitness": float(sim.fitness[0])},
    )
    summary = {
        "best_fitness": result.best_fitness,
        "max_fitness": result.max_fitness,
        "resimulated_fitness": float(sim.fitness[0]),
        "module_sizes": network.module_sizes,
        "module_fitness": [m.best_fitness for m in result.modules],
        "module_generations": [m.generations for m in result.modules],
        "modules_tried": [m.size for m in result.modules],
        "neurons": network.n_neurons,
        "connections": network.n_connections(),
        "generations": result.generations,
        "evaluations": result.evaluations,
        "wall_s": round(result.wall_s, 3),
        "seed": settings.seed,
        "body": body.describe(),
        "neuron": settings.neuron.name,
        "placement": settings.placement.name,
        "network_file": network_file.name,
    }
    (run_dir / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
    if not settings.quiet:
        print(
            f"done: best {result.best_fitness:g} / {result.max_fitness:g} with {network.n_neurons} neurons "
            f"({_plan(network.module_sizes)}), {result.generations} generations, {result.wall_s:.1f} s",
            file=out,
            flush=True,
        )
        print(f"run dir: {run_dir.resolve()}", file=out, flush=True)
    return summary


def _hydra_dir() -> Path:
    try:
        from hydra.core.hydra_config import HydraConfig

        return Path(HydraConfig.get().runtime.output_dir)
    except (ImportError, ValueError):
        return Path.cwd()
