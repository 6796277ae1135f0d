# @package _global_
# Thesis appendix C.2: quadruped pronk, all four legs in phase, 4:1:1:1.
# The thesis' ES (sigma 0.05, one run per module) left every seed near the straight
# push through the band (median 94.25 of 272, seeds 0-4). The ES here takes the wider
# step (conf/es/wide.yaml) and a module that stalls for 20 generations is started
# afresh up to 4 more times, keeping its best genome (growth.restarts): median 176.7.
# Growing up to 10 modules (modules of 2) added nothing (median 176.7).
defaults:
  - override /body: quadruped
  - override /neuron: sadm
  - override /placement: free
  - override /es: wide

body: {gait: pronk, actuator: 180, range: 1, dof: 1}
growth: {module_sizes: [4, 1, 1, 1], restarts: 4, module_patience: 20}
