"""Putting a held object down on another (a load on a tray): an a-priori skill.

The robot comes in across one of the surface's long sides, straight, with
the held object over a free place on it, lowers the lift until the object
is just above the surface's highest point (its rim), lets go and backs
away. It succeeds when the object is then perceived on the surface
(``on(obj,surface)``).

The free places are laid out in two rows along the surface's long axis, one
near each long side (one row down the middle when the surface is too narrow
for two). Along a row they are spaced so that the open fingers, either side
of the object let go, clear the next object: a body limit, so a short tray
takes fewer loads than its area would suggest. A place is free when
nothing already on the surface lies within that spacing of it. The places
are tried nearest first, by where the robot would line up for them, and the
next is tried when the robot cannot get to one.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from toolwise.core.primitive import PrimitiveState
from toolwise.executor.behaviours import Context, Outcome
from toolwise.executor.drive import averaged, back_up, pose_of
from toolwise.executor.handles import drive_straight_in
from toolwise.executor.worldmodel import carried
from toolwise.motion.primitives import Displacement, Pose, compose, relative
from toolwise.perception.predicates import PREDICATES, View
from toolwise.world.objects import ObjectSpec
from toolwise.world.robot import FINGER_HALF_THICKNESS, FINGER_Y

GAP_M = 0.015  # m kept between objects put down side by side, and from the edge
LINE_UP_M = 0.3  # m back from the put-down pose, where the robot lines up
ABOVE_M = 0.005  # m above the surface's top (its rim) the object is let go
TRIES = 4  # goes at a place before giving up
# The object may land this far off its place: rows keep that far from the rim,
# and along a row the next place is still free when one lands that far off.
OFF_PLACE_M = 0.025  # m


def put_on(ctx: Context, obj: str, surface: str) -> Outcome:
    """The ``put_on(Obj,Tray)`` action: put the held ``obj`` down on ``surface``.

    Coming in, the robot may nudge the surface: it looks again once there,
    and if the object is no longer over its place it backs off and goes
    again, to the places as they now lie.
    """
    state = averaged(ctx.robot)
    if state.gripper.held != obj:
        return Outcome(False, f"not holding {obj}")
    name = ctx.scene.robot.name
    held = relative(pose_of(state, name), pose_of(state, obj))  # where it sits in the grip
    unreachable: list[Pose] = []
    there = Outcome(False, f"no free place on {surface} for {obj}")
    for _ in range(TRIES):
        start = averaged(ctx.robot)
        robot = pose_of(start, name)
        places = [
            p
            for p in free_places(ctx, obj, surface)
            if all(math.dist(p[:2], u[:2]) > OFF_PLACE_M for u in unreachable)
        ]
        if not places:
            break
        place = min(places, key=lambda p: math.dist(_line_up(p, held)[0][:2], robot[:2]))
        behind, over = _line_up(place, held)
        stuck = f"cannot reach over {surface} with {obj}"
        there = drive_straight_in(ctx, behind, over, surface, stuck)
        if not there.success:
            if "cannot get to" in there.reason:
                unreachable.append(place)
            else:  # it got there and fell short: back off first
                back_up(ctx.robot, LINE_UP_M, name=name)
            continue
        if _off_place(ctx, obj, surface, place, start):
            there = Outcome(False, f"{surface} moved as the robot came in with {obj}")
            back_up(ctx.robot, LINE_UP_M, name=name)
            continue
        break
    if not there.success:
        return there
    spec = ctx.scene.object(surface)
    ctx.robot.set_lift(spec.top + ABOVE_M)  # clear of the rim: it drops the last few cm
    ctx.robot.advance(0.6)
    ctx.robot.set_gripper(closed=False)
    ctx.robot.advance(0.5)
    back_up(ctx.robot, LINE_UP_M, name=name)
    if not PREDICATES["on"].holds(View(ctx.scene, averaged(ctx.robot)), obj, surface):
        return Outcome(False, f"{obj} did not come to rest on {surface}")
    return Outcome(True)


def _line_up(place: Pose, held: Displacement) -> tuple[Pose, Pose]:
    """The line-up pose and the pose that holds the object over ``place``."""
    over = compose(place, Displacement(-held.dx, -held.dy, 0.0))
    return compose(over, Displacement(-LINE_UP_M, 0.0, 0.0)), over


def _off_place(ctx: Context, obj: str, surface: str, place: Pose, before: PrimitiveState) -> bool:
    """Whether the surface has moved so far since ``before`` that ``obj`` is off its place."""
    now = averaged(ctx.robot)
    planned = relative(pose_of(before, surface), place)
    moved = compose(pose_of(now, surface), planned)
    return math.dist(moved[:2], pose_of(now, obj)[:2]) > OFF_PLACE_M


def free_places(ctx: Context, obj: str, surface: str) -> list[Pose]:
    """Free places on ``surface`` for the held ``obj``: (x, y) of its centre, and the
    heading the robot comes in at, across the nearer long side."""
    state = averaged(ctx.robot)
    size = _size(ctx.scene.object(obj))
    frame = pose_of(state, surface)
    there = [
        (relative(frame, pose_of(state, o)), _size(ctx.scene.object(o)))
        for o in sorted(carried(ctx.scene, state, surface))
    ]
    taken = [(at.dx, at.dy, other) for at, other in there]
    return [
        compose(frame, Displacement(x, y, heading))
        for x, y, heading in free_layout(ctx.scene.object(surface), size, taken)
    ]


def free_layout(
    spec: ObjectSpec, size: float, taken: Sequence[tuple[float, float, float]]
) -> list[tuple[float, float, float]]:
    """The places of :func:`layout` for an object of ``size`` that are clear of the
    objects already on ``spec`` (``taken``: x, y and size of each, in its frame)."""
    reach = _reach(size)
    return [
        (x, y, heading)
        for x, y, heading in layout(spec, size)
        if all(
            abs(tx - x) >= reach + other / 2 + GAP_M
            or abs(ty - y) >= (size + other) / 2 + GAP_M / 2
            for tx, ty, other in taken
        )
    ]


def layout(spec: ObjectSpec, size: float) -> list[tuple[float, float, float]]:
    """Every place on an empty ``spec`` for objects of ``size`` (their largest side):
    (x, y) in its frame, and the heading the robot comes in at."""
    inner_l, inner_w = spec.inside
    step = _reach(size) + size / 2 + GAP_M + OFF_PLACE_M
    # Rows keep as far from the rim as an object may land off its place.
    across = inner_w / 2 - OFF_PLACE_M - size / 2
    rows = [(-across, math.pi / 2), (across, -math.pi / 2)] if across >= size / 2 + GAP_M else []
    if not rows and inner_w >= size + 2 * OFF_PLACE_M:
        rows = [(0.0, math.pi / 2), (0.0, -math.pi / 2)]
    n = max(int((inner_l - 2 * GAP_M - size) // step) + 1, 0) if inner_l >= size else 0
    return [(x, y, h) for y, h in rows for x in ((k - (n - 1) / 2) * step for k in range(n))]


def _reach(size: float) -> float:
    """How far either side of an object let go the open fingers reach, along the row."""
    return max(size / 2, FINGER_Y + FINGER_HALF_THICKNESS)


def _size(spec: ObjectSpec) -> float:
    return max(spec.length, spec.width)
