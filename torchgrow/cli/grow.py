"""``torchgrow-grow`` / ``python scripts/grow.py``: grow a controller from the Hydra config.

Every refusal -- Hydra's composition errors, a bad value, a plan that cannot fit
in memory, a directory that cannot be written or holds a run, a sweep launcher
that cannot start, a bad network file or checkpoint -- is reported in one line
(no traceback) with exit status 2, before Hydra creates any directory
(``torchgrow.cli.preflight``).
"""

from __future__ import annotations

import sys

import hydra
from omegaconf import DictConfig

from torchgrow.bodies import BodyPluginError
from torchgrow.cli import preflight
from torchgrow.config.schema import register_bodies
from torchgrow.config.tree import config_dir
from torchgrow.config.validation import ConfigError
from torchgrow.network.file import NetworkFileError
from torchgrow.run.checkpoint import CheckpointError
from torchgrow.run.runner import RunError, grow

CONF_DIR = str(config_dir())
"""The project's Hydra config tree (``torchgrow.config.tree``: the wheel's copy, or ``conf/`` of a checkout)."""


REFUSALS = (ConfigError, NetworkFileError, CheckpointError, BodyPluginError)
"""What stops a run before any work: reported in one line, exit status 2."""


def refuse(err: Exception) -> None:
    """Print ``err`` as one line on stderr and exit with status 2."""
    print(f"error: {' '.join(str(err).split())}", file=sys.stderr)
    sys.exit(2)


@hydra.main(version_base=None, config_path=CONF_DIR, config_name="config")
def main(cfg: DictConfig) -> None:
    """Run ``torchgrow.grow`` on the composed config (thesis 5.6)."""
    try:
        grow(cfg)
    except REFUSALS as err:
        refuse(err)
    except RunError as err:
        print(f"error: {err}", file=sys.stderr)
        sys.exit(1)


def resume_arguments(argv: list[str]) -> list[str]:
    """With ``resume=DIR``, run Hydra in DIR and write no new ``.hydra/`` there (nothing is overwritten)."""
    dirs = [a.split("=", 1)[1] for a in argv if a.startswith("resume=")]
    if not dirs or any(a.startswith(("hydra.run.dir=", "-m", "--multirun")) for a in argv):
        return argv
    return [
        *argv,
        f"hydra.run.dir={dirs[-1]}",
        "hydra.output_subdir=null",
        "hydra/job_logging=none",
        "hydra/hydra_logging=none",
    ]


def run() -> None:
    """Console entry point: the command line checked (``preflight``), then ``main`` with the resume arguments."""
    argv = resume_arguments(sys.argv[1:])
    try:
        register_bodies()  # the installed packages' bodies and their schemas, before any composition
        preflight.check(argv, CONF_DIR)
    except REFUSALS as err:
        refuse(err)
    sys.argv = [sys.argv[0], *argv]
    main()


if __name__ == "__main__":
    run()
