"""From a learned clause and a novel behaviour to a STRIPS action the planner can use.

The explanation says what the novel behaviour does (its effects) and what held
when the rival did it (its preconditions); the Generaliser says what a tool
must be like for it to work (the clause). Together they make an
:class:`~toolwise.strips.model.ActionModel`:

* its parameters are the behaviour's objects, typed, named after their types
  (``Stick``, ``Box``, ``Tube``);
* its precondition is the explanation's preconditions (the members of a
  group, distinct objects), then the clause's
  tests, rewritten from the example's roles to the parameters: the role
  literal ``stick(E,S)`` says that ``S`` is the stick, ``length(S,Ls)`` that
  ``Ls`` is ``length(Stick)``, so ``Ls > Lt`` becomes
  ``length(Stick) > length(Tube)``;
* its effects are the behaviour's effects.

A theory of several clauses gives one action per clause.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

from toolwise.core.aggregates import FUNCTIONS as GROUP_FUNCTIONS
from toolwise.core.aggregates import MEMBER_ATTRIBUTES
from toolwise.core.errors import KnowledgeError
from toolwise.core.logic import (
    Atom,
    Clause,
    Comparison,
    CompOp,
    Condition,
    Const,
    Func,
    Literal,
    Term,
    Var,
)
from toolwise.generaliser.ilp import Theory
from toolwise.strips.domain import Domain, Signature
from toolwise.strips.model import OBJECT, ActionModel, Parameter

SYMBOL = "symbol"  # the type of symbolic attribute values (red, up) in a domain


@dataclass(frozen=True, slots=True)
class Behaviour:
    """What the Observer found: a novel behaviour's objects, preconditions and effects.

    Attributes:
        objects: the behaviour's objects with their types, in order.
        preconditions: ground literals that held when it began.
        effects: ground literals it made true (negated: made false).
        roles: role predicate of the examples -> the object in that role.
        groups: role predicate -> the objects of a role described as a group
            (:mod:`toolwise.core.aggregates`): its facts become functions of them all.
    """

    objects: tuple[tuple[str, str], ...]
    preconditions: tuple[Literal, ...]
    effects: tuple[Literal, ...]
    roles: Mapping[str, str]
    groups: Mapping[str, tuple[str, ...]] = field(default_factory=dict)


def learned_actions(name: str, behaviour: Behaviour, theory: Theory) -> list[ActionModel]:
    """Return one action per clause of ``theory`` (with no clause: none)."""
    params = _parameters(behaviour.objects)
    var_of = {obj: p.var for (obj, _), p in zip(behaviour.objects, params, strict=True)}

    def lift(atom: Atom) -> Atom:
        return Atom(
            atom.predicate,
            tuple(var_of.get(str(a.value), a) if isinstance(a, Const) else a for a in atom.args),
        )

    pre: list[Condition] = [
        Literal(lift(lit.atom), lit.positive) for lit in behaviour.preconditions
    ]
    add = tuple(lift(e.atom) for e in behaviour.effects if e.positive)
    delete = tuple(lift(e.atom) for e in behaviour.effects if not e.positive)
    # A group's members are distinct objects: five loads, not one load five times.
    for members in behaviour.groups.values():
        for a, b in itertools.combinations(members, 2):
            pre.append(Comparison(CompOp.NE, var_of[a], var_of[b]))
    actions = []
    for k, learned in enumerate(theory.clauses):
        tests = clause_conditions(learned.clause, behaviour.roles, var_of, behaviour.groups)
        suffix = "" if k == 0 else f"_{k + 1}"
        actions.append(ActionModel(name + suffix, params, tuple(pre) + tests, add, delete))
    return actions


def clause_conditions(
    clause: Clause,
    roles: Mapping[str, str],
    var_of: Mapping[str, Var],
    groups: Mapping[str, tuple[str, ...]] | None = None,
) -> tuple[Condition, ...]:
    """Rewrite a clause's body over the action's parameters.

    Role literals name the parameter a variable stands for; an attribute
    literal ``length(S,Ls)`` makes ``Ls`` the term ``length(S)``; what is
    left are the tests, as comparisons and literals over the parameters. A
    variable of a group role stands for all of the group's parameters, and
    its facts for functions of them all: ``area(B,Ab)`` makes ``Ab`` the term
    ``total_area(Box,Box2,Box3)``.
    """
    groups = groups or {}
    head = clause.head.args[0] if clause.head.args else None
    objects: dict[Var, Var] = {}
    members: dict[Var, tuple[Var, ...]] = {}
    rest: list[Literal] = []
    for cond in clause.body:
        if isinstance(cond, Literal):
            args = cond.atom.args
            if len(args) == 2 and args[0] == head and isinstance(args[1], Var):
                role = cond.atom.predicate
                if role in groups:
                    members[args[1]] = tuple(var_of[n] for n in groups[role])
                elif role in roles:
                    objects[args[1]] = var_of[roles[role]]
                else:
                    raise KnowledgeError(f"clause role {role} names no object of the behaviour")
            else:
                rest.append(cond)

    def lift(args: Sequence[Var | Const], lit: Literal) -> tuple[Var | Const, ...]:
        if any(isinstance(a, Var) and a not in objects for a in args):
            raise KnowledgeError(f"clause literal {lit} has a variable that is no parameter")
        return tuple(objects[a] if isinstance(a, Var) else a for a in args)

    numbers: dict[Var, Func] = {}
    out: list[Condition] = []
    for lit in rest:
        *inputs, last = lit.atom.args
        group = [a for a in inputs if isinstance(a, Var) and a in members]
        if group and isinstance(last, Var) and len(inputs) == 1:
            function = GROUP_FUNCTIONS.get(lit.atom.predicate)
            if function is None:
                raise KnowledgeError(f"clause literal {lit} is no fact about a group")
            numbers[last] = Func(function, members[group[0]])
        elif group:
            raise KnowledgeError(f"clause literal {lit} tests a group as one object")
        elif isinstance(last, Var) and last not in objects:
            numbers[last] = Func(lit.atom.predicate, lift(inputs, lit))
        else:
            out.append(Literal(Atom(lit.atom.predicate, lift(lit.atom.args, lit)), lit.positive))
    for cond in clause.body:
        if isinstance(cond, Comparison):
            left, right = _term(cond.left, numbers), _term(cond.right, numbers)
            out.append(Comparison(cond.op, left, right, cond.offset, cond.factor))
    return tuple(out)


def incorporate(domain: Domain, actions: Sequence[ActionModel]) -> Domain:
    """Return ``domain`` with ``actions``, declaring the attributes and symbols they use."""
    functions = list(domain.functions)
    predicates = list(domain.predicates)
    constants = list(domain.constants)
    types = list(domain.types)
    known_constants = {c for c, _ in constants}

    def declare(where: list[Signature], name: str, arity: int) -> None:
        if all(sig.name != name for sig in where):
            where.append(Signature(name, (OBJECT,) * arity))

    for action in actions:
        for cond in action.precondition:
            if isinstance(cond, Comparison):
                for term in (cond.left, cond.right):
                    if isinstance(term, Func) and domain.function(term.name) is None:
                        declare(functions, term.name, len(term.args))
                    if isinstance(term, Func) and term.name in GROUP_FUNCTIONS.values():
                        # worked out from its members' own (core/aggregates.py)
                        for member in MEMBER_ATTRIBUTES:
                            if domain.function(member) is None:
                                declare(functions, member, 1)
                continue
            if domain.predicate(cond.atom.predicate) is None:
                declare(predicates, cond.atom.predicate, cond.atom.arity)
            for a in cond.atom.args:
                symbolic = isinstance(a, Const) and isinstance(a.value, str)
                if symbolic and str(a) not in known_constants:
                    if (SYMBOL, OBJECT) not in types:
                        types.append((SYMBOL, OBJECT))
                    constants.append((str(a), SYMBOL))
                    known_constants.add(str(a))
    names = {a.name for a in domain.actions}
    clashes = [a.name for a in actions if a.name in names]
    if clashes:
        raise KnowledgeError(f"domain {domain.name} already has an action {clashes[0]}")
    return Domain(
        domain.name,
        tuple(types),
        tuple(constants),
        tuple(predicates),
        tuple(functions),
        domain.actions + tuple(actions),
    )


def action_name(tool_type: str, effects: Sequence[Literal], types: Mapping[str, str]) -> str:
    """A readable name: ``stick_out_of_tube`` for ``not in(reward,tube1)`` with a stick."""
    for lit in effects:
        args = [
            types.get(str(a.value), str(a.value)) for a in lit.atom.args if isinstance(a, Const)
        ]
        where = args[-1] if args else ""
        if not lit.positive and lit.atom.predicate == "in":
            return f"{tool_type}_out_of_{where}"
        if lit.positive:
            return f"{tool_type}_to_{lit.atom.predicate}_{where}".rstrip("_")
    return f"use_{tool_type}"


def _parameters(objects: Sequence[tuple[str, str]]) -> tuple[Parameter, ...]:
    taken: set[str] = set()
    out = []
    for _, typ in objects:
        base = "".join(part.capitalize() for part in typ.replace("-", "_").split("_")) or "Obj"
        name, k = base, 2
        while name in taken:
            name, k = f"{base}{k}", k + 1
        taken.add(name)
        out.append(Parameter(Var(name), typ))
    return tuple(out)


def _term(term: Term, numbers: Mapping[Var, Func]) -> Term:
    if isinstance(term, Var):
        if term not in numbers:
            raise KnowledgeError(f"clause compares {term}, which no attribute binds")
        return numbers[term]
    return term
