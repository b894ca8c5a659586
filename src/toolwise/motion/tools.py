"""Tool motion primitives: what one robot primitive does to an object through a tool.

A held tool touches an object at a :class:`Contact`: with one of its working
points (its tip, or the inside of a hook's tip), at a face of the object's
footprint, an offset along that face, and the angle between the way that
point pushes and the face's inward normal. The *contact frame* has its origin at the
contact point and its x axis along the inward normal, so x is "into the
object" whatever the object's heading.

A :class:`ToolPrimitive` (the paper's T1, T2, ...) is one (robot primitive,
contact) pair with the mean displacement of the tool's tip and of the object
in the contact frame at the start, and the spread of the object's
displacement. The Manipulation Learner measures them (``manipulation/``); the
tool-use Motion Generator plans with them. This module is plain geometry.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from toolwise.motion.primitives import Displacement, Pose, compose, relative, wrap

FACES = 4  # 0: +x, 1: +y, 2: -x, 3: -y of the object's footprint


@dataclass(frozen=True, slots=True)
class Contact:
    """Where a tool's tip touches an object, in the object's own terms."""

    face: int
    offset: float  # m along the face from its middle, counter-clockwise positive
    angle: float  # rad from the face's inward normal to the way the point pushes
    point: int = 0  # the tool's working point: 0 its tip, 1... others (a hook's inside)

    def frame(self, obj: Pose, half_length: float, half_width: float) -> Pose:
        """Return the contact frame in the world, for an object at ``obj``."""
        normal = self.face * math.pi / 2  # outward, in the object's frame
        depth = half_length if self.face % 2 == 0 else half_width
        # The point on the face, in the object's frame.
        px = depth * math.cos(normal) - self.offset * math.sin(normal)
        py = depth * math.sin(normal) + self.offset * math.cos(normal)
        point = compose(obj, Displacement(px, py, 0.0))
        return (point[0], point[1], wrap(obj[2] + normal + math.pi))

    def object_pose(self, frame: Pose, half_length: float, half_width: float) -> Pose:
        """Return the object's pose that puts this contact at ``frame`` (inverse of frame)."""
        normal = self.face * math.pi / 2
        depth = half_length if self.face % 2 == 0 else half_width
        yaw = wrap(frame[2] - normal - math.pi)
        px = depth * math.cos(normal) - self.offset * math.sin(normal)
        py = depth * math.sin(normal) + self.offset * math.cos(normal)
        c, s = math.cos(yaw), math.sin(yaw)
        return (frame[0] - (c * px - s * py), frame[1] - (s * px + c * py), yaw)

    def tool_heading(self, frame: Pose) -> float:
        """Return the heading the working point pushes along (into the object); for the
        tip, the tool's axis."""
        return wrap(frame[2] + self.angle)

    def to_json(self) -> dict[str, Any]:
        return {
            "face": self.face,
            "offset_m": self.offset,
            "angle_rad": self.angle,
            "point": self.point,
        }

    @staticmethod
    def from_json(raw: dict[str, Any]) -> Contact:
        point = int(raw.get("point", 0))  # files from before working points: the tip
        return Contact(int(raw["face"]), float(raw["offset_m"]), float(raw["angle_rad"]), point)


def contacts(
    half_length: float,
    half_width: float,
    offsets: tuple[float, ...] = (-0.5, 0.0, 0.5),
    angles: tuple[float, ...] = (-0.35, 0.0, 0.35),
    point: int = 0,
) -> list[Contact]:
    """Return the contacts to try with working point ``point``: each face, at
    ``offsets`` (fractions of its half length) along it, with the point pushing at
    each of ``angles`` to its normal."""
    out = []
    for face in range(FACES):
        along = half_width if face % 2 == 0 else half_length
        for fraction in offsets:
            for angle in angles:
                out.append(Contact(face, round(fraction * along, 4), angle, point))
    return out


@dataclass(frozen=True, slots=True)
class ToolPrimitive:
    """One robot primitive at one contact: how the tool's tip and the object move."""

    name: str
    primitive: str
    contact: Contact
    tool: Displacement  # of the tip, in the contact frame at the start
    object: Displacement  # of the object's centre, in the contact frame at the start
    spread: Displacement  # standard deviation of ``object``
    trials: int

    @property
    def moves_object_m(self) -> float:
        """How far the primitive moves the object's centre, on average."""
        return math.hypot(self.object.dx, self.object.dy)

    def apply(self, frame: Pose, obj: Pose) -> Pose:
        """Return where the object at ``obj`` ends up, for a contact at ``frame``."""
        start = relative(frame, obj)
        moved = Displacement(
            start.dx + self.object.dx, start.dy + self.object.dy, start.dtheta + self.object.dtheta
        )
        return compose(frame, moved)

    def to_json(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "primitive": self.primitive,
            "contact": self.contact.to_json(),
            "tool": _disp_json(self.tool),
            "object": _disp_json(self.object),
            "spread": _disp_json(self.spread),
            "trials": self.trials,
        }

    @staticmethod
    def from_json(raw: dict[str, Any]) -> ToolPrimitive:
        return ToolPrimitive(
            str(raw["name"]),
            str(raw["primitive"]),
            Contact.from_json(raw["contact"]),
            _disp(raw["tool"]),
            _disp(raw["object"]),
            _disp(raw["spread"]),
            int(raw["trials"]),
        )


def _disp_json(d: Displacement) -> dict[str, float]:
    return {"dx_m": d.dx, "dy_m": d.dy, "dtheta_rad": d.dtheta}


def _disp(raw: dict[str, Any]) -> Displacement:
    return Displacement(float(raw["dx_m"]), float(raw["dy_m"]), float(raw["dtheta_rad"]))
