# The biped (thesis 5.4, 6.2): two legs, walking gait {left},{right} in anti-phase.
# actuator 180 + range 1: 180 positions, ground contact 45-135 (Figs. 6-6 to 6-10)
# actuator 180 + range 2: contact 63-117, with dof 2 (7.3); actuator 50: contact 10-40 (Fig. 5-8, 6.4)
# dof 1: active hip + passive knee; dof 2: active hip + active lift joint (outputs: hips, then lifts)
# Every setting, its default and its check: LeggedParams (torchgrow/bodies/legged/params.py):
# legs [left, right], gait walk, actuator 180, range 1, dof 1, steps 500, max_fitness null (exact),
# lift_pulse 1, knee_reset null, forced_reset false, swing off, sensors []. Only what differs is set here.
defaults:
  - /schema/body/biped@_here_
  - _self_

name: biped
