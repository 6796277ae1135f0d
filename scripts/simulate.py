"""Simulate a saved network: ``python scripts/simulate.py runs/<date>/network.json [body.actuator=50]``.

A thin wrapper around ``torchgrow.cli.simulate.main`` (thesis appendix E "Simulate Network").
"""

from torchgrow.cli.simulate import main

if __name__ == "__main__":
    main()
