"""Filmstrip PNG and GIF of a physics body's episode (torchgrow.bodies.mujoco.render, thesis 5.4)."""

from __future__ import annotations

import numpy as np
import pytest
import torch

pytest.importorskip("mujoco")

from torchgrow.bodies import make_body  # noqa: E402
from torchgrow.bodies.mujoco import gl, render  # noqa: E402

pytestmark = pytest.mark.integration  # MuJoCo rendering

STEPS = 100


def need_gl() -> None:
    """Skip (never fail) a test that renders when this machine has no offscreen GL context."""
    reason = render.gl_unavailable_reason()
    if reason is not None:
        pytest.skip(reason)


def trot(body, steps: int = STEPS, half: int = 25) -> torch.Tensor:
    """Scripted commands (T, n_actuators): diagonal pairs alternate every ``half`` steps, swing legs lifted (2 DOF)."""
    phase = (torch.arange(steps) // half) % 2 == 0
    n = len(body.legs.names)
    hips = torch.zeros(steps, n, dtype=torch.bool)
    if n == 4:  # FL, FR, RL, RR: FL + RR push while FR + RL swing, then swap
        hips[:, 0], hips[:, 3] = phase, phase
        hips[:, 1], hips[:, 2] = ~phase, ~phase
    else:  # the mudskipper's two front legs alternate
        hips[:, 0], hips[:, 1] = phase, ~phase
    return hips if body.dof == 1 else torch.cat([hips, ~hips], dim=1)


@pytest.fixture(scope="module")
def quadruped():
    return make_body("mujoco_quadruped", dof=1, steps=STEPS, threads=1)


def test_reason_is_none_or_one_line_and_cached():
    reason = render.gl_unavailable_reason()
    assert reason is None or (isinstance(reason, str) and reason and "\n" not in reason)
    assert render.gl_unavailable_reason() is reason


def test_disabled_backend_gives_a_reason(monkeypatch):
    monkeypatch.setenv("MUJOCO_GL", "off")
    monkeypatch.setattr(gl, "_reason", gl._UNKNOWN)
    reason = render.gl_unavailable_reason()
    assert reason == "rendering disabled (MUJOCO_GL=off)"


def test_frames_have_the_size_and_count_and_show_motion(quadruped):
    need_gl()
    frames, steps = render.episode_frames(quadruped, trot(quadruped), every=30, width=160, height=120)
    assert steps == [0, 30, 60, 90, 100]  # every 30 steps from the start pose, plus the final step
    assert len(frames) == len(steps)
    for frame in frames:
        assert frame.shape == (120, 160, 3) and frame.dtype == np.uint8
    assert frames[0].std() > 5  # a scene, not a blank buffer
    diff = np.abs(frames[0].astype(int) - frames[-1].astype(int)).mean()
    assert diff > 1.0, "the first and last frames are (nearly) identical: nothing moved"


@pytest.mark.parametrize(("name", "dof"), [("mujoco_quadruped", 1), ("mujoco_quadruped", 2), ("mujoco_biped", 1)])
def test_replay_is_the_episode_the_batch_computes(name, dof):
    need_gl()
    body = make_body(name, dof=dof, steps=STEPS, threads=1)
    fire = trot(body)
    replay = render.episode_replay(body, fire, every=50, width=64, height=48)
    assert replay.steps == [0, 50, 100]
    batch = body.rollout(fire[:, None, :])
    # the torso's x in the last rendered frame, from the start pose's, is the batch's displacement
    rendered = replay.torso_x[-1] - replay.torso_x[0]
    assert rendered == pytest.approx(float(batch.extras["distance"][0]), abs=1e-6)
    assert torch.equal(replay.rollout.fitness, batch.fitness)
    # and the check discriminates: other commands (the trot's phases swapped, one step late) go elsewhere
    other = body.rollout(torch.cat([fire[:1], fire[:-1]])[:, None, :])
    assert abs(float(other.extras["distance"][0]) - rendered) > 1e-5


def test_save_filmstrip_writes_a_png_and_a_gif(quadruped, tmp_path):
    need_gl()
    from PIL import Image

    png, gif = tmp_path / "out" / "strip.png", tmp_path / "out" / "episode.gif"
    reason = render.save_filmstrip(
        quadruped, trot(quadruped), png, gif, frames=4, title="trot", width=160, height=120, gif_every=10
    )
    assert reason is None
    assert sorted(p.name for p in png.parent.iterdir()) == ["episode.gif", "strip.png"]  # no temporaries left
    with Image.open(png) as im:
        assert im.format == "PNG" and im.mode == "RGB"
        assert im.size[0] == 4 * 160 + 5 * 4  # four frames in one row, 4 px apart
        assert im.size[1] > 120
    with Image.open(gif) as im:
        assert im.format == "GIF" and im.size == (160, 120)
        assert im.n_frames == 11  # steps 0, 10, ..., 100
        assert im.info.get("loop") == 0


def test_filmstrip_image_is_hwc_uint8(quadruped):
    need_gl()
    image = render.filmstrip_image(quadruped, trot(quadruped, steps=20), frames=2, width=64, height=48)
    assert image is not None and image.dtype == np.uint8
    assert image.ndim == 3 and image.shape[2] == 3
    assert image.shape[1] == 2 * 64 + 3 * 4


def test_filmstrip_layout_and_captions():
    frames = [np.full((40, 60, 3), 255, dtype=np.uint8) for _ in range(8)]  # white: any dark pixel is text
    steps = list(range(0, 80, 10))
    strip = render.filmstrip(frames, steps, seconds_per_step=0.01, title="eight frames")
    assert strip.dtype == np.uint8 and strip.ndim == 3 and strip.shape[2] == 3
    assert strip.shape[1] == 4 * 60 + 5 * 4  # eight frames: two rows of four
    untitled = render.filmstrip(frames, steps, seconds_per_step=0.01)
    assert untitled.shape[1] == strip.shape[1] and untitled.shape[0] < strip.shape[0]  # the title line
    assert (untitled < 128).any()  # the captions
    one_row = render.filmstrip(frames[:3], steps[:3], seconds_per_step=0.01)
    assert one_row.shape[1] == 3 * 60 + 4 * 4 and one_row.shape[0] < untitled.shape[0]
    with pytest.raises(ValueError):
        render.filmstrip(frames, [0, 1], seconds_per_step=0.01)


@pytest.mark.parametrize("how", ["function", "cache"])
def test_without_gl_nothing_is_written(quadruped, tmp_path, monkeypatch, how):
    reason = "no OpenGL context (MUJOCO_GL=egl): test"
    if how == "function":
        monkeypatch.setattr(render, "gl_unavailable_reason", lambda: reason)
    else:
        monkeypatch.setattr(gl, "_reason", reason)
    fire = trot(quadruped)
    got = render.save_filmstrip(quadruped, fire, tmp_path / "strip.png", tmp_path / "episode.gif")
    assert got == reason and "\n" not in got
    assert list(tmp_path.iterdir()) == []
    assert render.filmstrip_image(quadruped, fire) is None
    with pytest.raises(render.RenderUnavailable, match="test"):
        render.episode_frames(quadruped, fire, every=10)


def test_commands_of_one_candidate_are_required(quadruped):
    with pytest.raises(ValueError, match="one candidate"):
        render.episode_frames(quadruped, torch.zeros(10, 1, 4, dtype=torch.bool), every=5)
    with pytest.raises(ValueError, match="n_actuators=4"):
        render.episode_frames(quadruped, torch.zeros(10, 8, dtype=torch.bool), every=5)
