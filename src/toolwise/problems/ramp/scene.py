"""Ramp scenes: a platform with a reward on top, candidate ramps on the floor.

The platform's height and each ramp's size, position and heading are drawn
from the seeded generator. A ramp's height is drawn around the platform's, so
that some ramps reach it and some do not. The robot climbs slopes up to 26
degrees onto a platform no higher than the ramp (see
:mod:`toolwise.world.robot`).

The platform is a long step across the far end of the room, and ramps lie
between the robot's start and it, with their tall ends roughly toward it
(within 0.2 rad). A 4 kg ramp hardly turns while it is pushed (about
0.1 rad per metre, see the README), so a ramp is pushed straight, and the
long platform is there to meet it; the reward lies somewhere along the top.
"""

from __future__ import annotations

import numpy as np

from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.placement import place_all
from toolwise.world.robot import RobotSpec
from toolwise.world.scene import SceneSpec

RAMP_COLOURS = ("green", "blue", "orange", "purple", "brown")
PLATFORM_X = 2.4
PLATFORM_DEPTH = 1.2  # m, along x
PLATFORM_SPAN = 3.2  # m, along y
RAMP_REGION = (-1.6, 0.9, -1.1, 1.1)  # m: x_min, x_max, y_min, y_max of ramp centres
RAMP_YAW = 0.2  # rad either side of facing the platform


def make_scene(seed: int = 0, n_ramps: int = 3) -> SceneSpec:
    """Return the ramp instance of ``seed``."""
    rng = np.random.default_rng(seed)
    height = round(float(rng.uniform(0.12, 0.2)), 3)
    platform = ObjectSpec(
        "platform1",
        Kind.PLATFORM,
        PLATFORM_X,
        0.0,
        PLATFORM_DEPTH,
        PLATFORM_SPAN,
        height,
        colour="grey",
    )
    reward_y = round(float(rng.uniform(-1.2, 1.2)), 3)
    reward = ObjectSpec(
        "reward", Kind.BOX, PLATFORM_X, reward_y, 0.06, 0.06, 0.06, colour="yellow", on="platform1"
    )
    ramps = []
    for i in range(n_ramps):
        ramps.append(
            ObjectSpec(
                f"ramp{i + 1}",
                Kind.RAMP,
                0.0,
                0.0,
                length=round(float(rng.uniform(0.3, 1.0)), 3),
                width=round(float(rng.uniform(0.3, 0.7)), 3),
                height=round(height + float(rng.uniform(-0.05, 0.05)), 3),
                colour=RAMP_COLOURS[int(rng.integers(len(RAMP_COLOURS)))],
            )
        )

    def make(objects: tuple[ObjectSpec, ...]) -> SceneSpec:
        return SceneSpec(
            "ramp",
            objects,
            RobotSpec("robot", -1.2, 2.0, -0.6),
            watch=RobotSpec("learner", -1.2, -2.4, 0.6),
            arena=4.0,
        )

    return place_all(rng, make, (platform, reward), ramps, RAMP_REGION, (-RAMP_YAW, RAMP_YAW))
