# The thesis' mudskipper (5.4) under MuJoCo: two front legs, each an active hip on the
# pulse actuator and a passive knee that folds as the foot trails and locks on the power
# stroke, drag a torso whose rear rests on a low-friction skid. Fitness: metres forward.
# Needs torchgrow[mujoco]. See torchgrow/bodies/mujoco/ and docs/physics.md.
# Every setting, its default and its check: PhysicsParams (torchgrow/bodies/mujoco/params.py);
# the mudskipper has one active DOF per leg (dof 1 only). Only what differs is set here.
defaults:
  - /schema/body/mujoco_biped@_here_
  - _self_

name: mujoco_biped
