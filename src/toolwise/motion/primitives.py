"""The robot's eight motion primitives (the paper's Figure 6) and their model.

Three forward (left arc, straight, right arc), three reverse, and two turns
on the spot. Each is a command (v, omega) held for ``duration`` seconds,
followed by a short stop, so that primitives compose from rest to rest.

A primitive's effect is a :class:`Displacement` in the robot's frame at its
start. :func:`kinematic` predicts it from the unicycle equations; the
Executor calibrates it against the simulator (``executor/calibration.py``)
and the RRT plans with the calibrated means.
"""

from __future__ import annotations

import math
import statistics
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

Pose = tuple[float, float, float]


@dataclass(frozen=True, slots=True)
class Primitive:
    """A motion command: forward speed (m/s), turn rate (rad/s), and how long."""

    name: str
    v: float
    omega: float
    duration: float


STOP_S = 0.15  # s of standing still after every primitive, so that it ends at rest

ROBOT_PRIMITIVES: tuple[Primitive, ...] = (
    Primitive("forward-left", 0.3, 0.8, 0.5),
    Primitive("forward", 0.3, 0.0, 0.5),
    Primitive("forward-right", 0.3, -0.8, 0.5),
    Primitive("reverse-left", -0.2, -0.8, 0.5),
    Primitive("reverse", -0.2, 0.0, 0.5),
    Primitive("reverse-right", -0.2, 0.8, 0.5),
    Primitive("turn-left", 0.0, 1.2, 0.5),
    Primitive("turn-right", 0.0, -1.2, 0.5),
)


@dataclass(frozen=True, slots=True)
class Displacement:
    """A change of floor pose, in the frame of the pose it starts from."""

    dx: float
    dy: float
    dtheta: float


@dataclass(frozen=True, slots=True)
class CalibratedPrimitive:
    """A primitive with its measured mean displacement and spread."""

    primitive: Primitive
    mean: Displacement
    std: Displacement
    samples: int

    @property
    def name(self) -> str:
        return self.primitive.name


def mean_displacement(samples: Sequence[Displacement]) -> Displacement:
    """Return the component-wise mean of measured displacements."""
    return Displacement(
        statistics.fmean(s.dx for s in samples),
        statistics.fmean(s.dy for s in samples),
        statistics.fmean(s.dtheta for s in samples),
    )


def spread_of(samples: Sequence[Displacement]) -> Displacement:
    """Return the component-wise sample standard deviation (zero for fewer than two)."""
    if len(samples) < 2:
        return Displacement(0.0, 0.0, 0.0)
    return Displacement(
        statistics.stdev(s.dx for s in samples),
        statistics.stdev(s.dy for s in samples),
        statistics.stdev(s.dtheta for s in samples),
    )


def kinematic(primitive: Primitive) -> Displacement:
    """Return the unicycle model's displacement for ``primitive`` (no stop, no slip)."""
    v, w, t = primitive.v, primitive.omega, primitive.duration
    if abs(w) < 1e-9:
        return Displacement(v * t, 0.0, 0.0)
    return Displacement(v / w * math.sin(w * t), v / w * (1 - math.cos(w * t)), w * t)


def uncalibrated(
    primitives: tuple[Primitive, ...] = ROBOT_PRIMITIVES,
) -> tuple[CalibratedPrimitive, ...]:
    """Return the primitives with their kinematic displacement and no spread."""
    zero = Displacement(0.0, 0.0, 0.0)
    return tuple(CalibratedPrimitive(p, kinematic(p), zero, 0) for p in primitives)


def compose(pose: Pose, d: Displacement) -> Pose:
    """Return the pose reached from ``pose`` by displacement ``d``."""
    x, y, th = pose
    c, s = math.cos(th), math.sin(th)
    return (x + c * d.dx - s * d.dy, y + s * d.dx + c * d.dy, wrap(th + d.dtheta))


def relative(start: Pose, end: Pose) -> Displacement:
    """Return the displacement from ``start`` to ``end``, in ``start``'s frame."""
    c, s = math.cos(start[2]), math.sin(start[2])
    dx, dy = end[0] - start[0], end[1] - start[1]
    return Displacement(c * dx + s * dy, -s * dx + c * dy, wrap(end[2] - start[2]))


def wrap(angle: float) -> float:
    """Return ``angle`` in (-pi, pi]."""
    return math.remainder(angle, 2 * math.pi)


def edge_points(poses: np.ndarray, d: Displacement, n: int) -> np.ndarray:
    """Return ``n`` poses along each edge from ``poses`` (N, 3) by ``d``, ends included.

    The path between is an arc of constant curvature that ends exactly at the
    calibrated displacement, the shape the robot's constant (v, omega) drives.
    Returns an array of shape (N, n, 3).
    """
    fractions = np.linspace(1.0 / n, 1.0, n)
    chord = math.hypot(d.dx, d.dy)
    if abs(d.dtheta) < 1e-6 or chord < 1e-9:
        local_x = fractions * d.dx
        local_y = fractions * d.dy
    else:
        # An arc whose chord is the displacement and turns by dtheta.
        radius = chord / (2 * math.sin(d.dtheta / 2))
        phi = fractions * d.dtheta
        bend = math.atan2(d.dy, d.dx) - d.dtheta / 2
        arc_x = radius * np.sin(phi)
        arc_y = radius * (1 - np.cos(phi))
        cb, sb = math.cos(bend), math.sin(bend)
        local_x = cb * arc_x - sb * arc_y
        local_y = sb * arc_x + cb * arc_y
    heading = fractions * d.dtheta
    c, s = np.cos(poses[:, 2])[:, None], np.sin(poses[:, 2])[:, None]
    out = np.empty((len(poses), n, 3))
    out[:, :, 0] = poses[:, 0:1] + c * local_x - s * local_y
    out[:, :, 1] = poses[:, 1:2] + s * local_x + c * local_y
    out[:, :, 2] = poses[:, 2:3] + heading
    return out
