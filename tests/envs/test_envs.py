"""The Gymnasium environments: registered, checked, seeded, rewarded, bounded."""

import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import toolwise.envs as envs
from tests.world.helpers import empty_scene
from tests.world.test_render_cli import needs_gl
from toolwise.core.errors import InputError
from toolwise.problems import PROBLEMS, make_scene
from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.robot import GRIPPER_X


def reward_in_hand():
    """A reward box standing between the open fingers."""
    box = ObjectSpec("reward", Kind.BOX, GRIPPER_X + 0.06, 0.0, 0.05, 0.05, 0.05, colour="yellow")
    return empty_scene(box)


def test_every_problem_has_a_discrete_and_a_continuous_environment():
    assert set(envs.ENV_IDS) == {
        envs.env_id(p, a) for p in PROBLEMS for a in ("discrete", "continuous")
    }
    assert envs.env_id("stick-tube") == "toolwise/StickTube-v0"
    assert envs.env_id("ramp", "continuous") == "toolwise/RampContinuous-v0"
    assert envs.register_all() == envs.ENV_IDS  # registering again is harmless


@pytest.mark.parametrize("ident", envs.ENV_IDS)
def test_the_environment_checker_passes(ident):
    env = gym.make(ident)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the checker warns, rather than fails, on many things
        check_env(env.unwrapped, skip_render_check=True)
    env.close()


def rollout(env, seed, steps=6):
    obs, info = env.reset(seed=seed)
    env.action_space.seed(seed)
    seen = [obs]
    for _ in range(steps):
        obs, *_ = env.step(env.action_space.sample())
        seen.append(obs)
    return info, seen


@pytest.mark.parametrize("ident", ["toolwise/StickTube-v0", "toolwise/TrayContinuous-v0"])
def test_the_same_seed_gives_the_same_episode(ident):
    env = gym.make(ident)
    info_a, a = rollout(env, 3)
    info_b, b = rollout(env, 3)
    info_c, _ = rollout(env, 4)
    assert info_a == info_b and info_a["instance"] != info_c["instance"]
    for x, y in zip(a, b, strict=True):
        for key in x:
            np.testing.assert_array_equal(x[key], y[key])
    moved = a[-1]["robot"] != a[0]["robot"]
    assert moved.any(), "random actions move the robot"


def test_the_seed_option_gives_that_instance_of_the_problem():
    env = gym.make("toolwise/Ramp-v0")
    obs, info = env.reset(options={"seed": 7})
    scene = make_scene("ramp", 7)
    assert info["instance"] == 7 and info["objects"] == [o.name for o in scene.objects]
    assert info["goal"] == ["holding(robot,reward)"]
    first = scene.objects[0]
    np.testing.assert_allclose(obs["poses"][0][:2], (first.x, first.y), atol=1e-3)
    assert obs["kinds"][len(scene.objects)] == 0, "slots past the objects are empty"


def test_grasping_the_reward_is_rewarded_and_ends_the_episode():
    env = gym.make("toolwise/StickTube-v0")
    obs, _ = env.reset(options={"scene": reward_in_hand()})
    assert obs["held"] == 0
    obs, reward, terminated, truncated, _ = env.step(envs.ACTIONS.index("close"))
    assert (reward, terminated, truncated) == (1.0, True, False)
    assert obs["held"] == 1 and obs["closed"] == 1


def test_nothing_done_earns_nothing_and_the_time_limit_truncates():
    env = gym.make("toolwise/StickTube-v0", max_episode_steps=3)
    env.reset(seed=0)
    outcomes = [env.step(envs.ACTIONS.index("forward"))[1:4] for _ in range(3)]
    assert outcomes == [(0.0, False, False), (0.0, False, False), (0.0, False, True)]


def test_continuous_actions_drive_and_lift_the_robot():
    env = gym.make("toolwise/StickTubeContinuous-v0", step_s=0.5)
    start, _ = env.reset(options={"scene": empty_scene()})
    obs = start
    for _ in range(4):
        obs, *_ = env.step(np.array([1.0, 0.0, -1.0, 1.0], dtype=np.float32))
    travelled = obs["robot"][0] - start["robot"][0]
    assert 0.4 < travelled < envs.toolenv.MAX_V * 2.0 + 0.01
    assert obs["gripper"][0] > 0.2, "the lift rose to the top of its travel"


def test_the_atoms_wrapper_sees_what_the_robot_perceives():
    env = envs.AtomsObservation(gym.make("toolwise/StickTube-v0"))
    atoms, _ = env.reset(options={"scene": reward_in_hand()})
    assert "empty(gripper)" in atoms and env.observation_space.contains(atoms)
    atoms, *_ = env.step(envs.ACTIONS.index("close"))
    assert "holding(robot,reward)" in atoms and "empty(gripper)" not in atoms
    assert list(atoms) == sorted(atoms)


def test_careless_use_is_refused_clearly():
    env = gym.make("toolwise/StickTube-v0")
    with pytest.raises(gym.error.ResetNeeded):
        env.unwrapped.step(0)
    with pytest.raises(InputError, match="unknown reset option 'sede'"):
        env.reset(options={"sede": 3})
    for bad in (2.5, -1, True):
        with pytest.raises(InputError, match="whole number"):
            env.reset(options={"seed": bad})
    with pytest.raises(InputError, match="a SceneSpec or a .toml file"):
        env.reset(options={"scene": "ramp"})
    env.reset(seed=0)
    with pytest.raises(InputError, match="not in the action space"):
        env.step(len(envs.ACTIONS))
    crowded = empty_scene(
        *(ObjectSpec(f"box{i}", Kind.BOX, 0.5 + 0.2 * i, 1.0, 0.1, 0.1, 0.1) for i in range(5))
    )
    small = gym.make("toolwise/StickTube-v0", max_objects=4)
    with pytest.raises(InputError, match="5 objects, more than the environment's 4 slots"):
        small.reset(options={"scene": crowded})
    for bad in (
        {"action": "discrete!"},
        {"render_mode": "human"},
        {"step_s": 0.0},
        {"step_s": float("inf")},
        {"gps_sigma": float("nan")},
        {"max_objects": 2.5},
        {"width": 0},
    ):
        with pytest.raises(InputError):
            envs.ToolEnv(**bad)
    with pytest.raises(InputError, match="unknown problem"):
        envs.ToolEnv("stick_tube")


@needs_gl
def test_it_renders_the_scene():
    env = gym.make("toolwise/Tray-v0", render_mode="rgb_array", width=160, height=120)
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (120, 160, 3) and frame.dtype == np.uint8
    assert frame.std() > 10, "a picture, not a blank"
    env.close()


@needs_gl
def test_the_readme_example_saves_a_video(tmp_path):
    import subprocess
    import sys
    from pathlib import Path

    import imageio.v3 as iio

    example = Path(__file__).resolve().parents[2] / "examples" / "random_policy.py"
    out = tmp_path / "random.mp4"
    result = subprocess.run(
        [sys.executable, str(example), str(out), "5"], capture_output=True, text=True
    )
    assert result.returncode == 0, result.stderr
    assert "goal ['holding(robot,reward)']" in result.stdout
    assert iio.imread(out).shape == (6, 360, 480, 3)
