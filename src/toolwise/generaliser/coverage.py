"""Which examples a clause covers, computed for many clauses at once.

The search asks the same question thousands of times: of the examples, which
does this clause cover? Every clause it tries is a set of the bottom clause's
tests, so the generators can be matched against each example once. The
result is a table with one row per way of binding the generators in one
example. A generator that finds no fact in an example leaves its variables
unbound in that row and marks itself unmatched; a clause covers an example
when some row has all of the clause's generators matched and all of its
tests true. Every test then becomes a boolean column, and coverage is a few
array operations.

Thresholds (``Ls > c``) are placed lazily, as Aleph does: given the rows a
clause keeps, the best value of the variable in each example is known, and
the threshold goes halfway across the gap that best separates the active
positives from the negatives, never excluding the seed. Margins (``Ls > Lt +
c``) are placed the same way on the difference ``Ls - Lt``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from toolwise.core.errors import InputError
from toolwise.core.logic import CompOp, Const, Value, Var
from toolwise.generaliser.bottom import Bottom, TestKind
from toolwise.generaliser.examples import Example

MAX_ROWS = 20_000  # bindings of one example before it is called too ambiguous

Bool = npt.NDArray[np.bool_]


@dataclass
class Table:
    """The bindings of a bottom clause's generators in every example."""

    bottom: Bottom
    example_of_row: npt.NDArray[np.intp]
    matched: Bool  # rows x generators
    numbers: dict[Var, npt.NDArray[np.float64]]  # NaN where unbound
    facts: dict[int, Bool]  # FACT test index -> holds in the row
    n_examples: int

    def rows_for(self, generators: frozenset[int]) -> Bool:
        """Rows in which all of ``generators`` matched."""
        if not generators:
            return np.ones(len(self.example_of_row), dtype=bool)
        rows: Bool = np.all(self.matched[:, sorted(generators)], axis=1)
        return rows

    def test_rows(
        self, index: int, threshold: float | None = None, op: CompOp | None = None
    ) -> Bool:
        """Rows in which test ``index`` holds (a threshold test needs its constant, and
        may take another ``op``, as the ends of a range do)."""
        test = self.bottom.tests[index]
        if test.kind is TestKind.FACT:
            return self.facts[index]
        assert test.op is not None and test.left is not None
        left = self.numbers[test.left]
        if test.kind is TestKind.RELATION:
            assert test.right is not None
            right = self.numbers[test.right]
        elif test.kind is TestKind.MARGIN:
            assert test.right is not None and threshold is not None
            right = test.factor * self.numbers[test.right] + threshold
        else:
            assert threshold is not None
            right = np.full_like(left, threshold)
        with np.errstate(invalid="ignore"):
            return _compare(op or test.op, left, right)

    def placed_values(self, index: int) -> npt.NDArray[np.float64]:
        """What the constant of threshold or margin test ``index`` is compared with,
        row by row: the number (``Ls`` of ``Ls > c``) or the difference (``Ls - Lt``
        of ``Ls > Lt + c``, ``Lt - 2 Sb`` of ``Lt > 2 * Sb + c``)."""
        test = self.bottom.tests[index]
        assert test.left is not None
        if test.kind is TestKind.MARGIN:
            assert test.right is not None
            return self.numbers[test.left] - test.factor * self.numbers[test.right]
        return self.numbers[test.left]

    def covered(self, rows: Bool) -> Bool:
        """Examples with at least one of ``rows``."""
        out = np.zeros(self.n_examples, dtype=bool)
        out[self.example_of_row[rows]] = True
        return out


def build_table(bottom: Bottom, examples: Sequence[Example]) -> Table:
    """Match the generators of ``bottom`` against every example."""
    gens = bottom.generators
    all_rows: list[dict[Var, Value | None]] = []
    all_matched: list[list[bool]] = []
    owner: list[int] = []
    fact_sets: list[frozenset[tuple[str, tuple[Value, ...]]]] = []
    for k, example in enumerate(examples):
        by_pred: dict[str, list[tuple[Value, ...]]] = {}
        for pred, args in example.facts:
            by_pred.setdefault(pred, []).append(args)
        fact_sets.append(frozenset(example.facts))
        rows: list[tuple[dict[Var, Value | None], list[bool]]] = [
            ({bottom.head_var: example.id}, [])
        ]
        for g in gens:
            grown: list[tuple[dict[Var, Value | None], list[bool]]] = []
            for binding, flags in rows:
                matches = _matches(
                    g.atom.args, g.outputs, binding, by_pred.get(g.atom.predicate, ())
                )
                if not matches:
                    unbound = dict(binding)
                    unbound.update(dict.fromkeys(g.outputs))
                    grown.append((unbound, [*flags, False]))
                for extra in matches:
                    bound = dict(binding)
                    bound.update(extra)
                    grown.append((bound, [*flags, True]))
            rows = grown
            if len(rows) > MAX_ROWS:
                raise InputError(
                    f"example {example.id}: more than {MAX_ROWS} ways to bind the bottom "
                    f"clause of {bottom.seed}; its facts are too ambiguous for the learner"
                )
        for binding, flags in rows:
            all_rows.append(binding)
            all_matched.append(flags)
            owner.append(k)
    example_of_row = np.asarray(owner, dtype=np.intp)
    matched = np.asarray(all_matched, dtype=bool).reshape(len(all_rows), len(gens))
    numbers = {
        v: np.asarray([_number(r.get(v)) for r in all_rows], dtype=np.float64)
        for v in bottom.kind_of
    }
    facts: dict[int, Bool] = {}
    for test in bottom.tests:
        if test.kind is TestKind.FACT:
            assert test.atom is not None
            holds = []
            for r, k in zip(all_rows, owner, strict=True):
                ground = [a.value if isinstance(a, Const) else r.get(a) for a in test.atom.args]
                ok = None not in ground and (test.atom.predicate, tuple(ground)) in fact_sets[k]
                holds.append(ok)
            facts[test.index] = np.asarray(holds, dtype=bool)
    return Table(bottom, example_of_row, matched, numbers, facts, len(examples))


def place_threshold(
    table: Table,
    index: int,
    rows: Bool,
    positive: Bool,
    negative: Bool,
    seed: int,
    negative_weight: float = 1.0,
    resolution: float = 0.0,
) -> float | None:
    """Return the constant for threshold or margin test ``index`` that best separates,
    or ``None``.

    ``rows`` are the rows the clause keeps so far; ``positive`` and
    ``negative`` mark the examples that count for and against (a negative
    weighs ``negative_weight`` positives). The seed
    example (index ``seed``) must stay covered. A constant is only placed in
    a gap between values at least ``resolution`` wide: values closer than
    that are the same to the learner, and a cut between them would fit
    rounding, not the world.
    """
    test = table.bottom.tests[index]
    assert test.kind.placed and test.left is not None
    values = np.where(rows, table.placed_values(index), np.nan)
    greater = test.op is CompOp.GT
    best = np.full(table.n_examples, -np.inf if greater else np.inf)
    valid = ~np.isnan(values)
    reduce = np.maximum if greater else np.minimum
    reduce.at(best, table.example_of_row[valid], values[valid])
    if not greater:
        best = -best  # "v < c" is "-v > -c"
    seed_value = best[seed]
    if not math.isfinite(seed_value):
        return None
    finite = np.isfinite(best)
    levels = np.unique(best[finite])
    levels = levels[levels < seed_value]
    if len(levels) == 0:
        return None
    upper = np.append(levels[1:], seed_value)
    score = _above(best[positive & finite], levels) - negative_weight * _above(
        best[negative & finite], levels
    )
    gaps = upper - levels
    wide = np.flatnonzero(gaps >= resolution)
    if not wide.size:
        return None
    k = int(wide[np.lexsort((-gaps[wide], -score[wide]))[0]])
    cut = round_between(float(levels[k]), float(upper[k]))
    return cut if greater else -cut


def _above(values: npt.NDArray[np.float64], levels: npt.NDArray[np.float64]) -> npt.NDArray[Any]:
    """How many of ``values`` are greater than each of ``levels``."""
    ordered = np.sort(values)
    return len(ordered) - np.searchsorted(ordered, levels, side="right")


def _matches(
    args: tuple[Var | Const, ...],
    outputs: tuple[Var, ...],
    binding: dict[Var, Value | None],
    facts: Sequence[tuple[Value, ...]],
) -> list[dict[Var, Value]]:
    out: list[dict[Var, Value]] = []
    fresh = set(outputs)
    for fact in facts:
        extra: dict[Var, Value] = {}
        for a, value in zip(args, fact, strict=True):
            if isinstance(a, Const):
                ok = a.value == value
            elif a in fresh:
                ok = True
                extra[a] = value
            else:
                ok = binding.get(a) == value and binding.get(a) is not None
            if not ok:
                break
        else:
            out.append(extra)
    return out


def _number(value: Value | None) -> float:
    if value is None or isinstance(value, str):
        return math.nan
    return float(value)


def _compare(op: CompOp, left: npt.NDArray[np.float64], right: npt.NDArray[np.float64]) -> Bool:
    if op is CompOp.GT:
        return left > right
    if op is CompOp.LT:
        return left < right
    if op is CompOp.GE:
        return left >= right
    return left <= right


def round_between(low: float, high: float) -> float:
    """The shortest decimal strictly between ``low`` and ``high``, near their middle."""
    middle = (low + high) / 2
    for digits in range(1, 12):
        cut = round(middle, digits)
        if low < cut < high:
            return cut
    return middle
