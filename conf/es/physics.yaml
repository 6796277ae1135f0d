# The thesis' (mu + lambda) ES (5.3) at a seventh of its population, mu:lambda still 1:7,
# with the wide step of conf/es/wide.yaml: a physics generation costs ~2 ms of MuJoCo per
# candidate on this machine's 2 cores, so 20 + 140 keeps a run within minutes.
defaults:
  - /schema/es/es@_here_
  - _self_

mu: 20
lam: 140
crossover_p: 0.85
mutation_p: 0.25
sigma: 0.5
status_flip_p: 0.05
status_init_p: 0.2
ties: elders
