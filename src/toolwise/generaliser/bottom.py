"""The bottom clause: the most specific clause that covers one seed example.

Built as Progol builds it, in layers. The head ``target(E)`` binds the seed's
id. Each layer adds the seed's facts whose input arguments (``+``) are all
bound by earlier layers; their outputs (``-``) become new variables and their
constants (``#``) are copied. ``depth`` layers are made.

The literals fall in two groups:

* **generators** introduce variables: ``stick(E,S)`` binds an object,
  ``length(S,Ls)`` a number;
* **tests** only check: a fact with nothing new to bind (``colour(S,red)``),
  a comparison of two numbers of one kind that holds in the seed
  (``Ls > Lt``), a comparison of a number with a constant (``Ls > c``), or
  of two numbers of one kind with a margin (``Ls > Lt + c``). The constant
  of the last two is left open until the search places it (Aleph's lazy
  evaluation; see :mod:`toolwise.generaliser.coverage`). Numbers of two
  kinds the caller declared ``comparable`` are compared as numbers of one
  kind are, but only between two objects, the declared kind on the right,
  and their margins may also scale it by a small whole number, how many
  side by side (``Lt > 2 * Sg + c``, for each of ``FACTORS``). Such a
  margin only bounds the difference on the side the seed is on: how much
  longer a tray must be than its loads, never how much longer it may be.

Each test records its *support*, the generators that bind its variables. A
clause is a set of tests; its body is the tests with their supports, which is
how determinate literals come along with the test that needs them (Aleph's
look-ahead).
"""

from __future__ import annotations

import itertools
from collections.abc import Collection, Mapping, Sequence
from dataclasses import dataclass
from enum import Enum

from toolwise.core.logic import (
    Atom,
    Clause,
    Comparison,
    CompOp,
    Condition,
    Const,
    Literal,
    Value,
    Var,
)
from toolwise.generaliser.examples import Example
from toolwise.generaliser.modes import Mode

DEPTH = 3
# The multiples of a number of another, comparable, kind that a margin may weigh a
# number against (two loads side by side); numbers of one kind are compared as they are.
FACTORS = (1, 2, 3)


class TestKind(Enum):
    FACT = "fact"  # a fact with nothing new to bind: colour(S,red), touching(S,T)
    RELATION = "relation"  # two numbers of one kind: Ls > Lt
    THRESHOLD = "threshold"  # a number and a constant placed by the search: Ls > c
    MARGIN = "margin"  # two numbers of one kind and a margin placed by the search: Ls > Lt + c

    @property
    def placed(self) -> bool:
        """Whether the search places a constant for the test."""
        return self in (TestKind.THRESHOLD, TestKind.MARGIN)


@dataclass(frozen=True, slots=True)
class Generator:
    """A literal of the bottom clause that binds new variables."""

    index: int
    atom: Atom
    outputs: tuple[Var, ...]


@dataclass(frozen=True, slots=True)
class Test:
    """A literal of the bottom clause that only checks."""

    index: int
    kind: TestKind
    support: frozenset[int]
    atom: Atom | None = None  # FACT
    op: CompOp | None = None  # all but FACT
    left: Var | None = None
    right: Var | None = None  # RELATION and MARGIN
    factor: int = 1  # MARGIN: left OP factor * right + c


@dataclass(frozen=True, slots=True)
class Bottom:
    """The bottom clause of one seed example."""

    target: str
    head_var: Var
    seed: str
    generators: tuple[Generator, ...]
    tests: tuple[Test, ...]
    kind_of: dict[Var, str]  # numeric variables and their kinds
    value_in_seed: dict[Var, Value]

    def condition(
        self, index: int, constant: float | None = None, op: CompOp | None = None
    ) -> Condition:
        """Test ``index`` as a condition; a threshold or a margin needs its
        ``constant`` (and may take another ``op``, as a range does)."""
        test = self.tests[index]
        if test.kind is TestKind.FACT:
            assert test.atom is not None
            return Literal(test.atom)
        assert test.op is not None and test.left is not None
        if test.kind is TestKind.RELATION:
            assert test.right is not None
            return Comparison(test.op, test.left, test.right)
        assert constant is not None
        if test.kind is TestKind.MARGIN:
            assert test.right is not None
            return Comparison(op or test.op, test.left, test.right, constant, test.factor)
        return Comparison(op or test.op, test.left, Const(constant))

    def clause(self, conditions: Sequence[tuple[int, Condition]]) -> Clause:
        """The clause of ``(test index, condition)`` pairs: each condition after the
        generators its test needs that are not in the body yet."""
        body: list[Condition] = []
        emitted: set[int] = set()
        for index, cond in conditions:
            support = self.tests[index].support
            body.extend(Literal(self.generators[g].atom) for g in sorted(support - emitted))
            emitted |= support
            body.append(cond)
        return Clause(Atom(self.target, (self.head_var,)), tuple(body))


def bottom_clause(
    seed: Example,
    modes: dict[str, Mode],
    target: str,
    depth: int = DEPTH,
    comparable: Mapping[str, Collection[str]] | None = None,
) -> Bottom:
    """Return the bottom clause of ``seed``; ``comparable`` maps a numeric kind to the
    other kinds its numbers may be compared with (on the right)."""
    head = Var("E")
    var_of: dict[Value, Var] = {seed.id: head}
    value_of: dict[Var, Value] = {head: seed.id}
    kind_of: dict[Var, str] = {}
    owner_of: dict[Var, Var] = {}  # each number's object
    names = {"E"}
    generators: list[Generator] = []
    facts_as_tests: list[Atom] = []
    introducer: dict[Var, int] = {}
    needs: dict[int, frozenset[Var]] = {}
    used: set[int] = set()
    for _ in range(depth):
        bound = set(var_of)
        layer: list[tuple[int, str, tuple[Value, ...]]] = []
        for i, (pred, args) in enumerate(seed.facts):
            mode = modes.get(pred)
            if i in used or mode is None or len(mode.args) != len(args):
                continue
            if all(a in bound for m, a in zip(mode.args, args, strict=True) if m.io == "+"):
                layer.append((i, pred, args))
        if not layer:
            break
        for i, pred, args in layer:
            used.add(i)
            mode = modes[pred]
            terms: list[Var | Const] = []
            new: list[Var] = []
            inputs: set[Var] = set()
            for m, a in zip(mode.args, args, strict=True):
                if m.io == "#":
                    terms.append(Const(a))
                elif m.io == "+" or (m.type != "number" and a in var_of):
                    terms.append(var_of[a])
                    inputs.add(var_of[a])
                else:
                    owner = terms[0] if terms and isinstance(terms[0], Var) else head
                    v = _fresh(names, _name_for(pred, m.type, owner))
                    if m.type == "number":
                        kind_of[v] = m.kind
                        owner_of[v] = owner
                    else:
                        var_of[a] = v
                    value_of[v] = a
                    terms.append(v)
                    new.append(v)
            atom = Atom(pred, tuple(terms))
            if new:
                index = len(generators)
                generators.append(Generator(index, atom, tuple(new)))
                needs[index] = frozenset(inputs)
                for v in new:
                    introducer[v] = index
            else:
                facts_as_tests.append(atom)

    def support(variables: frozenset[Var]) -> frozenset[int]:
        out: set[int] = set()
        todo = [v for v in variables if v in introducer]
        while todo:
            g = introducer[todo.pop()]
            if g not in out:
                out.add(g)
                todo.extend(v for v in needs[g] if v in introducer)
        return frozenset(out)

    tests: list[Test] = []
    for atom in facts_as_tests:
        tests.append(Test(len(tests), TestKind.FACT, support(atom.variables()), atom=atom))
    numeric = [v for g in generators for v in g.outputs if v in kind_of]
    pairs = _pairs(numeric, kind_of, comparable or {}, owner_of)

    def compare(kind: TestKind, op: CompOp, u: Var, w: Var, factor: int = 1) -> None:
        where = support(frozenset((u, w)))
        tests.append(Test(len(tests), kind, where, op=op, left=u, right=w, factor=factor))

    # All relations first, then all margins: test order is the search's tie-break.
    for u, w in pairs:
        x, y = value_of[u], value_of[w]
        assert isinstance(x, int | float) and isinstance(y, int | float)
        ops = (
            [CompOp.GT, CompOp.GE]
            if x > y
            else [CompOp.LT, CompOp.LE]
            if x < y
            else [CompOp.GE, CompOp.LE]
        )
        for op in ops:
            compare(TestKind.RELATION, op, u, w)
    for factor in FACTORS:
        for u, w in pairs:
            if kind_of[u] != kind_of[w]:
                # Two comparable kinds: the question is how much the one exceeds the other
                # (or falls short of it), as in the seed; not a bound the other way.
                x, y = value_of[u], value_of[w]
                assert isinstance(x, int | float) and isinstance(y, int | float)
                op = CompOp.GT if x > factor * y else CompOp.LT
                compare(TestKind.MARGIN, op, u, w, factor)
            elif factor == 1:
                for op in (CompOp.GT, CompOp.LT):
                    compare(TestKind.MARGIN, op, u, w)
    for n in numeric:
        for op in (CompOp.GT, CompOp.LT):
            tests.append(
                Test(len(tests), TestKind.THRESHOLD, support(frozenset((n,))), op=op, left=n)
            )
    return Bottom(target, head, seed.id, tuple(generators), tuple(tests), kind_of, value_of)


def _pairs(
    numeric: Sequence[Var],
    kind_of: Mapping[Var, str],
    comparable: Mapping[str, Collection[str]],
    owner_of: Mapping[Var, Var],
) -> list[tuple[Var, Var]]:
    """The pairs of numbers compared: of one kind, in the order they were bound, or of
    two comparable kinds, the declared one on the right, of two different objects
    (how a hook's tip fits the tube, not how it compares with its own handle)."""
    out = []
    for u, w in itertools.combinations(numeric, 2):
        if kind_of[u] == kind_of[w]:
            out.append((u, w))
        elif owner_of.get(u) == owner_of.get(w):
            continue
        elif kind_of[w] in comparable.get(kind_of[u], ()):
            out.append((u, w))
        elif kind_of[u] in comparable.get(kind_of[w], ()):
            out.append((w, u))
    return out


def _name_for(pred: str, typ: str, owner: Var) -> str:
    """``S`` for the object of ``stick(E,S)``; ``Ls`` for ``length(S,Ls)``."""
    letter = (pred[:1] or "X").upper()
    if not letter.isalpha():
        letter = "X"
    if typ == "number":
        return letter + owner.name.lower()
    return letter


def _fresh(names: set[str], base: str) -> Var:
    name, k = base, 2
    while name in names:
        name, k = f"{base}{k}", k + 1
    names.add(name)
    return Var(name)
