"""The one text syntax of toolwise, used in every file and every output.

Examples::

    holding(robot,stick1)          an atom
    not in(reward,tube1)           a negated atom
    Ls > Lt                        a comparison between variables
    length(S) > length(T)          a comparison between attribute terms
    Ls > Lt + 0.12                 a comparison with a margin
    Lt > 2 * Sb + 0.29             and with a factor
    useful(E) :- stick(E,S), length(S,Ls), Ls > 0.3     a clause

Names that start with a lower-case letter are constants (hyphens allowed, as
in PDDL: ``push-from-tube``); names that start with a capital letter or ``_``
are variables. Numbers are written as Python writes them, so an ``int`` stays
an ``int`` and a ``float`` comes back bit for bit. A constant that is not a
plain name (``"Red box"``, ``"not"``) is written in double quotes with JSON
escapes. ``str()`` of any logic value prints it in this syntax, and the
functions here read it back.
"""

from __future__ import annotations

import json
import re

from toolwise.core.errors import ParseError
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
from toolwise.core.names import KEYWORDS
from toolwise.core.names import format_value as format_value  # the writer, beside the readers
from toolwise.core.values import frozen

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing (see core/values.py)
if TYPE_CHECKING:
    from typing import NoReturn


_TOKEN_RE = re.compile(
    r"""
    (?P<ws>\s+)
  | (?P<string>"(?:[^"\\]|\\.)*")
  | (?P<number>[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?(?![A-Za-z_]))
  | (?P<var>[A-Z_][A-Za-z0-9_]*)
  | (?P<name>[a-z][A-Za-z0-9_]*(?:-[A-Za-z0-9_]+)*)
  | (?P<neck>:-)
  | (?P<op>>=|<=|!=|>|<|=)
  | (?P<sign>[-+])
  | (?P<punct>[(),*])
    """,
    re.VERBOSE,
)


@frozen
class _Token:
    kind: str
    text: str
    column: int


class _Reader:
    """A recursive-descent reader over the tokens of one piece of text."""

    def __init__(self, text: str, source: str | None, line: int | None) -> None:
        self.text = text
        self.source = source
        self.line = line
        self.tokens = self._tokenize(text)
        self.pos = 0

    def _tokenize(self, text: str) -> list[_Token]:
        tokens: list[_Token] = []
        i = 0
        while i < len(text):
            m = _TOKEN_RE.match(text, i)
            if m is None:
                self.fail(f"unexpected character {text[i]!r}", i)
            assert m.lastgroup is not None
            if m.lastgroup != "ws":
                tokens.append(_Token(m.lastgroup, m.group(), i))
            i = m.end()
        return tokens

    def fail(self, message: str, column: int | None = None) -> NoReturn:
        if column is None:
            column = self.tokens[self.pos].column if self.pos < len(self.tokens) else len(self.text)
        raise ParseError(
            f"{message} at column {column + 1} of {self.text!r}",
            source=self.source,
            line=self.line,
            column=column + 1,
        )

    def peek(self, offset: int = 0) -> _Token | None:
        i = self.pos + offset
        return self.tokens[i] if i < len(self.tokens) else None

    def take(self, kind: str, text: str | None = None) -> _Token:
        tok = self.peek()
        if tok is None or tok.kind != kind or (text is not None and tok.text != text):
            wanted = repr(text) if text is not None else kind
            found = "end of text" if tok is None else repr(tok.text)
            self.fail(f"expected {wanted}, found {found}")
        self.pos += 1
        assert tok is not None
        return tok

    def at(self, kind: str, text: str | None = None) -> bool:
        tok = self.peek()
        return tok is not None and tok.kind == kind and (text is None or tok.text == text)

    def done(self) -> None:
        tok = self.peek()
        if tok is not None:
            self.fail(f"unexpected {tok.text!r}")

    # -- grammar ---------------------------------------------------------

    def simple_term(self) -> Var | Const:
        tok = self.peek()
        if tok is None:
            self.fail("expected a term, found end of text")
        assert tok is not None
        self.pos += 1
        if tok.kind == "var":
            return Var(tok.text)
        if tok.kind == "name":
            return Const(tok.text)
        if tok.kind == "number":
            return Const(_number(tok.text))
        if tok.kind == "string":
            return Const(json.loads(tok.text))
        self.pos -= 1
        self.fail(f"expected a term, found {tok.text!r}")
        raise AssertionError("unreachable")

    def args(self) -> tuple[Var | Const, ...]:
        self.take("punct", "(")
        out = [self.simple_term()]
        while self.at("punct", ","):
            self.pos += 1
            out.append(self.simple_term())
        self.take("punct", ")")
        return tuple(out)

    def term(self) -> Term:
        if self.at("name") and (nxt := self.peek(1)) is not None and nxt.text == "(":
            name = self.take("name").text
            return Func(name, self.args())
        return self.simple_term()

    def atom(self) -> Atom:
        tok = self.peek()
        if tok is None or tok.kind != "name" or tok.text in KEYWORDS:
            self.fail("expected a predicate name")
        name = self.take("name").text
        if self.at("punct", "("):
            return Atom(name, self.args())
        return Atom(name, ())

    def condition(self) -> Condition:
        if self.at("name", "not"):
            self.pos += 1
            return Literal(self.atom(), positive=False)
        start = self.pos
        left = self.term()
        if self.at("op"):
            op = CompOp(self.take("op").text)
            factor: int | float = 1
            if self.at("number") and (nxt := self.peek(1)) is not None and nxt.text == "*":
                factor = _number(self.take("number").text)
                self.pos += 1
                if factor <= 0:
                    self.pos -= 2
                    self.fail(f"a comparison's factor must be positive, not {factor}")
            right = self.term()
            return Comparison(op, left, right, self.offset(), factor)
        self.pos = start
        return Literal(self.atom(), positive=True)

    def offset(self) -> float:
        """The margin after a comparison's right side: ``+ 0.12``, ``- 0.02`` or none."""
        if self.at("sign"):
            sign = -1.0 if self.take("sign").text == "-" else 1.0
            return sign * float(_number(self.take("number").text))
        tok = self.peek()
        if tok is not None and tok.kind == "number" and tok.text[0] in "+-":
            self.pos += 1
            return float(_number(tok.text))
        return 0.0

    def conditions(self) -> tuple[Condition, ...]:
        if self.peek() is None:
            return ()
        out = [self.condition()]
        while self.at("punct", ","):
            self.pos += 1
            out.append(self.condition())
        return tuple(out)

    def clause(self) -> Clause:
        head = self.atom()
        if self.at("neck"):
            self.pos += 1
            return Clause(head, self.conditions())
        return Clause(head, ())


def _number(text: str) -> int | float:
    if re.fullmatch(r"[-+]?\d+", text):
        return int(text)
    return float(text)


def _read(text: str, source: str | None, line: int | None) -> _Reader:
    return _Reader(text, source, line)


def parse_term(text: str, *, source: str | None = None, line: int | None = None) -> Term:
    """Read one term: ``X``, ``stick1``, ``0.43``, ``"Red box"`` or ``length(S)``."""
    r = _read(text, source, line)
    out = r.term()
    r.done()
    return out


def parse_atom(text: str, *, source: str | None = None, line: int | None = None) -> Atom:
    """Read one atom such as ``holding(robot,stick1)``."""
    r = _read(text, source, line)
    out = r.atom()
    r.done()
    return out


def parse_ground_atom(text: str, *, source: str | None = None, line: int | None = None) -> Atom:
    """Read one atom and insist that it has no variables."""
    atom = parse_atom(text, source=source, line=line)
    if not atom.is_ground:
        names = ", ".join(sorted(v.name for v in atom.variables()))
        raise ParseError(
            f"{text!r} must be ground but has variables {names}", source=source, line=line
        )
    return atom


def parse_condition(text: str, *, source: str | None = None, line: int | None = None) -> Condition:
    """Read one literal or comparison."""
    r = _read(text, source, line)
    out = r.condition()
    r.done()
    return out


def parse_literal(text: str, *, source: str | None = None, line: int | None = None) -> Literal:
    """Read one literal: an atom, or ``not`` and an atom."""
    cond = parse_condition(text, source=source, line=line)
    if not isinstance(cond, Literal):
        raise ParseError(f"expected a literal, found comparison {text!r}", source=source, line=line)
    return cond


def parse_conditions(
    text: str, *, source: str | None = None, line: int | None = None
) -> tuple[Condition, ...]:
    """Read a comma-separated conjunction of literals and comparisons."""
    r = _read(text, source, line)
    out = r.conditions()
    r.done()
    return out


def parse_clause(text: str, *, source: str | None = None, line: int | None = None) -> Clause:
    """Read a clause ``head :- body`` (or a bare fact)."""
    r = _read(text.strip().removesuffix("."), source, line)
    out = r.clause()
    r.done()
    return out


def format_conditions(conditions: tuple[Condition, ...] | list[Condition]) -> str:
    """Write a conjunction in the text syntax."""
    return ", ".join(str(c) for c in conditions)
