"""From a learned clause and the explanation to an action the planner uses."""

import pytest

from tests.conftest import sticks_problem
from toolwise.core.errors import PlanningFailure
from toolwise.core.syntax import parse_literal
from toolwise.generaliser.ilp import learn
from toolwise.generaliser.model import Behaviour, action_name, incorporate, learned_actions
from toolwise.planning.base import Budget, get_planner
from toolwise.problems import apriori_domain
from toolwise.problems.concepts import make_examples
from toolwise.strips.pddl_read import read_domain
from toolwise.strips.pddl_write import domain_to_pddl

STICK_BEHAVIOUR = Behaviour(
    objects=(("stick1", "stick"), ("reward", "box"), ("tube1", "tube")),
    preconditions=(parse_literal("holding(robot,stick1)"), parse_literal("in(reward,tube1)")),
    effects=(parse_literal("not in(reward,tube1)"),),
    roles={"stick": "stick1", "tube": "tube1", "box": "reward"},
)


@pytest.fixture(scope="module")
def learned_domain():
    theory = learn(make_examples("stick-tube", 32, seed=1))
    types = dict(STICK_BEHAVIOUR.objects)
    name = action_name("stick", STICK_BEHAVIOUR.effects, types)
    (action,) = learned_actions(name, STICK_BEHAVIOUR, theory)
    return incorporate(apriori_domain("stick-tube"), [action])


def test_the_learned_action_reads_like_push_from_tube(learned_domain):
    action = learned_domain.action("stick_out_of_tube")
    assert action.describe().splitlines() == [
        "stick_out_of_tube(Stick - stick, Box - box, Tube - tube):",
        "  PRE: holding(robot,Stick), in(Box,Tube), length(Stick) > length(Tube), "
        "width(Stick) < width(Tube)",
        "  ADD: ",
        "  DEL: in(Box,Tube)",
    ]


def test_it_exports_to_pddl_and_reads_back(learned_domain):
    text = domain_to_pddl(learned_domain)
    assert "(> (length ?stick) (length ?tube))" in text
    assert "(< (width ?stick) (width ?tube))" in text
    again = read_domain(text)
    assert again.action("stick_out_of_tube") == learned_domain.action("stick_out_of_tube")


@pytest.mark.parametrize("backend", ["pop", "pyperplan"])
def test_the_planner_picks_a_stick_that_satisfies_the_learned_precondition(backend, learned_domain):
    sticks = {"s1": (0.3, 0.04), "s2": (0.7, 0.05), "s3": (0.8, 0.15), "s4": (0.4, 0.02)}
    plan = get_planner(backend).solve(sticks_problem(learned_domain, sticks), Budget(time_s=20))
    assert "stick_out_of_tube(s2,reward,tube1)" in plan.text()
    assert plan.text()[-1] == "pickup(reward)"


def test_no_plan_when_no_stick_satisfies_it(learned_domain):
    sticks = {"s1": (0.3, 0.04), "s3": (0.8, 0.15)}
    with pytest.raises(PlanningFailure):
        get_planner("pop").solve(sticks_problem(learned_domain, sticks), Budget(time_s=20))


def test_symbolic_tests_declare_their_values():
    from toolwise.core.syntax import parse_clause
    from toolwise.generaliser.ilp import LearnedClause, Theory

    clause = parse_clause("useful(E) :- stick(E,S), colour(S,red), length(S,Ls), Ls > 0.4")
    theory = Theory("useful", (LearnedClause(clause, 3, 0, "e0"),))
    (action,) = learned_actions("red_stick", STICK_BEHAVIOUR, theory)
    assert [str(c) for c in action.precondition[2:]] == ["colour(Stick,red)", "length(Stick) > 0.4"]
    domain = incorporate(apriori_domain("stick-tube"), [action])
    assert ("red", "symbol") in domain.constants
    assert "(colour ?stick red)" in domain_to_pddl(domain)


@pytest.mark.parametrize("backend", ["pop", "pyperplan"])
def test_a_clause_with_margins_becomes_an_action_the_planners_keep(backend):
    from toolwise.core.syntax import parse_clause
    from toolwise.generaliser.ilp import LearnedClause, Theory

    clause = parse_clause(
        "useful(E) :- stick(E,S), tube(E,T), length(S,Ls), length(T,Lt), Ls > Lt + 0.12, "
        "width(S,Ws), width(T,Wt), Ws < Wt - 0.02"
    )
    theory = Theory("useful", (LearnedClause(clause, 5, 0, "e0"),))
    (action,) = learned_actions("stick_out_of_tube", STICK_BEHAVIOUR, theory)
    assert [str(c) for c in action.precondition[2:]] == [
        "length(Stick) > length(Tube) + 0.12",
        "width(Stick) < width(Tube) - 0.02",
    ]
    domain = incorporate(apriori_domain("stick-tube"), [action])
    text = domain_to_pddl(domain)
    assert "(> (length ?stick) (+ (length ?tube) 0.12))" in text
    assert read_domain(text).action("stick_out_of_tube") == action
    # s1 is longer than the tube (0.5) by too little, s3 narrower by too little.
    sticks = {"s1": (0.6, 0.04), "s2": (0.7, 0.05), "s3": (0.8, 0.09)}
    plan = get_planner(backend).solve(sticks_problem(domain, sticks), Budget(time_s=20))
    assert "stick_out_of_tube(s2,reward,tube1)" in plan.text()


def test_a_clause_about_a_group_speaks_of_all_its_members_distinct():
    from toolwise.core.logic import Const, Func
    from toolwise.core.state import AbstractState
    from toolwise.core.syntax import parse_clause
    from toolwise.generaliser.ilp import LearnedClause, Theory
    from toolwise.strips.domain import Problem
    from toolwise.strips.grounding import ground

    loads = ("item1", "item2", "item3")
    behaviour = Behaviour(
        objects=(("tray1", "tray"), *((n, "box") for n in loads), ("room2", "room")),
        preconditions=tuple(parse_literal(f"on({n},tray1)") for n in loads),
        effects=tuple(parse_literal(f"at({n},room2)") for n in loads),
        roles={"tray": "tray1", "box": "item3", "room": "room2"},
        groups={"box": loads},
    )
    clause = parse_clause(
        "useful(E) :- tray(E,T), box(E,B), area(T,At), area(B,Ab), At > Ab + 0.05, "
        "size(B,Sb), Sb < 0.08"
    )
    theory = Theory("useful", (LearnedClause(clause, 4, 0, "e0"),))
    (action,) = learned_actions("tray_to_at_room", behaviour, theory)
    said = [str(c) for c in action.precondition]
    assert "area(Tray) > total_area(Box,Box2,Box3) + 0.05" in said
    assert "largest_size(Box,Box2,Box3) < 0.08" in said
    assert sum("!=" in c for c in said) == 3  # every pair of members distinct
    domain = incorporate(apriori_domain("tray"), [action])
    text = domain_to_pddl(domain)
    assert "(total_area ?box ?box2 ?box3)" in text and "(not (= ?box ?box2))" in text
    assert read_domain(text).action("tray_to_at_room") == action
    # The planner judges the group from its members' own sizes, and never one load thrice.
    sizes = {
        "tray1": (0.5, 0.3),
        "item1": (0.05, 0.05),
        "item2": (0.06, 0.05),
        "item3": (0.07, 0.04),
    }
    values = {
        Func(attr, (Const(o),)): v
        for o, lw in sizes.items()
        for attr, v in zip(("length", "width"), lw, strict=True)
    }
    values[Func("area", (Const("tray1"),))] = 0.15
    init = AbstractState([parse_literal(f"on({n},tray1)").atom for n in loads], values)
    objects = (
        ("tray1", "tray"),
        *((n, "box") for n in loads),
        ("room2", "room"),
        ("room1", "room"),
    )
    problem = Problem("p", domain, objects, init, ())
    carried = [a for a in ground(problem).actions if a.name == "tray_to_at_room"]
    assert carried and all(len(set(map(str, a.args[1:4]))) == 3 for a in carried)
