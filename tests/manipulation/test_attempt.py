"""``toolwise attempt``: the demonstrated novel behaviour, tried with a given stick (slow)."""

import json
import subprocess
import sys

import pytest

from toolwise.problems import make_scene
from toolwise.world.objects import Kind


def attempt(*args):
    done = subprocess.run(
        [sys.executable, "-m", "toolwise", "attempt", "stick-tube", *args, "--json"],
        capture_output=True,
        text=True,
        timeout=600,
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
    assert code == 2 and "only a stick" in err
