# The quadruped (thesis 6.3, 7.3, C): legs FL, FR, RL, RR; trot {FL,RR},{FR,RL}.
defaults:
  - /schema/body/legged@_here_
  - _self_

name: quadruped
legs: [FL, FR, RL, RR]
gait: trot        # trot, pronk, or a list of leg groups
actuator: 180
range: 1
dof: 1
steps: 500
lift_pulse: 1     # dof 2: the pulse that lifts a foot; the thesis' quadruped (7.3) lifts on 0 (docs/architecture.md)
