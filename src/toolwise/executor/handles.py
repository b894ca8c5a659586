"""Taking a tray by its handle: an a-priori skill, as picking up is.

The robot comes straight at the handle along the tray's axis, from far
enough back to line up, and closes the gripper on it. The tray then lies
straight ahead of the robot, and moves with it: what the robot does with it
then is for whoever asked (the tray rival drags it through a doorway; the
learner finds out for itself what dragging it does).

Coming straight at a pose from a line-up pose behind it
(:func:`drive_straight_in`) is how the tray rival puts loads down on a tray
too.
"""

from __future__ import annotations

import math

from toolwise.executor.behaviours import STICK_END_X, Context, Outcome, goto
from toolwise.executor.drive import averaged, back_up, steer_to
from toolwise.motion.primitives import Displacement, Pose, compose
from toolwise.motion.rrt import PoseGoal
from toolwise.world.objects import TRAY_HANDLE

LINE_UP_M = 0.3  # m back from the grip pose, where the robot lines up with the handle
TRIES = 3


def grip_handle(ctx: Context, tray: str, tries: int = TRIES) -> Outcome:
    """Take ``tray`` by its handle, trying again (backed off) up to ``tries`` times."""
    ctx.robot.set_lift(0.0)
    gripped = Outcome(False, "not tried")
    for _ in range(tries):
        gripped = _grip_once(ctx, tray)
        if gripped.success or "cannot get" in gripped.reason:
            return gripped
        ctx.robot.set_gripper(closed=False)
        back_up(ctx.robot, LINE_UP_M, name=ctx.scene.robot.name)
    return gripped


def handle_grip_pose(ctx: Context, tray: str) -> Pose:
    """Where the robot stands, facing the tray, with the handle's end in its grip."""
    body = averaged(ctx.robot).body(tray)
    end = ctx.scene.object(tray).length / 2 + TRAY_HANDLE[0]
    tip = (body.x + end * math.cos(body.yaw), body.y + end * math.sin(body.yaw))
    facing = body.yaw + math.pi
    grip = compose((tip[0], tip[1], facing), Displacement(-STICK_END_X, 0.0, 0.0))
    return (grip[0], grip[1], facing)


def drive_straight_in(ctx: Context, behind: Pose, target: Pose, where: str, stuck: str) -> Outcome:
    """Get to ``behind`` (straight behind ``target``), line up there, and drive
    straight in to ``target``.

    It fails with ``"cannot get to {where}: ..."`` when there is no way to the
    line-up pose, and with ``stuck`` when the last straight stretch falls short.
    """
    moved = goto(ctx, PoseGoal(behind[0], behind[1], None, ctx.config.goal_tolerance_m))
    if not moved.success:
        return Outcome(False, f"cannot get to {where}: {moved.reason}")
    steer_to(ctx.robot, behind, tolerance_m=0.015, tolerance_rad=0.03, timeout_s=8.0)
    if not steer_to(ctx.robot, target, tolerance_m=0.01, tolerance_rad=0.03, timeout_s=8.0)[0]:
        return Outcome(False, stuck)
    return Outcome(True)


def _grip_once(ctx: Context, tray: str) -> Outcome:
    grip = handle_grip_pose(ctx, tray)
    behind = compose(grip, Displacement(-LINE_UP_M, 0.0, 0.0))
    there = drive_straight_in(
        ctx, behind, grip, f"{tray}'s handle", f"cannot line up with {tray}'s handle"
    )
    if not there.success:
        return there
    ctx.robot.set_gripper(closed=True)
    ctx.robot.advance(0.5)
    if ctx.robot.observe().gripper.held != tray:
        return Outcome(False, f"the grip on {tray}'s handle did not hold")
    return Outcome(True)
