"""Calibration, pickup and drop in the simulator, and the faults they survive."""

import math

import numpy as np
import pytest

from toolwise.executor.behaviours import Context, drop, pickup
from toolwise.executor.calibration import calibrate, default_primitives
from toolwise.motion.primitives import ROBOT_PRIMITIVES, compose, kinematic
from toolwise.problems import make_scene
from toolwise.world.sim import SimConfig, Simulator


def test_each_primitive_is_calibrated_against_the_simulator():
    measured = {c.name: c for c in calibrate(repeats=3)}
    assert set(measured) == {p.name for p in ROBOT_PRIMITIVES}
    for prim in ROBOT_PRIMITIVES:
        c, model = measured[prim.name], kinematic(prim)
        assert c.samples == 3
        # Same direction as the model, within 40 % of its size, and repeatable.
        assert math.copysign(1, c.mean.dx) == math.copysign(1, model.dx) or abs(model.dx) < 1e-6
        assert abs(c.mean.dtheta - model.dtheta) <= 0.4 * abs(model.dtheta) + 0.02
        assert c.std.dx < 0.02 and c.std.dtheta < 0.08


def run_pickup_and_drop(problem, seed, obj, config=None):
    scene = make_scene(problem, seed)
    sim = Simulator(scene, config or SimConfig(seed=seed))
    ctx = Context(sim, scene, default_primitives(), np.random.default_rng(seed))
    picked = pickup(ctx, obj)
    held = sim.observe().gripper.held
    dropped = drop(ctx, obj) if picked.success else None
    return picked, held, dropped, sim


@pytest.mark.parametrize(
    "problem,obj,seed",
    [
        ("stick-tube", "stick1", 1),
        ("stick-tube", "stick3", 2),
        ("tray", "item1", 1),
        ("tray", "item4", 3),
    ],
)
def test_pickup_and_drop(problem, obj, seed):
    picked, held, dropped, sim = run_pickup_and_drop(problem, seed, obj)
    assert picked.success, picked.reason
    assert held == obj
    assert dropped.success and sim.observe().gripper.held is None
    spec = make_scene(problem, seed).object(obj)
    lying = max(spec.height, min(spec.width, spec.length)) / 2  # on its side, if it rolled
    assert sim.observe().body(obj).z < lying + 0.005, "dropped onto the floor"


def test_the_reward_once_out_of_the_tube_can_be_picked_up():
    scene = make_scene("stick-tube", 4)
    sim = Simulator(scene)
    sim.place("reward", 1.6, 0.9)  # pushed out of the tube's end
    ctx = Context(sim, scene, default_primitives(), np.random.default_rng(4))
    assert pickup(ctx, "reward").success


def test_ramps_and_trays_do_not_fit_the_gripper():
    for problem, obj in (("ramp", "ramp1"), ("tray", "tray1")):
        scene = make_scene(problem, 0)
        ctx = Context(Simulator(scene), scene, default_primitives(), np.random.default_rng(0))
        outcome = pickup(ctx, obj)
        assert not outcome.success and "does not fit the gripper" in outcome.reason


def test_a_grasp_that_fails_the_first_time_is_retried():
    picked, held, _, _ = run_pickup_and_drop(
        "stick-tube", 1, "stick1", SimConfig(slipping_grasps=1)
    )
    assert picked.success and picked.retries == 1 and held == "stick1"


def test_pickup_copes_with_one_centimetre_of_positioning_noise():
    picked, held, dropped, _ = run_pickup_and_drop(
        "stick-tube", 2, "stick2", SimConfig(gps_sigma=0.01, seed=2)
    )
    assert picked.success and held == "stick2" and dropped.success


def test_goto_an_object_and_a_room():
    from toolwise.executor.behaviours import goto_object, goto_room

    scene = make_scene("tray", 2)
    sim = Simulator(scene)
    ctx = Context(sim, scene, default_primitives(), np.random.default_rng(2))
    assert goto_object(ctx, "tray1").success
    robot, tray = sim.observe().body("robot"), sim.observe().body("tray1")
    assert abs(math.hypot(robot.x - tray.x, robot.y - tray.y) - 0.6) <= 0.16
    outcome = goto_room(ctx, "room2")
    assert outcome.success, outcome.reason
    assert scene.room("room2").contains(
        sim.observe().body("robot").x, sim.observe().body("robot").y
    )


def test_the_executor_carries_an_item_to_the_other_room():
    from toolwise.executor.domain import apriori_domain
    from toolwise.executor.executor import Executor
    from toolwise.executor.tasks import task_for
    from toolwise.perception.abstract import abstract_state

    scene = make_scene("tray", 3)
    sim = Simulator(scene)
    domain = apriori_domain(rooms=True)
    task = task_for(
        scene, domain, "holding(robot,item2), at(robot,room2)", abstract_state(scene, sim.observe())
    )
    report = Executor(sim, scene, task, default_primitives(), np.random.default_rng(3)).run()
    assert report.success, report.reason
    assert report.executed == ["pickup(item2)", "goto(room1,room2)"]


def test_an_escape_takes_two_primitives_where_one_is_not_enough():
    from toolwise.motion.escape import escape_route
    from toolwise.motion.geometry import Rect, Workspace
    from toolwise.motion.primitives import uncalibrated

    def between(ahead: float, behind: float) -> Workspace:
        walls = [
            Rect("ahead", ahead + 0.05, 0, 0, 0.05, 1.0),
            Rect("behind", -behind - 0.05, 0, 0, 0.05, 1.0),
        ]
        return Workspace(walls, (-3, 3, -3, 3))

    prims = uncalibrated()
    roomy = escape_route(prims, between(0.25, 0.5), (0.0, 0.0, 0.0))
    assert roomy is not None and len(roomy) == 1 and roomy[0].mean.dx < 0  # reversing first
    tight = between(0.25, 0.3)
    route = escape_route(prims, tight, (0.0, 0.0, 0.0))
    assert route is not None and len(route) == 2
    end = (0.0, 0.0, 0.0)
    for prim in route:
        end = compose(end, prim.mean)
    assert tight.clearance_ok(*end)
    boxed = Workspace([Rect("box", 0, 0, 0, 0.5, 0.5)], (-3, 3, -3, 3))
    assert escape_route(prims, boxed, (0.0, 0.0, 0.0)) is None


def test_an_escape_takes_three_primitives_where_two_are_not_enough():
    from toolwise.motion.escape import MAX_ESCAPE, escape_route
    from toolwise.motion.primitives import uncalibrated

    prims = uncalibrated()
    reverse = next(p for p in prims if p.name == "reverse")

    class FarBehind:
        """Clear only once the robot has gone three reverses back."""

        def clearance_ok(self, x, y, yaw):
            return x <= 3 * reverse.mean.dx + 1e-9

    route = escape_route(prims, FarBehind(), (0.0, 0.0, 0.0))
    assert MAX_ESCAPE == 3 and route is not None and len(route) == 3
    assert all(p.name == "reverse" for p in route)


@pytest.mark.parametrize("seed", [5, 6, 7, 8])
def test_the_reward_just_out_of_the_mouth_is_taken_where_the_body_fits(seed):
    # 4 cm past the tube's end, the nearest grasp poses put the robot's body on the
    # tube; one where it fits is tried first.
    scene = make_scene("stick-tube", seed)
    tube = scene.object("tube1")
    sim = Simulator(scene)
    sim.place("reward", tube.x - 0.045, tube.length / 2 + 0.04)
    ctx = Context(sim, scene, default_primitives(), np.random.default_rng(seed))
    outcome = pickup(ctx, "reward")
    assert outcome.success, outcome.reason


def test_a_stick_lying_close_to_others_is_picked_up_without_shoving_them():
    # The generator's instance 31000093 (held-out instance 30): stick3 lies a
    # hand's width from stick4, and stick2 is near the approach. Coming in
    # askew swept stick3 off, and turning round to reach a pre-grasp pose just
    # behind pushed the others into a heap.
    from toolwise.problems import make_scene

    scene = make_scene("stick-tube", 31_000_093)
    sim = Simulator(scene, SimConfig(seed=30))
    before = {b.name: (b.x, b.y) for b in sim.observe().bodies}
    ctx = Context(sim, scene, default_primitives(), np.random.default_rng(30))
    outcome = pickup(ctx, "stick3")
    assert outcome.success and outcome.retries == 0, outcome.reason
    after = {b.name: (b.x, b.y) for b in sim.observe().bodies}
    for other in ("stick2", "stick4"):
        assert math.dist(before[other], after[other]) < 0.02, other


def test_a_robot_wedged_beside_a_tube_backs_out_and_reaches_the_reward():
    # Held-out instance 52, after the push: the robot stands clear of the tube's
    # wall by 6 mm, and every primitive from there grazes it, so a path planned from
    # there never grew. It backs out to where it has room first.
    from dataclasses import replace

    from toolwise.problems import natural_instance

    scene = natural_instance("stick-tube", 52)
    moved = {"reward": (1.598, 0.377, 0.0), "stick1": (1.611, -0.704, math.radians(89.6))}
    objects = tuple(
        replace(o, x=moved[o.name][0], y=moved[o.name][1], yaw=moved[o.name][2])
        if o.name in moved
        else o
        for o in scene.objects
    )
    robot = replace(scene.robot, x=1.319, y=0.185, yaw=math.radians(-96.0))
    scene = replace(scene, objects=objects, robot=robot)
    sim = Simulator(scene, SimConfig(seed=52))
    ctx = Context(sim, scene, default_primitives(), np.random.default_rng(52))
    outcome = pickup(ctx, "reward")
    assert outcome.success, outcome.reason
    assert sim.observe().gripper.held == "reward"
