"""A held tool's working points, read from its shape.

A tool held by one end pushes with its far end: working point 0, its tip.
Any part that stands out beside the handle (a hook's tip) gives the tool one
more: the middle of the part's inside face, the face toward the holder, which
catches what lies behind it and pulls it as the robot reverses. Each point is
a pose in the *tip's frame* (origin at the middle of the far end, x along the
tool away from the holder) whose heading is the way the point pushes: 0 for
the tip, pi for an inside face. The same parts give the discs that cover
what stands out, for the Motion Generator's collision checks.

Nothing here knows a kind of object: only the boxes the tool is made of
(:meth:`~toolwise.world.objects.ObjectSpec.parts`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from toolwise.motion.holding import TOOL_SLACK_M, HeldTool
from toolwise.motion.primitives import Displacement
from toolwise.motion.tools import Contact, contacts
from toolwise.perception.geometry import overlaps, rectangle
from toolwise.world.objects import ObjectSpec

EPS_M = 1e-9


@dataclass(frozen=True, slots=True)
class Outstanding:
    """A part standing out beside the handle, in the tip's frame."""

    x: float  # m along the tool of the part's middle (negative: toward the holder)
    inner: float  # m across, from the axis, of the part's edge at the handle
    outer: float  # m across, from the axis, of its far edge (signed: + is left)
    depth: float  # m of the part along the tool

    @property
    def span(self) -> float:
        """How far the part stands out, from the handle's edge to its own."""
        return abs(self.outer - self.inner)

    @property
    def middle(self) -> float:
        """Where across the tool the middle of what stands out lies."""
        return (self.inner + self.outer) / 2


def outstanding(tool: ObjectSpec, far_is_plus_x: bool = True) -> tuple[Outstanding, ...]:
    """The parts of ``tool`` that stand out beside its handle (its first part), in the
    tip's frame, held with its +x end (or its -x end) the far one."""
    parts = tool.parts()
    if len(parts) < 2:
        return ()
    flip = 1.0 if far_is_plus_x else -1.0
    half_w = tool.width / 2
    out = []
    for part in parts[1:]:
        if abs(part.y) - part.half[1] < half_w - EPS_M:
            continue  # within the handle's width: nothing stands out
        y = flip * part.y
        sign = math.copysign(1.0, y)
        out.append(
            Outstanding(
                flip * part.x - tool.length / 2,
                sign * half_w,
                y + sign * part.half[1],
                2 * part.half[0],
            )
        )
    return tuple(out)


def working_points(tool: ObjectSpec, far_is_plus_x: bool = True) -> tuple[Displacement, ...]:
    """The working points beyond the tip (1, 2, ...), in the tip's frame: the middle
    of each outstanding part's inside face, heading back toward the holder."""
    return tuple(
        Displacement(p.x - p.depth / 2, p.middle, math.pi) for p in outstanding(tool, far_is_plus_x)
    )


def bumps(tool: ObjectSpec, far_is_plus_x: bool = True) -> tuple[tuple[float, float, float], ...]:
    """Discs (x, y, radius) in the tip's frame over each outstanding part, from the
    handle's edge out, ``TOOL_SLACK_M`` narrower than the part."""
    out = []
    for p in outstanding(tool, far_is_plus_x):
        radius = max(p.depth / 2 - TOOL_SLACK_M, 0.005)
        count = max(1, math.ceil(p.span / (1.5 * radius)))
        sign = math.copysign(1.0, p.outer)
        for k in range(count):
            across = p.inner + sign * (p.span - radius) * (k + 1) / count
            out.append((p.x, across, radius))
    return tuple(out)


def held_tool(tool: ObjectSpec, tip: Displacement, far_is_plus_x: bool = True) -> HeldTool:
    """The Motion Generator's view of ``tool`` held with its tip at ``tip`` (in the
    robot's frame): its size, its working points and what stands out of it."""
    return HeldTool(
        tip,
        tool.length,
        tool.width,
        working_points(tool, far_is_plus_x),
        bumps(tool, far_is_plus_x),
        tuple(p.span / 2 for p in outstanding(tool, far_is_plus_x)),
    )


def clear_beside(
    tool: ObjectSpec,
    contact: Contact,
    half: tuple[float, float],
    gap: float,
    margin: float,
) -> bool:
    """Whether an object of half sizes ``half``, put at ``contact`` with the tool's
    working point ``gap`` from its face, stays ``margin`` clear of the tool's parts.

    An inside face has the handle beside it: a contact that would put the
    object through the handle cannot be tried.
    """
    at = (
        Displacement(0.0, 0.0, 0.0)
        if contact.point == 0
        else working_points(tool)[contact.point - 1]
    )
    frame = (
        at.dx + gap * math.cos(at.dtheta),
        at.dy + gap * math.sin(at.dtheta),
        at.dtheta - contact.angle,
    )
    obj = contact.object_pose(frame, *half)
    boxes = [((-tool.length / 2, 0.0, 0.0), (tool.length / 2, tool.width / 2))]
    boxes += [((p.x, p.middle, 0.0), (p.depth / 2, p.span / 2)) for p in outstanding(tool)]
    grown = (half[0] + margin, half[1] + margin)
    placed = rectangle(*obj, *grown)
    return not any(overlaps(placed, rectangle(*centre, *size)) for centre, size in boxes)


def tool_contacts(
    tool: ObjectSpec | None, obj: ObjectSpec, gap: float, margin: float
) -> list[Contact]:
    """The contacts to try with ``tool`` on ``obj``: every contact at the tip (as
    :func:`~toolwise.motion.tools.contacts` gives them), then those at each other
    working point (:func:`inside_contacts`). With no tool (the robot's fingers),
    the tip's."""
    half = (obj.length / 2, obj.width / 2)
    out = contacts(*half)
    if tool is None:
        return out
    for k in range(1, len(working_points(tool)) + 1):
        out += inside_contacts(tool, k, half, gap, margin)
    return out


def inside_contacts(
    tool: ObjectSpec,
    point: int,
    half: tuple[float, float],
    gap: float,
    margin: float,
    angles: tuple[float, ...] = (-0.35, 0.0, 0.35),
) -> list[Contact]:
    """The contacts to try at an inside face (working point ``point``): each face of
    the object, lying twice ``margin`` beside the handle, or half the part's
    reach further out; at each of ``angles``. Those that would put
    the object through the tool are left out (:func:`clear_beside`)."""
    at = working_points(tool)[point - 1]
    part = outstanding(tool)[point - 1]
    sign = math.copysign(1.0, part.outer)
    out = []
    for face in range(4):
        across = half[1] if face % 2 == 0 else half[0]  # the object's half along the face
        deepest = part.inner + sign * (2 * margin + across)
        for centre in (deepest, deepest + sign * part.span / 2):
            # At the inside face the contact frame is turned half round from the
            # tip's: the object's centre lies at ``offset`` across it, the other way.
            offset = round(at.dy - centre, 4)
            for angle in angles:
                contact = Contact(face, offset, angle, point)
                if clear_beside(tool, contact, half, gap, margin):
                    out.append(contact)
    return out
