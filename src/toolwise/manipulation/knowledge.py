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
import tempfile
from pathlib import Path
from typing import Any

from toolwise.core.errors import InputError
from toolwise.motion.carrying import CarryPrimitive
from toolwise.motion.tools import ToolPrimitive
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
    data: dict[str, Any] = (
        _read(target) if target.exists() else {"format": FORMAT, "version": VERSION}
    )
    data["tool_primitives"] = with_primitives(
        data.get("tool_primitives", []), tool, obj, primitives
    )
    write_atomically(target, json.dumps(data, indent=1))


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
    try:
        return find_carrying(_read(path)["carry_primitives"], tool, loads)
    except (KeyError, TypeError, ValueError) as exc:
        raise InputError(f"{path}: its carrying primitives do not check out ({exc})") from None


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
    write_atomically(target, json.dumps(data, indent=1))


def write_atomically(path: str | Path, text: str) -> None:
    """Write a knowledge file whole or not at all: a temporary file beside it, then a rename."""
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", dir=target.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _read(path: str | Path) -> dict[str, Any]:
    try:
        data = json.loads(Path(path).read_text())
    except FileNotFoundError:
        return {"format": FORMAT, "version": VERSION, "tool_primitives": [], "carry_primitives": []}
    except (OSError, json.JSONDecodeError) as exc:
        raise InputError(f"{path}: not a knowledge file ({exc})") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise InputError(f"{path}: not a toolwise knowledge file")
    if data.get("version") != VERSION:
        raise InputError(f"{path}: knowledge version {data.get('version')!r}, expected {VERSION}")
    data.setdefault("tool_primitives", [])
    data.setdefault("carry_primitives", [])
    return data
