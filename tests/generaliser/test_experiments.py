"""Choosing experiments: informative ones settle the concept sooner than random ones."""

import json
import statistics

import pytest

from toolwise.core.errors import InputError
from toolwise.generaliser.experiments import (
    Candidate,
    ExperimentConfig,
    Outcome,
    experiment,
    most_specific,
)
from toolwise.problems.concepts import make_examples

TEST = make_examples("stick-tube", 1000, seed=99, prefix="t", balanced=False).examples


def campaign(seed, strategy, budget=10):
    drawn = make_examples("stick-tube", 40, seed=100 + seed, prefix="c", balanced=False)
    truth = {e.id: e.label for e in drawn.examples}
    known = [e for e in drawn.examples if e.label == 1][:1]
    pool = [Candidate(e.id, e.facts, {"n": e.id}) for e in drawn.examples if e not in known]
    asked = []

    def run(candidate):
        asked.append(candidate.id)
        return Outcome(truth[candidate.id], "by the true concept")

    config = ExperimentConfig(strategy=strategy, max_experiments=budget, seed=seed)
    return experiment(pool, run, config, known), asked


def test_informative_experiments_learn_the_stick_concept_within_ten():
    accuracies = []
    for seed in range(4):
        result, asked = campaign(seed, "informative")
        assert len(asked) == len(result.records) <= 10
        assert len(set(asked)) == len(asked)  # never the same candidate twice
        accuracies.append(result.theory.accuracy(TEST))
    assert min(accuracies) == 1.0


def test_they_beat_random_choice_on_the_same_pools():
    informative = [campaign(s, "informative")[0].theory.accuracy(TEST) for s in range(4)]
    random = []
    for s in range(4):
        theory = campaign(s, "random")[0].theory
        random.append(theory.accuracy(TEST) if theory and theory.clauses else 0.0)
    assert statistics.mean(informative) > statistics.mean(random)


def test_same_seed_same_experiments():
    assert campaign(2, "informative")[1] == campaign(2, "informative")[1]


def test_records_keep_what_the_report_needs():
    result, _ = campaign(0, "informative", budget=3)
    row = result.records[0].to_json()
    assert set(row) >= {"candidate", "about", "label", "reason", "disagreement"}
    json.dumps(row)
    assert len(result.theories) == len(result.records)


def test_an_inconclusive_trial_spends_the_budget_but_is_no_example():
    drawn = make_examples("stick-tube", 40, seed=100, prefix="c", balanced=False)
    truth = {e.id: e.label for e in drawn.examples}
    known = [e for e in drawn.examples if e.label == 1][:1]
    pool = [Candidate(e.id, e.facts) for e in drawn.examples if e not in known]
    asked = []

    def run(candidate):
        asked.append(candidate.id)
        if len(asked) == 2:  # say, the robot could not get hold of the tool
            return Outcome(None, "inconclusive: could not pick it up")
        return Outcome(truth[candidate.id], "by the true concept")

    result = experiment(pool, run, ExperimentConfig(max_experiments=4), known)
    assert [r.candidate.id for r in result.records] == asked and len(asked) == 4
    assert result.records[1].outcome.verdict == "inconclusive"
    assert asked[1] not in {e.id for e in result.examples}
    assert len(result.examples) == len(known) + 3
    assert len(result.theories) == 4 and result.theories[1] is result.theories[0]


def test_the_most_specific_clause_covers_every_positive_and_keeps_ranges():
    positives = [e for e in make_examples("stick-tube", 12, seed=4).examples if e.label == 1]
    specific = most_specific(positives)
    assert all(specific.covers(e) for e in positives)
    text = str(specific)
    assert "Ls > Lt" in text and "Ws < Wt" in text and "Ls >= " in text


def test_stops_when_the_hypotheses_agree_on_the_whole_pool():
    # A pool of copies of one negative: once it is tried, nothing is left to disagree on.
    drawn = make_examples("stick-tube", 2, seed=1).examples
    positive = next(e for e in drawn if e.label == 1)
    negative = next(e for e in drawn if e.label == 0)
    pool = [Candidate(negative.id, negative.facts)]
    result = experiment(pool, lambda c: Outcome(0), ExperimentConfig(), [positive])
    assert len(result.records) == 1


def test_bad_settings_are_input_errors():
    with pytest.raises(InputError, match="strategy"):
        ExperimentConfig(strategy="clever")
    with pytest.raises(InputError):
        ExperimentConfig(max_experiments=-1)


def test_where_the_committee_agrees_a_theory_alone_on_a_candidate_asks_for_it():
    import numpy as np

    from toolwise.core.syntax import parse_clause
    from toolwise.generaliser.examples import Example
    from toolwise.generaliser.experiments import ALONE, ExperimentConfig, _most_informative
    from toolwise.generaliser.ilp import LearnedClause, Theory

    def thing(ident: str, size: float, label: int = 0) -> Example:
        facts = (("thing", (ident, f"{ident}_o")), ("size", (f"{ident}_o", size)))
        return Example(ident, label, facts)

    examples = [thing("p1", 0.5, 1), thing("p2", 0.6, 1), thing("n1", 0.1)]
    left = [Candidate("low", thing("low", 0.05).facts), Candidate("mid", thing("mid", 0.55).facts)]
    rng = np.random.default_rng(0)
    assert _most_informative(left, examples, ExperimentConfig(), "useful", rng)[1] == 0.0
    # A theory that tolerated the mid sizes as noise disagrees with all of them on "mid".
    odd = parse_clause("useful(E) :- thing(E,O), size(O,S), S > 0.9")
    theory = Theory("useful", (LearnedClause(odd, 0, 0, "p1"),))
    index, split = _most_informative(left, examples, ExperimentConfig(), "useful", rng, theory)
    assert left[index].id == "mid" and split == ALONE


def test_the_committee_loosens_each_end_of_a_range_halfway_to_the_nearest_negative():
    from toolwise.core.logic import CompOp
    from toolwise.generaliser.examples import Example
    from toolwise.generaliser.experiments import _Boundary

    def thing(ident: str, size: float, label: int) -> Example:
        facts = (("thing", (ident, f"{ident}_o")), ("size", (f"{ident}_o", size)))
        return Example(ident, label, facts)

    positives = [thing("p1", 0.5, 1), thing("p2", 0.6, 1)]
    boundary = _Boundary.of(positives, "useful")
    ends = {op: c for _, op, c in boundary.tests if op is not None}
    assert ends == {CompOp.GE: 0.5, CompOp.LE: 0.6}
    loose = boundary.widened([thing("n1", 0.1, 0)])
    ends = {op: c for _, op, c in loose.tests if op is not None}
    assert ends == {CompOp.GE: 0.3, CompOp.LE: 0.6}  # no negative above: that end stays


def test_among_equal_splits_the_middle_of_a_gap_is_tried():
    import numpy as np

    from toolwise.generaliser.examples import Example
    from toolwise.generaliser.experiments import _most_informative

    def thing(ident: str, size: float, label: int = 0) -> Example:
        facts = (("thing", (ident, f"{ident}_o")), ("size", (f"{ident}_o", size)))
        return Example(ident, label, facts)

    examples = [thing("p1", 0.9, 1), thing("p2", 1.0, 1), thing("n1", 0.1)]
    sizes = (0.15, 0.3, 0.5, 0.7, 0.85)  # all in the gap between the negative and the positives
    left = [Candidate(str(size), thing(str(size), size).facts) for size in sizes]
    for seed in range(5):
        index, split = _most_informative(
            left, examples, ExperimentConfig(), "useful", np.random.default_rng(seed)
        )
        assert left[index].id == "0.5"


def test_designed_experiments_run_what_is_proposed_until_nothing_is_left():
    drawn = make_examples("stick-tube", 12, seed=7, prefix="d", balanced=True).examples
    known, rest = drawn[:1], list(drawn[1:6])
    proposed = [Candidate(e.id, e.facts) for e in rest]
    truth = {e.id: e.label for e in drawn}
    config = ExperimentConfig(strategy="designed", max_experiments=10)
    result = experiment(
        [],
        lambda c: Outcome(truth[c.id]),
        config,
        known,
        propose=lambda _: proposed.pop(0) if proposed else None,
    )
    assert [r.candidate.id for r in result.records] == [e.id for e in rest]
    assert result.settled and result.strategy == "designed"
    assert len(result.theories) == len(rest)


def test_designed_experiments_stop_at_the_budget_and_need_a_designer():
    drawn = make_examples("stick-tube", 12, seed=7, prefix="d", balanced=True).examples
    endless = iter(Candidate(f"m{k}", drawn[k % 12].facts) for k in range(100))
    config = ExperimentConfig(strategy="designed", max_experiments=3)
    result = experiment(
        [], lambda c: Outcome(1), config, drawn[:1], propose=lambda _: next(endless)
    )
    assert len(result.records) == 3 and not result.settled
    with pytest.raises(InputError, match="designed"):
        experiment([], lambda c: Outcome(1), config, drawn[:1])


def test_what_a_trial_saw_joins_its_example_and_what_it_would_see_guides_the_choice():
    drawn = make_examples("stick-tube", 20, seed=100, prefix="c", balanced=False)
    known = [e for e in drawn.examples if e.label == 1][:1]
    pool = [Candidate(e.id, e.facts) for e in drawn.examples if e not in known]
    looked_at = []

    def preview(candidate):
        looked_at.append(candidate.id)
        return (("near", (candidate.id, candidate.id)),)

    def run(candidate):
        return Outcome(1, "worked", seen=preview(candidate))

    result = experiment(pool, run, ExperimentConfig(max_experiments=2), known, preview=preview)
    assert set(looked_at) >= {c.id for c in pool[1:]}  # every candidate left was looked at
    tried = result.examples[-1]
    assert ("near", (tried.id, tried.id)) in tried.facts
    assert ("near", (tried.id, tried.id)) not in result.records[-1].candidate.facts
