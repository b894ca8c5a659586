"""Ground truth of the ramp problem, for grading only.

Nothing on the learning path imports this. A ramp is usable when the robot
can climb it onto the platform once it stands against it: wide enough for
both wheels, no steeper than the robot climbs, and at least as high as the
platform, less the few millimetres a wheel rolls up. These are the limits
the rival is written with (:mod:`.rival`) and the climbing limit measured
in ``tests/world/test_robot.py``; a ramp higher than the platform was
measured to do (the robot drops onto it: 0.14 m higher, in the
experiments of ``toolwise learn ramp``). Issue "Precise concepts" replaces
these with the boundary that ``toolwise bench boundary ramp`` measures.
"""

from __future__ import annotations

import math

from toolwise.core.errors import InputError
from toolwise.problems.ramp.scene import make_scene
from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.scene import SceneSpec

MIN_WIDTH_M = 0.45  # both wheels on the ramp
MAX_SLOPE_RAD = math.radians(24.0)  # the steepest the robot climbs every time
STEP_UP_M = 0.005  # m a ramp may stand below the platform: a wheel rolls up that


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


def evaluation_scene(seed: int, solvable_wanted: bool) -> SceneSpec:
    """A held-out instance, drawn as :func:`make_scene` draws them, with a usable ramp or none.

    Instances come from seeds derived from ``seed``, in turn, until one is of
    the kind asked for: nothing about them is filtered but that.
    """
    for k in range(10_000):
        scene = make_scene(1_000_003 * (seed + 1) + k)
        if solvable(scene) == solvable_wanted:
            return scene
    raise InputError(f"no evaluation instance of that kind near seed {seed}")
