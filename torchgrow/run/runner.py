"""A whole growth run from a composed config: validate, grow, log, save (thesis 5.6, appendix E).

The run directory receives ``summary.json``, ``network.json`` (the network file,
see ``torchgrow.network.file``), ``parts/<stage>.json`` (the networks of earlier isolated
stages, 8.2), ``legs.png`` (the final network's leg positions, drawn like
the thesis' figures), ``fitness.png`` (best fitness after each module) and the
TensorBoard events under ``tb/``.  Nothing in an existing run's directory is ever
overwritten: a directory that already holds results is refused.
"""

from __future__ import annotations

import json
import sys
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, TextIO

from omegaconf import DictConfig, OmegaConf

from torchgrow.bodies.present import body_film, fitness_name, fitness_unit, has_scene
from torchgrow.config.validation import ConfigError, Settings, validate
from torchgrow.engine import simulate_network
from torchgrow.figures import body_legs_figure, fitness_per_module_figure, save_figure
from torchgrow.files.atomic import atomic_write_text
from torchgrow.files.writable import unwritable
from torchgrow.growth import GrowthState, ModuleRecord, grow_network
from torchgrow.network.file import network_to_json
from torchgrow.network.modular import ModularNetwork
from torchgrow.network.neurons import FIRING_LEVEL
from torchgrow.run.checkpoint import Checkpoint, Checkpointer, load_latest, rewind_events
from torchgrow.run.dashboard import Dashboard, key_hparams
from torchgrow.run.progress import Progress, gait_line, max_text, of_max
from torchgrow.run.resources import memory_problem


def _legs(settings: Settings, network: ModularNetwork, title: str):
    sim = simulate_network(network, settings.body, device=settings.device)
    return sim, body_legs_figure(settings.body, sim.positions[:, 0], title=title)


class Film:
    """Filmstrips of a physics body's best candidate after each module and at the end (run dir, TensorBoard).

    ``film/module_<k>.png`` and ``.gif`` after module k, ``film.png`` and
    ``film.gif`` for the final network.  A body without a scene (``has_scene``:
    no ``body_film`` registered for its class, as for the step-counting legs,
    with or without sensors) gets neither files nor a line; a machine without
    OpenGL gets its one-line reason printed once and no files (no empty ``film/``).
    """

    def __init__(self, run_dir: Path, *, enabled: bool, out: TextIO, quiet: bool) -> None:
        self.run_dir, self.enabled, self.out, self.quiet = run_dir, enabled, out, quiet
        self.reason: str | None = None

    def shoot(self, body: Any, network: ModularNetwork, sim: Any, name: str, title: str) -> Path | None:
        """Render the simulated network's episode as ``<name>.png``/``.gif``; the PNG's path, or None."""
        if not self.enabled or not has_scene(body) or self.reason is not None:
            return None
        fire = sim.outputs[:, 0][:, list(network.outputs)] > FIRING_LEVEL
        png = self.run_dir / f"{name}.png"
        made = not png.parent.exists()
        png.parent.mkdir(parents=True, exist_ok=True)
        reason = body_film(body, fire, png, png.with_suffix(".gif"), title=title)
        if reason is not None:
            if made and not any(png.parent.iterdir()):
                png.parent.rmdir()
            self.reason = reason
            if not self.quiet:
                print(f"no filmstrip: {reason}", file=self.out, flush=True)
            return None
        return png


def _plan(sizes: list[int]) -> str:
    return ":".join(map(str, sizes)) or "-"


class ModuleSnapshot:
    """What the dashboard shows of a finished module: the best network's leg trace, filmstrip and gait (6.2)."""

    def __init__(self, settings: Settings, film: Film) -> None:
        self.settings, self.film = settings, film

    def __call__(self, record: ModuleRecord, network: ModularNetwork) -> tuple[Any, Path | None, dict[str, Any]]:
        """Simulate ``network`` on the record's stage body: (leg figure, filmstrip PNG or None, gait report)."""
        stage = self.settings.for_stage(record.stage)
        title = f"{len(network.growth_modules)} modules, {_plan(network.module_sizes)}"
        sim, fig = _legs(stage, network, title)
        strip = self.film.shoot(
            stage.body, network, sim, f"film/module_{record.index:02d}", f"after module {record.index}"
        )
        return fig, strip, sim.report(stage.body)


@dataclass
class _Opened:
    """A run accepted to start or continue: its settings, directory, plain config and checkpoint (if resumed)."""

    settings: Settings
    run_dir: Path
    config: dict[str, Any]
    checkpoint: Checkpoint | None


def accept(cfg: DictConfig | dict) -> Settings:
    """A new run's settings: its config validated and its plan's memory checked (``ConfigError`` if not)."""
    settings = validate(cfg)
    problem = memory_problem(settings)
    if problem is not None:
        raise ConfigError(problem)
    return settings


def resumable(where: Path) -> tuple[Checkpoint, Settings]:
    """The newest checkpoint of the killed run in ``where`` and its settings, once it is known to be resumable and
    writable (``ConfigError`` or ``CheckpointError`` if not)."""
    if (where / "summary.json").exists():
        raise ConfigError(f"resume={where}: that run is complete (summary.json exists); nothing to resume")
    checkpoint = load_latest(where)
    settings = validate(checkpoint.config)
    tb = where / "tb"
    for path in (where, where / "checkpoints", tb, *sorted(tb.glob("events.out.tfevents.*"))):
        why = unwritable(path) if path.exists() else None
        if why is not None:
            raise ConfigError(f"resume={where}: cannot continue the run there: {why}")
    return checkpoint, settings


def _open(cfg: DictConfig | dict, run_dir: str | Path | None) -> _Opened:
    """Validate a new run (its directory fresh) or load a killed one's checkpoint (``resume=``); nothing is written
    before every check has passed but Hydra's record of an accepted new run (``.hydra/``).

    The command line's overrides of a resumed run are checked before Hydra starts
    (``torchgrow.cli.preflight``): only those that leave its config as it was pass.
    """
    resume = cfg.get("resume") if hasattr(cfg, "get") else None
    if resume:
        where = Path(str(resume))
        checkpoint, settings = resumable(where)
        rewind_events(where / "tb", checkpoint.events)
        return _Opened(settings, where, checkpoint.config, checkpoint)
    settings = accept(cfg)
    where = Path(run_dir) if run_dir is not None else _hydra_dir()
    why = unwritable(where)
    if why is not None:
        raise ConfigError(f"run directory {where}: cannot write the run there: {why}")
    where.mkdir(parents=True, exist_ok=True)
    if not run_dir_is_fresh(where):
        raise ConfigError(f"run directory {where} already holds a run's results; choose a new one")
    config = OmegaConf.to_container(cfg, resolve=True) if isinstance(cfg, DictConfig) else dict(cfg)
    config.pop("hydra", None)
    record_hydra(where, cfg)
    return _Opened(settings, where, config, None)


def _announce(opened: _Opened, out: TextIO) -> None:
    """The run's first console line: body, neuron, placement, seed and the body's maximum."""
    settings, checkpoint = opened.settings, opened.checkpoint
    if settings.quiet:
        return
    body = settings.body
    what = f"resuming {opened.run_dir} from checkpoint {checkpoint.sequence}" if checkpoint else "torchgrow"
    print(
        f"{what}: body {body.name} {body.describe()}, neuron {settings.neuron.name}, "
        f"placement {settings.placement.name}, seed {settings.seed}; {max_text(body.max_fitness)}",
        file=out,
        flush=True,
    )


def grow(cfg: DictConfig | dict, run_dir: str | Path | None = None, *, stream: TextIO | None = None) -> dict[str, Any]:
    """Run growth as configured and write its outputs to ``run_dir``; return the summary.

    ``run_dir`` defaults to Hydra's output directory (or the working directory).
    With ``resume=<run dir>`` in the config, the killed run in that directory is
    continued from its newest checkpoint, with the config it was started with.
    Raises ``ConfigError`` (or ``CheckpointError``) before any work if something is wrong.
    """
    opened = _open(cfg, run_dir)
    settings, run_dir, checkpoint = opened.settings, opened.run_dir, opened.checkpoint
    out = Tee(stream or sys.stdout, run_dir / "grow.log")
    film = Film(run_dir, enabled=settings.film, out=out, quiet=settings.quiet)
    stage = settings.stages[checkpoint.state.stage if checkpoint else 0]
    dash = Dashboard(
        run_dir / "tb",
        opened.config,
        resumed=checkpoint is not None,
        max_fitness=stage.body.max_fitness,
        history=checkpoint.state.modules if checkpoint else (),
        snapshot=ModuleSnapshot(settings, film),
    )
    progress = Progress(
        quiet=settings.quiet,
        stream=out,
        max_fitness=settings.body.max_fitness,
        stages=len(settings.stages),
        unit=fitness_unit(settings.body),
    )
    saver = Checkpointer(
        run_dir,
        config=opened.config,
        keep=settings.checkpoint.keep,
        start=checkpoint.sequence if checkpoint else 0,
        flush=dash.writer.flush,
    )
    _announce(opened, out)
    try:
        result = grow_network(
            settings,
            observers=[dash, progress, saver],
            checkpoint_every=settings.checkpoint.every,
            resume=(checkpoint.state, checkpoint.rng) if checkpoint else None,
        )
    except Exception as err:
        progress.close()
        dash.close()
        raise RunError(
            f"{err}; the run's checkpoints are kept in {saver.dir}: fix the cause and continue it with resume={run_dir}"
        ) from err
    progress.close()
    summary = _finish(settings, result, run_dir, out, film)
    metrics = {"final/best_fitness": summary["best_fitness"], "final/neurons": summary["neurons"]}
    if summary["max_fitness"]:
        metrics["final/share_of_max"] = summary["best_fitness"] / summary["max_fitness"]
    dash.close(hparams=key_hparams(opened.config), metrics=metrics)
    return summary


class RunError(RuntimeError):
    """A run failed part-way; its checkpoints are kept and the message says how to resume."""


def _summary(settings: Settings, result: GrowthState, network_file: Path, parts: dict, sim: Any) -> dict[str, Any]:
    """The run's ``summary.json``: fitness, the module history, the network's size, body, stages and gait."""
    network, body = result.network, settings.body
    summary = {
        "best_fitness": result.best_fitness,
        "max_fitness": result.max_fitness,
        "resimulated_fitness": float(sim.fitness[0]),
        "module_sizes": network.module_sizes,
        "module_fitness": [m.best_fitness for m in result.modules],
        "module_generations": [m.generations for m in result.modules],
        "modules_tried": [m.size for m in result.modules],
        "module_attempts": [m.attempts for m in result.modules],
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
        "parts": parts,
        "stages": [{k: v for k, v in asdict(st).items() if k != "wall_s"} for st in result.stages],
    }
    gait = sim.report(body)
    if gait:  # a legged body's strokes (stride or shuffle); a physics body's distance, speed, flip and hip sweeps
        summary["gait"] = gait
    return summary


def _write_parts(settings: Settings, result: GrowthState, run_dir: Path) -> dict[str, str]:
    """The networks of earlier isolated stages as ``parts/<stage>.json`` (8.2, 8.3); name -> relative path."""
    parts = {}
    for name, part in result.parts.items():
        path = run_dir / "parts" / f"{_file_name(name)}.json"
        path.parent.mkdir(exist_ok=True)
        atomic_write_text(path, network_to_json(part, meta={"seed": settings.seed, "stage": name}))
        parts[name] = path.relative_to(run_dir).as_posix()
    return parts


def _finish(settings: Settings, result: GrowthState, run_dir: Path, out: TextIO, film: Film) -> dict[str, Any]:
    """Write the finished run's figures, network file, parts and summary; print its last lines."""
    settings = settings.for_stage(result.stage)  # the run's files describe its last stage
    network, body = result.network, settings.body
    title = (
        f"{len(network.growth_modules)} modules, {_plan(network.module_sizes)}, "
        f"{fitness_name(body)} {result.best_fitness:g}"
    )
    sim, fig = _legs(settings, network, title)
    save_figure(fig, run_dir / "legs.png")
    film.shoot(body, network, sim, "film", title)
    sizes, fitness = [m.size for m in result.modules], [m.best_fitness for m in result.modules]
    figure = fitness_per_module_figure(sizes, fitness, max_fitness=result.max_fitness, name=fitness_name(body))
    save_figure(figure, run_dir / "fitness.png")
    network_file = run_dir / "network.json"
    meta = {"seed": settings.seed, "fitness": float(sim.fitness[0])}
    atomic_write_text(network_file, network_to_json(network, placement=settings.placement.name, body=body, meta=meta))
    summary = _summary(settings, result, network_file, _write_parts(settings, result, run_dir), sim)
    atomic_write_text(run_dir / "summary.json", json.dumps(summary, indent=1) + "\n")
    if not settings.quiet:
        print(
            f"done: best {of_max(result.best_fitness, result.max_fitness, fitness_unit(body))} "
            f"with {network.n_neurons} neurons "
            f"({_plan(network.module_sizes)}), {result.generations} generations, {result.wall_s:.1f} s",
            file=out,
            flush=True,
        )
        if "gait" in summary:
            print(gait_line(summary["gait"]), file=out, flush=True)
        print(f"run dir: {run_dir.resolve()}", file=out, flush=True)
    return summary


def _file_name(name: str) -> str:
    """A stage name as a file name (letters, digits, '-', '_'; anything else becomes '_')."""
    return "".join(c if c.isalnum() or c in "-_" else "_" for c in name) or "part"


def run_dir_is_fresh(path: Path) -> bool:
    """Whether ``path`` holds no earlier run (results or checkpoints): nothing is ever overwritten."""
    taken = ("summary.json", "network.json", "checkpoints", "tb", "parts")
    return not any((path / name).exists() for name in taken)


def record_hydra(run_dir: Path, cfg: DictConfig | dict) -> None:
    """Write Hydra's record of an accepted run (``.hydra/``: config, overrides, hydra) into ``run_dir``.

    Hydra itself writes nothing (``hydra.output_subdir: null`` in conf/config.yaml),
    so a run refused before any work leaves an earlier run's record as it was.
    Outside Hydra (``grow`` from Python) there is nothing to record.
    """
    hydra_cfg = _hydra_config()
    if hydra_cfg is None:
        return
    where = run_dir / ".hydra"
    where.mkdir(exist_ok=True)
    task = OmegaConf.create({k: v for k, v in cfg.items() if k != "hydra"}) if isinstance(cfg, DictConfig) else cfg
    atomic_write_text(where / "config.yaml", OmegaConf.to_yaml(task))
    atomic_write_text(where / "overrides.yaml", OmegaConf.to_yaml(OmegaConf.create(list(hydra_cfg.overrides.task))))
    atomic_write_text(where / "hydra.yaml", OmegaConf.to_yaml(OmegaConf.create({"hydra": hydra_cfg})))


class Tee:
    """A text stream that writes to ``stream`` and appends the run's lines to its ``grow.log`` as well.

    Live progress bars (writes with a carriage return or an escape sequence)
    go to the stream only; the log file is created by its first line.
    """

    def __init__(self, stream: TextIO, log: Path) -> None:
        self.stream, self.log = stream, log

    def write(self, text: str) -> int:
        if text and "\r" not in text and "\x1b" not in text:
            with self.log.open("a") as fh:
                fh.write(text)
        return self.stream.write(text)

    def flush(self) -> None:
        self.stream.flush()

    def isatty(self) -> bool:
        return self.stream.isatty()


def _hydra_config() -> Any:
    """This Hydra run's own config (``HydraConfig``), or None outside a Hydra app."""
    try:
        from hydra.core.hydra_config import HydraConfig

        return HydraConfig.get()
    except (ImportError, ValueError):
        return None


def _hydra_dir() -> Path:
    hydra_cfg = _hydra_config()
    return Path.cwd() if hydra_cfg is None else Path(hydra_cfg.runtime.output_dir)
