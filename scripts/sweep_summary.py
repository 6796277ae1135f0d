"""Tabulate a sweep: ``python scripts/sweep_summary.py multirun/<date>`` (CSV, markdown and a plot).

A thin wrapper around ``torchgrow.cli.sweep_summary.main``; see docs/sweeps.md.
"""

from torchgrow.cli.sweep_summary import main

if __name__ == "__main__":
    main()
