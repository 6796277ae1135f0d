# The vision body (thesis 8.2, Figs. 8-1, 8-2): a pixel grid, 1x1 -> 3x3 -> 5x5 by stage,
# pixels ON +1 / OFF -1; each pattern must be answered by a leg pattern on the 4 outputs
# in 1 time step (10 per pattern right). See torchgrow/bodies/vision.py and docs/vision.md.
# Every setting, its default and its check: VisionParams (torchgrow/bodies/vision.py):
# grid 1 (1, 3 or 5), present gradual (or all), patterns null (the grid's built-in set).
# Only what differs is set here.
defaults:
  - /schema/body/vision@_here_
  - _self_

name: vision
