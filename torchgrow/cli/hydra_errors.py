"""Hydra's and OmegaConf's composition errors as one line naming the override, the key and what is allowed.

Hydra reports a bad command line in several lines ending with advice about
``HYDRA_FULL_ERROR``; torchgrow's command line says it in one (exit status 2).
"""

from __future__ import annotations

import re

from hydra.errors import MissingConfigException, OverrideParseException


def _first_line(text: str) -> str:
    return next((line.strip() for line in str(text).splitlines() if line.strip()), "")


def _missing(err: MissingConfigException, override: str) -> str:
    """An unknown option of a config group: the group, the option and the group's options."""
    text = str(err)
    found = re.search(r"Could not find '([^']+)'", text)
    options = list(err.options or []) or re.findall(r"^\t(\S+)$", text, flags=re.M)
    if found and "/" in found.group(1):
        group, option = found.group(1).rsplit("/", 1)
        allowed = f"; {group} accepts: {', '.join(options)}" if options else f"; no option of {group} exists"
        return f"{override or group + '=' + option}: no such option '{option}' in conf/{group}/{allowed}"
    return f"{override}: {_first_line(text)}"


def unparsable(override: str, err: Exception) -> str:
    """An override Hydra's grammar cannot read, and why."""
    return f"{override}: not a valid override ({_first_line(str(err))}); expected key=value, e.g. seed=3"


def one_line(err: Exception, override: str = "") -> str:
    """``err`` (raised composing ``override``, or the whole command line when empty) as one line."""
    if isinstance(err, MissingConfigException):
        return _missing(err, override)
    if isinstance(err, OverrideParseException):
        return unparsable(override, err)
    cause = err.__cause__ or err
    key = getattr(cause, "full_key", None)
    reason = _first_line(str(cause))
    if "not in" in reason and key:
        reason = f"unknown key '{key}'"
    where = override or (key or "config")
    if key and key not in where:
        where = f"{where} ({key})"
    return f"{where}: {reason}"
