# Placement policy 'rear' (thesis 6.4); see torchgrow/network/placement.py.
defaults:
  - /schema/placement/placement@_here_
  - _self_

name: rear
