"""Scene specs from TOML files, so a user can write their own world.

A spec file looks like this (lengths in metres, angles in radians)::

    name = "my-tube"
    arena = 3.0

    [robot]
    x = 0.0
    y = 0.0
    yaw = 0.0

    [watch]               # optional: where a learner parks to watch
    x = -1.0
    y = 1.5

    [[rooms]]             # optional
    name = "room1"
    bounds = [-3.0, 0.0, -3.0, 3.0]     # x_min, x_max, y_min, y_max

    [[objects]]
    name = "tube1"
    kind = "tube"         # box, stick, hook, tube, platform, ramp, tray or wall
    x = 1.5
    y = 0.0
    yaw = 1.5708
    length = 0.5
    width = 0.1
    height = 0.08

Object keys are the fields of :class:`~toolwise.world.objects.ObjectSpec`.
Every error names the file, the field and the value.
"""

from __future__ import annotations

import tomllib
from dataclasses import fields
from pathlib import Path
from typing import Any

from toolwise.core.errors import SpecError
from toolwise.core.files import read_text
from toolwise.core.logic import finite_number
from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.robot import RobotSpec
from toolwise.world.scene import Room, SceneSpec

_OBJECT_FIELDS = {f.name for f in fields(ObjectSpec)} - {"kind", "z"}
_REQUIRED = ("name", "kind", "x", "y", "length", "width", "height")
_NUMBERS = {
    "x", "y", "yaw", "length", "width", "height", "mass", "rim", "doorway", "door_offset", "tip"
}  # fmt: skip


def load_scene(path: str | Path) -> SceneSpec:
    """Read and validate a scene spec from a TOML file."""
    source = str(path)
    text = read_text(path, "scene spec")
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise SpecError(f"{source}: not valid TOML: {exc}") from None
    return scene_from_dict(raw, source)


def scene_from_dict(raw: dict[str, Any], source: str = "<spec>") -> SceneSpec:
    """Validate a parsed spec and build the :class:`SceneSpec`."""

    def fail(field: str, value: object, why: str) -> SpecError:
        return SpecError(
            f"{source}: {field} = {value!r}: {why}", source=source, field=field, value=value
        )

    unknown = set(raw) - {"name", "arena", "robot", "watch", "rooms", "objects"}
    if unknown:
        key = sorted(unknown)[0]
        raise fail(key, raw[key], "unknown key")
    if "objects" not in raw:
        raise fail("objects", None, "missing: a scene needs [[objects]]")
    if not isinstance(raw["objects"], list):
        raise fail("objects", raw["objects"], "must be a list of tables ([[objects]])")
    if not isinstance(raw.get("rooms", []), list):
        raise fail("rooms", raw["rooms"], "must be a list of tables ([[rooms]])")
    if "name" in raw and not isinstance(raw["name"], str):
        raise fail("name", raw["name"], "must be a string")
    arena = raw.get("arena", 4.0)
    if not finite_number(arena):
        raise fail("arena", arena, "must be a number of metres")
    objects = []
    for i, entry in enumerate(raw["objects"]):
        where = f"objects[{i}]"
        if not isinstance(entry, dict):
            raise fail(where, entry, "each object is a table")
        for key in _REQUIRED:
            if key not in entry:
                raise fail(f"{where}.{key}", None, "missing")
        for key, value in entry.items():
            if key not in _OBJECT_FIELDS | {"kind"}:
                raise fail(f"{where}.{key}", value, "unknown key")
            if key in _NUMBERS and not finite_number(value):
                raise fail(f"{where}.{key}", value, "must be a finite number")
        try:
            kind = Kind(entry["kind"])
        except ValueError:
            known = ", ".join(k.value for k in Kind)
            raise fail(f"{where}.kind", entry["kind"], f"unknown kind (known: {known})") from None
        args = {k: v for k, v in entry.items() if k != "kind"}
        try:
            objects.append(ObjectSpec(kind=kind, **args))
        except SpecError as exc:
            field = exc.info.get("field", "")
            raise fail(f"{where}.{field}", exc.info.get("value"), exc.message) from None
    try:
        return SceneSpec(
            name=str(raw.get("name", Path(source).stem)),
            objects=tuple(objects),
            robot=_robot(raw.get("robot", {}), "robot", fail),
            watch=_robot(raw["watch"], "learner", fail) if "watch" in raw else None,
            rooms=tuple(_room(r, i, fail) for i, r in enumerate(raw.get("rooms", []))),
            arena=float(arena),
            source=source,
        )
    except SpecError as exc:
        if exc.message.startswith(source):
            raise
        raise fail(
            str(exc.info.get("field", "scene")), exc.info.get("value"), exc.message
        ) from None


def _robot(entry: Any, name: str, fail: Any) -> RobotSpec:
    if not isinstance(entry, dict):
        raise fail(name, entry, "must be a table with x, y and yaw")
    for key, value in entry.items():
        if key not in {"x", "y", "yaw"}:
            raise fail(f"{name}.{key}", value, "unknown key")
        if not finite_number(value):
            raise fail(f"{name}.{key}", value, "must be a finite number")
    return RobotSpec(
        name, float(entry.get("x", 0.0)), float(entry.get("y", 0.0)), float(entry.get("yaw", 0.0))
    )


def _room(entry: Any, index: int, fail: Any) -> Room:
    where = f"rooms[{index}]"
    bounds = entry.get("bounds") if isinstance(entry, dict) else None
    if (
        not isinstance(bounds, list)
        or len(bounds) != 4
        or not all(finite_number(b) for b in bounds)
    ):
        raise fail(f"{where}.bounds", bounds, "must be four numbers [x_min, x_max, y_min, y_max]")
    name = entry.get("name", f"room{index + 1}")
    if not isinstance(name, str) or not name:
        raise fail(f"{where}.name", name, "must be a string")
    return Room(name, *(float(b) for b in bounds))
