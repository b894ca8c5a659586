"""The Manipulation Learner: contact experiments with a held stick and a box."""

import json

import pytest

from toolwise.manipulation.experiments import run_experiments
from toolwise.manipulation.learner import CULL_M, CULL_RAD, MAX_KEPT, learn_tool_primitives
from toolwise.motion.tools import ToolPrimitive, contacts
from toolwise.world.objects import Kind, ObjectSpec

STICK = ObjectSpec("stick1", Kind.STICK, 0.0, 0.0, 0.8, 0.03, 0.03)
BOX = ObjectSpec("reward", Kind.BOX, 0.0, 0.0, 0.06, 0.06, 0.06)


@pytest.fixture(scope="module")
def trials():
    return run_experiments(STICK, BOX, contacts(0.03, 0.03), repeats=3, seed=0)


def test_a_straight_push_is_learned_and_contacts_that_barely_move_the_box_are_not(trials):
    kept = learn_tool_primitives(trials)
    straight = kept[0]
    assert straight.primitive == "forward" and straight.contact.angle == 0.0
    assert straight.object.dx > 0.12 and abs(straight.object.dy) < 0.02
    assert abs(straight.object.dtheta) < 0.1
    # Reversing pulls the stick's tip away from the box: the box stays put, and
    # no such contact is kept.
    barely = [t for t in trials if t.primitive == "reverse"]
    assert barely and all(abs(t.object.dx) < CULL_M for t in barely)
    for p in kept:
        assert p.moves_object_m >= CULL_M or abs(p.object.dtheta) >= CULL_RAD
        assert p.primitive != "reverse"


def test_at_most_eight_primitives_are_kept_and_none_twice(trials):
    kept = learn_tool_primitives(trials)
    assert 0 < len(kept) <= MAX_KEPT
    assert [p.name for p in kept] == [f"T{i + 1}" for i in range(len(kept))]
    assert len({(p.primitive, p.contact) for p in kept}) == len(kept)
    assert len(learn_tool_primitives(trials, max_kept=3)) == 3


def test_the_same_seed_gives_the_same_primitives(trials):
    again = run_experiments(STICK, BOX, contacts(0.03, 0.03), repeats=3, seed=0)
    assert learn_tool_primitives(again) == learn_tool_primitives(trials)


def test_tool_primitives_round_trip_through_json(trials):
    kept = learn_tool_primitives(trials)
    text = json.dumps([p.to_json() for p in kept])
    assert tuple(ToolPrimitive.from_json(raw) for raw in json.loads(text)) == kept
