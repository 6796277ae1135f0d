"""Grow a modular spiking controller: ``python scripts/grow.py body=biped neuron=sadm``.

A thin Hydra entry point; the work is ``torchgrow.grow(cfg)``.  Config errors are
reported in one line and exit with status 2.
"""

from __future__ import annotations

import sys

import hydra
from omegaconf import DictConfig

from torchgrow import ConfigError, NetworkFileError, grow


@hydra.main(version_base=None, config_path="../conf", config_name="config")
def main(cfg: DictConfig) -> None:
    """Run ``torchgrow.grow`` on the composed config."""
    try:
        grow(cfg)
    except (ConfigError, NetworkFileError) as err:
        print(f"error: {err}", file=sys.stderr)
        sys.exit(2)


if __name__ == "__main__":
    main()
