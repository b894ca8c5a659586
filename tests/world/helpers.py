"""Tiny hand-made scenes for world and perception tests."""

from __future__ import annotations

import math

from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.robot import GRIPPER_X, RobotSpec
from toolwise.world.scene import SceneSpec


def empty_scene(*objects: ObjectSpec, robot: RobotSpec | None = None) -> SceneSpec:
    return SceneSpec("test", tuple(objects), robot or RobotSpec(), arena=4.0)


def stick_in_gripper(length: float = 0.6, width: float = 0.03) -> SceneSpec:
    """A stick lying straight ahead, its rear 4 cm between the open fingers."""
    rear = GRIPPER_X + 0.05
    stick = ObjectSpec(
        "stick1", Kind.STICK, rear + length / 2, 0.0, length, width, 0.03, colour="brown"
    )
    return empty_scene(stick)


def ramp_to_platform(degrees: float, height: float = 0.15, toe: float = 0.6) -> SceneSpec:
    """A ramp of ``degrees`` pushed against a platform ``height`` high, ahead of the robot."""
    length = height / math.tan(math.radians(degrees))
    ramp = ObjectSpec(
        "ramp1", Kind.RAMP, toe + length / 2, 0.0, length, 0.6, height, colour="green"
    )
    platform = ObjectSpec("platform1", Kind.PLATFORM, toe + length + 0.5, 0.0, 1.0, 1.0, height)
    return empty_scene(ramp, platform)
