"""The tray rival: a robot that already knows how to use a tray.

It is the only code that knows the trick, which is its role: it picks an
upright tray with a rim, big enough for the five loads, puts each load on
it, takes the tray by its handle, drags it with its load through the doorway
in one trip, and leaves it in the other room. Nothing on the learning path
imports this module (``tests/test_architecture.py`` checks it).
"""

from __future__ import annotations

import math

from toolwise.core.errors import PlanningFailure, PlanningTimeout
from toolwise.executor.behaviours import (
    STICK_END_X,
    Context,
    Outcome,
    pickup,
)
from toolwise.executor.drive import averaged, back_up, behind, pose_of, steer_to
from toolwise.executor.handles import drive_straight_in, grip_handle
from toolwise.executor.worldmodel import holding_footprint, workspace
from toolwise.motion.escape import uniform_sampler
from toolwise.motion.primitives import Displacement, Pose, compose
from toolwise.motion.rrt import PoseGoal, RRTConfig, plan_rrt
from toolwise.world.objects import TRAY_HANDLE, Kind, ObjectSpec
from toolwise.world.scene import SceneSpec

MIN_LENGTH = 0.4  # m: three loads side by side along it
MIN_WIDTH = 0.25  # m: a row of loads along each side
MIN_RIM = 0.01  # m: the loads stay on while it is dragged
HELD_X = 0.21  # m ahead of the robot's origin, a load's centre in the grip
SLOT_IN = 0.07  # m in from the tray's side, where a load is put down
DOOR_CLEAR = 0.9  # m from the wall, where the robot lines up with the doorway
DRAG_TRIES = 4


def suitable_tray(scene: SceneSpec) -> ObjectSpec | None:
    """Return the tray the rival would use: upright, rimmed, big enough; the biggest."""
    fits = [
        t
        for t in scene.of_kind(Kind.TRAY)
        if not t.upside_down
        and t.rim >= MIN_RIM
        and t.length >= MIN_LENGTH
        and t.width >= MIN_WIDTH
    ]
    return max(fits, key=lambda t: (t.length * t.width, t.name), default=None)


def demonstrate(ctx: Context) -> Outcome:
    """Load a tray with every box, take it to the other room, and leave it there."""
    tray = suitable_tray(ctx.scene)
    if tray is None:
        return Outcome(False, "no tray in this instance is upright, rimmed and big enough")
    loads = [o.name for o in ctx.scene.of_kind(Kind.BOX)]
    for load, slot in zip(loads, _slots(tray), strict=False):
        got = pickup(ctx, load)
        if not got.success:
            return Outcome(False, f"could not pick up {load}: {got.reason}")
        placed = place_on(ctx, load, tray, slot)
        if not placed.success:
            return placed
    return take_through(ctx, tray)


def _slots(tray: ObjectSpec) -> list[tuple[float, float, float]]:
    """Return (x, y, approach heading) of five load places, in the tray's frame.

    Three along the -y side and two along the +y side, each reached straight
    across the side, so the wheels stop short of the tray.
    """
    side = tray.width / 2 - SLOT_IN
    return [
        (-tray.length / 3, -side, math.pi / 2),
        (0.0, -side, math.pi / 2),
        (tray.length / 3, -side, math.pi / 2),
        (-tray.length / 4, side, -math.pi / 2),
        (tray.length / 4, side, -math.pi / 2),
    ]


def place_on(
    ctx: Context, load: str, tray: ObjectSpec, slot: tuple[float, float, float]
) -> Outcome:
    """Put the held ``load`` down on ``tray`` at ``slot``."""
    body = averaged(ctx.robot).body(tray.name)
    c, s = math.cos(body.yaw), math.sin(body.yaw)
    sx, sy = body.x + c * slot[0] - s * slot[1], body.y + s * slot[0] + c * slot[1]
    heading = body.yaw + slot[2]
    over = _back(sx, sy, heading, HELD_X)
    behind = _back(sx, sy, heading, HELD_X + 0.3)
    stuck = f"cannot reach over {tray.name} with {load}"
    there = drive_straight_in(ctx, behind, over, tray.name, stuck)
    if not there.success:
        return there
    ctx.robot.set_lift(tray.top + 0.005)
    ctx.robot.advance(0.6)
    ctx.robot.set_gripper(closed=False)
    ctx.robot.advance(0.5)
    back_up(ctx.robot, 0.3, name=ctx.scene.robot.name)
    return Outcome(True)


def take_through(ctx: Context, tray: ObjectSpec) -> Outcome:
    """Take ``tray`` by its handle, drag it through the doorway, and let go of it.

    The robot stops with the tray and its load in the other room while it
    is still in the doorway, lets go, and backs out.
    """
    gripped = grip_handle(ctx, tray.name)
    if not gripped.success:
        return gripped
    door = _doorway(ctx.scene)
    front = tray.length + TRAY_HANDLE[0] + STICK_END_X
    start = (door[0] - front - DOOR_CLEAR * 0.5, door[1], 0.0)
    dragged = _drag_to(ctx, start)
    if not dragged.success:
        return Outcome(False, f"cannot bring {tray.name} to the doorway: {dragged.reason}")
    # Dragging its load, the robot turns sluggishly: near enough is enough here.
    steer_to(ctx.robot, start, tolerance_m=0.04, tolerance_rad=0.05, timeout_s=20.0)
    x, y, th = pose_of(averaged(ctx.robot), ctx.scene.robot.name)
    if abs(y - door[1]) > 0.15 or abs(th) > 0.2:
        return Outcome(False, "cannot line up with the doorway")
    # Far enough that the whole tray is through; the robot's origin stays short of the wall.
    through = (door[0] - 0.1, door[1], 0.0)
    steer_to(ctx.robot, through, tolerance_m=0.02, tolerance_rad=0.1, timeout_s=30.0)
    ctx.robot.set_gripper(closed=False)
    ctx.robot.advance(0.5)
    back_up(ctx.robot, 0.4, name=ctx.scene.robot.name)
    return Outcome(True)


def _drag_to(ctx: Context, target: Pose) -> Outcome:
    """Drag the held tray to ``target``'s position along an RRT path, by feedback.

    The path is planned with the tray in the footprint; it is followed pose
    by pose with the feedback controller, not primitive by primitive:
    dragging a load, the robot strays too far from the primitives' model.
    """
    for _ in range(DRAG_TRIES):
        state = averaged(ctx.robot)
        pose = pose_of(state, ctx.scene.robot.name)
        if math.dist(pose[:2], target[:2]) < 0.15:
            return Outcome(True)
        space = workspace(ctx.scene, state, footprint=holding_footprint(ctx.scene, state))
        try:
            plan = plan_rrt(
                pose,
                PoseGoal(target[0], target[1], None, 0.15),
                ctx.primitives,
                space.valid,
                uniform_sampler(space.bounds),
                ctx.rng,
                RRTConfig(),
            )
        except (PlanningFailure, PlanningTimeout) as exc:
            return Outcome(False, f"no path there: {exc}")
        for waypoint in plan.poses[1:]:
            here = pose_of(averaged(ctx.robot), ctx.scene.robot.name)
            back = behind(here, waypoint, margin=0.02)
            steer_to(
                ctx.robot,
                waypoint,
                tolerance_m=0.05,
                tolerance_rad=math.pi,
                timeout_s=8.0,
                reverse=back,
            )
    return Outcome(False, f"still short of it after {DRAG_TRIES} paths")


def _doorway(scene: SceneSpec) -> tuple[float, float]:
    wall = scene.of_kind(Kind.WALL)[0]
    c, s = math.cos(wall.yaw), math.sin(wall.yaw)
    return (wall.x + c * wall.door_offset, wall.y + s * wall.door_offset)


def _back(x: float, y: float, heading: float, distance: float) -> Pose:
    return compose((x, y, heading), Displacement(-distance, 0.0, 0.0))
