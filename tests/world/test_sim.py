"""The simulator: determinism, sensing noise, velocities and divergence."""

import numpy as np
import pytest

from toolwise.core.errors import SimulationError
from toolwise.problems import make_scene
from toolwise.world._mujoco import mujoco
from toolwise.world.sim import SimConfig, Simulator


def trajectory(seed: int, config: SimConfig | None = None):
    sim = Simulator(make_scene("stick-tube", seed), config or SimConfig())
    states = [sim.run(0.3, 0.2, 2.0), sim.run(0.0, -0.6, 1.0), sim.run(0.25, 0.0, 2.0)]
    return states


def test_same_seed_same_instance_same_trajectory():
    assert make_scene("stick-tube", 7) == make_scene("stick-tube", 7)
    assert make_scene("stick-tube", 7) != make_scene("stick-tube", 8)
    assert trajectory(7) == trajectory(7)


@pytest.mark.parametrize("problem", ["stick-tube", "ramp", "tray"])
def test_every_problem_makes_distinct_valid_instances(problem):
    scenes = [make_scene(problem, seed) for seed in range(5)]
    assert len({s for s in scenes}) == 5
    for scene in scenes:
        Simulator(scene).advance(0.1)


def test_noise_is_seeded_and_has_the_asked_spread():
    config = SimConfig(gps_sigma=0.01, seed=3)
    sim_a, sim_b = (Simulator(make_scene("stick-tube", 1), config) for _ in range(2))
    xs = []
    for _ in range(300):
        a, b = sim_a.observe(), sim_b.observe()
        assert a == b
        xs.append(a.body("robot").x - sim_a.true_state().body("robot").x)
    assert 0.008 < float(np.std(xs)) < 0.012


def test_velocities_agree_with_mujoco():
    sim = Simulator(make_scene("stick-tube", 1))
    sim.run(0.3, 0.4, 2.0)
    mujoco.mj_forward(sim.model, sim.data)
    state = sim.true_state()
    for name in ("robot", "reward"):
        v = np.zeros(6)
        body = sim.model.body(name).id
        mujoco.mj_objectVelocity(sim.model, sim.data, mujoco.mjtObj.mjOBJ_XBODY, body, v, 0)
        assert np.allclose(v[3:], state.body(name).linear_velocity, atol=1e-9)
        assert np.allclose(v[:3], state.body(name).angular_velocity, atol=1e-9)
        assert np.allclose(sim.data.xpos[body], state.body(name).position, atol=1e-12)


def test_a_diverging_simulation_names_the_time_and_the_body():
    sim = Simulator(make_scene("stick-tube", 1))
    sim.advance(0.2)
    joint = sim.model.joint("reward_free")
    sim.data.qvel[joint.dofadr[0]] = np.nan
    with pytest.raises(SimulationError, match="reward") as info:
        sim.advance(0.05)
    assert info.value.info["body"] == "reward" and info.value.info["time_s"] > 0.2


def test_the_learner_can_be_parked_at_the_watch_place_and_stays_there():
    scene = make_scene("stick-tube", 1)
    sim = Simulator(scene, SimConfig(watcher=True))
    start = sim.observe().body("learner")
    assert (round(start.x, 3), round(start.y, 3)) == (scene.watch.x, scene.watch.y)
    sim.run(0.3, 0.3, 3.0)
    end = sim.observe().body("learner")
    assert abs(end.x - start.x) < 0.005 and abs(end.y - start.y) < 0.005
    assert "learner" not in Simulator(scene).observe().names()


def test_a_snapshot_restores_bodies_grip_and_clock():
    from tests.world.helpers import stick_in_gripper

    sim = Simulator(stick_in_gripper())
    sim.set_gripper(closed=True)
    sim.advance(0.5)
    snap = sim.snapshot()
    first = sim.run(0.3, 0.5, 1.0)
    sim.set_gripper(closed=False)
    sim.advance(0.5)
    sim.restore(snap)
    assert sim.observe().gripper.held == "stick1"
    again = sim.run(0.3, 0.5, 1.0)
    assert again.time == first.time
    for name in ("robot", "stick1"):
        assert again.body(name).position == first.body(name).position


def test_fingers_closed_on_nothing_stay_apart_and_open_again():
    from toolwise.world.robot import FINGER_STOP

    sim = Simulator(make_scene("stick-tube", 0))
    sim.set_gripper(True)
    sim.advance(1.0)
    left = sim.data.qpos[sim.model.joint("robot_finger_l").qposadr[0]]
    right = sim.data.qpos[sim.model.joint("robot_finger_r").qposadr[0]]
    assert left >= -FINGER_STOP - 1e-3 and right <= FINGER_STOP + 1e-3
    assert sim.observe().gripper.opening > 0.004  # they never meet, so never interlock
    sim.set_gripper(False)
    sim.advance(1.0)
    assert sim.observe().gripper.opening > 0.13


def test_a_held_object_slips_in_the_grip_and_a_kicked_one_slides():
    from toolwise.executor.behaviours import Context, pickup
    from toolwise.executor.calibration import default_primitives

    scene = make_scene("stick-tube", 1000)
    sim = Simulator(scene)
    assert pickup(Context(sim, scene, default_primitives(), np.random.default_rng(0)), "stick1")
    before = sim.true_state().body("stick1")
    sim.slip(0.04)
    sim.advance(1.0)
    after = sim.true_state().body("stick1")
    assert sim.held == "stick1"
    assert 0.03 < np.hypot(after.x - before.x, after.y - before.y) < 0.05
    sim.kick("stick2", 1.2, 0.0)
    x0 = sim.true_state().body("stick2").x
    sim.advance(1.0)
    assert sim.true_state().body("stick2").x - x0 > 0.05


def body_id(sim):
    return sim.model.body("stick1").id


def flipped(sim):
    """Whether stick1 lies upside down: its body's z axis points at the floor."""
    return sim.data.xmat[body_id(sim)].reshape(3, 3)[2, 2] < -0.9


def test_a_released_object_falls_to_the_floor():
    from toolwise.executor.behaviours import Context, pickup
    from toolwise.executor.calibration import default_primitives

    scene = make_scene("stick-tube", 1000)
    sim = Simulator(scene)
    rest = sim.true_state().body("stick1").z  # lying on the floor
    assert pickup(Context(sim, scene, default_primitives(), np.random.default_rng(0)), "stick1")
    sim.drive(0.0, 0.0)
    sim.set_lift(0.25)
    sim.advance(3.0)  # long enough, standing still, for everything to fall asleep
    sim.set_gripper(False)
    sim.advance(1.0)
    # It may land upside down: its body's origin (the bottom face, as built)
    # is then on top, a stick's height above the floor. Its box rests on the
    # floor all the same, and, asleep, reports no contact.
    box = next(g for g in range(sim.model.ngeom) if sim.model.geom_bodyid[g] == body_id(sim))
    assert abs(sim.data.geom_xpos[box][2] - scene.object("stick1").height / 2) < 0.002
    assert abs(sim.true_state().body("stick1").z - rest) < 0.005 or flipped(sim)
