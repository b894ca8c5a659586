"""Approaches to a tool primitive's contact: the tool-use Motion Generator's approach edges.

An approach drives straight in along the tool's axis until its working point
is at the contact of a learned tool primitive (:mod:`.generator` plans the
pushes from there). The tool may pass where the robot's body cannot, into a
tube, but it must fit.

A working point that pushes back toward the robot (the inside of a hook's
tip) cannot be driven straight onto its contact: the tip would sweep through
the object on the way. Its approach *swings*: it drives in along a line
turned a little off the contact's, the whole tool clear beside the object,
then turns on the spot until the point is behind the object, at its face.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from toolwise.core.errors import PlanningFailure, PlanningTimeout
from toolwise.motion.escape import escape_route, uniform_sampler
from toolwise.motion.freepath import free_path
from toolwise.motion.geometry import Footprint, Workspace
from toolwise.motion.holding import GAP, AvoidingObject, Both, HeldTool, clear_of_object
from toolwise.motion.primitives import CalibratedPrimitive, Displacement, Pose, compose, wrap
from toolwise.motion.pushes import SCALES, robot_move, scaled, scaled_apply, straight_travel
from toolwise.motion.tools import ToolPrimitive

if TYPE_CHECKING:
    from toolwise.motion.generator import GeneratorConfig

APPROACH_BACK = 0.3  # m of straight line before the tip comes near anything (room to steer it)
NARROW_M = 0.12  # m: the tip this near a low obstacle is in a narrow place
MAX_BACK = 1.5  # m: the longest approach
LINE_STEP_M = 0.04  # m between the poses checked along an approach
ON_LINE_M = 0.02  # m off an approach line (or past its contact) a robot may be to drive on
CONTACT_TOLERANCE_M = 0.03  # m off a contact that still counts as at it
CONTACT_TOLERANCE_RAD = 0.65  # a pushed box turns; the tip is still on its face
SLANTS = (0.0, 0.15, -0.15, 0.3, -0.3, 0.45, -0.45, 0.6, -0.6)  # rad off square, tried in turn
SWINGS = tuple(s * k * 0.04 for k in range(1, 9) for s in (1.0, -1.0))  # rad, smallest first
SWING_STEP_RAD = 0.02  # between the poses checked along a swing
SLIDE_STEP_M = 0.005  # between the places along an inside face tried for its contact
SWING_PAST_M = 0.03  # m past the contact (away from the face) that a swing turns at
# m a swing's line in keeps off the object: steering a long tool's tip along a line
# leaves it a centimetre or two to one side (measured on hooks), and a tool that
# brushes the object going in shoves it deeper, or turns it.
SWING_CLEAR_M = 0.015


@dataclass(frozen=True, slots=True)
class LineUp:
    """An approach: the line-up pose it starts at and the contact it ends at."""

    start: Pose  # where the approach starts, tool pointing at the contact
    contact: Pose  # where it ends, the working point at the face
    tool: ToolPrimitive
    swing: Pose | None = None  # where the line ends, to turn on the spot to the contact


@dataclass(frozen=True, slots=True)
class Step:
    """One edge of a tool-use plan, with the poses it should end at."""

    kind: str  # "free", "approach" or "tool"
    name: str  # the robot primitive, or the tool primitive's name
    robot: Pose
    object: Pose
    via: Pose | None = None  # an approach's line-up pose, before it drives straight in
    primitive: str = ""  # the robot primitive a tool edge runs
    scale: float = 1.0  # of the primitive's duration: a last push may be cut short
    swing: Pose | None = None  # a swinging approach's end of line, before it turns


def approach_step(lineup: LineUp, obj: Pose, via: Pose) -> Step:
    """The plan's edge for ``lineup``, started from ``via`` (on its line)."""
    return Step("approach", lineup.tool.name, lineup.contact, obj, via, swing=lineup.swing)


@dataclass
class ApproachCounts:
    """How the approaches tried went, for the reason a plan fails."""

    tried: int = 0
    free: int = 0
    tool_blocked: int = 0  # approaches the tool itself does not fit
    body_blocked: int = 0  # approaches that run the robot's body into something


def lineups(
    obj: Pose,
    half: tuple[float, float],
    held: HeldTool,
    tools: Sequence[ToolPrimitive],
    with_tool: Both,
    counts: ApproachCounts,
) -> list[LineUp]:
    """Return the approaches to the tool primitives' contacts that are free of collision.

    An approach drives straight in along the tool's axis until the tip is at
    the face: the tool may pass where the robot's body cannot (into a tube),
    but it must fit. It starts ``APPROACH_BACK`` beyond the last point where
    the tip is within ``NARROW_M`` of a low obstacle, so that the executor
    has room to steer the tip onto the line before it matters, and as far
    beyond the last point where the tool, carried high to the start, could
    not be lowered clear of every static obstacle: out of a wide tube's
    mouth, not onto its roof.
    """
    out = []
    ways = _Ways(
        obj,
        half,
        held,
        with_tool,
        with_tool.tool.with_footprint(Footprint(((held.tip.dx, held.tip.dy, NARROW_M),))),
        with_tool.body.with_footprint(with_tool.tool.footprint),
        np.arange(0.0, MAX_BACK + 1e-9, LINE_STEP_M),
    )
    for tool in tools:
        frame = tool.contact.frame(obj, *half)
        counts.tried += 1
        # Square to the face first; a turned object (a box that twisted in a
        # tube) is met at a slant when square is blocked.
        for slant in SLANTS:
            found = _lineup(ways, tool, frame, slant)
            if isinstance(found, LineUp):
                counts.free += 1
                out.append(found)
                break
            if slant == 0.0 and found == "tool":
                counts.tool_blocked += 1
            elif slant == 0.0 and found == "body":
                counts.body_blocked += 1
    return out


@dataclass(frozen=True)
class _Ways:
    """What every approach to one object is checked against."""

    obj: Pose
    half: tuple[float, float]
    held: HeldTool
    with_tool: Both
    narrow: Workspace  # the tip's neighbourhood against the low obstacles
    lowering: Workspace  # the tool against every static obstacle
    backs: np.ndarray  # m back from a line's end, at each pose checked along it


def _lineup(ways: _Ways, tool: ToolPrimitive, frame: Pose, slant: float) -> LineUp | str:
    """The approach to one contact at one slant, or what blocks it ("tool", "body", ...).

    The tip is driven straight onto its contact. Another working point, where
    the straight line would take the tool through the object, swings onto it
    (the smallest of ``SWINGS`` that is free)."""
    held, point = ways.held, tool.contact.point
    heading = wrap(tool.contact.tool_heading(frame) + slant)
    at = (frame[0] - GAP * math.cos(heading), frame[1] - GAP * math.sin(heading), heading)
    if point == 0:
        return _line(ways, tool, held.robot_for_tip(at))
    # An inside face catches the object anywhere along it: slid along the face,
    # the point finds room beside a wall that the learned contact leaves none.
    found: LineUp | str = "tool"
    c, s = math.cos(heading), math.sin(heading)
    for slide in _slides(held.reach(point)):
        slid = (at[0] - slide * s, at[1] + slide * c, heading)
        found = _swung(ways, tool, held.robot_for_point(slid, point))
        if isinstance(found, LineUp):
            return found
    return found


def _slides(reach: float) -> list[float]:
    """Places along an inside face either side of its middle, out to its ends, nearest
    the middle first."""
    steps = int(reach / SLIDE_STEP_M)
    out = {0.0, reach, -reach} | {k * SLIDE_STEP_M for k in range(-steps, steps + 1)}
    return sorted(out, key=lambda v: (abs(v), v))


def _swung(ways: _Ways, tool: ToolPrimitive, contact: Pose) -> LineUp | str:
    """The approach to ``contact`` straight in, or where that takes the tool through
    the object, swinging onto it; or what blocks it."""
    if not bool(ways.with_tool.valid(np.array([contact])).all()):
        return "tool"
    found = _line(ways, tool, contact)
    if found != "object":
        return found
    # The turn is made a little past the contact, so that the point comes round
    # clear of the object's face even where the robot stops short of its line's
    # end; as far past as there is room for, behind the object.
    push = ways.held.pushes(contact, tool.contact.point)
    for past in (SWING_PAST_M, SWING_PAST_M / 2, 0.0):
        deep = (contact[0] - past * math.cos(push), contact[1] - past * math.sin(push), contact[2])
        swung = _swing_from(ways, tool, contact, deep)
        if swung is not None:
            return swung
    return found


def _swing_from(ways: _Ways, tool: ToolPrimitive, contact: Pose, deep: Pose) -> LineUp | None:
    """The smallest swing onto ``contact`` that turns at ``deep`` and whose line in is
    free, or None."""
    for swing in SWINGS:
        turned = (deep[0], deep[1], wrap(contact[2] + swing))
        steps = max(2, int(math.ceil(abs(swing) / SWING_STEP_RAD)))
        turn = np.array(
            [(deep[0], deep[1], turned[2] - swing * k / steps) for k in range(steps + 1)]
        )
        if not (
            bool(ways.with_tool.valid(turn).all())
            and bool(clear_of_object(turn, ways.obj, ways.half, ways.held).all())
        ):
            continue
        lined = _line(ways, tool, turned, from_end=True)
        if isinstance(lined, LineUp):
            return LineUp(lined.start, contact, tool, turned)
    return None


def _line(ways: _Ways, tool: ToolPrimitive, end: Pose, from_end: bool = False) -> LineUp | str:
    """The straight line in to ``end``, or what blocks it. The pose at the end is
    the contact, and may touch the object, unless ``from_end`` (a swing's start)."""
    backs = ways.backs
    c, s = math.cos(end[2]), math.sin(end[2])
    line = np.stack(
        [end[0] - backs * c, end[1] - backs * s, np.full(backs.shape, end[2])],
        axis=1,
    )
    # Room to steer the tip onto the line before it comes near anything low, or
    # anything it could not be lowered clear of, carried high to the line's start.
    tight = np.nonzero(~ways.narrow.valid(line) | ~ways.lowering.valid(line))[0]
    back = (backs[tight[-1]] if len(tight) else 0.0) + APPROACH_BACK
    if back > MAX_BACK:
        return "long"
    used = line[: _at(back) + 1]
    if not bool(ways.with_tool.tool.valid(used).all()):
        return "tool"
    if not bool(ways.with_tool.body.valid(used).all()):
        return "body"
    # A swing's line passes beside the object, with room for the steering's error.
    half = (ways.half[0] + SWING_CLEAR_M, ways.half[1] + SWING_CLEAR_M) if from_end else ways.half
    if not bool(clear_of_object(used if from_end else used[1:], ways.obj, half, ways.held).all()):
        return "object"
    return LineUp((float(used[-1][0]), float(used[-1][1]), end[2]), end, tool)


def _at(back: float) -> int:
    """The index along a line of the pose ``back`` metres from its end."""
    return int(round(back / LINE_STEP_M))


def on_line(robot: Pose, lineup: LineUp) -> bool:
    """Whether the robot is already on the approach line, heading along it, and not
    yet past the contact (a tool that slid by the object must be drawn back first)."""
    c, s = math.cos(lineup.start[2]), math.sin(lineup.start[2])
    dx, dy = robot[0] - lineup.start[0], robot[1] - lineup.start[1]
    along, across = c * dx + s * dy, -s * dx + c * dy
    end = lineup.contact if lineup.swing is None else lineup.swing
    contact = c * (end[0] - lineup.start[0]) + s * (end[1] - lineup.start[1])
    turn = abs(wrap(robot[2] - lineup.start[2]))
    return 0.0 <= along <= contact + ON_LINE_M and abs(across) < ON_LINE_M and turn < 0.1


def at_contact(
    robot: Pose, obj: Pose, tool: ToolPrimitive, held: HeldTool, half: tuple[float, float]
) -> bool:
    """Whether the tool's working point is at ``tool``'s contact with the object
    (within tolerance).

    After a push the point may have drifted a little off the face; what matters
    is that it is still against the same face, at about the same offset and angle.
    """
    frame = tool.contact.frame(obj, *half)
    tip = held.point_pose(robot, tool.contact.point)
    c, s = math.cos(frame[2]), math.sin(frame[2])
    dx, dy = tip[0] - frame[0], tip[1] - frame[1]
    along, across = c * dx + s * dy, -s * dx + c * dy
    angle = wrap(tip[2] - frame[2] - tool.contact.angle)
    return (
        -0.06 < along < CONTACT_TOLERANCE_M
        and abs(across) < CONTACT_TOLERANCE_M + held.reach(tool.contact.point)
        and abs(angle) < CONTACT_TOLERANCE_RAD
    )


def push_once(
    robot: Pose,
    obj: Pose,
    tool: ToolPrimitive,
    held: HeldTool,
    half: tuple[float, float],
    straight: frozenset[str],
    with_tool: Both,
    obj_space: Workspace,
    accept: Callable[[Pose], bool] = lambda _: True,
) -> tuple[Pose, Pose, float] | None:
    """One push with ``tool`` from a contact: the robot's and the object's poses after
    it, at the largest of ``SCALES`` at which neither collides and the object's pose
    is one to ``accept``, and that scale; or None when there is none.

    A straight push is executed with the tool's tip steered along its line, so the
    robot is modelled as going straight along its heading (:func:`straight_travel`;
    back, for a pull with an inside face); other primitives move it by their
    measured mean.
    """
    pushes = held.pushes(robot, tool.contact.point)
    if tool.primitive not in straight:
        move = robot_move(tool, robot, obj, held, half)
    elif tool.contact.point == 0:
        move = Displacement(straight_travel(tool), 0.0, 0.0)
    else:
        back = wrap(pushes - robot[2])
        travel = straight_travel(tool)
        move = Displacement(travel * math.cos(back), travel * math.sin(back), 0.0)
    for scale in SCALES:
        moved_robot = compose(robot, scaled(move, scale))
        moved_obj = scaled_apply(tool, obj, scale, pushes)
        if (
            accept(moved_obj)
            and with_tool.clearance_ok(*moved_robot)
            and obj_space.clearance_ok(*moved_obj)
        ):
            return moved_robot, moved_obj, scale
    return None


def free_route(
    robot: Pose,
    obj: Pose,
    half: tuple[float, float],
    lineup: LineUp,
    carrying: Both,
    free: Sequence[CalibratedPrimitive],
    rng: np.random.Generator,
    config: GeneratorConfig,
) -> list[tuple[str, Pose]] | str:
    """The free primitives, each with the pose it ends at, that take the robot to the
    line-up's start, the tool carried high (``carrying``) and the body kept off the
    object; or why there are none.

    A robot too close to something first gets clear (:func:`escape_route`).
    """
    space = AvoidingObject(carrying, obj, half, carrying.body.footprint)
    route: list[tuple[str, Pose]] = []
    if not space.clearance_ok(*robot):
        escape = escape_route(free, space, robot)
        if escape is None:
            return "boxed in: no primitive leads to a free pose"
        for prim in escape:
            robot = compose(robot, prim.mean)
            route.append((prim.name, robot))
    sample = uniform_sampler(carrying.bounds)
    try:
        path = free_path(robot, lineup.start, free, space, sample, rng, config)
    except (PlanningFailure, PlanningTimeout) as exc:
        return str(exc)
    route.extend(zip(path.primitives, path.poses[1:], strict=True))
    return route
