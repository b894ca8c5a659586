"""Choosing the robot's experiments: the candidates the hypotheses disagree on most.

The robot has a pool of candidates at hand: a tool with what it would be
used on (a stick and a tube), each described by facts as an example is. An
experiment tries one and labels it: positive when the tool achieved the
behaviour's effects, negative when not, or no label at all when the trial
said nothing about the candidate (the robot never got to use the tool). The
Generaliser does not know how the labels are made; ``run`` takes the
experiment as a function.

The choice is made with a committee, in the spirit of a version space:

* the **most specific** hypothesis is the bottom clause of a positive,
  generalised to cover every positive so far: the checks and relations true
  of all of them, and each number, and each difference of two numbers of
  one kind, kept within the range they span;
* the **general** hypotheses are the conjunctions of up to three of its
  tests that reject every negative so far: the short clauses the ILP learner
  could still settle on. Each end of a range is as loose as the negatives
  allow, halfway to the nearest one beyond it, as the learner would place it.

The next experiment is the candidate on which the committee's votes are
most evenly split. Among equals, the committee is asked again with each end
placed a quarter, a half and three quarters of the way across its gap (the
placements the examples leave open): the candidate that splits that larger
committee most evenly lies nearest the middle of the gaps, and trying it
halves them. Among equals still, a seeded random one is taken.

When the committee agrees on every candidate left, the learner's current
theory, which tolerates noise and so may say what no consistent hypothesis
does, is asked too: a candidate it alone disagrees on is tried next.
Experiments stop when nobody disagrees on any candidate left, or when the
budget is spent.
``strategy="random"`` picks uniformly instead, as a baseline.
``strategy="designed"`` chooses from no pool: the caller's ``propose``
designs each candidate (the agent makes the tool, :mod:`toolwise.agent.design`),
and experiments stop when it has nothing left to ask.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
import numpy.typing as npt

from toolwise.core.errors import InputError
from toolwise.core.logic import CompOp
from toolwise.generaliser.bottom import Bottom, TestKind, bottom_clause
from toolwise.generaliser.coverage import build_table, round_between
from toolwise.generaliser.examples import Example, ExampleSet, Fact
from toolwise.generaliser.ilp import ILPConfig, LearnedClause, Theory, learn
from toolwise.generaliser.modes import infer_modes

STRATEGIES = ("informative", "random", "designed")
ALONE = 0.1  # the split of a candidate only the learner's theory disagrees on
PLACEMENTS = (0.25, 0.5, 0.75)  # where in a gap the tie-breaking committee puts an end
MARGIN_SLACK = 1e-9


@dataclass(frozen=True, slots=True)
class Candidate:
    """Something the robot could try: an id and the facts that describe it."""

    id: str
    facts: tuple[Fact, ...]
    about: dict[str, Any] = field(default_factory=dict, compare=False)  # for reports only

    def example(self, label: int, seen: tuple[Fact, ...] = ()) -> Example:
        """The candidate as an example with ``label``, with the facts ``seen`` in the
        trial's own instance (how its objects lay against each other) beside its own."""
        return Example(self.id, label, self.facts + seen)


@dataclass(frozen=True, slots=True)
class Outcome:
    """The result of one experiment: its label and what was seen.

    ``label`` is ``None`` when the trial was inconclusive: it is reported,
    and it spends the budget, but it is no example.
    """

    label: int | None
    reason: str = ""
    details: dict[str, Any] = field(default_factory=dict)
    seen: tuple[Fact, ...] = ()  # perceived in the trial's instance: they join the example

    @property
    def verdict(self) -> str:
        return verdict(self.label)


def verdict(label: int | None) -> str:
    """How an outcome reads in a report: worked, failed or inconclusive."""
    if label is None:
        return "inconclusive"
    return "worked" if label else "failed"


@dataclass(frozen=True, slots=True)
class Record:
    """One experiment, kept for the report."""

    candidate: Candidate
    outcome: Outcome
    disagreement: float  # share of the committee outvoted on it when it was chosen

    def to_json(self) -> dict[str, Any]:
        return {
            "candidate": self.candidate.id,
            "about": self.candidate.about,
            "label": self.outcome.label,
            "reason": self.outcome.reason,
            **self.outcome.details,
            "disagreement": self.disagreement,
        }


@dataclass(frozen=True, slots=True)
class ExperimentConfig:
    """How experiments are chosen, and when they stop."""

    strategy: str = "informative"
    max_experiments: int = 10
    max_size: int = 3
    seed: int = 0
    ilp: ILPConfig = ILPConfig()

    def __post_init__(self) -> None:
        if self.strategy not in STRATEGIES:
            raise InputError(f"unknown experiment strategy {self.strategy!r} (one of {STRATEGIES})")
        if self.max_experiments < 0 or self.max_size < 1:
            raise InputError("the experiment budget must not be negative, the hypothesis size >= 1")


@dataclass
class Campaign:
    """The experiments made, the examples they gave and the theory after each."""

    records: list[Record]
    examples: list[Example]
    theories: list[Theory]
    settled: bool
    strategy: str = "informative"

    @property
    def theory(self) -> Theory | None:
        return self.theories[-1] if self.theories else None


def experiment(
    pool: Sequence[Candidate],
    run: Callable[[Candidate], Outcome],
    config: ExperimentConfig | None = None,
    known: Sequence[Example] = (),
    target: str = "useful",
    on_record: Callable[[Record], None] | None = None,
    propose: Callable[[Theory | None], Candidate | None] | None = None,
    comparable: Mapping[str, frozenset[str]] | None = None,
    preview: Callable[[Candidate], tuple[Fact, ...]] | None = None,
) -> Campaign:
    """Run experiments on candidates from ``pool`` until the hypotheses settle.

    ``known`` are examples the robot already has, such as the rival's own
    tool from the demonstration (a positive). With the ``designed``
    strategy, ``propose`` gives each next candidate, or None when it is done;
    it is told the theory learned so far (None before the first). ``comparable``
    is the examples' declaration of kinds compared (:class:`ExampleSet`).
    ``preview`` says what facts a candidate would be seen with in the next
    trial (how its objects would lie); the choice weighs them, as the example
    will have them (:attr:`Outcome.seen`).
    """
    config = config or ExperimentConfig()
    rng = np.random.default_rng(config.seed)
    examples = list(known)
    left = [c for c in pool if c.id not in {e.id for e in examples}]
    campaign = Campaign([], examples, [], settled=False, strategy=config.strategy)
    designed = config.strategy == "designed"
    if designed and propose is None:
        raise InputError("designed experiments need a way to design them (propose)")
    while len(campaign.records) < config.max_experiments and (left or designed):
        if propose is not None and designed:
            chosen = propose(campaign.theory)
            if chosen is None:
                campaign.settled = True
                break
            split = 0.5  # a bisection: by design, half of what is uncertain either way
        else:
            if config.strategy == "random":
                index, split = int(rng.integers(len(left))), 0.0
            else:
                index, split = _most_informative(
                    _looked(left, preview), examples, config, target, rng, campaign.theory
                )
                if split == 0.0 and _has_both(examples):
                    campaign.settled = True
                    break
            chosen = left.pop(index)
        outcome = run(chosen)
        record = Record(chosen, outcome, split)
        campaign.records.append(record)
        if outcome.label is None:  # inconclusive: nothing learned, the theory stands
            campaign.theories.append(campaign.theory or Theory(target, ()))
        else:
            examples.append(chosen.example(outcome.label, outcome.seen))
            campaign.theories.append(_learn(examples, config.ilp, target, comparable))
        if on_record is not None:
            on_record(record)
    if config.strategy == "informative" and not campaign.settled and left:
        looked = _looked(left, preview)
        split = _most_informative(looked, examples, config, target, rng, campaign.theory)[1]
        campaign.settled = split == 0.0
    return campaign


def _looked(
    left: list[Candidate], preview: Callable[[Candidate], tuple[Fact, ...]] | None
) -> list[Candidate]:
    """The candidates left, each with the facts ``preview`` says it would be seen
    with beside its own."""
    if preview is None:
        return left
    out = []
    for candidate in left:
        seen = preview(candidate)
        out.append(replace(candidate, facts=candidate.facts + seen) if seen else candidate)
    return out


def most_specific(positives: Sequence[Example], target: str = "useful") -> Theory:
    """The most specific clause covering every positive: shared tests, numbers in range."""
    boundary = _Boundary.of(positives, target)
    bottom = boundary.bottom
    clause = bottom.clause([(i, bottom.condition(i, c, op)) for i, op, c in boundary.tests])
    return Theory(target, (LearnedClause(clause, len(positives), 0, boundary.bottom.seed),))


@dataclass
class _Boundary:
    """The most specific hypothesis, as tests of one bottom clause.

    Each test is ``(index, op, constant)``: a check or relation of the bottom
    clause as it is (``op`` and ``constant`` ``None``), or a number held to
    the range the positives span (``>=`` their least, ``<=`` their greatest).
    """

    bottom: Bottom
    tests: list[tuple[int, CompOp | None, float | None]]

    @classmethod
    def of(cls, positives: Sequence[Example], target: str) -> _Boundary:
        if not positives:
            raise InputError("the most specific hypothesis needs a positive example")
        bottom = bottom_clause(positives[0], infer_modes(positives), target)
        table = build_table(bottom, positives)
        tests: list[tuple[int, CompOp | None, float | None]] = []
        for test in bottom.tests:
            rows = table.rows_for(test.support)
            if test.kind.placed:
                if test.op is not CompOp.GT:
                    continue  # one range per number or difference
                values = table.placed_values(test.index)[rows]
                everywhere = len(np.unique(table.example_of_row[rows])) == len(positives)
                if everywhere and not np.isnan(values).any():
                    # a difference read back as ``Lt + d`` may be off by a rounding
                    slack = MARGIN_SLACK if test.kind is TestKind.MARGIN else 0.0
                    tests.append((test.index, CompOp.GE, float(values.min()) - slack))
                    tests.append((test.index, CompOp.LE, float(values.max()) + slack))
            elif table.covered(rows & table.test_rows(test.index)).all():
                tests.append((test.index, None, None))
        return cls(bottom, tests)

    def widened(self, negatives: Sequence[Example], at: float = 0.5) -> _Boundary:
        """The boundary with each end of a range loosened toward the negatives:
        the fraction ``at`` of the way to the nearest negative value beyond it
        (an end with no negative beyond it stays as it is). Halfway, the end is
        placed as the ILP learner would place it, rounded.

        The most specific ends would never accept a candidate outside the range
        the positives span, so two hypotheses such as ``Ls > 0.7`` and
        ``Ls > Lt + 0.1``, which part exactly there, would always agree.
        """
        if not negatives:
            return self
        table = build_table(self.bottom, negatives)
        tests: list[tuple[int, CompOp | None, float | None]] = []
        for index, op, end in self.tests:
            if op is None or end is None:
                tests.append((index, op, end))
                continue
            rows = table.rows_for(self.bottom.tests[index].support)
            values = table.placed_values(index)[rows]
            values = values[~np.isnan(values)]
            beyond = values[values < end] if op is CompOp.GE else values[values > end]
            if beyond.size:
                nearest = float(beyond.max() if op is CompOp.GE else beyond.min())
                if at == 0.5:
                    end = round_between(*sorted((nearest, end)))
                else:
                    end = end + at * (nearest - end)
            tests.append((index, op, end))
        return _Boundary(self.bottom, tests)

    def holds(self, examples: Sequence[Example]) -> npt.NDArray[np.bool_]:
        """Tests x examples: whether each test holds of each example."""
        out = np.zeros((len(self.tests), len(examples)), dtype=bool)
        if not examples:
            return out
        table = build_table(self.bottom, examples)
        for k, (index, op, constant) in enumerate(self.tests):
            test = self.bottom.tests[index]
            rows = table.rows_for(test.support) & table.test_rows(index, constant, op)
            out[k] = table.covered(rows)
        return out


def _most_informative(
    left: Sequence[Candidate],
    examples: Sequence[Example],
    config: ExperimentConfig,
    target: str,
    rng: np.random.Generator,
    theory: Theory | None = None,
) -> tuple[int, float]:
    """Index of the candidate the hypotheses split most on, and how split (0 to 0.5).

    The hypotheses are the conjunctions of at most ``max_size`` of the most
    specific clause's tests that reject every negative so far: the short
    clauses the ILP learner could still choose. When they all agree, the
    learner's current ``theory`` may still part from them, since it tolerates
    noise and prefers short clauses (a wide tube, where all but one positive
    were in wide tubes); a candidate it is alone on is tried next, counted as
    split by ``ALONE``. Before there is a positive, every candidate is as good.
    """
    positives = [e for e in examples if e.label == 1]
    if not positives:
        return int(rng.integers(len(left))), 0.5
    negatives = [e for e in examples if e.label == 0]
    specific = _Boundary.of(positives, target)
    accepts = _votes(specific.widened(negatives), left, negatives, config)
    if accepts is None:
        return int(rng.integers(len(left))), 0.0
    share = accepts.mean(axis=0)
    split = np.minimum(share, 1 - share)
    if not split.any() and theory is not None and theory.clauses:
        said = np.asarray([theory.covers(c.example(0)) for c in left])
        split = np.where(said != (share > 0.5), ALONE, 0.0)
    draws = rng.random(len(left))
    wider = np.zeros(len(left))
    if np.count_nonzero(split == split.max()) > 1:
        # A tie at the top: the committee with every placement breaks it.
        committee = [accepts]
        for at in (p for p in PLACEMENTS if p != 0.5):  # the halfway committee is ``accepts``
            found = _votes(specific.widened(negatives, at), left, negatives, config)
            if found is not None:
                committee.append(found)
        placed = np.concatenate(committee).mean(axis=0)
        wider = np.minimum(placed, 1 - placed)
    order = np.lexsort((draws, -wider, -split))
    best = int(order[0])
    return best, float(split[best])


def _votes(
    boundary: _Boundary,
    left: Sequence[Candidate],
    negatives: Sequence[Example],
    config: ExperimentConfig,
) -> npt.NDArray[np.bool_] | None:
    """Hypotheses x candidates for the short conjunctions of ``boundary``'s tests."""
    on_left = boundary.holds([c.example(0) for c in left])
    return _hypotheses(on_left, boundary.holds(negatives), config.max_size)


def _hypotheses(
    on_left: npt.NDArray[np.bool_], on_negatives: npt.NDArray[np.bool_], max_size: int
) -> npt.NDArray[np.bool_] | None:
    """Hypotheses x candidates: which consistent short conjunction accepts which candidate."""
    n_tests = on_left.shape[0]
    found: list[npt.NDArray[np.bool_]] = []
    for size in range(1, max_size + 1):
        level = []
        for combo in itertools.combinations(range(n_tests), size):
            rows = list(combo)
            if on_negatives.shape[1] and np.all(on_negatives[rows], axis=0).any():
                continue  # it accepts a negative
            level.append(np.all(on_left[rows], axis=0))
        found.extend(level)
    return np.asarray(found) if found else None


def _learn(
    examples: Sequence[Example],
    config: ILPConfig,
    target: str,
    comparable: Mapping[str, frozenset[str]] | None = None,
) -> Theory:
    if not _has_both(examples):
        return Theory(target, ())
    return learn(ExampleSet(target, tuple(examples), comparable=comparable), config)


def _has_both(examples: Sequence[Example]) -> bool:
    labels = {e.label for e in examples}
    return labels == {0, 1}
