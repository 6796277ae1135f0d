# Sweeps on a Ray cluster through Hydra's Ray launcher. Not installed with
# torchgrow; first run:
#
#   pip install hydra-ray-launcher
#
# start (or join) a cluster with `ray start --head`, then
#
#   python scripts/grow.py -m hydra/launcher=ray_cluster growth.module_sizes=[2,2,3],[2,2,2,2] seed=0,1,2
#
# Every run becomes one Ray task; results are written by the task into the
# run's directory, so the nodes need a shared file system (or run on one node).
# `hydra.launcher.ray.init.address=null` starts a private Ray on this machine instead.
# All keys: python scripts/grow.py hydra/launcher=ray_cluster --cfg hydra -p hydra.launcher
defaults:
  - ray
  - _self_

ray:
  init:
    address: auto     # connect to the running cluster; null: start a local one
  remote:
    num_cpus: 4       # cores reserved for one run
    # num_gpus: 1     # with device=cuda
