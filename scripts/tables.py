"""Print a network's module and connection tables: ``python scripts/tables.py runs/<date>/network.json``.

A thin wrapper around ``torchgrow.cli.tables.main`` (thesis 6.2, Tables 1 and 2).
"""

from torchgrow.cli.tables import main

if __name__ == "__main__":
    main()
