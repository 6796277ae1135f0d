# @package _global_
# Thesis 7.3: the 1-DOF biped walk (range 1) deconstrained to two active DOF per leg
# in range 2. The second stage's first module is wired to the two lift joints;
# every stage-1 module stays frozen. Thesis: 2:2:3, then 2:1:1 (11 neurons).
defaults:
  - override /body: biped
  - override /neuron: sadm
  - override /placement: free
  - override /es: wide  # the thesis' sigma 0.05 left stage 2 at 200-219 of 436 on every seed

stages:
  - name: walk_1dof
    body: {actuator: 180, range: 1, dof: 1}
    growth: {module_sizes: [2, 2, 3]}
  - name: walk_2dof
    body: {actuator: 180, range: 2, dof: 2}
    growth: {module_sizes: [2, 1, 1], max_modules: 6, default_size: 2}
