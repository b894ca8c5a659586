"""Tray scenes: two rooms joined by a doorway, five small objects and some trays.

The first room is x < 0, the second x > 0, with a wall along x = 0 and a
doorway in it. Tray sizes, rims, orientation (some lie upside down) and all
positions are drawn from the seeded generator.
"""

from __future__ import annotations

import numpy as np

from toolwise.world.objects import WALL_THICKNESS, Kind, ObjectSpec
from toolwise.world.placement import place_all
from toolwise.world.robot import RobotSpec
from toolwise.world.scene import Room, SceneSpec

ARENA = 4.0
LOAD_COLOURS = ("red", "green", "blue", "yellow", "purple")


def make_scene(seed: int = 0, n_trays: int = 3) -> SceneSpec:
    """Return the tray instance of ``seed``."""
    rng = np.random.default_rng(seed)
    door = round(float(rng.uniform(0.8, 1.0)), 3)
    wall = ObjectSpec(
        "wall1",
        Kind.WALL,
        0.0,
        0.0,
        2 * ARENA,
        WALL_THICKNESS,
        0.5,
        yaw=np.pi / 2,
        doorway=door,
        door_offset=0.0,
        colour="white",
    )
    loads = []
    for i in range(5):
        side_a, side_b = (round(float(rng.uniform(0.04, 0.07)), 3) for _ in range(2))
        loads.append(
            ObjectSpec(
                f"item{i + 1}", Kind.BOX, 0.0, 0.0, side_a, side_b, 0.05, colour=LOAD_COLOURS[i]
            )
        )
    trays = []
    for i in range(n_trays):
        rim = 0.0 if rng.random() < 0.3 else round(float(rng.uniform(0.01, 0.05)), 3)
        trays.append(
            ObjectSpec(
                f"tray{i + 1}",
                Kind.TRAY,
                0.0,
                0.0,
                length=round(float(rng.uniform(0.2, 0.5)), 3),
                width=round(float(rng.uniform(0.2, 0.4)), 3),
                height=0.05,
                rim=rim,
                upside_down=bool(rng.random() < 0.3 and rim > 0),
                colour="brown",
            )
        )
    rooms = (Room("room1", -ARENA, 0.0, -ARENA, ARENA), Room("room2", 0.0, ARENA, -ARENA, ARENA))

    def make(objects: tuple[ObjectSpec, ...]) -> SceneSpec:
        return SceneSpec(
            "tray",
            objects,
            RobotSpec("robot", -1.0, 0.0, 0.0),
            watch=RobotSpec("learner", 1.5, 1.5, -2.4),
            rooms=rooms,
            arena=ARENA,
        )

    return place_all(rng, make, (wall,), [*trays, *loads], (-3.0, -0.5, -2.5, 2.5))
