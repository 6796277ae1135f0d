# SLURM cluster sweeps through Hydra's submitit launcher. Not installed with
# torchgrow; on the cluster's login node first run:
#
#   pip install hydra-submitit-launcher
#
# then submit the sweep as a job array (one SLURM job per run):
#
#   python scripts/grow.py -m hydra/launcher=slurm hydra.launcher.partition=cpu \
#       growth.module_sizes=[2,2,3],[2,2,2,2] seed=0,1,2
#
# The runs' directories appear under hydra.sweep.dir as usual (a shared file
# system is assumed); submitit's logs go to <sweep dir>/.submitit/.
# All keys: python scripts/grow.py hydra/launcher=slurm --cfg hydra -p hydra.launcher
defaults:
  - submitit_slurm
  - _self_

timeout_min: 120      # wall time of one run
nodes: 1
tasks_per_node: 1
cpus_per_task: 4      # torch threads of one run's batched evaluation
mem_gb: 8
gpus_per_node: 0      # 1 with device=cuda
partition: null       # your cluster's partition, e.g. hydra.launcher.partition=cpu
array_parallelism: 64 # runs of the array at once
