"""Small 2-D geometry for predicates: frames and distances between footprints."""

from __future__ import annotations

import math

from toolwise.core.primitive import BodyState

Point = tuple[float, float]


def to_local(body: BodyState, x: float, y: float) -> Point:
    """Return world point (x, y) in the floor frame of ``body``."""
    c, s = math.cos(body.yaw), math.sin(body.yaw)
    dx, dy = x - body.x, y - body.y
    return (c * dx + s * dy, -s * dx + c * dy)


def rectangle(cx: float, cy: float, yaw: float, half_l: float, half_w: float) -> list[Point]:
    """Return the corners of an oriented rectangle."""
    c, s = math.cos(yaw), math.sin(yaw)
    return [
        (cx + c * dx - s * dy, cy + s * dx + c * dy)
        for dx, dy in ((half_l, half_w), (half_l, -half_w), (-half_l, -half_w), (-half_l, half_w))
    ]


def polygon_distance(a: list[Point], b: list[Point]) -> float:
    """Return the distance between two convex polygons; 0 when they overlap."""
    if overlaps(a, b):
        return 0.0
    return min(
        min(_point_segment(p, q0, q1) for p in a for q0, q1 in _edges(b)),
        min(_point_segment(p, q0, q1) for p in b for q0, q1 in _edges(a)),
    )


def _edges(poly: list[Point]) -> list[tuple[Point, Point]]:
    return [(poly[i], poly[(i + 1) % len(poly)]) for i in range(len(poly))]


def overlaps(a: list[Point], b: list[Point]) -> bool:
    """Whether two convex polygons overlap (touching counts): no edge of either
    separates them."""
    for poly in (a, b):
        for (x0, y0), (x1, y1) in _edges(poly):
            axis = (y0 - y1, x1 - x0)
            pa = [axis[0] * x + axis[1] * y for x, y in a]
            pb = [axis[0] * x + axis[1] * y for x, y in b]
            if max(pa) < min(pb) or max(pb) < min(pa):
                return False
    return True


def _point_segment(p: Point, a: Point, b: Point) -> float:
    ax, ay = b[0] - a[0], b[1] - a[1]
    length2 = ax * ax + ay * ay
    t = (
        0.0
        if length2 == 0
        else max(0.0, min(1.0, ((p[0] - a[0]) * ax + (p[1] - a[1]) * ay) / length2))
    )
    return math.hypot(p[0] - a[0] - t * ax, p[1] - a[1] - t * ay)
