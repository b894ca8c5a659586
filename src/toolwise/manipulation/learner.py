"""From contact trials to at most eight tool primitives (the paper's section 6.2).

Trials are grouped by (contact, robot primitive); each group becomes one
candidate :class:`~toolwise.motion.tools.ToolPrimitive`, the mean of its
tool and object displacements with the spread of the object's.

* **Culling.** A candidate that moves the object's centre less than
  ``cull_m`` and turns it less than ``cull_rad`` barely moves it, and goes.
* **Similarity.** Two candidates are similar when they run the same robot
  primitive with the same working point at the same face of the object and
  move the object the same way:
  their object displacements (both in that face's contact frame) differ by
  less than ``similar_m`` in position and ``similar_rad`` in heading.
  Candidates are taken pushes along first (those that take the object within
  ``ALONG_RAD`` of the way the tool pushes, not swept aside by a tool that
  turns), strong pushes first among those (those that move the object at
  least ``STRONG`` of the furthest any does), and among them the simplest
  contact first (the tool square to the face, then at its middle), then the
  furthest; one similar to a kept primitive is dropped, until
  ``max_kept`` are kept. The first candidate of each face in that order is
  taken before all the others, so every face that moves the object keeps a
  primitive, strong or not (with a tool of several working points, every
  face at every point: a hook's tip pushes, its inside pulls). Keeping faces
  apart lets the Motion Generator push from whichever side is free, and in
  whichever direction it must.

Ties are broken by name, so the same trials always give the same primitives.
"""

from __future__ import annotations

import math
from collections import defaultdict

from toolwise.manipulation.experiments import Trial
from toolwise.motion.primitives import Displacement, mean_displacement, spread_of, wrap
from toolwise.motion.tools import Contact, ToolPrimitive

MAX_KEPT = 8
CULL_M = 0.01
CULL_RAD = 0.05
SIMILAR_M = 0.03
SIMILAR_RAD = 0.5
STRONG = 2 / 3  # of the furthest any candidate moves the object: a strong push
ALONG_RAD = math.pi / 4  # off the way the tool pushes that the object may go, pushed along


def learn_tool_primitives(
    trials: list[Trial],
    max_kept: int = MAX_KEPT,
    cull_m: float = CULL_M,
    cull_rad: float = CULL_RAD,
    similar_m: float = SIMILAR_M,
    similar_rad: float = SIMILAR_RAD,
) -> tuple[ToolPrimitive, ...]:
    """Return the kept tool primitives, the one that moves the object most first.

    Each working point of the tool is a tool of its own: at most ``max_kept`` are
    kept for each (a hook's tip pushes and its inside pulls), the tip's first.
    """
    points = sorted({t.contact.point for t in trials})
    kept = [
        p
        for point in points
        for p in _kept(
            [t for t in trials if t.contact.point == point],
            max_kept,
            cull_m,
            cull_rad,
            similar_m,
            similar_rad,
        )
    ]
    return tuple(
        ToolPrimitive(f"T{i + 1}", p.primitive, p.contact, p.tool, p.object, p.spread, p.trials)
        for i, p in enumerate(kept)
    )


def _kept(
    trials: list[Trial],
    max_kept: int,
    cull_m: float,
    cull_rad: float,
    similar_m: float,
    similar_rad: float,
) -> list[ToolPrimitive]:
    """The candidates kept from one working point's trials, in order: faces and names
    need not say which point, since it is the same for all of them."""
    groups: dict[tuple[Contact, str], list[Trial]] = defaultdict(list)
    for trial in trials:
        groups[(trial.contact, trial.primitive)].append(trial)
    candidates = []
    for (contact, primitive), group in groups.items():
        tool = mean_displacement([t.tool for t in group])
        obj = mean_displacement([t.object for t in group])
        spread = spread_of([t.object for t in group])
        if math.hypot(obj.dx, obj.dy) < cull_m and abs(obj.dtheta) < cull_rad:
            continue
        name = f"{primitive}@f{contact.face}o{contact.offset:+.3f}a{contact.angle:+.2f}"
        candidates.append(ToolPrimitive(name, primitive, contact, tool, obj, spread, len(group)))
    best = max((c.moves_object_m for c in candidates), default=0.0)
    candidates.sort(
        key=lambda c: (
            not _along(c),
            c.moves_object_m < STRONG * best,
            abs(c.contact.angle),
            abs(c.contact.offset),
            -c.moves_object_m,
            abs(c.object.dtheta),
            c.name,
        )
    )
    # The first candidate of each face comes first, so that every face the object
    # can be pushed by is kept (a heavy ramp moves furthest pushed at its sides,
    # but only a push at its toe takes it where it is wanted).
    firsts = [next(c for c in candidates if c.contact.face == f) for f in _faces(candidates)]
    candidates = firsts + [c for c in candidates if c not in firsts]
    kept: list[ToolPrimitive] = []
    for candidate in candidates:
        if len(kept) >= max_kept:
            break
        if any(
            other.primitive == candidate.primitive
            and other.contact.face == candidate.contact.face
            and _close(candidate.object, other.object, similar_m, similar_rad)
            for other in kept
        ):
            continue
        kept.append(candidate)
    return kept


def _along(candidate: ToolPrimitive) -> bool:
    """Whether the candidate takes the object the way its working point pushes, to
    within ``ALONG_RAD``: not swept off to one side by a turning tool."""
    d = candidate.object
    return abs(wrap(math.atan2(d.dy, d.dx) - candidate.contact.angle)) < ALONG_RAD


def _faces(candidates: list[ToolPrimitive]) -> list[int]:
    """The faces the candidates push, in the order of their first candidate."""
    return list(dict.fromkeys(c.contact.face for c in candidates))


def _close(a: Displacement, b: Displacement, metres: float, radians: float) -> bool:
    return math.hypot(a.dx - b.dx, a.dy - b.dy) < metres and abs(a.dtheta - b.dtheta) < radians
