"""Getting clear: the primitives that take a robot off a pose too close to something.

A plan cannot start from a pose in collision, and a robot ends up in one
often: beside what it just pushed, or over a stick it just dropped. The way
out is found, not planned: one primitive that ends clear, or failing that
two, or three. Reversing is tried first, since a robot is usually too close to what is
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

MAX_ESCAPE = 3  # primitives in a row, at most, to get clear


class Clearance(Protocol):
    """Anything that says whether a robot pose keeps its distance from obstacles."""

    def clearance_ok(self, x: float, y: float, yaw: float) -> bool: ...


def escape_route(
    primitives: Sequence[CalibratedPrimitive], space: Clearance, pose: Pose
) -> tuple[CalibratedPrimitive, ...] | None:
    """The shortest run of primitives, up to ``MAX_ESCAPE`` long, that ends clear of
    everything; or None.

    More than one is needed where one leaves the robot as close to something
    else, as beside a tube's mouth with a stick just dropped behind it.
    """
    order = sorted(primitives, key=lambda p: (p.mean.dx >= 0, abs(p.mean.dtheta)))
    for length in range(1, MAX_ESCAPE + 1):
        for route in itertools.product(order, repeat=length):
            end = pose
            for prim in route:
                end = compose(end, prim.mean)
            if space.clearance_ok(*end):
                return route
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
