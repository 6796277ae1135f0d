# Any Gymnasium environment with a Box observation and a Box or Discrete action, stepped closed
# loop (docs/gym.md): the network hears the scaled observation for `ticks` network steps, its
# outputs' spikes are decoded into one action (Discrete: the output that fired most; Box: the
# thesis' pulse counter of `positions` positions (5.4) or the spike rate over `window` steps).
# Fitness: the undiscounted return, the mean over `episodes` episodes. Needs torchgrow[gym].
# Every setting, its default and its check: GymParams (torchgrow/bodies/gym/params.py):
# env_id (required), episodes 1, ticks 1, obs_norm running, decode counter, window 10,
# positions 20, max_steps null (the env's own), max_return null, vectorization auto. env_id has
# no default there; here CartPole-v1, so that `body=gym` alone composes: name yours with body.env_id=.
defaults:
  - /schema/body/gym@_here_
  - _self_

name: gym
env_id: CartPole-v1
