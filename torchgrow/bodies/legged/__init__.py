"""The thesis' legged robots (5.4): the pulse-counter biped and quadruped, their gaits and stride rules.

* ``body``: ``LeggedBody``, ``Biped``, ``Quadruped``;
* ``config``: actuator models, leg names, gaits;
* ``episode``: the closed-loop episode of a legged body;
* ``stride``: the stride rules and each gait's largest fitness;
* ``gait``: a gait's metrics (strokes, duty factor, phase offsets).
"""

from torchgrow.bodies.legged.body import Biped, LeggedBody, Quadruped, walk_max_fitness
from torchgrow.bodies.legged.stride import StrideRule, gait_max_fitness

__all__ = ["Biped", "LeggedBody", "Quadruped", "StrideRule", "gait_max_fitness", "walk_max_fitness"]
