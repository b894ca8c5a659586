"""How far a partial plan is from complete: the additive heuristic on open conditions.

Plain "steps + open conditions" ranking leaves a partial-order planner lost
on tasks with many interchangeable objects. Following RePOP (Nguyen &
Kambhampati 2001) and VHPOP (Younes & Simmons 2003), each open condition is
costed by h_add: the number of actions a delete-relaxed plan needs to make it
true from the initial state, computed once per task. A lifted condition costs
its cheapest ground instance that the bindings still allow; a condition with
no reachable instance makes the whole partial plan a dead end.
"""

from __future__ import annotations

import math

from toolwise.core.logic import Atom, Const, Literal, Var
from toolwise.planning.compile import compile_positive
from toolwise.planning.pop.bindings import Bindings
from toolwise.strips.domain import Problem
from toolwise.strips.grounding import ground

INFINITY = math.inf


class AdditiveCosts:
    """h_add cost of every ground literal of a task, from its initial state."""

    def __init__(self, problem: Problem) -> None:
        task = compile_positive(ground(problem, prune_static=False))
        cost = [INFINITY] * len(task.facts)
        for f in task.init:
            cost[f] = 0
        changed = True
        while changed:
            changed = False
            for op in task.operators:
                pre_cost = sum(cost[f] for f in op.pre)
                if pre_cost == INFINITY:
                    continue
                for f in op.add:
                    if pre_cost + 1 < cost[f]:
                        cost[f] = pre_cost + 1
                        changed = True
        self._positive: dict[str, list[tuple[Atom, float]]] = {}
        self._negative: dict[str, list[tuple[Atom, float]]] = {}
        for key, c in zip(task.facts, cost, strict=True):
            if isinstance(key, tuple):
                self._negative.setdefault(key[1].predicate, []).append((key[1], c))
            else:
                self._positive.setdefault(key.predicate, []).append((key, c))
        for table in (self._positive, self._negative):
            for entries in table.values():
                entries.sort(key=lambda e: e[1])

    def cost(self, literal: Literal, bindings: Bindings) -> float:
        """Return the cheapest cost of an instance of ``literal`` the bindings allow."""
        table = self._positive if literal.positive else self._negative
        args = literal.atom.args
        domains = [bindings.domain(a) for a in args] if args else []
        for atom, c in table.get(literal.atom.predicate, ()):
            if c == INFINITY:
                break
            if all(_name(g) in d for g, d in zip(atom.args, domains, strict=True)):
                return c
        return INFINITY


def _name(term: Var | Const) -> str:
    return str(term.value) if isinstance(term, Const) else term.name
