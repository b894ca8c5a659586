"""Tray scenes: two rooms joined by a doorway, five small objects and some trays.

The first room is x < 0, the second x > 0, with a wall along x = 0 and a
doorway in it. Tray sizes, rims, orientation (some lie upside down) and all
positions are drawn from the seeded generator.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from toolwise.core.errors import InputError
from toolwise.world.objects import TRAY_RIM, WALL_THICKNESS, Kind, ObjectSpec
from toolwise.world.placement import place_all
from toolwise.world.robot import RobotSpec
from toolwise.world.scene import Room, SceneSpec

ARENA = 4.0
LOAD_COLOURS = ("red", "green", "blue", "yellow", "purple")
LOAD_GAP = 0.01  # m kept between loads on a tray, and between a load and the rim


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


def loaded(scene: SceneSpec, tray: str) -> SceneSpec:
    """The instance with every load already on ``tray``, as putting them there leaves them.

    The loads sit in rows across the tray's plate (inside its rim), evenly
    spaced. A tray too small to hold them all apart is an input error.
    """
    spec = scene.object(tray)
    if spec.kind is not Kind.TRAY:
        raise InputError(f"{tray} is a {spec.kind.value}, not a tray")
    loads = [o for o in scene.objects if o.kind is Kind.BOX]
    rim = TRAY_RIM if spec.rim > 0 and not spec.upside_down else 0.0
    inner = (spec.length - 2 * rim - 2 * LOAD_GAP, spec.width - 2 * rim - 2 * LOAD_GAP)
    side = max((max(o.length, o.width) for o in loads), default=0.0) + LOAD_GAP
    for rows in range(1, len(loads) + 1):
        columns = -(-len(loads) // rows)
        if inner[0] / columns >= side and inner[1] / rows >= side:
            break
    else:
        raise InputError(f"{tray} is too small to hold the {len(loads)} loads apart")
    c, s = math.cos(spec.yaw), math.sin(spec.yaw)
    placed = {}
    for k, load in enumerate(loads):
        row, column = divmod(k, columns)
        in_row = min(columns, len(loads) - row * columns)
        dx = (column - (in_row - 1) / 2) * inner[0] / columns
        dy = (row - (rows - 1) / 2) * inner[1] / rows
        x, y = spec.x + c * dx - s * dy, spec.y + s * dx + c * dy
        placed[load.name] = replace(load, x=x, y=y, yaw=spec.yaw, on=tray, z=0.0)
    objects = tuple(placed.get(o.name, o) for o in scene.objects)
    return replace(scene, objects=objects)
