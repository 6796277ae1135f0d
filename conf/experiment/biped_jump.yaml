# @package _global_
# Thesis appendix C.2: biped jumping gait {L,R} in phase, 180 positions, 2:2:2.
defaults:
  - override /body: biped
  - override /neuron: sadm
  - override /placement: free

body: {gait: jump, actuator: 180, range: 1, dof: 1}
growth: {module_sizes: [2, 2, 2]}
