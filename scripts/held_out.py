"""A body=gym network's return on 100 held-out episodes: ``python scripts/held_out.py runs/<date>/network.json``.

A thin wrapper around ``torchgrow.cli.held_out.main`` (docs/gym.md).
"""

from torchgrow.cli.held_out import main

if __name__ == "__main__":
    main()
