"""Pools of objects whose sizes are spread jointly, not each on its own."""

import itertools

import numpy as np

from toolwise.problems.sampling import spread
from toolwise.problems.stick_tube.scene import experiment_pool


def _least_gap(points, ranges):
    unit = [[(v - lo) / (hi - lo) for v, (lo, hi) in zip(p, ranges, strict=True)] for p in points]
    return min(np.hypot(*np.subtract(a, b)) for a, b in itertools.combinations(unit, 2))


def test_each_size_takes_one_value_in_each_slice_of_its_range():
    ranges = [(0.25, 1.0), (0.02, 0.12)]
    points = spread(np.random.default_rng(3), ranges, 10)
    assert len(points) == 10
    for axis, (low, high) in enumerate(ranges):
        slices = sorted(int((p[axis] - low) / (high - low) * 10) for p in points)
        assert slices == list(range(10))


def test_the_sizes_are_spread_further_apart_than_one_latin_hypercube_leaves_them():
    ranges = [(0.0, 1.0), (0.0, 1.0)]
    gaps = []
    for seed in range(20):
        rng = np.random.default_rng(seed)
        single = np.stack([(rng.permutation(10) + rng.uniform(size=10)) / 10 for _ in ranges], 1)
        gaps.append(
            (
                _least_gap(spread(np.random.default_rng(seed), ranges, 10), ranges),
                _least_gap(single, ranges),
            )
        )
    assert np.mean([g for g, _ in gaps]) > 1.5 * np.mean([g for _, g in gaps])


def test_the_same_seed_gives_the_same_pool():
    assert experiment_pool(5) == experiment_pool(5)
    assert experiment_pool(5) != experiment_pool(6)


def test_every_pool_has_a_long_stick_too_wide_for_some_tube():
    # Without one, no experiment could show that length alone is not enough.
    for seed in range(16):
        pool = experiment_pool(seed)
        assert any(
            s.length > t.length + 0.1 and s.width > t.width
            for s in pool["stick"]
            for t in pool["tube"]
        ), seed
