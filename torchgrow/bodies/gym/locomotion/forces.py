"""Ant's ``cfrc_ext`` as gymnasium has it: ``mj_rnePostConstraint`` after the step's last ``mj_step``.

gymnasium's ``MujocoEnv._step_mujoco_simulation`` (``gymnasium/envs/mujoco/mujoco_env.py``) runs
``mj_step(model, data, nstep=frame_skip)`` and then ``mj_rnePostConstraint(model, data)`` once, on the data
as the last ``mj_step`` left it: with Ant's RK4 integrator, the contacts and their forces of the last
Runge-Kutta stage.  ``mujoco.batch`` has no call for ``mj_rnePostConstraint``: its ``cfrc_ext`` output stays
zero unless a sensor asks for it, and a sensor has it computed inside ``mj_forward`` at the start of a substep, from the
state before the Runge-Kutta stages (checked: with an acceleration sensor added, Ant's ``cfrc_ext`` differs
from gymnasium's on 44 of 100 steps under RK4, and on none under Euler).  So the batch is persistent (one
MjData per copy, kept as ``mj_step`` left it), and each copy's data is copied out (``Batch.get_data``) and
``mj_rnePostConstraint`` run on it, one copy after another in Python.  Measured for Ant at n=64 on this
repo's 2-core machine under load: 21-28 us a copy, 1.3-1.8 ms a step, 7-8% of the step.
"""

from __future__ import annotations

from typing import Any

import mujoco
import numpy as np


class PostConstraintForces:
    """``cfrc_ext`` (n, nbody, 6) of every copy of a persistent batch after ``mj_rnePostConstraint``."""

    def __init__(self, model: mujoco.MjModel, n: int) -> None:
        self.model = model
        self.scratch = mujoco.MjData(model)
        self.cfrc_ext = np.zeros((n, model.nbody, 6))

    def clear(self) -> None:
        """Zero every copy's forces, as ``mj_resetData`` leaves them (``mj_forward`` alone does not compute them)."""
        self.cfrc_ext[:] = 0.0

    def update(self, sim: Any) -> np.ndarray:
        """Run ``mj_rnePostConstraint`` on each copy of the persistent batch ``sim`` and return the forces."""
        data = self.scratch
        for i in range(len(self.cfrc_ext)):  # the one loop over copies: mujoco.batch has no rnePostConstraint
            sim.get_data(i, data)
            mujoco.mj_rnePostConstraint(self.model, data)
            self.cfrc_ext[i] = data.cfrc_ext
        return self.cfrc_ext
