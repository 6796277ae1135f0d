"""Whether a directory can be written, asked before anything is created (a refused run touches nothing)."""

from __future__ import annotations

import os
from pathlib import Path


def unwritable(path: str | Path) -> str | None:
    """Why ``path`` (a file or directory; if it does not exist yet, the nearest directory above it) cannot be
    written, or None.

    Nothing is created: the answer comes from ``os.access`` and the file system's flags.
    """
    where = Path(path).absolute()
    while not where.exists():
        where = where.parent
    if os.access(where, os.W_OK | (os.X_OK if where.is_dir() else 0)):
        return None
    try:
        read_only = bool(os.statvfs(where).f_flag & os.ST_RDONLY)
    except OSError:
        read_only = False
    return f"{where} is on a read-only file system" if read_only else f"{where} is not writable (permission denied)"
