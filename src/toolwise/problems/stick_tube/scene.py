"""Stick-and-tube scenes: a reward in a horizontal tube, candidate sticks around it.

The tube lies along the y axis ahead of the robot, so the reward can be
pushed out of either end. Tube sizes, stick sizes, colours and positions are
drawn from the seeded generator: the same seed gives the same instance.
"""

from __future__ import annotations

import numpy as np

from toolwise.world.objects import COLOURS, Kind, ObjectSpec
from toolwise.world.placement import place_all
from toolwise.world.robot import RobotSpec
from toolwise.world.scene import SceneSpec

STICK_COLOURS = ("red", "green", "blue", "yellow", "orange", "purple", "brown")
TUBE_X = 1.6


def make_scene(seed: int = 0, n_sticks: int = 4) -> SceneSpec:
    """Return the stick-and-tube instance of ``seed``."""
    rng = np.random.default_rng(seed)
    length = round(float(rng.uniform(0.4, 0.7)), 3)
    width = round(float(rng.uniform(0.08, 0.14)), 3)
    tube = ObjectSpec(
        "tube1", Kind.TUBE, TUBE_X, 0.0, length, width, 0.08, yaw=np.pi / 2, colour="grey"
    )
    reward = ObjectSpec("reward", Kind.BOX, TUBE_X, 0.0, 0.06, 0.06, 0.06, colour="yellow")
    sticks = []
    for i in range(n_sticks):
        colour = STICK_COLOURS[int(rng.integers(len(STICK_COLOURS)))]
        assert colour in COLOURS
        sticks.append(
            ObjectSpec(
                f"stick{i + 1}",
                Kind.STICK,
                0.0,
                0.0,
                length=round(float(rng.uniform(0.25, 1.0)), 3),
                width=round(float(rng.uniform(0.02, 0.09)), 3),
                height=0.03,
                colour=colour,
            )
        )

    def make(objects: tuple[ObjectSpec, ...]) -> SceneSpec:
        return SceneSpec(
            "stick-tube",
            objects,
            RobotSpec("robot", 0.0, 0.0, 0.0),
            watch=RobotSpec("learner", -1.2, 1.6, -0.6),
            arena=4.0,
        )

    return place_all(rng, make, (tube, reward), sticks, (-0.6, 1.0, -1.8, 1.8))
