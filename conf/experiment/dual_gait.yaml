# @package _global_
# Thesis 7.5, Figs. 7-11, 7-12: a biped network that walks or jumps as a switch input
# says; SADM neurons, free placement. Thesis: a first module of 4 neurons failed to
# switch, 5 succeeded; modules 5:3:2:1. Up to 150 generations per module (the thesis
# gives no figure for this experiment) and up to 6 modules.
defaults:
  - override /body: dual_gait
  - override /neuron: sadm
  - override /placement: free

growth: {module_sizes: [5, 3, 2, 1], max_modules: 6, generations: 150, patience: 3}
