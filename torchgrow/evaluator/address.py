"""A Ray cluster's address (``evaluator.address``): its form, and whether a cluster answers there.

``local`` needs nothing; ``auto`` must find a cluster started on this machine
(``ray start --head``); ``host:port`` must accept a TCP connection (the Ray
head's GCS port, 6379 by default).  Checked by ``validate`` before any work, so
an unreachable cluster stops a run before its directory is written.
"""

from __future__ import annotations

import socket

PROBE_S = 3.0
"""Seconds a reachability probe waits for the head to accept a connection."""

EXPECTED = "expected local, auto or host:port (the head of a running Ray cluster, e.g. 10.0.0.1:6379)"


def host_port(address: str) -> tuple[str, int] | None:
    """``(host, port)`` of a ``host:port`` address; None for ``local`` and ``auto``; ValueError otherwise."""
    if address in ("local", "auto"):
        return None
    host, colon, port = address.rpartition(":")
    if not colon or not host or "/" in host or not port.isdigit() or not 0 < int(port) < 65536:
        raise ValueError(f"evaluator.address={address!r}: {EXPECTED}")
    return host.strip("[]"), int(port)


def _auto_address() -> str:
    """The address of the Ray cluster running on this machine (as ``ray.init(address='auto')`` finds it)."""
    from ray._private.services import canonicalize_bootstrap_address

    try:
        found = canonicalize_bootstrap_address("auto")
    except ConnectionError:
        found = None
    if found is None:
        raise ValueError(
            "evaluator.address='auto': no running Ray cluster found on this machine; start one with "
            "`ray start --head`, or use evaluator.address=local (a private one) or host:port"
        )
    return found


def check_reachable(address: str, *, timeout: float = PROBE_S) -> None:
    """Raise ValueError (naming the key) unless ``address`` is ``local`` or a Ray head answers there."""
    target = host_port(address if address != "auto" else _auto_address())
    if target is None:
        return
    try:
        with socket.create_connection(target, timeout=timeout):
            pass
    except OSError as err:
        reason = err.strerror or type(err).__name__
        raise ValueError(
            f"evaluator.address={address!r}: no Ray cluster answers at {target[0]}:{target[1]} ({reason}); {EXPECTED}"
        ) from None
