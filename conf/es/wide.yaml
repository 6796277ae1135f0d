# The thesis' (mu + lambda) ES (5.3) with a ten times wider Gaussian step, sigma 0.5.
# The thesis gives sigma 0.05 on its own gene scale, which it does not state; our
# SADM thresholds, P and weights range over [-10, 10]. On the quadruped trot and the
# 2-DOF deconstraint the thesis' step left most seeds in local optima (trot median
# 330 of 454 2/3); sigma 0.5 reaches the maximum or within 0.1% of it (docs/results.md).
defaults:
  - /schema/es/es@_here_
  - _self_

mu: 100
lam: 600
crossover_p: 0.85
mutation_p: 0.25
sigma: 0.5
status_flip_p: 0.05
status_init_p: 0.2
ties: elders
