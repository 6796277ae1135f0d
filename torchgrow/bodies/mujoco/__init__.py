"""Physics bodies on MuJoCo (``torchgrow[mujoco]``): the thesis' pulse actuator on position servos (5.4, 7.3)."""

from torchgrow.bodies.mujoco.body import MujocoBiped, MujocoQuadruped, PhysicsEpisode, PhysicsLegged

__all__ = ["MujocoBiped", "MujocoQuadruped", "PhysicsEpisode", "PhysicsLegged"]
