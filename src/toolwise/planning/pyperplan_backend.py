"""pyperplan behind the :class:`~toolwise.planning.base.Planner` protocol.

pyperplan reads only STRIPS with typing, so toolwise grounds and compiles the
task itself (negative preconditions become complement facts, comparisons are
decided at grounding) and hands pyperplan a ground ``Task`` to search with
greedy best-first search and its h_FF. pyperplan's search has no budget of
its own; the heuristic, called once per node, enforces ours.
"""

from __future__ import annotations

import time
from typing import Any

from toolwise.core.errors import PlanningFailure, PlanningTimeout
from toolwise.planning.base import Budget, Plan
from toolwise.planning.compile import PositiveTask
from toolwise.planning.search import solve_ground
from toolwise.strips.domain import Problem


class PyperplanPlanner:
    """Ground GBFS with h_FF, searched by pyperplan."""

    name = "pyperplan"

    def solve(self, problem: Problem, budget: Budget) -> Plan:
        return solve_ground(problem, budget, self.name, pyperplan_search)


def pyperplan_search(task: PositiveTask, budget: Budget, started: float) -> tuple[list[int], int]:
    """Search ``task`` with pyperplan's GBFS and h_FF; return operator indices and nodes."""
    from pyperplan.heuristics.relaxation import hFFHeuristic
    from pyperplan.search import greedy_best_first_search
    from pyperplan.task import Operator, Task

    names = [f"f{i}" for i in range(len(task.facts))]

    def facts(ids: frozenset[int]) -> frozenset[str]:
        return frozenset(names[i] for i in ids)

    operators = [
        Operator(str(i), facts(op.pre), facts(op.add), facts(op.delete))
        for i, op in enumerate(task.operators)
    ]
    pp_task = Task("toolwise", frozenset(names), facts(task.init), facts(task.goal), operators)
    heuristic = _Budgeted(hFFHeuristic(pp_task), budget, started)
    solution = greedy_best_first_search(pp_task, heuristic)
    if solution is None:
        raise PlanningFailure("pyperplan's search space is exhausted")
    return [int(op.name) for op in solution], heuristic.calls


class _Budgeted:
    """Wrap a pyperplan heuristic so that every call checks the budget."""

    def __init__(self, heuristic: Any, budget: Budget, started: float) -> None:
        self.heuristic = heuristic
        self.budget = budget
        self.deadline = started + budget.time_s
        self.calls = 0

    def __call__(self, node: Any) -> Any:
        self.calls += 1
        if self.calls > self.budget.max_nodes:
            raise PlanningTimeout(
                f"node budget of {self.budget.max_nodes} exhausted", nodes=self.calls
            )
        if self.calls & 63 == 0 and time.perf_counter() > self.deadline:
            raise PlanningTimeout(
                f"time budget of {self.budget.time_s:g} s exhausted", nodes=self.calls
            )
        return self.heuristic(node)


__all__ = ["PyperplanPlanner", "PlanningFailure"]
