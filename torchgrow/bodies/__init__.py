"""Bodies: batched robots and environments, and a registry by name (thesis 5.4, 5.5)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from torchgrow.bodies.base import Body, Episode, Rollout
from torchgrow.bodies.dual import DualGaitBody
from torchgrow.bodies.integration import IntegrationBody
from torchgrow.bodies.legged import (
    ACTUATORS,
    GAITS,
    Actuator,
    Biped,
    LeggedBody,
    Quadruped,
    walk_max_fitness,
)
from torchgrow.bodies.mujoco import MujocoBiped, MujocoQuadruped, PhysicsLegged
from torchgrow.bodies.stride import StrideRule, gait_max_fitness
from torchgrow.bodies.vision import PATTERNS, VisionBody

BODIES: dict[str, Callable[..., Body]] = {
    "biped": Biped,
    "quadruped": Quadruped,
    "legged": LeggedBody,
    "vision": VisionBody,
    "dual_gait": DualGaitBody,
    "integration": IntegrationBody,
    "mujoco_quadruped": MujocoQuadruped,
    "mujoco_biped": MujocoBiped,
}


def make_body(name: str, **settings: Any) -> Body:
    """Build the body registered as ``name``; the error lists the registered names."""
    if name not in BODIES:
        raise KeyError(f"unknown body {name!r}; expected one of: {', '.join(BODIES)}")
    return BODIES[name](**settings)


__all__ = [
    "ACTUATORS",
    "BODIES",
    "GAITS",
    "IntegrationBody",
    "Actuator",
    "Biped",
    "Body",
    "DualGaitBody",
    "Episode",
    "MujocoBiped",
    "MujocoQuadruped",
    "PhysicsLegged",
    "LeggedBody",
    "PATTERNS",
    "Quadruped",
    "Rollout",
    "VisionBody",
    "gait_max_fitness",
    "StrideRule",
    "make_body",
    "walk_max_fitness",
]
