"""Grow a modular spiking controller: ``python scripts/grow.py body=biped neuron=sadm``.

A thin wrapper around ``torchgrow.cli.grow.main`` (a Hydra app; see conf/).
"""

from torchgrow.cli.grow import run

if __name__ == "__main__":
    run()
