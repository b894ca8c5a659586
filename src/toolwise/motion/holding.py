"""The robot holding a tool: where the tool's tip is, and the discs that cover it.

The tool-use Motion Generator (:mod:`.generator`) checks the robot's body
against every obstacle and the held tool against only those low enough to
hit it (:class:`Both`); a pushed object is checked on its own
(:func:`object_discs`). Tool and object are covered a little narrower than
they are, since each may slide along a wall it touches.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from toolwise.motion.geometry import Footprint, Workspace
from toolwise.motion.primitives import Displacement, Pose, compose, wrap

GAP = 0.004  # m between the tool's tip and the face at a contact (as in the experiments)
OBJECT_SLACK_M = 0.01
TOOL_SLACK_M = 0.005


@dataclass(frozen=True, slots=True)
class HeldTool:
    """The tool in the gripper: where its tip is in the robot's frame, and its size.

    The tip (the far end, working point 0) pushes what is ahead of it. A tool
    may have more working points (``points``), each a pose in the tip's frame
    whose heading is the way it pushes: the inside of a hook's tip, facing
    back toward the robot, pulls what is behind it when the robot reverses.
    ``reaches`` says how far each of those points' faces runs either side of
    it, across the tool: an object is caught anywhere along it. ``bumps`` are
    discs (x, y, radius) in the tip's frame that cover what stands out beside
    the handle (that tip).
    """

    tip: Displacement  # of the tip, with the heading of the tool's axis
    length: float
    width: float
    points: tuple[Displacement, ...] = ()  # working points 1, 2, ...
    bumps: tuple[tuple[float, float, float], ...] = ()
    reaches: tuple[float, ...] = ()  # m, of each of ``points``' faces, either side of it

    def reach(self, k: int) -> float:
        """How far working point ``k``'s face runs either side of it (0 for the tip)."""
        return 0.0 if k == 0 else self.reaches[k - 1]

    def tip_pose(self, robot: Pose) -> Pose:
        return compose(robot, self.tip)

    def robot_for_tip(self, tip: Pose) -> Pose:
        """Return the robot pose that puts the tip at ``tip`` (heading included)."""
        return self.robot_for_point(tip, 0)

    def point(self, k: int) -> Displacement:
        """Working point ``k`` in the robot's frame, heading the way it pushes."""
        if k == 0:
            return self.tip
        if not 0 < k <= len(self.points):
            raise ValueError(f"the tool has no working point {k}")
        x, y, th = compose((self.tip.dx, self.tip.dy, self.tip.dtheta), self.points[k - 1])
        return Displacement(x, y, th)

    def point_pose(self, robot: Pose, k: int) -> Pose:
        return compose(robot, self.point(k))

    def robot_for_point(self, pose: Pose, k: int) -> Pose:
        """Return the robot pose that puts working point ``k`` at ``pose``."""
        at = self.point(k)
        heading = wrap(pose[2] - at.dtheta)
        c, s = math.cos(heading), math.sin(heading)
        return (
            pose[0] - (c * at.dx - s * at.dy),
            pose[1] - (s * at.dx + c * at.dy),
            heading,
        )

    def pushes(self, robot: Pose, k: int) -> float:
        """The heading working point ``k`` pushes along, for the robot at ``robot``,
        taking the tool's axis as the robot's heading (as the plan does)."""
        if k == 0:
            return robot[2]
        return wrap(robot[2] + self.point(k).dtheta - self.tip.dtheta)

    def straight(self) -> HeldTool:
        """The same tool held straight ahead, its tip as far from the robot."""
        ahead = Displacement(math.hypot(self.tip.dx, self.tip.dy), 0.0, 0.0)
        return HeldTool(ahead, self.length, self.width, self.points, self.bumps, self.reaches)


class Both:
    """The robot's body against every obstacle, and the tool against the low ones."""

    def __init__(self, body: Workspace, tool: Workspace) -> None:
        self.body, self.tool, self.bounds = body, tool, body.bounds

    def clearance_ok(self, x: float, y: float, yaw: float) -> bool:
        return self.body.clearance_ok(x, y, yaw) and self.tool.clearance_ok(x, y, yaw)

    def valid(self, poses: np.ndarray) -> np.ndarray:
        both: np.ndarray = self.body.valid(poses) & self.tool.valid(poses)
        return both


def tool_discs(held: HeldTool) -> tuple[tuple[float, float, float], ...]:
    """Discs along the tool, in the robot's frame, ending at its tip; ``TOOL_SLACK_M``
    narrower than the tool, which may slide along a wall it touches."""
    radius = max(held.width / 2 - TOOL_SLACK_M, 0.01)
    count = max(2, int(math.ceil(held.length / (1.5 * radius))))
    c, s = math.cos(held.tip.dtheta), math.sin(held.tip.dtheta)
    out = []
    for k in range(count):
        back = radius + (held.length - 2 * radius) * k / (count - 1)
        out.append((held.tip.dx - c * back, held.tip.dy - s * back, radius))
    for x, y, r in held.bumps:
        out.append((held.tip.dx + c * x - s * y, held.tip.dy + s * x + c * y, r))
    return tuple(out)


def object_discs(half: tuple[float, float]) -> Footprint:
    """Discs covering an object's footprint, in its own frame, less ``OBJECT_SLACK_M``:
    a pushed object slides along a wall it touches (the model's small sideways
    drift per push would otherwise wedge it into a tube's walls)."""
    radius = max(min(half) - OBJECT_SLACK_M, 0.005)
    long_axis = 0 if half[0] >= half[1] else 1
    extent = max(half) - radius
    count = max(1, int(math.ceil(2 * extent / radius)) + 1)
    discs = []
    for k in range(count):
        t = -extent + 2 * extent * k / max(1, count - 1) if count > 1 else 0.0
        discs.append((t, 0.0, radius) if long_axis == 0 else (0.0, t, radius))
    return Footprint(tuple(discs))


def clear_of_object(
    poses: np.ndarray, obj: Pose, half: tuple[float, float], held: HeldTool
) -> np.ndarray:
    """For poses of shape (..., 3): whether the tool's discs stay out of the object."""
    return discs_clear_of_object(poses, obj, half, np.array(tool_discs(held)))


class AvoidingObject:
    """A space that also keeps the robot's body off the object, where the object
    lies now: moving freely, the robot goes round it (a tool carried high passes
    over it, and ``space`` checks the tool)."""

    def __init__(self, space: Both, obj: Pose, half: tuple[float, float], body: Footprint) -> None:
        self.space, self.obj, self.half, self.bounds = space, obj, half, space.bounds
        self._discs = np.array(body.discs, dtype=float)

    def clearance_ok(self, x: float, y: float, yaw: float) -> bool:
        return bool(self.valid(np.array([[x, y, yaw]]))[0])

    def valid(self, poses: np.ndarray) -> np.ndarray:
        ok: np.ndarray = self.space.valid(poses) & discs_clear_of_object(
            poses, self.obj, self.half, self._discs
        )
        return ok


def discs_clear_of_object(
    poses: np.ndarray, obj: Pose, half: tuple[float, float], discs: np.ndarray
) -> np.ndarray:
    """For poses of shape (..., 3): whether discs (x, y, r) in the robot's frame stay
    out of the object's footprint."""
    flat = poses.reshape(-1, 3)
    c, s = np.cos(flat[:, 2:3]), np.sin(flat[:, 2:3])
    wx = flat[:, 0:1] + c * discs[:, 0] - s * discs[:, 1]
    wy = flat[:, 1:2] + s * discs[:, 0] + c * discs[:, 1]
    oc, os_ = math.cos(obj[2]), math.sin(obj[2])
    lx = np.abs(oc * (wx - obj[0]) + os_ * (wy - obj[1]))
    ly = np.abs(-os_ * (wx - obj[0]) + oc * (wy - obj[1]))
    ox, oy = np.maximum(lx - half[0], 0.0), np.maximum(ly - half[1], 0.0)
    clear: np.ndarray = (ox * ox + oy * oy >= (discs[:, 2] - GAP / 2) ** 2).all(axis=1)
    return clear.reshape(poses.shape[:-1])
