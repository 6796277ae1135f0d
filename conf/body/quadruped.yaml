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
knee_reset: null  # stride rule (6.2, Fig. 6-1): a stroke counts only after the hip reached this position
                  # or further forward since its last forward move from behind it; null: off (thesis 5.4)
forced_reset: false  # knee_reset set: the actuator drives a leg that swung forward past the contact
                     # point on to knee_reset, whatever its command (the modified actuator, Fig. 6-1)
swing: "off"      # dof 2: full = a foot lifted to swing counts strokes only after reaching the contact point
