"""An offscreen OpenGL context for MuJoCo's renderer, and whether one can be made here (headless rendering).

MuJoCo picks its GL backend from the environment variable ``MUJOCO_GL`` once,
when ``mujoco`` is first imported, falling back to GLFW, which needs a display.
Setting ``MUJOCO_GL`` after that import has no effect on ``mujoco.Renderer``;
so ``renderer`` chooses the backend itself: ``MUJOCO_GL`` as it is *now*, or
``egl`` when it is unset (Linux; elsewhere MuJoCo's own choice).
``gl_unavailable_reason`` says, once and cached, whether a context can be made.
"""

from __future__ import annotations

import os
import platform
import subprocess
import sys
import threading
from typing import Any

PROBE_TIMEOUT = 30.0
"""Seconds the GL probe's subprocess may take before it counts as hanging."""

_DISABLED = ("disable", "disabled", "off", "false", "0")
_UNKNOWN = object()
_reason: Any = _UNKNOWN
_lock = threading.Lock()
_PROBE_XML = '<mujoco><worldbody><geom type="sphere" size=".1"/></worldbody></mujoco>'
_PROBE = f"""
import os, sys
try:
    import mujoco
except ImportError:
    print("SKIP")
    sys.exit(0)
try:
    m = mujoco.MjModel.from_xml_string({_PROBE_XML!r})
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    with mujoco.Renderer(m, 16, 16) as r:
        r.update_scene(d)
        r.render()
except Exception as err:
    print("FAIL", type(err).__name__ + ":", " ".join(str(err).split()))
    sys.exit(0)
print("OK")
"""


class RenderUnavailable(RuntimeError):
    """No offscreen OpenGL context can be made: rendering is impossible on this machine."""


def _backend() -> str:
    """The GL backend to render with: ``MUJOCO_GL`` as now set, ``egl`` when unset."""
    return os.environ.get("MUJOCO_GL", "").lower().strip() or "egl"


def _one_line(text: str, limit: int = 200) -> str:
    line = " ".join(str(text).split())
    return line if len(line) <= limit else line[: limit - 3] + "..."


def _context_class() -> Any:
    """The GLContext class for ``_backend()``, or None to keep the one MuJoCo chose at import."""
    name = _backend()
    if name in _DISABLED:
        raise RenderUnavailable(f"rendering disabled (MUJOCO_GL={name})")
    if platform.system() != "Linux" or name not in ("egl", "osmesa"):
        return None
    try:
        if name == "egl":
            from mujoco.egl import GLContext
        else:
            from mujoco.osmesa import GLContext
    except Exception as err:  # a missing libEGL / libOSMesa or PyOpenGL, or a clashing PYOPENGL_PLATFORM
        detail = _one_line(f"{type(err).__name__}: {err}")
        raise RenderUnavailable(f"no OpenGL context (MUJOCO_GL={name}): {detail}") from err
    return GLContext


def renderer(model: Any, height: int, width: int) -> Any:
    """A ``mujoco.Renderer`` on the backend ``_backend()`` names, whatever MuJoCo chose at import."""
    import mujoco

    cls = _context_class()
    module = sys.modules.get(mujoco.Renderer.__module__)
    gl = getattr(module, "gl_context", None)
    with _lock:
        if cls is None or gl is None or getattr(gl, "GLContext", None) is cls:
            return mujoco.Renderer(model, height, width)
        saved = gl.GLContext
        gl.GLContext = cls  # read once, in Renderer.__init__: the renderer keeps its context
        try:
            return mujoco.Renderer(model, height, width)
        finally:
            gl.GLContext = saved


def _probe_subprocess() -> str | None:
    """Try a context in a child process first: a driver that crashes or hangs takes only the child down."""
    env = {**os.environ, "MUJOCO_GL": _backend()}
    try:
        out = subprocess.run(
            [sys.executable, "-c", _PROBE], env=env, capture_output=True, text=True, timeout=PROBE_TIMEOUT
        )
    except subprocess.TimeoutExpired:
        return f"no OpenGL context (MUJOCO_GL={_backend()}): the GL probe hung for {PROBE_TIMEOUT:g} s"
    except OSError:
        return None  # no interpreter to run the probe in: leave it to the in-process try
    lines = out.stdout.strip().splitlines()
    last = lines[-1] if lines else ""
    if last in ("OK", "SKIP"):
        return None
    if last.startswith("FAIL "):
        return f"no OpenGL context (MUJOCO_GL={_backend()}): {_one_line(last[5:])}"
    tail = (out.stderr.strip().splitlines() or [""])[-1]
    return f"no OpenGL context (MUJOCO_GL={_backend()}): the GL probe died (exit {out.returncode}) {_one_line(tail)}"


def _probe() -> str | None:
    try:
        import mujoco
    except ImportError:
        return "no MuJoCo: pip install 'torchgrow[mujoco]'"
    try:
        _context_class()
    except RenderUnavailable as err:
        return str(err)
    reason = _probe_subprocess()
    if reason is not None:
        return reason
    try:
        model = mujoco.MjModel.from_xml_string(_PROBE_XML)
        data = mujoco.MjData(model)
        mujoco.mj_forward(model, data)
        with renderer(model, 16, 16) as r:
            r.update_scene(data)
            r.render()
    except RenderUnavailable as err:
        return str(err)
    except Exception as err:
        return f"no OpenGL context (MUJOCO_GL={_backend()}): {_one_line(f'{type(err).__name__}: {err}')}"
    return None


def gl_unavailable_reason() -> str | None:
    """None when an offscreen OpenGL context can be made, else a one-line reason (probed once, then cached).

    The probe runs in a child process first (a crashing or hanging GL driver
    cannot take this process down), then once in this process.
    """
    global _reason
    if _reason is _UNKNOWN:
        _reason = _probe()
    return _reason
