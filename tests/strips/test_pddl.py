import re
from pathlib import Path

import pytest

from tests.conftest import DATA, carry_problem, sticks_problem
from toolwise.core.errors import DomainError, InputError, ParseError
from toolwise.core.logic import Comparison, CompOp, Const, Func, Literal
from toolwise.strips.pddl_read import load_domain, load_problem, read_domain, read_problem
from toolwise.strips.pddl_write import domain_to_pddl, problem_to_pddl

DOMAINS = sorted((DATA / "pddl").glob("*.pddl"))


def test_figure_2_reads_as_the_paper_writes_it(apriori):
    pickup = apriori.action("pickup")
    assert [str(c) for c in pickup.precondition] == ["empty(gripper)", "not in(Obj,Tube)"]
    assert pickup.quantified[0].type == "tube"
    assert [str(a) for a in pickup.add] == ["holding(robot,Obj)"]


def test_numeric_comparisons_read_as_comparisons(learned):
    pre = learned.action("push-from-tube").precondition
    comps = [c for c in pre if isinstance(c, Comparison)]
    assert [str(c) for c in comps] == ["length(Stick) > length(Tube)", "width(Stick) < width(Tube)"]


@pytest.mark.parametrize("path", DOMAINS, ids=lambda p: p.name)
def test_domain_round_trips(path):
    domain = read_domain(path.read_text())
    again = read_domain(domain_to_pddl(domain))
    assert again == domain


def test_shipped_domain_round_trips(apriori):
    assert read_domain(domain_to_pddl(apriori)) == apriori


def test_problem_round_trips_with_values(learned):
    problem = sticks_problem(learned, {"s1": (0.3, 0.04), "s2": (0.7, 0.05)})
    again = read_problem(problem_to_pddl(problem), learned)
    assert again == problem
    assert again.init.value(Func("length", (Const("s2"),))) == 0.7


def test_carry_problem_round_trips():
    problem = carry_problem(5)
    assert read_problem(problem_to_pddl(problem), problem.domain) == problem


def test_the_pddl_package_reads_what_we_write(learned):
    pddl = pytest.importorskip("pddl")
    from pddl.logic.base import ExistsCondition, Not

    text = domain_to_pddl(learned)
    theirs = (
        pddl.parse_domain_from_string(text)
        if hasattr(pddl, "parse_domain_from_string")
        else _parse_with_pddl(text)
    )
    names = {a.name for a in theirs.actions}
    assert names == {a.name for a in learned.actions}
    pickup = next(a for a in theirs.actions if a.name == "pickup")
    negated = [op for op in pickup.precondition.operands if isinstance(op, Not)]
    assert isinstance(negated[0].argument, ExistsCondition)


def _parse_with_pddl(text: str):
    from pddl.parser.domain import DomainParser

    return DomainParser()(text)


def test_the_pddl_package_reads_our_problems(learned):
    pytest.importorskip("pddl")
    from pddl.parser.problem import ProblemParser

    problem = sticks_problem(learned, {"s1": (0.3, 0.04)})
    theirs = ProblemParser()(problem_to_pddl(problem))
    assert {o.name for o in theirs.objects} == {"reward", "s1", "tube1"}


def _numeric(precondition: str) -> str:
    return (
        "(define (domain d) (:requirements :strips :numeric-fluents)\n"
        " (:predicates (p ?x)) (:functions (len ?x))\n"
        f" (:action a :parameters (?x) :precondition {precondition} :effect (p ?x)))"
    )


BAD_DOMAINS = {
    "unbalanced": ("(define (domain d) (:predicates (p ?x))", "never closed", 1),
    "unknown predicate": (
        "(define (domain d)\n (:predicates (p ?x))\n (:action a :parameters (?x)"
        "\n :precondition (q ?x) :effect (p ?x)))",
        "unknown predicate q",
        4,
    ),
    "arity": (
        "(define (domain d)\n (:predicates (p ?x))\n (:action a :parameters (?x ?y)\n"
        " :precondition (p ?x ?y) :effect (p ?x)))",
        "takes 1 arguments, got 2",
        4,
    ),
    "unknown type": (
        "(define (domain d)\n (:types a)\n (:predicates (p ?x - b)))",
        "unknown type b",
        None,
    ),
    "undeclared variable": (
        "(define (domain d)\n (:predicates (p ?x))\n (:action a :parameters ()\n :effect (p ?z)))",
        "variable ?z is not declared",
        4,
    ),
    "unsupported effect": (
        "(define (domain d)\n (:predicates (p ?x))\n (:action a :parameters (?x)"
        "\n :effect (forall (?y) (p ?y))))",
        "not supported",
        4,
    ),
    "unsupported requirement": (
        "(define (domain d) (:requirements :durative-actions))",
        ":durative-actions is not supported",
        1,
    ),
    "empty": ("", "empty", None),
    "a margin that is no number": (
        _numeric("(> (len ?x) (+ (len ?x) (len ?x)))"),
        "one side must be a number",
        None,
    ),
    "an expression negated": (
        _numeric("(> (len ?x) (- (len ?x)))"),
        "negates a number here",
        None,
    ),
    "two numbers compared": (_numeric("(> 0.1 (+ 0.05 0.02))"), "two numbers", None),
    "division": (
        _numeric("(> (len ?x) (/ (len ?x) 2))"),
        "arithmetic (/ ...) is not supported",
        None,
    ),
    "a product of two expressions": (
        _numeric("(> (len ?x) (* (len ?x) (len ?x)))"),
        "one side must be one",
        None,
    ),
    "a factor that is not positive": (
        _numeric("(> (len ?x) (* -2 (len ?x)))"),
        "scales by a positive number",
        None,
    ),
    "both sides scaled": (
        _numeric("(> (* 3 (len ?x)) (* 2 (len ?x)))"),
        "only one side of a comparison may be scaled",
        None,
    ),
}


@pytest.mark.parametrize("name", sorted(BAD_DOMAINS))
def test_bad_domains_name_the_line_and_the_fault(name):
    text, message, line = BAD_DOMAINS[name]
    with pytest.raises(InputError) as info:
        read_domain(text, source="bad.pddl")
    assert message in str(info.value)
    assert str(info.value).startswith("bad.pddl")
    if line is not None:
        assert str(info.value).startswith(f"bad.pddl:{line}:")
    assert isinstance(info.value, ParseError | DomainError)


BAD_PROBLEMS = {
    "undefined object": ("(:init (empty gripper) (in reward tube9))", "undefined object tube9"),
    "undeclared goal predicate": (
        "(:init (empty gripper)) (:goal (has robot reward))",
        "unknown predicate has",
    ),
    "arity": ("(:init (empty gripper reward))", "takes 1 arguments, got 2"),
    "type": ("(:init (in tube1 reward))", "has type tube but in wants item"),
    "wrong domain": ("", "but the domain is 'stick-tube'"),
}


@pytest.mark.parametrize("name", sorted(BAD_PROBLEMS))
def test_bad_problems_name_the_line_and_the_fault(name, apriori):
    body, message = BAD_PROBLEMS[name]
    domain_name = "other" if name == "wrong domain" else "stick-tube"
    goal = "" if "(:goal" in body else "\n (:goal (holding robot reward))"
    text = (
        f"(define (problem p) (:domain {domain_name})\n"
        f" (:objects reward - box tube1 - tube)\n {body}{goal})"
    )
    with pytest.raises(InputError) as info:
        read_problem(text, apriori, source="p.pddl")
    assert message in str(info.value)
    assert str(info.value).startswith("p.pddl:")


def test_missing_file_is_input_error(apriori, tmp_path: Path):
    with pytest.raises(InputError, match="no such PDDL file"):
        load_problem(tmp_path / "nope.pddl", apriori)


def test_negated_equality_reads_as_not_equal():
    domain = read_domain("""(define (domain d) (:requirements :strips :equality)
      (:predicates (at ?x)) (:action move :parameters (?a ?b)
      :precondition (and (at ?a) (not (= ?a ?b))) :effect (and (at ?b) (not (at ?a)))))""")
    pre = domain.action("move").precondition
    assert isinstance(pre[0], Literal)
    assert isinstance(pre[1], Comparison) and pre[1].op is CompOp.NE
    assert read_domain(domain_to_pddl(domain)) == domain


def test_margins_read_as_offsets_and_write_back():
    domain = load_domain(DATA / "pddl" / "stick_tube_margins.pddl")
    pre = domain.action("push-from-tube").precondition
    comps = [str(c) for c in pre if isinstance(c, Comparison)]
    assert comps == ["length(Stick) > length(Tube) + 0.1", "width(Stick) < width(Tube) - 0.02"]
    text = domain_to_pddl(domain)
    assert "(+ (length ?tube) 0.1)" in text and "(- (width ?tube) 0.02)" in text


def test_the_pddl_package_reads_our_margins():
    pytest.importorskip("pddl")
    domain = load_domain(DATA / "pddl" / "stick_tube_margins.pddl")
    theirs = _parse_with_pddl(domain_to_pddl(domain))
    push = next(a for a in theirs.actions if a.name == "push-from-tube")
    assert "0.1" in str(push.precondition) and "0.02" in str(push.precondition)


def test_numbers_are_written_as_pddl_has_them_and_read_back():
    # repr would give 1e-05 and -0.25: PDDL has no exponents, and writes (- 0.25).
    domain = read_domain(_numeric("(and (> (len ?x) (+ (len ?x) 0.00001)) (> (len ?x) (- 0.25)))"))
    comps = [c for c in domain.action("a").precondition if isinstance(c, Comparison)]
    assert comps[0].offset == 1e-05 and comps[1].right == Const(-0.25)
    text = domain_to_pddl(domain)
    assert "0.00001" in text and "(- 0.25)" in text and "e-" not in text
    assert read_domain(text) == domain


def test_a_comparison_rewritten_by_another_tool_reads_the_same():
    # unified-planning writes length(S) > length(T) + 0.1 as (< (+ 0.1 (length ?t)) (length ?s)).
    theirs = read_domain(_numeric("(< (+ 0.1 (len ?x)) (len ?x))"))
    (comp,) = theirs.action("a").precondition
    assert comp.op is CompOp.LT and comp.offset == pytest.approx(-0.1)
    for stick, tube in ((0.95, 0.7), (0.8, 0.7), (0.75, 0.7)):
        ours = Comparison(CompOp.GT, Const("s"), Const("t"), 0.1).holds_between(stick, tube)
        assert (
            Comparison(comp.op, comp.left, comp.right, comp.offset).holds_between(tube, stick)
            == ours
        ), (stick, tube)


def test_a_factor_reads_on_either_side_and_writes_back_on_the_right():
    ours = read_domain(_numeric("(> (len ?x) (+ (* 2 (len ?x)) 0.29))"))
    (comp,) = ours.action("a").precondition
    assert (comp.factor, comp.offset, str(comp)) == (2, 0.29, "len(X) > 2 * len(X) + 0.29")
    assert "(+ (* 2 (len ?x)) 0.29)" in domain_to_pddl(ours)
    assert read_domain(domain_to_pddl(ours)) == ours
    # As another tool may write it: 2 * len + 0.29 < len, the product on the left.
    rewritten = read_domain(_numeric("(< (+ 0.29 (* (len ?x) 2)) (len ?x))"))
    (theirs,) = rewritten.action("a").precondition
    assert theirs == comp
    # 2 * 0.3 + 0.29 = 0.89, in decimal: a load 0.3 wide and a tray 0.89 long do not pass.
    assert not comp.holds_between(0.89, 0.3) and comp.holds_between(0.8900001, 0.3)


def test_the_pddl_package_reads_our_factors():
    pytest.importorskip("pddl")
    theirs = _parse_with_pddl(domain_to_pddl(read_domain(_numeric("(> (len ?x) (* 2 (len ?x)))"))))
    assert "2" in str(next(iter(theirs.actions)).precondition)


def test_a_margin_is_added_as_the_decimals_are_written():
    # In floating point 0.7 + 0.1 < 0.8: a 0.8 stick would pass a 0.7 tube's 0.1 margin,
    # which a validator reading the PDDL rejects.
    margin = Comparison(CompOp.GT, Const("s"), Const("t"), 0.1)
    assert not margin.holds_between(0.8, 0.7)
    assert margin.holds_between(0.8000001, 0.7)
    assert Comparison(CompOp.GE, Const("s"), Const("t"), 0.1).holds_between(0.8, 0.7)


def test_the_requirements_are_those_the_pddl_grammar_asks():
    from toolwise.strips.pddl_write import requirements

    domain = read_domain("""(define (domain d) (:requirements :strips :typing
      :negative-preconditions :existential-preconditions :equality) (:types t)
      (:predicates (at ?x) (in ?x ?y - t)) (:action move :parameters (?a ?b)
      :precondition (and (not (exists (?c - t) (in ?a ?c))) (not (= ?a ?b)))
      :effect (and (at ?b) (not (at ?a)))))""")
    needs = requirements(domain)
    # (not (exists ...)) is a negated goal description; (not (= ...)) a negative literal.
    assert ":disjunctive-preconditions" in needs and ":existential-preconditions" in needs
    assert ":negative-preconditions" in needs and ":equality" in needs
    assert read_domain(domain_to_pddl(domain)) == domain


TRAVEL_PROBLEM = """(define (problem hop) (:domain travel)
  (:objects plane - aircraft ann bob - person here there - city)
  (:init (located plane here) (located ann here) (located bob there))
  (:goal (and (located ann there))))"""


def test_either_types_read_and_plan():
    from toolwise.planning.base import Budget, get_planner
    from toolwise.strips.domain import members_of

    domain = load_domain(DATA / "pddl" / "travel_either.pddl")
    located = domain.predicate("located")
    assert members_of(located.arg_types[0]) == ("aircraft", "person")
    assert located.arg_types[0] == "(either aircraft person)"  # one spelling, sorted
    problem = read_problem(TRAVEL_PROBLEM, domain)
    typed = problem.objects_of_type()
    assert typed["(either aircraft person)"] == ["ann", "bob", "plane"]
    assert "here" not in typed["(either aircraft person)"]
    for back_end in ("pop", "gbfs"):
        plan = get_planner(back_end).solve(problem, Budget(time_s=30))
        assert [s.split("(")[0] for s in plan.text()] == ["board", "fly", "debark"]


def test_a_union_is_refused_where_a_name_has_one_type():
    text = (DATA / "pddl" / "travel_either.pddl").read_text()
    domain = read_domain(text)
    with pytest.raises(ParseError, match=r"\(either \.\.\.\) types an argument"):
        read_problem(
            TRAVEL_PROBLEM.replace("ann bob - person", "ann - (either person city)"), domain
        )
    with pytest.raises(ParseError, match=r":4: .*types an argument, not a name in :types"):
        read_domain(text.replace("city - object", "city - (either object)"))
    with pytest.raises(DomainError, match="unknown type plane"):
        read_domain(text.replace("(either person aircraft)", "(either person plane)", 1))


@pytest.mark.parametrize("problem", ["stick-tube", "ramp", "tray"])
def test_the_pddl_package_reads_every_problems_domain(problem):
    pytest.importorskip("pddl")
    from pddl.parser.domain import DomainParser

    from toolwise.problems import apriori_domain

    domain = apriori_domain(problem)
    text = domain_to_pddl(domain)
    assert not re.search(r" - object\b(?!_)", text), "the pddl package refuses - object"
    theirs = DomainParser()(text)
    assert {a.name for a in theirs.actions} == {a.name for a in domain.actions}
    assert read_domain(text) == domain
