"""Bodies: batched robots and environments, and a registry by name (thesis 5.4, 5.5; ``registry.py``)."""

from __future__ import annotations

from torchgrow.bodies.base import Body, Episode, Rollout
from torchgrow.bodies.dual import DualGaitBody
from torchgrow.bodies.gym.body import GymBody
from torchgrow.bodies.gym.params import GymParams
from torchgrow.bodies.integration import IntegrationBody
from torchgrow.bodies.legged.body import (
    ACTUATORS,
    GAITS,
    Actuator,
    Biped,
    LeggedBody,
    Quadruped,
    walk_max_fitness,
)
from torchgrow.bodies.legged.stride import StrideRule, gait_max_fitness
from torchgrow.bodies.mujoco import MujocoBiped, MujocoQuadruped, PhysicsLegged
from torchgrow.bodies.mujoco.params import PhysicsParams
from torchgrow.bodies.registry import (
    BODIES,
    ENTRY_POINTS,
    BodyPluginError,
    BodySpec,
    body_keys,
    body_names,
    is_body,
    make_body,
    register_body,
    unknown_body,
)
from torchgrow.bodies.vision import PATTERNS, VisionBody

for _name, _factory in {
    "biped": Biped,
    "quadruped": Quadruped,
    "legged": LeggedBody,
    "vision": VisionBody,
    "dual_gait": DualGaitBody,
}.items():
    register_body(_name, _factory)
register_body("mujoco_quadruped", MujocoQuadruped, PhysicsParams)
register_body("mujoco_biped", MujocoBiped, PhysicsParams)
register_body("gym", GymBody, GymParams)  # any Gymnasium env with a Box observation (docs/gym.md)
# "integration" is registered by torchgrow.growth.parts, which builds its parts with the engine (8.3)


__all__ = [
    "ACTUATORS",
    "BODIES",
    "ENTRY_POINTS",
    "BodyPluginError",
    "BodySpec",
    "GAITS",
    "IntegrationBody",
    "Actuator",
    "Biped",
    "Body",
    "DualGaitBody",
    "Episode",
    "GymBody",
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
    "body_keys",
    "body_names",
    "is_body",
    "make_body",
    "register_body",
    "unknown_body",
    "walk_max_fitness",
]
