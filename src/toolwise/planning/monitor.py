"""Plan monitoring and repair: is the plan still good in the world as observed?

After each step the Executor observes the abstract state and asks
:func:`assess`, which answers with one :class:`Verdict`: the goal already
holds; the step just run did not do what its model promised; the next step
(or a later one) cannot run from here; or the plan can go on. When it cannot
go on, :func:`repair` replans from the observed state.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from toolwise.core.logic import condition_holds
from toolwise.core.state import AbstractState
from toolwise.planning.base import Budget, Plan
from toolwise.strips.domain import Problem

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing (see core/values.py)
if TYPE_CHECKING:
    from toolwise.planning.base import Planner


class Verdict(Enum):
    """What the monitor concludes about a plan in an observed state."""

    PROCEED = "proceed"
    GOAL_REACHED = "goal-reached"
    EFFECT_MISSING = "effect-missing"
    PRECONDITION_UNMET = "precondition-unmet"
    PLAN_INVALID = "plan-invalid"

    @property
    def needs_repair(self) -> bool:
        return self in (Verdict.EFFECT_MISSING, Verdict.PRECONDITION_UNMET, Verdict.PLAN_INVALID)


@dataclass(frozen=True, slots=True)
class Assessment:
    """The verdict, the step it concerns and the literals that are wrong.

    ``step`` is the index of the step concerned: the one just run for
    ``EFFECT_MISSING``, the one that cannot run for the precondition verdicts.
    """

    verdict: Verdict
    step: int
    wrong: tuple[str, ...] = ()

    def describe(self) -> str:
        if self.verdict is Verdict.PROCEED:
            return f"step {self.step} can go ahead"
        if self.verdict is Verdict.GOAL_REACHED:
            return "the goal holds"
        what = ", ".join(self.wrong)
        if self.verdict is Verdict.EFFECT_MISSING:
            return f"step {self.step} did not achieve {what}"
        if self.verdict is Verdict.PRECONDITION_UNMET:
            return f"step {self.step} cannot run: {what} does not hold"
        return f"the plan breaks at step {self.step}: {what}"


def assess(problem: Problem, plan: Plan, reached: int, observed: AbstractState) -> Assessment:
    """Judge ``plan`` after its first ``reached`` steps ran and ``observed`` was seen.

    Args:
        problem: the task the plan is for (its goal and static attributes).
        plan: the plan being executed.
        reached: how many steps have been executed.
        observed: the abstract state observed now.
    """
    if problem.goal_reached(observed):
        return Assessment(Verdict.GOAL_REACHED, reached)
    if reached > 0:
        done = plan.steps[reached - 1]
        wrong = [str(a) for a in sorted(done.add - observed.atoms, key=str)]
        wrong += [f"not {a}" for a in sorted(done.delete & observed.atoms, key=str)]
        if wrong:
            return Assessment(Verdict.EFFECT_MISSING, reached - 1, tuple(wrong))
    state = observed
    for index in range(reached, len(plan.steps)):
        step = plan.steps[index]
        if not step.applicable(state):
            wrong = [str(a) for a in sorted(step.positive - state.atoms, key=str)]
            wrong += [f"not {a}" for a in sorted(step.negative & state.atoms, key=str)]
            verdict = Verdict.PRECONDITION_UNMET if index == reached else Verdict.PLAN_INVALID
            return Assessment(verdict, index, tuple(wrong))
        state = step.apply(state)
    if not problem.goal_reached(state):
        unmet = tuple(str(c) for c in problem.goal if not condition_holds(c, state))
        return Assessment(Verdict.PLAN_INVALID, len(plan.steps), unmet)
    return Assessment(Verdict.PROCEED, reached)


def repair(
    problem: Problem, observed: AbstractState, planner: Planner, budget: Budget | None = None
) -> Plan:
    """Return a new plan from ``observed``; attribute values come from ``problem``.

    Raises:
        PlanningFailure: no plan reaches the goal from the observed state.
        PlanningTimeout: the budget ran out.
    """
    merged = dict(problem.init.values)
    merged.update(observed.values)
    start = AbstractState(observed.atoms, merged)
    return planner.solve(problem.with_init(start), budget or Budget())
