"""``toolwise attempt``: the demonstrated novel behaviour, tried with a given tool (slow).

With a stick the robot pushes the reward out of the tube; with a ramp (the
demonstrated tool was itself what the rival moved) it pushes the ramp
against the platform with its own fingers.
"""

import json
import math
import subprocess
import sys

import pytest

from toolwise.problems import make_scene
from toolwise.world.objects import Kind


def attempt(*args, problem="stick-tube"):
    done = subprocess.run(
        [sys.executable, "-m", "toolwise", "attempt", problem, *args, "--json"],
        capture_output=True,
        text=True,
    )
    return done.returncode, json.loads(done.stdout) if done.stdout else None, done.stderr


@pytest.mark.slow
def test_the_rivals_stick_pushes_the_reward_out_of_the_tube(tmp_path):
    knowledge = tmp_path / "knowledge.json"
    code, report, err = attempt("--seed", "8", "--tool", "stick1", "--knowledge", str(knowledge))
    assert code == 0, err
    assert report["success"] and report["effects"] == ["not in(reward,tube1)"]
    assert report["object"] == "reward" and 0 < len(report["primitives"]) <= 8
    assert {"replans", "sim_time_s", "wall_time_s", "median_planning_s"} <= set(report)
    saved = json.loads(knowledge.read_text())
    assert saved["format"] == "toolwise-knowledge" and saved["tool_primitives"]


@pytest.mark.slow
def test_a_stick_shorter_than_the_tube_fails_with_a_reason():
    scene = make_scene("stick-tube", 8)
    tube = scene.of_kind(Kind.TUBE)[0]
    short = min(scene.of_kind(Kind.STICK), key=lambda s: s.length)
    assert short.length < tube.length
    code, report, err = attempt("--seed", "8", "--tool", short.name)
    assert code == 1 and not report["success"] and report["reason"]
    assert "did not do it" in err


def test_attempt_refuses_a_tool_that_is_not_there_or_not_a_stick():
    code, _, err = attempt("--seed", "8", "--tool", "nosuch")
    assert code == 2 and "no such object" in err
    code, _, err = attempt("--seed", "8", "--tool", "tube1")
    assert code == 2 and "a tube does not fit the gripper" in err


@pytest.mark.slow
def test_the_robot_pushes_the_rivals_ramp_against_the_platform_with_its_fingers(tmp_path):
    knowledge = tmp_path / "knowledge.json"
    args = ("--seed", "0", "--tool", "ramp2", "--knowledge", str(knowledge))
    code, report, err = attempt(*args, problem="ramp")
    assert code == 0, err
    assert report["success"] and report["object"] == "ramp2"
    assert report["effects"] == ["against(ramp2,platform1)"]
    # Pushed at its toe (face 2, the -x end), the ramp goes forward, toward its tall end.
    toe = [
        p for p in report["primitives"] if p["primitive"] == "forward" and p["contact"]["face"] == 2
    ]
    assert toe and toe[0]["object"]["dx_m"] > 0.05
    saved = json.loads(knowledge.read_text())["tool_primitives"]
    assert [(e["tool"], e["object"]) for e in saved] == [("ramp2", "ramp2")]


@pytest.mark.slow
def test_another_ramp_is_tried_in_place_of_the_demonstrated_one():
    # The rival pushed ramp2 on instance 0; on instance 1 the robot tries ramp1,
    # whose straight push to the platform is clear, and the effects follow it.
    args = ("--seed", "1", "--demo-seed", "0", "--tool", "ramp1")
    code, report, err = attempt(*args, problem="ramp")
    assert code == 0, err
    assert report["success"] and report["effects"] == ["against(ramp1,platform1)"]


def test_attempt_refuses_to_push_something_of_another_kind_for_a_ramp():
    code, _, err = attempt("--seed", "0", "--tool", "reward", problem="ramp")
    assert code == 2 and "try an object of its kind" in err


def test_only_an_object_drawn_back_toward_the_robot_has_the_tool_between_them():
    from toolwise.manipulation.attempt import _came_toward

    facing_x = (0.0, 0.0, 0.0)
    # A hook pulled the reward 0.35 m back toward the robot: the hook lies between.
    assert _came_toward((1.56, -0.1, 0.0), (1.21, -0.13, 0.25), facing_x)
    # A stick pushed it on, out of the tube's far end; or sideways, past the robot.
    assert not _came_toward((1.2, 0.0, 0.0), (1.6, 0.0, 0.0), facing_x)
    facing_down = (1.6, 1.6, -math.pi / 2)
    assert not _came_toward((1.6, 0.0, 0.0), (1.605, -0.426, 0.0), facing_down)
