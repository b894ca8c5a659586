"""Say why no plan exists, in words a user can act on.

The diagnosis grounds the task without deciding static facts, runs
delete-relaxed reachability from the initial state and, when the goal is out
of reach, follows one chain back from an unreachable goal: which action could
achieve it, which of that action's preconditions can never hold, and so on,
down to a fact that nothing changes (or an action ruled out by a comparison).
Relaxed unreachability is a proof that no plan exists.
"""

from __future__ import annotations

from toolwise.core.logic import Atom, unify
from toolwise.planning.compile import Operator, PositiveTask, compile_positive
from toolwise.strips.domain import Problem
from toolwise.strips.grounding import GroundTask, ground

_MAX_DEPTH = 4


def relaxed_reachable(task: PositiveTask) -> frozenset[int]:
    """Return every fact reachable from the initial state when deletes are ignored."""
    reached = set(task.init)
    remaining = list(task.operators)
    changed = True
    while changed:
        changed = False
        waiting = []
        for op in remaining:
            if op.pre <= reached:
                if not op.add <= reached:
                    reached |= op.add
                    changed = True
            else:
                waiting.append(op)
        remaining = waiting
    return frozenset(reached)


def explain_unreachable(problem: Problem) -> str | None:
    """Return why the goal of ``problem`` cannot be reached, or ``None`` if it may be."""
    task = ground(problem, prune_static=False)
    if task.goal_impossible:
        return f"the goal needs {task.goal_impossible[0]}, which is false and never changes"
    positive = compile_positive(task)
    reached = relaxed_reachable(positive)
    missing = sorted(positive.goal - reached, key=lambda f: _text(positive.facts[f]))
    if not missing:
        return None
    chain = _Chain(task, positive, reached)
    goal = missing[0]
    sentences = [f"the goal needs {_text(positive.facts[goal])}"]
    sentences += chain.explain(goal, frozenset())
    return "; ".join(sentences)


class _Chain:
    def __init__(self, task: GroundTask, positive: PositiveTask, reached: frozenset[int]) -> None:
        self.task = task
        self.positive = positive
        self.reached = reached
        self.achievers: dict[int, list[Operator]] = {}
        for op in positive.operators:
            for f in op.add:
                self.achievers.setdefault(f, []).append(op)

    def explain(self, fact: int, seen: frozenset[int], depth: int = 0) -> list[str]:
        key = self.positive.facts[fact]
        shown = _text(key)
        ops = sorted(self.achievers.get(fact, []), key=lambda o: str(o.action))
        if not ops:
            return [self._never(key)]
        if depth >= _MAX_DEPTH or fact in seen:
            return []
        op = ops[0]
        lacking = sorted(op.pre - self.reached, key=lambda f: _text(self.positive.facts[f]))
        need = lacking[0]
        need_text = _text(self.positive.facts[need])
        if len(ops) == 1:
            head = f"the only action that could achieve {shown}, {op.action}, needs {need_text}"
        else:
            others = ", ".join(str(o.action) for o in ops[:3]) + (", ..." if len(ops) > 3 else "")
            head = (
                f"every action that could achieve {shown} ({others}) needs something "
                f"unreachable: {op.action} needs {need_text}"
            )
        return [head] + self.explain(need, seen | {fact}, depth + 1)

    def _never(self, key: Atom | tuple[str, Atom]) -> str:
        if isinstance(key, tuple):
            atom, verb, fact_state = key[1], "deletes", "holds at the start"
        else:
            atom, verb, fact_state = key, "adds", "is false at the start"
        ruled_out = [
            p
            for p in self.task.pruned
            if any(unify(a, atom) is not None for a in (p.delete if verb == "deletes" else p.add))
        ]
        text = f"{atom} {fact_state} and no action {verb} it"
        if ruled_out:
            shown = ", ".join(f"{p.action} (needs {p.condition})" for p in ruled_out[:3])
            more = ", ..." if len(ruled_out) > 3 else ""
            text += f"; the actions that would are ruled out: {shown}{more}"
        return text


def _text(key: Atom | tuple[str, Atom]) -> str:
    if isinstance(key, tuple):
        return f"not {key[1]}"
    return str(key)
