"""Domains and problems: the vocabulary of a task and one instance of it.

A :class:`Domain` declares types (a tree rooted at ``object``), constants,
predicates with typed arguments, numeric attribute functions, and action
models. An argument or a parameter may also have a union type, PDDL's
``(either a b)``, kept as that text with its members sorted
(:func:`union_type`): an object is of it when it is of one of its members.
A :class:`Problem` names its objects, gives the initial abstract state
(atoms and attribute values) and the goal.

Both check themselves on construction, through :class:`Checker`, which the
PDDL reader also calls item by item so that its errors can name a line.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from toolwise.core.errors import DomainError
from toolwise.core.logic import (
    Atom,
    Condition,
    Const,
    Func,
    Literal,
    Term,
    Var,
    condition_holds,
)
from toolwise.core.state import AbstractState
from toolwise.core.values import frozen
from toolwise.strips.model import OBJECT, ActionModel

_EITHER = "(either "


def union_type(members: Iterable[str]) -> str:
    """The union of ``members``, as PDDL writes it; one member is just that type."""
    unique = sorted(set(members))
    return unique[0] if len(unique) == 1 else f"{_EITHER}{' '.join(unique)})"


def members_of(typ: str) -> tuple[str, ...]:
    """The types a union type joins, or the type itself."""
    if typ.startswith(_EITHER) and typ.endswith(")"):
        return tuple(typ[len(_EITHER) : -1].split())
    return (typ,)


@frozen
class Signature:
    """The typed arguments of a predicate or an attribute function."""

    name: str
    arg_types: tuple[str, ...] = ()

    @property
    def arity(self) -> int:
        return len(self.arg_types)


@frozen
class Domain:
    """Types, constants, predicates, attribute functions and action models."""

    name: str
    types: tuple[tuple[str, str], ...] = ()
    constants: tuple[tuple[str, str], ...] = ()
    predicates: tuple[Signature, ...] = ()
    functions: tuple[Signature, ...] = ()
    actions: tuple[ActionModel, ...] = ()

    def __post_init__(self) -> None:
        # Declaration order of types and constants carries no meaning; keep
        # one canonical order so that equal domains compare equal.
        object.__setattr__(self, "types", tuple(sorted(self.types)))
        object.__setattr__(self, "constants", tuple(sorted(self.constants)))
        checker = Checker(self, {})
        checker.check_types()
        for action in self.actions:
            checker.check_action(action)
        seen: set[str] = set()
        for action in self.actions:
            if action.name in seen:
                raise DomainError(f"domain {self.name}: action {action.name} is defined twice")
            seen.add(action.name)

    def parent_of(self) -> dict[str, str]:
        """Return the type tree as a child -> parent dict."""
        return dict(self.types)

    def is_subtype(self, sub: str, sup: str) -> bool:
        """Return whether ``sub`` is ``sup`` or lies below it in the type tree; a union
        is below ``sup`` when all its members are, and above ``sub`` when one is."""
        subs, sups = members_of(sub), members_of(sup)
        if len(subs) > 1 or len(sups) > 1:
            return all(any(self._below(s, u) for u in sups) for s in subs)
        return self._below(sub, sup)

    def used_types(self) -> set[str]:
        """Every type declared or written anywhere in the domain, unions included."""
        out = {OBJECT, *(c for c, _ in self.types), *(p for _, p in self.types)}
        out.update(t for _, t in self.constants)
        for sig in self.predicates + self.functions:
            out.update(sig.arg_types)
        for action in self.actions:
            out.update(p.type for p in action.parameters + action.quantified)
        return out

    def _below(self, sub: str, sup: str) -> bool:
        parents = self.parent_of()
        seen = set()
        while True:
            if sub == sup or sup == OBJECT:
                return True
            if sub in seen or sub not in parents:
                return False
            seen.add(sub)
            sub = parents[sub]

    def predicate(self, name: str) -> Signature | None:
        for sig in self.predicates:
            if sig.name == name:
                return sig
        return None

    def function(self, name: str) -> Signature | None:
        for sig in self.functions:
            if sig.name == name:
                return sig
        return None

    def action(self, name: str) -> ActionModel:
        for action in self.actions:
            if action.name == name:
                return action
        raise DomainError(f"domain {self.name} has no action {name}")

    def with_actions(self, actions: Iterable[ActionModel]) -> Domain:
        """Return this domain with ``actions`` added (a learned action, say)."""
        return Domain(
            self.name,
            self.types,
            self.constants,
            self.predicates,
            self.functions,
            self.actions + tuple(actions),
        )

    def fluent_predicates(self) -> frozenset[str]:
        """Return the predicates some action adds or deletes; the rest are static."""
        out: set[str] = set()
        for action in self.actions:
            out.update(a.predicate for a in action.add + action.delete)
        return frozenset(out)


@frozen
class Problem:
    """One task: objects, the initial abstract state and the goal."""

    name: str
    domain: Domain
    objects: tuple[tuple[str, str], ...]
    init: AbstractState
    goal: tuple[Condition, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "objects", tuple(sorted(self.objects)))
        checker = Checker(self.domain, self.object_types())
        checker.check_objects(self.objects)
        for atom in self.init.atoms:
            checker.check_atom(atom, "init")
        for func in self.init.values:
            checker.check_function(func, "init")
        for cond in self.goal:
            checker.check_condition(cond, "goal", allow_free=False)

    def object_types(self) -> dict[str, str]:
        """Return every object and domain constant with its type."""
        out = {name: typ for name, typ in self.domain.constants}
        out.update({name: typ for name, typ in self.objects})
        return out

    def objects_of_type(self) -> dict[str, list[str]]:
        """Return, for every type, the objects of that type or below, sorted."""
        types = self.domain.used_types()
        typed = self.object_types()
        return {
            t: sorted(o for o, ot in typed.items() if self.domain.is_subtype(ot, t)) for t in types
        }

    def with_init(self, init: AbstractState) -> Problem:
        """Return this problem starting from ``init`` instead (for replanning)."""
        return Problem(self.name, self.domain, self.objects, init, self.goal)

    def with_domain(self, domain: Domain) -> Problem:
        return Problem(self.name, domain, self.objects, self.init, self.goal)

    def goal_reached(self, state: AbstractState) -> bool:
        """Return whether every goal condition holds in ``state``."""
        return all(condition_holds(cond, state) for cond in self.goal)


class Checker:
    """Check atoms, conditions and actions against a domain's declarations.

    Every method raises :class:`DomainError` with a message naming what is
    wrong; the PDDL reader adds the file and line.
    """

    def __init__(self, domain: Domain, objects: Mapping[str, str]) -> None:
        self.domain = domain
        self.objects = dict(objects)
        self._preds = {s.name: s for s in domain.predicates}
        self._funcs = {s.name: s for s in domain.functions}
        self._types = {OBJECT, *(c for c, _ in domain.types), *(p for _, p in domain.types)}
        self.scope: dict[Var, str] = {}

    def check_types(self) -> None:
        for child, parent in self.domain.types:
            if child == OBJECT:
                raise DomainError("type object is the root and cannot have a parent")
            if not self.domain.is_subtype(parent, OBJECT) or self._cyclic(child):
                raise DomainError(f"type {child} has a cyclic parent chain")
        for name, typ in self.domain.constants:
            self.check_single_type(typ, f"constant {name}")
        for sig in self.domain.predicates + self.domain.functions:
            for typ in sig.arg_types:
                self.check_type_name(typ, f"{sig.name}")

    def _cyclic(self, start: str) -> bool:
        parents = self.domain.parent_of()
        seen = {start}
        node = parents.get(start)
        while node is not None and node != OBJECT:
            if node in seen:
                return True
            seen.add(node)
            node = parents.get(node)
        return False

    def check_type_name(self, typ: str, where: str) -> None:
        for member in members_of(typ):
            if member not in self._types:
                raise DomainError(f"unknown type {member} in {where}")

    def check_single_type(self, typ: str, where: str) -> None:
        """An object or a constant is of one declared type, not of a union."""
        if len(members_of(typ)) > 1:
            raise DomainError(f"{where} has one type, not {typ}")
        self.check_type_name(typ, where)

    def check_objects(self, objects: Iterable[tuple[str, str]]) -> None:
        seen: set[str] = set()
        for name, typ in objects:
            self.check_single_type(typ, f"object {name}")
            if name in seen:
                raise DomainError(f"object {name} is declared twice")
            seen.add(name)

    def check_action(self, action: ActionModel) -> None:
        self.scope = {p.var: p.type for p in action.parameters + action.quantified}
        for typ in self.scope.values():
            self.check_type_name(typ, f"action {action.name}")
        where = f"action {action.name}"
        for cond in action.precondition:
            self.check_condition(cond, f"{where} precondition", allow_free=True)
        for atom in action.add + action.delete:
            self.check_atom(atom, f"{where} effect")
        self.scope = {}

    def check_condition(self, cond: Condition, where: str, *, allow_free: bool) -> None:
        if isinstance(cond, Literal):
            self.check_atom(cond.atom, where)
        else:
            self.check_term(cond.left, where)
            self.check_term(cond.right, where)
            symbol = isinstance(cond.right, Const) and not cond.right.is_number
            if (cond.offset or cond.factor != 1) and symbol:
                raise DomainError(f"{where}: {cond} adds a margin to a symbol, or scales it")
        if not allow_free and cond.variables():
            names = ", ".join(sorted(v.name for v in cond.variables()))
            raise DomainError(f"{where}: {cond} has variables {names}; it must be ground")

    def check_atom(self, atom: Atom, where: str) -> None:
        sig = self._preds.get(atom.predicate)
        if sig is None:
            raise DomainError(f"unknown predicate {atom.predicate} in {where}: {atom}")
        self._check_args(atom.args, sig, where, str(atom))

    def check_function(self, func: Func, where: str) -> None:
        sig = self._funcs.get(func.name)
        if sig is None:
            raise DomainError(f"unknown function {func.name} in {where}: {func}")
        self._check_args(func.args, sig, where, str(func))

    def check_term(self, term: Term, where: str) -> None:
        if isinstance(term, Func):
            self.check_function(term, where)
        elif isinstance(term, Const) and isinstance(term.value, str):
            self._check_object(term.value, where)

    def _check_args(
        self, args: tuple[Var | Const, ...], sig: Signature, where: str, shown: str
    ) -> None:
        if len(args) != sig.arity:
            raise DomainError(
                f"{sig.name} takes {sig.arity} arguments, got {len(args)} in {where}: {shown}"
            )
        for arg, want in zip(args, sig.arg_types, strict=True):
            if isinstance(arg, Const):
                if not isinstance(arg.value, str):
                    raise DomainError(f"number {arg} used as an object in {where}: {shown}")
                have = self._check_object(arg.value, where)
            else:
                if self.scope and arg not in self.scope:
                    raise DomainError(f"variable {arg} is not declared in {where}: {shown}")
                have = self.scope.get(arg, OBJECT)
            if have is not None and not self._overlap(have, want):
                raise DomainError(
                    f"{arg} has type {have} but {sig.name} wants {want} in {where}: {shown}"
                )

    def _overlap(self, have: str, want: str) -> bool:
        """Whether an object of type ``have`` could be of type ``want``."""
        below = self.domain.is_subtype
        return any(below(h, w) or below(w, h) for h in members_of(have) for w in members_of(want))

    def _check_object(self, name: str, where: str) -> str | None:
        if name in self.objects:
            return self.objects[name]
        for const, typ in self.domain.constants:
            if const == name:
                return typ
        raise DomainError(f"undefined object {name} in {where}")
