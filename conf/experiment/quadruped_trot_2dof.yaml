# @package _global_
# Thesis 7.3 and C.4: the trot of quadruped_trot, deconstrained to two active DOF
# per leg in range 2; the first stage-2 module (4 neurons) drives the 4 lift
# joints. Thesis: + 4:3:2:1:2, 35 neurons in 11 modules.
defaults:
  - override /body: quadruped
  - override /neuron: sadm
  - override /placement: free
  - override /es: wide  # as quadruped_trot

body: {gait: trot, actuator: 180}
stages:
  - name: trot_1dof
    body: {range: 1, dof: 1}
    growth: {module_sizes: [5, 3, 2, 4, 4, 5], max_modules: 10, default_size: 4, patience: 3}
  - name: trot_2dof
    body: {range: 2, dof: 2}
    growth: {module_sizes: [4, 3, 2, 1, 2], max_modules: 10, default_size: 2, patience: 3}
