"""The tray rival: a robot that already knows how to use a tray.

It is the only code that knows the trick, which is its role: it picks an
upright tray with a rim, big enough for the five loads, puts each load on
it (with the robot's own ``put_on``), takes the tray by its handle, drags
it with its load through the doorway in one trip, and leaves it in the
other room. Nothing on the learning path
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
from toolwise.executor.drive import (
    averaged,
    back_up,
    behind,
    drive_in,
    pose_of,
    run_primitive,
    steer_to,
)
from toolwise.executor.handles import grip_handle
from toolwise.executor.placing import put_on
from toolwise.executor.worldmodel import holding_footprint, workspace
from toolwise.motion.escape import escape_route, uniform_sampler
from toolwise.motion.primitives import Pose
from toolwise.motion.rrt import PoseGoal, RRTConfig, plan_rrt
from toolwise.world.objects import TRAY_HANDLE, Kind, ObjectSpec
from toolwise.world.scene import SceneSpec

MIN_LENGTH = 0.45  # m: three loads side by side along it, with room for the fingers
MIN_WIDTH = 0.25  # m: a row of loads along each side
MIN_RIM = 0.01  # m: the loads stay on while it is dragged
DOOR_CLEAR = 0.45  # m from the wall to the tray's front, where the robot lines up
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
    for load in [o.name for o in ctx.scene.of_kind(Kind.BOX)]:
        got = pickup(ctx, load)
        if not got.success:
            return Outcome(False, f"could not pick up {load}: {got.reason}")
        placed = put_on(ctx, load, tray.name)
        if not placed.success:
            return placed
    return take_through(ctx, tray)


def take_through(ctx: Context, tray: ObjectSpec) -> Outcome:
    """Take ``tray`` by its handle, push it through the doorway, and let go of it.

    The robot brings the tray, ahead of it, to a line-up point well back
    from the doorway, follows the line through the doorway's middle until
    the tray and its load are in the other room while it is still in the
    doorway, lets go, and backs out.
    """
    gripped = grip_handle(ctx, tray.name)
    if not gripped.success:
        return gripped
    door = _doorway(ctx.scene)
    front = tray.length + TRAY_HANDLE[0] + STICK_END_X
    start = (door[0] - front - DOOR_CLEAR, door[1], 0.0)
    dragged = _drag_to(ctx, start)
    if not dragged.success:
        return Outcome(False, f"cannot bring {tray.name} to the doorway: {dragged.reason}")
    # Far enough that the whole tray is through; the robot's origin stays short of the wall.
    through = (door[0] - 0.1, door[1], 0.0)
    drive_in(ctx.robot, through, tolerance_m=0.03, tolerance_rad=0.15, timeout_s=40.0)
    x, _, _ = pose_of(averaged(ctx.robot), ctx.scene.robot.name)
    if x < through[0] - 0.1:
        return Outcome(False, f"cannot push {tray.name} through the doorway")
    ctx.robot.set_gripper(closed=False)
    ctx.robot.advance(0.5)
    back_up(ctx.robot, 0.4, name=ctx.scene.robot.name)
    return Outcome(True)


def _drag_to(ctx: Context, target: Pose) -> Outcome:
    """Drag the held tray to ``target``'s position along an RRT path, by feedback.

    The path is planned with the whole tray in the footprint; it is followed
    pose by pose with the feedback controller, not primitive by primitive:
    dragging a load, the robot strays too far from the primitives' model.
    Gripping, the tray may touch something: the robot first backs clear.
    """
    for _ in range(DRAG_TRIES):
        state = averaged(ctx.robot)
        pose = pose_of(state, ctx.scene.robot.name)
        if math.dist(pose[:2], target[:2]) < 0.15:
            return Outcome(True)
        footprint = holding_footprint(ctx.scene, state, plate=True)
        space = workspace(ctx.scene, state, footprint=footprint, over_flat=False)
        if not space.clearance_ok(*pose):
            way_out = escape_route(ctx.primitives, space, pose)
            if way_out is None:
                return Outcome(False, "it is stuck against something")
            for step in way_out:
                run_primitive(ctx.robot, step.primitive)
            continue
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
