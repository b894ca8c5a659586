"""The object library: what can be in a scene, with its size and attributes.

Every object is one :class:`ObjectSpec`: a kind, a pose on the floor (or on
top of another object), its dimensions and, for some kinds, a few extra
fields. Dimensions are metres and mean the same thing for every kind:
``length`` along the object's own x axis, ``width`` along its y axis,
``height`` up. For a tube they are its *inside*: the length of the passage,
the width of the opening and the clearance under the roof.

* ``box`` (a reward or any small load) and ``stick``: movable boxes.
* ``hook``: a stick (its handle, ``length`` by ``width``) with a short tip at
  right angles at its +x end, ``HOOK_TIP`` thick, reaching ``tip`` out from
  the handle's side: toward +y when positive, toward -y when negative. It is
  held by its other end, so a positive tip is on the holder's left.
* ``tube``: two side walls and a roof, open at both ends, fixed to the floor;
  with ``closed`` its +x end is walled up too.
* ``platform``: a fixed block to climb onto.
* ``ramp``: a movable wedge rising along +x to ``height``, from a low
  pair of low lugs at its toe (``RAMP_LUGS``) that a robot's fingers push it by.
* ``tray``: a movable plate with a rim of height ``rim`` (0 for none); with
  ``upside_down`` the rim points down and the plate is on top. A short
  handle (``TRAY_HANDLE``) sticks out of its +x end, outside ``length``.
* ``wall``: a fixed wall along its x axis, with an optional doorway of width
  ``doorway`` centred at ``door_offset`` along it.

Specs are validated on construction; a bad value is a :class:`SpecError`
naming the object, the field and the value. This module does not import
MuJoCo: perception and tests use the specs without a simulator.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field, replace
from enum import Enum

from toolwise.core.errors import SpecError
from toolwise.core.logic import finite_number


class Kind(Enum):
    """The kinds of object the library can build."""

    BOX = "box"
    STICK = "stick"
    TUBE = "tube"
    PLATFORM = "platform"
    RAMP = "ramp"
    TRAY = "tray"
    WALL = "wall"
    HOOK = "hook"  # last, so that the other kinds keep their places (envs/observation.py)

    @property
    def movable(self) -> bool:
        return self in (Kind.BOX, Kind.STICK, Kind.HOOK, Kind.RAMP, Kind.TRAY)

    @property
    def held_by_end(self) -> bool:
        """Gripped by an end, as a tool: a stick by either, a hook by its handle's."""
        return self in (Kind.STICK, Kind.HOOK)


_NAME = re.compile(r"[a-z][a-z0-9_]*")

# The SI unit of each numeric attribute (:meth:`ObjectSpec.attributes`).
ATTRIBUTE_UNITS = {
    "length": "m",
    "width": "m",
    "height": "m",
    "rim": "m",
    "slope": "rad",
    "area": "m2",
    "mass": "kg",
    "tip": "m",  # last, as the Gymnasium observation's columns keep the others' places
}

# The symbols that say only which way an object faces in its own frame (a hook's
# tip on its left or its right): what matters is how it lies against the others,
# which perception says (its pose relations), so they describe no example.
FACING = frozenset({"tip_side"})

# The numeric attributes that measure an object across its own axis (its y
# extent): a hook's tip stands out across it as its width does.
ACROSS = frozenset({"width", "tip"})

TUBE_WALL = 0.02  # m, thickness of a tube's walls and roof
HOOK_TIP = 0.03  # m, a hook's tip along its handle
TRAY_PLATE = 0.01  # m, thickness of a tray's plate
TRAY_RIM = 0.008  # m, thickness of a tray's rim
TRAY_HANDLE = (0.08, 0.03, 0.03)  # m: length, width, height of a tray's handle
# m: a ramp's two push lugs at its toe, either side of its axis: length along
# the ramp, inner and outer distance from the axis, and height. They sit where
# the open fingers are, clear of the caster (on the axis) and the wheels.
RAMP_LUGS = (0.03, 0.045, 0.13, 0.025)
WALL_THICKNESS = 0.1  # m

COLOURS: dict[str, tuple[float, float, float]] = {
    "red": (0.85, 0.15, 0.12),
    "green": (0.2, 0.65, 0.25),
    "blue": (0.15, 0.35, 0.85),
    "yellow": (0.95, 0.8, 0.15),
    "orange": (0.95, 0.5, 0.1),
    "purple": (0.55, 0.25, 0.7),
    "brown": (0.55, 0.35, 0.15),
    "grey": (0.55, 0.55, 0.55),
    "white": (0.92, 0.92, 0.9),
    "black": (0.1, 0.1, 0.1),
}

DEFAULT_MASS = {Kind.BOX: 0.2, Kind.STICK: 0.3, Kind.HOOK: 0.15, Kind.RAMP: 4.0, Kind.TRAY: 0.6}


@dataclass(frozen=True, slots=True)
class Part:
    """One solid box of an object, in the object's frame (for overlap checks)."""

    x: float
    y: float
    z: float
    half: tuple[float, float, float]


@dataclass(frozen=True, slots=True)
class ObjectSpec:
    """One object in a scene; see the module docstring for the kinds."""

    name: str
    kind: Kind
    x: float
    y: float
    length: float
    width: float
    height: float
    yaw: float = 0.0
    mass: float = 0.0
    colour: str = "grey"
    on: str | None = None
    rim: float = 0.0
    upside_down: bool = False
    doorway: float = 0.0
    door_offset: float = 0.0
    tip: float = 0.0
    closed: bool = False
    z: float = field(default=0.0, compare=True)

    def __post_init__(self) -> None:
        where = f"object {self.name!r}"
        if not isinstance(self.name, str) or not _NAME.fullmatch(self.name):
            raise SpecError(
                f"{where}: a name is a lower-case letter, then letters, digits or '_'",
                field="name",
                value=self.name,
            )
        for fname in ("length", "width", "height"):
            value = getattr(self, fname)
            if not (finite_number(value) and value > 0):
                raise SpecError(
                    f"{where}: {fname} must be a positive number, not {value!r}",
                    field=fname,
                    value=value,
                )
        for fname in ("x", "y", "yaw", "z", "tip"):
            value = getattr(self, fname)
            if not finite_number(value):
                raise SpecError(
                    f"{where}: {fname} must be a finite number, not {value!r}",
                    field=fname,
                    value=value,
                )
        if not (finite_number(self.mass) and self.mass >= 0):
            raise SpecError(
                f"{where}: mass must be a positive number of kg (or 0 for the default), "
                f"not {self.mass!r}",
                field="mass",
                value=self.mass,
            )
        if self.kind.movable and self.mass == 0:
            object.__setattr__(self, "mass", DEFAULT_MASS[self.kind])
        if self.colour not in COLOURS:
            raise SpecError(
                f"{where}: unknown colour {self.colour!r} (known: {', '.join(sorted(COLOURS))})",
                field="colour",
                value=self.colour,
            )
        if self.rim < 0 or (self.rim > 0 and self.kind is not Kind.TRAY):
            raise SpecError(
                f"{where}: rim must be 0, or positive on a tray, not {self.rim!r}",
                field="rim",
                value=self.rim,
            )
        if (self.kind is Kind.HOOK) != (self.tip != 0):
            raise SpecError(
                f"{where}: tip must be nonzero on a hook and 0 on anything else, not {self.tip!r}",
                field="tip",
                value=self.tip,
            )
        if not isinstance(self.closed, bool) or (self.closed and self.kind is not Kind.TUBE):
            raise SpecError(
                f"{where}: closed must be true or false, and true only on a tube",
                field="closed",
                value=self.closed,
            )
        if self.doorway < 0 or (self.doorway > 0 and self.kind is not Kind.WALL):
            raise SpecError(
                f"{where}: doorway must be 0, or positive on a wall",
                field="doorway",
                value=self.doorway,
            )
        if self.kind is Kind.WALL and self.doorway >= self.length:
            raise SpecError(
                f"{where}: the doorway ({self.doorway}) must be narrower than the "
                f"wall ({self.length})",
                field="doorway",
                value=self.doorway,
            )

    @property
    def movable(self) -> bool:
        return self.kind.movable

    @property
    def rgba(self) -> tuple[float, float, float, float]:
        return (*COLOURS[self.colour], 1.0)

    @property
    def top(self) -> float:
        """Height of the object's top surface above its base."""
        if self.kind is Kind.TUBE:
            return self.height + TUBE_WALL
        if self.kind is Kind.TRAY:
            return TRAY_PLATE + self.rim
        return self.height

    @property
    def inside(self) -> tuple[float, float]:
        """The length and width of the flat top things rest on: inside the rim
        of a tray the right way up, else the whole top."""
        rim = TRAY_RIM if self.kind is Kind.TRAY and self.rim > 0 and not self.upside_down else 0.0
        return self.length - 2 * rim, self.width - 2 * rim

    @property
    def support(self) -> float:
        """Height above the object's base of the surface things rest on.

        For an upright tray that is its plate, inside the rim; upside down,
        it is the flat bottom of the plate, now on top of the rim.
        """
        if self.kind is Kind.TRAY:
            return TRAY_PLATE + (self.rim if self.upside_down else 0.0)
        return self.top

    @property
    def slope(self) -> float:
        """A ramp's angle of rise, in radians."""
        return math.atan2(self.height, self.length)

    def parts(self) -> tuple[Part, ...]:
        """Return the solid boxes the object is made of, in its own frame."""
        half_l, half_w = self.length / 2, self.width / 2
        if self.kind is Kind.TUBE:
            wall_y = half_w + TUBE_WALL / 2
            half_wall = (half_l, TUBE_WALL / 2, self.height / 2)
            roof = Part(
                0, 0, self.height + TUBE_WALL / 2, (half_l, half_w + TUBE_WALL, TUBE_WALL / 2)
            )
            sides = (
                Part(0, wall_y, self.height / 2, half_wall),
                Part(0, -wall_y, self.height / 2, half_wall),
                roof,
            )
            if not self.closed:
                return sides
            end = (TUBE_WALL / 2, half_w + TUBE_WALL, self.height / 2)
            return (*sides, Part(half_l + TUBE_WALL / 2, 0, self.height / 2, end))
        if self.kind is Kind.HOOK:
            reach = abs(self.tip) / 2
            tip = (HOOK_TIP / 2, reach, self.height / 2)
            side = math.copysign(half_w + reach, self.tip)
            return (
                Part(0, 0, self.height / 2, (half_l, half_w, self.height / 2)),
                Part(half_l - HOOK_TIP / 2, side, self.height / 2, tip),
            )
        if self.kind is Kind.TRAY:
            return _tray_parts(self)
        if self.kind is Kind.WALL and self.doorway > 0:
            return _wall_parts(self)
        return (Part(0, 0, self.height / 2, (half_l, half_w, self.height / 2)),)

    def padded(self, margin: float) -> ObjectSpec:
        """A stand-in ``margin`` larger all round than the object's footprint, for
        keeping floor free about it: itself, larger; for a hook, a stick over its
        handle and tip."""
        if self.kind is not Kind.HOOK:
            return replace(self, length=self.length + 2 * margin, width=self.width + 2 * margin)
        shift = self.tip / 2
        return replace(
            self,
            kind=Kind.STICK,
            tip=0.0,
            x=self.x - math.sin(self.yaw) * shift,
            y=self.y + math.cos(self.yaw) * shift,
            length=self.length + 2 * margin,
            width=self.width + abs(self.tip) + 2 * margin,
        )

    def attributes(self) -> dict[str, float]:
        """Return the numeric attributes a learner may use as background facts."""
        out = {"length": self.length, "width": self.width, "height": self.height}
        if self.movable:
            out["mass"] = self.mass
        if self.kind is Kind.RAMP:
            out["slope"] = self.slope
        if self.kind is Kind.TRAY:
            out["rim"] = self.rim
            out["area"] = self.length * self.width
        if self.kind is Kind.HOOK:
            out["tip"] = abs(self.tip)
        return out

    def with_attributes(self, name: str, **values: float) -> ObjectSpec:
        """A copy named ``name`` with the given numeric attributes (those of
        :meth:`attributes`). A ramp's ``slope`` is set through its length, at its
        new height; a hook's ``tip`` keeps its side; ``area`` and ``mass`` cannot
        be set."""
        settable = {"length", "width", "height", "rim"} | (
            {"tip"} if self.kind is Kind.HOOK else set()
        )
        fields = {k: v for k, v in values.items() if k != "slope"}
        unknown = sorted(set(fields) - settable)
        if unknown or ("slope" in values and self.kind is not Kind.RAMP):
            bad = unknown[0] if unknown else "slope"
            raise SpecError(
                f"object {self.name!r}: cannot set {', '.join(unknown) or 'slope'}",
                field=bad,
                value=values[bad],
            )
        if "slope" in values:
            slope = values["slope"]
            if not (finite_number(slope) and 0 < slope < math.pi / 2):
                raise SpecError(
                    f"object {self.name!r}: slope must lie between 0 and pi/2, not {slope!r}",
                    field="slope",
                    value=slope,
                )
            fields["length"] = round(fields.get("height", self.height) / math.tan(slope), 4)
        if "tip" in fields:
            fields["tip"] = math.copysign(fields["tip"], self.tip)
        return replace(self, name=name, **fields)  # type: ignore[arg-type]

    def symbols(self) -> dict[str, str]:
        """Return the symbolic attributes: colour; for trays, orientation; for hooks,
        the side of the tip (``left`` or ``right``, held by the other end)."""
        out = {"colour": self.colour}
        if self.kind is Kind.TRAY:
            out["orientation"] = "down" if self.upside_down else "up"
        if self.kind is Kind.HOOK:
            out["tip_side"] = "left" if self.tip > 0 else "right"
        return out

    def with_symbols(self, **values: str) -> ObjectSpec:
        """A copy with the given symbolic attributes (those of :meth:`symbols`): a
        tray's ``orientation`` is ``up`` or ``down``, a hook's ``tip_side``
        ``left`` or ``right``."""
        fields: dict[str, object] = {}
        for name, value in values.items():
            if name == "colour" and isinstance(value, str):
                fields["colour"] = value
            elif name == "orientation" and self.kind is Kind.TRAY and value in ("up", "down"):
                fields["upside_down"] = value == "down"
            elif name == "tip_side" and self.kind is Kind.HOOK and value in ("left", "right"):
                fields["tip"] = math.copysign(self.tip, 1.0 if value == "left" else -1.0)
            else:
                raise SpecError(
                    f"object {self.name!r}: cannot set {name} to {value!r}",
                    field=name,
                    value=value,
                )
        return replace(self, **fields)  # type: ignore[arg-type]


def _tray_parts(tray: ObjectSpec) -> tuple[Part, ...]:
    """The plate, the rim, and a handle at the +x end, low enough for the gripper."""
    half_l, half_w = tray.length / 2, tray.width / 2
    h_l, h_w, h_h = (d / 2 for d in TRAY_HANDLE)
    handle = Part(half_l + h_l, 0, h_h, (h_l, h_w, h_h))
    if tray.rim == 0:
        return (Part(0, 0, TRAY_PLATE / 2, (half_l, half_w, TRAY_PLATE / 2)), handle)
    rim_z = TRAY_PLATE + tray.rim / 2
    plate_z = TRAY_PLATE / 2
    if tray.upside_down:
        rim_z, plate_z = tray.rim / 2, tray.rim + TRAY_PLATE / 2
    r = TRAY_RIM / 2
    return (
        Part(0, 0, plate_z, (half_l, half_w, TRAY_PLATE / 2)),
        Part(half_l - r, 0, rim_z, (r, half_w, tray.rim / 2)),
        Part(-half_l + r, 0, rim_z, (r, half_w, tray.rim / 2)),
        Part(0, half_w - r, rim_z, (half_l - 2 * r, r, tray.rim / 2)),
        Part(0, -half_w + r, rim_z, (half_l - 2 * r, r, tray.rim / 2)),
        handle,
    )


def _wall_parts(wall: ObjectSpec) -> tuple[Part, ...]:
    half_l = wall.length / 2
    gap_lo = wall.door_offset - wall.doorway / 2
    gap_hi = wall.door_offset + wall.doorway / 2
    if gap_lo <= -half_l or gap_hi >= half_l:
        raise SpecError(
            f"object {wall.name!r}: the doorway runs off the end of the wall",
            field="door_offset",
            value=wall.door_offset,
        )
    h = wall.height / 2
    left = (gap_lo + half_l) / 2
    right = (half_l - gap_hi) / 2
    return (
        Part(-half_l + left, 0, h, (left, wall.width / 2, h)),
        Part(half_l - right, 0, h, (right, wall.width / 2, h)),
    )
