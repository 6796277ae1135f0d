"""``python scripts/held_out.py NETWORK_FILE [--episodes 100] [--seed 0]``: a gym network's held-out return.

A network grown on ``body=gym`` is scored on ``episodes`` episodes whose reset
seeds growth never draws (``torchgrow.bodies.gym.params.held_out_seeds``: growth
draws below 2**30, these lie above), one episode each, on the body the file
records (its normalisation statistics included), in the vectorization it records
(``sync``, or ``batch``, which gives the same episodes) so that episode i is exactly
``gymnasium.make(env_id)`` reset with seed i.
Errors print one line and exit with 2.  docs/gym.md.
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path
from typing import TextIO

from torchgrow.bodies.gym.body import GymBody
from torchgrow.bodies.gym.params import held_out_seeds
from torchgrow.cli.simulate import UsageError, build_body
from torchgrow.engine import simulate_network
from torchgrow.network.file import NetworkFileError, load_network


def held_out_returns(network_file: str | Path, episodes: int = 100, seed: int = 0) -> list[float]:
    """The return of each of ``episodes`` held-out episodes (block ``seed``) of the network in ``network_file``."""
    network, data = load_network(Path(network_file))
    body = build_body(data.get("body"), {}, str(network_file))
    if not isinstance(body, GymBody):
        raise UsageError(f"{network_file}: grown on body {body.name!r}; a held-out return needs body=gym")
    scored = body.with_seeds(held_out_seeds(episodes, seed))
    sim = simulate_network(network, scored)
    per = sim.extras.get("episode_fitness")
    return [float(v) for v in (per[0] if per is not None else sim.fitness)]


def held_out_return(network_file: str | Path, episodes: int = 100, seed: int = 0) -> float:
    """The mean return of the network in ``network_file`` over ``episodes`` episodes never used in growth (5.5)."""
    returns = held_out_returns(network_file, episodes, seed)
    return sum(returns) / len(returns)


def run(argv: list[str] | None = None, *, stream: TextIO | None = None) -> int:
    """Print the held-out return of a network file; 0, or 2 after a one-line error."""
    out = stream or sys.stdout
    p = argparse.ArgumentParser(prog="held_out", description="A body=gym network's return on held-out episodes.")
    p.add_argument("network_file", type=Path)
    p.add_argument("--episodes", type=int, default=100)
    p.add_argument("--seed", type=int, default=0, help="which block of held-out seeds (default 0)")
    args = p.parse_args(argv)
    try:
        returns = held_out_returns(args.network_file, args.episodes, args.seed)
    except (NetworkFileError, UsageError, ValueError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    mean = sum(returns) / len(returns)
    median = statistics.median(returns)
    print(
        f"held-out return: {mean:.2f} (median {median:.2f}, min {min(returns):g}, max {max(returns):g}, "
        f"{len(returns)} episodes)",
        file=out,
    )
    return 0


def main(argv: list[str] | None = None) -> None:
    """Console entry point: exit with ``run``'s status."""
    sys.exit(run(argv))


if __name__ == "__main__":
    main()
