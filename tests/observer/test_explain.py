"""The Observer explains hand-written demonstrations (the paper's Figure 5)."""

import json
import re
import subprocess
import sys

import pytest

from toolwise.core.errors import InputError
from toolwise.core.usage import ToolUse
from toolwise.observer.explain import ExplanationFailure, StepKind, explain
from toolwise.observer.traces import check_against, parse_trace
from toolwise.problems import apriori_domain
from toolwise.strips.pddl_read import read_domain


def trace(problem, start, changes, goal=(), dt=1.0):
    """Build a trace from a start state and (add, delete) changes, one state each."""
    atoms = set(start)
    states = [{"t": 0.0, "atoms": sorted(atoms)}]
    for i, (add, delete) in enumerate(changes, start=1):
        atoms = (atoms - set(delete)) | set(add)
        states.append({"t": i * dt, "atoms": sorted(atoms)})
    raw = {"problem": problem, "states": states}
    if goal:
        raw["goal"] = list(goal)
    return raw


STICK_TUBE = trace(
    "stick-tube",
    ["empty(gripper)", "in(reward,tube1)"],
    [
        ([], []),  # the rival drives to a stick
        (["holding(robot,stick1)"], ["empty(gripper)"]),  # picks it up
        ([], []),  # pushes into the tube...
        ([], ["in(reward,tube1)"]),  # ...and the reward comes out
        (["empty(gripper)"], ["holding(robot,stick1)"]),  # drops the stick
        ([], []),  # goes round
        (["holding(robot,reward)"], ["empty(gripper)"]),  # picks up the reward
    ],
)


def test_the_stick_tube_demonstration_is_explained_as_in_the_paper():
    demo = parse_trace(STICK_TUBE)
    result = explain(demo, apriori_domain("stick-tube"))
    assert result.names() == [
        "pickup(stick1)",
        "novel_1(stick1,reward,tube1)",
        "drop(stick1)",
        "pickup(reward)",
    ]
    novel = result.novel[0]
    assert [str(e) for e in novel.effects] == ["not in(reward,tube1)"]
    assert novel.tool == "stick1" and novel.objects == ("stick1", "reward", "tube1")
    assert novel.use is ToolUse.HELD
    assert (novel.t_start, novel.t_end) == (2.0, 4.0)
    assert result.supported


def test_grasp_jitter_is_smoothed_away():
    idle = [([], [])] * 5  # half a second between the real events
    flicker = trace(
        "stick-tube",
        ["empty(gripper)", "in(reward,tube1)"],
        [
            (["holding(robot,stick1)"], ["empty(gripper)"]),
            (["empty(gripper)"], ["holding(robot,stick1)"]),  # the grip is not firm yet...
            (["holding(robot,stick1)"], ["empty(gripper)"]),  # ...now it is
            *idle,
            ([], ["in(reward,tube1)"]),
            *idle,
            (["empty(gripper)"], ["holding(robot,stick1)"]),
            *idle,
            (["holding(robot,reward)"], ["empty(gripper)"]),
            *idle,
        ],
        dt=0.1,
    )
    domain = apriori_domain("stick-tube")
    clean = explain(parse_trace(flicker), domain, jitter_s=0.25)
    assert clean.names() == [
        "pickup(stick1)",
        "novel_1(stick1,reward,tube1)",
        "drop(stick1)",
        "pickup(reward)",
    ]
    raw = explain(parse_trace(flicker), domain, jitter_s=0.0)
    assert raw.names()[:3] == ["pickup(stick1)", "drop(stick1)", "pickup(stick1)"]


RAMP = trace(
    "ramp",
    ["empty(gripper)", "on(reward,platform1)"],
    [
        (["touching(robot,ramp1)"], []),  # the rival pushes a ramp...
        ([], []),
        (["against(ramp1,platform1)"], []),  # ...against the platform
        ([], ["touching(robot,ramp1)"]),
        (["touching(ramp1,robot)"], []),  # drives up it...
        (["on(robot,platform1)"], []),  # ...onto the platform
        (["holding(robot,reward)"], ["empty(gripper)", "on(reward,platform1)"]),
    ],
)


def test_the_ramp_demonstration_has_two_novel_behaviours_in_order():
    result = explain(parse_trace(RAMP), apriori_domain("ramp"))
    kinds = [s.kind for s in result.steps]
    assert kinds == [StepKind.NOVEL, StepKind.NOVEL, StepKind.ACTION]
    first, second = result.novel
    assert [str(e) for e in first.effects] == ["against(ramp1,platform1)"]
    assert [str(e) for e in second.effects] == ["on(robot,platform1)"]
    assert first.tool == second.tool == "ramp1"
    # The ramp is what the first behaviour moved; the second got the robot up it.
    assert (first.use, second.use) == (ToolUse.MOVED, ToolUse.SUPPORT)
    assert first.t_end <= second.t_start
    assert result.steps[-1].name == "pickup(reward,platform1)"
    assert result.supported


ITEMS = [f"item{i}" for i in range(1, 6)]
TRAY = trace(
    "tray",
    ["empty(gripper)", "at(robot,room1)", "at(tray1,room1)"] + [f"at({i},room1)" for i in ITEMS],
    [
        change
        for item in ITEMS
        for change in (
            (["holding(robot," + item + ")"], ["empty(gripper)"]),
            (["empty(gripper)", f"on({item},tray1)"], [f"holding(robot,{item})"]),
        )
    ]
    + [
        (["touching(robot,tray1)"], []),  # pushes the tray
        (
            ["at(tray1,room2)"] + [f"at({i},room2)" for i in ITEMS],
            ["at(tray1,room1)"] + [f"at({i},room1)" for i in ITEMS],
        ),  # through the door
        (["at(robot,room2)"], ["at(robot,room1)"]),
    ],
    goal=[f"at({i},room2)" for i in ITEMS],
)


def test_the_tray_demonstration_is_explained():
    result = explain(parse_trace(TRAY), apriori_domain("tray"))
    names = result.names()
    assert names[:10] == [f"{verb}({i})" for i in ITEMS for verb in ("pickup", "drop")]
    novel = result.novel[0]
    assert novel.tool == "tray1"
    assert novel.use is ToolUse.CARRIES  # the loads were on it before
    assert {str(e) for e in novel.effects} == {f"at({i},room2)" for i in ITEMS}
    assert names[-1] == "goto(room1,room2)"


SUPPORT_DOMAIN_TEXT = """(define (domain support) (:requirements :strips)
  (:predicates (p) (q) (r) (s) (goal))
  (:action a1 :parameters () :precondition (and) :effect (and (p) (q)))
  (:action a2 :parameters () :precondition (and) :effect (and (p) (r)))
  (:action finish :parameters () :precondition (q) :effect (goal)))"""
SUPPORT_DOMAIN = read_domain(SUPPORT_DOMAIN_TEXT)


def test_two_fitting_explanations_are_resolved_by_the_support_constraint():
    # p, q and r appear together: both a1 and a2 terminate there. Only a1 supports
    # the later action (finish needs q), so a1 is chosen.
    raw = trace(None, [], [(["p", "q", "r"], []), (["goal"], [])])
    raw.pop("problem")
    result = explain(parse_trace(raw), SUPPORT_DOMAIN)
    assert result.names() == ["a1", "finish"] and result.supported
    # With the later need on r instead, a2 is chosen.
    other = read_domain(
        str_replace(SUPPORT_DOMAIN_TEXT, "(q) :effect (goal)", "(r) :effect (goal)")
    )
    assert explain(parse_trace(raw), other).names() == ["a2", "finish"]


def str_replace(text, old, new):
    assert old in text
    return text.replace(old, new)


def test_a_trace_that_makes_no_sense_says_where():
    raw = trace(
        "stick-tube",
        ["empty(gripper)", "in(reward,tube1)"],
        [([], []), (["in(stick1,tube1)"], []), ([], [])],
    )
    with pytest.raises(ExplanationFailure, match="state 2") as info:
        explain(parse_trace(raw), apriori_domain("stick-tube"))
    assert info.value.info["state"] == 2


@pytest.mark.parametrize(
    "raw,message",
    [
        ({"states": []}, "empty"),
        (
            {"states": [{"t": 1.0, "atoms": []}, {"t": 0.5, "atoms": []}]},
            "state 1: time goes backwards",
        ),
        ({"states": [{"t": 0, "atoms": ["in(reward,"]}]}, "state 0: malformed atom 'in(reward,'"),
        ({"states": [{"t": 0, "atoms": ["in(X,tube1)"]}]}, "state 0: malformed atom"),
        ({"states": [{"atoms": []}]}, "state 0"),
        ({"states": "none"}, 'list of "states"'),
    ],
)
def test_bad_traces_name_the_state_and_the_atom(raw, message):
    with pytest.raises(InputError, match=re.escape(message)):
        parse_trace(raw)


def test_an_atom_outside_the_domain_is_refused():
    demo = parse_trace(
        {"states": [{"t": 0, "atoms": ["empty(gripper)"]}, {"t": 1, "atoms": ["flying(robot)"]}]}
    )
    with pytest.raises(InputError, match="state 1: atom flying\\(robot\\)"):
        check_against(demo, apriori_domain("stick-tube"))


def test_explain_command(tmp_path):
    path = tmp_path / "trace.json"
    path.write_text(json.dumps(STICK_TUBE))
    out = subprocess.run(
        [sys.executable, "-m", "toolwise", "explain", str(path), "--json"],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stderr
    steps = json.loads(out.stdout)["explanation"]
    assert [s["kind"] for s in steps] == ["action", "novel", "action", "action"]
    assert steps[1] == {
        "kind": "novel",
        "name": "novel_1(stick1,reward,tube1)",
        "effects": ["not in(reward,tube1)"],
        "objects": ["stick1", "reward", "tube1"],
        "tool": "stick1",
        "use": "held",
        "t_start": 2.0,
        "t_end": 4.0,
    }
    bad = tmp_path / "bad.json"
    bad.write_text('{"states": [{"t": 0, "atoms": ["in(reward,"]}]}')
    err = subprocess.run(
        [sys.executable, "-m", "toolwise", "explain", str(bad)], capture_output=True, text=True
    )
    assert err.returncode == 2 and "state 0" in err.stderr and "Traceback" not in err.stderr
    broken = tmp_path / "broken.json"
    broken.write_text(
        json.dumps(trace("stick-tube", ["empty(gripper)"], [(["in(stick1,tube1)"], [])]))
    )
    fails = subprocess.run(
        [sys.executable, "-m", "toolwise", "explain", str(broken)], capture_output=True, text=True
    )
    assert fails.returncode == 1 and "stops making sense at state 1" in fails.stderr
