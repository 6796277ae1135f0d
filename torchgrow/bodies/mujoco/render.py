"""Pictures of a physics body's episode: a filmstrip PNG and an animated GIF (thesis 5.4).

The body is the thesis' robot under physics (5.4); these helpers replay one
candidate's command sequence through a one-candidate episode of the body
(``body.start(1, ...)``, the very episode ``body.rollout`` computes) and render
the simulation from the side with a still camera that frames the torso's
whole path (found by a dry run of the same commands), so that forward motion
(+x) runs left to right over the checkered floor.

Headless rendering needs an offscreen OpenGL context (``torchgrow.bodies.mujoco.gl``);
without one the ``save_*`` and ``*_image`` helpers write nothing and return
the reason or None, and ``episode_frames`` raises ``RenderUnavailable``.
"""

from __future__ import annotations

import logging
import math
import os
import threading
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch

from torchgrow.bodies.base import Rollout
from torchgrow.bodies.mujoco.gl import RenderUnavailable, gl_unavailable_reason
from torchgrow.bodies.mujoco.gl import renderer as _renderer

logging.getLogger("OpenGL").setLevel(logging.WARNING)  # PyOpenGL's INFO lines would reach a Hydra run's console

CAMERA_DISTANCE = 0.9
"""The camera's least distance from the middle of the torso's path (m); a longer path backs it off."""
CAMERA_ELEVATION = -20.0
"""Degrees: the camera looks slightly down on the robot."""
CAMERA_AZIMUTH = 90.0
"""Degrees: the camera looks along +y, at the robot's right side, so +x (forward) runs left to right."""
GIF_EVERY = 5
"""Network steps between the GIF's frames (the GIF plays in real time)."""


@dataclass(frozen=True)
class Replay:
    """One candidate's episode replayed and rendered: frames, their steps, the torso's x in each, the rollout."""

    frames: list[np.ndarray]
    steps: list[int]
    torso_x: list[float]
    rollout: Rollout


# --- replaying an episode ---


def _commands(body: Any, fire: torch.Tensor | np.ndarray) -> torch.Tensor:
    fire = torch.as_tensor(fire).detach().to("cpu")
    if fire.dim() != 2 or fire.shape[1] != body.n_actuators or fire.shape[0] < 1:
        raise ValueError(
            f"fire: expected the commands (T, n_actuators={body.n_actuators}) of one candidate, "
            f"got shape {tuple(fire.shape)}"
        )
    return fire.to(torch.bool)


def _path(body: Any, fire: torch.Tensor) -> tuple[float, float, float]:
    """The torso's x range (start to farthest) and mean y over the episode of ``fire``, from a dry run."""
    ep = body.start(1, device=torch.device("cpu"), dtype=torch.float32)
    xs, ys = [float(ep.qpos[0, 0])], [float(ep.qpos[0, 1])]
    for k in range(fire.shape[0]):
        ep.step(fire[k : k + 1])
        xs.append(float(ep.qpos[0, 0]))
        ys.append(float(ep.qpos[0, 1]))
    return min(xs), max(xs), sum(ys) / len(ys)


def _camera(body: Any, fire: torch.Tensor) -> Any:
    """A still side camera that frames the torso's whole path, so the ground stays put and the robot moves."""
    import mujoco

    lo, hi, y = _path(body, fire)
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.lookat[:] = ((lo + hi) / 2, y, 0.05)
    cam.distance = max(CAMERA_DISTANCE, 0.6 + 1.1 * (hi - lo))
    cam.elevation, cam.azimuth = CAMERA_ELEVATION, CAMERA_AZIMUTH
    return cam


def _replay(body: Any, fire: torch.Tensor, at: Iterable[int], width: int, height: int) -> Replay:
    """Play ``fire`` (T, n_actuators) through a 1-candidate episode, rendering after the steps in ``at``."""
    import mujoco

    reason = gl_unavailable_reason()
    if reason is not None:
        raise RenderUnavailable(reason)
    at = set(at)
    frames: list[np.ndarray] = []
    steps: list[int] = []
    xs: list[float] = []
    cam = _camera(body, fire)
    ep = body.start(1, device=torch.device("cpu"), dtype=torch.float32)
    model = ep.sim.get_model(0)
    data = None
    with _renderer(model, height, width) as renderer:

        def grab(step: int) -> None:
            nonlocal data
            data = ep.sim.get_data(0, data)  # the state only: derived fields need mj_forward (non-persistent batch)
            mujoco.mj_forward(model, data)
            renderer.update_scene(data, camera=cam)
            frames.append(renderer.render().copy())
            steps.append(step)
            xs.append(float(data.qpos[0]))

        if 0 in at:
            grab(0)
        for k in range(fire.shape[0]):
            ep.step(fire[k : k + 1])
            if k + 1 in at:
                grab(k + 1)
    return Replay(frames, steps, xs, ep.finish())


def _every(total: int, every: int) -> list[int]:
    if isinstance(every, bool) or not isinstance(every, int) or every < 1:
        raise ValueError(f"every={every!r}: expected an integer >= 1 (network steps between frames)")
    return sorted(set(range(0, total + 1, every)) | {total})


def _spread(total: int, n: int) -> list[int]:
    """``n`` steps evenly spread over 0..total, both ends included (fewer when the episode is short)."""
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise ValueError(f"frames={n!r}: expected an integer >= 1")
    if n == 1:
        return [total]
    return sorted({round(i * total / (n - 1)) for i in range(n)})


def episode_replay(
    body: Any, fire: torch.Tensor | np.ndarray, *, every: int, width: int = 320, height: int = 240
) -> Replay:
    """Replay one candidate's commands ``fire`` (T, n_actuators) and render every ``every`` steps (thesis 5.4).

    Frames are taken at steps 0 (the start pose), ``every``, ``2 * every``, ...
    and at the final step T.  The replay is a 1-candidate episode of the body
    (``body.start``), so ``Replay.rollout`` is what ``body.rollout`` gives that
    candidate and ``Replay.torso_x`` the torso's x (m) in each rendered frame.
    Raises RenderUnavailable (with ``gl_unavailable_reason()``) without GL.
    """
    fire = _commands(body, fire)
    return _replay(body, fire, _every(fire.shape[0], every), width, height)


def episode_frames(
    body: Any, fire: torch.Tensor | np.ndarray, *, every: int, width: int = 320, height: int = 240
) -> tuple[list[np.ndarray], list[int]]:
    """The frames (H, W, 3) uint8 of one candidate's episode every ``every`` steps and at the end, and their steps.

    ``fire`` (T, n_actuators) bool are the candidate's commands, replayed
    through a 1-candidate episode of the body (thesis 5.4); see
    ``episode_replay``.  Raises RenderUnavailable without GL.
    """
    replay = episode_replay(body, fire, every=every, width=width, height=height)
    return replay.frames, replay.steps


# --- the filmstrip ---


def _font(size: int) -> Any:
    from PIL import ImageFont

    try:
        from matplotlib import font_manager

        return ImageFont.truetype(font_manager.findfont("DejaVu Sans"), size)
    except Exception:
        try:
            return ImageFont.load_default(size=size)
        except TypeError:  # Pillow < 10.1: the fixed bitmap font
            return ImageFont.load_default()


def filmstrip(
    frames: Sequence[np.ndarray],
    steps: Sequence[int],
    *,
    seconds_per_step: float,
    title: str = "",
    columns: int | None = None,
) -> np.ndarray:
    """The frames side by side, each captioned with its time "t = 1.20 s", under a title line: (H, W, 3) uint8.

    Up to 4 frames make one row, more two rows (or ``columns`` per row).
    """
    from PIL import Image, ImageDraw

    n = len(frames)
    if n == 0 or len(steps) != n:
        raise ValueError(f"filmstrip: expected as many steps as frames (>= 1), got {len(steps)} and {n}")
    h, w = frames[0].shape[:2]
    if any(f.shape != (h, w, 3) for f in frames):
        raise ValueError("filmstrip: every frame must be (H, W, 3) of the same size")
    cols = columns or (n if n <= 4 else math.ceil(n / 2))
    rows = math.ceil(n / cols)
    pad = 4
    size = max(10, h // 15)
    font, title_font = _font(size), _font(size + 2)
    caption_h = size + 2 * pad
    title_h = size + 2 + 3 * pad if title else pad
    canvas = Image.new("RGB", (cols * w + (cols + 1) * pad, title_h + rows * (h + caption_h)), "white")
    draw = ImageDraw.Draw(canvas)
    if title:
        draw.text((pad, 1.5 * pad), title, fill="black", font=title_font)
    for i, (frame, step) in enumerate(zip(frames, steps, strict=True)):
        r, c = divmod(i, cols)
        x, y = pad + c * (w + pad), title_h + r * (h + caption_h)
        canvas.paste(Image.fromarray(np.ascontiguousarray(frame, dtype=np.uint8)), (x, y))
        caption = f"t = {step * seconds_per_step:.2f} s"
        left, _, right, _ = draw.textbbox((0, 0), caption, font=font)
        draw.text((x + (w - (right - left)) / 2, y + h + pad / 2), caption, fill="black", font=font)
    return np.asarray(canvas, dtype=np.uint8).copy()


def _summary(body: Any, replay: Replay, title: str) -> str:
    distance = float(replay.rollout.extras["distance"][0])
    seconds = replay.steps[-1] * body.seconds_per_step
    line = f"{body.name}: {distance:+.3f} m in {seconds:.2f} s"
    if bool(replay.rollout.extras["flipped"][0]):
        line += f" (flipped, fitness {float(replay.rollout.fitness[0]):+.3f} m)"
    return f"{title}  |  {line}" if title else line


def _strip(body: Any, replay: Replay, at: list[int], title: str) -> np.ndarray:
    index = {s: i for i, s in enumerate(replay.steps)}
    return filmstrip(
        [replay.frames[index[s]] for s in at],
        at,
        seconds_per_step=body.seconds_per_step,
        title=_summary(body, replay, title),
    )


def _write_atomic(path: str | os.PathLike, write: Any) -> str:
    path = os.fspath(path)
    folder, name = os.path.split(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    # a name of this process and thread (not mkstemp's, whose file would keep mode 0600)
    tmp = os.path.join(folder, f".{name}.{os.getpid()}.{threading.get_ident()}.tmp{os.path.splitext(name)[1]}")
    try:
        write(tmp)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise
    return path


def filmstrip_image(
    body: Any,
    fire: torch.Tensor | np.ndarray,
    *,
    frames: int = 8,
    title: str = "",
    width: int = 320,
    height: int = 240,
) -> np.ndarray | None:
    """The filmstrip of one candidate's episode (thesis 5.4) as an (H, W, 3) uint8 array, or None without GL.

    ``frames`` frames evenly spread from the start pose to the final step; the
    title line is ``title`` and the episode's distance.  For TensorBoard:
    ``writer.add_image(tag, image, step, dataformats="HWC")``.
    """
    if gl_unavailable_reason() is not None:
        return None
    fire = _commands(body, fire)
    at = _spread(fire.shape[0], frames)
    try:
        replay = _replay(body, fire, at, width, height)
    except RenderUnavailable:
        return None
    return _strip(body, replay, at, title)


def save_filmstrip(
    body: Any,
    fire: torch.Tensor | np.ndarray,
    png_path: str | os.PathLike,
    gif_path: str | os.PathLike | None = None,
    *,
    frames: int = 8,
    title: str = "",
    width: int = 320,
    height: int = 240,
    gif_every: int = GIF_EVERY,
) -> str | None:
    """Write the filmstrip PNG of one candidate's episode (thesis 5.4), and with ``gif_path`` its animated GIF.

    One replay renders both: the filmstrip's ``frames`` frames and the GIF's
    frame every ``gif_every`` steps (played in real time, looping).  Files are
    written to a temporary name and moved into place.  Returns None, or without
    GL the one-line reason, having written nothing.
    """
    reason = gl_unavailable_reason()
    if reason is not None:
        return reason
    fire = _commands(body, fire)
    total = fire.shape[0]
    strip_at = _spread(total, frames)
    gif_at = _every(total, gif_every) if gif_path is not None else []
    try:
        replay = _replay(body, fire, set(strip_at) | set(gif_at), width, height)
    except RenderUnavailable as err:
        return str(err)
    image = _strip(body, replay, strip_at, title)

    from PIL import Image

    _write_atomic(png_path, lambda tmp: Image.fromarray(image).save(tmp, format="PNG"))
    if gif_path is not None:
        import imageio.v3 as iio

        index = {s: i for i, s in enumerate(replay.steps)}
        movie = np.stack([replay.frames[index[s]] for s in gif_at])
        ms = max(20, round(1000 * gif_every * body.seconds_per_step))
        _write_atomic(gif_path, lambda tmp: iio.imwrite(tmp, movie, extension=".gif", duration=ms, loop=0))
    return None


__all__ = [
    "RenderUnavailable",
    "Replay",
    "episode_frames",
    "episode_replay",
    "filmstrip",
    "filmstrip_image",
    "gl_unavailable_reason",
    "save_filmstrip",
]
