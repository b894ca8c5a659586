"""Read PDDL domains and problems into :class:`Domain` and :class:`Problem`.

The fragment read is the one toolwise plans with: ``:strips :typing
:negative-preconditions :existential-preconditions :equality`` and
``:numeric-fluents`` for static comparisons between object attributes.
Anything outside it is refused with a message naming the file and line,
never skipped in silence (``:metric`` alone is ignored, since no back end
optimises cost).

PDDL variables become logic variables by dropping the ``?`` and
capitalising (``?stick`` is ``Stick``, ``?stick-1`` is ``Stick_1``).

Why a reader of our own rather than the ``pddl`` package: the package builds
its Lark grammar on every start, about 0.2 s here, which alone is more than
pyperplan's whole run on small tasks (see ``toolwise bench plan``). The tests
check this reader against the ``pddl`` package on every domain we ship.
"""

from __future__ import annotations

import os

from toolwise.core.errors import DomainError
from toolwise.core.files import read_text
from toolwise.core.logic import (
    Atom,
    Condition,
    Const,
    Func,
    Var,
)
from toolwise.core.state import AbstractState
from toolwise.strips.domain import Checker, Domain, Problem, Signature
from toolwise.strips.model import OBJECT, ROOT, ActionModel, Parameter
from toolwise.strips.pddl_conditions import Reader, pddl_var
from toolwise.strips.sexpr import SExpr, SList, Symbol, read_sexpr

SUPPORTED_REQUIREMENTS = frozenset(
    {
        ":strips",
        ":typing",
        ":negative-preconditions",
        ":disjunctive-preconditions",
        ":existential-preconditions",
        ":equality",
        ":numeric-fluents",
        ":fluents",
    }
)


def load_domain(path: str | os.PathLike[str]) -> Domain:
    """Read a domain file; errors name the file and line."""
    return read_domain(_read_text(path), source=str(path))


def load_problem(path: str | os.PathLike[str], domain: Domain) -> Problem:
    """Read a problem file against ``domain``; errors name the file and line."""
    return read_problem(_read_text(path), domain, source=str(path))


def _read_text(path: str | os.PathLike[str]) -> str:
    return read_text(path, "PDDL file")


def read_domain(text: str, source: str = "<domain>") -> Domain:
    """Read a PDDL domain from ``text``."""
    return _DomainReader(source).read(read_sexpr(text, source))


def read_problem(text: str, domain: Domain, source: str = "<problem>") -> Problem:
    """Read a PDDL problem from ``text`` against ``domain``."""
    return _ProblemReader(source, domain).read(read_sexpr(text, source))


class _DomainReader(Reader):
    def read(self, top: SList) -> Domain:
        name, sections = self.sections(top, "domain")
        types: list[tuple[str, str]] = []
        constants: list[tuple[str, str]] = []
        predicates: list[Signature] = []
        functions: list[Signature] = []
        action_nodes: list[SList] = []
        for sec in sections:
            key = sec.head()
            if key == ":requirements":
                self.requirements(sec)
            elif key == ":types":
                types = [
                    (c, p) for c, p, _ in self.typed_list(sec.items[1:], ":types") if c != OBJECT
                ]
                if (ROOT, OBJECT) in types:  # the writer's stand-in for object
                    types = [(c, OBJECT if p == ROOT else p) for c, p in types if c != ROOT]
                    self.aliases = {ROOT: OBJECT}
            elif key == ":constants":
                constants = [(c, t) for c, t, _ in self.typed_list(sec.items[1:], ":constants")]
            elif key == ":predicates":
                predicates = [self.signature(n, ":predicates") for n in sec.items[1:]]
            elif key == ":functions":
                functions = self.functions(sec)
            elif key == ":action":
                action_nodes.append(sec)
            else:
                raise self.fail(sec, f"section {key} is not supported")
        declared = {c for c, _ in types}
        types += [(p, OBJECT) for _, p in types if p != OBJECT and p not in declared]
        types = list(dict.fromkeys(types))
        try:
            skeleton = Domain(
                name, tuple(types), tuple(constants), tuple(predicates), tuple(functions)
            )
        except DomainError as exc:
            raise DomainError(f"{self.source}: {exc.message}", source=self.source) from None
        self.checker = Checker(skeleton, {})
        actions = tuple(self.action(n) for n in action_nodes)
        try:
            return skeleton.with_actions(actions)
        except DomainError as exc:
            raise DomainError(f"{self.source}: {exc.message}", source=self.source) from None

    def requirements(self, sec: SList) -> None:
        for item in sec.items[1:]:
            req = self.symbol(item, "a requirement")
            if req not in SUPPORTED_REQUIREMENTS:
                raise self.fail(
                    item,
                    f"requirement {req} is not supported "
                    f"(supported: {' '.join(sorted(SUPPORTED_REQUIREMENTS))})",
                )

    def signature(self, node: SExpr, what: str) -> Signature:
        if not isinstance(node, SList) or not node.items:
            raise self.fail(node, f"expected (name ?arg - type ...) in {what}")
        name = self.symbol(node.items[0], f"a name in {what}")
        args = self.typed_list(node.items[1:], f"{what} {name}")
        for arg, _, n in args:
            if not arg.startswith("?"):
                raise self.fail(n, f"{what} {name}: argument {arg} must be a ?variable")
        return Signature(name, tuple(t for _, t, _ in args))

    def functions(self, sec: SList) -> list[Signature]:
        out: list[Signature] = []
        items = sec.items[1:]
        i = 0
        while i < len(items):
            node = items[i]
            if isinstance(node, Symbol) and node.text == "-":
                kind = items[i + 1] if i + 1 < len(items) else None
                if not isinstance(kind, Symbol) or kind.text != "number":
                    raise self.fail(node, "only numeric functions (- number) are supported")
                i += 2
                continue
            out.append(self.signature(node, ":functions"))
            i += 1
        return out

    def action(self, sec: SList) -> ActionModel:
        if len(sec.items) < 2:
            raise self.fail(sec, "an action needs a name")
        name = self.symbol(sec.items[1], "an action name")
        fields: dict[str, SExpr] = {}
        items = sec.items[2:]
        if len(items) % 2:
            raise self.fail(sec, f"action {name}: every :keyword needs a value")
        for key_node, value in zip(items[::2], items[1::2], strict=True):
            key = self.symbol(key_node, "a :keyword")
            if key not in {":parameters", ":precondition", ":effect"}:
                raise self.fail(key_node, f"action {name}: {key} is not supported")
            fields[key] = value
        params_node = fields.get(":parameters", SList((), sec.line))
        if not isinstance(params_node, SList):
            raise self.fail(params_node, f"action {name}: :parameters must be a list")
        params = []
        for pname, ptype, node in self.typed_list(params_node.items, f"action {name}"):
            if not pname.startswith("?"):
                raise self.fail(node, f"action {name}: parameter {pname} must be a ?variable")
            assert self.checker is not None
            self.checked(node, self.checker.check_type_name, ptype, f"action {name}")
            params.append(Parameter(pddl_var(pname), ptype))
        scope = {p.var: p.type for p in params}
        quantified: list[Parameter] = []
        pre = fields.get(":precondition")
        precondition = self.condition(pre, scope, quantified) if pre is not None else []
        add, delete = self.effect(fields.get(":effect"), scope, name)
        try:
            return ActionModel(
                name,
                tuple(params),
                tuple(precondition),
                tuple(add),
                tuple(delete),
                tuple(quantified),
            )
        except DomainError as exc:
            raise DomainError(
                f"{self.source}:{sec.line}: {exc.message}", source=self.source, line=sec.line
            ) from None

    def effect(
        self, node: SExpr | None, scope: dict[Var, str], name: str
    ) -> tuple[list[Atom], list[Atom]]:
        add: list[Atom] = []
        delete: list[Atom] = []
        if node is None:
            return add, delete
        parts = [node]
        while parts:
            part = parts.pop(0)
            if not isinstance(part, SList):
                raise self.fail(part, f"action {name}: expected an effect")
            head = part.head()
            if not part.items:
                continue
            if head == "and":
                parts = list(part.items[1:]) + parts
            elif head == "not":
                if len(part.items) != 2:
                    raise self.fail(part, "(not ...) takes one atom")
                delete.append(self.atom(part.items[1], scope))
            elif head in {
                "forall",
                "when",
                "increase",
                "decrease",
                "assign",
                "scale-up",
                "scale-down",
            }:
                raise self.fail(part, f"action {name}: ({head} ...) effects are not supported")
            else:
                add.append(self.atom(part, scope))
        return add, delete


class _ProblemReader(Reader):
    def __init__(self, source: str, domain: Domain) -> None:
        super().__init__(source)
        self.domain = domain
        if all(c != ROOT for c, _ in domain.types):
            self.aliases = {ROOT: OBJECT}

    def read(self, top: SList) -> Problem:
        name, sections = self.sections(top, "problem")
        objects: list[tuple[str, str]] = []
        init: list[Atom] = []
        values: dict[Func, int | float] = {}
        goal: list[Condition] = []
        seen: set[str] = set()
        for sec in sections:
            key = sec.head() or ""
            seen.add(key)
            if key == ":domain":
                dname = self.symbol(sec.items[1], "a domain name") if len(sec.items) == 2 else ""
                if dname != self.domain.name:
                    raise self.fail(
                        sec,
                        f"problem is for domain {dname!r}, but the domain is {self.domain.name!r}",
                    )
            elif key == ":requirements":
                continue
            elif key == ":objects":
                objects = [(o, t) for o, t, _ in self.typed_list(sec.items[1:], ":objects")]
                checker = Checker(self.domain, {})
                for _, typ, node in self.typed_list(sec.items[1:], ":objects"):
                    self.checked(node, checker.check_type_name, typ, ":objects")
                self.checked(sec, checker.check_objects, objects)
                self.checker = Checker(self.domain, dict(self.domain.constants) | dict(objects))
            elif key == ":init":
                self._ensure_checker(objects)
                for item in sec.items[1:]:
                    self.init_item(item, init, values)
            elif key == ":goal":
                self._ensure_checker(objects)
                if len(sec.items) != 2:
                    raise self.fail(sec, "(:goal ...) takes one condition")
                quantified: list[Parameter] = []
                goal = self.condition(sec.items[1], {}, quantified)
                if quantified:
                    raise self.fail(sec, "the goal must be ground: (exists ...) is not supported")
            elif key == ":metric":
                continue
            else:
                raise self.fail(sec, f"section {key} is not supported in a problem")
        for required in (":domain", ":goal"):
            if required not in seen:
                raise self.fail(top, f"the problem has no ({required} ...) section")
        try:
            return Problem(
                name, self.domain, tuple(objects), AbstractState(init, values), tuple(goal)
            )
        except DomainError as exc:
            raise DomainError(f"{self.source}: {exc.message}", source=self.source) from None

    def _ensure_checker(self, objects: list[tuple[str, str]]) -> None:
        if self.checker is None:
            self.checker = Checker(self.domain, dict(self.domain.constants) | dict(objects))

    def init_item(self, item: SExpr, init: list[Atom], values: dict[Func, int | float]) -> None:
        if isinstance(item, SList) and item.head() == "=":
            if len(item.items) != 3:
                raise self.fail(item, "(= (function ...) value) takes two arguments")
            func = self.fexp(item.items[1], {})
            value = self.fexp(item.items[2], {})
            if not isinstance(func, Func) or not isinstance(value, Const) or not value.is_number:
                raise self.fail(item, "expected (= (function obj ...) number) in :init")
            if func in values:
                raise self.fail(item, f"{func} is given a value twice")
            values[func] = value.value  # type: ignore[assignment]
            return
        if isinstance(item, SList) and item.head() == "not":
            raise self.fail(
                item, "negative facts are not needed in :init (what is not listed is false)"
            )
        init.append(self.atom(item, {}))
