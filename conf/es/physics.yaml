# The thesis' (mu + lambda) ES (5.3) at a seventh of its population, mu:lambda still 1:7,
# with the wide step of conf/es/wide.yaml: a physics generation costs ~2 ms of MuJoCo per
# candidate on this machine's 2 cores, so 20 + 140 keeps a run within minutes.
# The rest is MuPlusLambda's defaults (torchgrow/evolve/es.py); only what differs is set here.
defaults:
  - /schema/es/es@_here_
  - _self_

mu: 20
lam: 140
sigma: 0.5
