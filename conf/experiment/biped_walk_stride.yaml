# @package _global_
# Beyond the thesis: biped_walk (6.2: SADM, 180 positions, range 1, free placement)
# under the knee-lock reset of 6.2 (Fig. 6-1) at position 18 (the thesis' 5 of 50
# positions, the same 10% of travel), so only full strides score: a stroke counts
# after the hip came forward to 18 since its last stroke. Maximum 347 (454 without).
defaults:
  - override /body: biped
  - override /neuron: sadm
  - override /placement: free

body: {actuator: 180, range: 1, dof: 1, knee_reset: 18}
growth: {module_sizes: [2, 2, 2, 2], default_size: 2}
