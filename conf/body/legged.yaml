# A legged body of your own (thesis 5.4, 6.3): any legs, a gait of leg groups moving in
# phase (two equal groups in anti-phase get an exact maximum; others need max_fitness).
# The default is a hexapod on the tripod gait {L1,R2,L3},{R1,L2,R3}; override legs and
# gait from the command line, e.g.
#   python scripts/grow.py body=legged 'body.legs=[a,b,c,d,e,f,g,h]' \
#     'body.gait=[[a,c,e,g],[b,d,f,h]]' growth.module_sizes=[8,4,4] es=wide
# The first module drives every hip (and lift), so it needs a neuron per actuator.
# Start from the plan and ES of docs/results.md's `legged_hexapod` (README: bodies).
# Every other setting, its default and its check: LeggedParams (torchgrow/bodies/legged/params.py).
defaults:
  - /schema/body/legged@_here_
  - _self_

name: legged
legs: [L1, L2, L3, R1, R2, R3]
gait: [[L1, R2, L3], [R1, L2, R3]]
