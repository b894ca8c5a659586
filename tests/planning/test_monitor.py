"""Plan monitoring and repair after the world does something unexpected."""

from tests.conftest import sticks_problem
from toolwise.core.state import AbstractState
from toolwise.core.syntax import parse_atom
from toolwise.planning.base import Budget, get_planner
from toolwise.planning.monitor import Verdict, assess, repair
from toolwise.strips.pddl_read import read_problem


def setup(learned):
    problem = sticks_problem(learned, {"s1": (0.7, 0.05), "s2": (0.9, 0.06)})
    plan = get_planner("auto").solve(problem, Budget())
    return problem, plan


def test_a_plan_on_track_proceeds(learned):
    problem, plan = setup(learned)
    state = problem.init
    for reached, step in enumerate(plan.steps):
        assert assess(problem, plan, reached, state).verdict is Verdict.PROCEED
        state = step.apply(state)
    assert assess(problem, plan, len(plan.steps), state).verdict is Verdict.GOAL_REACHED


def test_a_missing_effect_is_seen_and_repaired(learned):
    problem, plan = setup(learned)
    # The pickup "ran" but the stick slipped: the gripper is empty again.
    observed = problem.init
    verdict = assess(problem, plan, 1, observed)
    assert verdict.verdict is Verdict.EFFECT_MISSING and verdict.step == 0
    assert "holding(robot,s1)" in verdict.wrong[0] or "holding(robot,s2)" in verdict.wrong[0]
    fixed = repair(problem, observed, get_planner("auto"))
    assert fixed.text()[0].startswith("pickup(s")
    assert fixed.text()[-1] == "pickup(reward)"


def test_an_outside_push_that_helps_reaches_the_goal_early(learned):
    problem, plan = setup(learned)
    observed = AbstractState([parse_atom("holding(robot,reward)")], problem.init.values)
    assert assess(problem, plan, 1, observed).verdict is Verdict.GOAL_REACHED


def test_a_later_step_that_can_no_longer_run_makes_the_plan_invalid(learned):
    problem = read_problem(
        """(define (problem two-tubes) (:domain stick-tube)
      (:objects reward - box s1 - stick tube1 tube2 - tube)
      (:init (empty gripper) (in reward tube1) (= (length tube1) 0.5) (= (width tube1) 0.1)
             (= (length tube2) 0.5) (= (width tube2) 0.1) (= (length s1) 0.7) (= (width s1) 0.05))
      (:goal (holding robot reward)))""",
        learned,
    )
    plan = get_planner("auto").solve(problem, Budget())
    state = plan.steps[1].apply(plan.steps[0].apply(problem.init))
    # Pushed out of tube1, the reward is knocked into tube2: dropping the
    # stick can still go ahead, the final pickup cannot.
    knocked = state.with_atoms(add=[parse_atom("in(reward,tube2)")])
    verdict = assess(problem, plan, 2, knocked)
    assert verdict.verdict is Verdict.PLAN_INVALID and verdict.step == 3
    assert verdict.wrong == ("not in(reward,tube2)",)
    fixed = repair(problem, knocked, get_planner("auto"))
    assert "push-from-tube(reward,s1,tube2)" in fixed.text()
