# Spike Accumulation and Delta-Modulation neuron (thesis 5.2, Fig. 5-5).
# Each entry is the initial range [low, high] of a parameter (a single number
# starts every neuron at that value); the ES then evolves it within its bounds.
defaults:
  - /schema/neuron/sadm@_here_
  - _self_

name: sadm
T: [-5.0, 1.0]       # threshold, bounds [-10, 10]
P: [-5.0, 1.0]       # output feedback, bounds [-10, 10]
alpha: [0.0, 0.99]   # leak factor, bounds [0, 1)
