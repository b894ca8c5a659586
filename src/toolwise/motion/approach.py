"""Approaches to a tool primitive's contact: the tool-use Motion Generator's approach edges.

An approach drives straight in along the tool's axis until its tip is at
the contact of a learned tool primitive (:mod:`.generator` plans the pushes
from there). The tool may pass where the robot's body cannot, into a tube,
but it must fit.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from toolwise.motion.geometry import Footprint, Workspace
from toolwise.motion.holding import GAP, Both, HeldTool, clear_of_object
from toolwise.motion.primitives import Pose, wrap
from toolwise.motion.tools import ToolPrimitive

APPROACH_BACK = 0.3  # m of straight line before the tip comes near anything (room to steer it)
NARROW_M = 0.12  # m: the tip this near a low obstacle is in a narrow place
MAX_BACK = 1.5  # m: the longest approach
LINE_STEP_M = 0.04  # m between the poses checked along an approach
ON_LINE_M = 0.02  # m off an approach line (or past its contact) a robot may be to drive on
CONTACT_TOLERANCE_M = 0.03  # m off a contact that still counts as at it
CONTACT_TOLERANCE_RAD = 0.65  # a pushed box turns; the tip is still on its face
SLANTS = (0.0, 0.15, -0.15, 0.3, -0.3, 0.45, -0.45, 0.6, -0.6)  # rad off square, tried in turn


@dataclass(frozen=True, slots=True)
class LineUp:
    """An approach: the line-up pose it starts at and the contact it ends at."""

    start: Pose  # where the approach starts, tool pointing at the contact
    contact: Pose  # where it ends, the tip at the face
    tool: ToolPrimitive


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
    has room to steer the tip onto the line before it matters.
    """
    out = []
    narrow = with_tool.tool.with_footprint(Footprint(((held.tip.dx, held.tip.dy, NARROW_M),)))
    backs = np.arange(0.0, MAX_BACK + 1e-9, LINE_STEP_M)
    for tool in tools:
        frame = tool.contact.frame(obj, *half)
        counts.tried += 1
        # Square to the face first; a turned object (a box that twisted in a
        # tube) is met at a slant when square is blocked.
        for slant in SLANTS:
            found = _lineup(obj, half, held, tool, frame, slant, narrow, backs, with_tool)
            if isinstance(found, LineUp):
                counts.free += 1
                out.append(found)
                break
            if slant == 0.0 and found == "tool":
                counts.tool_blocked += 1
            elif slant == 0.0 and found == "body":
                counts.body_blocked += 1
    return out


def _lineup(
    obj: Pose,
    half: tuple[float, float],
    held: HeldTool,
    tool: ToolPrimitive,
    frame: Pose,
    slant: float,
    narrow: Workspace,
    backs: np.ndarray,
    with_tool: Both,
) -> LineUp | str:
    """The approach to one contact at one slant, or what blocks it ("tool", "body", ...)."""
    heading = wrap(tool.contact.tool_heading(frame) + slant)
    tip = (frame[0] - GAP * math.cos(heading), frame[1] - GAP * math.sin(heading), heading)
    contact = held.robot_for_tip(tip)
    c, s = math.cos(contact[2]), math.sin(contact[2])
    line = np.stack(
        [contact[0] - backs * c, contact[1] - backs * s, np.full(backs.shape, contact[2])],
        axis=1,
    )
    tight = np.nonzero(~narrow.valid(line))[0]
    back = (backs[tight[-1]] if len(tight) else 0.0) + APPROACH_BACK
    if back > MAX_BACK:
        return "long"
    used = line[: int(round(back / LINE_STEP_M)) + 1]
    if not bool(with_tool.tool.valid(used).all()):
        return "tool"
    if not bool(with_tool.body.valid(used).all()):
        return "body"
    if not bool(clear_of_object(used[1:], obj, half, held).all()):
        return "object"
    return LineUp((float(used[-1][0]), float(used[-1][1]), contact[2]), contact, tool)


def on_line(robot: Pose, lineup: LineUp) -> bool:
    """Whether the robot is already on the approach line, heading along it, and not
    yet past the contact (a tool that slid by the object must be drawn back first)."""
    c, s = math.cos(lineup.start[2]), math.sin(lineup.start[2])
    dx, dy = robot[0] - lineup.start[0], robot[1] - lineup.start[1]
    along, across = c * dx + s * dy, -s * dx + c * dy
    contact = c * (lineup.contact[0] - lineup.start[0]) + s * (lineup.contact[1] - lineup.start[1])
    turn = abs(wrap(robot[2] - lineup.start[2]))
    return 0.0 <= along <= contact + ON_LINE_M and abs(across) < ON_LINE_M and turn < 0.1


def at_contact(
    robot: Pose, obj: Pose, tool: ToolPrimitive, held: HeldTool, half: tuple[float, float]
) -> bool:
    """Whether the tip is at ``tool``'s contact with the object (within tolerance).

    After a push the tip may have drifted a little off the face; what matters
    is that it is still against the same face, at about the same offset and angle.
    """
    frame = tool.contact.frame(obj, *half)
    tip = held.tip_pose(robot)
    c, s = math.cos(frame[2]), math.sin(frame[2])
    dx, dy = tip[0] - frame[0], tip[1] - frame[1]
    along, across = c * dx + s * dy, -s * dx + c * dy
    angle = wrap(tip[2] - frame[2] - tool.contact.angle)
    return (
        -0.06 < along < CONTACT_TOLERANCE_M
        and abs(across) < CONTACT_TOLERANCE_M
        and abs(angle) < CONTACT_TOLERANCE_RAD
    )
