# The biped (thesis 5.4, 6.2): two legs, walking gait {left},{right} in anti-phase.
# actuator 180 + range 1: 180 positions, ground contact 45-135 (Figs. 6-6 to 6-10)
# actuator 180 + range 2: contact 63-117, with dof 2 (7.3); actuator 50: contact 10-40 (Fig. 5-8, 6.4)
# dof 1: active hip + passive knee; dof 2: active hip + active lift joint (outputs: hips, then lifts)
defaults:
  - /schema/body/legged@_here_
  - _self_

name: biped
legs: [left, right]
gait: walk        # walk, jump, or a list of leg groups
actuator: 180
range: 1
dof: 1
steps: 500
lift_pulse: 1     # dof 2: a +1 pulse lifts the foot, a zero pulse rests it (7.3); 0: the other way round
knee_reset: null  # stride rule (6.2, Fig. 6-1): a stroke counts only after the hip reached this position
                  # or further forward since its last forward move from behind it; null: off (thesis 5.4)
forced_reset: false  # knee_reset set: the actuator drives a leg that swung forward past the contact
                     # point on to knee_reset, whatever its command (the modified actuator, Fig. 6-1)
swing: "off"      # dof 2: full = a foot lifted to swing counts strokes only after reaching the contact point
