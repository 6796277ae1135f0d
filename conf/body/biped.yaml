# The biped, one active + one passive DOF per leg (thesis 5.4, 6.2).
# actuator 180: 180 positions, ground contact (range 1) 45-135, Figs. 6-6 to 6-10.
# actuator 50:  50 positions, ground contact 10-40, Fig. 5-8 and 6.4.
defaults:
  - /schema/body/biped@_here_
  - _self_

name: biped
actuator: 180
steps: 500
