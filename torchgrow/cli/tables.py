"""``torchgrow-tables`` / ``python scripts/tables.py NETWORK_FILE``: the thesis' Tables 1 and 2 (6.2).

Prints the module table (module number, neuron ids, neuron model), every
neuron's parameters and the connection table (neuron id, the neuron ids it has
a connection from, connections that are on only), in the layout of Tables 1 and
2 of section 6.2.  Neuron ids are the file's, numbered from 0; ``--number-from 1``
prints the thesis' numbering.  ``--dot`` and ``--png`` export the connection
graph (Graphviz DOT text, or a PNG drawn with matplotlib like Fig. 6-11); an
existing file is never overwritten.  Errors print one line and exit with 2.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TextIO

from torchgrow.figures import network_graph_figure, save_figure
from torchgrow.network.file import NetworkFileError, load_network
from torchgrow.network.tables import report, to_dot


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="torchgrow-tables",
        description="Print a network file's module and connection tables (thesis 6.2, Tables 1 and 2).",
    )
    p.add_argument("network_file", type=Path, help="a network.json written by a run (docs/network-format.md)")
    p.add_argument("--dot", type=Path, default=None, help="write the connection graph as Graphviz DOT here")
    p.add_argument("--png", type=Path, default=None, help="draw the connection graph (Fig. 6-11) into this PNG")
    p.add_argument("--number-from", type=int, choices=(0, 1), default=0, help="first neuron id (file: 0, thesis: 1)")
    p.add_argument("--weights", action="store_true", help="show each connection's weight in Table 2")
    return p


def run(argv: list[str] | None = None, *, stream: TextIO | None = None) -> int:
    """Run the command on ``argv``; return the exit status (0, or 2 after a one-line error)."""
    out = stream or sys.stdout
    args = _parser().parse_args(argv)
    try:
        for path in (args.dot, args.png):
            if path is not None and path.exists():
                raise NetworkFileError(f"{path} already exists; choose another path (nothing is overwritten)")
        if args.dot is not None and args.png is not None and args.dot.resolve() == args.png.resolve():
            raise NetworkFileError("--dot and --png name the same file")
        network, _ = load_network(args.network_file)
    except NetworkFileError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    first = args.number_from
    print(f"network file: {args.network_file}", file=out)
    print(report(network, first_id=first, weights=args.weights), end="", file=out)
    try:
        if args.dot is not None:
            args.dot.write_text(to_dot(network, first_id=first, name=args.network_file.stem))
            print(f"\ngraph (DOT): {args.dot}", file=out)
        if args.png is not None:
            save_figure(network_graph_figure(network, first_id=first), args.png)
            print(f"\ngraph (PNG): {args.png}", file=out)
    except OSError as err:
        print(f"error: cannot write the graph: {err}", file=sys.stderr)
        return 2
    return 0


def main(argv: list[str] | None = None) -> None:
    """Console entry point: exit with ``run``'s status."""
    sys.exit(run(argv))


if __name__ == "__main__":
    main()
