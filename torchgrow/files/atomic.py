"""Atomic file writes: a kill at any moment leaves either the old file or the new one.

Write to a temporary file beside the target, fsync it, rename it over the
target, fsync the directory (POSIX rename is atomic).
"""

from __future__ import annotations

import os
from pathlib import Path


def atomic_write_bytes(path: str | Path, data: bytes) -> Path:
    """Replace ``path`` with ``data`` atomically and durably."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp")
    with open(tmp, "wb") as fh:
        fh.write(data)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)
    fsync_dir(path.parent)
    return path


def atomic_write_text(path: str | Path, text: str) -> Path:
    """Replace ``path`` with ``text`` (UTF-8) atomically and durably."""
    return atomic_write_bytes(path, text.encode())


def fsync_dir(path: str | Path) -> None:
    """Flush a directory entry to disk (so a rename survives a crash)."""
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)
