# @package _global_
# vision_sadm (8.2, Figs. 8-3 to 8-5: SADM neurons, free placement, outputs on each
# stage's first module) with another search: the ES' step sigma 0.5 (es=wide) and
# neutral drift (es.ties=children: a child that equals an elder takes its place).
# The thesis' ES (sigma 0.05, no drift) stalls SADM in stage 2 (3x3: 20 of 40); this one
# does not -- the stall is the search's as much as the neuron's (docs/vision.md).
defaults:
  - vision_sadm
  - override /es: wide

es: {ties: children}
