# @package _global_
# Thesis 8.2, Fig. 8-8: stage 2 of the vision system on its own -- the 3x3 sensor block
# and its 4 patterns (go right, go left, go forward, retreat) -- with McCulloch-Pitts
# threshold neurons (Fig. 8-7) and front placement, 4 modules of 4 neurons (the thesis'
# network that mastered all 4 patterns). The same settings as stage 2 of `vision`, as a
# single body: the vision task of `scripts/compare.py task=vision_3x3`.
defaults:
  - override /body: vision
  - override /neuron: mp
  - override /placement: front

body: {grid: 3}
growth:
  module_sizes: [4, 4, 4, 4]
  max_modules: 6
  default_size: 4
  full_sensors: true
  hear_sensors: true
  generations: 100
  patience: 3
