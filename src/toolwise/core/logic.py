"""First-order vocabulary shared by the planner, the Observer and the Generaliser.

Terms are variables, constants (symbols or numbers) and numeric function terms
such as ``length(S)``. Atoms apply a predicate to variables and constants;
literals are atoms or their negations; comparisons relate two terms with
``>``, ``<``, ``>=``, ``<=`` or ``=``, the right one perhaps shifted by a
constant margin. Everything is a frozen value class (:mod:`toolwise.core.values`), so
values can be hashed, shared and put in sets.

The one text syntax for all of them lives in :mod:`toolwise.core.syntax`;
``str()`` of any value here prints it in that syntax.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator, Mapping, Sequence
from enum import Enum

from toolwise.core.names import Value as Value  # the type of a constant, used everywhere
from toolwise.core.names import format_value
from toolwise.core.values import frozen, frozen_hashed

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing (see core/values.py)
if TYPE_CHECKING:
    from toolwise.core.state import AbstractState


def finite_number(value: object) -> bool:
    """An int or float (not a bool) that a float holds finitely.

    Decoded JSON and TOML give ints of any size: one beyond what a float holds
    is not a usable number, and ``math.isfinite`` would raise on it.
    """
    if isinstance(value, bool) or not isinstance(value, int | float):
        return False
    try:
        return math.isfinite(float(value))
    except OverflowError:
        return False


@frozen
class Var:
    """A logic variable; its name starts with a capital letter or ``_``."""

    name: str

    def __str__(self) -> str:
        return self.name


@frozen
class Const:
    """A constant: an object name, a symbolic value or a number."""

    value: Value

    def __post_init__(self) -> None:
        if isinstance(self.value, bool) or not isinstance(self.value, str | int | float):
            raise TypeError(f"a constant is a str, int or float, not {self.value!r}")
        if isinstance(self.value, float) and not math.isfinite(self.value):
            raise ValueError(f"a numeric constant must be finite, not {self.value!r}")

    @property
    def is_number(self) -> bool:
        return not isinstance(self.value, str)

    def __str__(self) -> str:
        return format_value(self.value)


@frozen
class Func:
    """A numeric function term such as ``length(S)``: an object attribute.

    Function terms appear only inside comparisons; their values come from the
    numeric attributes of an :class:`~toolwise.core.state.AbstractState`.
    """

    name: str
    args: tuple[Var | Const, ...]

    def __str__(self) -> str:
        return f"{self.name}({','.join(str(a) for a in self.args)})"


Term = Var | Const | Func
SimpleTerm = Var | Const


@frozen_hashed
class Atom:
    """A predicate applied to variables and constants: ``in(reward,tube1)``."""

    predicate: str
    args: tuple[Var | Const, ...] = ()

    @property
    def arity(self) -> int:
        return len(self.args)

    @property
    def is_ground(self) -> bool:
        return all(isinstance(a, Const) for a in self.args)

    def variables(self) -> frozenset[Var]:
        return frozenset(a for a in self.args if isinstance(a, Var))

    def __str__(self) -> str:
        if not self.args:
            return self.predicate
        return f"{self.predicate}({','.join(str(a) for a in self.args)})"


@frozen
class Literal:
    """An atom, or its negation when ``positive`` is false."""

    atom: Atom
    positive: bool = True

    def negate(self) -> Literal:
        return Literal(self.atom, not self.positive)

    def variables(self) -> frozenset[Var]:
        return self.atom.variables()

    def __str__(self) -> str:
        return str(self.atom) if self.positive else f"not {self.atom}"


class CompOp(Enum):
    """The comparison operators of the text syntax and of PDDL 2.1."""

    GT = ">"
    LT = "<"
    GE = ">="
    LE = "<="
    EQ = "="
    NE = "!="

    def holds(self, left: float | str, right: float | str) -> bool:
        """Return whether ``left OP right``; symbols only compare with ``=``."""
        if self is CompOp.EQ:
            return left == right
        if self is CompOp.NE:
            return left != right
        if isinstance(left, str) or isinstance(right, str):
            return False
        if self is CompOp.GT:
            return left > right
        if self is CompOp.LT:
            return left < right
        if self is CompOp.GE:
            return left >= right
        return left <= right

    def flipped(self) -> CompOp:
        """Return the operator with its sides swapped (``a > b`` is ``b < a``)."""
        return _FLIPPED[self]

    def negated(self) -> CompOp:
        """Return the operator that holds exactly when this one does not."""
        return _NEGATED[self]


_FLIPPED = {
    CompOp.GT: CompOp.LT,
    CompOp.LT: CompOp.GT,
    CompOp.GE: CompOp.LE,
    CompOp.LE: CompOp.GE,
    CompOp.EQ: CompOp.EQ,
    CompOp.NE: CompOp.NE,
}

_NEGATED = {
    CompOp.GT: CompOp.LE,
    CompOp.LT: CompOp.GE,
    CompOp.GE: CompOp.LT,
    CompOp.LE: CompOp.GT,
    CompOp.EQ: CompOp.NE,
    CompOp.NE: CompOp.EQ,
}


@frozen
class Comparison:
    """A numeric (or, with ``=``, symbolic) relation between two terms.

    ``offset`` is a margin added to the right side: ``length(S) > length(T) +
    0.12`` is ``Comparison(GT, length(S), length(T), 0.12)``. It is how a
    learned precondition says "longer than the tube, by enough". ``factor``
    multiplies the right side first: ``length(T) > 2 * largest_size(B,B2) +
    0.29`` says "longer than two of the largest load side by side, by enough".
    """

    op: CompOp
    left: Term
    right: Term
    offset: float = 0.0
    factor: float = 1

    def __post_init__(self) -> None:
        for name, value in (("offset", self.offset), ("factor", self.factor)):
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise TypeError(f"a comparison's {name} is a number, not {value!r}")
            if not math.isfinite(value):
                raise ValueError(f"a comparison's {name} must be finite, not {value!r}")
        if self.factor <= 0:
            raise ValueError(f"a comparison's factor must be positive, not {self.factor!r}")

    def variables(self) -> frozenset[Var]:
        return term_variables(self.left) | term_variables(self.right)

    def holds_between(self, left: Value, right: Value) -> bool:
        """Whether ``left OP factor * right + offset`` for the two sides' values.

        A symbol on the right with a margin or a factor makes it false.
        """
        if self.offset or self.factor != 1:
            if isinstance(right, str):
                return False
            right = self.bound(right)
        return self.op.holds(left, right)

    def bound(self, right: float) -> float:
        """``factor * right + offset``: what the left side is compared with, given the
        right side's value, in decimal as the numbers are written (:func:`with_margin`)."""
        if self.factor != 1:
            right = with_margin(0.0, right, self.factor)
        return with_margin(right, self.offset) if self.offset else right

    def __str__(self) -> str:
        right = str(self.right)
        if self.factor != 1:
            right = f"{format_value(self.factor)} * {right}"
        text = f"{self.left} {self.op.value} {right}"
        if not self.offset:
            return text
        sign = "+" if self.offset > 0 else "-"
        return f"{text} {sign} {format_value(abs(self.offset))}"


Condition = Literal | Comparison


def with_margin(value: float, offset: float, factor: float = 1) -> float:
    """``value + offset * factor`` as the decimals they are written as add up.

    In floating point ``0.7 + 0.1`` is ``0.7999999999999999``, so a stick 0.8
    long would pass ``length(S) > length(T) + 0.1`` beside a 0.7 tube, where a
    validator or another planner reading the PDDL, which adds the decimals
    exactly, says it does not. The sum is taken in decimal instead.
    """
    from decimal import Decimal  # only where a margin is used: it is start-up time otherwise

    return float(Decimal(repr(value)) + Decimal(repr(offset)) * Decimal(repr(factor)))


@frozen
class Clause:
    """A definite clause ``head :- body``; an empty body makes it a fact."""

    head: Atom
    body: tuple[Condition, ...] = ()

    def variables(self) -> frozenset[Var]:
        out = set(self.head.variables())
        for cond in self.body:
            out |= cond.variables()
        return frozenset(out)

    def __str__(self) -> str:
        if not self.body:
            return str(self.head)
        return f"{self.head} :- {', '.join(str(c) for c in self.body)}"


def term_variables(term: Term) -> frozenset[Var]:
    """Return the variables that occur in ``term``."""
    if isinstance(term, Var):
        return frozenset((term,))
    if isinstance(term, Func):
        return frozenset(a for a in term.args if isinstance(a, Var))
    return frozenset()


class Substitution(Mapping[Var, "Var | Const"]):
    """An immutable mapping from variables to terms.

    ``bind`` returns a new substitution and leaves the old one unchanged, so
    a backtracking search can keep every branch's bindings without copying
    by hand.
    """

    __slots__ = ("_map",)

    def __init__(self, bindings: Mapping[Var, Var | Const] | None = None) -> None:
        self._map: dict[Var, Var | Const] = dict(bindings) if bindings else {}

    def __getitem__(self, key: Var) -> Var | Const:
        return self._map[key]

    def __contains__(self, key: object) -> bool:  # the dict's own: Mapping's goes through []
        return key in self._map

    def __iter__(self) -> Iterator[Var]:
        return iter(self._map)

    def __len__(self) -> int:
        return len(self._map)

    def __hash__(self) -> int:
        return hash(frozenset(self._map.items()))

    def __eq__(self, other: object) -> bool:
        if isinstance(other, Substitution):
            return self._map == other._map
        return NotImplemented

    def __repr__(self) -> str:
        inner = ", ".join(f"{k}={v}" for k, v in self._map.items())
        return f"Substitution({inner})"

    def bind(self, var: Var, term: Var | Const) -> Substitution:
        """Return this substitution extended with ``var -> term``."""
        new = Substitution()
        new._map = dict(self._map)
        new._map[var] = term
        return new

    def walk(self, term: Var | Const) -> Var | Const:
        """Follow variable-to-variable bindings to the term ``term`` stands for."""
        while isinstance(term, Var) and term in self._map:
            term = self._map[term]
        return term


EMPTY = Substitution()


def renamed(literals: Sequence[Literal], old: str, new: str) -> tuple[Literal, ...]:
    """``literals`` with the constant ``old`` replaced by ``new`` wherever it is an argument
    (the demonstrated tool's effects, said of another tool)."""

    def swap(arg: Var | Const) -> Var | Const:
        return Const(new) if isinstance(arg, Const) and str(arg.value) == old else arg

    return tuple(
        Literal(Atom(lit.atom.predicate, tuple(swap(a) for a in lit.atom.args)), lit.positive)
        for lit in literals
    )


def substitute_term(term: Term, theta: Mapping[Var, Var | Const]) -> Term:
    """Apply ``theta`` to one term."""
    if isinstance(term, Var):
        found: Var | Const = term
        while isinstance(found, Var) and found in theta:
            found = theta[found]
        return found
    if isinstance(term, Func):
        return Func(term.name, tuple(_sub_simple(a, theta) for a in term.args))
    return term


def _sub_simple(term: Var | Const, theta: Mapping[Var, Var | Const]) -> Var | Const:
    while isinstance(term, Var) and term in theta:
        term = theta[term]
    return term


def substitute_atom(atom: Atom, theta: Mapping[Var, Var | Const]) -> Atom:
    """Apply ``theta`` to every argument of ``atom``."""
    return Atom(atom.predicate, tuple(_sub_simple(a, theta) for a in atom.args))


def substitute(cond: Condition, theta: Mapping[Var, Var | Const]) -> Condition:
    """Apply ``theta`` to a literal or a comparison."""
    if isinstance(cond, Literal):
        return Literal(substitute_atom(cond.atom, theta), cond.positive)
    return Comparison(
        cond.op,
        substitute_term(cond.left, theta),
        substitute_term(cond.right, theta),
        cond.offset,
        cond.factor,
    )


def unify(a: Atom, b: Atom, theta: Substitution = EMPTY) -> Substitution | None:
    """Return the most general unifier of ``a`` and ``b`` extending ``theta``.

    Both atoms may contain variables. Returns ``None`` when they do not unify.
    """
    if a.predicate != b.predicate or len(a.args) != len(b.args):
        return None
    for x, y in zip(a.args, b.args, strict=True):
        x = theta.walk(x)
        y = theta.walk(y)
        if x == y:
            continue
        if isinstance(x, Var):
            theta = theta.bind(x, y)
        elif isinstance(y, Var):
            theta = theta.bind(y, x)
        else:
            return None
    return theta


def match_atom(pattern: Atom, ground: Atom, theta: Substitution = EMPTY) -> Substitution | None:
    """Return ``theta`` extended so that ``pattern`` becomes ``ground``, or ``None``."""
    if pattern.predicate != ground.predicate or len(pattern.args) != len(ground.args):
        return None
    for p, g in zip(pattern.args, ground.args, strict=True):
        p = theta.walk(p)
        if isinstance(p, Var):
            theta = theta.bind(p, g)
        elif p != g:
            return None
    return theta


def evaluate_term(term: Term, state: AbstractState) -> Value | None:
    """Return the value of a ground term in ``state``, or ``None`` if unknown."""
    if isinstance(term, Const):
        return term.value
    if isinstance(term, Func):
        return state.value(term)
    return None


def comparison_holds(comp: Comparison, state: AbstractState) -> bool:
    """Return whether a ground comparison holds; unknown values make it false."""
    left = evaluate_term(comp.left, state)
    right = evaluate_term(comp.right, state)
    if left is None or right is None:
        return False
    return comp.holds_between(left, right)


def condition_holds(cond: Condition, state: AbstractState) -> bool:
    """Return whether a ground literal or comparison holds in ``state``."""
    if isinstance(cond, Comparison):
        return comparison_holds(cond, state)
    return (cond.atom in state) == cond.positive


def match(
    conditions: Iterable[Condition],
    state: AbstractState,
    theta: Substitution = EMPTY,
) -> Iterator[Substitution]:
    """Yield every substitution under which all ``conditions`` hold in ``state``.

    Positive literals are joined against the state's atoms in the order given
    (put the most selective first). A negative literal holds when no atom of
    the state matches it; variables that occur only in negative literals are
    therefore read as "for no value". Comparisons are checked once their
    variables are bound; one whose variables are never bound is false.
    """
    conds = list(conditions)
    positives = [c for c in conds if isinstance(c, Literal) and c.positive]
    tests: list[Condition] = [c for c in conds if not (isinstance(c, Literal) and c.positive)]
    yield from _match(positives, tests, state, theta)


def _match(
    positives: list[Literal],
    tests: list[Condition],
    state: AbstractState,
    theta: Substitution,
) -> Iterator[Substitution]:
    if not positives:
        if all(_test_holds(t, state, theta) for t in tests):
            yield theta
        return
    first, rest = positives[0], positives[1:]
    pattern = substitute_atom(first.atom, theta)
    for fact in state.atoms_of(pattern.predicate):
        extended = match_atom(pattern, fact, theta)
        if extended is not None:
            yield from _match(rest, tests, state, extended)


def _test_holds(cond: Condition, state: AbstractState, theta: Substitution) -> bool:
    if isinstance(cond, Literal):
        pattern = substitute_atom(cond.atom, theta)
        if pattern.is_ground:
            return pattern not in state
        return not any(
            match_atom(pattern, f) is not None for f in state.atoms_of(pattern.predicate)
        )
    ground = substitute(cond, theta)
    assert isinstance(ground, Comparison)
    if ground.variables():
        return False
    return comparison_holds(ground, state)
