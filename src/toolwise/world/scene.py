"""Scenes: the objects of one problem instance, the robot, rooms and places.

A :class:`SceneSpec` is everything needed to build a world: the objects,
where the acting robot starts, where a learner parks to watch a rival, the
rooms (named rectangles of floor) and the size of the arena. It checks itself
when made. Names are unique; an object ``on`` another must name one that
exists, and its height is worked out from it; and no two solid parts overlap
at the start, the robot's body included, and the place where a learner
parks to watch is free too. A reward inside a tube does not overlap the
tube, whose parts are its walls and roof.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from toolwise.core.errors import SpecError
from toolwise.world.objects import Kind, ObjectSpec, Part
from toolwise.world.robot import RobotSpec
from toolwise.world.robot import solids as robot_solids

OVERLAP_TOLERANCE = 1e-3  # m; touching is fine, interpenetrating is not


MAX_ARENA_M = 50.0  # the floor's largest half-width


@dataclass(frozen=True, slots=True)
class Room:
    """A named rectangle of floor: ``x_min <= x <= x_max``, ``y_min <= y <= y_max``."""

    name: str
    x_min: float
    x_max: float
    y_min: float
    y_max: float

    def __post_init__(self) -> None:
        if not (self.x_min < self.x_max and self.y_min < self.y_max):
            raise SpecError(
                f"room {self.name!r}: its bounds are empty", field="rooms", value=self.name
            )

    def contains(self, x: float, y: float) -> bool:
        return self.x_min <= x <= self.x_max and self.y_min <= y <= self.y_max


@dataclass(frozen=True, slots=True)
class SceneSpec:
    """One instance of a problem's world; see the module docstring."""

    name: str
    objects: tuple[ObjectSpec, ...]
    robot: RobotSpec = RobotSpec()
    watch: RobotSpec | None = None
    rooms: tuple[Room, ...] = ()
    arena: float = 4.0
    source: str = ""

    def __post_init__(self) -> None:
        where = f"{self.source}: " if self.source else ""
        names = [o.name for o in self.objects] + [self.robot.name]
        for name in names:
            if names.count(name) > 1:
                raise SpecError(f"{where}two objects are called {name!r}", field="name", value=name)
        if not (isinstance(self.arena, int | float) and 0.5 <= self.arena <= MAX_ARENA_M):
            raise SpecError(
                f"{where}arena must be a half-width from 0.5 to {MAX_ARENA_M:g} m, "
                f"not {self.arena!r}",
                field="arena",
                value=self.arena,
            )
        robots = [self.robot] + ([self.watch] if self.watch else [])
        things: list[ObjectSpec | RobotSpec] = [*self.objects, *robots]
        for thing in things:
            if max(abs(thing.x), abs(thing.y)) > self.arena:
                raise SpecError(
                    f"{where}{thing.name} at ({thing.x:g}, {thing.y:g}) is off the floor, "
                    f"which spans -{self.arena:g} to {self.arena:g} m",
                    field="x",
                    value=thing.x,
                )
        object.__setattr__(self, "objects", _stack(self.objects, where))
        _check_overlaps(self, where)

    def object(self, name: str) -> ObjectSpec:
        for obj in self.objects:
            if obj.name == name:
                return obj
        raise KeyError(f"no object {name!r} in scene {self.name}")

    def of_kind(self, kind: Kind) -> tuple[ObjectSpec, ...]:
        return tuple(o for o in self.objects if o.kind is kind)

    def room(self, name: str) -> Room:
        for room in self.rooms:
            if room.name == name:
                return room
        raise KeyError(f"no room {name!r} in scene {self.name}")


def _stack(objects: tuple[ObjectSpec, ...], where: str) -> tuple[ObjectSpec, ...]:
    """Give every object that is ``on`` another the height of that one's top."""
    by_name = {o.name: o for o in objects}
    out: dict[str, ObjectSpec] = {}

    def place(obj: ObjectSpec, depth: int) -> ObjectSpec:
        if obj.name in out:
            return out[obj.name]
        if obj.on is None:
            placed = obj
        else:
            if obj.on not in by_name:
                raise SpecError(
                    f"{where}object {obj.name!r} is on {obj.on!r}, which is not in the scene",
                    field="on",
                    value=obj.on,
                )
            if depth > len(objects):
                raise SpecError(
                    f"{where}objects are stacked in a cycle through {obj.name!r}",
                    field="on",
                    value=obj.on,
                )
            base = place(by_name[obj.on], depth + 1)
            placed = replace(obj, z=base.z + base.support)
        out[obj.name] = placed
        return placed

    return tuple(place(o, 0) for o in objects)


@dataclass(frozen=True, slots=True)
class _Solid:
    owner: str
    cx: float
    cy: float
    yaw: float
    hx: float
    hy: float
    z_lo: float
    z_hi: float


def _solids(scene: SceneSpec) -> list[_Solid]:
    out = []
    for obj in scene.objects:
        for part in obj.parts():
            out.append(_world_solid(obj.name, obj.x, obj.y, obj.yaw, obj.z, part))
    robots = [scene.robot] + ([scene.watch] if scene.watch is not None else [])
    for r in robots:
        for x, y, z, hx, hy, hz in robot_solids():
            out.append(_world_solid(r.name, r.x, r.y, r.yaw, 0.0, Part(x, y, z, (hx, hy, hz))))
    return out


def _world_solid(owner: str, x: float, y: float, yaw: float, z: float, part: Part) -> _Solid:
    c, s = math.cos(yaw), math.sin(yaw)
    return _Solid(
        owner,
        x + c * part.x - s * part.y,
        y + s * part.x + c * part.y,
        yaw,
        part.half[0],
        part.half[1],
        z + part.z - part.half[2],
        z + part.z + part.half[2],
    )


def _check_overlaps(scene: SceneSpec, where: str) -> None:
    solids = _solids(scene)
    for i, a in enumerate(solids):
        for b in solids[i + 1 :]:
            if a.owner == b.owner:
                continue
            if a.z_hi - OVERLAP_TOLERANCE <= b.z_lo or b.z_hi - OVERLAP_TOLERANCE <= a.z_lo:
                continue
            if _rectangles_overlap(a, b):
                raise SpecError(
                    f"{where}{a.owner!r} and {b.owner!r} overlap at the start",
                    field="objects",
                    value=f"{a.owner},{b.owner}",
                )


def _rectangles_overlap(a: _Solid, b: _Solid) -> bool:
    """Separating-axis test for two oriented rectangles, shrunk by the tolerance."""
    corners_a = _corners(a)
    corners_b = _corners(b)
    for yaw in (a.yaw, b.yaw):
        for axis in ((math.cos(yaw), math.sin(yaw)), (-math.sin(yaw), math.cos(yaw))):
            pa = [axis[0] * x + axis[1] * y for x, y in corners_a]
            pb = [axis[0] * x + axis[1] * y for x, y in corners_b]
            if max(pa) - OVERLAP_TOLERANCE <= min(pb) or max(pb) - OVERLAP_TOLERANCE <= min(pa):
                return False
    return True


def _corners(s: _Solid) -> list[tuple[float, float]]:
    c, n = math.cos(s.yaw), math.sin(s.yaw)
    out = []
    for dx, dy in ((s.hx, s.hy), (s.hx, -s.hy), (-s.hx, -s.hy), (-s.hx, s.hy)):
        out.append((s.cx + c * dx - n * dy, s.cy + n * dx + c * dy))
    return out
