# @package _global_
# Thesis 8.3, Figs. 8-10 to 8-12, Table 2: system integration. The vision stage-1 network
# (one pixel, SADM 4:2, 8.2) and the biped's walking (2:2:3, 6.2) and jumping (2:2:2, C.2)
# networks are grown first, each as a new network (isolated), or loaded from saved files:
#   stages.0.source=PATH_TO_VISION stages.1.source=PATH_TO_WALK stages.2.source=PATH_TO_JUMP
# (a vision run writes its 1x1 network to parts/1x1.json, a gait run to network.json; a
# loaded network that masters its stage is used as it is). Then, frozen, they feed an
# interface network (SADM, free placement) that must act as a 2-to-1 multiplexer: the
# vision input selects which gait reaches the 2 output neurons. No connection runs from
# the interface into the earlier networks. Fitness: 1 per output neuron per step that
# relays the selected gait, 500 steps, both gaits: maximum 2000. Thesis: 2:4:3:5:2 -> 1997
# (walk 998, jump 999), 1500 generations per module, as here (with 300, seeds 0-4 gave
# 1932, 2000, 1995, 1881, 2000).
defaults:
  - override /body: vision
  - override /neuron: sadm
  - override /placement: free

stages:
  - name: vision
    source: null
    body: {name: vision, grid: 1}
    neuron: {T: [-0.5, 0.5]}      # as vision_sadm: thresholds on the scale of the weights
    growth: {module_sizes: [4, 2], full_sensors: true, patience: 4, generations: 100}
  - name: walk
    isolated: true
    source: null
    body: {name: biped, gait: walk, actuator: 180, range: 1, dof: 1}
    growth: {module_sizes: [2, 2, 3]}
  - name: jump
    isolated: true
    source: null
    body: {name: biped, gait: jump, actuator: 180, range: 1, dof: 1}
    growth: {module_sizes: [2, 2, 2]}
  - name: interface
    isolated: true
    body: {name: integration, select: vision, gaits: [walk, jump], select_patterns: [walk, retreat]}
    growth: {module_sizes: [2, 4, 3, 5, 2], patience: 3, generations: 1500}
