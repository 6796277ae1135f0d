# @package _global_
# Thesis appendix C.2: quadruped pronk, all four legs in phase, 4:1:1:1.
defaults:
  - override /body: quadruped
  - override /neuron: sadm
  - override /placement: free

body: {gait: pronk, actuator: 180, range: 1, dof: 1}
growth: {module_sizes: [4, 1, 1, 1]}
