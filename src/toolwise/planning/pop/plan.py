"""The partial plan a partial-order planner refines.

A partial plan has steps (lifted actions renamed apart), ordering
constraints, causal links ``producer --literal--> consumer``, open conditions
still to support, and binding constraints. Step 0 is the start, an
action whose add list is the initial state (under the closed world it also
makes everything else false); step 1 is the finish, whose precondition is
the goal.
Plans are persistent: each refinement returns a new plan.
"""

from __future__ import annotations

from dataclasses import dataclass

from toolwise.core.logic import Atom, Literal
from toolwise.planning.pop.bindings import Bindings
from toolwise.strips.model import ActionModel

START = 0
FINISH = 1


@dataclass(frozen=True, slots=True)
class Link:
    """A causal link: ``producer`` makes ``literal`` true for ``consumer``."""

    producer: int
    literal: Literal
    consumer: int


@dataclass(frozen=True, slots=True)
class OpenCondition:
    """A precondition of ``consumer`` that no link supports yet."""

    literal: Literal
    consumer: int


@dataclass(frozen=True, slots=True)
class Threat:
    """Step ``step`` could undo ``link`` through its effect ``effect``."""

    link: Link
    step: int
    effect: Atom


@dataclass(frozen=True, slots=True)
class PartialPlan:
    """Steps, orderings, causal links, open conditions and bindings."""

    steps: tuple[ActionModel, ...]
    before: frozenset[tuple[int, int]]
    links: tuple[Link, ...]
    agenda: tuple[OpenCondition, ...]
    bindings: Bindings

    def precedes(self, a: int, b: int) -> bool:
        """Return whether ``a`` is necessarily before ``b``."""
        if a == b:
            return False
        if a == START or b == FINISH:
            return True
        if b == START or a == FINISH:
            return False
        frontier = [a]
        seen = {a}
        while frontier:
            node = frontier.pop()
            for x, y in self.before:
                if x == node and y not in seen:
                    if y == b:
                        return True
                    seen.add(y)
                    frontier.append(y)
        return False

    def can_order(self, a: int, b: int) -> bool:
        """Return whether ``a < b`` can be added without a cycle."""
        return a != b and a != FINISH and b != START and not self.precedes(b, a)

    def order(self, a: int, b: int) -> PartialPlan | None:
        """Return the plan with ``a < b`` added, or ``None`` if that makes a cycle."""
        if not self.can_order(a, b):
            return None
        if a == START or b == FINISH or self.precedes(a, b):
            return self
        return PartialPlan(
            self.steps, self.before | {(a, b)}, self.links, self.agenda, self.bindings
        )

    def with_bindings(self, bindings: Bindings) -> PartialPlan:
        return PartialPlan(self.steps, self.before, self.links, self.agenda, bindings)

    def action_steps(self) -> list[int]:
        return list(range(2, len(self.steps)))
