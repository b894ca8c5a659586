"""The robot's hand-coded behaviours, each paired with its STRIPS model.

* ``goto``: plan a path of primitives with the RRT, run it, and replan from
  the observed pose whenever the robot drifts from the plan.
* ``pickup(Obj)``: go to a pose in front of the object's grip point, come
  the last stretch straight in with feedback (to a stick along the line onto
  it, so the fingers do not sweep it aside), close the gripper and lift. A
  grasp that does not hold is retried from a fresh approach, up to a bound.
* ``drop(Obj)``: lower the lift, open the gripper and back away.

Behaviours are registered in :data:`toolwise.executor.actions.BEHAVIOURS`
by the name of the action they carry out. They never include a tool
behaviour (pushing a reward out of a tube, pushing a ramp, climbing,
carrying on a tray): those are what the robot learns.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from toolwise.core.errors import PlanningFailure, PlanningTimeout
from toolwise.executor.drive import (
    READINGS,
    averaged,
    behind,
    drive_in,
    pose_of,
    run_primitive,
    settled,
    steer_to,
)
from toolwise.executor.platforms import approach_on_top, standing_on
from toolwise.executor.worldmodel import holding_footprint, workspace
from toolwise.motion.escape import escape_route, uniform_sampler
from toolwise.motion.geometry import FINGER_FOOTPRINT, Footprint, Workspace
from toolwise.motion.primitives import CalibratedPrimitive, Pose, relative, wrap
from toolwise.motion.rrt import GoalRegion, PoseGoal, RegionGoal, RRTConfig, plan_rrt
from toolwise.world.interface import RobotInterface
from toolwise.world.objects import Kind
from toolwise.world.robot import GRIPPER_X
from toolwise.world.scene import SceneSpec

GRASPABLE = (Kind.BOX, Kind.STICK, Kind.HOOK)
STICK_END_X = 0.19  # m ahead of the robot's origin, where a stick's end sits in a grip
BOX_CENTRE_X = GRIPPER_X + 0.06  # m, a box centred between the fingers
APPROACH_M = 0.3  # m back from the grasp pose, where the final straight approach starts
SETTLED_M = 0.02  # m off the grasp pose that still closes on the object (fingers 13.4 cm apart)
GRIP_RAD, STEER_RAD = 0.08, 0.04  # rad: a grip's turn off the object; the last steer's
STICK_GRIP_RAD, STICK_STEER_RAD = 0.03, 0.015  # what a stick is tried for, held as a tool
STRAIGHTEN_TRIES = 1  # comings-in again for a straighter grip (each may nudge the stick)


@dataclass(frozen=True, slots=True)
class BehaviourConfig:
    """Budgets and tolerances of the behaviours."""

    # Bounded by nodes (about 1 s here) and samples, so that a run does not
    # depend on the machine's load; the time is only a safety net.
    rrt: RRTConfig = RRTConfig(max_nodes=2_500, max_samples=30_000, time_s=30.0)
    replan_drift_m: float = 0.12
    max_replans: int = 8
    max_escapes: int = 40  # primitives run to back away from something too close
    max_grasp_tries: int = 3
    carry_lift: float = 0.1
    # The RRT only has to get near; the feedback controller does the rest.
    goal_tolerance_m: float = 0.15


@dataclass
class Context:
    """What a behaviour works with: the robot, the scene and its motion model."""

    robot: RobotInterface
    scene: SceneSpec
    primitives: tuple[CalibratedPrimitive, ...]
    rng: np.random.Generator
    config: BehaviourConfig = field(default_factory=BehaviourConfig)


@dataclass(frozen=True, slots=True)
class Outcome:
    """How a behaviour ended: success, the reason if not, and what it took."""

    success: bool
    reason: str = ""
    replans: int = 0
    retries: int = 0


# -- goto --------------------------------------------------------------------


def goto(ctx: Context, goal: GoalRegion, ignore: tuple[str, ...] = ()) -> Outcome:
    """Drive into ``goal`` along RRT paths, replanning when the robot drifts."""
    cfg = ctx.config
    replans = escapes = 0
    while True:
        # Under noise a single reading puts the robot in a wall it stands clear of,
        # and every escape then reads as boxed in again: the clearance is judged
        # on an average (without noise, the reading as it is).
        state = settled(ctx.robot, READINGS)
        pose = pose_of(state, ctx.scene.robot.name)
        if bool(goal.reached(np.array(pose))):
            return Outcome(True, replans=replans)
        space = workspace(ctx.scene, state, ignore, holding_footprint(ctx.scene, state))
        if not space.clearance_ok(*pose):
            low = [r.name for r in space.obstacles if _is_low(ctx.scene, r.name)]
            # Last, the body as it is (each finger its own disc), when nothing is held:
            # the front disc of the usual footprint can read a robot as stuck that is not.
            fingers = space if state.gripper.held else space.with_footprint(FINGER_FOOTPRINT)
            route = (
                escape_route(ctx.primitives, space, pose)
                or escape_route(ctx.primitives, space.without(low), pose)
                or escape_route(ctx.primitives, fingers.without(low), pose)
            )
            if route is None:
                return Outcome(False, "boxed in: no primitive leads to a free pose", replans)
            for prim in route:
                run_primitive(ctx.robot, prim.primitive)
            escapes += 1
            if escapes > cfg.max_escapes:
                return Outcome(False, f"still boxed in after {cfg.max_escapes} escapes", replans)
            continue
        sample = uniform_sampler(space.bounds)
        try:
            plan = plan_rrt(pose, goal, ctx.primitives, space.valid, sample, ctx.rng, cfg.rrt)
        except (PlanningFailure, PlanningTimeout) as exc:
            # Clear, but wedged (beside a tube's wall, every move grazes it): the tree
            # never grew. Back out to where there is room, then plan again.
            roomier = space.with_footprint(_roomier(space.footprint))
            route = (
                escape_route(ctx.primitives, roomier, pose) if exc.info.get("nodes") == 1 else None
            )
            if route is None or escapes >= cfg.max_escapes:
                return Outcome(False, f"no path there: {exc}", replans)
            for prim in route:
                run_primitive(ctx.robot, prim.primitive)
            escapes += 1
            continue
        by_name = {p.name: p.primitive for p in ctx.primitives}
        drifted = False
        for name, expected in zip(plan.primitives, plan.poses[1:], strict=True):
            state = run_primitive(ctx.robot, by_name[name])
            x, y, _ = pose_of(state, ctx.scene.robot.name)
            if math.hypot(x - expected[0], y - expected[1]) > cfg.replan_drift_m:
                drifted = True
                break
        if not drifted:
            final = pose_of(ctx.robot.observe(), ctx.scene.robot.name)
            if bool(goal.reached(np.array(final))):
                return Outcome(True, replans=replans)
        replans += 1
        if replans > cfg.max_replans:
            return Outcome(False, f"still off the path after {cfg.max_replans} replans", replans)


LOW_OBJECT_M = 0.05  # m; the robot can drive off objects this low (a stick lying flat)
ROOM_M = 0.05  # m more than its footprint that a wedged robot backs out to


def _roomier(footprint: Footprint) -> Footprint:
    """``footprint`` with every disc ``ROOM_M`` wider: a pose with room to move."""
    return Footprint(tuple((x, y, r + ROOM_M) for x, y, r in footprint.discs))


def _is_low(scene: SceneSpec, part: str) -> bool:
    """Return whether an obstacle is a low object (robots, parked ones included, are not)."""
    name = part.split("#")[0]
    if all(o.name != name for o in scene.objects):
        return False
    return scene.object(name).height <= LOW_OBJECT_M


NEAR_OBJECT_M = 0.6  # m from an object's centre that counts as "at" it, give or take 0.15
ROOM_MARGIN_M = 0.5  # m inside a room's walls that a goto aims for


def goto_object(ctx: Context, obj: str, distance: float = NEAR_OBJECT_M) -> Outcome:
    """Go to within ``distance`` (+- 0.15 m) of an object's centre, facing any way."""
    body = ctx.robot.observe().body(obj)
    cx, cy = body.x, body.y

    def contains(poses: np.ndarray) -> np.ndarray:
        gap = np.hypot(poses[..., 0] - cx, poses[..., 1] - cy)
        result: np.ndarray = np.abs(gap - distance) <= 0.15
        return result

    def sample(rng: np.random.Generator) -> Pose:
        angle = float(rng.uniform(-math.pi, math.pi))
        return (
            cx + distance * math.cos(angle),
            cy + distance * math.sin(angle),
            wrap(angle + math.pi),
        )

    return goto(ctx, RegionGoal(contains, sample))


def goto_room(ctx: Context, room: str) -> Outcome:
    """Go anywhere in ``room`` at least ``ROOM_MARGIN_M`` inside its bounds."""
    r = ctx.scene.room(room)
    x0, x1 = r.x_min + ROOM_MARGIN_M, r.x_max - ROOM_MARGIN_M
    y0, y1 = r.y_min + ROOM_MARGIN_M, r.y_max - ROOM_MARGIN_M

    def contains(poses: np.ndarray) -> np.ndarray:
        x, y = poses[..., 0], poses[..., 1]
        result: np.ndarray = (x >= x0) & (x <= x1) & (y >= y0) & (y <= y1)
        return result

    def sample(rng: np.random.Generator) -> Pose:
        return (
            float(rng.uniform(x0, x1)),
            float(rng.uniform(y0, y1)),
            float(rng.uniform(-math.pi, math.pi)),
        )

    return goto(ctx, RegionGoal(contains, sample))


def goto_between_rooms(ctx: Context, origin: str, room: str) -> Outcome:
    """The ``goto(From,To)`` action: drive from one room into another."""
    return goto_room(ctx, room)


# -- pickup and drop -----------------------------------------------------------


def grasp_poses(ctx: Context, obj: str) -> list[Pose]:
    """Return robot poses that put ``obj`` between the fingers, nearest first."""
    spec = ctx.scene.object(obj)
    state = averaged(ctx.robot)
    body = state.body(obj)
    robot = pose_of(state, ctx.scene.robot.name)
    poses: list[Pose] = []
    if spec.kind.held_by_end:
        # A hook is taken by its handle's end, away from the tip (at +x).
        for sign in (1.0, -1.0) if spec.kind is Kind.STICK else (-1.0,):
            # Approach an end along the stick: u points from that end into the stick.
            ux, uy = -sign * math.cos(body.yaw), -sign * math.sin(body.yaw)
            ex = body.x + sign * math.cos(body.yaw) * spec.length / 2
            ey = body.y + sign * math.sin(body.yaw) * spec.length / 2
            poses.append((ex - STICK_END_X * ux, ey - STICK_END_X * uy, math.atan2(uy, ux)))
    else:
        for k in range(4):
            heading = wrap(body.yaw + k * math.pi / 2)
            poses.append(
                (
                    body.x - BOX_CENTRE_X * math.cos(heading),
                    body.y - BOX_CENTRE_X * math.sin(heading),
                    heading,
                )
            )
    return sorted(poses, key=lambda p: math.hypot(p[0] - robot[0], p[1] - robot[1]))


def pickup(ctx: Context, obj: str, support: str | None = None) -> Outcome:
    """Grasp ``obj`` and lift it; retry a grasp that does not hold.

    ``support`` is the platform ``obj`` lies on, for the two-argument pickup
    of the ramp domain; the robot must then be standing on it too.
    """
    spec = ctx.scene.object(obj)
    if support is not None and standing_on(ctx.robot.observe(), ctx.scene) != support:
        return Outcome(False, f"the robot is not on {support}")
    if spec.kind not in GRASPABLE:
        return Outcome(False, f"cannot grasp {obj}: a {spec.kind.value} does not fit the gripper")
    if ctx.robot.observe().gripper.held is not None:
        return Outcome(False, "the gripper is not empty")
    replans = 0
    for attempt in range(ctx.config.max_grasp_tries):
        ctx.robot.set_gripper(closed=False)
        ctx.robot.set_lift(0.0)
        outcome = _approach(ctx, obj, first=attempt)  # a grasp that did not hold: the next
        replans += outcome.replans
        if not outcome.success:
            if attempt + 1 == ctx.config.max_grasp_tries:
                return Outcome(False, outcome.reason, replans, attempt)
            continue
        ctx.robot.set_gripper(closed=True)
        ctx.robot.advance(0.4)
        state = ctx.robot.observe()
        if state.gripper.held == obj:
            ctx.robot.set_lift(ctx.config.carry_lift)
            ctx.robot.advance(0.6)
            return Outcome(True, replans=replans, retries=attempt)
        ctx.robot.set_gripper(closed=False)
        if (
            standing_on(ctx.robot.observe(), ctx.scene) is None
        ):  # up on a platform, backing blindly may go over the edge
            _back_off(ctx)
    return Outcome(
        False,
        f"the grasp of {obj} did not hold after {ctx.config.max_grasp_tries} tries",
        replans,
        ctx.config.max_grasp_tries,
    )


Choice = tuple[Pose, Pose, Workspace, tuple[str, ...]]  # grasp, pre-grasp, space, ignored


def _approach(ctx: Context, obj: str, first: int = 0) -> Outcome:
    """Reach a grasp pose of ``obj``: RRT to a pre-grasp pose, then straight in.

    The pre-grasp pose is ``APPROACH_M`` back along the approach, or nearer or
    further when that is blocked; as a last resort one that only low objects
    (sticks lying flat, which the robot can push or drive over) are in the way of.
    ``first`` starts at a later choice: after a grasp that did not hold, another.
    """
    standing = standing_on(ctx.robot.observe(), ctx.scene)
    if standing is not None:
        grasps = grasp_poses(ctx, obj)
        arrived = approach_on_top(ctx.robot, ctx.scene, standing, grasps, first)
        return Outcome(arrived, "" if arrived else f"cannot reach {obj} on the platform")
    reasons = []
    state = settled(ctx.robot, READINGS)
    full = workspace(ctx.scene, state)
    low = [r.name for r in full.obstacles if _is_low(ctx.scene, r.name)]
    poses = grasp_poses(ctx, obj)
    lows = tuple(sorted({n.split("#")[0] for n in low}))

    def free(space: Workspace, ignore: tuple[str, ...], grasps: list[Pose]) -> list[Choice]:
        return [
            (g, b, space, ignore) for g in grasps for b in _pre_grasps(g) if space.clearance_ok(*b)
        ]

    over_low = full.without(low)
    # Grasp poses where the robot's body fits (with the fingers around the object)
    # come first: one beside a tube's mouth can never be steered onto.
    around = workspace(ctx.scene, state, ignore=(obj,), footprint=FINGER_FOOTPRINT).without(low)
    fits = [g for g in poses if around.clearance_ok(*g)]
    poses = fits + [g for g in poses if g not in fits]
    # The two nearest grasp poses, from free pre-grasp poses; then one that only
    # low things are in the way of (a stick just dropped under the robot); then the
    # nearest grasp pose where the robot would be clear of all but low things (a box
    # just out of a tube's mouth is taken from the far side).
    nearest = _one_each(free(full, (), poses[:2])) + _one_each(free(over_low, lows, poses[:2]))
    choices = nearest[:2] + [c for c in nearest[2:] if c[2] is over_low][:1]
    taken = {c[0] for c in choices}
    choices += [c for c in free(over_low, lows, fits[:1])[:1] if c[0] not in taken]
    first %= max(len(choices), 1)
    # A stick, gripped by its end with little to spare, is the one a careless
    # approach sweeps aside, and the ones near it too (see _come_in).
    careful = ctx.scene.object(obj).kind.held_by_end
    unsteerable: set[Pose] = set()
    for grasp, back, _, ignore in choices[first:] + choices[:first]:
        if grasp in unsteerable:  # another way to it is no second chance
            continue
        # Plan to the position only: the controller turns and aligns the last
        # stretch (heading-constrained RRT goals cost ten times more to reach).
        moved = goto(
            ctx, PoseGoal(back[0], back[1], None, ctx.config.goal_tolerance_m), ignore=ignore
        )
        if not moved.success:
            reasons.append(moved.reason)
            continue
        arrived = _come_in(ctx, grasp, back, STEER_RAD, careful)
        if arrived and _settle_on(ctx, obj, grasp):
            return Outcome(True, replans=moved.replans)
        reasons.append("could not steer onto the grasp pose")
        if careful:  # straight out: turning there would swing the fingers into it
            unsteerable.add(grasp)
            _back_off(ctx, APPROACH_M * 0.8)
    if not choices:
        reasons.append("no free approach")
    return Outcome(False, f"cannot reach {obj}: " + "; ".join(reasons))


def _one_each(choices: list[Choice]) -> list[Choice]:
    """The first choice for each grasp pose: another way in to a grasp pose that
    could not be steered onto is no second chance."""
    seen: set[Pose] = set()
    out = []
    for c in choices:
        if c[0] not in seen:
            seen.add(c[0])
            out.append(c)
    return out


def _settle_on(ctx: Context, obj: str, planned: Pose, corrections: int = 3) -> bool:
    """Close the loop on the object: check the grip against where it is now.

    Objects get nudged on the way in. The grasp pose nearest the one planned
    is recomputed from the object's observed pose; if the robot is off it, it
    backs straight out and comes straight in again (turning with the fingers
    around the object would shove it aside). A stick is held as a tool, and a
    grip a few hundredths of a radian askew sweeps its far end across a tube's
    opening as it goes in; so for a stick the robot tries to come in straighter,
    and settles for the usual grip when it cannot.
    """
    careful = ctx.scene.object(obj).kind.held_by_end  # see _come_in
    straight = STICK_GRIP_RAD if careful else GRIP_RAD
    holds, straightened = False, 0
    for _ in range(corrections + 1):
        current = min(
            grasp_poses(ctx, obj),
            key=lambda g: (
                math.hypot(g[0] - planned[0], g[1] - planned[1]) + abs(wrap(g[2] - planned[2]))
            ),
        )
        robot = pose_of(averaged(ctx.robot), ctx.scene.robot.name)
        error = relative(robot, current)
        # Along the axis the fingers allow the grip point from 4 cm short of the
        # planned pose to 5 cm past it; across, SETTLED_M either way.
        holds = (
            abs(error.dy) < SETTLED_M and abs(error.dtheta) < GRIP_RAD and -0.05 < error.dx < 0.04
        )
        if holds and (abs(error.dtheta) < straight or straightened == STRAIGHTEN_TRIES):
            return True
        straightened += holds
        _back_off(ctx, APPROACH_M * 0.8)
        # Coming in again to straighten a grip that would hold, steer finer.
        fine = STICK_STEER_RAD if holds else STEER_RAD
        arrived = _come_in(ctx, current, _pre_grasps(current)[0], fine, careful)
        if not arrived and not holds:
            return False
        planned = current
    return holds


def _come_in(ctx: Context, grasp: Pose, back: Pose, tolerance_rad: float, careful: bool) -> bool:
    """Steer to the pre-grasp pose ``back``, then come straight in onto ``grasp``.

    ``careful`` (a stick, taken by its end with a few centimetres to spare)
    backs up to a pre-grasp pose behind the robot instead of turning round
    beside the stick, and drives in along the line instead of heading for
    the point, which comes in askew when the robot starts a little aside.
    """
    reverse = careful and behind(pose_of(ctx.robot.observe(), ctx.scene.robot.name), back, 0.02)
    steer_to(ctx.robot, back, tolerance_m=0.015, tolerance_rad=0.03, timeout_s=6.0, reverse=reverse)
    steer = drive_in if careful else steer_to
    arrived, _ = steer(
        ctx.robot, grasp, tolerance_m=0.01, tolerance_rad=tolerance_rad, timeout_s=8.0
    )
    return arrived


def _pre_grasps(grasp: Pose) -> list[Pose]:
    out = []
    for distance in (APPROACH_M, APPROACH_M * 0.7, APPROACH_M * 1.5):
        out.append(
            (
                grasp[0] - distance * math.cos(grasp[2]),
                grasp[1] - distance * math.sin(grasp[2]),
                grasp[2],
            )
        )
    return out


def _back_off(ctx: Context, distance: float = 0.25) -> None:
    x, y, th = pose_of(ctx.robot.observe(), ctx.scene.robot.name)
    target = (x - distance * math.cos(th), y - distance * math.sin(th), th)
    steer_to(ctx.robot, target, tolerance_m=0.03, tolerance_rad=0.2, timeout_s=4.0, reverse=True)


def drop(ctx: Context, obj: str) -> Outcome:
    """Put ``obj`` down where the robot stands and back away from it."""
    if ctx.robot.observe().gripper.held != obj:
        return Outcome(False, f"not holding {obj}")
    ctx.robot.set_lift(0.0)
    ctx.robot.advance(0.6)
    ctx.robot.set_gripper(closed=False)
    ctx.robot.advance(0.5)
    _back_off(ctx)
    if ctx.robot.observe().gripper.held is not None:
        return Outcome(False, f"{obj} is still held")
    return Outcome(True)


Behaviour = Callable[..., Outcome]
