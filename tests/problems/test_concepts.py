"""Generated examples of the tool concepts, for grading and benchmarks only."""

from toolwise.problems.concepts import make_examples


def test_missed_trials_only_ever_turn_successes_into_failures():
    clean = make_examples("stick-tube", 200, seed=3).examples
    missed = make_examples("stick-tube", 200, seed=3, missed=0.2).examples
    assert [e.facts for e in missed] == [e.facts for e in clean]  # the same draws
    changed = [(c, m) for c, m in zip(clean, missed, strict=True) if c.label != m.label]
    assert changed and all(c.label == 1 and m.label == 0 for c, m in changed)
    assert 0.1 < len(changed) / sum(e.label for e in clean) < 0.3
