"""The Observer in vocabularies unlike the project's own (issue 22).

Three hand-written domains: none has a ``robot`` constant, places are
objects, and holding is one argument or none. Each is explained from a
clean trace, a jittery one (the hold and the effect flicker), one with a
detour, and one whose effects come in a burst. The tool, the steps and the
effects must come out as a person would read them.
"""

import pytest

from toolwise.observer.explain import explain
from toolwise.observer.traces import parse_trace
from toolwise.strips.pddl_read import read_domain

FETCH = read_domain(
    """(define (domain fetch) (:requirements :strips :typing)
  (:types thing place)
  (:predicates (holding ?o - thing) (handfree) (at ?p - place)
               (lies ?o - thing ?p - place) (loose ?o - thing) (lit ?p - place))
  (:action grab :parameters (?o - thing ?p - place)
    :precondition (and (handfree) (at ?p) (lies ?o ?p) (loose ?o) (lit ?p))
    :effect (and (holding ?o) (not (handfree)) (not (lies ?o ?p))))
  (:action release :parameters (?o - thing ?p - place)
    :precondition (and (holding ?o) (at ?p))
    :effect (and (handfree) (lies ?o ?p) (not (holding ?o))))
  (:action walk :parameters (?a ?b - place)
    :precondition (at ?a)
    :effect (and (at ?b) (not (at ?a)))))"""
)

KITCHEN_TEXT = """(define (domain kitchen) (:requirements :strips :typing)
  (:types utensil food spot)
  (:predicates (carrying ?x - object) (hands-empty) (near ?s - spot)
               (put ?x - object ?s - spot) (in-jar ?f - food) (reachable ?f - food))
  (:action take-utensil :parameters (?u - utensil ?s - spot)
    :precondition (and (hands-empty) (near ?s) (put ?u ?s))
    :effect (and (carrying ?u) (not (hands-empty)) (not (put ?u ?s))))
  (:action take-food :parameters (?f - food ?s - spot)
    :precondition (and (hands-empty) (near ?s) (reachable ?f))
    :effect (and (carrying ?f) (not (hands-empty))))
  (:action lay-down :parameters (?u - utensil ?s - spot)
    :precondition (and (carrying ?u) (near ?s))
    :effect (and (hands-empty) (put ?u ?s) (not (carrying ?u))))
  (:action step :parameters (?a ?b - spot)
    :precondition (near ?a)
    :effect (and (near ?b) (not (near ?a)))))"""
KITCHEN = read_domain(KITCHEN_TEXT)

# Nothing is held here: the block is shoved, and comes to rest against the ledge.
SHOVE = read_domain(
    """(define (domain shove) (:requirements :strips :typing)
  (:types block place)
  (:predicates (stands ?p - place) (free ?b - block) (against ?b - block ?p - place)
               (up ?p - place))
  (:action climb :parameters (?b - block ?p - place ?q - place)
    :precondition (and (stands ?q) (free ?b) (against ?b ?p))
    :effect (and (up ?p) (not (stands ?q))))
  (:action go :parameters (?a ?b - place)
    :precondition (stands ?a)
    :effect (and (stands ?b) (not (stands ?a)))))"""
)


def trace(start, changes, goal, objects):
    """A trace from a start state and timed (t, add, delete) changes."""
    atoms = set(start)
    states = [{"t": 0.0, "atoms": sorted(atoms)}]
    for t, add, delete in changes:
        atoms = (atoms - set(delete)) | set(add)
        states.append({"t": t, "atoms": sorted(atoms)})
    return parse_trace({"objects": objects, "goal": goal, "states": states})


def flicker(changes, at, atom, on):
    """``changes`` with ``atom`` flicking on (or off) at ``at`` and back 0.2 s later."""
    flick, back = ((at, [atom], []), (at + 0.2, [], [atom]))
    if not on:
        flick, back = ((at, [], [atom]), (at + 0.2, [atom], []))
    return sorted([*changes, flick, back])


# -- fetch: one-argument holding, places as objects ---------------------------

FETCH_START = ["handfree", "at(shelf)", "lies(rake,shelf)", "loose(rake)", "lit(shelf)"]
FETCH_START += ["lies(prize,pit)", "lit(pit)"]
FETCH_OBJECTS = {"rake": "thing", "prize": "thing", "shelf": "place", "pit": "place"}
FETCH_OBJECTS["hall"] = "place"


def fetch(variant, then=()):
    to_pit = [(3.0, ["at(pit)"], ["at(shelf)"])]
    if variant == "detour":
        to_pit = [(2.0, ["at(hall)"], ["at(shelf)"]), (3.0, ["at(pit)"], ["at(hall)"])]
    changes = [
        (1.0, ["holding(rake)"], ["handfree", "lies(rake,shelf)"]),
        *to_pit,
        (5.0, ["loose(prize)"], []),
        (7.0, ["handfree", "lies(rake,pit)"], ["holding(rake)"]),
        (9.0, ["holding(prize)"], ["handfree", "lies(prize,pit)"]),
    ]
    if variant == "jitter":
        changes = flicker(changes, 4.0, "holding(rake)", False)  # the grip slips a moment
        changes = flicker(changes, 4.7, "loose(prize)", True)  # flickers as it comes loose
    if variant == "burst":  # the prize comes loose, and the pit lights up a moment later
        changes = [c for c in changes if c[0] != 5.0]
        changes += [(5.0, ["loose(prize)"], []), (5.3, [], ["lit(pit)"]), (5.6, ["lit(pit)"], [])]
        changes = sorted(changes)
    return trace(FETCH_START, [*changes, *then], ["holding(prize)"], FETCH_OBJECTS)


@pytest.mark.parametrize("variant", ["clean", "jitter", "detour", "burst"])
def test_fetch_finds_the_rake_from_the_grab_that_took_hold_of_it(variant):
    result = explain(fetch(variant), FETCH)
    walks = ["walk(shelf,hall)", "walk(hall,pit)"] if variant == "detour" else ["walk(shelf,pit)"]
    assert result.names() == [
        "grab(rake,shelf)",
        *walks,
        "novel_1(rake,prize)",
        "release(rake,pit)",
        "grab(prize,pit)",
    ]
    (novel,) = result.novel
    assert novel.tool == "rake"
    assert [str(e) for e in novel.effects] == ["loose(prize)"]
    # It needed the rake in hand; that the rake was loose all along is no need.
    assert [str(p) for p in novel.preconditions] == ["holding(rake)"]
    assert result.supported and result.unsupported is None


def test_a_step_that_supports_nothing_later_is_named():
    # With the prize in hand, the rival wanders back to the shelf: that walk is no
    # part of reaching the goal.
    result = explain(fetch("clean", then=[(11.0, ["at(shelf)"], ["at(pit)"])]), FETCH)
    assert result.names()[-1] == "walk(pit,shelf)"
    assert not result.supported and result.unsupported == "walk(pit,shelf)"


# -- kitchen: holding by another name, hyphens, no agent at all ----------------

KITCHEN_START = ["hands-empty", "near(drawer)", "put(spoon,drawer)", "in-jar(cookie)"]
KITCHEN_OBJECTS = {"spoon": "utensil", "cookie": "food", "drawer": "spot", "jar": "spot"}
KITCHEN_OBJECTS["sink"] = "spot"


def kitchen(variant):
    to_jar = [(2.0, ["near(jar)"], ["near(drawer)"])]
    if variant == "detour":
        to_jar = [(1.5, ["near(sink)"], ["near(drawer)"]), (2.0, ["near(jar)"], ["near(sink)"])]
    scoop = [(4.0, ["reachable(cookie)"], [])]
    if variant == "burst":  # out of the jar, then within reach, four tenths apart
        scoop = [(4.0, [], ["in-jar(cookie)"]), (4.4, ["reachable(cookie)"], [])]
    changes = [
        (1.0, ["carrying(spoon)"], ["hands-empty", "put(spoon,drawer)"]),
        *to_jar,
        *scoop,
        (6.0, ["hands-empty", "put(spoon,jar)"], ["carrying(spoon)"]),
        (8.0, ["carrying(cookie)"], ["hands-empty"]),
    ]
    if variant == "jitter":
        changes = flicker(changes, 3.0, "carrying(spoon)", False)
        changes = flicker(changes, 3.7, "reachable(cookie)", True)
    return trace(KITCHEN_START, changes, ["carrying(cookie)"], KITCHEN_OBJECTS)


@pytest.mark.parametrize("variant", ["clean", "jitter", "detour", "burst"])
def test_kitchen_finds_the_spoon_and_keeps_the_scoop_one_behaviour(variant):
    domain = KITCHEN
    if variant == "burst":  # the jar's hold on the cookie is part of what is watched
        text = KITCHEN_TEXT.replace("(reachable ?f))", "(reachable ?f) (not (in-jar ?f)))")
        domain = read_domain(text.replace(":typing)", ":typing :negative-preconditions)"))
    result = explain(kitchen(variant), domain)
    steps = ["step(drawer,sink)", "step(sink,jar)"] if variant == "detour" else ["step(drawer,jar)"]
    assert result.names() == [
        "take-utensil(spoon,drawer)",
        *steps,
        "novel_1(spoon,cookie)",
        "lay-down(spoon,jar)",
        "take-food(cookie,jar)",
    ]
    (novel,) = result.novel
    assert novel.tool == "spoon"
    expected = ["reachable(cookie)"]
    if variant == "burst":
        expected = ["not in-jar(cookie)", "reachable(cookie)"]
    assert sorted(str(e) for e in novel.effects) == expected
    needed = ["carrying(spoon)", "in-jar(cookie)"] if variant == "burst" else ["carrying(spoon)"]
    assert sorted(str(p) for p in novel.preconditions) == needed
    assert result.supported


# -- shove: nothing held; the effects of one push arrive one after another ------

SHOVE_START = ["stands(yard)"]
SHOVE_OBJECTS = {"box1": "block", "ledge": "place", "yard": "place", "shed": "place"}


def shove(variant, apart=0.3):
    """The push's two effects come ``apart`` seconds apart (at once, when clean)."""
    to_box = [(1.0, ["stands(shed)"], ["stands(yard)"]), (2.0, ["stands(yard)"], ["stands(shed)"])]
    push = [(4.0, ["free(box1)"], []), (4.0 + apart, ["against(box1,ledge)"], [])]
    if variant in ("clean", "detour"):
        push = [(4.0, ["free(box1)", "against(box1,ledge)"], [])]
    changes = [
        *(to_box if variant == "detour" else []),
        *push,
        (7.0, ["up(ledge)"], ["stands(yard)"]),
    ]
    if variant == "jitter":
        changes = flicker(changes, 4.0 + apart + 0.1, "against(box1,ledge)", False)
    return trace(SHOVE_START, sorted(changes), ["up(ledge)"], SHOVE_OBJECTS)


@pytest.mark.parametrize("variant", ["clean", "jitter", "detour", "burst"])
def test_shove_keeps_a_push_that_comes_to_rest_one_behaviour(variant):
    result = explain(shove(variant), SHOVE)
    detour = ["go(yard,shed)", "go(shed,yard)"] if variant == "detour" else []
    assert result.names() == [*detour, "novel_1(box1,ledge)", "climb(box1,ledge,yard)"]
    (novel,) = result.novel
    assert novel.tool is None  # nothing was held, and this vocabulary has no contact
    assert sorted(str(e) for e in novel.effects) == ["against(box1,ledge)", "free(box1)"]
    assert result.supported


def test_changes_far_apart_are_two_behaviours():
    result = explain(shove("burst", apart=2.0), SHOVE)
    assert [len(s.effects) for s in result.novel] == [1, 1]
