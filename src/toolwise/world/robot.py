"""The robot: a Pioneer 2DX-like differential drive with a gripper on a lift.

Two driven wheels on one axle, a rear caster, and at the front a palm on a
vertical lift with two sliding fingers. The robot's frame has its origin on
the floor under the middle of the axle, x forward: the kinematic model of the
motion primitives works in this frame. The chassis sits behind the axle, so
the centre of mass stays behind the wheels even with a long stick held out in
front (an earlier layout with the axle under the chassis tipped forward).
The caster is a frictionless sphere; its ``priority`` makes that hold against
the floor, since MuJoCo otherwise takes the larger friction of the two geoms.

Measured in this model (``tests/world/test_robot.py``): driving at 0.25 m/s
with the lift raised, it climbs a ramp of up to 26 degrees onto a platform
0.15 m high; from 27 to 29 degrees it sometimes stalls at the crest, and at
30 degrees it fails. Wheels have friction 2.0 and at most 10 N m of torque.
"""

from __future__ import annotations

from dataclasses import dataclass

WHEEL_RADIUS = 0.08  # m
AXLE_LENGTH = 0.34  # m, between the wheels' contact points
LIFT_RANGE = (0.0, 0.3)  # m, height of the fingers' base above the floor
FINGER_Y = 0.075  # m, each open finger's centre off the robot's axis
FINGER_HALF_THICKNESS = 0.008  # m
FINGER_HALF_GAP = FINGER_Y - FINGER_HALF_THICKNESS  # m, half the open gap (13.4 cm in all)
# Closing, each finger is driven toward FINGER_TRAVEL in from fully open, past
# where the two would meet: that is the squeeze on what they hold. Their
# joints stop them FINGER_STOP in, 3 mm short of meeting, so closed on
# nothing they never touch (and cannot pass through each other and lock).
FINGER_TRAVEL = 0.075  # m
FINGER_STOP = FINGER_HALF_GAP - 0.003  # m
CHASSIS_HALF = (0.2, 0.15, 0.06)
CHASSIS_X = -0.08  # m, chassis centre behind the axle
GRIPPER_X = 0.15  # m, the lift's position ahead of the axle
FINGER_REACH = 0.11  # m, finger tips ahead of the lift
MAX_WHEEL_TORQUE = 10.0  # N m
# With the lift all the way down, palm and fingers clear the floor by a few
# millimetres: low enough to close on a stick lying there, high enough not to drag.
FINGER_Z = 0.026  # m, finger centre above the lift's base
PALM_Z = 0.028  # m
# Collision bits (MuJoCo's contype/conaffinity): objects and the floor are 1
# and touch all three; a robot's body is 2, its fingers 4. An object in the
# grip stops touching the robots (``world/sim.py``): welded to the lift, the
# weld and a contact with the fingers or the chassis would fight, and a
# dragged tray levered a wheel off the floor and set it spinning.
OBJECT_BIT, BODY_BIT, FINGER_BIT = 1, 2, 4
OBJECT_CONTACT = f'contype="{OBJECT_BIT}" conaffinity="{OBJECT_BIT | BODY_BIT | FINGER_BIT}"'
BODY_CONTACT = f'contype="{BODY_BIT}" conaffinity="{BODY_BIT}"'
FINGER_CONTACT = f'contype="{FINGER_BIT}" conaffinity="{FINGER_BIT}"'


@dataclass(frozen=True, slots=True)
class RobotSpec:
    """Where a robot starts: its name and floor pose (m, m, rad)."""

    name: str = "robot"
    x: float = 0.0
    y: float = 0.0
    yaw: float = 0.0


def solids() -> tuple[tuple[float, float, float, float, float, float], ...]:
    """Return the robot's solid boxes as (x, y, z, half x, half y, half z) in its frame.

    The chassis with its wheels, and the palm; the open fingers are left out,
    so an object may start between them, ready to be grasped.
    """
    back = CHASSIS_X - CHASSIS_HALF[0]
    front = CHASSIS_X + CHASSIS_HALF[0]
    body = ((front + back) / 2, 0.0, 0.12, (front - back) / 2, CHASSIS_HALF[1] + 0.04, 0.12)
    palm = (GRIPPER_X, 0.0, PALM_Z, 0.02, 0.11, 0.02)
    return (body, palm)


def footprint_half() -> tuple[float, float, float]:
    """Return the robot's bounding box as (centre x, half length, half width)."""
    front = GRIPPER_X + FINGER_REACH
    back = CHASSIS_X - CHASSIS_HALF[0]
    return ((front + back) / 2, (front - back) / 2, CHASSIS_HALF[1] + 0.04)


def wheel_speeds(v: float, omega: float) -> tuple[float, float]:
    """Return (left, right) wheel angular speeds in rad/s for (v m/s, omega rad/s)."""
    left = (v - omega * AXLE_LENGTH / 2) / WHEEL_RADIUS
    right = (v + omega * AXLE_LENGTH / 2) / WHEEL_RADIUS
    return left, right


def robot_body(spec: RobotSpec) -> str:
    """Return the MJCF ``<body>`` of a robot."""
    n = spec.name
    cx, hx, hy = CHASSIS_X, *CHASSIS_HALF[:2]
    wheel = (
        f'type="cylinder" size="{WHEEL_RADIUS} 0.02" euler="90 0 0" mass="0.5" '
        'friction="2.0 0.01 0.001" rgba=".12 .12 .12 1"'
    )
    return f"""
    <body name="{n}" pos="{spec.x} {spec.y} 0" euler="0 0 {spec.yaw}">
      <freejoint name="{n}_root"/>
      <geom name="{n}_chassis" {BODY_CONTACT}
            type="box" size="{hx} {hy} {CHASSIS_HALF[2]}" pos="{cx} 0 0.15"
            mass="9" rgba="0.75 0.12 0.1 1"/>
      <geom name="{n}_top" {BODY_CONTACT}
            type="box" size="0.12 0.1 0.01" pos="{cx} 0 0.22" mass="0.1"
            rgba="0.15 0.15 0.15 1"/>
      <geom name="{n}_caster" {BODY_CONTACT}
            type="sphere" size="0.03" pos="{cx - 0.16} 0 0.03" mass="0.2"
            condim="1" priority="1" friction="0 0 0" rgba=".2 .2 .2 1"/>
      <body name="{n}_wheel_l" pos="0 {AXLE_LENGTH / 2} {WHEEL_RADIUS}">
        <joint name="{n}_wheel_l" type="hinge" axis="0 1 0" damping="0.01"/>
        <geom {BODY_CONTACT} name="{n}_wheel_l" {wheel}/>
      </body>
      <body name="{n}_wheel_r" pos="0 {-AXLE_LENGTH / 2} {WHEEL_RADIUS}">
        <joint name="{n}_wheel_r" type="hinge" axis="0 1 0" damping="0.01"/>
        <geom {BODY_CONTACT} name="{n}_wheel_r" {wheel}/>
      </body>
      <body name="{n}_lift" pos="{GRIPPER_X} 0 0">
        <joint name="{n}_lift" type="slide" axis="0 0 1" range="{LIFT_RANGE[0]} {LIFT_RANGE[1]}"
               damping="5"/>
        <geom name="{n}_palm" {BODY_CONTACT}
            type="box" size="0.02 0.11 0.02" pos="0 0 {PALM_Z}" mass="0.3"
              rgba=".3 .3 .3 1"/>
        <body name="{n}_finger_l" pos="0.06 {FINGER_Y} {FINGER_Z}">
          <joint name="{n}_finger_l" type="slide" axis="0 1 0" range="-{FINGER_STOP} 0"
                 damping="2"/>
          <geom name="{n}_finger_l" {FINGER_CONTACT}
                type="box" size="0.05 {FINGER_HALF_THICKNESS} 0.02" mass="0.05"
                friction="1.5 0.02 0.001" rgba=".65 .65 .65 1"/>
        </body>
        <body name="{n}_finger_r" pos="0.06 {-FINGER_Y} {FINGER_Z}">
          <joint name="{n}_finger_r" type="slide" axis="0 1 0" range="0 {FINGER_STOP}"
                 damping="2"/>
          <geom name="{n}_finger_r" {FINGER_CONTACT}
                type="box" size="0.05 {FINGER_HALF_THICKNESS} 0.02" mass="0.05"
                friction="1.5 0.02 0.001" rgba=".65 .65 .65 1"/>
        </body>
      </body>
    </body>"""


def robot_actuators(spec: RobotSpec) -> str:
    """Return the MJCF actuators of a robot: wheels, lift and fingers, in that order."""
    n = spec.name
    t = MAX_WHEEL_TORQUE
    return f"""
    <velocity name="{n}_wheel_l" joint="{n}_wheel_l" kv="3" forcerange="-{t} {t}"/>
    <velocity name="{n}_wheel_r" joint="{n}_wheel_r" kv="3" forcerange="-{t} {t}"/>
    <position name="{n}_lift" joint="{n}_lift" kp="600" forcerange="-80 80"/>
    <position name="{n}_finger_l" joint="{n}_finger_l" kp="200" forcerange="-15 15"/>
    <position name="{n}_finger_r" joint="{n}_finger_r" kp="200" forcerange="-15 15"/>"""
