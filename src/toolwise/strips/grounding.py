"""Grounding: from lifted action models to every applicable-in-principle action.

Parameters are bound one at a time to objects of their type, and each
condition is tested as soon as its variables are bound. Conditions on static
predicates (ones no action adds or deletes) and comparisons between static
attributes are decided here, so the search never sees them. "For no value"
literals are expanded over the objects of the quantified variable's type.
"""

from __future__ import annotations

from collections.abc import Iterator

from toolwise.core.logic import (
    Atom,
    Comparison,
    Condition,
    Const,
    Literal,
    Substitution,
    Var,
    comparison_holds,
    substitute,
    substitute_atom,
)
from toolwise.core.state import AbstractState
from toolwise.core.values import frozen
from toolwise.strips.domain import Problem
from toolwise.strips.model import ActionModel, GroundAction

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing (see core/values.py)
if TYPE_CHECKING:
    from typing import Any


@frozen
class Pruned:
    """A ground action ruled out at grounding time, and the condition that did it."""

    action: str
    condition: str
    add: tuple[Atom, ...] = ()
    delete: tuple[Atom, ...] = ()


@frozen
class GroundTask:
    """A problem with every action grounded and static facts decided.

    ``goal_positive`` and ``goal_negative`` are the ground goal atoms that must
    be true and false; ``goal_impossible`` names a goal comparison that is false.
    """

    problem: Problem
    init: frozenset[Atom]
    goal_positive: frozenset[Atom]
    goal_negative: frozenset[Atom]
    actions: tuple[GroundAction, ...]
    static: frozenset[str]
    goal_impossible: tuple[str, ...] = ()
    pruned: tuple[Pruned, ...] = ()


def ground(problem: Problem, *, prune_static: bool = True) -> GroundTask:
    """Ground every action of ``problem``'s domain over its objects.

    Args:
        problem: the task to ground.
        prune_static: decide static literals here (the fast default). With
            ``False`` they stay in the ground actions as ordinary atoms and the
            actions ruled out by comparisons are listed in ``pruned``, which is
            what the no-plan diagnosis wants.
    """
    domain = problem.domain
    static = frozenset(sig.name for sig in domain.predicates) - domain.fluent_predicates()
    typed = problem.objects_of_type()
    actions: list[GroundAction] = []
    pruned: list[Pruned] = []
    for model in domain.actions:
        grounder = _ActionGrounder(
            model, problem.init, typed, static if prune_static else frozenset()
        )
        for theta, failed in grounder.bindings(record=not prune_static):
            if failed is not None:
                args = ",".join(str(theta.get(v, v)) for v in model.variables)
                pruned.append(
                    Pruned(
                        f"{model.name}({args})",
                        str(failed),
                        tuple(substitute_atom(a, theta) for a in model.add),
                        tuple(substitute_atom(a, theta) for a in model.delete),
                    )
                )
                continue
            actions.append(grounder.build(theta))
    goal_pos: set[Atom] = set()
    goal_neg: set[Atom] = set()
    impossible: list[str] = []
    for cond in problem.goal:
        if isinstance(cond, Comparison):
            if not comparison_holds(cond, problem.init):
                impossible.append(str(cond))
        elif cond.positive:
            goal_pos.add(cond.atom)
        else:
            goal_neg.add(cond.atom)
    return GroundTask(
        problem=problem,
        init=problem.init.atoms,
        goal_positive=frozenset(goal_pos),
        goal_negative=frozenset(goal_neg),
        actions=tuple(actions),
        static=static if prune_static else frozenset(),
        goal_impossible=tuple(impossible),
        pruned=tuple(pruned),
    )


class _ActionGrounder:
    """Enumerate the bindings of one action's parameters that pass static tests."""

    def __init__(
        self,
        model: ActionModel,
        init: AbstractState,
        typed: dict[str, list[str]],
        static: frozenset[str],
    ) -> None:
        self.model = model
        self.init = init
        self.typed = typed
        self.static = static
        # What build() fills in for each binding, read once: the fluent
        # literals (with their "for no value" variables) and the effects.
        position = {v: i for i, v in enumerate(model.variables)}
        self.conditions = [
            (_template(c.atom, position), _sorted_vars(c.atom, skip=position), c.positive)
            for c in model.precondition
            if isinstance(c, Literal) and c.atom.predicate not in static
        ]
        self.adds = [_template(a, position) for a in model.add]
        self.deletes = [_template(a, position) for a in model.delete]
        quantified = {p.var for p in model.quantified}
        # Each static test is attached to the parameter after which all its
        # (non-quantified) variables are bound.
        order = list(model.variables)
        self.tests: list[list[Condition]] = [[] for _ in range(len(order) + 1)]
        for cond in model.precondition:
            if isinstance(cond, Literal) and cond.atom.predicate not in static:
                continue
            needed = cond.variables() - quantified
            last = max((order.index(v) + 1 for v in needed), default=0)
            self.tests[last].append(cond)

    def bindings(self, *, record: bool) -> Iterator[tuple[Substitution, Condition | None]]:
        if record:
            yield from self._extend(Substitution(), 0, record)
            return
        # The fast way, when no failed binding need be told: bind through the
        # static facts, then put the bindings in the order the plain
        # enumeration gives, so that plans do not depend on the method.
        position = [
            {obj: k for k, obj in enumerate(self.typed.get(p.type, ()))}
            for p in self.model.parameters
        ]
        params = [p.var for p in self.model.parameters]

        def order(theta: Substitution) -> list[int]:
            return [position[i][str(theta[v].value)] for i, v in enumerate(params)]  # type: ignore[union-attr]

        for theta in sorted(self._joined(), key=order):
            yield theta, None

    def _joined(self) -> Iterator[Substitution]:
        """Every binding that passes the static tests, bound through the static facts first.

        A parameter that a positive static literal names takes its values from
        the facts of that literal's predicate, not from every object of its
        type; only the parameters no such literal names are enumerated by type.
        """
        quantified = {p.var for p in self.model.quantified}
        joins = [
            c.atom
            for c in self.model.precondition
            if isinstance(c, Literal)
            and c.positive
            and c.atom.predicate in self.static
            and not c.atom.variables() & quantified
        ]
        tests = [c for level in self.tests for c in level]
        needs = [c.variables() - quantified for c in tests]
        facts: dict[str, list[tuple[Any, ...]]] = {}
        for atom in self.init.atoms:
            facts.setdefault(atom.predicate, []).append(tuple(a.value for a in atom.args))  # type: ignore[union-attr]
        types = {p.var: set(self.typed.get(p.type, ())) for p in self.model.parameters}

        def passes(
            theta: Substitution, bound: frozenset[Var], before: frozenset[Var] | None
        ) -> bool:
            """The tests that the variables just bound (``bound`` less ``before``) decide."""
            return all(
                self._holds(c, theta)
                for c, need in zip(tests, needs, strict=True)
                if need <= bound and (before is None or not need <= before)
            )

        def extend(
            theta: Substitution, bound: frozenset[Var], todo: list[Atom]
        ) -> Iterator[Substitution]:
            if todo:
                atom, rest = todo[0], todo[1:]
                for row in facts.get(atom.predicate, ()):
                    new = theta
                    ok = True
                    for arg, value in zip(atom.args, row, strict=True):
                        if isinstance(arg, Var):
                            have = new.get(arg)
                            if have is None:
                                if value not in types.get(arg, ()):
                                    ok = False
                                    break
                                new = new.bind(arg, Const(value))
                            elif have.value != value:  # type: ignore[union-attr]
                                ok = False
                                break
                        elif arg.value != value:
                            ok = False
                            break
                    if not ok:
                        continue
                    now = bound | atom.variables()
                    if passes(new, now, bound):
                        yield from extend(new, now, rest)
                return
            free = [p for p in self.model.parameters if p.var not in bound]
            if not free:
                yield theta
                return
            param = free[0]
            now = bound | {param.var}
            for obj in self.typed.get(param.type, ()):
                new = theta.bind(param.var, Const(obj))
                if passes(new, now, bound):
                    yield from extend(new, now, [])

        empty: frozenset[Var] = frozenset()
        if passes(Substitution(), empty, None):
            yield from extend(Substitution(), empty, joins)

    def _extend(
        self, theta: Substitution, depth: int, record: bool
    ) -> Iterator[tuple[Substitution, Condition | None]]:
        for cond in self.tests[depth]:
            if not self._holds(cond, theta):
                if record:
                    yield theta, substitute(cond, theta)
                return
        if depth == len(self.model.parameters):
            yield theta, None
            return
        param = self.model.parameters[depth]
        for obj in self.typed.get(param.type, ()):
            yield from self._extend(theta.bind(param.var, Const(obj)), depth + 1, record)

    def _holds(self, cond: Condition, theta: Substitution) -> bool:
        if isinstance(cond, Comparison):
            ground = substitute(cond, theta)
            assert isinstance(ground, Comparison)
            return comparison_holds(ground, self.init)
        pattern = substitute_atom(cond.atom, theta)
        if cond.positive:
            return pattern in self.init
        return not any(a in self.init for a in self._expand(pattern, _sorted_vars(pattern)))

    def _expand(self, pattern: Atom, free: list[Var]) -> Iterator[Atom]:
        if not free:
            yield pattern
            return
        var, rest = free[0], free[1:]
        for obj in self.typed.get(self.model.parameter_type(var), ()):
            yield from self._expand(substitute_atom(pattern, {var: Const(obj)}), rest)

    def build(self, theta: Substitution) -> GroundAction:
        """The ground action of one binding, its atoms made from the action's templates."""
        values = [theta[v] for v in self.model.variables]
        positive: set[Atom] = set()
        negative: set[Atom] = set()
        for template, free, is_positive in self.conditions:
            atom = _made(template, values)
            into = positive if is_positive else negative
            if free:
                into.update(self._expand(atom, free))
            else:
                into.add(atom)
        add = frozenset(_made(t, values) for t in self.adds)
        delete = frozenset(_made(t, values) for t in self.deletes) - add
        args = tuple(v.value for v in values)  # type: ignore[union-attr]
        return GroundAction(
            self.model.name, args, frozenset(positive), frozenset(negative), add, delete
        )


# An atom with each parameter replaced by its position among the action's parameters.
_Template = tuple[str, tuple["int | Var | Const", ...]]


def _template(atom: Atom, position: dict[Var, int]) -> _Template:
    return atom.predicate, tuple(position.get(a, a) if isinstance(a, Var) else a for a in atom.args)


def _made(template: _Template, values: list[Var | Const]) -> Atom:
    predicate, args = template
    return Atom(predicate, tuple(values[a] if a.__class__ is int else a for a in args))  # type: ignore[misc]


def _sorted_vars(atom: Atom, skip: dict[Var, int] | None = None) -> list[Var]:
    return sorted((v for v in atom.variables() if not skip or v not in skip), key=lambda v: v.name)


def ground_action(
    problem: Problem, model: ActionModel, args: tuple[str | int | float, ...]
) -> GroundAction:
    """Return ``model`` applied to ``args`` over ``problem``'s objects.

    Every condition stays in the result, static ones included, so the ground
    action can be checked against any observed state (plan monitoring).
    """
    grounder = _ActionGrounder(model, problem.init, problem.objects_of_type(), frozenset())
    return grounder.build(model.binding(args))
