# evaluator=ray: a physics body's generation spread over Ray actors, each
# scoring a contiguous slice of the population on its own copy of the body; the
# numbers are the local evaluator's, bit for bit. Needs pip install 'torchgrow[ray]'.
#
#   python scripts/grow.py +experiment=mujoco_trot evaluator=ray evaluator.actors=8
#
# See docs/cluster.md for clusters, costs and sizing.
defaults:
  - /schema/evaluator/evaluator@_here_
  - _self_

name: ray
actors: 2          # Ray actors; each holds its own body and scores one slice of every generation
address: local     # local: a private Ray on this machine for the run; auto: the cluster `ray start` began here; host:port: that cluster's head
threads: 1         # MuJoCo threads in each actor (and CPUs reserved for it)
retries: 2         # a killed actor is restarted and its slice scored again this many times, then the generation fails
