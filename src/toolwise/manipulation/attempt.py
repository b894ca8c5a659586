"""One attempt at a novel behaviour with a given tool: learn, plan, execute, replan.

This is the experiment the Generaliser runs many times: pick the tool up,
learn its primitives on the object (or take them as given), plan a tool
motion into the region where the behaviour's effects hold, and run it closed
loop. After every step the observed poses are compared with the plan's; when
they drift past a threshold the generator replans from what was observed.

When the tool is the object itself (a ramp: what the robot later climbs is
what it must first move), the robot holds nothing and pushes the object
with its open fingers, lowered to the floor; the "tip" is then the finger
tips, and the primitives are learned by pushing the object with them.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace
from typing import Generic, TypeVar

from toolwise.core.errors import PlanningFailure, PlanningTimeout
from toolwise.core.logic import Literal
from toolwise.core.primitive import PrimitiveState
from toolwise.executor.behaviours import LOW_OBJECT_M, Context, goto, pickup
from toolwise.executor.drive import averaged, back_up, pose_of, run_primitive, steer_to
from toolwise.executor.worldmodel import workspace
from toolwise.manipulation.experiments import (
    FINGER_TIP_X,
    TOOL_LIFT,
    experiment_contacts,
    held_end,
    run_experiments,
    tool_lift,
    tool_tip,
)
from toolwise.manipulation.learner import learn_tool_primitives
from toolwise.manipulation.steering import steered, tip_along
from toolwise.manipulation.working import held_tool
from toolwise.motion.approach import Step
from toolwise.motion.carrying import CarryPrimitive
from toolwise.motion.generator import GeneratorConfig, plan_tool_motion
from toolwise.motion.geometry import FINGER_FOOTPRINT
from toolwise.motion.holding import HeldTool
from toolwise.motion.primitives import Displacement, Pose, Primitive, relative, wrap
from toolwise.motion.pushes import straight_travel
from toolwise.motion.rrt import PoseGoal, RRTConfig
from toolwise.motion.tools import ToolPrimitive
from toolwise.perception.regions import object_region
from toolwise.world.objects import ObjectSpec
from toolwise.world.robot import FINGER_REACH, FINGER_Y

ROBOT_DRIFT_M = 0.06  # m off the planned tip position, the tool at work
OBJECT_DRIFT_M = 0.04  # m off the planned object pose
SETTLE_M = 0.08  # m past the edge of the goal region a plan aims for: room to grasp it
MAX_REPLANS = 20  # a long push drifts from its plan now and then: each drift is a replan
CARRY_LIFT = 0.1  # m: moving freely, the tool is carried over low things (as pickup carries)
UNMOVED_M = 0.02  # m: an object pushed less than this was never got at
DRAW_OUT_M = 0.6  # m the robot reverses straight back after a tool motion
# A held tool is put down where the robot then stands; after a pull it lies in line
# with the object, between them: its far end is left this far from the object, so
# that the robot, coming in to take the object, has room between them (a grasp
# 0.21 m off the object's centre, a pre-grasp pose 0.3 m back, the body 0.41 m behind).
CLEAR_OF_M = 0.95
BACK_STEP_M = 0.05  # m between the poses checked free, backing further
FINGER_TIP_HEIGHT = 0.03  # m the lowered fingers stand, pushing, for the obstacles they meet
# The open fingers as a tool: they reach FINGER_REACH ahead of the lift and
# span the gap between them (a square of that size, for the discs that cover it).
FINGERS = HeldTool(
    Displacement(FINGER_TIP_X, 0.0, 0.0), FINGER_REACH, min(FINGER_REACH, 2 * FINGER_Y)
)


P = TypeVar("P", ToolPrimitive, CarryPrimitive)


@dataclass
class AttemptResult(Generic[P]):
    """How an attempt went, with what it learned (its tool or carrying primitives)
    and what it took."""

    success: bool
    tool: str
    reason: str = ""
    used_tool: bool = False  # whether the tool was ever in use (held, or pushed)
    refused: bool = False  # the motion planner found no tool motion before any was made
    primitives: tuple[P, ...] = ()
    replans: int = 0
    planning_s: list[float] = field(default_factory=list)
    wall_time_s: float = 0.0

    def timed(self, started: float) -> AttemptResult[P]:
        """This result, with the wall time since ``started`` (a ``perf_counter``)."""
        self.wall_time_s = time.perf_counter() - started
        return self


def attempt(
    ctx: Context,
    tool: str,
    obj: str,
    effects: tuple[Literal, ...],
    primitives: tuple[ToolPrimitive, ...] | None = None,
    seed: int = 0,
    config: GeneratorConfig | None = None,
) -> AttemptResult[ToolPrimitive]:
    """Try to make ``effects`` true by moving ``obj`` with the held ``tool``
    (or, when ``tool`` is ``obj``, with the robot's own fingers)."""
    started = time.perf_counter()
    config = config or GeneratorConfig()
    result: AttemptResult[ToolPrimitive] = AttemptResult(False, tool)
    pushing = tool == obj  # nothing is held: the robot moves the object itself
    if pushing and ctx.robot.observe().gripper.held is not None:
        result.reason = "the robot must have its gripper free to push with its fingers"
        return result.timed(started)
    if not pushing and ctx.robot.observe().gripper.held != tool:
        got = pickup(ctx, tool)
        if not got.success:
            result.reason = f"could not pick up {tool}: {got.reason}"
            return result.timed(started)
    result.used_tool = True
    ctx.robot.set_lift(0.0 if pushing else tool_lift(ctx.scene.object(tool)))
    ctx.robot.advance(0.5)
    obj_spec = ctx.scene.object(obj)
    tool_spec = None if pushing else ctx.scene.object(tool)
    half = (obj_spec.length / 2, obj_spec.width / 2)
    if primitives is None:
        trials = run_experiments(
            tool_spec, obj_spec, experiment_contacts(tool_spec, obj_spec), seed=seed
        )
        primitives = learn_tool_primitives(trials)
    result.primitives = primitives
    state = averaged(ctx.robot)
    began = pose_of(state, obj)
    reached = object_region(ctx.scene, state, obj, effects)
    # A held tool's object is left with room to spare, to be picked up; a pushed
    # one (a ramp against a platform) is where it must be as soon as it is there.
    aim = reached if pushing else object_region(ctx.scene, state, obj, effects, settle_m=SETTLE_M)
    by_name = {p.name: p.primitive for p in ctx.primitives}
    learned = {p.name: p for p in primitives}
    swung: list[float] = []  # the turn of each swinging approach made, undone at the end
    for _ in range(MAX_REPLANS + 1):
        state = averaged(ctx.robot)
        robot, now = pose_of(state, ctx.scene.robot.name), pose_of(state, obj)
        if aim(now):  # the effects hold, with room to spare
            break
        # The plan treats the tool as held straight ahead (``ideal``), with the
        # robot where that would put the tip that is observed; executing, the
        # controller steers the real tip (a grip is never quite straight).
        real = _held(state, ctx.scene.robot.name, tool_spec)
        held = real.straight()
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
        low = workspace(ctx.scene, state, ignore=movable, below=_top(tool_spec))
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
            result.refused = not result.planning_s  # nothing was tried with the tool
            break
        result.planning_s.append(plan.planning_s)
        if not _execute(ctx, plan.steps, obj, tool_spec, real, held, by_name, learned, swung):
            result.replans += 1
    else:
        result.reason = f"the object is not there after {MAX_REPLANS} replans"
    # Reverse straight back, drawing the tool out of wherever it went (a tool that
    # swung in behind the object first swings back off it); then judge by where
    # the object is: the effects hold, even if short of the margin, or not.
    if swung:
        _turn_by(ctx, swung[-1])
    back_up(ctx.robot, DRAW_OUT_M, name=ctx.scene.robot.name, tolerance_rad=0.3, timeout_s=8.0)
    drawn = averaged(ctx.robot)
    if not pushing and _came_toward(
        began, pose_of(drawn, obj), pose_of(drawn, ctx.scene.robot.name)
    ):
        _clear_of(ctx, drawn, tool_spec, obj)
    ended = pose_of(averaged(ctx.robot), obj)
    result.success = reached(ended)
    if pushing and not result.success and math.dist(began[:2], ended[:2]) < UNMOVED_M:
        # Pushed with the fingers, the tool is in use only once it moves.
        result.used_tool = False
    if result.success:
        result.reason = ""
    elif not result.reason:
        result.reason = "the object did not reach the goal region"
    return result.timed(started)


def _held(state: PrimitiveState, robot_name: str, tool: ObjectSpec | None) -> HeldTool:
    """The tool as it really sits in the gripper: its tip in the robot's frame (with
    no tool, the fingers)."""
    if tool is None:
        return FINGERS
    robot = pose_of(state, robot_name)
    tip, far_is_plus_x = held_end(state, robot, tool)
    return held_tool(tool, relative(robot, tip), far_is_plus_x)


def _top(tool: ObjectSpec | None) -> float:
    """How high the pushing tool reaches, held to work (the fingers, lowered, as high
    as a tool held low)."""
    return (TOOL_LIFT if tool is None else tool_lift(tool)) + _height(tool)


def _height(tool: ObjectSpec | None) -> float:
    """How high the pushing tool stands: the fingers' tips are lowered to the floor."""
    return FINGER_TIP_HEIGHT if tool is None else tool.height


def _execute(
    ctx: Context,
    steps: list[Step],
    obj: str,
    tool: ObjectSpec | None,
    real: HeldTool,
    ideal: HeldTool,
    by_name: dict[str, Primitive],
    learned: dict[str, ToolPrimitive],
    swung: list[float],
) -> bool:
    """Run the plan's steps; return False as soon as the world drifts from it.

    An approach lines up, then drives the tool's tip straight in along the
    planned line (and a swinging one turns on the spot at the end of it, its
    turn added to ``swung``); a straight tool push carries on along that
    line; other steps run their primitive. Planned poses are of the ideal tool, so the
    robot is sent where the real tool's tip goes where the ideal one would.
    """
    line: Pose | None = None
    for index, step in enumerate(steps):
        if step.kind == "free":
            # A run of free steps is left to the goto behaviour, which replans
            # its own way to where the run ends (the tool carried high).
            if index + 1 < len(steps) and steps[index + 1].kind == "free":
                continue
            ctx.robot.set_lift(CARRY_LIFT if tool is not None else 0.0)
            roomy = Context(
                ctx.robot,
                ctx.scene,
                ctx.primitives,
                ctx.rng,
                replace(ctx.config, rrt=RRTConfig(max_nodes=5_000)),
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
            ctx.robot.set_lift(tool_lift(tool))
            ctx.robot.advance(0.6)
            end = step.robot if step.swing is None else step.swing
            # A swing's line passes close beside the object: held to it without
            # the steering's steady offset.
            steady = SWING_INTEGRAL_GAIN if step.swing is not None else 0.0
            _tip_along(ctx, tool, line, math.dist(step.via[:2], end[:2]), integral_gain=steady)
            if step.swing is not None:
                # A long tool springs back in the grip as the robot stops: on to the
                # line's end, the spring allowed for, before it turns.
                for _ in range(SPRING_TRIES):
                    short = _short_of(ctx, tool, line, ideal.tip_pose(end))
                    if short < SPRING_TOLERANCE_M:
                        break
                    _tip_along(ctx, tool, line, short + SPRING_M, integral_gain=steady)
                _swing_tip(ctx, tool, ideal.tip_pose(step.robot))
                swung.append(wrap(step.swing[2] - step.robot[2]))
                line = None
        elif step.kind == "tool" and steered(by_name[step.primitive]):
            prim = by_name[step.primitive]
            if line is None:
                # A plan made at the contact (a replan part-way through a push)
                # pushes on along the line from where the tip is, at the planned heading.
                state = averaged(ctx.robot)
                tip = tool_tip(state, pose_of(state, ctx.scene.robot.name), tool)
                line = (tip[0], tip[1], ideal.tip_pose(step.robot)[2])
            travel = straight_travel(learned[step.name]) * step.scale
            _tip_along(ctx, tool, line, travel, speed=abs(prim.v) / 2)
        else:
            run_primitive(ctx.robot, by_name[step.primitive or step.name])
            line = None
        state = averaged(ctx.robot)
        robot, now = pose_of(state, ctx.scene.robot.name), pose_of(state, obj)
        tip = tool_tip(state, robot, tool)
        # With the tool at work, where its tip is matters, not where the robot is.
        if math.dist(tip[:2], ideal.tip_pose(step.robot)[:2]) > ROBOT_DRIFT_M:
            return False
        if math.dist(now[:2], step.object[:2]) > OBJECT_DRIFT_M:
            return False
    return True


SPRING_M = 0.01  # m a long tool's tip settles back in the grip as the robot stops
SPRING_TOLERANCE_M = 0.005  # m short of a swing's line end that is near enough
SPRING_TRIES = 3
SWING_INTEGRAL_GAIN = 3.0  # rad/s per m s off a swing's line in (see steering.tip_along)
SWING_GAIN = 4.0  # rad/s of turn per m the tip is off to one side of where it should be
SWING_MAX_RAD_S = 0.4
SWING_TOLERANCE_M = 0.004
SWING_SETTLED_M = 0.01  # m off the target, once settled, that a swing leaves as it is
SWING_TRIES = 3


def _swing_tip(ctx: Context, tool: ObjectSpec | None, target: Pose, timeout_s: float = 6.0) -> None:
    """Turn on the spot until the tool's tip is across from ``target`` (to within
    ``SWING_TOLERANCE_M`` as the robot sees it), or stops coming nearer.

    A long tool turned briskly springs back a few centimetres once the robot
    stops, so the swing is judged after it settles, and made again (at most
    ``SWING_TRIES`` times) while the tip is still short of the target.
    """
    for _ in range(SWING_TRIES):
        _swing_once(ctx, tool, target, timeout_s)
        if abs(_across(ctx, tool, target)) < SWING_SETTLED_M:
            break


def _across(ctx: Context, tool: ObjectSpec | None, target: Pose) -> float:
    """How far the tool's tip is to one side of ``target``, across the robot's heading."""
    state = averaged(ctx.robot)
    robot = pose_of(state, ctx.scene.robot.name)
    return relative(robot, target).dy - relative(robot, tool_tip(state, robot, tool)).dy


def _swing_once(ctx: Context, tool: ObjectSpec | None, target: Pose, timeout_s: float) -> None:
    waited, best, stalled = 0.0, math.inf, 0
    while waited < timeout_s and stalled < 10:
        off = _across(ctx, tool, target)
        if abs(off) < SWING_TOLERANCE_M:
            break
        best, stalled = (abs(off), 0) if abs(off) < best - 1e-3 else (best, stalled + 1)
        omega = max(-SWING_MAX_RAD_S, min(SWING_MAX_RAD_S, SWING_GAIN * off))
        ctx.robot.drive(0.0, omega)
        ctx.robot.advance(0.05)
        waited += 0.05
    ctx.robot.drive(0.0, 0.0)
    ctx.robot.advance(0.3)


def _short_of(ctx: Context, tool: ObjectSpec | None, line: Pose, end: Pose) -> float:
    """How far along ``line`` the tool's tip is short of ``end`` (0 if it is past)."""
    state = averaged(ctx.robot)
    tip = tool_tip(state, pose_of(state, ctx.scene.robot.name), tool)
    c, s = math.cos(line[2]), math.sin(line[2])
    return max(0.0, (end[0] - tip[0]) * c + (end[1] - tip[1]) * s)


def _came_toward(began: Pose, ended: Pose, robot: Pose) -> bool:
    """Whether the object moved back toward the robot, along the robot's heading as
    it backs away (a pull): the tool then lies between them. A push leaves the object
    beyond the tool, and often beyond what it went through."""
    c, s = math.cos(robot[2]), math.sin(robot[2])
    return (ended[0] - began[0]) * c + (ended[1] - began[1]) * s < 0.0


def _clear_of(ctx: Context, state: PrimitiveState, tool: ObjectSpec | None, obj: str) -> None:
    """Reverse further from where ``state`` has the robot, while the way behind is
    free, until the held tool's far end is ``CLEAR_OF_M`` from ``obj``: a tool
    dropped nearer lies where the robot must stand to take the object, and gets
    dragged along as it comes in."""
    robot = pose_of(state, ctx.scene.robot.name)
    short = CLEAR_OF_M - math.dist(tool_tip(state, robot, tool)[:2], pose_of(state, obj)[:2])
    space = workspace(ctx.scene, state)
    x, y, th = robot
    back = 0.0
    while back < short:
        step = back + BACK_STEP_M
        if not space.clearance_ok(x - step * math.cos(th), y - step * math.sin(th), th):
            break
        back = step
    if back > 0.0:
        back_up(ctx.robot, back, name=ctx.scene.robot.name, tolerance_rad=0.3, timeout_s=8.0)


def _turn_by(ctx: Context, angle: float) -> None:
    """Turn on the spot by ``angle`` from the robot's heading now."""
    x, y, th = pose_of(averaged(ctx.robot), ctx.scene.robot.name)
    steer_to(ctx.robot, (x, y, wrap(th + angle)), tolerance_m=0.05, timeout_s=4.0)


def _tip_along(
    ctx: Context,
    tool: ObjectSpec | None,
    line: Pose,
    distance: float,
    speed: float = 0.12,
    integral_gain: float = 0.0,
) -> None:
    """Drive the tool's tip ``distance`` further along ``line``, steering it onto it."""
    name = ctx.scene.robot.name

    def tip(state: PrimitiveState) -> Pose:
        return tool_tip(state, pose_of(state, name), tool)

    tip_along(ctx.robot, tip, line, distance, speed, integral_gain=integral_gain)
