# @package _global_
# Physics headroom (beyond the thesis): mujoco_trot with a hip counter that moves 4
# positions a step (body.slew: 4), a hip turning at up to 8 rad/s (a standard hobby
# servo's no-load speed is about 60 degrees in 0.1-0.13 s, 8-10 rad/s). At slew 1 the
# counter binds every method at one speed: the kinematic ceiling (Body.speed_limit,
# docs/physics.md) is 1.17 m in 5 s, and a scripted trot reaches 103% of it. At slew 4
# the ceiling is 4.68 m and the scripted trot reaches 75%: the servo's torque and the
# legs' dynamics, not the counter, decide how fast a gait goes. Otherwise as mujoco_trot.
defaults:
  - mujoco_trot
  - _self_

body: {slew: 4}
