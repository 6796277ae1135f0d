# The MMM pulse-width neuron (thesis 5.2, Figs. 5-1 to 5-3). About 10% of new
# units are drawn as sigmoid units (t1 < 1). Entries are initial ranges.
defaults:
  - /schema/neuron/mmm@_here_
  - _self_

name: mmm
K: [0.0, 1.0]        # leak, bounds [0, 1]
t1: [1.0, 100.0]     # on time, bounds [-10, 100]; t1 < 1 makes a sigmoid unit
t2: [0.0, 100.0]     # off time, bounds [0, 100]
theta: [0.0, 0.5]    # firing threshold, bounds [-10, 10]
