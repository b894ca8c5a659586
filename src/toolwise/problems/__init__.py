"""The tool-use problems: stick and tube, ramp, tray.

Each problem is a subpackage that knows its a-priori actions and, as later
issues add them, its scenes, rival and ground truth. Problems register here
by name; nothing scans for them.
"""

from __future__ import annotations

import importlib
from types import ModuleType

from toolwise.core.errors import InputError

PROBLEMS: dict[str, str] = {
    "stick-tube": "toolwise.problems.stick_tube",
}


def get_problem(name: str) -> ModuleType:
    """Return the module of the problem registered as ``name``."""
    if name not in PROBLEMS:
        known = ", ".join(sorted(PROBLEMS))
        raise InputError(f"unknown problem {name!r} (known: {known})")
    return importlib.import_module(PROBLEMS[name])
