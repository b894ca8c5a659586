"""Getting somewhere over a tool: the attempt of a behaviour whose effects are the robot's own.

When a novel behaviour's effects are about the robot itself (``on(robot,
platform1)``) and it got there over its tool, the robot tries it the one
way a body on wheels can: it lines up with the tool's long axis, on the side
away from the object the effects name, raises its lift so that the fingers
clear what it drives over, and drives straight along the axis across the
tool and past its far end. Whether the effects then hold is read from what
the robot perceives, as every attempt is judged; the learner does not know
why an attempt failed (a ramp too steep, too low, too narrow), only that it
did, and that is what its experiments label.

The skill knows no kind of object: the direction comes from the geometry of
the tool and of the effects' object, and success from the effects.
"""

from __future__ import annotations

import math
import time

from toolwise.core.logic import Const, Literal
from toolwise.executor.behaviours import Context, goto
from toolwise.executor.drive import averaged, back_up, pose_of, steer_to
from toolwise.manipulation.attempt import AttemptResult
from toolwise.manipulation.steering import tip_along
from toolwise.motion.primitives import Displacement, Pose, compose
from toolwise.motion.rrt import PoseGoal
from toolwise.motion.tools import ToolPrimitive
from toolwise.perception.abstract import abstract_state
from toolwise.world.robot import FINGER_REACH, GRIPPER_X

FRONT = GRIPPER_X + FINGER_REACH  # m ahead of the robot's origin: the finger tips
CROSS_LIFT = 0.2  # m: the lift raised, the fingers clear what the robot drives over
CROSS_SPEED = 0.25  # m/s: enough momentum to keep going over a crest
LINE_UP_M = 0.1  # m between the finger tips and the tool's near end when lined up
PAST_M = 0.55  # m the robot's origin goes past the tool's far end
STAND_BACK_M = 0.35  # m back from the line-up pose that goto aims for


def attempt_cross(
    ctx: Context, tool: str, target: str, effects: tuple[Literal, ...]
) -> AttemptResult[ToolPrimitive]:
    """Try to make ``effects`` (about the robot) true by driving over ``tool`` toward ``target``."""
    started = time.perf_counter()
    result: AttemptResult[ToolPrimitive] = AttemptResult(False, tool)
    name = ctx.scene.robot.name
    if ctx.robot.observe().gripper.held is not None:
        result.reason = "the robot must have its gripper free to drive over a tool"
        return result.timed(started)
    line, length = crossing_line(ctx, tool, target)
    start = compose(line, Displacement(-(length / 2 + FRONT + LINE_UP_M), 0.0, 0.0))
    ready = compose(start, Displacement(-STAND_BACK_M, 0.0, 0.0))
    back_up(ctx.robot, 0.3, name=name, tolerance_rad=0.3, timeout_s=6.0)
    moved = goto(ctx, PoseGoal(ready[0], ready[1], None, ctx.config.goal_tolerance_m))
    if not moved.success:
        result.reason = f"cannot get in line with {tool}: {moved.reason}"
        return result.timed(started)
    if not steer_to(ctx.robot, start, name=name, tolerance_m=0.02, timeout_s=10.0)[0]:
        result.reason = f"cannot line up with {tool}"
        return result.timed(started)
    result.used_tool = True
    ctx.robot.set_lift(CROSS_LIFT)
    ctx.robot.advance(1.0)
    distance = length + FRONT + LINE_UP_M + PAST_M
    tip_along(ctx.robot, lambda s: pose_of(s, name), start, distance, speed=CROSS_SPEED)
    ctx.robot.advance(0.5)
    result.success = holds(ctx, effects)
    ctx.robot.set_lift(0.0)
    ctx.robot.advance(0.5)
    if not result.success:
        result.reason = f"driving over {tool}, the robot did not get where " + ", ".join(
            str(e) for e in effects
        )
    return result.timed(started)


def crossing_line(ctx: Context, tool: str, target: str) -> tuple[Pose, float]:
    """The tool's centre and the heading along its long axis toward ``target``; its length.

    The long axis is the tool's length as the scene gives it; of its two
    directions, the one whose line passes nearer the target's centre.
    """
    state = averaged(ctx.robot)
    x, y, yaw = pose_of(state, tool)
    tx, ty, _ = pose_of(state, target)
    if (tx - x) * math.cos(yaw) + (ty - y) * math.sin(yaw) < 0:
        yaw += math.pi
    return (x, y, math.atan2(math.sin(yaw), math.cos(yaw))), ctx.scene.object(tool).length


def holds(ctx: Context, effects: tuple[Literal, ...]) -> bool:
    """Whether every literal holds in what the robot perceives now."""
    atoms = abstract_state(ctx.scene, averaged(ctx.robot), attributes=False).atoms
    for lit in effects:
        if any(not isinstance(a, Const) for a in lit.atom.args):
            return False
        if (lit.atom in atoms) != lit.positive:
            return False
    return True
