# Local parallel sweeps on this machine's cores, through Hydra's joblib launcher
# (hydra-joblib-launcher, installed with torchgrow):
#
#   python scripts/grow.py -m hydra/launcher=local growth.module_sizes=[2,2,3],[2,2,2,2] seed=0,1,2
#
# `hydra/launcher=joblib` (the plugin's own config) works as well; this file sets
# the values worth changing in one place. Each run is a separate process; joblib
# limits each one's torch threads so that the runs together use the cores once.
defaults:
  - joblib
  - _self_

n_jobs: -1            # runs at once: -1 = one per core, N = at most N
prefer: processes     # separate processes (torch releases the GIL, but the growth loop is Python)
verbose: 0            # > 0: joblib reports each finished job
