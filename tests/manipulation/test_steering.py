"""Steering a held tool's tip along a line: a tool askew in the grip, on a kinematic robot."""

import math

import pytest

from toolwise.core.primitive import GripperState, PrimitiveState
from toolwise.manipulation.steering import tip_along

REACH = 1.0  # m from the robot to the tip


class Unicycle:
    """A robot that turns and drives exactly as told, holding a tool ``askew`` rad
    off its heading."""

    def __init__(self, askew: float) -> None:
        self.x, self.y, self.th, self.t = 0.0, 0.0, 0.0, 0.0
        self.v = self.omega = 0.0
        self.askew = askew

    def tip(self, _state: PrimitiveState) -> tuple[float, float, float]:
        heading = self.th + self.askew
        return (self.x + REACH * math.cos(heading), self.y + REACH * math.sin(heading), heading)

    def drive(self, v: float, omega: float) -> None:
        self.v, self.omega = v, omega

    def observe(self) -> PrimitiveState:
        return PrimitiveState(self.t, (), GripperState(0.0, 0.0, True, "tool"))

    def advance(self, duration: float) -> PrimitiveState:
        for _ in range(int(round(duration / 0.01))):
            self.x += self.v * math.cos(self.th) * 0.01
            self.y += self.v * math.sin(self.th) * 0.01
            self.th += self.omega * 0.01
            self.t += 0.01
        return self.observe()


def lateral_at_end(askew: float, integral_gain: float) -> float:
    robot = Unicycle(askew)
    line = robot.tip(robot.observe())[:2] + (0.0,)
    tip_along(robot, robot.tip, line, 0.8, integral_gain=integral_gain)  # type: ignore[arg-type]
    return robot.tip(robot.observe())[1] - line[1]


def test_a_tool_askew_in_the_grip_stays_off_the_line_unless_the_error_is_summed():
    assert abs(lateral_at_end(0.0, 0.0)) < 1e-3  # held straight: on the line
    askew = lateral_at_end(0.03, 0.0)
    assert abs(askew) > 0.01  # two centimetres to one side, all the way along
    assert abs(lateral_at_end(0.03, 3.0)) < abs(askew) / 3


@pytest.mark.parametrize("askew", [0.03, -0.03])
def test_summing_the_error_corrects_toward_the_line_either_way(askew):
    assert abs(lateral_at_end(askew, 3.0)) < 0.006
