"""Contact experiments: put the held tool against the object, run a primitive, measure.

The experiments run in a free-space copy of the scene: the robot, the tool
in its gripper, and the object, nothing else, so that a tube or a wall does
not get in the way. One simulator is built per (tool, object); every trial
starts from the same snapshot, with the object placed at the contact (with a
few millimetres of seeded jitter, which is where the spread comes from).
A straight forward primitive is run as the attempt runs it, its tip steered
along its line (:mod:`.steering`); the others run open loop.

A tool works with its tip and with any other working point its shape gives
it (:mod:`.working`): at the inside of a hook's tip the object is put beside
the handle, behind the tip, and a reverse primitive pulls it.

With no tool (``tool=None``) the robot pushes with its own open fingers,
lowered to the floor: the tip is then the finger tips, ``FINGER_TIP_X`` ahead
of the robot, and the experiments learn how the robot moves the object
itself (a ramp, pushed by the lugs at its toe).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace

import numpy as np

from toolwise.core.primitive import PrimitiveState
from toolwise.executor.drive import pose_of, run_primitive
from toolwise.manipulation.steering import steered, tip_along
from toolwise.manipulation.working import tool_contacts, working_points
from toolwise.motion.primitives import (
    ROBOT_PRIMITIVES,
    Displacement,
    Pose,
    Primitive,
    compose,
    relative,
)
from toolwise.motion.tools import Contact
from toolwise.world.objects import ObjectSpec
from toolwise.world.robot import FINGER_REACH, GRIPPER_X, RobotSpec
from toolwise.world.scene import SceneSpec
from toolwise.world.sim import Simulator

TOOL_LIFT = 0.01  # m: the tool is held low, as for pushing along the floor, its tip clear of it
STANDING_OUT_LIFT = 0.03  # m: held low, a part beside the handle rolls it and drags
GRIP_DEPTH = 0.05  # m of the tool's rear end between the fingers
GAP = 0.004  # m between the tool's tip and the face at the start
JITTER_M = 0.003  # m of seeded jitter of the object's start, along and across the face
JITTER_RAD = 0.02
FAR = 3.0  # m ahead where the object waits while the tool is grasped
FINGER_TIP_X = GRIPPER_X + FINGER_REACH  # m ahead of the robot: the tips of its fingers


class ExperimentError(RuntimeError):
    """The experiment could not be set up (the tool would not stay in the gripper)."""


@dataclass(frozen=True, slots=True)
class Trial:
    """One robot primitive run at one contact, and what the tool and object did."""

    contact: Contact
    primitive: str
    tool: Displacement  # of the tip, in the contact frame at the start
    object: Displacement  # of the object's centre, in the contact frame at the start
    contact_in_robot: Pose  # the contact frame at the start, in the robot's frame


def tool_scene(tool: ObjectSpec | None, obj: ObjectSpec, name: str = "robot") -> SceneSpec:
    """Return the free-space scene: the robot with ``tool`` ahead in its gripper (or
    nothing in it), and ``obj``."""
    length = 0.0 if tool is None else tool.length
    reach = FAR + length + max(obj.length, obj.width)
    away = replace(obj, x=reach, y=0.0, yaw=0.0, on=None, z=0.0)
    if tool is None:
        return SceneSpec("experiment", (away,), RobotSpec(name), arena=reach + 2.0)
    rear = GRIPPER_X + GRIP_DEPTH
    held = replace(tool, x=rear + tool.length / 2, y=0.0, yaw=0.0, on=None, z=0.0)
    return SceneSpec("experiment", (held, away), RobotSpec(name), arena=reach + 2.0)


def finger_tip(robot: Pose) -> Pose:
    """Return the pose of the robot's finger tips, heading along the robot."""
    return compose(robot, Displacement(FINGER_TIP_X, 0.0, 0.0))


def tool_tip(state: PrimitiveState, robot: Pose, tool: ObjectSpec | None) -> Pose:
    """Return the pushing tip: the held tool's far end, or the finger tips with no tool."""
    if tool is None:
        return finger_tip(robot)
    return tip_pose(pose_of(state, tool.name), robot, tool.length)


def tool_lift(tool: ObjectSpec | None) -> float:
    """How high the gripper holds ``tool`` to work with it: low (``TOOL_LIFT``), or
    higher where a part stands out beside the handle (``STANDING_OUT_LIFT``): its
    weight rolls the tool in the grip, and held low it drags on the floor."""
    if tool is None:
        return 0.0
    return STANDING_OUT_LIFT if working_points(tool) else TOOL_LIFT


def working_pose(
    state: PrimitiveState, robot: Pose, tool: ObjectSpec | None, point: int = 0
) -> Pose:
    """Return working point ``point`` of the held tool (:mod:`.working`), heading the
    way it pushes: the tip (0), or the inside of a part standing out beside the
    handle (a hook's tip), heading back toward the robot."""
    if point == 0:
        return tool_tip(state, robot, tool)
    assert tool is not None, "the fingers have one working point"
    tip, far_is_plus_x = held_end(state, robot, tool)
    return compose(tip, working_points(tool, far_is_plus_x)[point - 1])


def held_end(state: PrimitiveState, robot: Pose, tool: ObjectSpec) -> tuple[Pose, bool]:
    """The held tool's far end (:func:`tip_pose`), and whether it is the tool's +x end."""
    at = pose_of(state, tool.name)
    tip = tip_pose(at, robot, tool.length)
    return tip, math.cos(at[2] - tip[2]) > 0


def experiment_contacts(tool: ObjectSpec | None, obj: ObjectSpec) -> list[Contact]:
    """The contacts the experiments try: at the tip, and at any other working point
    the tool has, those that leave the object clear of the tool."""
    return tool_contacts(tool, obj, GAP, JITTER_M)


def tip_pose(state_pose: Pose, robot: Pose, length: float) -> Pose:
    """Return the tool's far end and the heading from its near end to it."""
    x, y, yaw = state_pose
    ends = [
        (x + sign * math.cos(yaw) * length / 2, y + sign * math.sin(yaw) * length / 2)
        for sign in (1.0, -1.0)
    ]
    far = max(ends, key=lambda e: math.hypot(e[0] - robot[0], e[1] - robot[1]))
    return (far[0], far[1], math.atan2(far[1] - y, far[0] - x))


def run_experiments(
    tool: ObjectSpec | None,
    obj: ObjectSpec,
    to_try: Iterable[Contact],
    primitives: tuple[Primitive, ...] = ROBOT_PRIMITIVES,
    repeats: int = 3,
    seed: int = 0,
    progress: Callable[[int, int], None] | None = None,
) -> list[Trial]:
    """Run every primitive ``repeats`` times at every contact; return the trials.

    With ``tool=None`` the robot pushes with its open fingers, lowered.
    """
    rng = np.random.default_rng(seed)
    scene = tool_scene(tool, obj)
    sim = Simulator(scene)
    sim.set_lift(0.0)
    if tool is not None:
        sim.set_gripper(closed=True)
        sim.advance(0.5)
        if sim.observe().gripper.held != tool.name:
            raise ExperimentError(f"{tool.name} does not stay in the gripper")
        sim.set_lift(tool_lift(tool))
    sim.advance(0.5)
    base = sim.snapshot()
    contacts = list(to_try)
    total, done = len(contacts) * len(primitives) * repeats, 0
    trials = []
    for contact in contacts:
        for primitive in primitives:
            for _ in range(repeats):
                sim.restore(base)
                trials.append(_trial(sim, scene, tool, obj, contact, primitive, rng))
                done += 1
                if progress is not None:
                    progress(done, total)
    return trials


def _trial(
    sim: Simulator,
    scene: SceneSpec,
    tool: ObjectSpec | None,
    obj: ObjectSpec,
    contact: Contact,
    primitive: Primitive,
    rng: np.random.Generator,
) -> Trial:
    state = sim.observe()
    robot = pose_of(state, scene.robot.name)
    tip = working_pose(state, robot, tool, contact.point)
    heading = tip[2] - contact.angle
    jitter_along, jitter_across = rng.uniform(-JITTER_M, JITTER_M, 2)
    ahead = GAP + jitter_across
    frame = (
        tip[0] + ahead * math.cos(tip[2]) - jitter_along * math.sin(heading),
        tip[1] + ahead * math.sin(tip[2]) + jitter_along * math.cos(heading),
        heading + float(rng.uniform(-JITTER_RAD, JITTER_RAD)),
    )
    start = contact.object_pose(frame, obj.length / 2, obj.width / 2)
    sim.place(obj.name, *start, z=0.0)
    begin = sim.observe()
    obj_start = pose_of(begin, obj.name)
    tip_start = working_pose(begin, robot, tool, contact.point)
    if steered(primitive):
        # A straight push is steered along its line, as the attempt carries it out.
        name = scene.robot.name
        end = tip_along(
            sim,
            lambda st: tool_tip(st, pose_of(st, name), tool),
            tool_tip(begin, robot, tool),  # the tip is steered, whichever point works
            primitive.v * primitive.duration,
            speed=primitive.v / 2,
        )
    else:
        end = run_primitive(sim, primitive)
    robot_end = pose_of(end, scene.robot.name)
    tip_end = working_pose(end, robot_end, tool, contact.point)
    return Trial(
        contact,
        primitive.name,
        _change(frame, tip_start, tip_end),
        _change(frame, obj_start, pose_of(end, obj.name)),
        _as_pose(relative(robot, frame)),
    )


def _change(frame: Pose, start: Pose, end: Pose) -> Displacement:
    a, b = relative(frame, start), relative(frame, end)
    return Displacement(b.dx - a.dx, b.dy - a.dy, math.remainder(b.dtheta - a.dtheta, 2 * math.pi))


def _as_pose(d: Displacement) -> Pose:
    return (d.dx, d.dy, d.dtheta)
