"""Up on a platform: where the robot stands, and how it gets at an object up there.

Part of the Executor's hand-coded behaviours (``pickup`` uses it). Up there
the free-floor planner does not apply: the edge is a drop, not an obstacle
the RRT knows. The feedback controller alone takes the robot, slowly, to a
pre-grasp pose ``ON_TOP_BACK_M`` behind a grasp pose (far enough that
turning there does not sweep the object away), then straight in.
"""

from __future__ import annotations

import math

from toolwise.core.primitive import PrimitiveState
from toolwise.executor.drive import averaged, drive_in, pose_of, steer_to
from toolwise.motion.primitives import Pose, wrap
from toolwise.perception.predicates import PREDICATES, View
from toolwise.world.interface import RobotInterface
from toolwise.world.objects import Kind
from toolwise.world.scene import SceneSpec

ON_TOP_BACK_M = 0.3  # m behind a grasp pose on a platform, where the robot turns
ON_TOP_EDGE_M = 0.25  # m a pose on a platform keeps from its edge: the chassis' half length


def standing_on(state: PrimitiveState, scene: SceneSpec) -> str | None:
    """Return the platform the robot stands on, if any: where ``on(robot, P)`` holds."""
    view = View(scene, state)
    for platform in scene.of_kind(Kind.PLATFORM):
        if PREDICATES["on"].holds(view, scene.robot.name, platform.name):
            return platform.name
    return None


def approach_on_top(
    robot: RobotInterface, scene: SceneSpec, platform: str, grasps: list[Pose], first: int = 0
) -> bool:
    """Reach one of ``grasps`` (an object's grasp poses) on ``platform``; return whether it did.

    Of the grasp poses whose way in stays on the platform, the one that
    needs the least turning comes first; ``first`` starts at a later one
    (after a grasp that did not hold, another).
    """
    here = pose_of(averaged(robot), scene.robot.name)
    top = scene.object(platform)

    def turning(g: Pose) -> float:  # from facing the object to facing it from this side
        return abs(wrap(g[2] - math.atan2(g[1] - here[1], g[0] - here[0])))

    def back_of(g: Pose) -> Pose:
        return (g[0] - ON_TOP_BACK_M * math.cos(g[2]), g[1] - ON_TOP_BACK_M * math.sin(g[2]), g[2])

    def on_top(p: Pose) -> bool:
        c, s = math.cos(top.yaw), math.sin(top.yaw)
        dx, dy = p[0] - top.x, p[1] - top.y
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        return (
            abs(lx) <= top.length / 2 - ON_TOP_EDGE_M and abs(ly) <= top.width / 2 - ON_TOP_EDGE_M
        )

    poses = sorted(grasps, key=turning)
    ways = [g for g in poses if on_top(back_of(g))] or poses
    if not ways:
        return False
    grasp = ways[first % len(ways)]
    back = back_of(grasp)
    far = math.dist(here[:2], back[:2]) / 0.1 + 8.0
    name = scene.robot.name
    steer_to(robot, back, name=name, tolerance_m=0.015, tolerance_rad=0.03, timeout_s=far)
    arrived, _ = drive_in(robot, grasp, name=name, tolerance_m=0.01, tolerance_rad=0.04)
    return arrived
