"""The feedback controllers: driving in along a line onto a grasp pose."""

import math

from toolwise.executor.drive import drive_in, pose_of, steer_to
from toolwise.motion.primitives import wrap
from toolwise.problems import make_scene
from toolwise.world.sim import Simulator


class Track:
    """A robot that records its floor pose after every control step."""

    def __init__(self, sim):
        self.sim, self.poses = sim, []

    def __getattr__(self, name):
        return getattr(self.sim, name)

    def advance(self, duration):
        state = self.sim.advance(duration)
        self.poses.append(pose_of(state, "robot"))
        return state


def worst_heading_near(poses, target):
    return max(abs(wrap(p[2] - target[2])) for p in poses)


def test_driving_in_from_beside_the_line_arrives_square_before_the_fingers_reach():
    # Start 2 cm to one side of the line into the grasp pose (as the steer onto
    # a pre-grasp pose may leave it), 0.3 m back: over the last 8 cm, where the
    # fingers pass around an object, the robot must be on the line and square.
    target = (0.3, 0.02, 0.0)
    runs = {}
    for name, controller in (("line", drive_in), ("point", steer_to)):
        sim = Simulator(make_scene("stick-tube", 0))
        robot = Track(sim)
        arrived, state = controller(robot, target, tolerance_m=0.01, tolerance_rad=0.04)
        near = [p for p in robot.poses if target[0] - p[0] < 0.08]
        off_line = max(abs(p[1] - target[1]) for p in near)
        runs[name] = (arrived, pose_of(state, "robot"), worst_heading_near(near, target), off_line)
    arrived, end, worst, off_line = runs["line"]
    assert arrived
    assert math.hypot(end[0] - target[0], end[1] - target[1]) < 0.01 and abs(wrap(end[2])) < 0.04
    assert worst < 0.08 and off_line < 0.005
    # Heading for the point instead comes in askew: what swept sticks aside.
    assert runs["point"][2] > 1.5 * worst and runs["point"][3] > 1.5 * off_line


class Counting:
    """A robot that counts its observations."""

    def __init__(self, sim):
        self.sim, self.readings = sim, 0

    def observe(self):
        self.readings += 1
        return self.sim.observe()


def test_noise_doubles_the_readings_averaged_and_no_noise_changes_nothing():
    from toolwise.executor.drive import READINGS, averaged, settled
    from toolwise.world.sim import SimConfig

    scene = make_scene("stick-tube", 0)
    quiet = Counting(Simulator(scene))
    assert averaged(quiet) is not None and quiet.readings == READINGS
    quiet.readings = 0
    assert settled(quiet) == quiet.sim.true_state() and quiet.readings == 2  # one reading, as is
    noisy = Counting(Simulator(scene, SimConfig(gps_sigma=0.02, seed=3)))
    averaged(noisy)
    assert noisy.readings == 2 * READINGS
    truth = noisy.sim.true_state().body("stick1")
    errors = [abs(settled(noisy).body("stick1").x - truth.x) for _ in range(20)]
    assert sum(errors) / len(errors) < 0.02 / 3  # a quarter of the noise, give or take


def test_a_watcher_records_averaged_readings_under_noise_and_the_reading_without():
    from toolwise.executor.recorder import RecordingRobot
    from toolwise.world.sim import SimConfig

    scene = make_scene("stick-tube", 0)
    quiet = RecordingRobot(Simulator(scene), every_s=0.1, readings=8)
    quiet.advance(0.1)
    assert quiet.log == [quiet.robot.true_state()]
    errors = {}
    for readings in (1, 8):
        noisy = RecordingRobot(
            Simulator(scene, SimConfig(gps_sigma=0.02, seed=3)), every_s=0.1, readings=readings
        )
        for _ in range(20):
            noisy.advance(0.1)
        truth = noisy.robot.true_state().body("stick1").x  # lying still
        errors[readings] = sum(abs(s.body("stick1").x - truth) for s in noisy.log) / len(noisy.log)
    assert errors[8] < errors[1] / 2
