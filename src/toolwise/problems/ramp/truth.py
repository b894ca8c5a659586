"""Ground truth of the ramp problem, for grading only.

Nothing on the learning path imports this. A ramp is usable when the robot
can climb it onto the platform once it stands against it: wide enough for
both wheels, no steeper than the robot climbs, and no lower than the
platform by more than a wheel rolls up. The truth is what the robot's own
push and climb do, measured by ``toolwise bench boundary ramp`` (five runs
a point, on platforms spread over the heights the generator draws, each in
a fresh instance):

* height, the ramp's less the platform's (the ramp 15 degrees steep): from
  -0.07 to -0.03 m every run failed (the robot drives into the ramp's top
  edge against the platform's, or rolls back), -0.02 m worked 4 of 5, from
  -0.01 m 5 of 5. Boundary -0.024 m, band [-0.03, -0.01] m;
* slope (the ramp 2 cm higher than the platform): up to 0.454 rad (26
  degrees) 5 of 5, 0.489 rad (28 degrees) 3 of 5 (the two higher
  platforms' ramps failed: a longer climb at the same slope), from 0.524 rad
  (30 degrees) 0 of 5. Boundary 0.494 rad, band [0.454, 0.524] rad.

The width was measured once by hand, three runs a point on a platform
0.16 m high: 0.34 m failed 3 of 3, 0.355 m worked 1 of 3, 0.37 m and more 3
of 3. Every ramp the generator draws is at least 0.37 m wide, so the width
never decides an instance.

A ramp beyond both bands is usable, one short of either is not, and one
inside a band is neither: an instance whose best ramp is there is graded
``ambiguous`` and reported apart.

``reaches`` is the idealised concept, the benchmark's peer: a ramp as high
as the platform, whatever its slope.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import replace

from toolwise.core.errors import InputError
from toolwise.problems.grading import graded
from toolwise.problems.ramp.scene import HEIGHTS, make_scene
from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.scene import SceneSpec

MIN_WIDTH_M = 0.355  # both wheels on the ramp
HEIGHT_BOUNDARY_M = -0.024  # the ramp's height less the platform's
HEIGHT_BAND_M = (-0.03, -0.01)
SLOPE_BOUNDARY_RAD = 0.494
SLOPE_BAND_RAD = (0.454, 0.524)

# The sweep ``toolwise bench boundary ramp`` measures the truth with: the
# ramp's height less the platform's, and the ramp's slope.
SWEEPS = {
    "height_margin": tuple(round(-0.07 + 0.01 * k, 3) for k in range(9)),
    "slope": tuple(round(math.radians(18.0 + 2.0 * k), 4) for k in range(9)),
}
SWEEP_RUNS = 5  # runs a point, each with its own platform: heights spread over the generator's
UNITS = {"height_margin": "m", "slope": "rad"}
IDEALISED = "a ramp as high as the platform (Hr >= Hp)"
SAFE_SLOPE_RAD = math.radians(15.0)  # the slope of the ramps on the height axis
SAFE_RISE_M = 0.02  # how much higher than the platform a ramp is on the slope axis
SWEEP_WIDTH_M = 0.5


def reaches(ramp: ObjectSpec, platform: ObjectSpec) -> bool:
    """The idealised concept: the ramp is as high as the platform."""
    return ramp.height >= platform.height


def judged(ramp: ObjectSpec, platform: ObjectSpec) -> bool | None:
    """Whether the robot can climb onto ``platform`` up ``ramp``: True beyond both
    bands, False short of either, None (ambiguous) inside a band."""
    rise = ramp.height - platform.height
    if ramp.width < MIN_WIDTH_M or rise <= HEIGHT_BAND_M[0] or ramp.slope >= SLOPE_BAND_RAD[1]:
        return False
    if rise >= HEIGHT_BAND_M[1] and ramp.slope <= SLOPE_BAND_RAD[0]:
        return True
    return None


def usable(ramp: ObjectSpec, platform: ObjectSpec) -> bool:
    """Whether the ramp is judged to do (ambiguous ones are not)."""
    return judged(ramp, platform) is True


def solvable(scene: SceneSpec) -> bool:
    """Whether some ramp of the instance is judged usable with its platform."""
    return grade(scene) == "solvable"


def judge(objects: Mapping[str, ObjectSpec]) -> bool | None:
    """:func:`judged` of the objects by role (``ramp`` and ``platform``)."""
    return judged(objects["ramp"], objects["platform"])


def grade(scene: SceneSpec) -> str:
    """``solvable`` when some ramp is judged to do, ``unsolvable`` when every one is
    judged not to, else ``ambiguous``."""
    (platform,) = scene.of_kind(Kind.PLATFORM)
    return graded(judged(ramp, platform) for ramp in scene.of_kind(Kind.RAMP))


def sweep_objects(axis: str, value: float, run: int) -> dict[str, ObjectSpec]:
    """The platform of run ``run`` and a ramp ``value`` across the boundary on
    ``axis``, clearly inside it on the other. The runs' platforms spread over the
    heights the generator draws."""
    drawn = make_scene(0)
    (platform,) = drawn.of_kind(Kind.PLATFORM)
    at = (run % SWEEP_RUNS + 0.5) / SWEEP_RUNS
    platform = replace(platform, height=round(HEIGHTS[0] + at * (HEIGHTS[1] - HEIGHTS[0]), 3))
    if axis == "height_margin":
        height, slope = platform.height + value, SAFE_SLOPE_RAD
    elif axis == "slope":
        height, slope = platform.height + SAFE_RISE_M, value
    else:
        raise InputError(f"no sweep axis {axis!r} for the ramp")
    like = drawn.of_kind(Kind.RAMP)[0]
    ramp = like.with_attributes("ramp", width=SWEEP_WIDTH_M, height=round(height, 4), slope=slope)
    return {"ramp": ramp, "platform": platform}


def idealised(objects: Mapping[str, ObjectSpec]) -> bool:
    """The idealised concept, the benchmark's peer."""
    return reaches(objects["ramp"], objects["platform"])
