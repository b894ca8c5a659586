"""Learned tool primitives on disk: versioned JSON, one entry per (tool, object) pair.

::

    {"format": "toolwise-knowledge", "version": 1,
     "tool_primitives": [{"tool": "stick1", "object": "reward",
                          "tool_size_m": [0.8, 0.03, 0.03],
                          "object_size_m": [0.06, 0.06, 0.06],
                          "primitives": [ToolPrimitive.to_json(), ...]}]}

Primitives depend on the shapes, not the names, so an entry is found by the
sizes of the tool and the object. Carrying primitives (a tray and its loads,
``CarryPrimitive.to_json()``) are kept under ``"carry_primitives"``, found by
the tray's size, rim and orientation and the sizes of the loads on it.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

from toolwise.core.errors import InputError, KnowledgeError
from toolwise.core.files import read_text, write_text
from toolwise.core.logic import finite_number
from toolwise.motion.carrying import CarryPrimitive
from toolwise.motion.tools import FACES, ToolPrimitive
from toolwise.world.objects import ObjectSpec

FORMAT = "toolwise-knowledge"
VERSION = 1


def _size(spec: ObjectSpec) -> list[float]:
    return [round(spec.length, 4), round(spec.width, 4), round(spec.height, 4)]


def find_primitives(
    entries: list[dict[str, Any]], tool: ObjectSpec, obj: ObjectSpec
) -> tuple[ToolPrimitive, ...] | None:
    """Return the primitives among ``entries`` for this tool's and object's shapes, if any."""
    for entry in entries:
        if entry["tool_size_m"] == _size(tool) and entry["object_size_m"] == _size(obj):
            return tuple(ToolPrimitive.from_json(p) for p in entry["primitives"])
    return None


def with_primitives(
    entries: list[dict[str, Any]],
    tool: ObjectSpec,
    obj: ObjectSpec,
    primitives: tuple[ToolPrimitive, ...],
) -> list[dict[str, Any]]:
    """Return ``entries`` with this tool's and object's entry added or replaced."""
    kept = [
        e
        for e in entries
        if not (e["tool_size_m"] == _size(tool) and e["object_size_m"] == _size(obj))
    ]
    kept.append(
        {
            "tool": tool.name,
            "object": obj.name,
            "tool_size_m": _size(tool),
            "object_size_m": _size(obj),
            "primitives": [p.to_json() for p in primitives],
        }
    )
    return kept


def load_primitives(
    path: str | Path, tool: ObjectSpec, obj: ObjectSpec
) -> tuple[ToolPrimitive, ...] | None:
    """Return the primitives stored for this tool's and object's shapes, if any."""
    return find_primitives(_read(path)["tool_primitives"], tool, obj)


def save_primitives(
    path: str | Path, tool: ObjectSpec, obj: ObjectSpec, primitives: tuple[ToolPrimitive, ...]
) -> None:
    """Add (or replace) the entry for this tool and object, keeping everything else."""
    target = Path(path)
    data = _read(target)
    data["tool_primitives"] = with_primitives(data["tool_primitives"], tool, obj, primitives)
    write_text(target, json.dumps(data, indent=1))


def _carry_key(tool: ObjectSpec, loads: list[ObjectSpec]) -> dict[str, Any]:
    return {
        "tool_size_m": _size(tool),
        "rim_m": round(tool.rim, 4),
        "upside_down": tool.upside_down,
        "load_sizes_m": sorted(_size(o) for o in loads),
    }


def _keyed(entry: dict[str, Any], key: dict[str, Any]) -> bool:
    """Whether a stored entry is the one for ``key``."""
    return {k: entry.get(k) for k in key} == key


def find_carrying(
    entries: list[dict[str, Any]], tool: ObjectSpec, loads: list[ObjectSpec]
) -> tuple[CarryPrimitive, ...] | None:
    """Return the carrying primitives among ``entries`` for this tray and its loads, if any."""
    key = _carry_key(tool, loads)
    for entry in entries:
        if _keyed(entry, key):
            return tuple(CarryPrimitive.from_json(p) for p in entry["primitives"])
    return None


def load_carrying(
    path: str | Path, tool: ObjectSpec, loads: list[ObjectSpec]
) -> tuple[CarryPrimitive, ...] | None:
    """Return the carrying primitives stored for this tray and its loads, if any."""
    return find_carrying(_read(path)["carry_primitives"], tool, loads)


def save_carrying(
    path: str | Path,
    tool: ObjectSpec,
    loads: list[ObjectSpec],
    primitives: tuple[CarryPrimitive, ...],
) -> None:
    """Add (or replace) the entry for this tray and its loads, keeping everything else."""
    target = Path(path)
    data = _read(target)
    key = _carry_key(tool, loads)
    entries = [e for e in data["carry_primitives"] if not _keyed(e, key)]
    entries.append({"tool": tool.name, **key, "primitives": [p.to_json() for p in primitives]})
    data["carry_primitives"] = entries
    write_text(target, json.dumps(data, indent=1))


def read_store(path: str | Path, *, missing_ok: bool = False) -> dict[str, Any]:
    """Read a knowledge file and check all of it that this box owns; the one loader.

    Every command that reads a knowledge file comes through here (the agent's
    :meth:`~toolwise.agent.knowledge.KnowledgeBase.load` checks the actions
    and concepts on top). A missing file is an empty store when ``missing_ok``.
    """
    source = str(path)
    if missing_ok and not os.path.lexists(source):
        return {"format": FORMAT, "version": VERSION, "tool_primitives": [], "carry_primitives": []}
    try:
        text = read_text(source, "knowledge file")
    except InputError as exc:
        raise KnowledgeError(exc.message) from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise KnowledgeError(f"{source}:{exc.lineno}: not JSON ({exc.msg})") from None
    except RecursionError:
        raise KnowledgeError(f"{source}: nested too deeply to be a knowledge file") from None
    try:
        check_store(data)
    except KnowledgeError as exc:
        raise KnowledgeError(f"{source}: {exc}") from None
    store: dict[str, Any] = data
    return store


def check_store(data: Any) -> None:
    """Check the format, the version and every primitive entry; fill in missing lists."""
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise KnowledgeError("not a toolwise knowledge file")
    if data.get("version") != VERSION:
        raise KnowledgeError(f"knowledge version {data.get('version')!r}, expected {VERSION}")
    for key, check in (("tool_primitives", _tool_entry), ("carry_primitives", _carry_entry)):
        entries = data.setdefault(key, [])
        if not isinstance(entries, list):
            raise KnowledgeError(f"'{key}' must be a list")
        for k, entry in enumerate(entries):
            try:
                if not isinstance(entry, dict):
                    raise TypeError("not an object")
                _finite(entry)
                check(entry)
            except (KeyError, TypeError, ValueError) as exc:
                raise KnowledgeError(f"{key}[{k}] does not check out ({_why(exc)})") from None


def _tool_entry(entry: dict[str, Any]) -> None:
    if not isinstance(entry["tool"], str) or not isinstance(entry["object"], str):
        raise TypeError("'tool' and 'object' must be names")
    _sizes(entry["tool_size_m"], "tool_size_m")
    _sizes(entry["object_size_m"], "object_size_m")
    for p in _entries(entry["primitives"]):
        primitive = ToolPrimitive.from_json(p)
        if not 0 <= primitive.contact.face < FACES or primitive.trials < 1:
            raise ValueError(f"primitive {primitive.name}: no face {primitive.contact.face}")


def _carry_entry(entry: dict[str, Any]) -> None:
    _sizes(entry["tool_size_m"], "tool_size_m")
    if not isinstance(entry["rim_m"], int | float) or not isinstance(entry["upside_down"], bool):
        raise TypeError("'rim_m' must be a number and 'upside_down' true or false")
    loads = entry["load_sizes_m"]
    if not isinstance(loads, list):
        raise TypeError("'load_sizes_m' must be a list")
    for size in loads:
        _sizes(size, "load_sizes_m")
    for p in _entries(entry["primitives"]):
        CarryPrimitive.from_json(p)


def _sizes(value: Any, key: str) -> None:
    if not (
        isinstance(value, list)
        and len(value) == 3
        and all(isinstance(v, int | float) and not isinstance(v, bool) and v > 0 for v in value)
    ):
        raise ValueError(f"'{key}' must be three sizes in metres, above 0")


def _entries(value: Any) -> list[dict[str, Any]]:
    if not isinstance(value, list) or not all(isinstance(p, dict) for p in value):
        raise TypeError("'primitives' must be a list of objects")
    return value


def _finite(value: Any) -> None:
    """Every number in ``value``, however deep, is finite (and no int too big for a float)."""
    if isinstance(value, int | float) and not isinstance(value, bool) and not finite_number(value):
        raise ValueError(f"a number is {value}")
    if isinstance(value, dict):
        for v in value.values():
            _finite(v)
    elif isinstance(value, list):
        for v in value:
            _finite(v)


def _why(exc: Exception) -> str:
    return f"no {exc}" if isinstance(exc, KeyError) else str(exc)


def _read(path: str | Path) -> dict[str, Any]:
    return read_store(path, missing_ok=True)
