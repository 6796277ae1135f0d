"""``BatchedLocomotion`` behind the vector API ``body=gym`` steps (``torchgrow/bodies/gym/vector.py``)."""

from __future__ import annotations

from typing import Any

from torchgrow.bodies.gym.locomotion.batched import BatchedLocomotion
from torchgrow.bodies.gym.vector import SeededVector


class BatchedVector(SeededVector):
    """``n`` copies of a v5 locomotion env with the Gymnasium vector API (``reset``, ``step``, ``close``)."""

    def __init__(self, env_id: str, n: int, *, threads: int | None = None, **v5_kwargs: Any) -> None:
        """The batch of ``n`` copies of ``env_id`` (``BatchedLocomotion``'s arguments and refusals)."""
        super().__init__(BatchedLocomotion(env_id, n, threads=threads, **v5_kwargs))
