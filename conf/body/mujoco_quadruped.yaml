# A MuJoCo quadruped (legs FL, FR, RL, RR) on the thesis' pulse actuator (5.4): each hip a
# position servo whose target is a counter of `positions` positions, one back when its
# output fires, one forward otherwise. dof 1: active hip + passive knee; dof 2: + a lift
# servo per leg (7.3). Fitness: metres the torso moves forward; no known maximum.
# Needs torchgrow[mujoco]. See torchgrow/bodies/mujoco/ and docs/physics.md.
defaults:
  - /schema/body/physics@_here_
  - _self_

name: mujoco_quadruped
positions: 50      # the thesis' 50-position actuator (5.4)
hip_range: 0.5     # radians either side of hanging straight down
dof: 1
steps: 500         # network steps per episode
substeps: 5        # physics steps (0.002 s) per network step: 500 steps = 5 s
slew: 1            # counter positions per step (1: the thesis; more: a faster hip, docs/physics.md "Headroom")
hip_force: 5.0     # the hip servo's torque limit (N m): never reached at slew 1
sensors: []        # any of hip, contact, tilt: fed to the network (closed loop)
threads: 0         # mujoco.batch threads (0: one per CPU); results are the same at any count
lift_pulse: 1      # dof 2: 1 lifts a leg on a fired output, 0 on a silent one
lift_positions: 10  # dof 2: the lift's own counter (5.4's "same motor mechanism"): 10 steps to a full lift
