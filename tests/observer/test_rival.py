"""The simulated rival's demonstration, recorded and explained (slow: it simulates)."""

import json
import subprocess
import sys

import pytest

from toolwise.observer.explain import explain
from toolwise.observer.traces import load_trace
from toolwise.problems import apriori_domain

TRAY_SEED, TRAY = 2, "tray2"  # an instance with a suitable tray, and that tray


def record(tmp_path, seed, noise=0.0, problem="stick-tube"):
    out = tmp_path / f"{problem}{seed}.json"
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "toolwise",
            "demonstrate",
            problem,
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
    )
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["success"]
    return load_trace(out)


@pytest.mark.slow
@pytest.mark.parametrize("seed,noise,stick", [(9, 0.0, "stick1"), (2, 0.01, "stick2")])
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


@pytest.mark.slow
def test_the_ramp_rivals_demonstration_has_two_novel_behaviours(tmp_path):
    demo = record(tmp_path, 0, 0.01, "ramp")
    assert [str(g) for g in demo.goal] == ["holding(robot,reward)"]
    result = explain(demo, apriori_domain("ramp"))
    assert result.names() == [
        "novel_1(ramp2,platform1)",
        "novel_2(ramp2,platform1)",
        "pickup(reward,platform1)",
    ]
    first, second = result.novel
    assert [str(e) for e in first.effects] == ["against(ramp2,platform1)"]
    assert [str(e) for e in second.effects] == ["on(robot,platform1)"]
    assert first.tool == second.tool == "ramp2" and first.t_end <= second.t_start
    assert result.supported


@pytest.mark.slow
def test_the_tray_rivals_demonstration_is_explained(tmp_path):
    demo = record(tmp_path, TRAY_SEED, 0.0, "tray")
    result = explain(demo, apriori_domain("tray"))
    loads = [f"item{i}" for i in range(1, 6)]
    loading = [step for i in loads for step in (f"pickup({i})", f"put_on({i},{TRAY})")]
    assert result.names()[:10] == loading
    (novel,) = result.novel
    assert novel.tool == TRAY
    assert {str(e) for e in novel.effects} == {f"at({i},room2)" for i in loads}
    assert result.supported


def test_demonstrate_refuses_problems_without_a_rival(tmp_path):
    out = subprocess.run(
        [sys.executable, "-m", "toolwise", "demonstrate", "hook"], capture_output=True, text=True
    )
    assert out.returncode == 2 and "no rival for 'hook'" in out.stderr
