# @package _global_
# Thesis 8.2, Figs. 8-6 to 8-9: the vision system with McCulloch-Pitts threshold neurons
# (Fig. 8-7, only weights evolve) and every new module placed in front (its outputs
# are the network's). Each stage grows a new network on its grid (1x1, 3x3, 5x5), no
# connections between stages; the pixels are fully connected to the stage's first
# module; one more pattern per module. Thesis: 3x3 mastered with 4 modules of 4 neurons
# (4 outputs per front module); stages 1 and 3 mastered. Every front module may hear the
# pixels too (8.2: "connections to other modules are determined by the EA"): without
# that, a front module sees only the 4 outputs of the one before it, and a new pattern
# that module answers like an earlier one can never be told apart again.
defaults:
  - override /body: vision
  - override /neuron: mp
  - override /placement: front

growth: {full_sensors: true, hear_sensors: true, generations: 100, patience: 3, default_size: 4}
stages:
  - name: 1x1
    body: {grid: 1}
    growth: {module_sizes: [4, 4]}
  - name: 3x3
    isolated: true
    body: {grid: 3}
    growth: {module_sizes: [4, 4, 4, 4], max_modules: 6}
  - name: 5x5
    isolated: true
    body: {grid: 5}
    growth: {module_sizes: [4, 4, 4, 4, 4, 4], max_modules: 12, patience: 5}
