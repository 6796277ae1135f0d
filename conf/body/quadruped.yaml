# The quadruped (thesis 6.3, 7.3, C): legs FL, FR, RL, RR; trot {FL,RR},{FR,RL}.
# Every setting, its default and its check: QuadrupedParams (torchgrow/bodies/legged/params.py), which
# is the biped's LeggedParams with legs [FL, FR, RL, RR] and gait trot (or pronk, or a list of leg groups).
# lift_pulse (dof 2): the thesis' quadruped (7.3) lifts on 0 (docs/architecture.md); the default is 1.
# Only what differs is set here.
defaults:
  - /schema/body/quadruped@_here_
  - _self_

name: quadruped
