"""Gymnasium's classic-control environments, n copies stepped together in numpy (``vectorization: batch``).

Each class reruns its gymnasium env's ``reset`` draws and ``step`` arithmetic on (n,) arrays in the env's
own order and dtypes, so that copy i reset with seed s gives ``gymnasium.make(env_id).reset(seed=s)``'s
episode bit for bit (``tests/bodies/gym/test_classic_reproduces_gymnasium.py``).  Why: docs/gym.md.
"""

from torchgrow.bodies.gym.classic.acrobot import Acrobot
from torchgrow.bodies.gym.classic.base import ClassicBatch
from torchgrow.bodies.gym.classic.cartpole import CartPole
from torchgrow.bodies.gym.classic.mountain_car import MountainCar, MountainCarContinuous
from torchgrow.bodies.gym.classic.pendulum import Pendulum

CLASSIC: dict[str, type[ClassicBatch]] = {
    "CartPole-v1": CartPole,
    "Acrobot-v1": Acrobot,
    "Pendulum-v1": Pendulum,
    "MountainCar-v0": MountainCar,
    "MountainCarContinuous-v0": MountainCarContinuous,
}
"""The Gymnasium ids reproduced, each with its class."""

__all__ = ["CLASSIC", "Acrobot", "CartPole", "ClassicBatch", "MountainCar", "MountainCarContinuous", "Pendulum"]
