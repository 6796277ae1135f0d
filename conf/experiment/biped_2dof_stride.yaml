# @package _global_
# Beyond the thesis: biped_2dof (7.3) under the stride rules. Stage 1 is
# biped_walk_stride (1 DOF, range 1, knee-lock reset at 18); stage 2 adds the lift
# joints in range 2 (contact 63-117) under the swing rule of 5.4 (swing: full): a foot
# lifted to swing forward counts strokes again only after its hip came forward to
# position 18, the stage-1 reset point (knee_reset moves the swing's end point from the
# contact point 63, where a one-position shuffle at 63/64 would still score fully).
# Stage-2 maximum 258 (436 without the rules). Closed loop on the hip positions in both
# stages, as biped_walk_stride.
defaults:
  - override /body: biped
  - override /neuron: sadm
  - override /placement: free
  - override /es: wide

stages:
  - name: walk_1dof
    body: {actuator: 180, range: 1, dof: 1, knee_reset: 18, sensors: [hip]}
    growth: {module_sizes: [2, 2, 2, 2], default_size: 2, full_sensors: true, hear_sensors: true}
  - name: walk_2dof
    body: {actuator: 180, range: 2, dof: 2, knee_reset: 18, swing: full, sensors: [hip]}
    growth: {module_sizes: [2, 1, 1], max_modules: 6, default_size: 2, hear_sensors: true}
