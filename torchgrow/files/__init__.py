"""Writing files safely: ``atomic`` (a kill leaves the old file or the new one) and ``writable`` (asked first)."""

from torchgrow.files.atomic import atomic_write_bytes, atomic_write_text, fsync_dir
from torchgrow.files.writable import unwritable

__all__ = ["atomic_write_bytes", "atomic_write_text", "fsync_dir", "unwritable"]
