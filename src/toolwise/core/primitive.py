"""Primitive state: where every body is and how it moves, at one instant.

This is the lower of the paper's two levels of state; abstract predicates
(:mod:`toolwise.perception`) are computed from it. It is plain numbers in
tuples, with no simulator types, so traces can be stored, compared and read
back anywhere. Units are SI: metres, radians, seconds, metres per second.
Quaternions are (w, x, y, z).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

Vec3 = tuple[float, float, float]
Quat = tuple[float, float, float, float]


@dataclass(frozen=True, slots=True)
class BodyState:
    """The pose and velocity of one body."""

    name: str
    position: Vec3
    quaternion: Quat
    linear_velocity: Vec3 = (0.0, 0.0, 0.0)
    angular_velocity: Vec3 = (0.0, 0.0, 0.0)

    @property
    def x(self) -> float:
        return self.position[0]

    @property
    def y(self) -> float:
        return self.position[1]

    @property
    def z(self) -> float:
        return self.position[2]

    @property
    def yaw(self) -> float:
        """Heading about the vertical axis, in radians in (-pi, pi]."""
        return yaw_of(self.quaternion)


@dataclass(frozen=True, slots=True)
class GripperState:
    """The robot's gripper as its sensors report it.

    ``held`` names the object between the paddles once the grasp is firm (the
    Pioneer gripper's break-beam and paddle sensors); ``None`` when empty.
    """

    lift: float
    opening: float
    closed: bool
    held: str | None = None


@dataclass(frozen=True, slots=True)
class PrimitiveState:
    """Every body's state, the gripper, and which bodies touch, at time ``time``."""

    time: float
    bodies: tuple[BodyState, ...]
    gripper: GripperState
    contacts: frozenset[tuple[str, str]] = frozenset()

    def body(self, name: str) -> BodyState:
        """Return the state of the body called ``name``."""
        for body in self.bodies:
            if body.name == name:
                return body
        raise KeyError(f"no body named {name!r} in the primitive state")

    def names(self) -> tuple[str, ...]:
        return tuple(b.name for b in self.bodies)

    def touching(self, a: str, b: str) -> bool:
        """Return whether bodies ``a`` and ``b`` are in contact."""
        return (min(a, b), max(a, b)) in self.contacts


def yaw_of(q: Quat) -> float:
    """Return the heading of quaternion ``q`` (w, x, y, z)."""
    w, x, y, z = q
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def with_yaw(q: Quat, yaw: float) -> Quat:
    """Return ``q`` turned about the vertical so that its heading is ``yaw``; tilt is kept."""
    turn = yaw - yaw_of(q)
    c, s = math.cos(turn / 2), math.sin(turn / 2)
    w, x, y, z = q
    return (c * w - s * z, c * x - s * y, c * y + s * x, c * z + s * w)


def quat_from_yaw(yaw: float) -> Quat:
    """Return the quaternion of a rotation by ``yaw`` about the vertical axis."""
    return (math.cos(yaw / 2.0), 0.0, 0.0, math.sin(yaw / 2.0))
