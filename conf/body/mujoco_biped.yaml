# The thesis' mudskipper (5.4) under MuJoCo: two front legs, each an active hip on the
# pulse actuator and a passive knee that folds as the foot trails and locks on the power
# stroke, drag a torso whose rear rests on a low-friction skid. Fitness: metres forward.
# Needs torchgrow[mujoco]. See torchgrow/bodies/mujoco/ and docs/physics.md.
defaults:
  - /schema/body/physics@_here_
  - _self_

name: mujoco_biped
positions: 50
hip_range: 0.5
dof: 1             # the mudskipper has one active DOF per leg
steps: 500
substeps: 5
sensors: []
threads: 0
lift_pulse: 1
lift_positions: 10  # dof 2: the lift's own counter (5.4's "same motor mechanism"): 10 steps to a full lift
slew: 1
hip_force: 5.0
