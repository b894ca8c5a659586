"""The robot's 2-D model of the world for motion planning.

Turns a scene and an observed primitive state into a
:class:`~toolwise.motion.geometry.Workspace`: every solid part of every
object, at its observed pose, is an oriented rectangle. Objects the robot is
about to grasp or is holding are left out, and so are parts too high to hit.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

from toolwise.core.primitive import PrimitiveState
from toolwise.motion.geometry import ROBOT_FOOTPRINT, Footprint, Rect, Workspace
from toolwise.perception.predicates import PREDICATES, View
from toolwise.world.objects import Kind
from toolwise.world.robot import GRIPPER_X, footprint_half
from toolwise.world.scene import SceneSpec

CLEAR_HEIGHT = 0.3  # m; parts wholly above this do not block the robot
MARGIN = 0.1  # m kept clear of the arena's edge


def workspace(
    scene: SceneSpec,
    state: PrimitiveState,
    ignore: Iterable[str] = (),
    footprint: Footprint = ROBOT_FOOTPRINT,
    below: float = CLEAR_HEIGHT,
    above: float = 0.0,
    over_flat: bool = True,
) -> Workspace:
    """Return the obstacles of ``scene`` as observed in ``state``, minus ``ignore``.

    Parts wholly above ``below`` (m) are left out: what passes under them
    (a tool held low, under a tube's roof) is not blocked by them. So are
    parts wholly below ``above``: a tool carried high passes over them.
    A tray with no rim is a plate the robot drives over, unless ``over_flat``
    is False (dragging a loaded tray, it would stick on the plate).
    """
    skip = set(ignore)
    if state.gripper.held is not None:
        skip.add(state.gripper.held)
        skip |= carried(scene, state, state.gripper.held)
    rects = []
    for obj in scene.objects:
        if obj.name in skip or (over_flat and obj.kind is Kind.TRAY and obj.rim == 0):
            continue
        body = state.body(obj.name)
        c, s = math.cos(body.yaw), math.sin(body.yaw)
        for i, part in enumerate(obj.parts()):
            if body.z + part.z - part.half[2] > below:
                continue
            if above > 0.0 and body.z + part.z + part.half[2] < above:
                continue
            rects.append(
                Rect(
                    f"{obj.name}#{i}",
                    body.x + c * part.x - s * part.y,
                    body.y + s * part.x + c * part.y,
                    body.yaw,
                    part.half[0],
                    part.half[1],
                )
            )
    watcher = scene.watch.name if scene.watch is not None else None
    if watcher is not None and watcher in state.names():
        # A parked robot (the learner watching a demonstration) is in the way too.
        body = state.body(watcher)
        cx, half_l, half_w = footprint_half()
        c, s = math.cos(body.yaw), math.sin(body.yaw)
        rects.append(Rect(watcher, body.x + c * cx, body.y + s * cx, body.yaw, half_l, half_w))
    a = scene.arena - MARGIN
    return Workspace(rects, (-a, a, -a, a), footprint)


def carried(scene: SceneSpec, state: PrimitiveState, holder: str) -> set[str]:
    """Return the objects ``on`` ``holder`` (the loads on a held tray): they move with it."""
    view = View(scene, state)
    on = PREDICATES["on"]
    return {
        obj.name
        for obj in scene.objects
        if obj.movable and obj.name != holder and on.holds(view, obj.name, holder)
    }


def holding_footprint(scene: SceneSpec, state: PrimitiveState, plate: bool = False) -> Footprint:
    """Return the robot's footprint with whatever it holds, held straight ahead:
    as a row of discs along it, or with ``plate`` as its whole rectangle (a tray)."""
    held = state.gripper.held
    if held is None:
        return ROBOT_FOOTPRINT
    spec = scene.object(held)
    robot, obj = state.body(scene.robot.name), state.body(held)
    reach = math.hypot(obj.x - robot.x, obj.y - robot.y) + spec.length / 2
    start = max(GRIPPER_X, reach - spec.length)
    if plate:
        return ROBOT_FOOTPRINT.with_plate(spec.length, spec.width, start)
    footprint = ROBOT_FOOTPRINT.with_tool(spec.length, spec.width, start)
    # A part that stands out beside the tool (a hook's tip) is covered across it,
    # from the handle outward.
    for part in spec.parts()[1:]:
        if abs(part.y) - part.half[1] >= spec.width / 2 - 1e-9:
            x, out = start + spec.length / 2 + part.x, math.copysign(part.half[1], part.y)
            footprint = footprint.with_bar((x, part.y - out), (x, part.y + out), 2 * part.half[0])
    return footprint
