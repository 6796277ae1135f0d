# @package _global_
# Physics (beyond the thesis): the MuJoCo quadruped on 1-DOF hips (active hip, passive
# knee), its hips on the thesis' 50-position pulse actuator. A controller grown as the
# thesis' trot was (6.3: SADM, free placement), modules 4:2:2:2... (the first module
# drives the 4 hips), until 3 modules in a row bring no gain. Fitness: metres forward in
# 5 s. Measured in docs/physics.md.
defaults:
  - override /body: mujoco_quadruped
  - override /neuron: sadm
  - override /placement: free
  - override /es: physics

body: {dof: 1, steps: 500}
growth: {module_sizes: [4, 2, 2, 2], max_modules: 6, default_size: 2, generations: 40, patience: 2,
         module_patience: 10}
