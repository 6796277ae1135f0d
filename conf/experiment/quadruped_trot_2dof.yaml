# @package _global_
# Thesis 7.3 and C.4: the trot of quadruped_trot, deconstrained to two active DOF
# per leg in range 2; the first stage-2 module (4 neurons) drives the 4 lift
# joints. Thesis: + 4:3:2:1:2, 35 neurons in 11 modules.
# In both stages a module that stalls for 15 generations is started afresh up to 3
# more times, keeping its best genome (growth.restarts). Seeds 0-4, stage 2 median:
# 119.8 without restarts, 327.2 with them (of 436 2/3); stage 1 reaches 95% of its
# maximum in 4 seeds instead of 3. Stage 2 still stalls in 4 seeds: its new modules
# do drive the frozen hips from their range-1 shuffle (45-47) into range 2 (63-117),
# but one or two legs keep a lift neuron out of step with their stroke (docs/results.md).
defaults:
  - override /body: quadruped
  - override /neuron: sadm
  - override /placement: free
  - override /es: wide  # as quadruped_trot

body: {gait: trot, actuator: 180}
stages:
  - name: trot_1dof
    body: {range: 1, dof: 1}
    growth: {module_sizes: [5, 3, 2, 4, 4, 5], max_modules: 10, default_size: 4, patience: 3,
             restarts: 3, module_patience: 15}
  - name: trot_2dof
    body: {range: 2, dof: 2}
    growth: {module_sizes: [4, 3, 2, 1, 2], max_modules: 10, default_size: 2, patience: 3,
             restarts: 3, module_patience: 15}
