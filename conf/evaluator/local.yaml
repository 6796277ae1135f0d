# evaluator=local (the default): every generation scored in this process, the
# whole population in one batch (a physics body: one mujoco.batch, body.threads
# native threads).
defaults:
  - /schema/evaluator/evaluator@_here_
  - _self_

name: local
