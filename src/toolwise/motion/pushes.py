"""The Motion Generator's model of one tool edge: how far the robot and the object move.

A learned tool primitive gives the tip's and the object's mean displacement
in the contact frame. A straight push is carried out with the tip steered
along its line (``manipulation/steering.py``), so the robot is modelled as
going straight along its heading by :func:`straight_travel`; other
primitives move it by the tip's measured mean (:func:`robot_move`). A push
may be taken at a fraction of its length (``SCALES``) where the whole one
would collide.
"""

from __future__ import annotations

import math

from toolwise.motion.holding import HeldTool
from toolwise.motion.primitives import Displacement, Pose, wrap
from toolwise.motion.tools import ToolPrimitive


def straight_travel(tool: ToolPrimitive) -> float:
    """How far the tip goes along its axis in one straight push: as far as it went in
    the experiments, or as far as the object went along that axis, if that is further
    (a heavy object slides on after the tip stops, and the next push catches it up)."""
    a = tool.contact.angle
    followed = tool.object.dx * math.cos(a) + tool.object.dy * math.sin(a)
    return max(tool.tool.dx, followed)


SCALES = (1.0, 0.5, 0.25, 0.125)  # of a tool primitive, tried in turn when the whole one collides


def scaled(d: Displacement, scale: float) -> Displacement:
    return Displacement(d.dx * scale, d.dy * scale, d.dtheta * scale)


def scaled_apply(tool: ToolPrimitive, obj: Pose, scale: float, heading: float) -> Pose:
    """Move the object by the tool primitive's displacement, scaled, taken in the
    direction the tip pushes (``heading``, the tool's axis, less the contact's
    angle): met at a slant, a turned box goes where it is pushed, not along its
    own face's normal."""
    d = scaled(tool.object, scale)
    along = heading - tool.contact.angle
    c, s = math.cos(along), math.sin(along)
    return (obj[0] + c * d.dx - s * d.dy, obj[1] + s * d.dx + c * d.dy, wrap(obj[2] + d.dtheta))


def robot_move(
    tool: ToolPrimitive, robot: Pose, obj: Pose, held: HeldTool, half: tuple[float, float]
) -> Displacement:
    """The robot's displacement in its own frame, from the tip's in the contact frame."""
    frame = tool.contact.frame(obj, *half)
    turn = wrap(frame[2] - robot[2])
    c, s = math.cos(turn), math.sin(turn)
    return Displacement(
        c * tool.tool.dx - s * tool.tool.dy, s * tool.tool.dx + c * tool.tool.dy, tool.tool.dtheta
    )
