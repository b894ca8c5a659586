"""Ramp scenes: a platform with a reward on top, candidate ramps on the floor.

The platform's height and each ramp's size, position and heading are drawn
from the seeded generator. A ramp's height is drawn around the platform's
and its slope from gentle to too steep, across the boundaries the robot's
own climb was measured to have (:mod:`.truth`), so that some ramps will do
and some will not; its length follows from the two.

The platform is a long step across the far end of the room, and ramps lie
between the robot's start and it, each in a lane of its own across the
room, with their tall ends roughly toward it (within 0.1 rad). A 4 kg ramp
hardly turns while it is pushed (about 0.1 rad per metre, see docs/world.md),
so a ramp is pushed straight, and the long platform is there to meet it;
the reward lies somewhere along the top. Of 300 instances drawn, about
seven in ten have a ramp the robot can use (wide enough for both wheels,
gentle enough to climb and about as high as the platform), one in eight
has none, and in the rest the best ramp lies within the measured
uncertainty of the boundary (``tests/problems/test_ramp.py``).

The experiment pool is odds and ends of the same kind, spread wider: ramps
of every height, length and width around platforms of several heights.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import replace

import numpy as np

from toolwise.core.errors import InputError, SpecError
from toolwise.problems.sampling import named, spread
from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.placement import CLEARANCE, place_all
from toolwise.world.robot import RobotSpec
from toolwise.world.scene import SceneSpec

RAMP_COLOURS = ("green", "blue", "orange", "purple", "brown")
PLATFORM_X = 2.4
PLATFORM_DEPTH = 1.2  # m, along x
PLATFORM_SPAN = 4.4  # m, along y
REWARD_BACK = 0.3  # m past the platform's middle, away from the ramps
RAMP_X = (-1.4, 0.6)  # m: the range of ramp centres along x
LANES = ((-1.5, -1.0), (-0.25, 0.25), (1.0, 1.5))  # m: ranges of ramp centres along y
RAMP_YAW = 0.1  # rad either side of facing the platform
HEIGHTS = (0.12, 0.2)  # m: the platform's
RISE = (-0.09, 0.05)  # m: a ramp's height above the platform's, in an instance
SLOPES = (math.radians(10.0), math.radians(32.0))  # of a ramp in an instance: its length follows
WIDTHS = (0.37, 0.75)  # m: all wide enough for the wheels (0.355 m, truth.py)
POOL_SLOPES = (math.radians(6.0), math.radians(36.0))  # of the ramps at hand
# What the robot can make, for designed experiments and for instances none
# at hand will do: a ramp's height and its slope (its length follows), with
# the tolerance each is designed to.
MAKEABLE = {
    "ramp": {
        "height": (0.06, 0.34, 0.015),
        "slope": (round(math.radians(4.0), 4), round(math.radians(40.0), 4), 0.044),
    }
}
PUSHER_ROOM = 0.5  # m of free floor behind a made ramp, for the robot that pushes it


def make_scene(seed: int = 0, n_ramps: int = 3) -> SceneSpec:
    """Return the ramp instance of ``seed``."""
    rng = np.random.default_rng(seed)
    platform = _platform("platform1", round(float(rng.uniform(*HEIGHTS)), 3))
    ramps = []
    for i in range(n_ramps):
        height = round(platform.height + float(rng.uniform(*RISE)), 3)
        slope = float(rng.uniform(*SLOPES))
        ramps.append(
            ObjectSpec(
                f"ramp{i + 1}",
                Kind.RAMP,
                0.0,
                0.0,
                length=round(height / math.tan(slope), 3),
                width=round(float(rng.uniform(*WIDTHS)), 3),
                height=height,
                colour=RAMP_COLOURS[int(rng.integers(len(RAMP_COLOURS)))],
            )
        )
    return _placed(rng, platform, ramps)


def experiment_pool(
    seed: int = 0, n_ramps: int = 10, n_platforms: int = 3
) -> dict[str, list[ObjectSpec]]:
    """Objects at hand for the robot's own experiments: ramps and platforms of varied sizes.

    Ramps vary in height (from well below the lowest platform to well above
    the highest), slope (from gentle to steeper than any robot of this size
    climbs) and width, spread jointly
    (:func:`toolwise.problems.sampling.spread`); a ramp's length follows
    from its height and slope. Platforms vary in height.
    """
    rng = np.random.default_rng(seed)
    platforms = [
        _platform(f"platform_{chr(97 + i)}", height)
        for i, (height,) in enumerate(spread(rng, [HEIGHTS], n_platforms))
    ]
    sizes = spread(rng, [(0.06, 0.28), POOL_SLOPES, WIDTHS], n_ramps)
    ramps = [
        ObjectSpec(
            f"ramp_{chr(97 + i)}",
            Kind.RAMP,
            0.0,
            0.0,
            length=round(min(max(height / math.tan(slope), 0.25), 1.2), 3),
            width=width,
            height=height,
            colour=RAMP_COLOURS[int(rng.integers(len(RAMP_COLOURS)))],
        )
        for i, (height, slope, width) in enumerate(sizes)
    ]
    return {"platform": platforms, "ramp": ramps}


def experiment_scene(objects: Mapping[str, ObjectSpec], seed: int = 0) -> SceneSpec:
    """An instance set up for one experiment: the given platform with the reward, the ramps.

    ``objects`` maps the names the objects take in the scene (those of the
    demonstration, so that the behaviour's effects still name them) to the
    platform and the ramps to use.
    """
    rng = np.random.default_rng(seed)
    platforms = named(objects, Kind.PLATFORM)
    ramps = named(objects, Kind.RAMP)
    if len(platforms) != 1 or not ramps or len(ramps) > len(LANES):
        raise InputError(f"a ramp experiment needs one platform and 1 to {len(LANES)} ramps")
    (platform,) = platforms
    return _placed(rng, replace(platform, x=PLATFORM_X, y=0.0, yaw=0.0), ramps)


def with_made(scene: SceneSpec, made: ObjectSpec, seed: int = 0) -> SceneSpec:
    """``scene`` with ``made`` (a ramp the robot made) in the lane of a ramp at hand.

    The lanes fill the room's width, one ramp each, so the made ramp takes the
    place of one at hand (the first, by name, from whose lane it can be pushed
    straight to the platform), which is taken away: the robot makes a ramp only
    where none at hand will do. It faces the platform, with the floor free
    from a robot's length behind it to the platform's face.
    """
    rng = np.random.default_rng(seed)
    (platform,) = scene.of_kind(Kind.PLATFORM)
    face = platform.x - platform.length / 2 - CLEARANCE

    def make(objects: tuple[ObjectSpec, ...]) -> SceneSpec:
        return replace(scene, objects=objects)

    for old in sorted(scene.of_kind(Kind.RAMP), key=lambda r: r.name):
        rest = tuple(o for o in scene.objects if o.name != old.name)
        back = old.x - made.length / 2 - PUSHER_ROOM
        if face - back <= made.length + PUSHER_ROOM:
            continue
        swept = replace(made, x=(back + face) / 2, length=face - back)
        try:  # the ramp, the robot behind it and the way to the platform: all free floor
            place_all(rng, make, rest, [swept], (swept.x, swept.x, old.y, old.y), (0.0, 0.0))
        except SpecError:
            continue
        return make((*rest, replace(made, x=old.x, y=old.y, yaw=0.0)))
    raise InputError(f"no lane for {made.name!r} with a clear push to the platform")


def _platform(name: str, height: float) -> ObjectSpec:
    return ObjectSpec(
        name, Kind.PLATFORM, PLATFORM_X, 0.0, PLATFORM_DEPTH, PLATFORM_SPAN, height, colour="grey"
    )


def _placed(rng: np.random.Generator, platform: ObjectSpec, ramps: list[ObjectSpec]) -> SceneSpec:
    """The platform with the reward somewhere on top, and each ramp in a lane of its own.

    The reward lies toward the platform's far edge, out of the way of a robot
    arriving up a ramp (which would knock it off).
    """
    reward_y = round(float(rng.uniform(-1.2, 1.2)), 3)
    reward = ObjectSpec(
        "reward",
        Kind.BOX,
        PLATFORM_X + REWARD_BACK,
        reward_y,
        0.06,
        0.06,
        0.06,
        colour="yellow",
        on=platform.name,
    )

    def make(objects: tuple[ObjectSpec, ...]) -> SceneSpec:
        return SceneSpec(
            "ramp",
            objects,
            RobotSpec("robot", -1.2, 2.0, -0.6),
            watch=RobotSpec("learner", -1.2, -2.4, 0.6),
            arena=4.0,
        )

    if len(ramps) > len(LANES):
        raise InputError(f"at most {len(LANES)} ramps fit an instance, not {len(ramps)}")
    placed: tuple[ObjectSpec, ...] = (platform, reward)
    lanes = [LANES[int(k)] for k in rng.permutation(len(LANES))]
    for ramp, lane in zip(ramps, lanes, strict=False):
        region = (*RAMP_X, *lane)
        placed = place_all(rng, make, placed, [ramp], region, (-RAMP_YAW, RAMP_YAW)).objects
    return make(placed)
