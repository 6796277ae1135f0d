"""body=gym's decoders: hand-computed spike trains -> actions (docs/gym.md; thesis 5.4)."""

from __future__ import annotations

import numpy as np

from torchgrow.bodies.gym.decode import CounterDecoder, RateDecoder, WinnerDecoder


def _push(decoder, rows):
    for row in rows:
        decoder.push(np.array(row, dtype=bool))


def test_winner_takes_the_output_that_fired_most_and_ties_go_to_the_lowest_index():
    d = WinnerDecoder(3, 3)
    # over one block of 3 steps: copy 0 fires [2, 2, 0] (a tie: 0), copy 1 [1, 2, 0] (1), copy 2 silent (tie: 0)
    _push(d, [[[1, 0, 0], [0, 1, 0], [0, 0, 0]], [[1, 1, 0], [0, 1, 0], [0, 0, 0]], [[0, 1, 0], [1, 0, 0], [0, 0, 0]]])
    assert d.action().tolist() == [0, 1, 0]
    _push(d, [[[0, 0, 1], [0, 0, 1], [0, 1, 1]]])  # the counts restart with each block
    assert d.action().tolist() == [2, 2, 1]


def test_counter_moves_one_position_a_step_clipped_and_maps_onto_low_high():
    low, high = np.array([-2.0, 0.0]), np.array([2.0, 10.0])
    d = CounterDecoder(1, low, high, positions=4)
    assert d.counter.tolist() == [[2, 2]]  # the middle, N // 2
    assert d.action().tolist() == [[0.0, 5.0]]
    _push(d, [[[1, 0]]])  # up one, down one
    assert d.counter.tolist() == [[3, 1]]
    assert d.action().tolist() == [[1.0, 2.5]]  # -2 + 4 * 3/4, 0 + 10 * 1/4
    _push(d, [[[1, 0]]] * 5)  # clipped at N and 0
    assert d.counter.tolist() == [[4, 0]]
    assert d.action().tolist() == [[2.0, 0.0]]


def test_rate_is_the_share_of_the_window_fired_mapped_onto_low_high():
    d = RateDecoder(1, np.array([-1.0]), np.array([1.0]), window=4)
    _push(d, [[[1]], [[0]], [[1]]])  # 2 spikes in the window (the step before the first counts as silent)
    assert d.action().tolist() == [[0.0]]  # -1 + 2 * 2/4
    _push(d, [[[1]], [[1]]])  # the window now holds 0, 1, 1, 1
    assert d.action().tolist() == [[0.5]]
    _push(d, [[[1]]] * 4)
    assert d.action().tolist() == [[1.0]]
    _push(d, [[[0]]] * 4)
    assert d.action().tolist() == [[-1.0]]
