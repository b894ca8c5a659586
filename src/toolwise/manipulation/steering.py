"""A straight push as the robot carries it out: the pushing tip steered along a line.

A small turn of the robot swings a long tool's tip a long way, and a robot
pushing something heavy drifts to one side; so a straight push does not run
the primitive open loop, it drives the tip a given distance along a line (a
point and a heading), steering it back onto the line as it goes. The contact
experiments measure straight pushes this way, and the attempt executes them
this way, so the primitives learned are those of the motion executed.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from toolwise.core.primitive import PrimitiveState
from toolwise.executor.drive import averaged
from toolwise.motion.primitives import Pose, Primitive, wrap
from toolwise.world.interface import RobotInterface

MAX_OMEGA = 0.6  # rad/s
LATERAL_GAIN = 2.0  # rad/s per m off the line
HEADING_GAIN = 1.5  # rad/s per rad off the line's heading
MAX_INTEGRAL_RAD_S = 0.2  # the most the summed error turns the robot by
SETTLE_S = 0.2


def steered(primitive: Primitive) -> bool:
    """Whether the primitive is a straight push forward, carried out by :func:`tip_along`."""
    return primitive.omega == 0.0 and primitive.v > 0.0


def tip_along(
    robot: RobotInterface,
    tip_of: Callable[[PrimitiveState], Pose],
    line: Pose,
    distance: float,
    speed: float = 0.12,
    control_dt: float = 0.05,
    integral_gain: float = 0.0,
) -> PrimitiveState:
    """Drive the tip (``tip_of`` an observation) ``distance`` further along ``line``,
    steering it onto the line; return the observation once the robot has stopped.

    With ``integral_gain`` (rad/s per m s off the line) the steering also turns
    by the error summed over the drive, which takes out the centimetre or two a
    tool held a little askew in the grip otherwise stays off to one side.
    """
    c, s = math.cos(line[2]), math.sin(line[2])
    tip = tip_of(averaged(robot))
    start = (tip[0] - line[0]) * c + (tip[1] - line[1]) * s
    waited, limit = 0.0, abs(distance) / speed + 3.0
    summed = 0.0
    while waited < limit:
        tip = tip_of(averaged(robot))
        along = (tip[0] - line[0]) * c + (tip[1] - line[1]) * s
        if along - start >= distance:
            break
        lateral = -(tip[0] - line[0]) * s + (tip[1] - line[1]) * c
        turn = wrap(tip[2] - line[2])
        summed += lateral * control_dt
        held = max(-MAX_INTEGRAL_RAD_S, min(MAX_INTEGRAL_RAD_S, integral_gain * summed))
        omega = -LATERAL_GAIN * lateral - HEADING_GAIN * turn - held
        robot.drive(speed, max(-MAX_OMEGA, min(MAX_OMEGA, omega)))
        robot.advance(control_dt)
        waited += control_dt
    robot.drive(0.0, 0.0)
    return robot.advance(SETTLE_S)
