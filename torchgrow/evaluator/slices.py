"""A decoded population cut into contiguous slices, one per actor, and put back in population order.

Each slice is a copy of its rows (a sliced tensor would pickle its whole
storage, sending every actor the whole population).  Slices differ in size by
at most one candidate; an actor with no candidate left gets no slice.
"""

from __future__ import annotations

import torch

from torchgrow.evolve.genome import Candidates


def bounds(population: int, parts: int) -> list[tuple[int, int]]:
    """Contiguous ``[start, stop)`` ranges covering ``range(population)`` in order, at most ``parts``, none empty."""
    share, rest = divmod(population, parts)
    out, start = [], 0
    for k in range(parts):
        stop = start + share + (1 if k < rest else 0)
        if stop > start:
            out.append((start, stop))
        start = stop
    return out


def take(cand: Candidates, start: int, stop: int) -> Candidates:
    """Candidates ``start`` to ``stop - 1`` of ``cand``, as tensors of their own."""
    return Candidates(
        cand.w_s[start:stop].clone(),
        cand.w_n[start:stop].clone(),
        {k: v[start:stop].clone() for k, v in cand.params.items()},
        list(cand.outputs),
        cand.sweep,
    )


def join(parts: list[torch.Tensor]) -> torch.Tensor:
    """The slices' fitness (each (P_k,)) as one (P,) tensor, in population order."""
    return torch.cat(parts) if len(parts) > 1 else parts[0]
