"""The hook rival: a robot that already knows how to use a hook.

It is the only code that knows the trick, which is its role. It picks a hook
whose tip is on the reward's side, short enough to pass in the gap beside
the reward and long enough to catch it, with a handle long enough to reach
past it. Holding it just off the floor, it drives the handle in along the
gap, the tip just clear of the reward, until the tip is past it; turns on
the spot until the tip is behind it; and backs out, steering the handle's
end along the reward's side, so that the reward comes out with it. Then it
frees the tip, backs away, drops the hook and picks up the reward.
Nothing on the learning path imports this module
(``tests/test_architecture.py`` checks it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from toolwise.core.primitive import PrimitiveState
from toolwise.executor.behaviours import Context, Outcome, drop, goto, pickup
from toolwise.executor.drive import averaged, behind, pose_of, steer_to
from toolwise.motion.primitives import Pose, relative, wrap
from toolwise.motion.rrt import PoseGoal, RRTConfig
from toolwise.perception.geometry import to_local
from toolwise.world.objects import HOOK_TIP, Kind, ObjectSpec
from toolwise.world.scene import SceneSpec

PASS_CLEAR = 0.018  # m either side of the handle and tip, going in along the gap
CATCH_MIN = 0.05  # m: a shorter tip lets the reward turn off it as it comes out (0.04 did)
PAST_REWARD = 0.02  # m between the reward's back and the tip, before the turn
END_CLEAR = 0.02  # m between the hook's end and the tube's closed end
HANDLE_GAP = 0.012  # m left between the handle and the reward's side after the turn
START_GAP = 0.25  # m between the hook's end and the tube's mouth before going in
PALM_OUT = 0.05  # m the palm (2 cm behind the held end) stays out of the mouth
LIFT = 0.03  # m: the hook held off the floor (its far end droops), under the roof
SPEED = 0.1  # m/s
SLOW = 0.03  # m/s, over the last few centimetres in, so as to stop where planned
SLOW_M = 0.05  # m: how far short of the end of the way in it slows
MIN_TURN = 0.04  # rad/s: slower, the wheels do not turn the robot
MAX_SWING = 0.08  # rad/s: turning the hook behind the reward
SWING_ROUNDS = 4  # turns toward the target, each read again at rest
OUT_CLEAR = 0.14  # m the reward's centre comes out past the mouth: clear for the fingers
BACK_OUT = 0.5  # m the robot backs away with the tip freed, before it drops the hook


@dataclass(frozen=True, slots=True)
class Layout:
    """The tube as the rival sees it: the mouth, the side the reward is on, the gap."""

    side: float  # +1: the reward is against the left wall (seen from the mouth), -1 the right
    gap: float  # m of free width between the reward and the other wall
    mouth: float  # the tube's local x of its mouth (its -x end)
    back: float  # the local x of the reward's far face
    near_side: float  # the local y of the reward's side that faces the gap


def layout(tube: ObjectSpec, reward: tuple[float, float], half: float) -> Layout:
    """Read the tube's layout from the reward's centre (local x, y) and half side."""
    side = 1.0 if reward[1] > 0 else -1.0
    near_side = reward[1] - side * half
    gap = tube.width / 2 + side * near_side
    return Layout(side, gap, -tube.length / 2, reward[0] + half, near_side)


def suitable_hook(scene: SceneSpec, tube: ObjectSpec, reward: ObjectSpec) -> ObjectSpec | None:
    """Return the hook the rival would use: tip on the reward's side, passing and
    catching, long enough; of those, the one whose tip best fills the gap."""
    local = relative((tube.x, tube.y, tube.yaw), (reward.x, reward.y, 0.0))
    where = layout(tube, (local.dx, local.dy), reward.length / 2)
    # The handle's far end goes to the tip's depth, the palm still out of the mouth.
    reach = where.back - where.mouth + HOOK_TIP + PAST_REWARD - 0.02 + PALM_OUT
    fits = [
        h
        for h in scene.of_kind(Kind.HOOK)
        if math.copysign(1.0, h.tip) == where.side
        and CATCH_MIN <= abs(h.tip) <= where.gap - h.width - 2 * PASS_CLEAR
        and h.length >= reach
    ]
    return max(fits, key=lambda h: (abs(h.tip), h.name), default=None)


def demonstrate(ctx: Context) -> Outcome:
    """Get the reward out of the closed tube with a hook, and pick it up."""
    tube = ctx.scene.of_kind(Kind.TUBE)[0]
    reward = ctx.scene.object("reward")
    hook = suitable_hook(ctx.scene, tube, reward)
    if hook is None:
        return Outcome(False, "no hook in this instance has a tip that passes and catches")
    got = pickup(ctx, hook.name)
    if not got.success:
        return Outcome(False, f"could not pick up {hook.name}: {got.reason}")
    pulled = pull_out(ctx, hook, tube, reward.name)
    if not pulled.success:
        return pulled
    ctx.robot.set_lift(0.0)
    dropped = drop(ctx, hook.name)
    if not dropped.success:
        return Outcome(False, f"could not drop {hook.name}: {dropped.reason}")
    return pickup(ctx, reward.name)


def pull_out(ctx: Context, hook: ObjectSpec, tube: ObjectSpec, obj: str) -> Outcome:
    """Pull ``obj`` out of ``tube`` with the held ``hook``: in, turn, back out."""
    state = averaged(ctx.robot)
    frame = state.body(tube.name)
    body = state.body(obj)
    where = layout(tube, to_local(frame, body.x, body.y), ctx.scene.object(obj).length / 2)
    robot = pose_of(state, ctx.scene.robot.name)
    held = relative(robot, pose_of(state, hook.name))
    # The handle goes in along the gap, the tip toward the reward and just clear of
    # it: the less the turn behind it has to swing the tip, the straighter the pull.
    line_y = where.near_side - where.side * (PASS_CLEAR + abs(hook.tip) + hook.width / 2)
    axis = frame.yaw
    c, s = math.cos(axis), math.sin(axis)
    end_x = where.mouth - START_GAP  # the hook's far end, before the mouth

    def world(lx: float, ly: float) -> tuple[float, float]:
        return (frame.x + c * lx - s * ly, frame.y + s * lx + c * ly)

    heading = wrap(axis - held.dtheta)
    centre = world(end_x - hook.length / 2, line_y)
    hc, hs = math.cos(heading), math.sin(heading)
    start: Pose = (
        centre[0] - (hc * held.dx - hs * held.dy),
        centre[1] - (hs * held.dx + hc * held.dy),
        heading,
    )
    roomy = replace(ctx, config=replace(ctx.config, rrt=RRTConfig()))  # a long hook is unwieldy
    moved = goto(roomy, PoseGoal(start[0], start[1], start[2], 0.2, 0.6))
    if not moved.success:
        return Outcome(False, f"cannot reach the tube's mouth: {moved.reason}")
    lined_up = False
    for reverse in (False, True):  # the path may end past the start: then back onto it
        here = pose_of(averaged(ctx.robot), ctx.scene.robot.name)
        lined_up = (
            lined_up
            or steer_to(
                ctx.robot,
                start,
                tolerance_m=0.01,
                tolerance_rad=0.02,
                timeout_s=10.0,
                reverse=reverse and behind(here, start),
            )[0]
        )
    if not lined_up:
        return Outcome(False, "cannot line up with the gap beside the reward")
    ctx.robot.set_lift(LIFT)
    ctx.robot.advance(0.6)
    # The hook's far end: the tip past the reward, the end clear of the closed end.
    tip_x = min(where.back + PAST_REWARD + HOOK_TIP, tube.length / 2 - END_CLEAR)
    if not _drive_in(ctx, hook, tube, line_y, tip_x):
        return Outcome(False, "the hook did not get past the reward")
    target_y = where.near_side - where.side * (HANDLE_GAP + hook.width / 2)
    _swing(ctx, hook, tube, target_y)
    out = _pull(ctx, hook, tube, obj, target_y, where.mouth - OUT_CLEAR)
    if not out:
        return Outcome(False, f"{obj} did not come out of the tube")
    # Free the tip from behind the reward, and take the hook away from it.
    _swing(ctx, hook, tube, line_y)
    here = pose_of(averaged(ctx.robot), ctx.scene.robot.name)
    away = (here[0] - BACK_OUT * math.cos(here[2]), here[1] - BACK_OUT * math.sin(here[2]), here[2])
    steer_to(ctx.robot, away, tolerance_m=0.03, tolerance_rad=0.2, timeout_s=8.0, reverse=True)
    return Outcome(True)


def _far_end(state: PrimitiveState, hook: ObjectSpec) -> tuple[float, float]:
    """The handle's far end (the +x one, where the tip is), in the world."""
    body = state.body(hook.name)
    return (
        body.x + math.cos(body.yaw) * hook.length / 2,
        body.y + math.sin(body.yaw) * hook.length / 2,
    )


def _end(state: PrimitiveState, hook: ObjectSpec, tube: ObjectSpec) -> tuple[float, float, float]:
    """The handle's far end in the tube's frame (x, y), and the handle's turn off its axis."""
    frame = state.body(tube.name)
    lx, ly = to_local(frame, *_far_end(state, hook))
    return lx, ly, wrap(state.body(hook.name).yaw - frame.yaw)


def _steer_end(
    state: PrimitiveState,
    ctx: Context,
    hook: ObjectSpec,
    v: float,
    off: float,
    turn: float,
    limit: float,
) -> float:
    """The turn rate that brings the handle's far end, ``off`` from its line, back
    onto it at 1.5 per second, driving at ``v`` with the handle ``turn`` off the
    line's heading: the end is a rigid point ``R`` ahead of the robot's origin,
    ``d(off)/dt = v sin(turn) + R cos(turn) omega``. At most ``limit`` rad/s."""
    robot, (x, y) = pose_of(state, ctx.scene.robot.name), _far_end(state, hook)
    reach = max(math.hypot(x - robot[0], y - robot[1]), 0.2)
    omega = (-1.5 * off - v * math.sin(turn)) / (reach * math.cos(turn))
    return max(-limit, min(limit, omega))


def _drive_in(
    ctx: Context, hook: ObjectSpec, tube: ObjectSpec, line_y: float, tip_x: float
) -> bool:
    """Drive in with the handle's end on the line ``line_y``, to local x ``tip_x``."""
    for _ in range(600):
        state = averaged(ctx.robot)
        x, y, turn = _end(state, hook, tube)
        if x >= tip_x:
            ctx.robot.drive(0.0, 0.0)
            ctx.robot.advance(0.3)
            return True
        v = SLOW if x > tip_x - SLOW_M else SPEED
        ctx.robot.drive(v, _steer_end(state, ctx, hook, v, y - line_y, turn, 0.5))
        ctx.robot.advance(0.05)
    ctx.robot.drive(0.0, 0.0)
    return False


def _swing(ctx: Context, hook: ObjectSpec, tube: ObjectSpec, target_y: float) -> None:
    """Turn on the spot until the handle's end is at ``target_y`` (the tip behind the
    reward), or until it stops coming nearer (a long tip against the wall behind the
    reward). The grip gives a little as the robot turns, so the end is read again
    once the robot has stopped, and the turn corrected."""
    last = math.inf
    for _ in range(SWING_ROUNDS):
        for _ in range(100):
            _, y, _ = _end(averaged(ctx.robot), hook, tube)
            error = target_y - y
            if abs(error) < 0.003:
                break
            turn = math.copysign(max(MIN_TURN, min(MAX_SWING, 3.0 * abs(error))), error)
            ctx.robot.drive(0.0, turn)
            ctx.robot.advance(0.05)
        ctx.robot.drive(0.0, 0.0)
        ctx.robot.advance(0.3)
        _, y, _ = _end(averaged(ctx.robot), hook, tube)
        if abs(target_y - y) < 0.004 or abs(target_y - y) > last - 0.002:
            return
        last = abs(target_y - y)


def _pull(
    ctx: Context, hook: ObjectSpec, tube: ObjectSpec, obj: str, target_y: float, out_x: float
) -> bool:
    """Back out, the handle's end kept at ``target_y``, until ``obj`` is past ``out_x``.

    Backing, the end is steered as a rigid point ahead of the robot
    (:func:`_steer_end`). Held on its line so, the handle's turn grows as the
    robot backs (by e over R of travel), which the short turn of the swing
    leaves room for. It gives up when the reward stops coming.
    """
    best, stalled = math.inf, 0
    for _ in range(1200):
        state = averaged(ctx.robot)
        frame = state.body(tube.name)
        body = state.body(obj)
        along = to_local(frame, body.x, body.y)[0]
        if along < out_x:
            ctx.robot.drive(0.0, 0.0)
            ctx.robot.advance(0.3)
            return True
        best, stalled = min(best, along), (stalled + 1 if along > best - 0.002 else 0)
        if stalled > 40:  # two seconds backing without the reward coming
            break
        _, y, turn = _end(state, hook, tube)
        ctx.robot.drive(-SPEED, _steer_end(state, ctx, hook, -SPEED, y - target_y, turn, 0.4))
        ctx.robot.advance(0.05)
    ctx.robot.drive(0.0, 0.0)
    return False
