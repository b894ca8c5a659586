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


def test_every_face_that_moves_the_object_keeps_a_primitive_strong_or_not():
    # Pushed at its sides a heavy object moves twice as far as pushed at its
    # end; the end's push is weak, but it alone takes the object along its axis.
    from toolwise.manipulation.experiments import Trial
    from toolwise.motion.primitives import Displacement
    from toolwise.motion.tools import Contact

    def trial(face, offset, angle, primitive, dx):
        moved = Displacement(dx, 0.0, 0.0)
        return Trial(Contact(face, offset, angle), primitive, moved, moved, (0.3, 0.0, 0.0))

    strong = [
        trial(face, offset, angle, primitive, 0.12)
        for face in (1, 3)
        for offset in (-0.1, 0.0, 0.1)
        for angle in (-0.35, 0.0, 0.35)
        for primitive in ("forward", "forward-left")
    ]
    weak = [trial(2, 0.0, 0.0, "forward", 0.05)]
    assert len(learn_tool_primitives(strong)) == 4  # each face, each primitive, once
    kept = learn_tool_primitives(strong + weak, max_kept=3)
    assert {p.contact.face for p in kept} == {1, 2, 3}
    assert kept[0].moves_object_m > 0.1  # the strongest still comes first


def test_with_no_tool_the_fingers_push_a_ramp_by_its_toe():
    from toolwise.motion.primitives import ROBOT_PRIMITIVES
    from toolwise.motion.tools import Contact

    ramp = ObjectSpec("ramp1", Kind.RAMP, 0.0, 0.0, 0.7, 0.5, 0.16)
    forward = tuple(p for p in ROBOT_PRIMITIVES if p.name in ("forward", "reverse"))
    trials = run_experiments(None, ramp, [Contact(2, 0.0, 0.0)], forward, repeats=2, seed=0)
    pushed = [t for t in trials if t.primitive == "forward"]
    assert all(t.object.dx > 0.05 and abs(t.object.dtheta) < 0.05 for t in pushed)
    # Backing away, the fingers leave the ramp where it is.
    assert all(abs(t.object.dx) < CULL_M for t in trials if t.primitive == "reverse")
    (kept,) = learn_tool_primitives(trials)
    assert kept.primitive == "forward" and kept.contact.face == 2
