"""The simulated rival's demonstration, recorded and explained (slow: it simulates)."""

import json
import subprocess
import sys

import pytest

from toolwise.observer.explain import explain
from toolwise.observer.traces import load_trace
from toolwise.problems import apriori_domain


def record(tmp_path, seed, noise=0.0):
    out = tmp_path / f"demo{seed}.json"
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "toolwise",
            "demonstrate",
            "stick-tube",
            "--seed",
            str(seed),
            "--noise",
            str(noise),
            "--out",
            str(out),
            "--json",
        ],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["success"]
    return load_trace(out)


@pytest.mark.slow
@pytest.mark.parametrize(
    "seed,noise,stick", [(9, 0.0, "stick1"), (8, 0.01, "stick1"), (2, 0.01, "stick2")]
)
def test_the_rivals_demonstration_is_explained_as_in_the_paper(tmp_path, seed, noise, stick):
    demo = record(tmp_path, seed, noise)
    assert demo.problem == "stick-tube" and demo.objects[stick] == "stick"
    result = explain(demo, apriori_domain("stick-tube"))
    assert result.names() == [
        f"pickup({stick})",
        f"novel_1({stick},reward,tube1)",
        f"drop({stick})",
        "pickup(reward)",
    ]
    novel = result.novel[0]
    assert [str(e) for e in novel.effects] == ["not in(reward,tube1)"] and novel.tool == stick
    assert result.supported


def test_demonstrate_refuses_problems_without_a_rival(tmp_path):
    out = subprocess.run(
        [sys.executable, "-m", "toolwise", "demonstrate", "ramp"], capture_output=True, text=True
    )
    assert out.returncode == 2 and "no rival for 'ramp'" in out.stderr
