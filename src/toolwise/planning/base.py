"""What every planner back end shares: the plan, the budget and the protocol.

A back end takes a :class:`~toolwise.strips.domain.Problem` and a
:class:`Budget` and returns a :class:`Plan`, or raises
:class:`~toolwise.core.errors.PlanningFailure` when it has proved that no plan
exists, or :class:`~toolwise.core.errors.PlanningTimeout` when its budget ran
out first. Back ends register by name in :data:`PLANNERS`; the modules behind
them are imported only when one is asked for, so ``toolwise plan`` starts fast.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Iterable

from toolwise.core.errors import InputError
from toolwise.core.values import frozen
from toolwise.strips.domain import Problem
from toolwise.strips.model import GroundAction


@frozen
class Budget:
    """When a planner must give up: wall time in seconds and search nodes."""

    time_s: float = 30.0
    max_nodes: int = 1_000_000

    def __post_init__(self) -> None:
        if not self.time_s > 0:
            raise InputError(f"the time budget must be positive, not {self.time_s}")
        if self.max_nodes < 1:
            raise InputError(f"the node budget must be at least 1, not {self.max_nodes}")


@frozen
class Plan:
    """A partially ordered plan and one linearisation of it.

    Attributes:
        steps: the actions in an order that respects ``ordering``.
        ordering: pairs ``(i, j)``, step ``i`` before step ``j`` (indices into
            ``steps``); the transitive reduction, so no pair is implied by others.
        planner: the back end that found it.
        nodes: search nodes the back end expanded.
        time_s: in-process planning time, seconds.
    """

    steps: tuple[GroundAction, ...]
    ordering: frozenset[tuple[int, int]] = frozenset()
    planner: str = ""
    nodes: int = 0
    time_s: float = 0.0

    def __len__(self) -> int:
        return len(self.steps)

    def text(self) -> list[str]:
        """Return the steps in the text syntax, one string each."""
        return [str(s) for s in self.steps]

    def sorted_ordering(self) -> list[list[int]]:
        return [list(p) for p in sorted(self.ordering)]


TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing (see core/values.py)
if TYPE_CHECKING:
    from typing import Protocol

    class Planner(Protocol):
        """A planner back end: anything with a ``name`` and this ``solve``."""

        name: str

        def solve(self, problem: Problem, budget: Budget) -> Plan:
            """Return a plan for ``problem`` or raise PlanningFailure / PlanningTimeout."""
            ...


# name -> "module:factory"; the module is imported on first use.
PLANNERS: dict[str, str] = {
    "auto": "toolwise.planning.auto:AutoPlanner",
    "pop": "toolwise.planning.pop.search:PartialOrderPlanner",
    "gbfs": "toolwise.planning.search:GreedyPlanner",
    "pyperplan": "toolwise.planning.pyperplan_backend:PyperplanPlanner",
}
DEFAULT_PLANNER = "auto"


def get_planner(name: str) -> Planner:
    """Return a fresh instance of the back end registered as ``name``."""
    if name not in PLANNERS:
        known = ", ".join(sorted(PLANNERS))
        raise InputError(f"unknown planner {name!r} (known: {known})")
    module, _, attr = PLANNERS[name].partition(":")
    factory: Callable[[], Planner] = getattr(importlib.import_module(module), attr)
    return factory()


def transitive_reduction(n: int, pairs: Iterable[tuple[int, int]]) -> frozenset[tuple[int, int]]:
    """Return the pairs of a DAG on ``n`` nodes that no other path implies."""
    succ: list[set[int]] = [set() for _ in range(n)]
    for i, j in pairs:
        if i != j:
            succ[i].add(j)
    reach: list[set[int]] = [set() for _ in range(n)]
    for i in _topological(n, succ)[::-1]:
        for j in succ[i]:
            reach[i] |= reach[j] | {j}
    out = set()
    for i in range(n):
        for j in succ[i]:
            if not any(j in reach[k] for k in succ[i] if k != j):
                out.add((i, j))
    return frozenset(out)


def _topological(n: int, succ: list[set[int]]) -> list[int]:
    indeg = [0] * n
    for i in range(n):
        for j in succ[i]:
            indeg[j] += 1
    queue = [i for i in range(n) if indeg[i] == 0]
    out = []
    while queue:
        i = queue.pop(0)
        out.append(i)
        for j in sorted(succ[i]):
            indeg[j] -= 1
            if indeg[j] == 0:
                queue.append(j)
    if len(out) != n:
        raise ValueError("the ordering has a cycle")
    return out


def deorder(init: frozenset[object], steps: tuple[GroundAction, ...]) -> frozenset[tuple[int, int]]:
    """Return a partial order under which every linearisation of ``steps`` works.

    Each precondition gets a causal link from its latest supporter before it
    (the initial state counts as a step before all), and every step that could
    undo a link is kept on the side of the link it was on. The goal is a last
    consumer, so steps that achieve goals stay after steps that would undo them.
    """
    n = len(steps)
    pairs: set[tuple[int, int]] = set()

    def supporter(j: int, atom: object, positive: bool) -> int | None:
        for i in range(j - 1, -1, -1):
            made = steps[i].add if positive else steps[i].delete
            if atom in made:
                return i
        return None

    def protect(i: int | None, j: int, atom: object, positive: bool) -> None:
        if i is not None:
            pairs.add((i, j))
        for k in range(n):
            if k in (i, j):
                continue
            undoes = steps[k].delete if positive else steps[k].add
            if atom in undoes:
                if i is not None and k < i:
                    pairs.add((k, i))
                elif k > j:
                    pairs.add((j, k))
                elif i is None and k < j:
                    pairs.add((k, j))

    for j, step in enumerate(steps):
        for atom in step.positive:
            protect(supporter(j, atom, True), j, atom, True)
        for atom in step.negative:
            protect(supporter(j, atom, False), j, atom, False)
    # Final effects: the last writer of each atom stays last among its writers.
    for k, step in enumerate(steps):
        for atom in step.add | step.delete:
            for m in range(k + 1, n):
                writes = atom in steps[m].add or atom in steps[m].delete
                if writes and (atom in steps[m].add) != (atom in step.add):
                    pairs.add((k, m))
    return transitive_reduction(n, pairs)
