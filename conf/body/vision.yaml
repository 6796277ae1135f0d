# The vision body (thesis 8.2, Figs. 8-1, 8-2): a pixel grid, 1x1 -> 3x3 -> 5x5 by stage,
# pixels ON +1 / OFF -1; each pattern must be answered by a leg pattern on the 4 outputs
# in 1 time step (10 per pattern right). See torchgrow/bodies/vision.py and docs/vision.md.
defaults:
  - /schema/body/vision@_here_
  - _self_

name: vision
grid: 1             # 1, 3 or 5: the centre 1x1, 3x3 or the whole 5x5 grid
present: gradual    # gradual: one pattern more per module (8.2); all: every pattern to every module
patterns: null      # null: the grid's built-in patterns; or a list of {name, pixels, legs}
