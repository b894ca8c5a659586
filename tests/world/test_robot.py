"""The robot drives, turns, climbs ramps and holds what it grasps."""

import math

import pytest

from tests.world.helpers import empty_scene, ramp_to_platform, stick_in_gripper
from toolwise.perception.abstract import abstract_state
from toolwise.world.sim import Simulator


def test_it_drives_straight():
    sim = Simulator(empty_scene())
    state = sim.run(0.3, 0.0, 3.0)
    robot = state.body("robot")
    assert 0.8 < robot.x < 0.92
    assert abs(robot.y) < 0.01 and abs(robot.yaw) < 0.02


def test_it_turns_in_place():
    sim = Simulator(empty_scene())
    state = sim.run(0.0, 1.0, 1.5)
    robot = state.body("robot")
    assert math.hypot(robot.x, robot.y) < 0.02
    assert 1.0 < robot.yaw < 1.6


@pytest.mark.parametrize("degrees", [15.0, 26.0])
def test_it_climbs_a_ramp_onto_the_platform(degrees):
    scene = ramp_to_platform(degrees)
    sim = Simulator(scene)
    sim.set_lift(0.2)
    state = sim.run(0.25, 0.0, 7.0)
    facts = {str(a) for a in abstract_state(scene, state).atoms}
    assert "on(robot,platform1)" in facts
    assert "against(ramp1,platform1)" in facts


def test_it_cannot_climb_30_degrees():
    # The steepest slope is written down in world/robot.py; this keeps it true.
    scene = ramp_to_platform(30.0)
    sim = Simulator(scene)
    sim.set_lift(0.2)
    state = sim.run(0.25, 0.0, 7.0)
    assert "on(robot,platform1)" not in {str(a) for a in abstract_state(scene, state).atoms}


def test_a_grasped_stick_stays_in_the_gripper_and_falls_when_released():
    sim = Simulator(stick_in_gripper())
    sim.set_lift(0.0)
    sim.set_gripper(closed=True)
    state = sim.advance(0.5)
    assert state.gripper.held == "stick1" and state.gripper.closed
    sim.set_lift(0.1)
    sim.advance(1.0)
    start = state.body("stick1")
    offset = math.dist(state.body("robot").position[:2], start.position[:2])
    state = sim.run(0.3, 0.0, 2.0)
    state = sim.run(0.0, 0.8, 2.0)
    stick, robot = state.body("stick1"), state.body("robot")
    assert stick.z > 0.09, "the stick is carried off the floor"
    assert abs(math.dist(robot.position[:2], stick.position[:2]) - offset) < 0.01
    assert abs(math.remainder(stick.yaw - robot.yaw, 2 * math.pi)) < 0.02
    sim.set_gripper(closed=False)
    state = sim.advance(1.0)
    assert state.gripper.held is None
    assert state.body("stick1").z < 0.02, "released, the stick falls to the floor"


def test_closing_on_nothing_holds_nothing():
    sim = Simulator(empty_scene())
    sim.set_gripper(closed=True)
    state = sim.advance(0.5)
    assert state.gripper.held is None and state.gripper.opening < 0.01


def test_the_gripper_cannot_reach_into_a_tube():
    from toolwise.world.objects import Kind, ObjectSpec

    tube = ObjectSpec("tube1", Kind.TUBE, 0.8, 0.0, 0.5, 0.12, 0.08)
    reward = ObjectSpec("reward", Kind.BOX, 0.8, 0.0, 0.06, 0.06, 0.06)
    scene = empty_scene(tube, reward)
    sim = Simulator(scene)
    sim.set_gripper(closed=False)
    state = sim.run(0.25, 0.0, 4.0)  # straight into the tube's open end
    assert "in(reward,tube1)" in {str(a) for a in abstract_state(scene, state).atoms}
    assert state.body("robot").x < 0.8 - 0.25 - 0.05, "the robot stops at the mouth"


@pytest.mark.parametrize("side", ["tall end", "side"])
def test_a_ramp_can_be_pushed(side):
    from toolwise.world.objects import Kind, ObjectSpec

    # The robot faces +x; the ramp's tall end (local +x) faces it, or its side does.
    yaw = math.pi if side == "tall end" else math.pi / 2
    ramp = ObjectSpec("ramp1", Kind.RAMP, 0.9, 0.0, 0.5, 0.4, 0.12, yaw=yaw)
    sim = Simulator(empty_scene(ramp))
    sim.set_lift(0.02)
    start = sim.observe().body("ramp1")
    state = sim.run(0.2, 0.0, 5.0)
    moved = state.body("ramp1")
    assert moved.x - start.x > 0.3
    assert abs(math.remainder(moved.yaw - start.yaw, 2 * math.pi)) < 0.3


def test_it_pushes_a_ramp_by_the_lugs_at_its_toe():
    from toolwise.world.objects import Kind, ObjectSpec
    from toolwise.world.robot import FINGER_REACH, GRIPPER_X

    toe = GRIPPER_X + FINGER_REACH + 0.02
    ramp = ObjectSpec("ramp1", Kind.RAMP, toe + 0.25, 0.0, 0.5, 0.5, 0.15)
    sim = Simulator(empty_scene(ramp))
    sim.set_lift(0.0)
    sim.advance(0.5)
    state = sim.run(0.15, 0.0, 5.0)
    assert state.body("ramp1").x > toe + 0.25 + 0.3, "the ramp is pushed along"
    assert state.body("robot").z < 0.01, "the fingers do not ride up the slope"
