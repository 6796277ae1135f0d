"""``torchgrow-grow`` / ``python scripts/grow.py``: grow a controller from the Hydra config.

Config errors and bad network files are reported in one line (no traceback)
with exit status 2.
"""

from __future__ import annotations

import sys
from pathlib import Path

import hydra
from omegaconf import DictConfig

from torchgrow.config import ConfigError
from torchgrow.io import NetworkFileError
from torchgrow.run import grow


CONF_DIR = str(Path(__file__).resolve().parents[2] / "conf")
"""The project's Hydra config tree (``conf/`` beside the package, as in a checkout or editable install)."""


@hydra.main(version_base=None, config_path=CONF_DIR, config_name="config")
def main(cfg: DictConfig) -> None:
    """Run ``torchgrow.grow`` on the composed config (thesis 5.6)."""
    try:
        grow(cfg)
    except (ConfigError, NetworkFileError) as err:
        print(f"error: {err}", file=sys.stderr)
        sys.exit(2)


if __name__ == "__main__":
    main()
