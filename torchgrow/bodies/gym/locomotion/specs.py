"""What differs between Gymnasium's five MuJoCo v5 locomotion environments: the constants of each.

Every number here is read from the installed gymnasium's source, the file each spec names
(``gymnasium/envs/mujoco/<env>_v5.py``, gymnasium 1.4): the constructor's keyword defaults, how
``reset_model`` draws the start state, what ``_get_obs`` drops and clips, which body's position gives
the forward velocity, and which ``is_healthy`` the env has.  The terms themselves are ``terms.py``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

INF = float("inf")


@dataclass(frozen=True)
class LocomotionSpec:
    """One v5 environment's constants (``source``: the gymnasium file they are read from)."""

    env_id: str
    source: str
    defaults: Mapping[str, Any]
    """The v5 constructor's keyword arguments and their defaults, rendering options left out."""
    skipped_qpos: int
    """Leading qpos entries ``exclude_current_positions_from_observation`` drops (the x, or the x and y)."""
    planar: bool
    """The env reports a y velocity beside the x one (Swimmer, Ant: ``xy_velocity``)."""
    body_position: bool
    """The velocity is the ``main_body``'s ``xpos`` (Ant), not the first qpos entries."""
    qvel_normal: bool
    """``reset_model`` adds ``reset_noise_scale * standard_normal`` to qvel (else uniform noise)."""
    qvel_clip: float | None
    """``_get_obs`` clips qvel to [-clip, clip] (Hopper, Walker2d: 10)."""
    health: str | None
    """Which ``is_healthy`` the env has: ``"hopper"``, ``"walker2d"``, ``"ant"``, or None (always healthy)."""
    contact: bool
    """The env reads ``cfrc_ext`` (after ``mj_rnePostConstraint``): Ant's contact cost and observation."""


def _spec(env_id: str, module: str, defaults: dict[str, Any], **fields: Any) -> LocomotionSpec:
    source = f"gymnasium/envs/mujoco/{module}.py"
    return LocomotionSpec(env_id, source, MappingProxyType(defaults), **fields)


_SHARED = {"forward_reward_weight": 1.0, "exclude_current_positions_from_observation": True}

SPECS: Mapping[str, LocomotionSpec] = MappingProxyType(
    {
        s.env_id: s
        for s in (
            _spec(
                "Swimmer-v5",
                "swimmer_v5",
                {
                    "xml_file": "swimmer.xml",
                    "frame_skip": 4,
                    **_SHARED,
                    "ctrl_cost_weight": 1e-4,
                    "reset_noise_scale": 0.1,
                },
                skipped_qpos=2,
                planar=True,
                body_position=False,
                qvel_normal=False,
                qvel_clip=None,
                health=None,
                contact=False,
            ),
            _spec(
                "Hopper-v5",
                "hopper_v5",
                {
                    "xml_file": "hopper.xml",
                    "frame_skip": 4,
                    **_SHARED,
                    "ctrl_cost_weight": 1e-3,
                    "healthy_reward": 1.0,
                    "terminate_when_unhealthy": True,
                    "healthy_state_range": (-100.0, 100.0),
                    "healthy_z_range": (0.7, INF),
                    "healthy_angle_range": (-0.2, 0.2),
                    "reset_noise_scale": 5e-3,
                },
                skipped_qpos=1,
                planar=False,
                body_position=False,
                qvel_normal=False,
                qvel_clip=10.0,
                health="hopper",
                contact=False,
            ),
            _spec(
                "HalfCheetah-v5",
                "half_cheetah_v5",
                {
                    "xml_file": "half_cheetah.xml",
                    "frame_skip": 5,
                    **_SHARED,
                    "ctrl_cost_weight": 0.1,
                    "reset_noise_scale": 0.1,
                },
                skipped_qpos=1,
                planar=False,
                body_position=False,
                qvel_normal=True,
                qvel_clip=None,
                health=None,
                contact=False,
            ),
            _spec(
                "Walker2d-v5",
                "walker2d_v5",
                {
                    "xml_file": "walker2d_v5.xml",
                    "frame_skip": 4,
                    **_SHARED,
                    "ctrl_cost_weight": 1e-3,
                    "healthy_reward": 1.0,
                    "terminate_when_unhealthy": True,
                    "healthy_z_range": (0.8, 2.0),
                    "healthy_angle_range": (-1.0, 1.0),
                    "reset_noise_scale": 5e-3,
                },
                skipped_qpos=1,
                planar=False,
                body_position=False,
                qvel_normal=False,
                qvel_clip=10.0,
                health="walker2d",
                contact=False,
            ),
            _spec(
                "Ant-v5",
                "ant_v5",
                {
                    "xml_file": "ant.xml",
                    "frame_skip": 5,
                    **_SHARED,
                    "forward_reward_weight": 1,
                    "ctrl_cost_weight": 0.5,
                    "contact_cost_weight": 5e-4,
                    "healthy_reward": 1.0,
                    "main_body": 1,
                    "terminate_when_unhealthy": True,
                    "healthy_z_range": (0.2, 1.0),
                    "contact_force_range": (-1.0, 1.0),
                    "reset_noise_scale": 0.1,
                    "include_cfrc_ext_in_observation": True,
                },
                skipped_qpos=2,
                planar=True,
                body_position=True,
                qvel_normal=True,
                qvel_clip=None,
                health="ant",
                contact=True,
            ),
        )
    }
)
"""The five environments by Gymnasium id."""

RENDERING = (
    "default_camera_config",
    "render_mode",
    "width",
    "height",
    "camera_id",
    "camera_name",
    "max_geom",
    "visual_options",
)
"""Keywords the v5 constructors (and ``MujocoEnv``) take for rendering only: nothing here renders."""


def spec_of(env_id: str) -> LocomotionSpec:
    """The spec of Gymnasium id ``env_id``; a ValueError naming it and the ids reproduced otherwise."""
    if env_id not in SPECS:
        raise ValueError(f"env_id {env_id!r} is not reproduced: choose one of {', '.join(SPECS)}")
    return SPECS[env_id]


def options(spec: LocomotionSpec, overrides: Mapping[str, Any]) -> dict[str, Any]:
    """The v5 defaults of ``spec`` with ``overrides``; an unknown keyword is a ValueError naming it and the rest."""
    for key in overrides:
        if key in RENDERING:
            raise ValueError(f"{spec.env_id}: {key!r} is a rendering option, and the batched env does not render")
        if key not in spec.defaults:
            raise ValueError(
                f"{spec.env_id}: unknown keyword {key!r}; the {spec.source} constructor's keywords reproduced"
                f" here are {', '.join(spec.defaults)}"
            )
    merged = {**spec.defaults, **overrides}
    for key in ("healthy_state_range", "healthy_z_range", "healthy_angle_range", "contact_force_range"):
        if key in merged and len(tuple(merged[key])) != 2:
            raise ValueError(f"{spec.env_id}: {key} must be a (min, max) pair, got {merged[key]!r}")
    if not isinstance(merged["frame_skip"], int) or merged["frame_skip"] < 1:
        raise ValueError(f"{spec.env_id}: frame_skip must be a positive int, got {merged['frame_skip']!r}")
    return merged
