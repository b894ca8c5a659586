"""The ramp rival: a robot that already knows how to use a ramp.

It is the only code that knows the trick, which is its role: it picks a ramp
wide enough for the robot, gentle enough to climb and at least as high as
the platform, pushes it by the lugs at its toe until its tall end stands against the
platform, backs off, raises its lift, drives up, and picks up the reward.
Nothing on the learning path imports this module (``tests/test_architecture.py``
checks it).
"""

from __future__ import annotations

import math

from toolwise.core.primitive import BodyState, PrimitiveState
from toolwise.executor.behaviours import Context, Outcome, goto, pickup
from toolwise.executor.drive import averaged, back_up, pose_of, steer_to
from toolwise.motion.primitives import Displacement, Pose, compose, wrap
from toolwise.motion.rrt import PoseGoal
from toolwise.perception.geometry import polygon_distance, rectangle
from toolwise.perception.predicates import PREDICATES, View
from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.robot import FINGER_REACH, GRIPPER_X
from toolwise.world.scene import SceneSpec

MIN_WIDTH = 0.38  # m: both wheels must stay on the ramp
MAX_SLOPE = math.radians(26.0)  # the steepest the robot climbs (world/robot.py)
MAX_STEP = 0.02  # m the ramp may stand lower than the platform
MAX_DROP = 0.1  # m the ramp may stand higher than the platform
FRONT = GRIPPER_X + FINGER_REACH  # m ahead of the robot's origin: the finger tips
PUSH_SPEED = 0.12  # m/s
MAX_PUSH_TURN = 0.15  # rad/s: turning harder while pushing, the ramp slips off
CLIMB_SPEED = 0.25  # m/s
CLIMB_LIFT = 0.2  # m: the fingers clear the slope
ONTO_PLATFORM = 0.45  # m past the ramp's tall end, where the climb ends


def suitable_ramp(scene: SceneSpec, platform: ObjectSpec) -> ObjectSpec | None:
    """Return the ramp the rival would use: one it can climb and push straight to the platform.

    Of those, the one with the shortest push.
    """
    fits = [
        r
        for r in scene.of_kind(Kind.RAMP)
        if r.width >= MIN_WIDTH
        and r.slope <= MAX_SLOPE
        and platform.height - MAX_STEP <= r.height <= platform.height + MAX_DROP
        and clear_push(scene, r, platform) is not None
    ]
    return min(fits, key=lambda r: (clear_push(scene, r, platform) or 0.0, r.name), default=None)


def clear_push(scene: SceneSpec, ramp: ObjectSpec, platform: ObjectSpec) -> float | None:
    """Return how far ``ramp`` travels pushed straight into ``platform``, or None.

    None when the straight line misses the platform's face, or sweeps the ramp
    (with the robot behind it) through another object.
    """
    c, s = math.cos(ramp.yaw), math.sin(ramp.yaw)
    face_x = platform.x - platform.length / 2
    distance = (face_x - ramp.x) / c - ramp.length / 2
    hit_y = ramp.y + s * (distance + ramp.length / 2)
    if abs(hit_y - platform.y) > platform.width / 2 - ramp.width / 2 - 0.1:
        return None
    half_l = ramp.length / 2 + FRONT / 2 + 0.2  # the robot pushes from behind
    others = [o for o in scene.objects if o.name not in (ramp.name, platform.name)]
    steps = max(2, int(distance / 0.1))
    for k in range(steps + 1):
        d = distance * k / steps - FRONT / 2 - 0.2
        box = rectangle(ramp.x + d * c, ramp.y + d * s, ramp.yaw, half_l, ramp.width / 2)
        for other in others:
            footprint = rectangle(other.x, other.y, other.yaw, other.length / 2, other.width / 2)
            if polygon_distance(box, footprint) < 0.05:
                return None
    return distance


def demonstrate(ctx: Context) -> Outcome:
    """Push a ramp against the platform, drive up it, and pick up the reward."""
    platform = ctx.scene.of_kind(Kind.PLATFORM)[0]
    ramp = suitable_ramp(ctx.scene, platform)
    if ramp is None:
        return Outcome(False, "no ramp in this instance is wide, gentle and high enough")
    pushed = push_against(ctx, ramp, platform)
    if not pushed.success:
        return pushed
    climbed = climb(ctx, ramp, platform)
    if not climbed.success:
        return climbed
    return pickup(ctx, "reward", platform.name)


def push_against(ctx: Context, ramp: ObjectSpec, platform: ObjectSpec, tries: int = 3) -> Outcome:
    """Push ``ramp`` by its toe until its tall end stands against ``platform``."""
    for _ in range(tries):
        contact = _contact_pose(averaged(ctx.robot).body(ramp.name), ramp)
        behind = _along(contact, -0.3)
        moved = goto(ctx, PoseGoal(behind[0], behind[1], None, ctx.config.goal_tolerance_m))
        if not moved.success:
            return Outcome(False, f"cannot get behind {ramp.name}: {moved.reason}")
        steer_to(ctx.robot, behind, tolerance_m=0.015, tolerance_rad=0.03, timeout_s=8.0)
        if not steer_to(ctx.robot, _along(contact, -0.02), tolerance_rad=0.03, timeout_s=6.0)[0]:
            continue
        ctx.robot.set_lift(0.0)
        ctx.robot.advance(0.3)
        if _push(ctx, ramp, platform):
            return Outcome(True)
        back_up(ctx.robot, 0.3, name=ctx.scene.robot.name)
    return Outcome(False, f"could not push {ramp.name} against {platform.name}")


def climb(ctx: Context, ramp: ObjectSpec, platform: ObjectSpec) -> Outcome:
    """Back off the toe, raise the lift, and drive up the ramp's axis onto the platform."""
    back_up(ctx.robot, 0.35, name=ctx.scene.robot.name)
    ctx.robot.set_lift(CLIMB_LIFT)
    ctx.robot.advance(1.0)
    body = averaged(ctx.robot).body(ramp.name)
    start = _along(_contact_pose(body, ramp), -0.1)
    if not steer_to(ctx.robot, start, tolerance_m=0.02, tolerance_rad=0.03, timeout_s=8.0)[0]:
        return Outcome(False, f"cannot line up with {ramp.name}")
    end = ramp.length + FRONT + 0.1 + ONTO_PLATFORM
    _follow(ctx, start, end, CLIMB_SPEED, timeout_s=end / CLIMB_SPEED + 6.0)
    if not _holds(ctx, averaged(ctx.robot), "on", ctx.scene.robot.name, platform.name):
        return Outcome(False, f"the robot did not get onto {platform.name} up {ramp.name}")
    ctx.robot.set_lift(0.0)
    ctx.robot.advance(0.5)
    return Outcome(True)


def _contact_pose(body: BodyState, ramp: ObjectSpec) -> Pose:
    """Return the robot pose with its finger tips at the ramp's toe, pushing along it."""
    c, s = math.cos(body.yaw), math.sin(body.yaw)
    back = ramp.length / 2 + FRONT
    return (body.x - back * c, body.y - back * s, body.yaw)


def _along(pose: Pose, distance: float) -> Pose:
    return compose(pose, Displacement(distance, 0.0, 0.0))


def _push(ctx: Context, ramp: ObjectSpec, platform: ObjectSpec, timeout_s: float = 60.0) -> bool:
    """Push straight along the ramp's axis until it meets the platform and stops.

    Return whether the ramp ends up against the platform; give up when the
    ramp slips sideways off the fingers or turns away from them.
    """
    dt, waited, still = 0.05, 0.0, 0.0
    last = pose_of(averaged(ctx.robot), ctx.scene.robot.name)
    heading = last[2]
    while waited < timeout_s:
        state = averaged(ctx.robot)
        robot = pose_of(state, ctx.scene.robot.name)
        if not _in_contact(robot, state.body(ramp.name), ramp):
            break
        omega = max(-MAX_PUSH_TURN, min(MAX_PUSH_TURN, 2.0 * wrap(heading - robot[2])))
        ctx.robot.drive(PUSH_SPEED, omega)
        ctx.robot.advance(dt)
        waited += dt
        still = still + dt if math.dist(robot[:2], last[:2]) < 0.002 else 0.0
        last = robot
        if still > 1.0:  # pressed against something that does not give
            break
    ctx.robot.drive(0.0, 0.0)
    ctx.robot.advance(0.3)
    return _holds(ctx, averaged(ctx.robot), "against", ramp.name, platform.name)


def _in_contact(robot: Pose, body: BodyState, ramp: ObjectSpec) -> bool:
    c, s = math.cos(robot[2]), math.sin(robot[2])
    dx, dy = body.x - robot[0], body.y - robot[1]
    lateral = -s * dx + c * dy
    return abs(lateral) < ramp.width / 2 - 0.05 and abs(wrap(body.yaw - robot[2])) < 0.35


def _holds(ctx: Context, state: PrimitiveState, predicate: str, *args: str) -> bool:
    """Whether an abstract predicate holds in ``state``, as the learner would see it."""
    return PREDICATES[predicate].holds(View(ctx.scene, state), *args)


def _follow(ctx: Context, start: Pose, distance: float, speed: float, timeout_s: float) -> None:
    """Drive along the line through ``start`` for ``distance``, holding the line."""
    c, s = math.cos(start[2]), math.sin(start[2])
    dt, waited = 0.05, 0.0
    while waited < timeout_s:
        x, y, th = pose_of(averaged(ctx.robot), ctx.scene.robot.name)
        if (x - start[0]) * c + (y - start[1]) * s >= distance:
            break
        lateral = -(x - start[0]) * s + (y - start[1]) * c
        omega = -3.0 * lateral - 2.0 * wrap(th - start[2])
        ctx.robot.drive(speed, max(-0.5, min(0.5, omega)))
        ctx.robot.advance(dt)
        waited += dt
    ctx.robot.drive(0.0, 0.0)
    ctx.robot.advance(0.3)
