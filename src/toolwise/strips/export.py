"""A task made ready for other planners: numeric, or classical STRIPS.

:func:`numeric` writes out what toolwise's states work out on demand: the
value of a group's function (``total_area(Box,Box2,Box3)``, see
:mod:`toolwise.core.aggregates`) for every grounding, so that a numeric
planner (ENHSP) reading the problem judges a group as toolwise does.

Fast Downward and pyperplan refuse ``:functions``. In a toolwise domain no
action changes a number: a comparison reads attributes that stay what they
were (a stick's length, a tube's width, the loads' total footprint), so in
one problem its truth is settled by the initial state. :func:`classical`
turns each comparison of an action into a static predicate over the
comparison's variables, named after the action (``stick_out_of_tube_test1``),
and lists in the initial state the groundings in which it holds, judged as
toolwise's own planner judges them (margins added as the written decimals
add, a group's functions worked out from its members). The domain loses its
functions and the problem its values. The plans are the same.

A comparison in the goal is settled the same way: dropped when it holds, and
replaced by an atom that nothing makes true when it does not.
"""

from __future__ import annotations

from itertools import product

from toolwise.core.errors import DomainError
from toolwise.core.logic import (
    Atom,
    Comparison,
    Condition,
    Const,
    Func,
    Literal,
    Var,
    condition_holds,
    substitute,
)
from toolwise.core.state import GROUP_FUNCTIONS, AbstractState
from toolwise.core.values import replace
from toolwise.strips.domain import Domain, Problem, Signature

MAX_GROUNDINGS = 1_000_000  # of one comparison; past it the task is too big to list


def classical(problem: Problem) -> Problem:
    """Return ``problem`` with every comparison settled into static facts (see above)."""
    domain = problem.domain
    predicates = list(domain.predicates)
    taken = {s.name for s in predicates}
    facts: list[Atom] = []
    actions = []
    typed = problem.objects_of_type()
    for action in domain.actions:
        kept: list[Condition] = []
        tests = 0
        for cond in action.precondition:
            if not isinstance(cond, Comparison):
                kept.append(cond)
                continue
            tests += 1
            name = _fresh(f"{action.name}_test{tests}", taken)
            args = [v for v in action.variables if v in cond.variables()]
            types = tuple(action.parameter_type(v) for v in args)
            predicates.append(Signature(name, types))
            kept.append(Literal(Atom(name, tuple(args))))
            facts.extend(_holding(name, cond, args, types, typed, problem.init))
        actions.append(replace(action, precondition=tuple(kept)))
    goal: list[Condition] = []
    for cond in problem.goal:
        if not isinstance(cond, Comparison):
            goal.append(cond)
        elif not condition_holds(cond, problem.init):
            name = _fresh("goal_cannot_hold", taken)
            predicates.append(Signature(name, ()))
            goal.append(Literal(Atom(name, ())))
    settled = Domain(
        domain.name, domain.types, domain.constants, tuple(predicates), (), tuple(actions)
    )
    init = AbstractState([*problem.init.atoms, *facts])
    return Problem(problem.name, settled, problem.objects, init, tuple(goal))


def numeric(problem: Problem) -> Problem:
    """Return ``problem`` with the values of its groups' functions in the initial state."""
    typed = problem.objects_of_type()
    values = dict(problem.init.values)
    for sig in problem.domain.functions:
        if sig.name not in GROUP_FUNCTIONS:
            continue
        pools = [typed.get(t, []) for t in sig.arg_types]
        _check_size(f"{sig.name}", pools)
        for combo in product(*pools):
            if len(set(combo)) < len(combo):
                continue  # a group's members are different objects
            term = Func(sig.name, tuple(Const(o) for o in combo))
            value = problem.init.value(term)
            if value is not None:
                values[term] = value
    init = AbstractState(problem.init.atoms, values)
    return Problem(problem.name, problem.domain, problem.objects, init, problem.goal)


def _check_size(what: str, pools: list[list[str]]) -> None:
    size = 1
    for pool in pools:
        size *= len(pool)
    if size > MAX_GROUNDINGS:
        raise DomainError(f"{what} has {size} groundings, more than {MAX_GROUNDINGS} to list")


def _holding(
    name: str,
    cond: Comparison,
    args: list[Var],
    types: tuple[str, ...],
    typed: dict[str, list[str]],
    init: AbstractState,
) -> list[Atom]:
    """The groundings of ``cond`` over objects of ``types`` in which it holds in ``init``."""
    pools = [typed.get(t, []) for t in types]
    _check_size(str(cond), pools)
    out = []
    for combo in product(*pools):
        theta = {v: Const(o) for v, o in zip(args, combo, strict=True)}
        if condition_holds(substitute(cond, theta), init):
            out.append(Atom(name, tuple(Const(o) for o in combo)))
    return out


def _fresh(name: str, taken: set[str]) -> str:
    while name in taken:
        name += "_"
    taken.add(name)
    return name
