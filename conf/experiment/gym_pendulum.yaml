# @package _global_
# Gymnasium's Pendulum-v1 as a stepwise body (docs/gym.md): the network hears cos, sin and the
# angular velocity (scaled by the space's bounds) and drives 1 output, read as a spike rate: the
# share of the last 4 network steps on which it fired, mapped onto the torque range [-2, 2] (4
# network steps per environment step, so the torque takes 5 levels). SADM neurons, free placement,
# the physics ES (20 + 140). Fitness: the return over 200 steps, the mean over 10 episodes drawn
# anew each generation. A module of 4 runs up to 100 generations and stops after 30 without gain;
# a stalled module's ES starts afresh twice more, keeping the best (the swing-up is found on some
# attempts, not others). Target (issue 25): a median >= -200 over seeds 0-4 on 100 held-out
# episodes. The settings were chosen on seeds 0-1 (docs/gym.md, "Pendulum-v1: what was tried").
defaults:
  - override /body: gym
  - override /neuron: sadm
  - override /placement: free
  - override /es: physics

body: {env_id: Pendulum-v1, episodes: 10, ticks: 4, decode: rate, window: 4, obs_norm: bounds}
growth: {module_sizes: [4, 4, 4], max_modules: 3, generations: 100, module_patience: 30, restarts: 2,
         full_sensors: true, hear_sensors: true}
