"""Contract tests: every registered back end on the paper's tasks."""

import itertools
import math

import pytest

from tests.conftest import DATA, carry_problem, sticks_problem
from toolwise.core.errors import PlanningFailure, PlanningTimeout
from toolwise.planning.base import PLANNERS, Budget, Plan, get_planner
from toolwise.strips.domain import Problem
from toolwise.strips.pddl_read import load_domain

# Tests limit work, never wall-clock time: the machine may be busy.
WORK = Budget(time_s=math.inf, max_nodes=1_000_000)

BACKENDS = sorted(PLANNERS)


def valid(problem: Problem, steps) -> bool:
    state = problem.init
    for step in steps:
        if not step.applicable(state):
            return False
        state = step.apply(state)
    return problem.goal_reached(state)


def every_linearisation_is_valid(problem: Problem, plan: Plan) -> bool:
    n = len(plan.steps)
    for perm in itertools.permutations(range(n)):
        pos = {s: i for i, s in enumerate(perm)}
        allowed = all(pos[a] < pos[b] for a, b in plan.ordering)
        if allowed and not valid(problem, [plan.steps[i] for i in perm]):
            return False
    return True


@pytest.mark.parametrize("backend", BACKENDS)
def test_figure_2_alone_gives_no_plan_and_says_why(backend, apriori):
    problem = sticks_problem(apriori, {"s1": (0.7, 0.05)})
    with pytest.raises(PlanningFailure) as info:
        get_planner(backend).solve(problem, WORK)
    reason = info.value.info["reason"]
    assert "in(reward,tube1)" in reason and "no action deletes it" in reason


@pytest.mark.parametrize("backend", BACKENDS)
def test_figure_3_gives_the_papers_plan(backend, learned):
    problem = sticks_problem(learned, {"s1": (0.7, 0.05)})
    plan = get_planner(backend).solve(problem, WORK)
    assert plan.text() == [
        "pickup(s1)",
        "push-from-tube(reward,s1,tube1)",
        "drop(s1)",
        "pickup(reward)",
    ]
    assert valid(problem, plan.steps)
    assert every_linearisation_is_valid(problem, plan)


@pytest.mark.parametrize("backend", BACKENDS)
def test_the_planner_picks_the_only_stick_that_fits(backend, learned):
    # s1 too short, s3 too wide, s2 longer and narrower than the tube.
    sticks = {"s1": (0.3, 0.04), "s2": (0.7, 0.05), "s3": (0.8, 0.15)}
    plan = get_planner(backend).solve(sticks_problem(learned, sticks), WORK)
    assert "push-from-tube(reward,s2,tube1)" in plan.text()


@pytest.mark.parametrize("backend", BACKENDS)
def test_no_plan_when_no_stick_fits(backend, learned):
    sticks = {"s1": (0.3, 0.04), "s3": (0.8, 0.15)}
    with pytest.raises(PlanningFailure) as info:
        get_planner(backend).solve(sticks_problem(learned, sticks), WORK)
    assert "ruled out" in info.value.info["reason"]
    assert "length(s1) > length(tube1)" in info.value.info["reason"]


@pytest.mark.parametrize("backend", BACKENDS)
def test_margins_rule_out_the_near_misses(backend):
    margins = load_domain(DATA / "pddl" / "stick_tube_margins.pddl")
    # s1 longer than the tube, but not by 0.1; s3 narrower, but not by 0.02.
    sticks = {"s1": (0.55, 0.05), "s2": (0.7, 0.05), "s3": (0.7, 0.09)}
    plan = get_planner(backend).solve(sticks_problem(margins, sticks), WORK)
    assert "push-from-tube(reward,s2,tube1)" in plan.text()
    with pytest.raises(PlanningFailure):
        near = {"s1": (0.55, 0.05), "s3": (0.7, 0.09)}
        get_planner(backend).solve(sticks_problem(margins, near), WORK)


@pytest.mark.parametrize("backend", BACKENDS)
def test_carry_two_is_solved_and_valid(backend):
    problem = carry_problem(2)
    plan = get_planner(backend).solve(problem, WORK)
    assert valid(problem, plan.steps)
    assert every_linearisation_is_valid(problem, plan)


@pytest.mark.parametrize("backend", ["gbfs", "pyperplan", "auto"])
def test_ground_back_ends_scale_to_carry_twelve(backend):
    problem = carry_problem(12)
    plan = get_planner(backend).solve(problem, WORK)
    assert valid(problem, plan.steps)


@pytest.mark.parametrize("backend", BACKENDS)
def test_budgets_end_the_search_with_a_timeout(backend):
    with pytest.raises(PlanningTimeout):
        get_planner(backend).solve(carry_problem(8), Budget(time_s=5, max_nodes=3))


@pytest.mark.parametrize("backend", BACKENDS)
def test_same_task_same_plan(backend, learned):
    problem = sticks_problem(learned, {"s1": (0.7, 0.05), "s2": (0.9, 0.06)})
    first = get_planner(backend).solve(problem, Budget())
    second = get_planner(backend).solve(problem, Budget())
    assert first.steps == second.steps and first.ordering == second.ordering


def test_unknown_planner_is_input_error():
    from toolwise.core.errors import InputError

    with pytest.raises(InputError, match="unknown planner"):
        get_planner("magic")
