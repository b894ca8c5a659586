"""What an environment shows its agent: fixed-size arrays over a scene's objects.

A scene's objects go into ``max_objects`` slots in the scene's own order;
slots past the last object have kind 0 and zeros elsewhere. The keys:

- ``robot``: the robot's floor pose, x and y (m) and heading (rad);
- ``gripper``: the lift's height and the fingers' opening (m);
- ``closed``: 1 while the fingers are commanded shut;
- ``held``: 0 when the hand is empty, else 1 + the slot of the object held;
- ``poses``: each object's x, y, z (m) and heading (rad);
- ``kinds``: 1 + the index of each object's kind in :class:`Kind`, 0 for an empty slot;
- ``attributes``: each object's numeric attributes in the order of
  :data:`ATTRIBUTE_UNITS` (length, width, height, rim, slope, area, mass, tip),
  0 where an object has none;
- ``colours``: the index of each object's colour in :data:`COLOURS`;
- ``down``: 1 for a tray that lies upside down.

Everything comes from the scene's spec and the primitive state, as the
robot's sensors give it; nothing here knows a problem.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium import spaces

from toolwise.core.errors import InputError
from toolwise.core.primitive import PrimitiveState
from toolwise.world.objects import ATTRIBUTE_UNITS, COLOURS, Kind
from toolwise.world.robot import LIFT_RANGE
from toolwise.world.scene import MAX_ARENA_M, SceneSpec

KINDS = tuple(Kind)
ATTRIBUTES = tuple(ATTRIBUTE_UNITS)
_COLOURS = tuple(COLOURS)
_F32 = np.float32
# The bounds of the spaces; a reading outside them (a body fallen off the
# floor) is clipped into them.
_POSE_LOW = np.array((-MAX_ARENA_M, -MAX_ARENA_M, -1.0, -np.pi), dtype=_F32)
_POSE_HIGH = np.array((MAX_ARENA_M, MAX_ARENA_M, 10.0, np.pi), dtype=_F32)
MAX_ATTRIBUTE = 2 * MAX_ARENA_M  # m, m2 or kg, whichever is largest
MAX_OPENING = 0.5  # m: wider than the fingers ever open


def observation_space(max_objects: int) -> spaces.Dict:
    """The Dict space of :func:`observe` for scenes of at most ``max_objects`` objects."""
    n = max_objects

    def box(low: Any, high: Any, rows: int = 0) -> spaces.Box:
        low, high = np.asarray(low, dtype=_F32), np.asarray(high, dtype=_F32)
        if rows:
            low, high = np.tile(low, (rows, 1)), np.tile(high, (rows, 1))
        return spaces.Box(low, high, dtype=_F32)

    return spaces.Dict(
        {
            "robot": box(_POSE_LOW[[0, 1, 3]], _POSE_HIGH[[0, 1, 3]]),
            "gripper": box((0.0, 0.0), (LIFT_RANGE[1], MAX_OPENING)),
            "closed": spaces.Discrete(2),
            "held": spaces.Discrete(n + 1),
            "poses": box(_POSE_LOW, _POSE_HIGH, n),
            "kinds": spaces.MultiDiscrete([len(KINDS) + 1] * n),
            "attributes": box([0.0] * len(ATTRIBUTES), [MAX_ATTRIBUTE] * len(ATTRIBUTES), n),
            "colours": spaces.MultiDiscrete([len(_COLOURS)] * n),
            "down": spaces.MultiBinary(n),
        }
    )


def check_fits(scene: SceneSpec, max_objects: int) -> None:
    """Refuse a scene with more objects than the environment has slots for."""
    if len(scene.objects) > max_objects:
        raise InputError(
            f"scene {scene.name!r} has {len(scene.objects)} objects, more than the "
            f"environment's {max_objects} slots (make it with max_objects={len(scene.objects)})"
        )


def observe(scene: SceneSpec, state: PrimitiveState, space: spaces.Dict) -> dict[str, Any]:
    """Encode ``state`` of ``scene`` as a point of ``space``, an :func:`observation_space`."""
    n = int(space["held"].n) - 1  # type: ignore[attr-defined]
    robot = state.body(scene.robot.name)
    poses = np.zeros((n, 4), dtype=_F32)
    kinds = np.zeros(n, dtype=np.int64)
    attributes = np.zeros((n, len(ATTRIBUTES)), dtype=_F32)
    colours = np.zeros(n, dtype=np.int64)
    down = np.zeros(n, dtype=np.int8)
    held = 0
    for slot, obj in enumerate(scene.objects):
        body = state.body(obj.name)
        poses[slot] = (body.x, body.y, body.z, body.yaw)
        kinds[slot] = KINDS.index(obj.kind) + 1
        values = obj.attributes()
        attributes[slot] = [values.get(a, 0.0) for a in ATTRIBUTES]
        colours[slot] = _COLOURS.index(obj.colour) if obj.colour in _COLOURS else 0
        down[slot] = int(obj.upside_down)
        if state.gripper.held == obj.name:
            held = slot + 1
    gripper = state.gripper

    def clipped(key: str, values: Any) -> np.ndarray:
        box = space[key]
        assert isinstance(box, spaces.Box)
        return np.clip(np.asarray(values, dtype=_F32), box.low, box.high)

    return {
        "robot": clipped("robot", (robot.x, robot.y, robot.yaw)),
        "gripper": clipped("gripper", (gripper.lift, gripper.opening)),
        "closed": int(gripper.closed),
        "held": held,
        "poses": clipped("poses", poses),
        "kinds": kinds,
        "attributes": clipped("attributes", attributes),
        "colours": colours,
        "down": down,
    }
