"""Growth against its peers on one task: ``python scripts/compare.py task=biped_walk [--quick]``.

A thin wrapper around ``torchgrow.cli.compare.main``; see docs/baselines.md.
"""

from torchgrow.cli.compare import main

if __name__ == "__main__":
    main()
