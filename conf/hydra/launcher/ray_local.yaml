# Sweeps through Hydra's Ray launcher on a private Ray started on this machine
# for the sweep (and stopped after): the way to try the Ray launcher before a
# cluster, and the tested one. Needs pip install 'torchgrow[cluster]'.
#
#   python scripts/grow.py -m hydra/launcher=ray_local growth.module_sizes=[2,2,3],[2,2,2,2] seed=0,1
#
# On a cluster use hydra/launcher=ray_cluster (conf/hydra/launcher/ray_cluster.yaml).
defaults:
  - ray
  - _self_

ray:
  init:
    address: null            # start a private Ray here
    include_dashboard: false
  remote:
    num_cpus: 1              # cores reserved for one run: runs at once = this machine's cores / num_cpus
