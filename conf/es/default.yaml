# (mu + lambda) evolution strategy, thesis 5.3 defaults: every setting, its default and its
# check is MuPlusLambda's (torchgrow/evolve/es.py): mu 100 parents, lam 600 children
# (population 700), crossover_p 0.85, mutation_p 0.25 per real gene, sigma 0.05 (the Gaussian
# step), status_flip_p 0.05, status_init_p 0.2, ties elders (no drift; children: neutral drift).
defaults:
  - /schema/es/es@_here_
  - _self_
