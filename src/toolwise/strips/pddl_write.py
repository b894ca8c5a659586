"""Write :class:`Domain` and :class:`Problem` as PDDL that any planner can read.

The output declares exactly the requirements it uses (by the PDDL 2.1
grammar: ``(not (exists ...))`` is a negated goal description, so it needs
``:disjunctive-preconditions``; ``(not (= ...))`` is a negative literal),
writes "for no value" literals as ``(not (exists ...))`` and comparisons as
PDDL 2.1 numeric conditions. Numbers are written as PDDL has them: decimals
with no exponent (``0.00001``, never ``1e-05``), and a negative one as
``(- 0.25)``. An argument of any type that comes before a typed one cannot
be left bare, and some readers (the ``pddl`` package) refuse ``- object``;
there the types directly under ``object`` are written under
:data:`ROOT` (``object_ - object``, as unified-planning writes it), and the
argument as ``- object_``. The reader takes ``object_`` back as ``object``.
Reading it back with :mod:`toolwise.strips.pddl_read` gives the same models;
the tests also read it with the ``pddl`` package and unified-planning.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from decimal import Decimal

from toolwise.core.errors import DomainError
from toolwise.core.logic import (
    Atom,
    Comparison,
    CompOp,
    Condition,
    Const,
    Func,
    Literal,
    Term,
    Var,
    finite_number,
)
from toolwise.strips.domain import Domain, Problem, Signature
from toolwise.strips.model import OBJECT, ROOT, ActionModel, Parameter

_PDDL_NAME = re.compile(r"[a-z][a-z0-9_\-]*\Z")


def domain_to_pddl(domain: Domain) -> str:
    """Return ``domain`` as PDDL text."""
    lines = [f"(define (domain {_name(domain.name)})"]
    anything = ROOT if _needs_root(domain) else OBJECT
    types = [(c, anything if p == OBJECT else p) for c, p in domain.types]
    if anything != OBJECT:
        types.append((ROOT, OBJECT))
    lines.append(f"  (:requirements {' '.join(requirements(domain))})")
    if types:
        lines.append(f"  (:types {_typed(types)})")
    if domain.constants:
        lines.append(f"  (:constants {_typed(domain.constants)})")
    if domain.predicates:
        lines.append("  (:predicates")
        lines.extend(f"    {_signature(s, anything)}" for s in domain.predicates)
        lines.append("  )")
    if domain.functions:
        lines.append("  (:functions")
        lines.extend(f"    {_signature(s, anything)} - number" for s in domain.functions)
        lines.append("  )")
    for action in domain.actions:
        lines.append(_action(action, anything))
    lines.append(")")
    return "\n".join(lines) + "\n"


def problem_to_pddl(problem: Problem) -> str:
    """Return ``problem`` as PDDL text."""
    lines = [
        f"(define (problem {_name(problem.name)})",
        f"  (:domain {_name(problem.domain.name)})",
    ]
    if problem.objects:
        lines.append(f"  (:objects {_typed(problem.objects)})")
    lines.append("  (:init")
    lines.extend(f"    {_atom(a, {})}" for a in sorted(problem.init.atoms, key=str))
    for func, value in sorted(problem.init.values.items(), key=lambda kv: str(kv[0])):
        lines.append(f"    (= {_term(func, {})} {pddl_number(value)})")
    lines.append("  )")
    lines.append(f"  (:goal {_conjunction(problem.goal, {}, {})})")
    lines.append(")")
    return "\n".join(lines) + "\n"


def action_to_pddl(action: ActionModel) -> str:
    """Return one action as the ``(:action ...)`` block of a PDDL domain."""
    return _action(action)


def requirements(domain: Domain) -> list[str]:
    """Return the PDDL requirements that ``domain`` uses, in a fixed order."""
    reqs = [":strips"]
    typed = bool(domain.types) or any(
        p.type != OBJECT for a in domain.actions for p in a.parameters + a.quantified
    )
    conds = [c for a in domain.actions for c in a.precondition]
    if typed:
        reqs.append(":typing")
    comparisons = [c for c in conds if isinstance(c, Comparison)]
    unequal = any(c.op is CompOp.NE and not _is_numeric(c) for c in comparisons)
    if unequal or any(isinstance(c, Literal) and not c.positive for c in conds):
        reqs.append(":negative-preconditions")
    if any(a.quantified for a in domain.actions):
        reqs.append(":disjunctive-preconditions")
        reqs.append(":existential-preconditions")
    if any(not _is_numeric(c) for c in comparisons):
        reqs.append(":equality")
    if domain.functions or any(_is_numeric(c) for c in comparisons):
        reqs.append(":numeric-fluents")
    return reqs


def _is_numeric(comp: Comparison) -> bool:
    return (
        bool(comp.offset)
        or comp.factor != 1
        or any(
            isinstance(t, Func) or (isinstance(t, Const) and t.is_number)
            for t in (comp.left, comp.right)
        )
    )


def _name(name: str) -> str:
    if not _PDDL_NAME.match(name):
        raise DomainError(f"{name!r} cannot be written as a PDDL name")
    return name


def _typed(items: Iterable[tuple[str, str]]) -> str:
    """Write a typed list; names of type ``object`` go last and untyped.

    In a PDDL typed list every name before ``- T`` has type ``T``, so the
    untyped names must come after the last ``- T``. Leaving ``- object`` out
    also keeps readers that refuse it as a keyword (the ``pddl`` package) happy.
    """
    groups: dict[str, list[str]] = {}
    for name, typ in items:
        groups.setdefault(typ, []).append(_name(name))
    parts = [" ".join(names) + f" - {typ}" for typ, names in groups.items() if typ != OBJECT]
    if OBJECT in groups:
        parts.append(" ".join(groups[OBJECT]))
    return " ".join(parts)


def _needs_root(domain: Domain) -> bool:
    """Whether some argument of any type comes before a typed one (see the module docstring)."""
    lists = [list(sig.arg_types) for sig in domain.predicates + domain.functions]
    lists += [[p.type for p in a.parameters] for a in domain.actions]
    return bool(domain.types) and any(OBJECT in types[: _bare_from(types)] for types in lists)


def _bare_from(types: list[str]) -> int:
    """Where the trailing run of ``object`` types, which can stay bare, begins."""
    bare_from = len(types)
    while bare_from > 0 and types[bare_from - 1] == OBJECT:
        bare_from -= 1
    return bare_from


def _typed_sequence(items: list[tuple[str, str]], anything: str) -> str:
    """Write a typed list whose order matters (parameters, arguments).

    Each name gets its own ``- type``, except a trailing run of ``object``
    names, which can stay bare without changing any other name's type; an
    ``object`` name before a typed one is of type ``anything``.
    """
    bare_from = _bare_from([typ for _, typ in items])
    return " ".join(
        name if i >= bare_from else f"{name} - {anything if typ == OBJECT else typ}"
        for i, (name, typ) in enumerate(items)
    )


def _signature(sig: Signature, anything: str) -> str:
    args = _typed_sequence([(f"?x{i}", t) for i, t in enumerate(sig.arg_types)], anything)
    return f"({sig.name}{' ' + args if args else ''})"


def _var_names(params: Iterable[Parameter]) -> dict[Var, str]:
    names: dict[Var, str] = {}
    for p in params:
        name = "?" + p.var.name.lower().replace("_", "-").strip("-")
        if name in names.values() or name == "?":
            raise DomainError(f"variable {p.var} cannot be written apart from another in PDDL")
        names[p.var] = name
    return names


def _action(action: ActionModel, anything: str = OBJECT) -> str:
    names = _var_names(action.parameters + action.quantified)
    types = {p.var: p.type for p in action.quantified}
    params = _typed_sequence([(names[p.var], p.type) for p in action.parameters], anything)
    effects = [_atom(a, names) for a in action.add]
    effects += [f"(not {_atom(a, names)})" for a in action.delete]
    effect = effects[0] if len(effects) == 1 else f"(and {' '.join(effects)})"
    lines = [
        f"  (:action {_name(action.name)}",
        f"    :parameters ({params})",
        f"    :precondition {_conjunction(action.precondition, names, types, action)}",
        f"    :effect {effect if effects else '(and)'}",
        "  )",
    ]
    return "\n".join(lines)


def _conjunction(
    conds: Iterable[Condition],
    names: dict[Var, str],
    quantified: dict[Var, str],
    action: ActionModel | None = None,
) -> str:
    parts = [_condition(c, names, quantified, action) for c in conds]
    if len(parts) == 1:
        return parts[0]
    return f"(and {' '.join(parts)})"


def _condition(
    cond: Condition, names: dict[Var, str], quantified: dict[Var, str], action: ActionModel | None
) -> str:
    if isinstance(cond, Comparison):
        left, right = _term(cond.left, names), _term(cond.right, names)
        if cond.factor != 1:
            right = f"(* {pddl_number(cond.factor)} {right})"
        if cond.offset:
            sign = "+" if cond.offset > 0 else "-"
            right = f"({sign} {right} {pddl_number(abs(cond.offset))})"
        if cond.op is CompOp.NE:
            return f"(not (= {left} {right}))"
        return f"({cond.op.value} {left} {right})"
    text = _atom(cond.atom, names)
    if cond.positive:
        return text
    # The order of a quantifier's variables means nothing: those of any type go
    # last, bare.
    bound = sorted(
        (v for v in cond.atom.variables() if v in quantified),
        key=lambda v: (quantified[v] == OBJECT, v.name),
    )
    if bound:
        decl = _typed_sequence([(names[v], quantified[v]) for v in bound], OBJECT)
        text = f"(exists ({decl}) {text})"
    return f"(not {text})"


def _atom(atom: Atom, names: dict[Var, str]) -> str:
    args = " ".join(_term(a, names) for a in atom.args)
    return f"({atom.predicate}{' ' + args if args else ''})"


def _term(term: Term, names: dict[Var, str]) -> str:
    if isinstance(term, Var):
        return names[term]
    if isinstance(term, Func):
        args = " ".join(_term(a, names) for a in term.args)
        return f"({term.name}{' ' + args if args else ''})"
    if term.is_number:
        assert not isinstance(term.value, str)
        return pddl_number(term.value)
    return _name(str(term.value))


def pddl_number(value: float) -> str:
    """``value`` as a PDDL number: a decimal with no exponent that reads back as
    the same float, and ``(- x)`` when it is negative."""
    if not finite_number(value):
        raise DomainError(f"{value!r} cannot be written as a PDDL number")
    text = format(Decimal(repr(value)), "f") if isinstance(value, float) else str(value)
    if "." in text:
        text = text.rstrip("0").rstrip(".") or "0"
    if text.startswith("-"):
        return f"(- {text[1:]})"
    return text
