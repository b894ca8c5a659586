"""Where to push the object: goal poses that straight pushes could reach.

The goal of a tool motion is a region given only as a test on object poses
(the effects, through the predicate definitions), so it has no direction of
its own. This module gives it one. From the object's pose it casts rays in
``RAYS`` directions, the object keeping its heading, and walks each until the
object would hit the static scene; the first pose on a ray that is in the
goal region is a *target*. Targets much further away than the nearest are
dropped (more than ``SPREAD`` times as far, and more than ``SPREAD_M``
further: a box just out of a tube's mouth has a target 6 cm away over the
tube's wall, diagonally, where no push at hand goes, and one 8 cm away
straight out). A push then counts as progress toward a target when it brings the
object nearer to it by at least ``PROGRESS`` of the distance it moves it
(so within about 45 degrees of the way to it), or when it brings the object
nearer to it at all while moving it within about 45 degrees of the target's
ray: toward the end of a tube, or toward the face of a platform, not along
it. The second way is for the last pushes into the region, which may enter
it anywhere along its edge, not just at the target. Where the goal also
depends on the object's heading at a target (a ramp must face the platform;
a box out of a tube may lie any way round), a push must also keep the
object's heading in the band of headings in which the goal holds at the
target, or not turn it further out of that band than it was.

When no ray reaches the goal (every way out is blocked, or the goal is
further than ``reach``), there are no targets and every push counts.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from toolwise.motion.geometry import Workspace
from toolwise.motion.primitives import Pose, wrap

RAYS = 16
STEP_M = 0.02  # m between the poses tried along a ray
REACH_M = 4.0  # m: the furthest a ray goes
SPREAD = 1.25  # targets at most this many times as far as the nearest are kept,
SPREAD_M = 0.1  # or this much further (m): an object at the region's edge has many near ones
PROGRESS = 0.7  # of a push's travel that must be toward a target
DEPTH_M = 0.3  # m into the region along a ray that a target lies, at most
BAND_SLACK_RAD = 0.05  # out of a target's heading band that still counts as in it
HEADING_M_PER_RAD = 1.0  # what a radian out of a heading band costs, in metres
PROBE_RAD = 0.6  # the heading offsets probed at a target, either way
PROBE_STEP_RAD = 0.05
_OFFSETS = np.linspace(-PROBE_RAD, PROBE_RAD, int(round(2 * PROBE_RAD / PROBE_STEP_RAD)) + 1)


@dataclass(frozen=True, slots=True)
class Targets:
    """Goal poses reached by straight rays from the object, nearest first, with the
    directions (radians) of their rays and, where the goal there depends on the
    object's heading, the band of heading offsets (radians) in which it holds."""

    poses: tuple[Pose, ...] = ()
    directions: tuple[float, ...] = ()
    bands: tuple[tuple[float, float] | None, ...] = ()

    def towards(self, before: Pose, after: Pose) -> bool:
        """Whether moving the object from ``before`` to ``after`` is progress."""
        dx, dy = after[0] - before[0], after[1] - before[1]
        moved = math.hypot(dx, dy)
        if not self.poses or moved < 1e-9:
            return True
        for pose, angle, band in zip(self.poses, self.directions, self.bands, strict=True):
            was, now = math.dist(before[:2], pose[:2]), math.dist(after[:2], pose[:2])
            along = dx * math.cos(angle) + dy * math.sin(angle) >= PROGRESS * moved
            if not (along and now < was) and was - now < PROGRESS * moved:
                continue
            if band is not None:
                off = _outside(wrap(after[2] - pose[2]), band)
                if off > BAND_SLACK_RAD and off > _outside(wrap(before[2] - pose[2]), band):
                    continue
            return True
        return False

    def cost(self, obj: Pose) -> float:
        """How far the object is from the nearest target, counting each radian its
        heading lies out of that target's band as ``HEADING_M_PER_RAD`` metres."""
        return min(
            (
                math.dist(obj[:2], t[:2])
                + (0.0 if band is None else HEADING_M_PER_RAD * _outside(wrap(obj[2] - t[2]), band))
                for t, band in zip(self.poses, self.bands, strict=True)
            ),
            default=0.0,
        )

    def distance(self, obj: Pose) -> float:
        """How far the object is from the nearest target (0 with no targets)."""
        return min((math.dist(obj[:2], t[:2]) for t in self.poses), default=0.0)


def goal_targets(
    goal: Callable[[Pose], bool],
    obj: Pose,
    space: Workspace,
    rays: int = RAYS,
    step_m: float = STEP_M,
    reach_m: float = REACH_M,
) -> Targets:
    """Cast rays from ``obj`` through ``space`` (the static scene, with the object's
    footprint) and return the goal poses they first reach."""
    distances = np.arange(step_m, reach_m + 1e-9, step_m)
    found: list[tuple[float, Pose, float]] = []
    for k in range(rays):
        angle = 2 * math.pi * k / rays
        line = np.stack(
            [
                obj[0] + distances * math.cos(angle),
                obj[1] + distances * math.sin(angle),
                np.full(distances.shape, obj[2]),
            ],
            axis=1,
        )
        free = space.valid(line)
        blocked = np.nonzero(~free)[0]
        end = int(blocked[0]) if len(blocked) else len(distances)
        inside = [i for i in range(end) if goal((float(line[i, 0]), float(line[i, 1]), obj[2]))]
        if not inside:
            continue
        # The target is the middle of the ray's first run through the region (at
        # most DEPTH_M deep): where the object is well inside it, not on its edge.
        first = last = inside[0]
        while last + 1 in inside and (last + 1 - first) * step_m < DEPTH_M:
            last += 1
        middle = (first + last) // 2
        found.append(
            (
                float(distances[first]),
                (float(line[middle, 0]), float(line[middle, 1]), obj[2]),
                angle,
            )
        )
    if not found:
        return Targets()
    nearest = min(d for d, _, _ in found)
    kept = [(p, a) for d, p, a in sorted(found) if d <= max(SPREAD * nearest, nearest + SPREAD_M)]
    bands = tuple(_band(goal, p) for p, _ in kept)
    return Targets(tuple(p for p, _ in kept), tuple(a for _, a in kept), bands)


def _band(goal: Callable[[Pose], bool], target: Pose) -> tuple[float, float] | None:
    """The heading offsets around ``target`` in which the goal holds (the run of
    ``PROBE_STEP_RAD`` steps through 0), or None where it holds at every one probed."""
    holds = [goal((target[0], target[1], target[2] + d)) for d in _OFFSETS]
    if all(holds):
        return None
    middle = len(_OFFSETS) // 2
    lo = hi = middle
    while lo > 0 and holds[lo - 1]:
        lo -= 1
    while hi < len(_OFFSETS) - 1 and holds[hi + 1]:
        hi += 1
    return (float(_OFFSETS[lo]), float(_OFFSETS[hi]))


def _outside(offset: float, band: tuple[float, float]) -> float:
    """How far a heading offset lies outside a band (0 inside it)."""
    return max(band[0] - offset, offset - band[1], 0.0)
