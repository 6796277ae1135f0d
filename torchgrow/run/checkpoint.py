"""Checkpoints: everything needed to continue a growth run after a kill (thesis 5.6 runs are long).

A checkpoint holds the growth state, the generator's state, the run's config and the
byte length of every TensorBoard event file (the logger's position).  It is written with
``torch.save`` atomically (temporary file, fsync, rename) and read with
``torch.load(weights_only=True)``; only the last ``keep`` are kept.  ``TORCHGROW_FAULT``
injects a kill mid-write for the tests.

What it holds, when it is written, resume and fault injection: docs/reliability.md.
"""

from __future__ import annotations

import io
import os
import signal
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import torch

from torchgrow.files.atomic import fsync_dir
from torchgrow.growth import GrowthObserver, GrowthState

CHECKPOINT_VERSION = 1


class CheckpointError(RuntimeError):
    """No usable checkpoint, or one that does not belong to this run."""


@dataclass(frozen=True)
class Checkpoint:
    """A loaded checkpoint."""

    state: GrowthState
    rng: torch.Tensor
    config: dict[str, Any]
    events: dict[str, int]
    sequence: int


class Checkpointer(GrowthObserver):
    """Writes a run's checkpoints into ``<run_dir>/checkpoints`` and prunes old ones.

    As a growth observer it saves at every ``checkpoint`` event of the loop;
    ``flush`` (the dashboard's writer's) is called first, so the recorded
    event-file sizes are current.
    """

    def __init__(
        self,
        run_dir: str | Path,
        *,
        config: dict[str, Any],
        keep: int = 3,
        start: int = 0,
        flush: Callable[[], None] | None = None,
    ) -> None:
        self.flush = flush
        self.dir = Path(run_dir) / "checkpoints"
        self.dir.mkdir(parents=True, exist_ok=True)
        self.config = config
        self.keep = keep
        self.sequence = start
        self.events_dir = Path(run_dir) / "tb"
        self._fault = _fault_at()

    def checkpoint(self, state: GrowthState, generator: torch.Generator) -> None:
        """The loop's checkpoint event: save one (``flush`` first)."""
        self.save(state, generator, flush=self.flush)

    def save(self, state: GrowthState, generator: torch.Generator, flush: Any = None) -> Path:
        """Write one checkpoint of ``state`` (``flush()`` first makes the event files current)."""
        if flush is not None:
            flush()
        self.sequence += 1
        payload = {
            "version": CHECKPOINT_VERSION,
            "sequence": self.sequence,
            "config": self.config,
            "state": state.to_dict(),
            "rng": generator.get_state().cpu(),
            "events": event_sizes(self.events_dir),
        }
        buffer = io.BytesIO()
        torch.save(payload, buffer)
        path = self.dir / f"ckpt-{self.sequence:06d}.pt"
        self._write(path, buffer.getvalue())
        for old in sorted(self.dir.glob("ckpt-*.pt"))[: -self.keep]:
            old.unlink()
        return path

    def _write(self, path: Path, data: bytes) -> None:
        tmp = path.with_name(f".{path.name}.tmp")
        with open(tmp, "wb") as fh:
            if self._fault == self.sequence:
                fh.write(data[: len(data) // 2])
                fh.flush()
                os.kill(os.getpid(), signal.SIGKILL)
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
        fsync_dir(path.parent)


def _fault_at() -> int | None:
    spec = os.environ.get("TORCHGROW_FAULT", "")
    if spec.startswith("checkpoint:"):
        return int(spec.split(":", 1)[1])
    return None


def event_sizes(log_dir: Path) -> dict[str, int]:
    """Byte length of every TensorBoard event file in ``log_dir`` (the logger's position)."""
    if not log_dir.is_dir():
        return {}
    return {p.name: p.stat().st_size for p in sorted(log_dir.glob("events.out.tfevents.*"))}


def rewind_events(log_dir: Path, sizes: dict[str, int]) -> None:
    """Cut the event files back to a checkpoint's position: truncate those it knew, delete later ones.

    Events are appended record by record, so what was logged after the
    checkpoint is exactly the bytes past its recorded length: the resumed run
    logs it again, with no gap and no duplicate.
    """
    for path in sorted(log_dir.glob("events.out.tfevents.*")):
        if path.name in sizes:
            with open(path, "r+b") as fh:
                fh.truncate(sizes[path.name])
        else:
            path.unlink()


def load_latest(run_dir: str | Path, *, device: str | None = None) -> Checkpoint:
    """The newest readable checkpoint of a run; ``CheckpointError`` if there is none."""
    ckdir = Path(run_dir) / "checkpoints"
    files = sorted(ckdir.glob("ckpt-*.pt"), reverse=True)
    if not files:
        raise CheckpointError(f"{run_dir}: no checkpoint to resume from (looked in {ckdir})")
    errors = []
    for path in files:
        try:
            data = torch.load(path, map_location="cpu", weights_only=True)
            if data.get("version") != CHECKPOINT_VERSION:
                raise CheckpointError(f"checkpoint version {data.get('version')!r}, expected {CHECKPOINT_VERSION}")
            dev = device or data["config"].get("device", "cpu")
            return Checkpoint(
                GrowthState.from_dict(data["state"], dev), data["rng"], data["config"], data["events"], data["sequence"]
            )
        except Exception as err:  # a damaged file: fall back to the one before it
            errors.append(f"{path.name}: {err}")
    raise CheckpointError(f"{run_dir}: no readable checkpoint ({'; '.join(errors)})")
