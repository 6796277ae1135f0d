# torchgrow: grow a modular spiking controller (thesis 5.6). Compose with
#   python scripts/grow.py body=biped neuron=sadm placement=free
defaults:
  - torchgrow_schema
  - body: biped
  - neuron: sadm
  - placement: free
  - es: default
  - evaluator: local   # ray: a physics body's generations over Ray actors (docs/cluster.md)
  - override hydra/job_logging: none   # the run's lines go to its grow.log (torchgrow.run.runner.Tee)
  - _self_

seed: 0          # seeds the one torch.Generator every random draw comes from
device: cpu      # cpu or cuda: the same code runs on both
quiet: false     # true: no per-module lines on the console
film: true       # physics bodies: a filmstrip PNG and GIF of the best candidate after each module
resume: null     # a run dir: continue that killed run from its newest checkpoint

checkpoint:
  every: 10      # checkpoint every this many generations (0: only after each module)
  keep: 3        # checkpoints kept (older ones are pruned)

growth:
  module_sizes: null        # neurons per module, in order; null: Fig. 6-10's 2:2:3 with each module that drives
                            # actuators widened to one neuron per actuator (biped 2:2:3, quadruped 4:2:3, hexapod 6:2:3)
  max_modules: null         # null: as many as module_sizes lists (10 if it is empty)
  default_size: 2           # size of modules past the end of module_sizes
  generations: 50           # generations per attempt at most, after its first population (6.5): without restarts
                            # a module spans up to generations + 1, with them (restarts + 1) x (generations + 1)
  patience: 2               # stop after this many modules in a row bring no gain
  module_patience: null     # stop a module after this many generations without gain
  restarts: 0               # start a stalled module's ES afresh this many more times (keeps the best)
  listen_first: false       # true: a stage's first module drives no earlier neuron (8.3; for new actuators, 7.3)
  full_sensors: false       # true: the first module hears every sensor through fixed connections (8.2)
  hear_sensors: false       # true: every later module may hear the sensors, whatever the placement (8.2)

hydra:
  output_subdir: null   # torchgrow writes .hydra/ itself once the run is accepted: a refused run touches nothing
  run:
    dir: runs/${now:%Y-%m-%d_%H-%M-%S}
  sweep:
    dir: multirun/${now:%Y-%m-%d_%H-%M-%S}
    subdir: ${hydra.job.num}
  job:
    chdir: false
