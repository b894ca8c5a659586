"""Progol/Aleph-style Inductive Logic Programming over the robot's examples.

The stages follow the algorithm, each in its own place:

1. **Modes** (:mod:`~toolwise.generaliser.modes`): inferred from the facts,
   or given.
2. **Seed and bottom clause** (:mod:`~toolwise.generaliser.bottom`): a
   positive example not yet covered is picked, and its most specific clause
   is built.
3. **Search** (here): a beam search over clauses that subsume the bottom
   clause, each a set of its tests with the generators they need, at most
   ``max_tests`` tests long. A clause's score is the positives it covers,
   less the negatives it covers (weighted), less its length (compression);
   thresholds are placed lazily as the clause is refined.
4. **Noise**: a clause is acceptable when at most ``noise`` of the examples
   it covers are negative, so a few mislabelled examples do not force a
   longer, wrong clause.
5. **Covering**: the positives an accepted clause covers are set aside, and
   the loop goes on while enough positives are left, so a concept may need
   several clauses. A clause is kept when it compresses; the first need only
   separate the examples, since a few experiments cannot pay for any clause.

The learner sees the examples and nothing else.
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from toolwise.core.errors import InputError
from toolwise.core.logic import (
    Atom,
    Clause,
    Const,
    Substitution,
    Var,
    match,
)
from toolwise.core.syntax import parse_clause
from toolwise.generaliser.bottom import Bottom, TestKind, bottom_clause
from toolwise.generaliser.coverage import Bool, Table, build_table, place_threshold
from toolwise.generaliser.examples import Example, ExampleSet
from toolwise.generaliser.modes import infer_modes


@dataclass(frozen=True, slots=True)
class ILPConfig:
    """How the learner searches; the defaults suit a few dozen examples.

    Attributes:
        max_tests: the clause-length bound, counted in tests (comparisons and
            checks); the literals that bind their variables come with them.
        beam: clauses kept at each refinement step.
        noise: the largest fraction of a clause's covered examples that may be
            negative for the clause to be accepted.
        min_pos: the fewest positives an accepted clause must cover.
        min_share: the smallest share of all positives an accepted clause must
            cover, so that a later clause does not just fence off a few
            mislabelled examples.
        negative_weight: what covering one negative costs, against one
            positive gained: above 1, a clause must be precise to win.
        test_cost: the score a test costs (the length term of compression).
        threshold_cost: the cost of a comparison with a constant. It is more
            than a relation between two objects costs: a threshold can be
            placed to fit any sample, so it must earn its place.
        margin_cost: the cost of a comparison of two numbers with a margin
            (``Ls > Lt + c``): a relation with a constant placed to fit. It
            is between the two: more than a relation, for the constant, and
            less than a threshold, since margins only compare numbers of the
            same kind of the two objects (there are fewer of them to fit by
            chance), and a tool that works with an object in the world needs
            a clearance, so that the relation it must satisfy is seldom
            exact. At a threshold's cost, a length threshold (``Ls > 0.54``)
            that fitted the robot's experiments as well as the margin did
            tied with it, and could win.
        resolution: the least gap between two values a constant is placed in
            (metres, radians, kilograms alike): values closer than that are
            rounding, such as two made objects meant to be the same.
        depth: layers of the bottom clause.
        max_clauses: clauses in the theory at most.
        seeds_per_clause: seeds tried for each clause; the best clause wins.
        seed: picks the order in which positives become seeds.
    """

    max_tests: int = 4
    beam: int = 8
    noise: float = 0.2
    min_pos: int = 2
    min_share: float = 0.1
    negative_weight: float = 2.0
    test_cost: float = 0.5
    threshold_cost: float = 1.5
    margin_cost: float = 1.0
    resolution: float = 0.002
    depth: int = 3
    max_clauses: int = 4
    seeds_per_clause: int = 3
    seed: int = 0


@dataclass(frozen=True, slots=True)
class LearnedClause:
    """A clause of the theory with its coverage of the training examples."""

    clause: Clause
    positives: int
    negatives: int
    seed: str

    def to_json(self) -> dict[str, Any]:
        return {
            "clause": str(self.clause),
            "positives": self.positives,
            "negatives": self.negatives,
            "seed": self.seed,
        }


@dataclass(frozen=True)
class Theory:
    """The learned definition of the target: a disjunction of clauses."""

    target: str
    clauses: tuple[LearnedClause, ...]
    time_s: float = 0.0
    train_accuracy: float = field(default=0.0, compare=False)

    def covers(self, example: Example) -> bool:
        """Return whether some clause proves ``target(id)`` from the example's facts."""
        state = example.state()
        for learned in self.clauses:
            head = learned.clause.head.args[0]
            theta = (
                Substitution({head: Const(example.id)}) if isinstance(head, Var) else Substitution()
            )
            if next(match(learned.clause.body, state, theta), None) is not None:
                return True
        return False

    def predict(self, examples: Iterable[Example]) -> dict[str, int]:
        return {e.id: int(self.covers(e)) for e in examples}

    def accuracy(self, examples: Sequence[Example]) -> float:
        if not examples:
            return 0.0
        return sum(int(self.covers(e)) == e.label for e in examples) / len(examples)

    def to_json(self) -> dict[str, Any]:
        return {
            "target": self.target,
            "clauses": [c.to_json() for c in self.clauses],
            "train_accuracy": self.train_accuracy,
            "time_s": self.time_s,
        }

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Theory:
        clauses = tuple(
            LearnedClause(
                parse_clause(c["clause"]), int(c["positives"]), int(c["negatives"]), c["seed"]
            )
            for c in data["clauses"]
        )
        return cls(
            data["target"],
            clauses,
            float(data.get("time_s", 0.0)),
            float(data.get("train_accuracy", 0.0)),
        )

    def __str__(self) -> str:
        if not self.clauses:
            return f"% no clause for {self.target}"
        return "\n".join(f"{c.clause}." for c in self.clauses)


@dataclass
class _Candidate:
    tests: tuple[tuple[int, float | None], ...]
    rows: Bool
    covered: Bool
    p: int
    n: int
    cost: float
    score: float = 0.0
    thresholds: int = 0  # tests against a constant alone (Ls > 0.6)

    @property
    def key(self) -> frozenset[int]:
        return frozenset(i for i, _ in self.tests)


def learn(data: ExampleSet, config: ILPConfig | None = None) -> Theory:
    """Learn a theory of ``data.target`` from its labelled examples."""
    started = time.perf_counter()
    config = config or ILPConfig()
    data.require_both_labels()
    examples = data.examples
    modes = infer_modes(examples, data.modes)
    labels = np.asarray([e.label for e in examples])
    active = labels == 1
    negative = labels == 0
    need = max(config.min_pos, math.ceil(config.min_share * np.count_nonzero(active)))
    config = replace(config, min_pos=need)
    order = [int(i) for i in np.random.default_rng(config.seed).permutation(np.flatnonzero(active))]
    learned: list[LearnedClause] = []
    tried: set[int] = set()
    while len(learned) < config.max_clauses and np.count_nonzero(active) >= config.min_pos:
        seeds = [i for i in order if active[i] and i not in tried][: config.seeds_per_clause]
        if not seeds:
            break
        tried.update(seeds)
        best: tuple[_Candidate, Bottom] | None = None
        for s in seeds:
            bottom = bottom_clause(examples[s], modes, data.target, config.depth, data.comparable)
            table = build_table(bottom, examples)
            found = _search(table, active, negative, s, config, first=not learned)
            if found is not None:
                found = _refit(table, found, active, negative, s, config)
            if found is not None and (best is None or _better(found, best[0], not learned)):
                best = (found, bottom)
        if best is None or not _worth_keeping(best[0], first=not learned):
            continue
        found, bottom = best
        learned.append(LearnedClause(_clause(bottom, found), found.p, found.n, bottom.seed))
        active &= ~found.covered
    theory = Theory(data.target, tuple(learned), time.perf_counter() - started)
    return replace(theory, train_accuracy=theory.accuracy(examples))


def most_general(data: ExampleSet) -> Theory:
    """The theory of a target that every example satisfies: one clause with no test.

    What :func:`learn` cannot give (with no negative, every clause fits, and
    nothing says which): when every trial of a behaviour worked, the robot
    takes it that any objects in its roles will do, until a failure says
    otherwise.
    """
    if not data.positives or data.negatives:
        raise InputError(f"the most general theory of {data.target} needs positives only")
    head = Clause(Atom(data.target, (Var("E"),)))
    theory = Theory(data.target, (LearnedClause(head, len(data.positives), 0, "any"),))
    return replace(theory, train_accuracy=theory.accuracy(data.examples))


def _search(
    table: Table, active: Bool, negative: Bool, seed: int, config: ILPConfig, first: bool
) -> _Candidate | None:
    rows = np.ones(len(table.example_of_row), dtype=bool)
    covered = table.covered(rows)
    p, n = int(np.count_nonzero(covered & active)), int(np.count_nonzero(covered & negative))
    root = _Candidate((), rows, covered, p, n, 0.0, _score(p, n, 0.0, config))
    best = root if _acceptable(root, config) else None
    beam = [root]
    seen: set[frozenset[int]] = {root.key}
    for _ in range(config.max_tests):
        children: list[_Candidate] = []
        for parent in beam:
            if parent.n == 0:
                continue
            for test in table.bottom.tests:
                key = parent.key | {test.index}
                if key in seen:
                    continue
                child = _refine(table, parent, test.index, active, negative, seed, config)
                if child is None:
                    continue
                seen.add(key)
                children.append(child)
        if not children:
            break
        # The beam keeps the clauses whose refinements could score best: a
        # refinement can shed negatives but never gain positives, so a clause
        # is worth at most its positives less its cost. Ranked by the score
        # as it stands, a test that keeps every positive but still lets
        # through negatives that only a second test can shed (``Ls > Lt +
        # c`` before ``Ws < Wt - c``) falls out of the beam at the first step.
        children.sort(key=lambda c: (-(c.p - c.cost), -c.score, c.cost, sorted(c.key)))
        beam = children[: config.beam]
        for c in children:
            if _acceptable(c, config) and (best is None or _better(c, best, first)):
                best = c
    return best


def _refine(
    table: Table,
    parent: _Candidate,
    index: int,
    active: Bool,
    negative: Bool,
    seed: int,
    config: ILPConfig,
) -> _Candidate | None:
    test = table.bottom.tests[index]
    base = parent.rows & table.rows_for(test.support)
    threshold = None
    cost = _cost(table, index, config)
    if test.kind.placed:
        threshold = place_threshold(
            table, index, base, active, negative, seed, config.negative_weight, config.resolution
        )
        if threshold is None:
            return None
    rows = base & table.test_rows(index, threshold)
    covered = table.covered(rows)
    if not covered[seed] or np.array_equal(covered, parent.covered):
        return None
    p = int(np.count_nonzero(covered & active))
    if p < config.min_pos:
        return None
    n = int(np.count_nonzero(covered & negative))
    cost += parent.cost
    score = _score(p, n, cost, config)
    thresholds = parent.thresholds + (test.kind is TestKind.THRESHOLD)
    tests = (*parent.tests, (index, threshold))
    return _Candidate(tests, rows, covered, p, n, cost, score, thresholds)


def _refit(
    table: Table, found: _Candidate, active: Bool, negative: Bool, seed: int, config: ILPConfig
) -> _Candidate:
    """Place each constant of ``found`` again, given all its other tests.

    The search places a constant given the tests before it, so a threshold
    placed early may fence off what a later test excludes anyway. Placing
    each again with the others fixed, until nothing moves, keeps the clause's
    tests and never lowers its score.
    """
    tests = list(found.tests)
    best = found
    for _ in range(len(tests) + 1):
        moved = False
        for k, (index, constant) in enumerate(tests):
            if constant is None:
                continue
            others = _rows(table, [t for j, t in enumerate(tests) if j != k])
            base = others & table.rows_for(table.bottom.tests[index].support)
            placed = place_threshold(
                table,
                index,
                base,
                active,
                negative,
                seed,
                config.negative_weight,
                config.resolution,
            )
            if placed is None or placed == constant:
                continue
            trial = [*tests[:k], (index, placed), *tests[k + 1 :]]
            candidate = _scored(table, trial, active, negative, found.cost, config)
            if candidate.covered[seed] and candidate.score > best.score:
                tests, best, moved = trial, candidate, True
        if not moved:
            break
    return _pruned(table, best, active, negative, seed, config)


def _pruned(
    table: Table, found: _Candidate, active: Bool, negative: Bool, seed: int, config: ILPConfig
) -> _Candidate:
    """Drop the tests that later ones made redundant (``Ls > Lt`` once ``Ls > Lt +
    0.1`` is in): the clause covers the same and costs less."""
    best = found
    for index, _ in found.tests:
        trial = [t for t in best.tests if t[0] != index]
        cost = best.cost - _cost(table, index, config)
        candidate = _scored(table, trial, active, negative, cost, config)
        if candidate.covered[seed] and candidate.score > best.score:
            best = candidate
    return best


def _rows(table: Table, tests: Sequence[tuple[int, float | None]]) -> Bool:
    rows = np.ones(len(table.example_of_row), dtype=bool)
    for index, constant in tests:
        rows &= table.rows_for(table.bottom.tests[index].support) & table.test_rows(index, constant)
    return rows


def _scored(
    table: Table,
    tests: Sequence[tuple[int, float | None]],
    active: Bool,
    negative: Bool,
    cost: float,
    config: ILPConfig,
) -> _Candidate:
    rows = _rows(table, tests)
    covered = table.covered(rows)
    p = int(np.count_nonzero(covered & active))
    n = int(np.count_nonzero(covered & negative))
    thresholds = sum(table.bottom.tests[i].kind is TestKind.THRESHOLD for i, _ in tests)
    score = _score(p, n, cost, config)
    return _Candidate(tuple(tests), rows, covered, p, n, cost, score, thresholds)


def _better(c: _Candidate, than: _Candidate, first: bool) -> bool:
    """A higher score wins; at equal scores, the clause that covers more positives;
    then, for a theory's first clause, the one with fewer thresholds.

    A failed experiment may be bad luck, but a success is seldom an accident:
    of two clauses that compress equally, the one that explains every
    success is preferred to one that writes a success off as noise. Of two
    that explain the same, the first clause (the concept) is the one that
    fixes fewer sizes absolutely: a threshold can be placed to fit any sample
    (``Ws < Wt, Ls > 0.6`` against ``Ws < Wt - 0.01, Ls > Lt + 0.1``), while
    a relation carries over to objects of other sizes. A later clause covers
    the few positives the first leaves, often noise, and carrying that over
    to other objects is what it must not do; there the order stays the search's.
    """
    if first:
        return (c.score, c.p, -c.thresholds) > (than.score, than.p, -than.thresholds)
    return (c.score, c.p) > (than.score, than.p)


def _score(p: int, n: int, cost: float, config: ILPConfig) -> float:
    """Positives covered, less the weighted negatives, less the clause's cost."""
    return p - config.negative_weight * n - cost


def _cost(table: Table, index: int, config: ILPConfig) -> float:
    kind = table.bottom.tests[index].kind
    if kind is TestKind.MARGIN:
        return config.margin_cost
    return config.threshold_cost if kind is TestKind.THRESHOLD else config.test_cost


def _worth_keeping(c: _Candidate, first: bool) -> bool:
    """A clause is kept when it compresses (its score is positive). The first
    clause need only separate, covering more than its weighted negatives: from
    the handful of examples the robot's own experiments give, no clause of two
    comparisons can pay for itself, yet the robot must act on something."""
    return c.score + c.cost > 0 if first else c.score > 0


def _acceptable(c: _Candidate, config: ILPConfig) -> bool:
    return c.p >= config.min_pos and c.n <= config.noise * (c.p + c.n)


def _clause(bottom: Bottom, found: _Candidate) -> Clause:
    """The clause's body: each test after the generators it needs, in bottom order."""
    return bottom.clause(
        [(i, bottom.condition(i, threshold)) for i, threshold in sorted(found.tests)]
    )
