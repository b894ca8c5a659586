"""Ground truth of the ramp problem, for grading only.

Nothing on the learning path imports this. A ramp is usable when the robot
can climb it onto the platform once it stands against it: wide enough for
both wheels, no steeper than the robot climbs, and no lower than the
platform by more than a wheel rolls up. The limits are what the robot's own
push and climb (:func:`toolwise.agent.trials.use_tool`) were measured to do
on experiment scenes, three runs a point, with a platform 0.16 m high:

* width: 0.34 m failed 3 of 3, 0.355 m worked 1 of 3, 0.37 m and more 3 of 3;
* height: 0.125 and 0.13 m failed 3 of 3, 0.135 m and more worked 3 of 3 (a
  ramp 0.2 m higher than the platform still works: the robot drops onto it);
* slope: 26 degrees worked 3 of 3, 28 degrees 1 of 3.

Issue "Precise concepts" turns this measurement into ``toolwise bench
boundary ramp``, with its uncertainty band.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.scene import SceneSpec

MIN_WIDTH_M = 0.355  # both wheels on the ramp
MAX_SLOPE_RAD = math.radians(27.0)  # the steepest the robot climbs
STEP_UP_M = 0.03  # m a ramp may stand below the platform: a wheel rolls up that


def usable(ramp: ObjectSpec, platform: ObjectSpec) -> bool:
    """Wide enough, gentle enough and high enough to climb onto the platform."""
    return (
        ramp.width >= MIN_WIDTH_M
        and ramp.slope <= MAX_SLOPE_RAD
        and ramp.height >= platform.height - STEP_UP_M
    )


def solvable(scene: SceneSpec) -> bool:
    """Whether some ramp of the instance is usable with its platform."""
    (platform,) = scene.of_kind(Kind.PLATFORM)
    return any(usable(r, platform) for r in scene.of_kind(Kind.RAMP))


def judge(objects: Mapping[str, ObjectSpec]) -> bool:
    """:func:`usable` of the objects by role (``ramp`` and ``platform``)."""
    return usable(objects["ramp"], objects["platform"])


def grade(scene: SceneSpec) -> str:
    """``solvable`` when some tool of the instance is usable, else ``unsolvable``
    (no band is measured yet, so nothing is ambiguous)."""
    return "solvable" if solvable(scene) else "unsolvable"
