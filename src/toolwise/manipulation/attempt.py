"""One attempt at a novel behaviour with a given tool: learn, plan, execute, replan.

This is the experiment the Generaliser runs many times: pick the tool up,
learn its primitives on the object (or take them as given), plan a tool
motion into the region where the behaviour's effects hold, and run it closed
loop. After every step the observed poses are compared with the plan's; when
they drift past a threshold the generator replans from what was observed.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace

from toolwise.core.errors import PlanningFailure, PlanningTimeout
from toolwise.core.logic import Literal
from toolwise.core.primitive import PrimitiveState
from toolwise.executor.behaviours import LOW_OBJECT_M, Context, goto, pickup
from toolwise.executor.drive import averaged, back_up, pose_of, run_primitive, steer_to
from toolwise.executor.worldmodel import workspace
from toolwise.manipulation.experiments import TOOL_LIFT, run_experiments, tip_pose
from toolwise.manipulation.learner import learn_tool_primitives
from toolwise.motion.generator import GeneratorConfig, Step, plan_tool_motion
from toolwise.motion.geometry import FINGER_FOOTPRINT
from toolwise.motion.holding import HeldTool
from toolwise.motion.primitives import Displacement, Pose, Primitive, relative, wrap
from toolwise.motion.rrt import PoseGoal, RRTConfig
from toolwise.motion.tools import ToolPrimitive, contacts
from toolwise.perception.regions import object_region

ROBOT_DRIFT_M = 0.06  # m off the planned tip position, the tool at work
OBJECT_DRIFT_M = 0.04  # m off the planned object pose
SETTLE_M = 0.08  # m past the edge of the goal region a plan aims for: room to grasp it
MAX_REPLANS = 6
CARRY_LIFT = 0.1  # m: moving freely, the tool is carried over low things (as pickup carries)


@dataclass
class AttemptResult:
    """How an attempt went, with what it learned and what it took."""

    success: bool
    tool: str
    reason: str = ""
    primitives: tuple[ToolPrimitive, ...] = ()
    replans: int = 0
    planning_s: list[float] = field(default_factory=list)
    wall_time_s: float = 0.0


def attempt(
    ctx: Context,
    tool: str,
    obj: str,
    effects: tuple[Literal, ...],
    primitives: tuple[ToolPrimitive, ...] | None = None,
    seed: int = 0,
    config: GeneratorConfig | None = None,
) -> AttemptResult:
    """Try to make ``effects`` true by moving ``obj`` with the held ``tool``."""
    started = time.perf_counter()
    config = config or GeneratorConfig()
    result = AttemptResult(False, tool)
    if ctx.robot.observe().gripper.held != tool:
        got = pickup(ctx, tool)
        if not got.success:
            result.reason = f"could not pick up {tool}: {got.reason}"
            return _done(result, started)
    ctx.robot.set_lift(TOOL_LIFT)
    ctx.robot.advance(0.5)
    tool_spec, obj_spec = ctx.scene.object(tool), ctx.scene.object(obj)
    half = (obj_spec.length / 2, obj_spec.width / 2)
    if primitives is None:
        trials = run_experiments(tool_spec, obj_spec, contacts(*half), seed=seed)
        primitives = learn_tool_primitives(trials)
    result.primitives = primitives
    state = averaged(ctx.robot)
    reached = object_region(ctx.scene, state, obj, effects)
    aim = object_region(ctx.scene, state, obj, effects, settle_m=SETTLE_M)
    by_name = {p.name: p.primitive for p in ctx.primitives}
    for _ in range(MAX_REPLANS + 1):
        state = averaged(ctx.robot)
        robot, now = pose_of(state, ctx.scene.robot.name), pose_of(state, obj)
        if aim(now):  # the effects hold, with room to spare
            break
        # The plan treats the tool as held straight ahead (``ideal``), with the
        # robot where that would put the tip that is observed; executing, the
        # controller steers the real tip (a grip is never quite straight).
        real = _held(state, ctx.scene.robot.name, tool, tool_spec.length, tool_spec.width)
        held = HeldTool(
            Displacement(math.hypot(real.tip.dx, real.tip.dy), 0.0, 0.0),
            tool_spec.length,
            tool_spec.width,
        )
        robot = held.robot_for_tip(real.tip_pose(robot))
        # The robot's body may drive off things lying flat, as goto's escapes do.
        flat = tuple(
            o.name
            for o in ctx.scene.objects
            if o.kind.movable and o.height <= LOW_OBJECT_M and o.name != tool
        )
        space = workspace(ctx.scene, state, ignore=(obj, *flat), footprint=FINGER_FOOTPRINT)
        # Held low, the tool shoves light things lying about aside: only fixed
        # obstacles stop it.
        movable = tuple(o.name for o in ctx.scene.objects if o.kind.movable)
        low = workspace(ctx.scene, state, ignore=movable, below=TOOL_LIFT + tool_spec.height)
        raised = workspace(ctx.scene, state, ignore=(obj,), above=CARRY_LIFT)
        try:
            plan = plan_tool_motion(
                robot,
                now,
                half,
                aim,
                held,
                ctx.primitives,
                primitives,
                space,
                low,
                raised,
                ctx.rng,
                config,
            )
        except (PlanningFailure, PlanningTimeout) as exc:
            result.reason = str(exc)
            break
        result.planning_s.append(plan.planning_s)
        if not _execute(ctx, plan.steps, obj, tool, real, held, by_name):
            result.replans += 1
    else:
        result.reason = f"the object is not there after {MAX_REPLANS} replans"
    # Reverse straight back, drawing the tool out of wherever it went; then judge
    # by where the object is: the effects hold, even if short of the margin, or not.
    back_up(ctx.robot, 0.6, name=ctx.scene.robot.name, tolerance_rad=0.3, timeout_s=8.0)
    result.success = reached(pose_of(averaged(ctx.robot), obj))
    if result.success:
        result.reason = ""
    elif not result.reason:
        result.reason = "the object did not reach the goal region"
    return _done(result, started)


def _held(
    state: PrimitiveState, robot_name: str, tool: str, length: float, width: float
) -> HeldTool:
    """The tool as it really sits in the gripper: its tip in the robot's frame."""
    robot = pose_of(state, robot_name)
    tip = tip_pose(pose_of(state, tool), robot, length)
    return HeldTool(relative(robot, tip), length, width)


def _execute(
    ctx: Context,
    steps: list[Step],
    obj: str,
    tool: str,
    real: HeldTool,
    ideal: HeldTool,
    by_name: dict[str, Primitive],
) -> bool:
    """Run the plan's steps; return False as soon as the world drifts from it.

    An approach lines up, then drives the tool's tip straight in along the
    planned line; a straight tool push carries on along that line; other
    steps run their primitive. Planned poses are of the ideal tool, so the
    robot is sent where the real tool's tip goes where the ideal one would.
    """
    line: Pose | None = None
    for index, step in enumerate(steps):
        if step.kind == "free":
            # A run of free steps is left to the goto behaviour, which replans
            # its own way to where the run ends (the tool carried high).
            if index + 1 < len(steps) and steps[index + 1].kind == "free":
                continue
            ctx.robot.set_lift(CARRY_LIFT)
            roomy = Context(
                ctx.robot,
                ctx.scene,
                ctx.primitives,
                ctx.rng,
                replace(ctx.config, rrt=RRTConfig(max_nodes=5_000, time_s=8.0)),
            )
            target = real.robot_for_tip(ideal.tip_pose(step.robot))
            # To the position; the approach turns the robot onto its line.
            moved = goto(roomy, PoseGoal(target[0], target[1], None, 0.1))
            if not moved.success:
                return False
            line = None
            continue
        if step.kind == "approach":
            assert step.via is not None
            line = ideal.tip_pose(step.via)
            start = real.robot_for_tip(line)
            steer_to(ctx.robot, start, tolerance_m=0.01, tolerance_rad=0.02, timeout_s=8.0)
            ctx.robot.set_lift(TOOL_LIFT)
            ctx.robot.advance(0.6)
            _tip_along(ctx, tool, real.length, line, math.dist(step.via[:2], step.robot[:2]))
        elif step.kind == "tool" and line is not None and by_name[step.primitive].omega == 0.0:
            prim = by_name[step.primitive]
            travel = prim.v * prim.duration * step.scale
            _tip_along(ctx, tool, real.length, line, travel, speed=abs(prim.v) / 2)
        else:
            run_primitive(ctx.robot, by_name[step.primitive or step.name])
            line = None
        state = averaged(ctx.robot)
        robot, now = pose_of(state, ctx.scene.robot.name), pose_of(state, obj)
        tip = tip_pose(pose_of(state, tool), robot, real.length)
        # With the tool at work, where its tip is matters, not where the robot is.
        if math.dist(tip[:2], ideal.tip_pose(step.robot)[:2]) > ROBOT_DRIFT_M:
            return False
        if math.dist(now[:2], step.object[:2]) > OBJECT_DRIFT_M:
            return False
    return True


def _tip_along(
    ctx: Context,
    tool: str,
    length: float,
    line: Pose,
    distance: float,
    speed: float = 0.12,
    control_dt: float = 0.05,
) -> None:
    """Drive the tool's tip ``distance`` further along ``line`` (a point and a heading),
    steering it onto the line: a small turn of the robot swings a long tool's tip a
    long way, so the tip is what is steered."""
    state = averaged(ctx.robot)
    robot = pose_of(state, ctx.scene.robot.name)
    c, s = math.cos(line[2]), math.sin(line[2])
    tip = tip_pose(pose_of(state, tool), robot, length)
    start = (tip[0] - line[0]) * c + (tip[1] - line[1]) * s
    waited, limit = 0.0, abs(distance) / speed + 3.0
    while waited < limit:
        state = averaged(ctx.robot)
        robot = pose_of(state, ctx.scene.robot.name)
        tip = tip_pose(pose_of(state, tool), robot, length)
        along = (tip[0] - line[0]) * c + (tip[1] - line[1]) * s
        if along - start >= distance:
            break
        lateral = -(tip[0] - line[0]) * s + (tip[1] - line[1]) * c
        turn = wrap(tip[2] - line[2])
        omega = max(-0.6, min(0.6, -2.0 * lateral - 1.5 * turn))
        ctx.robot.drive(speed, omega)
        ctx.robot.advance(control_dt)
        waited += control_dt
    ctx.robot.drive(0.0, 0.0)
    ctx.robot.advance(0.2)


def _done(result: AttemptResult, started: float) -> AttemptResult:
    result.wall_time_s = time.perf_counter() - started
    return result
