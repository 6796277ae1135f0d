# @package _global_
# Thesis 8.2, Figs. 8-3 to 8-5: the vision system with SADM neurons, modules added freely
# (outputs on each stage's first module). Every stage grows a new network on its grid
# (1x1, 3x3, 5x5), with no connections to the earlier stages' networks; the pixels are
# fully connected to the stage's first module, every other connection evolves; one more
# pattern per module. Thesis: 1x1 mastered with 4:2 (20 of 20); 3x3 stalls at 20 of 40
# (go right and go left with 4:3; modules of 2, 3, 4, 5 neurons failed to add go forward).
# The SADM thresholds start on the scale of the weights (T in [-0.5, 0.5], not [-5, 1]):
# in a 1-step evaluation nothing accumulates, and T < -0.5 makes a neuron that always fires.
defaults:
  - override /body: vision
  - override /neuron: sadm
  - override /placement: free

neuron: {T: [-0.5, 0.5]}
growth: {full_sensors: true, generations: 100, patience: 4}
stages:
  - name: 1x1
    body: {grid: 1}
    growth: {module_sizes: [4, 2]}
  - name: 3x3
    isolated: true
    body: {grid: 3}
    growth: {module_sizes: [4, 3, 2, 3, 4, 5]}
  - name: 5x5
    isolated: true
    body: {grid: 5}
    growth: {module_sizes: [4, 3, 2, 3, 4, 5, 4, 4]}
