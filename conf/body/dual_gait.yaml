# The dual-gait biped (thesis 7.5, Figs. 7-11, 7-12): one network must walk while the
# switch input is +1 and jump while it is -1 (two evaluations of `steps` steps, each
# scored by the biped's own gait rule; maximum 454 + 272 = 726 in range 1).
# Every setting, its default and its check: DualGaitParams (torchgrow/bodies/dual.py):
# legs [left, right], gaits [walk, jump], actuator 180, range 1, dof 1, steps 500.
# Only what differs is set here.
defaults:
  - /schema/body/dual_gait@_here_
  - _self_

name: dual_gait
