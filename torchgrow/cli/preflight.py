"""Everything ``scripts/grow.py`` checks before Hydra creates a directory or writes a file.

Hydra creates the run directory (or the sweep's) before the task starts, and
reports its own composition errors in many lines; so the command line is
composed here first, in-process, with Hydra's compose API, once per job of a
sweep, and each job's config is validated (``torchgrow.config.validation.validate``), its
plan's memory estimated (``torchgrow.run.resources``), its directory checked
(writable, holding no run) and, for a sweep, its launcher (Slurm's ``sbatch``,
Ray).  ``resume=DIR`` is checked against the run it continues: overrides that
leave its recorded config as it was are accepted, a differing one is refused by
name.  Every refusal is a ``ConfigError`` whose message is one line.
"""

from __future__ import annotations

import importlib.util
import itertools
import shutil
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from hydra import compose, initialize_config_dir
from hydra.core.global_hydra import GlobalHydra
from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.errors import HydraException
from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException

from torchgrow.cli.hydra_errors import one_line, unparsable
from torchgrow.config.schema import register_bodies
from torchgrow.config.validation import ConfigError
from torchgrow.files.writable import unwritable
from torchgrow.run.runner import accept, resumable, run_dir_is_fresh

MULTIRUN = ("-m", "--multirun")
HYDRA_OWN = ("hydra.", "hydra/")
"""Overrides of Hydra's own settings: not part of a run's config."""


@contextmanager
def composing(conf_dir: str) -> Iterator[None]:
    """Hydra initialised on ``conf_dir`` for ``compose_job`` (cleared after, so Hydra's app starts afresh)."""
    register_bodies()
    GlobalHydra.instance().clear()
    try:
        with initialize_config_dir(config_dir=conf_dir, version_base=None, job_name="grow"):
            yield
    finally:
        GlobalHydra.instance().clear()


def _compose(overrides: list[str]) -> DictConfig:
    return compose(config_name="config", overrides=overrides, return_hydra_config=True)


def compose_job(overrides: list[str]) -> DictConfig:
    """The config (Hydra's included) of one job's overrides; a ``ConfigError`` naming the bad override.

    Needs Hydra initialised on the config tree (``composing``).
    """
    try:
        return _compose(overrides)
    except (HydraException, OmegaConfBaseException, ValueError) as err:
        first = err
    for k in range(len(overrides)):  # find the first override that fails, to name it
        try:
            _compose(overrides[: k + 1])
        except (HydraException, OmegaConfBaseException, ValueError) as err:
            raise ConfigError(_explain(err, overrides, k)) from None
    raise ConfigError(one_line(first)) from None


def _explain(err: Exception, overrides: list[str], k: int) -> str:
    """``err`` of override ``k`` in one line; an unknown key also says which keys its parent accepts."""
    line = one_line(err, overrides[k])
    key = getattr(err.__cause__, "full_key", None)
    if key and "unknown key" in line:
        parent = key.rsplit(".", 1)[0] if "." in key else ""
        node = OmegaConf.select(_compose(overrides[:k]), parent) if parent else _compose(overrides[:k])
        if isinstance(node, DictConfig):
            keys = sorted(k for k in node.keys() if k != "hydra")
            line += f"; {parent or 'the config'} accepts: {', '.join(keys)}"
    return line


def split(argv: list[str]) -> tuple[bool, list[str], bool]:
    """(multirun, overrides, checkable): ``checkable`` is False for flags this check leaves to Hydra (--help...)."""
    multirun = any(a in MULTIRUN for a in argv)
    flags = [a for a in argv if a.startswith("-") and a not in MULTIRUN]
    return multirun, [a for a in argv if not a.startswith("-")], not flags


def jobs(overrides: list[str], multirun: bool) -> list[list[str]]:
    """Each job's overrides: a sweep (``seed=0,1``, with ``-m``) expanded, in Hydra's order."""
    parser = OverridesParser.create()
    parsed = []
    for text in overrides:
        try:
            parsed.append(parser.parse_override(text))
        except HydraException as err:  # OverrideParseException, or the grammar's own HydraException
            raise ConfigError(unparsable(text, err)) from None
    axes = []
    for o in parsed:
        if o.is_sweep_override():
            if not multirun:
                raise ConfigError(f"{o.input_line}: a sweep of values needs -m (--multirun) before the overrides")
            key = o.get_key_element()
            axes.append([f"{key}={v}" for v in o.sweep_string_iterator()])
        else:
            axes.append([o.input_line])
    return [list(combo) for combo in itertools.product(*axes)]


def task_config(cfg: DictConfig) -> DictConfig:
    """The run's own config: the composed one without Hydra's settings."""
    return OmegaConf.create({k: cfg[k] for k in cfg.keys() if k != "hydra"})


def plain(cfg: DictConfig) -> dict[str, Any]:
    """A run's config as plain data, ``resume`` left out (what a checkpoint records, compared by value)."""
    data = OmegaConf.to_container(task_config(cfg), resolve=True)
    assert isinstance(data, dict)
    data.pop("resume", None)
    return data


def check_directory(where: Path, key: str) -> None:
    """Refuse a run directory that cannot be written or already holds a run."""
    why = unwritable(where)
    if why is not None:
        raise ConfigError(f"{key}={where}: cannot write the run there: {why}; choose a directory you can write")
    if where.is_dir() and not run_dir_is_fresh(where):
        raise ConfigError(f"{key}={where}: that directory already holds a run's results; choose a new one")


def check_launcher(cfg: DictConfig, overrides: list[str]) -> None:
    """Refuse a sweep launcher that cannot start here (Slurm without ``sbatch``, Ray not installed)."""
    target = str(OmegaConf.select(cfg, "hydra.launcher._target_") or "")
    named = next((o for o in overrides if o.startswith("hydra/launcher=")), f"hydra.launcher._target_={target}")
    if "submitit" in target and "SlurmLauncher" in target and shutil.which("sbatch") is None:
        raise ConfigError(
            f"{named}: Slurm's sbatch is not on this machine's PATH, so no job can be submitted; run the sweep "
            "on a Slurm login node, or use hydra/launcher=submitit_local or hydra/launcher=local here"
        )
    if "ray" in target.lower() and importlib.util.find_spec("ray") is None:
        raise ConfigError(f"{named}: Ray is not installed (pip install -e '.[cluster]'); or use hydra/launcher=local")


def check_job(cfg: DictConfig, overrides: list[str]) -> None:
    """One job's config: its resume or its validation, memory and directory (not the sweep's)."""
    resume = cfg.get("resume")
    if resume:
        checkpoint, _ = resumable(Path(str(resume)))
        check_resume_overrides(Path(str(resume)), overrides, checkpoint.config)
        return
    accept(task_config(cfg))


def check_resume_overrides(where: Path, overrides: list[str], recorded: dict[str, Any]) -> None:
    """Accept overrides that leave the resumed run's recorded config as it was; refuse the others by name.

    The run's own overrides come from its ``.hydra/overrides.yaml``; each given
    override is composed on top of them and the result compared with the config
    the checkpoint holds.
    """
    given = [o for o in overrides if not o.startswith(("resume=", *HYDRA_OWN))]
    if not given:
        return
    record = where / ".hydra" / "overrides.yaml"
    started = [str(o) for o in OmegaConf.load(record)] if record.is_file() else None
    changed = given if started is None else [o for o in given if _changes(o, started, recorded)]
    if changed:
        raise ConfigError(
            f"resume={where} continues the run with the config it was started with; these overrides "
            f"cannot change it: {' '.join(changed)} (start a new run to change them)"
        )


def _changes(override: str, started: list[str], recorded: dict[str, Any]) -> bool:
    """Whether ``override`` on top of the run's own overrides gives another config than the recorded one."""
    if override in started:
        return False
    own = [o for o in started if not o.startswith(HYDRA_OWN)]
    if override.startswith("+") and not override.startswith("++"):
        key = override[1:].split("=", 1)[0]
        if any(o.startswith(f"+{key}=") for o in own):  # the run appended it already: this one replaces it
            override = override[1:]
    try:
        return plain(_compose([*own, override])) != recorded
    except (HydraException, OmegaConfBaseException, ValueError):
        return True


def check(argv: list[str], conf_dir: str) -> None:
    """Refuse, with a one-line ``ConfigError``, a command line that Hydra or torchgrow would not run."""
    multirun, overrides, checkable = split(argv)
    if not checkable:
        return
    with composing(conf_dir):
        configs = [(compose_job(job), job) for job in jobs(overrides, multirun)]
        for cfg, job in configs:
            check_job(cfg, job)
        first = configs[0][0]
        if multirun:
            check_launcher(first, overrides)
            _check_sweep_dirs(first, len(configs))
        elif not first.get("resume"):
            check_directory(Path(str(first.hydra.run.dir)), "hydra.run.dir")


def _check_sweep_dirs(cfg: DictConfig, n_jobs: int) -> None:
    """The sweep's directory writable and, with Hydra's default job subdirectories, none holding a run."""
    sweep = Path(str(cfg.hydra.sweep.dir))
    check_directory(sweep, "hydra.sweep.dir")
    subdir = OmegaConf.to_container(cfg.hydra.sweep, resolve=False).get("subdir")
    if subdir == "${hydra.job.num}":
        for k in range(n_jobs):
            check_directory(sweep / str(k), "hydra.sweep.dir")
