"""Compile a ground task to positive STRIPS over numbered facts.

Ground search back ends want preconditions that are sets of facts that must
be true. A negative precondition ``not p`` becomes the positive fact ``~p``,
true exactly when ``p`` is false: it holds initially when ``p`` is not in the
initial state, actions that delete ``p`` add it and actions that add ``p``
delete it. This is the textbook compilation and it preserves plans exactly.
"""

from __future__ import annotations

from toolwise.core.logic import Atom
from toolwise.core.values import frozen
from toolwise.strips.grounding import GroundTask
from toolwise.strips.model import GroundAction


@frozen
class Operator:
    """A ground action over fact numbers."""

    action: GroundAction
    pre: frozenset[int]
    add: frozenset[int]
    delete: frozenset[int]


@frozen
class PositiveTask:
    """A ground task whose preconditions and goals are positive facts only.

    ``facts[i]`` names fact ``i``: an atom, or ``("not", atom)`` for a complement.
    """

    facts: tuple[Atom | tuple[str, Atom], ...]
    init: frozenset[int]
    goal: frozenset[int]
    operators: tuple[Operator, ...]


def compile_positive(task: GroundTask) -> PositiveTask:
    """Return ``task`` with negative conditions turned into complement facts."""
    negated: set[Atom] = set(task.goal_negative)
    for action in task.actions:
        negated |= action.negative
    index: dict[Atom | tuple[str, Atom], int] = {}

    def fact(key: Atom | tuple[str, Atom]) -> int:
        return index.setdefault(key, len(index))

    operators = []
    for action in task.actions:
        pre = {fact(a) for a in action.positive} | {fact(("not", a)) for a in action.negative}
        add = {fact(a) for a in action.add} | {
            fact(("not", a)) for a in action.delete if a in negated
        }
        delete = {fact(a) for a in action.delete}
        delete |= {fact(("not", a)) for a in action.add if a in negated}
        operators.append(Operator(action, frozenset(pre), frozenset(add), frozenset(delete)))
    init = {fact(a) for a in task.init}
    init |= {fact(("not", a)) for a in negated if a not in task.init}
    goal = {fact(a) for a in task.goal_positive} | {fact(("not", a)) for a in task.goal_negative}
    facts = tuple(sorted(index, key=index.__getitem__))
    return PositiveTask(facts, frozenset(init), frozenset(goal), tuple(operators))
