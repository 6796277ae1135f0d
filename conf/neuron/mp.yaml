# McCulloch-Pitts threshold unit (thesis 8.2, Fig. 8-7): only weights evolve.
defaults:
  - /schema/neuron/mp@_here_
  - _self_

name: mp
