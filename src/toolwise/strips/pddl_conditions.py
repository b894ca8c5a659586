"""What the PDDL domain and problem readers share: names, typed lists, conditions.

A condition is read into a flat conjunction of literals and comparisons (see
:mod:`toolwise.strips.pddl_read` for the fragment). A comparison's right side
may add a constant margin, ``(> (length ?s) (+ (length ?t) 0.1))``, the one
arithmetic a learned precondition needs; any other arithmetic is refused.
"""

from __future__ import annotations

from toolwise.core.errors import DomainError, ParseError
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
)
from toolwise.strips.domain import Checker, union_type
from toolwise.strips.model import OBJECT, Parameter
from toolwise.strips.sexpr import SExpr, SList, Symbol

_COMPARISONS = {">": CompOp.GT, "<": CompOp.LT, ">=": CompOp.GE, "<=": CompOp.LE, "=": CompOp.EQ}


def pddl_var(text: str) -> Var:
    """Return the logic variable for a PDDL variable such as ``?stick-1``."""
    name = text[1:].replace("-", "_")
    if not name or not (name[0].isalpha() or name[0] == "_"):
        name = "V" + name
    return Var(name[0].upper() + name[1:])


class Reader:
    """What the domain and problem readers share: errors, typed lists, conditions."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.checker: Checker | None = None
        # Type names read as others: ROOT as object, once the domain declares it.
        self.aliases: dict[str, str] = {}

    def fail(self, node: SExpr | None, message: str) -> ParseError:
        return ParseError(message, source=self.source, line=node.line if node else None)

    def checked(self, node: SExpr, check: object, *args: object) -> None:
        """Run a :class:`Checker` method, moving its message to ``node``'s line."""
        try:
            check(*args)  # type: ignore[operator]
        except DomainError as exc:
            raise DomainError(
                f"{self.source}:{node.line}: {exc.message}", source=self.source, line=node.line
            ) from None

    def sections(self, top: SList, kind: str) -> tuple[str, list[SList]]:
        if top.head() != "define" or len(top.items) < 2:
            raise self.fail(top, f"expected (define ({kind} NAME) ...)")
        header = top.items[1]
        if not isinstance(header, SList) or header.head() != kind or len(header.items) != 2:
            raise self.fail(header, f"expected ({kind} NAME) after define")
        name = self.symbol(header.items[1], f"{kind} name")
        out: list[SList] = []
        for item in top.items[2:]:
            if not isinstance(item, SList) or not (item.head() or "").startswith(":"):
                raise self.fail(item, f"expected a (:section ...) in the {kind}")
            out.append(item)
        return name, out

    def symbol(self, node: SExpr, what: str) -> str:
        if not isinstance(node, Symbol):
            raise self.fail(node, f"expected {what}, found a list")
        return node.text

    def typed_list(self, items: tuple[SExpr, ...], what: str) -> list[tuple[str, str, SExpr]]:
        """Read ``a b - t c`` into ``[(a, t), (b, t), (c, object)]``, with nodes."""
        out: list[tuple[str, str, SExpr]] = []
        pending: list[Symbol] = []
        i = 0
        while i < len(items):
            node = items[i]
            if isinstance(node, Symbol) and node.text == "-":
                if i + 1 >= len(items):
                    raise self.fail(node, f"'-' without a type in {what}")
                typ = items[i + 1]
                name = (
                    self.either(typ, what)
                    if isinstance(typ, SList)
                    else self.aliases.get(typ.text, typ.text)
                )
                if not pending:
                    raise self.fail(node, f"'- {name}' with nothing before it in {what}")
                out.extend((p.text, name, p) for p in pending)
                pending = []
                i += 2
                continue
            if isinstance(node, SList):
                raise self.fail(node, f"unexpected list in {what}")
            pending.append(node)
            i += 1
        out.extend((p.text, OBJECT, p) for p in pending)
        return out

    def either(self, node: SList, what: str) -> str:
        """Read ``(either a b ...)``, a union of declared types (:func:`union_type`)."""
        if node.head() != "either" or len(node.items) < 2:
            raise self.fail(node, f"expected a type or (either TYPE ...) in {what}")
        if what in (":types", ":objects", ":constants"):
            raise self.fail(node, f"(either ...) types an argument, not a name in {what}")
        members = (self.symbol(t, f"a type in {what}") for t in node.items[1:])
        return union_type(self.aliases.get(m, m) for m in members)

    def term(self, node: SExpr, scope: dict[Var, str]) -> Var | Const:
        text = self.symbol(node, "a term")
        if text.startswith("?"):
            var = pddl_var(text)
            if var not in scope:
                raise DomainError(
                    f"{self.source}:{node.line}: variable {text} is not declared",
                    source=self.source,
                    line=node.line,
                )
            return var
        return Const(text)

    def atom(self, node: SExpr, scope: dict[Var, str]) -> Atom:
        if not isinstance(node, SList) or not node.items:
            raise self.fail(node, "expected an atom (predicate arg ...)")
        pred = self.symbol(node.items[0], "a predicate name")
        atom = Atom(pred, tuple(self.term(a, scope) for a in node.items[1:]))
        if self.checker is not None:
            self.checker.scope = scope
            self.checked(node, self.checker.check_atom, atom, "this expression")
        return atom

    def fexp(self, node: SExpr, scope: dict[Var, str]) -> Term:
        if isinstance(node, Symbol):
            try:
                return Const(
                    float(node.text) if "." in node.text or "e" in node.text else int(node.text)
                )
            except ValueError:
                return self.term(node, scope)
        if not node.items:
            raise self.fail(node, "empty numeric expression")
        name = self.symbol(node.items[0], "a function name")
        if name in {"+", "-", "*", "/"}:
            raise self.fail(
                node,
                f"arithmetic ({name} ...) is not supported here; a comparison may add a "
                "margin, as in (> (length ?s) (+ (length ?t) 0.1)), and scale its right "
                "side, as in (> (length ?t) (+ (* 2 (size ?b)) 0.29))",
            )
        func = Func(name, tuple(self.term(a, scope) for a in node.items[1:]))
        if self.checker is not None:
            self.checker.scope = scope
            self.checked(node, self.checker.check_function, func, "this expression")
        return func

    def condition(
        self, node: SExpr, scope: dict[Var, str], quantified: list[Parameter]
    ) -> list[Condition]:
        """Read a goal description into a flat conjunction."""
        if not isinstance(node, SList):
            raise self.fail(node, "expected a condition")
        head = node.head()
        if not node.items:
            return []
        if head == "and":
            out: list[Condition] = []
            for item in node.items[1:]:
                out.extend(self.condition(item, scope, quantified))
            return out
        if head in _COMPARISONS:
            return [self.comparison(node, scope)]
        if head == "not":
            return [self.negation(node, scope, quantified)]
        if head in {"or", "imply", "forall", "exists", "when"}:
            raise self.fail(node, f"({head} ...) is not supported in a precondition or goal")
        return [Literal(self.atom(node, scope))]

    def comparison(self, node: SList, scope: dict[Var, str]) -> Comparison:
        """A comparison of two sums, each at most one term, maybe scaled, and numbers:
        ``(> (length ?s) (+ (length ?t) 0.1))``, or as another tool rewrites it,
        ``(< (+ 0.1 (length ?t)) (length ?s))``. It is kept as ``left OP factor *
        right + offset``, so only the side that is not kept on the left may be
        scaled."""
        if len(node.items) != 3:
            raise self.fail(node, f"({node.head()} ...) takes two arguments")
        op = _COMPARISONS[node.head() or ""]
        (left, k, a), (right, m, b) = (self.linear(n, scope) for n in node.items[1:])
        if left is None and right is None:
            raise self.fail(node, "a comparison of two numbers says nothing about a state")
        if left is None or (k != 1 and right is not None and m == 1):
            # a OP m * right + b is right FLIPPED a - b (and so, scaled on the left)
            op, left, k, a, right, m, b = op.flipped(), right, m, b, left, k, a
        assert left is not None
        if k != 1:
            raise self.fail(node, "only one side of a comparison may be scaled, and not alone")
        if right is None:  # left + a OP b: a threshold
            return Comparison(op, left, Const(b - a), 0.0)
        return Comparison(op, left, right, float(b - a), m)

    def linear(
        self, node: SExpr, scope: dict[Var, str]
    ) -> tuple[Term | None, int | float, int | float]:
        """An expression as one term (None if there is none) times a factor, plus a
        number: a number, ``(- number)``, a function or object, ``(+ x y)`` and ``(-
        x y)`` of those, with at most one term that is not a number, and none
        subtracted, and ``(* k x)`` of a positive number and one of those."""
        if not (isinstance(node, SList) and node.head() in {"+", "-", "*"}):
            term = self.fexp(node, scope)
            if isinstance(term, Const) and term.is_number:
                assert not isinstance(term.value, str)
                return None, 1, term.value
            return term, 1, 0
        head, args = node.head(), node.items[1:]
        if head == "-" and len(args) == 1:
            inner, _, value = self.linear(args[0], scope)
            if inner is not None:
                raise self.fail(node, "(- x) negates a number here, not an expression")
            return None, 1, -value
        if len(args) != 2:
            raise self.fail(node, f"({head} ...) takes two expressions")
        (x, k, a), (y, m, b) = (self.linear(n, scope) for n in args)
        if head == "*":
            if x is not None and y is not None:
                raise self.fail(node, "(* x y) scales by a number here: one side must be one")
            (scaled, factor, number), scale = ((x, k, a), b) if y is None else ((y, m, b), a)
            if scale <= 0:
                raise self.fail(node, "(* k x) scales by a positive number here")
            return scaled, (factor * scale if scaled is not None else 1), number * scale
        if head == "-":
            if y is not None:
                raise self.fail(node, "(- x y) subtracts a number here, not an expression")
            return x, k, a - b
        if x is not None and y is not None:
            raise self.fail(node, "(+ x y) adds a number here: one side must be a number")
        return (x, k, a + b) if x is not None else (y, m, a + b)

    def negation(
        self, node: SList, scope: dict[Var, str], quantified: list[Parameter]
    ) -> Condition:
        if len(node.items) != 2 or not isinstance(node.items[1], SList):
            raise self.fail(node, "(not ...) takes one condition")
        inner = node.items[1]
        if inner.head() in _COMPARISONS:
            comp = self.comparison(inner, scope)
            return Comparison(comp.op.negated(), comp.left, comp.right, comp.offset, comp.factor)
        if inner.head() == "exists":
            if len(inner.items) != 3 or not isinstance(inner.items[1], SList):
                raise self.fail(inner, "expected (exists (?v - type ...) (atom ...))")
            params = [
                Parameter(pddl_var(n), t)
                for n, t, _ in self.typed_list(inner.items[1].items, "exists")
            ]
            body = inner.items[2]
            if not isinstance(body, SList) or body.head() in {"and", "or", "not", "exists"}:
                raise self.fail(body, "(not (exists ...)) must wrap a single atom")
            for p in params:
                if p.var in scope:
                    raise self.fail(inner, f"exists variable {p.var} shadows another")
            inner_scope = dict(scope) | {p.var: p.type for p in params}
            atom = self.atom(body, inner_scope)
            used = atom.variables()
            quantified.extend(p for p in params if p.var in used)
            return Literal(atom, positive=False)
        if inner.head() in {"and", "or", "not", "forall", "imply"}:
            raise self.fail(inner, f"(not ({inner.head()} ...)) is not supported")
        return Literal(self.atom(inner, scope), positive=False)
