# (mu + lambda) evolution strategy, thesis 5.3 defaults.
defaults:
  - /schema/es/es@_here_
  - _self_

mu: 100              # parents
lam: 600             # children per generation (population 700)
crossover_p: 0.85    # crossover between two elite parents, else a copy
mutation_p: 0.25     # per real gene
sigma: 0.05          # Gaussian mutation step
status_flip_p: 0.05  # per connection status gene
status_init_p: 0.2   # share of permitted connections present in a fresh genome
ties: elders         # who wins a tie: elders (no drift, the default) or children (neutral drift)
