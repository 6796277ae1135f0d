"""body=gym's observation scaling: running statistics over the states given, folded once a generation."""

from __future__ import annotations

import numpy as np
import pytest

from torchgrow.bodies.gym.normalise import CLIP, RunningStats, scale_bounds, scale_running


def test_the_statistics_are_those_of_the_live_states_folded():
    rng = np.random.default_rng(0)
    a, b = rng.normal(3.0, 2.0, (5, 3)), rng.normal(-1.0, 0.5, (4, 3))
    live_a = np.array([True, False, True, True, False])
    stats = RunningStats(3)
    stats.observe(a, live_a)
    stats.observe(b, np.ones(4, dtype=bool))
    assert stats.mean_std()[0].tolist() == [0.0, 0.0, 0.0]  # nothing folded yet: frozen at 0 and 1
    assert stats.mean_std()[1].tolist() == [1.0, 1.0, 1.0]
    stats.fold()
    seen = np.concatenate([a[live_a], b])
    mean, std = stats.mean_std()
    np.testing.assert_allclose(mean, seen.mean(0), rtol=1e-12)
    np.testing.assert_allclose(std, seen.std(0), rtol=1e-10)


def test_states_observed_after_a_fold_wait_for_the_next_one():
    stats = RunningStats(1)
    stats.observe(np.array([[1.0], [3.0]]), np.ones(2, dtype=bool))
    stats.fold()
    frozen = stats.mean_std()
    stats.observe(np.array([[100.0]]), np.ones(1, dtype=bool))  # the next generation's states
    assert stats.mean_std()[0].tolist() == frozen[0].tolist() == [2.0]
    assert stats.mean_std()[1].tolist() == frozen[1].tolist() == [1.0]
    stats.fold()
    assert stats.mean_std()[0].tolist() == pytest.approx([104.0 / 3])


def test_state_dict_round_trips_exactly_and_empty_starts_afresh():
    stats = RunningStats(2)
    stats.observe(np.array([[0.1, 0.2], [0.3, 0.7]]), np.ones(2, dtype=bool))
    stats.fold()
    stats.observe(np.array([[1.0 / 3, 2.0]]), np.ones(1, dtype=bool))
    other = RunningStats(2)
    other.load_state_dict(stats.state_dict())
    assert other.state_dict() == stats.state_dict()
    other.fold()
    stats.fold()
    assert other.mean_std()[0].tolist() == stats.mean_std()[0].tolist()
    other.load_state_dict({})
    assert other.count == 0 and other.new_count == 0


def test_a_constant_dimension_is_divided_by_one_and_scaled_values_are_clipped():
    stats = RunningStats(2)
    stats.observe(np.array([[5.0, 1.0], [5.0, 3.0]]), np.ones(2, dtype=bool))
    stats.fold()
    mean, std = stats.mean_std()
    assert std.tolist() == [1.0, 1.0]
    out = scale_running(np.array([[5.0, 100.0]]), mean, std)
    assert out.tolist() == [[0.0, CLIP]]


def test_bounds_map_low_high_onto_minus_one_one():
    low, high = np.array([-1.2, -0.07]), np.array([0.6, 0.07])
    out = scale_bounds(np.array([[-1.2, 0.07], [-0.3, 0.0]]), low, high)
    np.testing.assert_allclose(out, [[-1.0, 1.0], [0.0, 0.0]], atol=1e-12)
