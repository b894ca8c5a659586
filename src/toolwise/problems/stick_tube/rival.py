"""The stick-and-tube rival: a robot that already knows how to use a stick.

It is the only code that knows the trick, which is its role: it picks a
stick longer than the tube and narrower than its opening, lines up with the
tube's axis, pushes the reward out of the far end, backs out, drops the stick,
and picks up the reward. Nothing on the learning path imports this module
(``tests/test_architecture.py`` checks it).
"""

from __future__ import annotations

import math
from dataclasses import replace

from toolwise.core.primitive import BodyState, PrimitiveState
from toolwise.executor.behaviours import Context, Outcome, drop, goto, pickup
from toolwise.executor.drive import averaged, behind, pose_of, steer_to
from toolwise.executor.worldmodel import holding_footprint, workspace
from toolwise.motion.primitives import Displacement, Pose, relative, wrap
from toolwise.motion.rrt import PoseGoal, RRTConfig
from toolwise.perception.geometry import to_local
from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.scene import SceneSpec

HELD_END_X = 0.19  # m ahead of the robot's origin where a held stick's end sits (see behaviours)
PUSH_LIFT = 0.01  # m: low enough that the held stick passes under the tube's roof
PUSH_SPEED = 0.12  # m/s
START_GAP = 0.12  # m between the stick's tip and the tube's mouth before the push
PALM_X = 0.17  # m, the palm's front: it must stay out of the tube
CLEAR_OF_END = 0.14  # m past the tube's end, so that the reward can be grasped
NOISE_MARGIN = 0.03  # m either side of that, against positioning noise


def suitable_stick(scene: SceneSpec, tube: ObjectSpec) -> ObjectSpec | None:
    """Return the stick the rival would use: long and narrow enough, the longest such."""
    fits = [
        s
        for s in scene.of_kind(Kind.STICK)
        if s.length > tube.length + 0.1 and s.width < tube.width - 0.02
    ]
    return max(fits, key=lambda s: (s.length, s.name), default=None)


def demonstrate(ctx: Context) -> Outcome:
    """Get the reward out of the tube with a stick, and pick it up."""
    tube = ctx.scene.of_kind(Kind.TUBE)[0]
    stick = suitable_stick(ctx.scene, tube)
    if stick is None:
        return Outcome(False, "no stick in this instance is long and narrow enough")
    got = pickup(ctx, stick.name)
    if not got.success:
        return Outcome(False, f"could not pick up {stick.name}: {got.reason}")
    pushed = push_out(ctx, stick, tube, "reward")
    if not pushed.success:
        return pushed
    ctx.robot.set_lift(0.0)
    dropped = drop(ctx, stick.name)
    if not dropped.success:
        return Outcome(False, f"could not drop {stick.name}: {dropped.reason}")
    return pickup(ctx, "reward")


def push_out(ctx: Context, stick: ObjectSpec, tube: ObjectSpec, obj: str) -> Outcome:
    """Push ``obj`` out of ``tube`` along its axis with the held ``stick``."""
    state = averaged(ctx.robot)
    robot = pose_of(state, ctx.scene.robot.name)
    tube_body = state.body(tube.name)
    held = relative(robot, pose_of(state, stick.name))
    # A stick has no front: its frame may point either way along it.
    if abs(held.dtheta) > math.pi / 2:
        held = Displacement(held.dx, held.dy, wrap(held.dtheta + math.pi))
    space = workspace(ctx.scene, state, footprint=holding_footprint(ctx.scene, state))
    ends = []
    for side in (-1.0, 1.0):
        start, heading, back = _push_start(tube, tube_body, stick, held, side)
        if space.clearance_ok(*start):
            ends.append((math.hypot(start[0] - robot[0], start[1] - robot[1]), side))
    if not ends:
        return Outcome(False, "neither end of the tube leaves room to line up the stick")
    start, heading, back = _push_start(tube, tube_body, stick, held, min(ends)[1])
    roomy = Context(
        ctx.robot,
        ctx.scene,
        ctx.primitives,
        ctx.rng,
        replace(ctx.config, rrt=RRTConfig()),
    )  # a long stick is unwieldy
    moved = goto(roomy, PoseGoal(start[0], start[1], start[2], 0.2, 0.6))
    if not moved.success:
        return Outcome(False, f"cannot reach the tube's mouth: {moved.reason}")
    lined_up = steer_to(ctx.robot, start, tolerance_m=0.01, tolerance_rad=0.02, timeout_s=10.0)[0]
    if not lined_up:
        # The path ended a little past the start, and turning round to face it swung
        # the long stick against the tube (seed 2 under 1 cm of noise): back onto it.
        here = pose_of(averaged(ctx.robot), ctx.scene.robot.name)
        lined_up = steer_to(
            ctx.robot,
            start,
            tolerance_m=0.01,
            tolerance_rad=0.02,
            timeout_s=10.0,
            reverse=behind(here, start),
        )[0]
    if not lined_up:
        return Outcome(False, "cannot line up with the tube")
    ctx.robot.set_lift(PUSH_LIFT)
    ctx.robot.advance(0.6)
    # Drive along the axis until the object is well out, or the palm (which
    # cannot enter) reaches the mouth: the robot's origin starts ``back`` from it.
    limit = back - PALM_X - 0.02
    travelled = _follow_line(ctx, start, limit, obj, tube, stick=stick, axis_heading=heading)
    _follow_line(ctx, start, 0.0, None, tube, reverse=True, from_distance=travelled)
    out = _outside(averaged(ctx.robot), obj, tube, CLEAR_OF_END - NOISE_MARGIN)
    return Outcome(out, "" if out else f"{obj} did not leave the tube: the stick is too short")


def _push_start(
    tube: ObjectSpec, body: BodyState, stick: ObjectSpec, held: Displacement, side: float
) -> tuple[Pose, float, float]:
    """Return the robot's pose before pushing in at one end, the push heading, and
    the distance from the robot's origin to the tube's mouth.

    It lines up the stick, not the robot: a grip is never quite centred or
    straight, so the robot is offset by where the stick sits in its gripper.
    """
    axis = (math.cos(body.yaw), math.sin(body.yaw))
    mouth = (body.x + side * axis[0] * tube.length / 2, body.y + side * axis[1] * tube.length / 2)
    heading = math.atan2(-side * axis[1], -side * axis[0])
    robot_heading = wrap(heading - held.dtheta)
    gap = START_GAP + stick.length / 2
    centre = (mouth[0] - gap * math.cos(heading), mouth[1] - gap * math.sin(heading))
    c, s = math.cos(robot_heading), math.sin(robot_heading)
    start: Pose = (
        centre[0] - (c * held.dx - s * held.dy),
        centre[1] - (s * held.dx + c * held.dy),
        robot_heading,
    )
    return start, heading, held.dx + gap


def _outside(
    state: PrimitiveState, obj: str, tube: ObjectSpec, clear: float = CLEAR_OF_END
) -> bool:
    body = state.body(obj)
    lx, ly = to_local(state.body(tube.name), body.x, body.y)
    return abs(lx) > tube.length / 2 + clear or abs(ly) > tube.width / 2 + 0.03


def _follow_line(
    ctx: Context,
    start: Pose,
    distance: float,
    obj: str | None,
    tube: ObjectSpec,
    reverse: bool = False,
    from_distance: float = 0.0,
    stick: ObjectSpec | None = None,
    axis_heading: float = 0.0,
    control_dt: float = 0.05,
    timeout_s: float = 30.0,
) -> float:
    """Drive along the line through ``start``; return how far along it the robot got.

    Pushing, the controller steers the held stick's tip onto the tube's axis
    (a small turn of the robot swings a long stick's tip a long way); backing
    out, it keeps the robot on its line.
    """
    c, s = math.cos(start[2]), math.sin(start[2])
    waited = 0.0
    along = from_distance
    while waited < timeout_s:
        state = averaged(ctx.robot)
        x, y, th = pose_of(state, ctx.scene.robot.name)
        along = (x - start[0]) * c + (y - start[1]) * s
        # Push on a little past the clearance that counts as out, so that a
        # noisy reading at the threshold does not stop the push short.
        pushed_out = obj and _outside(state, obj, tube, CLEAR_OF_END + NOISE_MARGIN)
        if not reverse and (along >= distance or pushed_out):
            break
        if reverse and along <= distance:
            break
        if not reverse and stick is not None:
            body = state.body(stick.name)
            tx = body.x + math.cos(body.yaw) * stick.length / 2
            ty = body.y + math.sin(body.yaw) * stick.length / 2
            centre = state.body(tube.name)
            ac, as_ = math.cos(axis_heading), math.sin(axis_heading)
            tip_off = -(tx - centre.x) * as_ + (ty - centre.y) * ac
            turn = wrap(body.yaw - axis_heading)
            if abs(turn) > math.pi / 2:  # the stick's frame points back along it
                turn = wrap(turn + math.pi)
                tx = body.x - math.cos(body.yaw) * stick.length / 2
                ty = body.y - math.sin(body.yaw) * stick.length / 2
                tip_off = -(tx - centre.x) * as_ + (ty - centre.y) * ac
            omega = -2.0 * tip_off - 1.5 * turn
            v = PUSH_SPEED
        else:
            lateral = -(x - start[0]) * s + (y - start[1]) * c
            v = -PUSH_SPEED if reverse else PUSH_SPEED
            omega = (1 if reverse else -1) * 4.0 * lateral - 3.0 * wrap(th - start[2])
        ctx.robot.drive(v, max(-0.6, min(0.6, omega)))
        ctx.robot.advance(control_dt)
        waited += control_dt
    ctx.robot.drive(0.0, 0.0)
    ctx.robot.advance(0.2)
    return along
