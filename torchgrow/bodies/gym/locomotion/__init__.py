"""Gymnasium's MuJoCo v5 locomotion environments, n copies stepped together on ``mujoco.batch``."""

from torchgrow.bodies.gym.locomotion.batched import BatchedLocomotion
from torchgrow.bodies.gym.locomotion.specs import SPECS, LocomotionSpec

ENV_IDS = tuple(SPECS)
"""The Gymnasium ids reproduced."""

__all__ = ["ENV_IDS", "SPECS", "BatchedLocomotion", "LocomotionSpec"]
