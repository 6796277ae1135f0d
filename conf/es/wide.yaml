# The thesis' (mu + lambda) ES (5.3) with a ten times wider Gaussian step, sigma 0.5.
# The thesis gives sigma 0.05 on its own gene scale, which it does not state; our
# SADM thresholds, P and weights range over [-10, 10]. On the quadruped trot and the
# 2-DOF deconstraint the thesis' step left most seeds in local optima (trot median
# 330 of 454 2/3); sigma 0.5 reaches the maximum or within 0.1% of it (docs/results.md).
# The rest is MuPlusLambda's defaults (torchgrow/evolve/es.py); only what differs is set here.
defaults:
  - /schema/es/es@_here_
  - _self_

sigma: 0.5
