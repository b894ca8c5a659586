"""The default back end: the one ``toolwise bench plan`` shows to be fastest.

On every task the benchmark runs (the paper's domains and carry-N for N from
4 to 20), ground greedy best-first search with h_FF (``gbfs``) is the fastest
back end, in process and as a whole process, so ``auto`` hands every task to
it. The partial-order planner (``pop``) stays available for its least-
commitment plans on small tasks; it does not scale to many interchangeable
objects (it times out on carry-3). If a later benchmark shows another back end
ahead on some class of tasks, this is the one place that changes.
"""

from __future__ import annotations

from toolwise.planning.base import Budget, Plan
from toolwise.planning.search import GreedyPlanner
from toolwise.strips.domain import Problem


class AutoPlanner:
    """Choose a back end for the task; today that is always ``gbfs``."""

    name = "auto"

    def choose(self, problem: Problem) -> str:
        """Return the name of the back end ``auto`` uses for ``problem``."""
        return "gbfs"

    def solve(self, problem: Problem, budget: Budget) -> Plan:
        return GreedyPlanner().solve(problem, budget)
