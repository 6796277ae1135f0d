# @package _global_
# Thesis 6.3, Fig. 6-13 and C.1: quadruped trot {FL,RR},{FR,RL}, hips only
# (range 1), modules 5:3:2:4:4:5, 23 neurons, 104 generations to the maximum.
defaults:
  - override /body: quadruped
  - override /neuron: sadm
  - override /placement: free

body: {gait: trot, actuator: 180, range: 1, dof: 1}
growth: {module_sizes: [5, 3, 2, 4, 4, 5], patience: 3}
