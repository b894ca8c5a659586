"""Carrying experiments and attempts: a held tool that things ride on (a tray).

The rival took a tray by its handle and the loads on it went where the tray
went. What the robot must find out is which of its motions do that: with a
loaded tray in its grip it moves differently (the tray drags on the floor),
and a sharp turn may throw a load off.

The experiments run in a free-space copy of the scene: the robot, gripping
the tool by its handle, and the loads, placed on the tool as they lie on it
in the real scene. From one snapshot, each of the robot's primitives is run
``RUN`` times in a row, as a plan runs it, and that ``repeats`` times with
the loads' start jittered by a few millimetres. Each run records the robot's
displacement per primitive, and how far each load moved on the tool by the
end (its slip), or that it fell off. One primitive from rest hardly moves a
load; a run as long as a carry shows whether the loads slide about on the
tool until something stops them (a tray's rim) or slide off it. A
:class:`~toolwise.motion.carrying.CarryPrimitive` is a primitive's mean
displacement with its worst slip; those after which every load was still on
the tool in every run are the ones the robot plans with.

The attempt then takes the real tool by its handle, plans with those
primitives into the poses where every load is in its goal region, follows
the plan with feedback (as any drag must), and replans when the robot strays
from it. It fails, with the reason, when a load falls off or no plan is
found.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import replace

import numpy as np

from toolwise.core.errors import PlanningFailure, PlanningTimeout, SpecError
from toolwise.core.logic import Const, Literal
from toolwise.core.primitive import PrimitiveState
from toolwise.executor.behaviours import STICK_END_X, Context, pickup
from toolwise.executor.drive import averaged, back_up, behind, pose_of, run_primitive, steer_to
from toolwise.executor.handles import grip_handle
from toolwise.executor.placing import put_on
from toolwise.executor.worldmodel import carried, holding_footprint, workspace
from toolwise.manipulation.attempt import AttemptResult
from toolwise.motion.carrying import CarryPrimitive, plan_carry
from toolwise.motion.escape import escape_route
from toolwise.motion.primitives import (
    ROBOT_PRIMITIVES,
    Displacement,
    Pose,
    Primitive,
    compose,
    mean_displacement,
    relative,
    spread_of,
)
from toolwise.perception.regions import object_region
from toolwise.world.objects import TRAY_HANDLE, ObjectSpec
from toolwise.world.robot import RobotSpec
from toolwise.world.scene import SceneSpec
from toolwise.world.sim import Simulator

JITTER_M = 0.003  # m of seeded jitter of each load's start
RUN = 12  # primitives run in a row, one trial: about as many as a carry through a doorway
FELL = 1.0  # m of slip recorded for a load that is no longer on the tool
STRAY_M = 0.1  # m off the planned pose, following it, that calls for a new plan
STEP_TIMEOUT_S = 2.5  # s to reach the next pose of a plan (one primitive away), or replan
MAX_REPLANS = 6
SETTLE_M = 0.1  # m past the edge of its goal region a plan takes each load


def carry_scene(
    tool: ObjectSpec, riders: Sequence[tuple[ObjectSpec, Displacement]], name: str = "robot"
) -> SceneSpec:
    """The free-space scene: the robot at the origin facing the tool's handle, within
    reach of its grip, and each rider on the tool where it lies on it (``Displacement``
    in the tool's frame)."""
    centre = STICK_END_X + tool.length / 2 + TRAY_HANDLE[0]
    tool_pose = (centre, 0.0, math.pi)  # its handle (+x end) toward the robot
    held = replace(tool, x=centre, y=0.0, yaw=math.pi, on=None, z=0.0)
    loads = []
    for spec, offset in riders:
        x, y, yaw = compose(tool_pose, offset)
        loads.append(replace(spec, x=x, y=y, yaw=yaw, on=tool.name, z=0.0))
    arena = centre + tool.length + 3.0
    return SceneSpec("carry-experiment", (held, *loads), RobotSpec(name), arena=arena)


def run_carry_experiments(
    tool: ObjectSpec,
    riders: Sequence[tuple[ObjectSpec, Displacement]],
    primitives: Sequence[Primitive] = ROBOT_PRIMITIVES,
    repeats: int = 2,
    seed: int = 0,
) -> tuple[CarryPrimitive, ...]:
    """Measure every primitive ``repeats`` times with the loaded ``tool`` held; return
    each with its mean displacement and worst slip (kept or not: see :func:`kept`)."""
    rng = np.random.default_rng(seed)
    scene = carry_scene(tool, riders)
    sim = Simulator(scene)
    sim.set_lift(0.0)
    sim.set_gripper(closed=True)
    sim.advance(0.5)
    if sim.observe().gripper.held != tool.name:
        raise PlanningFailure(f"{tool.name}'s handle does not stay in the gripper")
    base = sim.snapshot()
    names = [spec.name for spec, _ in riders]
    robot = scene.robot.name
    out = []
    for primitive in primitives:
        moves, slips = [], []
        for _ in range(repeats):
            sim.restore(base)
            for load in names:
                body = sim.observe().body(load)
                dx, dy = rng.uniform(-JITTER_M, JITTER_M, 2)
                sim.place(load, body.x + dx, body.y + dy, body.yaw, z=body.z)
            start = sim.observe()
            before = start
            for _ in range(RUN):
                after = run_primitive(sim, primitive)
                moves.append(relative(pose_of(before, robot), pose_of(after, robot)))
                before = after
            on = carried(scene, before, tool.name)
            slips.append(
                max((_slip(start, before, tool.name, n, n in on) for n in names), default=0.0)
            )
        out.append(
            CarryPrimitive(
                primitive,
                mean_displacement(moves),
                spread_of(moves),
                len(moves),
                max(slips),
            )
        )
    return tuple(out)


def kept(primitives: Sequence[CarryPrimitive]) -> tuple[CarryPrimitive, ...]:
    """The primitives after whose runs every load was still on the tool."""
    return tuple(p for p in primitives if p.slip_m < FELL)


def riders_on(
    ctx: Context, tool: str, state: PrimitiveState
) -> list[tuple[ObjectSpec, Displacement]]:
    """What lies on ``tool`` as observed, each with its pose in the tool's frame."""
    on = carried(ctx.scene, state, tool)
    frame = pose_of(state, tool)
    return [(o, relative(frame, pose_of(state, o.name))) for o in ctx.scene.objects if o.name in on]


def attempt_carry(
    ctx: Context,
    tool: str,
    effects: tuple[Literal, ...],
    primitives: tuple[CarryPrimitive, ...] | None = None,
    seed: int = 0,
    load: bool = False,
) -> AttemptResult[CarryPrimitive]:
    """Make ``effects`` true by carrying what they are about on ``tool``, held by its handle.

    The effects may be about the loads, the tool itself and the robot: held
    and carried, all move with the robot, each where it is relative to it.
    With ``load``, the robot first puts each load that is not on the tool
    yet onto it, in the effects' order, with its a-priori ``pickup`` and
    ``put_on``. A load it cannot pick up says nothing about the tool (the
    tool is not used); one the tool has no room for, or that does not stay
    on it, is the tool's failure.
    """
    started = time.perf_counter()
    result: AttemptResult[CarryPrimitive] = AttemptResult(False, tool)
    about = _about(effects)
    moving = {tool, ctx.scene.robot.name}
    on = carried(ctx.scene, averaged(ctx.robot), tool)
    if load:
        order = dict.fromkeys(n for e in effects for n in sorted(_about((e,))))
        for name in [n for n in order if n not in moving | on]:
            got = pickup(ctx, name)
            if not got.success:
                result.reason = f"could not pick up {name}: {got.reason}"
                return result.timed(started)
            placed = put_on(ctx, name, tool)
            if not placed.success:
                result.used_tool = True
                result.reason = placed.reason
                return result.timed(started)
    state = averaged(ctx.robot)
    riders = riders_on(ctx, tool, state)
    missing = sorted(about - moving - {spec.name for spec, _ in riders})
    if missing:
        result.used_tool = load
        if load:  # each was put on it, and is not on it now
            result.reason = f"{', '.join(missing)} fell off {tool} while it was loaded"
        else:
            result.reason = f"{', '.join(missing)} must be on {tool} first"
        return result.timed(started)
    if primitives is None:
        try:
            primitives = run_carry_experiments(ctx.scene.object(tool), riders, seed=seed)
        except SpecError as exc:  # a load lies across the rim, or on another
            result.used_tool = True
            result.reason = f"the load does not lie flat on {tool} ({exc})"
            return result.timed(started)
    result.primitives = primitives
    gripped = grip_handle(ctx, tool)
    if not gripped.success:
        result.reason = gripped.reason
        return result.timed(started)
    result.used_tool = True
    # Regions are judged with the tray in the grip: an effect may be that it is held.
    state = averaged(ctx.robot)

    def region_of(name: str, settle_m: float = 0.0) -> Callable[[Pose], bool]:
        said = [e for e in effects if name in _names(e)]
        return object_region(ctx.scene, state, name, said, settle_m=settle_m)

    # The plan aims past the edge of each region: letting go, the loads shift a little.
    regions = {name: region_of(name) for name in about}
    aims = {name: region_of(name, SETTLE_M) for name in about}
    keep_hold = any(
        lit.positive and lit.atom.predicate == "holding" and tool in _names(lit) for lit in effects
    )
    usable = kept(primitives)
    for _ in range(MAX_REPLANS + 1):
        state = averaged(ctx.robot)
        if all(aims[n](pose_of(state, n)) for n in about):
            break
        lost = about - moving - carried(ctx.scene, state, tool)
        if lost:
            result.reason = f"{', '.join(sorted(lost))} fell off {tool}"
            break
        robot = pose_of(state, ctx.scene.robot.name)
        footprint = holding_footprint(ctx.scene, state, plate=True)
        space = workspace(ctx.scene, state, footprint=footprint, over_flat=False)
        if not space.clearance_ok(*robot):
            # Gripping, or at the end of a stray, the tray may touch something.
            way_out = escape_route([p.calibrated() for p in usable], space, robot)
            if way_out is None:
                result.reason = f"no motion that keeps the load on gets {tool} clear"
                break
            for step in way_out:
                run_primitive(ctx.robot, step.primitive)
            result.replans += 1  # and look again: the escape may not end where it should
            continue
        in_robot = [relative(robot, pose_of(state, n)) for n in sorted(about)]
        try:
            plan = plan_carry(
                robot, in_robot, [aims[n] for n in sorted(about)], usable, space, ctx.rng
            )
        except (PlanningFailure, PlanningTimeout) as exc:
            only = f" with {_listed(usable)} alone" if 0 < len(usable) < len(primitives) else ""
            result.reason = f"no way to carry the load there{only}: {exc}"
            break
        result.planning_s.append(plan.time_s)
        if not _follow(ctx, plan.poses[1:], lambda st: all(aims[n](pose_of(st, n)) for n in about)):
            result.replans += 1
    else:
        result.reason = f"the load is not there after {MAX_REPLANS} replans"
    if not keep_hold:  # the effects may be that the robot still holds the tray
        ctx.robot.set_gripper(closed=False)
        ctx.robot.advance(0.5)
    if ctx.scene.robot.name not in about:  # else it stays where the effects want it
        back_up(ctx.robot, 0.4, name=ctx.scene.robot.name, tolerance_rad=0.3, timeout_s=8.0)
    state = averaged(ctx.robot)
    result.success = all(regions[n](pose_of(state, n)) for n in about)
    if result.success:
        result.reason = ""
    elif not result.reason:
        result.reason = "the load did not reach the goal region"
    return result.timed(started)


def _follow(
    ctx: Context,
    poses: Sequence[Pose],
    arrived: Callable[[PrimitiveState], bool],
) -> bool:
    """Drive through the plan's poses with feedback; False as soon as the robot strays.

    The plan is made of primitives as the experiments measured them, but a
    loaded tray drags differently wherever it is, and open loop the robot
    strays from the plan within a few primitives: it is steered from pose to
    pose instead, forward or backward as the plan goes.
    """
    name = ctx.scene.robot.name
    for planned in poses:
        here = pose_of(averaged(ctx.robot), name)
        steer_to(
            ctx.robot,
            planned,
            name=name,
            tolerance_m=0.04,
            tolerance_rad=math.pi,
            timeout_s=STEP_TIMEOUT_S,
            reverse=behind(here, planned, margin=0.02),
        )
        state = averaged(ctx.robot)
        if arrived(state):
            return True
        here = pose_of(state, name)
        if math.dist(here[:2], planned[:2]) > STRAY_M:
            return False
    return True


def _listed(primitives: Sequence[CarryPrimitive]) -> str:
    names = [p.name for p in primitives]
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def _slip(start: PrimitiveState, end: PrimitiveState, tool: str, load: str, on: bool) -> float:
    if not on:
        return FELL
    before = relative(pose_of(start, tool), pose_of(start, load))
    after = relative(pose_of(end, tool), pose_of(end, load))
    return math.hypot(after.dx - before.dx, after.dy - before.dy)


def _names(lit: Literal) -> set[str]:
    return {str(a.value) for a in lit.atom.args if isinstance(a, Const)}


def _about(effects: Sequence[Literal]) -> set[str]:
    """The objects the effects are about: the first argument of each."""
    return {str(lit.atom.args[0].value) for lit in effects if isinstance(lit.atom.args[0], Const)}
