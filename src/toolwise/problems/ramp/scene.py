"""Ramp scenes: a platform with a reward on top, candidate ramps on the floor.

Platform height, ramp sizes and positions are drawn from the seeded
generator. A ramp's slope is ``atan(height / length)``; the robot climbs
slopes up to about 22 degrees (see :mod:`toolwise.world.robot`).
"""

from __future__ import annotations

import numpy as np

from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.placement import place_all
from toolwise.world.robot import RobotSpec
from toolwise.world.scene import SceneSpec

RAMP_COLOURS = ("green", "blue", "orange", "purple", "brown")
PLATFORM_X = 2.2


def make_scene(seed: int = 0, n_ramps: int = 3) -> SceneSpec:
    """Return the ramp instance of ``seed``."""
    rng = np.random.default_rng(seed)
    height = round(float(rng.uniform(0.12, 0.2)), 3)
    platform = ObjectSpec(
        "platform1", Kind.PLATFORM, PLATFORM_X, 0.0, 1.0, 1.0, height, colour="grey"
    )
    reward = ObjectSpec(
        "reward", Kind.BOX, PLATFORM_X + 0.2, 0.0, 0.06, 0.06, 0.06, colour="yellow", on="platform1"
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
                height=round(float(rng.uniform(0.08, 0.25)), 3),
                colour=RAMP_COLOURS[int(rng.integers(len(RAMP_COLOURS)))],
            )
        )

    def make(objects: tuple[ObjectSpec, ...]) -> SceneSpec:
        return SceneSpec(
            "ramp",
            objects,
            RobotSpec("robot", 0.0, 0.0, 0.0),
            watch=RobotSpec("learner", -1.0, 2.0, -0.8),
            arena=4.0,
        )

    return place_all(rng, make, (platform, reward), ramps, (-0.8, 1.2, -2.5, 2.5))
