"""The ILP learner on generated examples of the three problems' concepts."""

import pytest

from toolwise.core.errors import InputError
from toolwise.core.logic import Comparison, Const, Var
from toolwise.generaliser.bottom import TestKind as Kind
from toolwise.generaliser.bottom import bottom_clause
from toolwise.generaliser.examples import Example, ExampleSet, parse_examples
from toolwise.generaliser.ilp import ILPConfig, learn
from toolwise.generaliser.modes import infer_modes
from toolwise.problems.concepts import make_examples

HELD_OUT = {
    name: make_examples(name, 1000, seed=99, prefix="t", balanced=False).examples
    for name in ("stick-tube", "ramp", "tray")
}


def comparisons(theory):
    """Each comparison as (attribute, role, op, attribute-or-constant, role-or-None)."""
    (learned,) = theory.clauses
    numbers = {}
    roles = {}
    for cond in learned.clause.body:
        if not isinstance(cond, Comparison):
            pred, args = cond.atom.predicate, cond.atom.args
            if len(args) == 2 and args[0] == Var("E"):
                roles[args[1]] = pred
            elif len(args) == 2:
                numbers[args[1]] = (pred, roles[args[0]])
    out = set()
    for cond in learned.clause.body:
        if isinstance(cond, Comparison):
            right = numbers[cond.right] if isinstance(cond.right, Var) else ("const", None)
            out.add((*numbers[cond.left], cond.op.value, *right))
    return out


def test_stick_tube_concept_is_exactly_the_two_comparisons():
    theory = learn(make_examples("stick-tube", 32, seed=1))
    assert comparisons(theory) == {
        ("length", "stick", ">", "length", "tube"),
        ("width", "stick", "<", "width", "tube"),
    }
    assert theory.accuracy(HELD_OUT["stick-tube"]) >= 0.98
    assert str(theory.clauses[0].clause) == (
        "useful(E) :- stick(E,S), tube(E,T), length(S,Ls), length(T,Lt), Ls > Lt, "
        "width(S,Ws), width(T,Wt), Ws < Wt"
    )


def test_ramp_concept_is_height_against_platform_and_a_slope_threshold():
    theory = learn(make_examples("ramp", 32, seed=1))
    found = comparisons(theory)
    assert len(found) == 2
    (relation,) = [c for c in found if c[3] == "height"]
    assert relation[:2] == ("height", "ramp") and relation[2] in (">", ">=")
    assert ("slope", "ramp", "<", "const", None) in found
    assert theory.accuracy(HELD_OUT["ramp"]) >= 0.95


def test_tray_concept_is_area_against_load_and_a_rim_threshold():
    theory = learn(make_examples("tray", 32, seed=1))
    found = comparisons(theory)
    assert len(found) == 2
    (relation,) = [c for c in found if c[3] == "area"]
    assert relation[:2] == ("area", "tray") and relation[2] in (">", ">=")
    assert ("rim", "tray", ">", "const", None) in found
    assert theory.accuracy(HELD_OUT["tray"]) >= 0.98


def noisy_accuracy(**noise):
    """Mean held-out accuracy on stick-tube, learned from 32 noisy examples, five draws."""
    accuracies = [
        learn(make_examples("stick-tube", 32, seed=seed, **noise)).accuracy(HELD_OUT["stick-tube"])
        for seed in range(1, 6)
    ]
    return sum(accuracies) / len(accuracies)


def test_a_tenth_of_good_tools_failing_anyway_still_generalises():
    # The robot's own noise: a tool that would do can fail, one that cannot
    # does not succeed by chance. (0.90 when the learner wrote a success off
    # as readily as a failure.)
    assert noisy_accuracy(missed=0.1) >= 0.93


def test_ten_percent_label_noise_either_way_still_generalises():
    # The learner trusts a success more than a failure, so a success that
    # is really noise costs it a little: a margin may stretch to cover it.
    assert noisy_accuracy(noise=0.1) >= 0.93


def test_same_seed_same_clause():
    data = make_examples("tray", 24, seed=5, noise=0.1)
    assert str(learn(data, ILPConfig(seed=2))) == str(learn(data, ILPConfig(seed=2)))


def test_a_disjunctive_concept_needs_and_gets_two_clauses():
    # useful iff the object is red, or its size is above 0.5: two clauses.
    examples = []
    for i in range(40):
        colour = ["red", "blue", "green", "yellow"][i % 4]
        size = round((i * 37 % 40) / 40, 3)
        label = int(colour == "red" or size > 0.5)
        examples.append(
            Example(
                f"x{i}",
                label,
                (
                    ("thing", (f"x{i}", f"o{i}")),
                    ("colour", (f"o{i}", colour)),
                    ("size", (f"o{i}", size)),
                ),
            )
        )
    theory = learn(ExampleSet("useful", tuple(examples)))
    assert len(theory.clauses) == 2
    assert theory.train_accuracy == 1.0
    bodies = [c.clause.body for c in theory.clauses]
    assert any(str(cond) == "colour(T,red)" for body in bodies for cond in body)
    cuts = [c.right.value for body in bodies for c in body if isinstance(c, Comparison)]
    assert len(cuts) == 1 and 0.475 <= cuts[0] < 0.525


def test_kinds_keep_a_length_from_being_compared_with_a_mass():
    seed = make_examples("stick-tube", 2, seed=0).examples[0]
    modes = infer_modes([seed])
    bottom = bottom_clause(seed, modes, "useful")
    for test in bottom.tests:
        if test.kind is Kind.RELATION:
            assert bottom.kind_of[test.left] == bottom.kind_of[test.right]
    assert str(modes["length"]) == "length(+object,-number:length)"
    assert str(modes["stick"]) == "stick(+id,-object)"
    assert str(modes["colour"]) == "colour(+object,#symbol)"


def test_thresholds_sit_between_the_examples_they_separate():
    examples = [
        Example(f"x{i}", int(v > 0.42), (("thing", (f"x{i}", f"o{i}")), ("size", (f"o{i}", v))))
        for i, v in enumerate([0.1, 0.2, 0.3, 0.4, 0.44, 0.6, 0.7, 0.9])
    ]
    theory = learn(ExampleSet("useful", tuple(examples)))
    (clause,) = [c.clause for c in theory.clauses]
    (comp,) = [c for c in clause.body if isinstance(c, Comparison)]
    assert isinstance(comp.right, Const) and 0.4 < comp.right.value < 0.44


def _margin_examples(n: int, seed: int) -> ExampleSet:
    """Sticks that work only when longer than the tube by 0.12 and narrower by 0.02:
    what the simulator's physics asks."""
    import numpy as np

    rng = np.random.default_rng(seed)
    examples = []
    for i in range(n):
        ls, lt = rng.uniform(0.3, 1.0), rng.uniform(0.35, 0.7)
        ws, wt = rng.uniform(0.02, 0.11), rng.uniform(0.075, 0.13)
        label = int(ls > lt + 0.12 and ws < wt - 0.02)
        facts = (
            ("stick", (f"x{i}", f"s{i}")),
            ("tube", (f"x{i}", f"t{i}")),
            ("length", (f"s{i}", round(ls, 3))),
            ("length", (f"t{i}", round(lt, 3))),
            ("width", (f"s{i}", round(ws, 3))),
            ("width", (f"t{i}", round(wt, 3))),
        )
        examples.append(Example(f"x{i}", label, facts))
    return ExampleSet("useful", tuple(examples))


def test_margins_are_learned_where_the_concept_needs_them():
    held_out = _margin_examples(500, seed=40).examples
    accuracy = []
    for seed in range(5):
        theory = learn(_margin_examples(60, seed))
        (learned,) = theory.clauses
        comps = {c.left: c for c in learned.clause.body if isinstance(c, Comparison)}
        assert set(comps) == {Var("Ls"), Var("Ws")}, str(theory)  # nothing redundant
        assert comps[Var("Ls")].right == Var("Lt") and 0.06 < comps[Var("Ls")].offset < 0.25
        assert comps[Var("Ws")].right == Var("Wt") and -0.04 < comps[Var("Ws")].offset < 0.0
        accuracy.append(theory.accuracy(held_out))
    assert sum(accuracy) / len(accuracy) >= 0.95


# The rival's demonstration and ten of the robot's experiments (learn
# stick-tube, seed 6): (id, label, stick length, width, colour, tube length, width).
TRIED = [
    ("demo", 1, 0.76, 0.029, "purple", 0.561, 0.101),
    ("x17", 0, 0.578, 0.054, "purple", 0.528, 0.076),
    ("x3", 1, 0.948, 0.06, "brown", 0.654, 0.11),
    ("x16", 1, 0.578, 0.054, "purple", 0.379, 0.129),
    ("x0", 0, 0.506, 0.036, "red", 0.654, 0.11),
    ("x20", 0, 0.688, 0.096, "red", 0.528, 0.076),
    ("x11", 0, 0.874, 0.08, "green", 0.528, 0.076),
    ("x12", 1, 0.759, 0.042, "blue", 0.654, 0.11),
    ("x28", 1, 0.833, 0.106, "red", 0.379, 0.129),
    ("x27", 0, 0.833, 0.106, "red", 0.654, 0.11),
    ("x22", 0, 0.451, 0.08, "orange", 0.379, 0.129),
]


def _tried(rows):
    examples = []
    for ident, label, ls, ws, colour, lt, wt in rows:
        stick, tube = f"{ident}_stick", f"{ident}_tube"
        facts = (
            ("stick", (ident, stick)),
            ("tube", (ident, tube)),
            *((a, (stick, v)) for a, v in (("length", ls), ("width", ws), ("height", 0.03))),
            ("mass", (stick, 0.3)),
            ("colour", (stick, colour)),
            *((a, (tube, v)) for a, v in (("length", lt), ("width", wt), ("height", 0.08))),
            ("colour", (tube, "grey")),
        )
        examples.append(Example(ident, label, facts))
    return ExampleSet("useful", tuple(examples))


def test_two_margins_that_explain_every_success_beat_a_relation_that_writes_one_off():
    theory = learn(_tried(TRIED))
    # Before, ``Ls > Lt, Ws < Wt - 0.0495``: x28, a success with 2.3 cm to
    # spare in the width, was written off as noise, and the robot then turned
    # down most sticks that fit. The two margins explain every success.
    assert theory.train_accuracy == 1.0, str(theory)
    (learned,) = theory.clauses
    comps = {c.left: c for c in learned.clause.body if isinstance(c, Comparison)}
    assert comps[Var("Ls")].right == Var("Lt") and 0.07 < comps[Var("Ls")].offset < 0.11
    assert comps[Var("Ws")].right == Var("Wt") and -0.023 <= comps[Var("Ws")].offset < -0.004


# learn stick-tube, seed 2: x13, a stick 1 mm narrower than the tube's opening, failed.
TRIED_2 = [
    ("demo", 1, 0.796, 0.033, "purple", 0.478, 0.098),
    ("x19", 1, 0.847, 0.029, "brown", 0.355, 0.094),
    ("x0", 1, 0.661, 0.034, "green", 0.531, 0.126),
    ("x3", 0, 0.316, 0.111, "green", 0.531, 0.126),
    ("x17", 0, 0.881, 0.083, "blue", 0.618, 0.08),
    ("x8", 1, 0.732, 0.055, "blue", 0.618, 0.08),
    ("x15", 1, 0.881, 0.083, "blue", 0.531, 0.126),
    ("x24", 0, 0.365, 0.041, "blue", 0.531, 0.126),
    ("x13", 0, 0.472, 0.093, "blue", 0.355, 0.094),
    ("x25", 0, 0.365, 0.041, "blue", 0.355, 0.094),
    ("x23", 1, 0.983, 0.065, "blue", 0.618, 0.08),
]


def test_of_two_clauses_that_explain_the_same_the_one_without_a_threshold_wins():
    theory = learn(_tried(TRIED_2))
    # ``Ws < Wt, Ls > 0.6`` and ``Ws < Wt - 0.01, Ls > Lt + 0.1`` both explain
    # every example at the same cost; the first fixes a length for every tube.
    assert theory.train_accuracy == 1.0, str(theory)
    (learned,) = theory.clauses
    comps = {c.left: c for c in learned.clause.body if isinstance(c, Comparison)}
    assert comps[Var("Ls")].right == Var("Lt"), str(theory)
    assert comps[Var("Ws")].right == Var("Wt"), str(theory)


def test_a_relation_is_preferred_to_a_margin_it_equals():
    # Without a margin in the concept, the shorter clause with no constants wins.
    theory = learn(make_examples("stick-tube", 32, seed=1))
    assert not any(isinstance(c, Comparison) and c.offset for c in theory.clauses[0].clause.body)


def test_given_modes_override_the_inferred_ones():
    data = make_examples("stick-tube", 32, seed=1)
    # Say width is a plain constant: no comparison of widths can be made.
    given = ExampleSet(data.target, data.examples, {"width": ["+object", "#symbol"]})
    theory = learn(given)
    assert "Ws < Wt" not in str(theory)


@pytest.mark.parametrize(
    "data, message",
    [
        ({"examples": [{"id": "a", "facts": []}]}, "no label"),
        ({"examples": [{"id": "a", "label": 2, "facts": []}]}, "label must be 0 or 1"),
        ({"examples": "x"}, "non-empty list"),
        ({"examples": [{"id": "a", "label": 1, "facts": [["p"]]}]}, "no arguments"),
        (
            {
                "examples": [
                    {"id": "a", "label": 1, "facts": [["p", "a", 1]]},
                    {"id": "b", "label": 0, "facts": [["p", "b", 1, 2]]},
                ]
            },
            "has 3 arguments, but p has 2",
        ),
        ({"examples": [{"id": "a", "label": 1, "facts": [["p", "a", None]]}]}, "not a name"),
        ({"examples": [{"id": "a", "label": 1, "facts": []}], "modes": {"p": "x"}}, "modes"),
    ],
)
def test_bad_files_are_one_line_errors(data, message):
    with pytest.raises(InputError, match=message):
        parse_examples(data)


def test_one_label_only_is_a_clear_error():
    data = parse_examples({"examples": [{"id": "a", "label": 1, "facts": [["p", "a", 1]]}]})
    with pytest.raises(InputError, match="no negative examples"):
        learn(data)
    data = parse_examples({"examples": [{"id": "a", "label": 0, "facts": [["p", "a", 1]]}]})
    with pytest.raises(InputError, match="no positive examples"):
        learn(data)


def test_unknown_keys_are_ignored_and_ids_may_repeat_only_once():
    data = parse_examples(
        {"comment": "x", "examples": [{"id": "a", "label": 1, "facts": [], "note": 3}]}
    )
    assert data.examples[0].id == "a"
    with pytest.raises(InputError, match="used twice"):
        parse_examples({"examples": [{"id": "a", "label": 1, "facts": []}] * 2})


def test_no_constant_is_placed_between_values_closer_than_the_resolution():
    # Made ramps meant to stand 3.8 cm above their platforms, to rounding, split only by
    # their slope; a margin cut in the rounding would fit them as well, and be wrong.
    rows = [  # (ramp height, platform height, slope, label)
        (0.1598, 0.122, 0.407, 1), (0.122, 0.122, 0.407, 1), (0.185, 0.2, 0.408, 1),
        (0.116, 0.161, 0.407, 0), (0.092, 0.122, 0.408, 0), (0.2378, 0.2, 0.07, 1),
        (0.1992, 0.161, 0.698, 0), (0.1603, 0.122, 0.553, 0), (0.2379, 0.2, 0.48, 1),
        (0.1994, 0.161, 0.516, 0),
    ]  # fmt: skip
    examples = [
        {
            "id": f"e{k}",
            "label": label,
            "facts": [
                ["ramp", f"e{k}", f"r{k}"],
                ["platform", f"e{k}", f"p{k}"],
                ["height", f"r{k}", hr],
                ["height", f"p{k}", hp],
                ["slope", f"r{k}", slope],
            ],
        }
        for k, (hr, hp, slope, label) in enumerate(rows)
    ]
    theory = learn(parse_examples({"target": "useful", "examples": examples}))
    found = comparisons(theory)
    assert ("slope", "ramp", "<", "const", None) in found
    assert not any(c[2] == "<" and c[3] == "height" for c in found)
    loose = learn(
        parse_examples({"target": "useful", "examples": examples}), ILPConfig(resolution=0.0)
    )
    assert any(c[2] == "<" and c[3] == "height" for c in comparisons(loose))  # the rounding cut


def _group_examples(rows):
    """A board and a group of parts: the board works when it is longer than its
    largest part by more than 0.3 (id, label, board length, the parts' largest size)."""
    examples = []
    for ident, label, length, size in rows:
        board, parts = f"{ident}_board", f"{ident}_parts"
        facts = (
            ("board", (ident, board)),
            ("parts", (ident, parts)),
            ("length", (board, length)),
            ("size", (parts, size)),
        )
        examples.append(Example(ident, label, facts))
    return examples


GROUPED = [
    ("e0", 1, 0.45, 0.07),
    ("e1", 0, 0.36, 0.07),
    ("e2", 1, 0.36, 0.04),
    ("e3", 0, 0.32, 0.04),
    ("e4", 1, 0.40, 0.05),
    ("e5", 0, 0.34, 0.05),
]


def test_kinds_declared_comparable_are_compared_with_a_margin_and_no_others():
    examples = _group_examples(GROUPED)
    alone = learn(ExampleSet("useful", tuple(examples)))
    assert alone.train_accuracy < 1.0  # no threshold on the length separates these
    declared = ExampleSet("useful", tuple(examples), comparable={"length": frozenset({"size"})})
    theory = learn(declared)
    assert theory.train_accuracy == 1.0
    assert comparisons(theory) == {("length", "board", ">", "size", "parts")}
    (cut,) = [c.offset for c in theory.clauses[0].clause.body if isinstance(c, Comparison)]
    assert 0.29 < cut < 0.31
    # The declared kind goes on the right, whichever fact was bound first.
    (seed,) = _group_examples(GROUPED[:1])
    size_first = Example(seed.id, 1, tuple(reversed(seed.facts)))
    bottom = bottom_clause(
        size_first, infer_modes([size_first]), "useful", comparable={"length": {"size"}}
    )
    margins = [t for t in bottom.tests if t.kind is Kind.MARGIN]
    assert margins and all(
        (bottom.kind_of[t.left], bottom.kind_of[t.right]) == ("length", "size") for t in margins
    )
    # How much longer than its parts the board must be: no bound on how much longer it may be.
    assert {(t.factor, t.op.value) for t in margins} == {(1, ">"), (2, ">"), (3, ">")}


def test_comparable_kinds_are_compared_between_two_objects_not_within_one():
    seed = Example(
        "e0",
        1,
        (
            ("hook", ("e0", "e0_h")),
            ("tube", ("e0", "e0_t")),
            ("tip", ("e0_h", 0.06)),
            ("width", ("e0_h", 0.03)),
            ("width", ("e0_t", 0.25)),
        ),
    )
    bottom = bottom_clause(seed, infer_modes([seed]), "useful", comparable={"tip": {"width"}})
    crossed = [t for t in bottom.tests if t.right is not None and t.left is not None]
    pairs = {(str(t.left), str(t.right)) for t in crossed if bottom.kind_of[t.left] == "tip"}
    owners = {name for _, name in pairs}
    assert owners and all(name.endswith("t") for name in owners), pairs  # the tube's width


def test_a_declaration_of_comparable_kinds_travels_with_the_examples():
    declared = ExampleSet(
        "useful", tuple(_group_examples(GROUPED)), comparable={"length": frozenset({"size"})}
    )
    again = parse_examples(declared.to_json())
    assert again.comparable == {"length": frozenset({"size"})}
    assert learn(again).clauses == learn(declared).clauses
    with pytest.raises(InputError, match="'comparable' maps kinds"):
        parse_examples({**declared.to_json(), "comparable": {"length": "size"}})


def test_a_margin_may_weigh_a_comparable_number_at_a_multiple():
    # Two parts side by side: the board must be longer than twice the largest by 0.28.
    # No threshold, and no margin of one part, separates these.
    rows = [
        ("e0", 1, 0.43, 0.07),
        ("e1", 0, 0.41, 0.07),
        ("e2", 1, 0.37, 0.04),
        ("e3", 0, 0.35, 0.04),
        ("e4", 1, 0.39, 0.05),
        ("e5", 0, 0.37, 0.05),
    ]
    declared = ExampleSet(
        "useful", tuple(_group_examples(rows)), comparable={"length": frozenset({"size"})}
    )
    theory = learn(declared)
    assert theory.train_accuracy == 1.0
    (comp,) = [c for c in theory.clauses[0].clause.body if isinstance(c, Comparison)]
    assert comp.factor == 2 and 0.27 < comp.offset < 0.29, str(theory)
    assert str(comp).startswith("Lb > 2 * Sp + 0.2")
