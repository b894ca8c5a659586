"""Tray scenes: two rooms joined by a doorway, small loads and some trays.

The first room is x < 0, the second x > 0, with a wall along x = 0 and a
doorway in its middle. The robot starts at the back of the first room. The
trays lie between it and the wall, each in a lane of its own across the
room, with its handle toward the robot (within 0.15 rad): a tray is taken by
its handle and pushed ahead, so a tray lying with its handle against a wall
or against another tray could not be taken at all. The loads lie about the
first room, clear of the room the robot needs beside each tray to put a load
on it and behind it to take its handle.

Tray sizes, rims and orientation (some lie upside down, some have no rim)
are drawn from the seeded generator, so that most instances (about two in
three, ``tests/problems/test_tray.py``) have a tray the robot can use.

The experiment pool is trays of the same kind, spread wider over length,
width and rim, some upside down, and sets of loads of varied number and size.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import replace

import numpy as np

from toolwise.core.errors import InputError, SpecError
from toolwise.problems.sampling import named, spread
from toolwise.world.objects import TRAY_HANDLE, WALL_THICKNESS, Kind, ObjectSpec
from toolwise.world.placement import place_all
from toolwise.world.robot import RobotSpec
from toolwise.world.scene import Room, SceneSpec

ARENA = 4.0
LOAD_COLOURS = ("red", "green", "blue", "yellow", "purple", "orange", "pink")
LOADS = 5
LOAD_SIDES = (0.04, 0.07)  # m, each side of a load
LOAD_GAP = 0.01  # m kept between loads on a tray, and between a load and the rim
DOOR_WIDTHS = (0.8, 1.0)  # m
TRAY_X = (-2.6, -2.2)  # m: the range of tray centres along x
LANES = ((-2.0, -1.6), (-0.2, 0.2), (1.6, 2.0))  # m: ranges of tray centres along y
TRAY_YAW = 0.15  # rad either side of the handle facing the robot (-x)
LENGTHS = (0.28, 0.6)  # m
WIDTHS = (0.22, 0.42)  # m
RIMS = (0.01, 0.05)  # m, of a tray that has one
NO_RIM = 0.25  # the chance a tray has none
POOL_KINDS = ("rimmed", "flat", "rimmed", "down")  # the turns kinds take in the pool
UPSIDE_DOWN = 0.25  # the chance a rimmed tray lies upside down
SIDE_ROOM = 0.45  # m kept free of loads beside a tray: the robot comes in across its sides
BACK_ROOM = 0.8  # m kept free of loads behind a tray's handle: the robot takes it from there
LOAD_REGION = (-3.6, -0.5, -3.0, 3.0)  # m: x_min, x_max, y_min, y_max
# What the robot can make for its experiments: (least, greatest, tolerance), m.
MAKEABLE = {
    "tray": {"length": (0.2, 0.7, 0.025), "width": (0.18, 0.44, 0.03), "rim": (0.0, 0.05, 0.02)},
    # the loads: each side, within what the instances draw
    "box": {"length": (*LOAD_SIDES, 0.005), "width": (*LOAD_SIDES, 0.005)},
}
MAKEABLE_SYMBOLS = {"tray": {"orientation": ("up", "down")}}
ROBOT_START = (-0.9, 1.0, math.pi)
MAX_DRAWS = 50  # of a tray's place in its lane


def make_scene(seed: int = 0, n_trays: int = 3) -> SceneSpec:
    """Return the tray instance of ``seed``."""
    rng = np.random.default_rng(seed)
    door = round(float(rng.uniform(*DOOR_WIDTHS)), 3)
    loads = [_load(i, *(float(rng.uniform(*LOAD_SIDES)) for _ in range(2))) for i in range(LOADS)]
    trays = []
    for i in range(n_trays):
        rim = 0.0 if rng.random() < NO_RIM else round(float(rng.uniform(*RIMS)), 3)
        trays.append(
            _tray(
                f"tray{i + 1}",
                float(rng.uniform(*LENGTHS)),
                float(rng.uniform(*WIDTHS)),
                rim,
                bool(rim > 0 and rng.random() < UPSIDE_DOWN),
            )
        )
    return _placed(rng, door, trays, loads)


def experiment_pool(
    seed: int = 0, n_trays: int = 10, n_load_sets: int = 4
) -> dict[str, list[ObjectSpec] | list[tuple[ObjectSpec, ...]]]:
    """Objects at hand for the robot's own experiments: trays, and sets of loads.

    Trays vary in length and width, spread jointly
    (:func:`toolwise.problems.sampling.spread`), and come in three kinds:
    upright with a rim, flat (no rim) and upside down. Ranked by area, the
    kinds take turns, so that each kind comes small and large: otherwise a
    pool whose flat trays are all small could not tell the learner whether
    the rim or the size is what matters. Rims are spread from low to high.
    Load sets vary in number (two to five) and size.
    """
    rng = np.random.default_rng(seed)
    sizes = spread(rng, [(0.2, 0.62), (0.18, 0.44)], n_trays)
    rims = iter(spread(rng, [(RIMS[0] / 2, RIMS[1])], n_trays))
    # Every kind of tray in every size: by area, the kinds take turns.
    by_area = sorted(range(n_trays), key=lambda k: sizes[k][0] * sizes[k][1])
    kinds = {k: POOL_KINDS[i % len(POOL_KINDS)] for i, k in enumerate(by_area)}
    trays = []
    for i, (length, width) in enumerate(sizes):
        rim = 0.0 if kinds[i] == "flat" else next(rims)[0]
        trays.append(_tray(f"tray_{chr(97 + i)}", length, width, rim, kinds[i] == "down"))
    sets = []
    for k, (count, side) in enumerate(spread(rng, [(2.0, LOADS + 0.999), LOAD_SIDES], n_load_sets)):
        n = int(count)
        sides = np.clip(side + rng.uniform(-0.008, 0.008, (n, 2)), *LOAD_SIDES)
        sets.append(
            tuple(
                replace(_load(i, a, b), name=f"load_{chr(97 + k)}{i + 1}")
                for i, (a, b) in enumerate(sides)
            )
        )
    return {"tray": trays, "box": sets}


def experiment_scene(objects: Mapping[str, ObjectSpec], seed: int = 0) -> SceneSpec:
    """An instance set up for one experiment: the given trays and loads, placed as usual.

    ``objects`` maps the names the objects take in the scene (those of the
    demonstration, so that the behaviour's effects still name them) to the
    trays and loads to use.
    """
    rng = np.random.default_rng(seed)
    trays = named(objects, Kind.TRAY)
    loads = named(objects, Kind.BOX)
    if not trays or len(trays) > len(LANES) or not loads:
        raise InputError(f"a tray experiment needs 1 to {len(LANES)} trays and some loads")
    door = round(float(rng.uniform(*DOOR_WIDTHS)), 3)
    return _placed(rng, door, trays, loads)


def _load(i: int, side_a: float, side_b: float) -> ObjectSpec:
    return ObjectSpec(
        f"item{i + 1}",
        Kind.BOX,
        0.0,
        0.0,
        round(side_a, 3),
        round(side_b, 3),
        0.05,
        colour=LOAD_COLOURS[i % len(LOAD_COLOURS)],
    )


def _tray(name: str, length: float, width: float, rim: float, upside_down: bool) -> ObjectSpec:
    return ObjectSpec(
        name,
        Kind.TRAY,
        0.0,
        0.0,
        length=round(length, 3),
        width=round(width, 3),
        height=0.05,
        rim=rim,
        upside_down=upside_down,
        colour="brown",
    )


def _placed(
    rng: np.random.Generator, door: float, trays: Sequence[ObjectSpec], loads: Sequence[ObjectSpec]
) -> SceneSpec:
    """The wall with its doorway, each tray in a lane of its own, and the loads about.

    Loads are placed with every tray stood in for by a larger keep-out
    rectangle (room beside it and behind its handle), then the trays go back.
    """
    wall = ObjectSpec(
        "wall1",
        Kind.WALL,
        0.0,
        0.0,
        2 * ARENA,
        WALL_THICKNESS,
        0.5,
        yaw=math.pi / 2,
        doorway=door,
        door_offset=0.0,
        colour="white",
    )
    rooms = (Room("room1", -ARENA, 0.0, -ARENA, ARENA), Room("room2", 0.0, ARENA, -ARENA, ARENA))

    def make(objects: tuple[ObjectSpec, ...]) -> SceneSpec:
        return SceneSpec(
            "tray",
            objects,
            RobotSpec("robot", *ROBOT_START),
            watch=RobotSpec("learner", -3.4, 3.2, -0.6),
            rooms=rooms,
            arena=ARENA,
        )

    if len(trays) > len(LANES):
        raise InputError(f"at most {len(LANES)} trays fit an instance, not {len(trays)}")
    placed: tuple[ObjectSpec, ...] = (wall,)
    lanes = [LANES[int(k)] for k in rng.permutation(len(LANES))]
    keep_out: tuple[ObjectSpec, ...] = ()
    yaw_range = (math.pi - TRAY_YAW, math.pi + TRAY_YAW)
    for tray, lane in zip(trays, lanes, strict=False):
        # A wide tray turned toward a neighbour's may leave no room between
        # them for the robot to come in; such a draw is drawn again.
        for _ in range(MAX_DRAWS):
            drawn = place_all(rng, make, placed, [tray], (*TRAY_X, *lane), yaw_range).objects
            room = _keep_out(drawn[-1])
            try:
                make((wall, *keep_out, room))
            except SpecError:
                continue
            break
        else:
            raise SpecError(f"no room beside {tray.name} in its lane", field="objects")
        placed, keep_out = drawn, (*keep_out, room)
    real = placed[1:]
    scattered = place_all(rng, make, (wall, *keep_out), list(loads), LOAD_REGION).objects
    return make((wall, *real, *scattered[1 + len(keep_out) :]))


def with_made(scene: SceneSpec, made: ObjectSpec, seed: int = 0) -> SceneSpec:
    """``scene`` with ``made`` (a tray the robot made) in the lane of a tray at hand.

    The made tray takes the place of one at hand (the first, by name, where
    it fits with the room the robot needs beside it and behind its handle
    free of loads), which is taken away: the robot makes a tray only where
    none at hand will do.
    """
    del seed  # the lane is taken as it is: nothing is drawn
    loads = [o for o in scene.objects if o.kind is Kind.BOX]
    for old in sorted(scene.of_kind(Kind.TRAY), key=lambda t: t.name):
        tray = replace(made, x=old.x, y=old.y, yaw=old.yaw)
        rest = tuple(o for o in scene.objects if o.name != old.name)
        room = _keep_out(tray)
        try:
            replace(scene, objects=(*(o for o in rest if o.kind is not Kind.BOX), room, *loads))
            return replace(scene, objects=(*rest, tray))
        except SpecError:
            continue
    raise InputError(f"no lane for {made.name!r} with room about it")


def _keep_out(tray: ObjectSpec) -> ObjectSpec:
    """A wall-like stand-in covering the tray, the room beside it and behind its handle."""
    back = TRAY_HANDLE[0] + BACK_ROOM
    c, s = math.cos(tray.yaw), math.sin(tray.yaw)
    shift = back / 2  # toward the handle, at the tray's +x end
    return ObjectSpec(
        f"{tray.name}_room",
        Kind.WALL,
        tray.x + c * shift,
        tray.y + s * shift,
        tray.length + back,
        tray.width + 2 * SIDE_ROOM,
        0.05,
        yaw=tray.yaw,
        colour="white",
    )


def loaded(scene: SceneSpec, tray: str) -> SceneSpec:
    """The instance with every load already on ``tray``, as putting them there leaves them.

    The loads sit in rows across the tray's plate (inside its rim), evenly
    spaced. A tray too small to hold them all apart is an input error.
    """
    spec = scene.object(tray)
    if spec.kind is not Kind.TRAY:
        raise InputError(f"{tray} is a {spec.kind.value}, not a tray")
    loads = [o for o in scene.objects if o.kind is Kind.BOX]
    inner = tuple(side - 2 * LOAD_GAP for side in spec.inside)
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
