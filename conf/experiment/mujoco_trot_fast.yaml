# @package _global_
# Physics headroom (beyond the thesis): mujoco_trot with a hip counter that moves 4
# positions a step (body.slew: 4, a hip turning at up to 8 rad/s: a standard hobby
# servo's no-load speed is about 60 degrees in 0.1-0.13 s, 8-10 rad/s) and a hip servo
# of 1 N m (body.hip_force; 5 N m at slew 1 is never reached). At slew 1 the counter
# binds every method at one speed: the kinematic ceiling (Body.speed_limit,
# docs/physics.md) is 1.17 m in 5 s and a scripted trot reaches 103% of it. Here the
# ceiling is 4.68 m; the best scripted diagonal trot (half-periods 3-13 steps) reaches
# 2.49 m, 53%: the servo's torque and the legs' dynamics, not the counter, decide how
# fast a gait goes. (With the 5 N m servo at slew 4 a scripted trot reached 79%.)
# Otherwise as mujoco_trot.
defaults:
  - mujoco_trot
  - _self_

body: {slew: 4, hip_force: 1.0}
