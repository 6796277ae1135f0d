# A MuJoCo quadruped (legs FL, FR, RL, RR) on the thesis' pulse actuator (5.4): each hip a
# position servo whose target is a counter of `positions` positions, one back when its
# output fires, one forward otherwise. dof 1: active hip + passive knee; dof 2: + a lift
# servo per leg (7.3). Fitness: metres the torso moves forward; no known maximum.
# Needs torchgrow[mujoco]. See torchgrow/bodies/mujoco/ and docs/physics.md.
# Every setting, its default and its check: PhysicsParams (torchgrow/bodies/mujoco/params.py):
# positions 50, hip_range 0.5, dof 1, steps 500, substeps 5, sensors [], threads 0, lift_pulse 1,
# lift_positions 10, slew 1, hip_force 5.0, terrain (flat). Only what differs is set here.
defaults:
  - /schema/body/mujoco_quadruped@_here_
  - _self_

name: mujoco_quadruped
