"""The partial-order planner's own machinery: threats, bindings, partial orders."""

import math

import pytest

from tests.planning.test_planners import every_linearisation_is_valid, valid
from toolwise.core.logic import Comparison, CompOp, Const, Func, Var
from toolwise.core.syntax import parse_atom
from toolwise.planning.base import Budget
from toolwise.planning.pop.bindings import Bindings
from toolwise.planning.pop.search import PartialOrderPlanner
from toolwise.strips.pddl_read import read_domain, read_problem

# Tests limit work, never wall-clock time: the machine may be busy.
WORK = Budget(time_s=math.inf, max_nodes=1_000_000)

THREAT_DOMAIN = """(define (domain threat)
  (:predicates (p) (q) (r))
  (:action make-p :parameters () :precondition (and) :effect (p))
  (:action make-q :parameters () :precondition (and) :effect (and (q) (not (p))))
  (:action make-r :parameters () :precondition (p) :effect (r)))"""

BLOCKS = """(define (domain blocks) (:requirements :strips)
  (:predicates (on ?x ?y) (ontable ?x) (clear ?x) (handempty) (holding ?x))
  (:action pick-up :parameters (?x) :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
  (:action put-down :parameters (?x) :precondition (holding ?x)
    :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
  (:action stack :parameters (?x ?y) :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
  (:action unstack :parameters (?x ?y) :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty)) (not (on ?x ?y)))))"""


def test_a_threat_is_resolved_by_ordering():
    domain = read_domain(THREAT_DOMAIN)
    problem = read_problem("(define (problem t) (:domain threat) (:goal (and (r) (q))))", domain)
    plan = PartialOrderPlanner().solve(problem, Budget())
    names = plan.text()
    # make-q deletes p, which make-r needs: it must come before make-p or after make-r.
    q, p, r = names.index("make-q"), names.index("make-p"), names.index("make-r")
    assert q < p or q > r
    assert valid(problem, plan.steps)
    assert every_linearisation_is_valid(problem, plan)


def test_the_sussman_anomaly_is_solved():
    domain = read_domain(BLOCKS)
    problem = read_problem(
        """(define (problem sussman) (:domain blocks) (:objects a b c)
      (:init (on c a) (ontable a) (ontable b) (clear c) (clear b) (handempty))
      (:goal (and (on a b) (on b c))))""",
        domain,
    )
    plan = PartialOrderPlanner().solve(problem, WORK)
    assert plan.text() == [
        "unstack(c,a)",
        "put-down(c)",
        "pick-up(b)",
        "stack(b,c)",
        "pick-up(a)",
        "stack(a,b)",
    ]
    assert every_linearisation_is_valid(problem, plan)


def test_independent_steps_stay_unordered():
    domain = read_domain("""(define (domain two) (:predicates (p) (q))
      (:action a :parameters () :effect (p)) (:action b :parameters () :effect (q)))""")
    plan = PartialOrderPlanner().solve(
        read_problem("(define (problem t) (:domain two) (:goal (and (p) (q))))", domain), Budget()
    )
    assert len(plan.steps) == 2 and plan.ordering == frozenset()


X, Y = Var("X"), Var("Y")


def test_bindings_unify_separate_and_forward_check():
    values = {Func("length", (Const(o),)): v for o, v in {"s1": 0.3, "s2": 0.7, "t": 0.5}.items()}
    b = Bindings(values).declare(X, ["s1", "s2"]).declare(Y, ["s1", "s2"])
    assert b.value(X) is None
    longer = b.compare(Comparison(CompOp.GT, Func("length", (X,)), Func("length", (Const("t"),))))
    assert longer.value(X) == Const("s2")
    apart = longer.separate([(X, Y)])
    assert apart.value(Y) == Const("s1")
    assert apart.unify(X, Y) is None
    assert b.unify_atoms(parse_atom("in(X,t)"), parse_atom("in(s1,t)")).value(X) == Const("s1")


def test_bindings_are_persistent():
    b = Bindings({}).declare(X, ["a", "b"])
    bound = b.unify(X, Const("a"))
    assert bound.value(X) == Const("a") and b.value(X) is None


@pytest.mark.parametrize("pairs,ok", [([("a", "a")], False), ([("a", "b")], True)])
def test_separating_constants(pairs, ok):
    b = Bindings({})
    out = b.separate([(Const(x), Const(y)) for x, y in pairs])
    assert (out is not None) == ok
