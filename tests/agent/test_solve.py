"""Judging candidate tools against a learned precondition, before any planning."""

from tests.agent.test_knowledge import kb  # noqa: F401 - the fixture
from toolwise.agent.solve import judge_tools
from toolwise.core.logic import Atom, Const, Func
from toolwise.core.state import AbstractState


def state(sticks):
    values = {Func("length", (Const("tube1"),)): 0.5, Func("width", (Const("tube1"),)): 0.1}
    for name, (length, width) in sticks.items():
        values[Func("length", (Const(name),))] = length
        values[Func("width", (Const(name),))] = width
    atoms = [Atom("in", (Const("reward"), Const("tube1"))), Atom("empty", (Const("gripper"),))]
    return AbstractState(atoms, values)


def test_each_stick_is_judged_with_the_reason(kb):  # noqa: F811
    sticks = {"s1": (0.3, 0.04), "s2": (0.7, 0.05), "s3": (0.8, 0.15), "s4": (0.9, 0.02)}
    objects = (("reward", "box"), ("tube1", "tube"), *((n, "stick") for n in sticks))
    (action,) = kb.learned
    judged = {
        j.tool: j for j in judge_tools(action, kb.domain("stick-tube"), objects, state(sticks))
    }
    assert not judged["s1"].satisfies and "length(s1) > length(tube1) is false" in judged["s1"].why
    assert not judged["s3"].satisfies and "width(s3) < width(tube1)" in judged["s3"].why
    assert judged["s2"].satisfies and judged["s4"].satisfies
    # s4 is longer and narrower: the wider margin, so it is tried first.
    assert judged["s4"].margin > judged["s2"].margin
