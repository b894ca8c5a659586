"""Spreading the sizes of objects at hand over the space of sizes they may take.

A pool of objects for the robot's experiments should not leave a corner of
that space empty. If every wide stick happens to be short, no experiment can
show that a long stick is not enough when it is too wide, and a learner that
only sees the pool has no reason to look at width at all.

:func:`spread` draws a Latin hypercube, which puts one value of each size in
each of ``n`` equal slices of its range, so that each size on its own is
spread. Several such designs are drawn, and the one whose closest two objects
are furthest apart (in sizes scaled to their ranges) is kept, so that the
sizes are spread jointly as well: a "maximin" design. It knows nothing of
what the sizes are for.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import replace

import numpy as np

from toolwise.world.objects import Kind, ObjectSpec

DESIGNS = 64  # Latin hypercubes drawn; the most spread one is kept


def spread(
    rng: np.random.Generator, ranges: Sequence[tuple[float, float]], n: int, digits: int = 3
) -> list[tuple[float, ...]]:
    """``n`` points, one coordinate per ``(low, high)`` range, spread over them jointly.

    Each coordinate takes one value in each of ``n`` equal slices of its
    range (in a shuffled order), and of ``DESIGNS`` such draws the one with
    the largest least distance between two points is returned, rounded to
    ``digits``. The same generator state gives the same points.
    """
    if n < 1 or not ranges:
        return [() for _ in range(max(n, 0))]
    best, best_gap = np.zeros((n, len(ranges))), -1.0
    for _ in range(DESIGNS):
        unit = np.stack([(rng.permutation(n) + rng.uniform(size=n)) / n for _ in ranges], axis=1)
        gap = _least_gap(unit)
        if gap > best_gap:
            best, best_gap = unit, gap
    low = np.asarray([r[0] for r in ranges])
    high = np.asarray([r[1] for r in ranges])
    points = low + (high - low) * best
    return [tuple(round(float(v), digits) for v in row) for row in points]


def named(objects: Mapping[str, ObjectSpec], kind: Kind) -> list[ObjectSpec]:
    """The objects of ``kind`` among ``objects``, each under the name it is keyed by.

    An experiment scene takes the objects at hand under the names they had in
    the demonstration, so that the behaviour's effects still name them.
    """
    return [replace(o, name=n) for n, o in objects.items() if o.kind is kind]


def _least_gap(unit: np.ndarray) -> float:
    if len(unit) < 2:
        return 0.0
    gaps = np.linalg.norm(unit[:, None, :] - unit[None, :, :], axis=-1)
    return float(gaps[np.triu_indices(len(unit), k=1)].min())
