"""2-D collision for planning: the robot (and what it holds) against obstacles.

The robot's footprint is a few discs along its axis, which makes a pose
check one vectorised distance computation; a held tool adds discs along the
tool. Obstacles are oriented rectangles. :meth:`Workspace.valid` checks many
poses in one call: a primitive's whole edge, or all eight at once.

Why discs and NumPy, not a geometry library: an RRT extension checks 32
poses (8 primitives, 4 points each) against about 10 rectangles. Measured
here, that takes 68 microseconds as one NumPy operation and 514 with
shapely 2.2's vectorised buffers and STRtree query, 7.6 times as long; so
toolwise has no geometry dependency. ``toolwise bench rrt`` measures the
planner as a whole.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, slots=True)
class Rect:
    """An oriented rectangle on the floor: centre, heading and half sizes (m, rad)."""

    name: str
    x: float
    y: float
    yaw: float
    half_length: float
    half_width: float


@dataclass(frozen=True, slots=True)
class Footprint:
    """Discs (x, y, radius) in the robot's frame that cover the robot."""

    discs: tuple[tuple[float, float, float], ...]

    def with_tool(self, length: float, width: float, start: float) -> Footprint:
        """Return this footprint plus a held tool: discs along +x from ``start``."""
        return self.with_bar((start, 0.0), (start + length, 0.0), width)

    def with_bar(self, a: tuple[float, float], b: tuple[float, float], width: float) -> Footprint:
        """Return this footprint plus a bar ``width`` wide (2 cm at least) from point
        ``a`` to ``b``: discs along it, each a radius in from its ends (a held tool,
        or a hook's tip across the end of its handle)."""
        radius = max(width / 2, 0.02)
        length = float(np.hypot(b[0] - a[0], b[1] - a[1]))
        count = max(1, int(np.ceil(length / (1.5 * radius))))
        ux, uy = (b[0] - a[0]) / length, (b[1] - a[1]) / length
        xs = np.linspace(a[0] + ux * radius, b[0] - ux * radius, count)
        ys = np.linspace(a[1] + uy * radius, b[1] - uy * radius, count)
        return Footprint(
            self.discs + tuple((float(x), float(y), radius) for x, y in zip(xs, ys, strict=True))
        )

    def with_plate(
        self, length: float, width: float, start: float, cell: float = 0.08
    ) -> Footprint:
        """Return this footprint plus a held plate (a tray): the whole rectangle from
        ``start`` along +x, covered by one disc per square cell of at most ``cell``.

        Discs along the axis alone leave a wide plate's edges between them
        uncovered, by a third of its half width: enough to catch a doorway's
        jamb. Each disc covers its cell's corners, so it reaches a little past
        the plate's edge: at most ``(sqrt(2) - 1) / 2`` of a cell.
        """
        along = max(1, int(np.ceil(length / cell)))
        across = max(1, int(np.ceil(width / cell)))
        dx, dy = length / along, width / across
        radius = float(np.hypot(dx, dy) / 2)
        discs = tuple(
            (start + (i + 0.5) * dx, -width / 2 + (j + 0.5) * dy, radius)
            for i in range(along)
            for j in range(across)
        )
        return Footprint(self.discs + discs)


# Chassis, wheels and gripper of toolwise's robot (world/robot.py), with 2 cm to spare.
ROBOT_FOOTPRINT = Footprint(((-0.2, 0.0, 0.21), (0.02, 0.0, 0.21), (0.2, 0.0, 0.13)))
# The same body with each finger as its own small disc (1 cm to spare at the tips), for
# tool use: a stick gripped by its end then reaches 7.5 cm past the body, not 14 cm past
# the one front disc, and a box between the fingers can be taken from beside a wall.
FINGER_FOOTPRINT = Footprint(
    ((-0.2, 0.0, 0.21), (0.02, 0.0, 0.21), (0.22, 0.075, 0.045), (0.22, -0.075, 0.045))
)


class Workspace:
    """The obstacles and bounds a pose must stay clear of."""

    def __init__(
        self,
        obstacles: Sequence[Rect],
        bounds: tuple[float, float, float, float],
        footprint: Footprint = ROBOT_FOOTPRINT,
    ) -> None:
        self.obstacles = tuple(obstacles)
        self.bounds = bounds
        self.footprint = footprint
        self._discs = np.array(footprint.discs, dtype=float)
        if self.obstacles:
            self._centres = np.array([(r.x, r.y) for r in self.obstacles])
            self._cos = np.cos([r.yaw for r in self.obstacles])
            self._sin = np.sin([r.yaw for r in self.obstacles])
            self._half = np.array([(r.half_length, r.half_width) for r in self.obstacles])
        self._reach = float(np.max(np.abs(self._discs[:, 0]) + self._discs[:, 2]))

    def with_footprint(self, footprint: Footprint) -> Workspace:
        return Workspace(self.obstacles, self.bounds, footprint)

    def without(self, names: Sequence[str]) -> Workspace:
        """Return the workspace with the named obstacles taken out."""
        kept = [r for r in self.obstacles if r.name not in set(names)]
        return Workspace(kept, self.bounds, self.footprint)

    def valid(self, poses: np.ndarray) -> np.ndarray:
        """Return, for poses of shape (..., 3), whether each is collision-free."""
        flat = poses.reshape(-1, 3)
        c, s = np.cos(flat[:, 2]), np.sin(flat[:, 2])
        d = self._discs
        wx = flat[:, 0:1] + c[:, None] * d[:, 0] - s[:, None] * d[:, 1]  # (N, K)
        wy = flat[:, 1:2] + s[:, None] * d[:, 0] + c[:, None] * d[:, 1]
        r = d[:, 2]
        x0, x1, y0, y1 = self.bounds
        inside = ((wx - r >= x0) & (wx + r <= x1) & (wy - r >= y0) & (wy + r <= y1)).all(axis=1)
        if not self.obstacles:
            free: np.ndarray = inside.reshape(poses.shape[:-1])
            return free
        px = wx[:, :, None] - self._centres[:, 0]  # (N, K, M)
        py = wy[:, :, None] - self._centres[:, 1]
        lx = np.abs(self._cos * px + self._sin * py)
        ly = np.abs(-self._sin * px + self._cos * py)
        ox = np.maximum(lx - self._half[:, 0], 0.0)
        oy = np.maximum(ly - self._half[:, 1], 0.0)
        hit = (ox * ox + oy * oy < (r[None, :, None]) ** 2).any(axis=(1, 2))
        result: np.ndarray = (inside & ~hit).reshape(poses.shape[:-1])
        return result

    def clearance_ok(self, x: float, y: float, yaw: float) -> bool:
        """Return whether a single pose is collision-free."""
        return bool(self.valid(np.array([[x, y, yaw]]))[0])
