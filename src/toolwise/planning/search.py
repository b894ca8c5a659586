"""Greedy best-first search with the FF heuristic over bit-set states.

The fast ground back end. The task is ground once (static facts decided),
compiled to positive STRIPS, and every state becomes a Python integer whose
bits are its true facts, so applicability is one ``&`` and a successor is one
``&``/``|``. The heuristic is FF's (Hoffmann & Nebel 2001): the size of a
relaxed plan found by building the delete-free reachability layers and
chaining back from the goals. States the relaxation cannot reach are dead
ends and are dropped, so an exhausted open list proves that no plan exists.
"""

from __future__ import annotations

import heapq
import time
from collections.abc import Callable

from toolwise.core.errors import PlanningFailure, PlanningTimeout
from toolwise.core.values import frozen
from toolwise.planning.base import Budget, Plan, deorder
from toolwise.planning.compile import PositiveTask, compile_positive
from toolwise.strips.domain import Problem
from toolwise.strips.grounding import GroundTask, ground


@frozen
class _BitTask:
    init: int
    goal: int
    pre: tuple[int, ...]
    add: tuple[int, ...]
    delete: tuple[int, ...]


def _to_bits(task: PositiveTask) -> _BitTask:
    def mask(facts: frozenset[int]) -> int:
        m = 0
        for f in facts:
            m |= 1 << f
        return m

    return _BitTask(
        init=mask(task.init),
        goal=mask(task.goal),
        pre=tuple(mask(o.pre) for o in task.operators),
        add=tuple(mask(o.add) for o in task.operators),
        delete=tuple(mask(o.delete) for o in task.operators),
    )


class _FF:
    """The FF heuristic over one bit task.

    The relaxed exploration goes layer by layer, as in FF: the operators that
    become applicable in a layer add the next one, and the first of them (in
    operator order) to add a fact is its supporter. Each operator keeps a count
    of its preconditions not yet reached, so a layer looks only at the
    operators of the facts it reached, not at every operator left.
    """

    def __init__(self, task: _BitTask) -> None:
        self.task = task
        width = max(m.bit_length() for m in (task.init, task.goal, *task.pre, *task.add))
        self.needing: list[list[int]] = [[] for _ in range(width)]  # fact -> operators
        self.counts: list[int] = []
        self.free: list[int] = []  # operators with no precondition
        for o, mask in enumerate(task.pre):
            self.counts.append(mask.bit_count())
            if not mask:
                self.free.append(o)
            for f in _bits(mask):
                self.needing[f].append(o)

    def __call__(self, state: int) -> int | None:
        """Return the relaxed plan length from ``state``, or ``None`` if unreachable."""
        goal, pre, add = self.task.goal, self.task.pre, self.task.add
        if goal & state == goal:
            return 0
        counts = self.counts[:]
        enabled = self._enable(state, counts, list(self.free))
        reached = state
        supporter: dict[int, int] = {}
        while goal & reached != goal:
            if not enabled:
                return None
            new = 0
            for o in sorted(enabled):
                fresh = add[o] & ~reached & ~new
                new |= fresh
                for f in _bits(fresh):
                    supporter[f] = o
            reached |= new
            enabled = self._enable(new, counts, [])
        chosen: set[int] = set()
        open_bits = goal & ~state
        seen = open_bits
        while open_bits:
            low = open_bits & -open_bits
            open_bits ^= low
            o = supporter[low.bit_length() - 1]
            if o in chosen:
                continue
            chosen.add(o)
            need = pre[o] & ~state & ~seen
            seen |= need
            open_bits |= need
        return len(chosen)

    def _enable(self, facts: int, counts: list[int], into: list[int]) -> list[int]:
        """Count ``facts`` as reached; return ``into`` with the operators they complete."""
        needing = self.needing
        for f in _bits(facts):
            for o in needing[f]:
                counts[o] -= 1
                if not counts[o]:
                    into.append(o)
        return into


def _bits(mask: int) -> list[int]:
    """The positions of the set bits of ``mask``, lowest first."""
    out = []
    while mask:
        low = mask & -mask
        out.append(low.bit_length() - 1)
        mask ^= low
    return out


def greedy_best_first(task: PositiveTask, budget: Budget, started: float) -> tuple[list[int], int]:
    """Return the operator indices of a plan and the number of expansions.

    Raises:
        PlanningFailure: every reachable state was explored without the goal.
        PlanningTimeout: the budget ran out first.
    """
    bits = _to_bits(task)
    h = _FF(bits)
    h0 = h(bits.init)
    if h0 is None:
        raise PlanningFailure("the goal is unreachable even ignoring delete effects")
    pre, add, delete, goal = bits.pre, bits.add, bits.delete, bits.goal
    parent: dict[int, tuple[int, int] | None] = {bits.init: None}
    frontier: list[tuple[int, int, int]] = [(h0, 0, bits.init)]
    counter = 1
    expanded = 0
    ops = range(len(pre))
    deadline = started + budget.time_s
    while frontier:
        _, _, state = heapq.heappop(frontier)
        if goal & state == goal:
            return _path(parent, state), expanded
        expanded += 1
        if expanded >= budget.max_nodes:
            raise PlanningTimeout(f"node budget of {budget.max_nodes} exhausted", nodes=expanded)
        if expanded & 255 == 0 and time.perf_counter() > deadline:
            raise PlanningTimeout(f"time budget of {budget.time_s:g} s exhausted", nodes=expanded)
        for o in ops:
            p = pre[o]
            if p & state != p:
                continue
            succ = (state & ~delete[o]) | add[o]
            if succ in parent:
                continue
            value = h(succ)
            parent[succ] = (state, o)
            if value is None:
                continue
            heapq.heappush(frontier, (value, counter, succ))
            counter += 1
    raise PlanningFailure(
        f"all {len(parent)} reachable states were explored and none satisfies the goal"
    )


def _path(parent: dict[int, tuple[int, int] | None], state: int) -> list[int]:
    out = []
    link = parent[state]
    while link is not None:
        state, op = link
        out.append(op)
        link = parent[state]
    return out[::-1]


class GreedyPlanner:
    """Ground greedy best-first search with h_FF: the fast back end."""

    name = "gbfs"

    def solve(self, problem: Problem, budget: Budget) -> Plan:
        return solve_ground(problem, budget, self.name, greedy_best_first)


GroundSearch = Callable[[PositiveTask, Budget, float], tuple[list[int], int]]


def solve_ground(problem: Problem, budget: Budget, name: str, search: GroundSearch) -> Plan:
    """Ground and compile ``problem``, run ``search`` on it, and return the plan.

    What every ground back end shares: static facts decided at grounding, a
    goal comparison that is false from the start reported at once, a failed
    search turned into a diagnosis, and the total order deordered.
    ``search(task, budget, started)`` returns operator indices and nodes.
    """
    started = time.perf_counter()
    task = ground(problem)
    check_goal_possible(task)
    positive = compile_positive(task)
    try:
        ops, nodes = search(positive, budget, started)
    except PlanningFailure as exc:
        raise no_plan(problem, str(exc)) from None
    steps = tuple(positive.operators[o].action for o in ops)
    return Plan(
        steps=steps,
        ordering=deorder(task.init, steps),
        planner=name,
        nodes=nodes,
        time_s=time.perf_counter() - started,
    )


def check_goal_possible(task: GroundTask) -> None:
    """Raise PlanningFailure when a goal comparison is false from the start."""
    if task.goal_impossible:
        raise PlanningFailure(
            f"no plan: the goal needs {task.goal_impossible[0]}, which is false and "
            "cannot change (attributes are static)",
            reason=f"{task.goal_impossible[0]} is false",
        )


def no_plan(problem: Problem, search_said: str) -> PlanningFailure:
    """Return the PlanningFailure for ``problem``, explaining why when it can."""
    from toolwise.planning.diagnose import explain_unreachable

    why = explain_unreachable(problem)
    reason = why if why is not None else search_said
    return PlanningFailure(f"no plan: {reason}", reason=reason)
