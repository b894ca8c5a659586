"""Getting clear: the primitives that take a robot off a pose too close to something.

A plan cannot start from a pose in collision, and a robot ends up in one
often: beside what it just pushed, or over a stick it just dropped. The way
out is found, not planned: one primitive that ends clear, or failing that
two. Reversing is tried first, since a robot is usually too close to what is
ahead. The free-floor behaviours (``goto``) and the tool-motion generator
both start this way.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from typing import Protocol

import numpy as np

from toolwise.motion.primitives import CalibratedPrimitive, Pose, compose


class Clearance(Protocol):
    """Anything that says whether a robot pose keeps its distance from obstacles."""

    def clearance_ok(self, x: float, y: float, yaw: float) -> bool: ...


def escape_route(
    primitives: Sequence[CalibratedPrimitive], space: Clearance, pose: Pose
) -> tuple[CalibratedPrimitive, ...] | None:
    """One primitive, or failing that two, that end clear of everything; or None.

    Two are needed where one leaves the robot as close to something else, as
    beside a tube's mouth with a stick just dropped behind it.
    """
    order = sorted(primitives, key=lambda p: (p.mean.dx >= 0, abs(p.mean.dtheta)))
    for prim in order:
        if space.clearance_ok(*compose(pose, prim.mean)):
            return (prim,)
    for first, second in itertools.product(order, order):
        if space.clearance_ok(*compose(compose(pose, first.mean), second.mean)):
            return (first, second)
    return None


def uniform_sampler(
    bounds: tuple[float, float, float, float],
) -> Callable[[np.random.Generator], Pose]:
    """Return a sampler of poses uniform over ``bounds`` and every heading."""
    x0, x1, y0, y1 = bounds

    def sample(rng: np.random.Generator) -> Pose:
        return (
            float(rng.uniform(x0, x1)),
            float(rng.uniform(y0, y1)),
            float(rng.uniform(-math.pi, math.pi)),
        )

    return sample
