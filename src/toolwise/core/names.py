"""How a constant is written: a plain name, a number, or a quoted string.

Kept apart from :mod:`toolwise.core.syntax`, which reads the whole text
syntax back, so that printing a plan (``str()`` of a constant) needs no
more than this. Part of ``core``; it imports nothing of the project.
"""

from __future__ import annotations

import math
import re

Value = str | int | float

NAME_RE = re.compile(r"[a-z][A-Za-z0-9_]*(?:-[A-Za-z0-9_]+)*\Z")
KEYWORDS = frozenset({"not"})


def format_value(value: Value) -> str:
    """Return ``value`` written so that :func:`parse_term` reads it back exactly."""
    if isinstance(value, bool):
        raise TypeError(f"booleans are not constants: {value!r}")
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise ValueError(f"a numeric constant must be finite, not {value!r}")
        return repr(value)
    if NAME_RE.match(value) and value not in KEYWORDS:
        return value
    import json  # only for a quoted symbol

    return json.dumps(value)
