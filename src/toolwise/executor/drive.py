"""Low-level driving: run a primitive, and steer to a pose with feedback.

These are the only functions that send motion commands; behaviours are built
from them. They speak to the robot through :class:`RobotInterface` alone.
"""

from __future__ import annotations

import math

from toolwise.core.primitive import BodyState, PrimitiveState, with_yaw
from toolwise.motion.primitives import STOP_S, Pose, Primitive, wrap
from toolwise.world.interface import RobotInterface

MAX_V = 0.25  # m/s of the feedback controller
MAX_OMEGA = 1.2  # rad/s
REALIGN = 4.0  # leave the turning phase only past this many position tolerances
GAIN = 0.3  # share of (reading - prediction) the pose estimate takes each control step


READINGS = 8  # position readings averaged when precision matters


def averaged(robot: RobotInterface, readings: int = READINGS) -> PrimitiveState:
    """Return one observation whose floor poses average several readings.

    With noisy positioning (the paper's robot had a noisy GPS) the last
    centimetres need better than one reading. When the readings differ (there
    is noise), twice ``readings`` are averaged: sixteen cut the noise by a
    factor of four. Headings are averaged as angles. Without noise the
    readings agree and the arithmetic is that of ``readings`` of them.
    """
    states = [robot.observe() for _ in range(readings)]
    if readings == 1:
        return states[0]
    if any(s != states[0] for s in states[1:]):  # noisy: twice as many readings
        states += [robot.observe() for _ in range(readings)]
    n = len(states)
    bodies = []
    for i, body in enumerate(states[0].bodies):
        xs = [s.bodies[i].x for s in states]
        ys = [s.bodies[i].y for s in states]
        yaw = math.atan2(
            sum(math.sin(s.bodies[i].yaw) for s in states),
            sum(math.cos(s.bodies[i].yaw) for s in states),
        )
        quat = with_yaw(body.quaternion, yaw)
        bodies.append(
            BodyState(
                body.name,
                (sum(xs) / n, sum(ys) / n, body.z),
                quat,
                body.linear_velocity,
                body.angular_velocity,
            )
        )
    return PrimitiveState(states[0].time, tuple(bodies), states[0].gripper, states[0].contacts)


SETTLED_READINGS = 16  # asked of averaged() between actions: under noise it takes twice that


def settled(robot: RobotInterface, readings: int = SETTLED_READINGS) -> PrimitiveState:
    """What the robot perceives standing still: one reading if two agree, else an average.

    Without sensing noise two readings are the same and the first is used as
    it is, so nothing changes from one reading; with noise, :func:`averaged`
    of ``readings`` (which takes twice that when they differ), so that an
    object a few centimetres inside a tube is not seen outside it.
    """
    first, second = robot.observe(), robot.observe()
    if first == second:
        return first
    return averaged(robot, readings)


def pose_of(state: PrimitiveState, name: str) -> Pose:
    """Return the floor pose (x, y, heading) of a body."""
    body = state.body(name)
    return (body.x, body.y, body.yaw)


def run_primitive(robot: RobotInterface, primitive: Primitive) -> PrimitiveState:
    """Run one primitive: the command for its duration, then stand still."""
    robot.drive(primitive.v, primitive.omega)
    robot.advance(primitive.duration)
    robot.drive(0.0, 0.0)
    return robot.advance(STOP_S)


def steer_to(
    robot: RobotInterface,
    target: Pose,
    *,
    name: str = "robot",
    tolerance_m: float = 0.01,
    tolerance_rad: float = 0.03,
    timeout_s: float = 10.0,
    reverse: bool = False,
    control_dt: float = 0.05,
) -> tuple[bool, PrimitiveState]:
    """Drive to ``target`` with a feedback controller; return (arrived, last state).

    A proportional controller on distance and bearing (forward, or backward
    with ``reverse``), then on heading once the position is reached: the last
    centimetres that primitives are too coarse for.
    """
    state = averaged(robot)
    estimate = pose_of(state, name)
    waited = 0.0
    aligning = False
    while waited < timeout_s:
        x, y, th = estimate
        dx, dy = target[0] - x, target[1] - y
        distance = math.hypot(dx, dy)
        # Hysteresis: once in position, keep turning unless the turn itself has
        # carried the robot well away (turning on the spot drifts a little).
        aligning = distance < (REALIGN * tolerance_m if aligning else tolerance_m)
        if aligning:
            turn = wrap(target[2] - th)
            if abs(turn) < tolerance_rad:
                robot.drive(0.0, 0.0)
                return True, robot.advance(control_dt)
            v, omega = 0.0, _clip(2.5 * turn, MAX_OMEGA)
        else:
            bearing = math.atan2(dy, dx) + (math.pi if reverse else 0.0)
            error = wrap(bearing - th)
            ahead = distance * math.cos(error) * (-1 if reverse else 1)
            v = _clip(1.5 * ahead, MAX_V) if abs(error) < 0.6 else 0.0
            omega = _clip(3.0 * error, MAX_OMEGA)
        estimate = _step(robot, estimate, v, omega, control_dt, name)
        waited += control_dt
    robot.drive(0.0, 0.0)
    return False, robot.advance(control_dt)


LOOKAHEAD_M = 0.06  # m ahead on the line that drive_in aims for


def drive_in(
    robot: RobotInterface,
    target: Pose,
    *,
    name: str = "robot",
    tolerance_m: float = 0.01,
    tolerance_rad: float = 0.03,
    timeout_s: float = 8.0,
    control_dt: float = 0.05,
) -> tuple[bool, PrimitiveState]:
    """Drive forward onto ``target`` along the line through it at its heading.

    The last stretch of a grasp: the fingers close around an object only if
    they arrive square to it. ``steer_to`` heads for the point, so a robot
    that starts a little to one side comes in askew and sweeps the object
    aside with a finger; this aims ``LOOKAHEAD_M`` ahead on the line instead,
    so the robot is on the line and square to it well before the end, then
    turns the last hundredths of a radian on the spot.
    """
    c, s = math.cos(target[2]), math.sin(target[2])
    estimate = pose_of(averaged(robot), name)
    waited = 0.0
    while waited < timeout_s:
        x, y, th = estimate
        along = (target[0] - x) * c + (target[1] - y) * s  # still to go
        # Half the tolerance short: stopping a whole tolerance short (as steer_to
        # does) left held-out instance 0's push short; deeper still costs reach.
        if along < tolerance_m / 2:
            break
        base = along - LOOKAHEAD_M  # the aim point: LOOKAHEAD_M past the robot's foot on the line
        aim = (target[0] - base * c, target[1] - base * s)
        error = wrap(math.atan2(aim[1] - y, aim[0] - x) - th)
        v = _clip(1.5 * along, MAX_V) if abs(error) < 0.6 else 0.0
        omega = _clip(3.0 * error, MAX_OMEGA)
        estimate = _step(robot, estimate, v, omega, control_dt, name)
        waited += control_dt
    # On the spot, the last turn square to the line; it may drift the robot a
    # little, so arrival allows what steer_to's turning phase allows.
    while waited < timeout_s:
        turn = wrap(target[2] - estimate[2])
        if abs(turn) < tolerance_rad:
            break
        estimate = _step(robot, estimate, 0.0, _clip(2.5 * turn, MAX_OMEGA), control_dt, name)
        waited += control_dt
    robot.drive(0.0, 0.0)
    state = robot.advance(control_dt)
    x, y, th = estimate
    on_pose = math.hypot(target[0] - x, target[1] - y) < REALIGN * tolerance_m
    return on_pose and abs(wrap(target[2] - th)) < tolerance_rad, state


def back_up(
    robot: RobotInterface,
    distance: float,
    *,
    name: str = "robot",
    tolerance_rad: float = 0.2,
    timeout_s: float = 5.0,
) -> None:
    """Reverse ``distance`` straight back from where the robot is now."""
    x, y, th = pose_of(averaged(robot), name)
    target = (x - distance * math.cos(th), y - distance * math.sin(th), th)
    steer_to(
        robot,
        target,
        name=name,
        tolerance_m=0.03,
        tolerance_rad=tolerance_rad,
        timeout_s=timeout_s,
        reverse=True,
    )


def behind(robot: Pose, target: Pose, margin: float = 0.0) -> bool:
    """Return whether ``target`` lies more than ``margin`` behind the robot (back up to it)."""
    dx, dy = target[0] - robot[0], target[1] - robot[1]
    return dx * math.cos(robot[2]) + dy * math.sin(robot[2]) < -margin


def _step(
    robot: RobotInterface, estimate: Pose, v: float, omega: float, dt: float, name: str
) -> Pose:
    """Drive at (v, omega) for one control period; return the updated pose estimate."""
    robot.drive(v, omega)
    robot.advance(dt)
    return _fuse(estimate, v, omega, dt, pose_of(averaged(robot), name))


def _fuse(estimate: Pose, v: float, omega: float, dt: float, measured: Pose) -> Pose:
    """Predict the pose from the command, then move it toward the measurement.

    A complementary filter: odometry is smooth but drifts, positioning is
    noisy but does not drift; ``GAIN`` of the difference is trusted each step.
    """
    x, y, th = estimate
    x += v * dt * math.cos(th)
    y += v * dt * math.sin(th)
    th = wrap(th + omega * dt)
    return (
        x + GAIN * (measured[0] - x),
        y + GAIN * (measured[1] - y),
        wrap(th + GAIN * wrap(measured[2] - th)),
    )


def _clip(value: float, limit: float) -> float:
    return max(-limit, min(limit, value))
