"""Designed experiments: the tool of each trial made to halve what is still uncertain."""

import pytest

from toolwise.agent.design import Designer, Quantity
from toolwise.core.errors import InputError
from toolwise.world.objects import Kind, ObjectSpec

MAKEABLE = {"stick": {"length": (0.25, 1.4, 0.04), "width": (0.015, 0.16, 0.01)}}
ROLES = {"stick1": "stick", "tube1": "tube", "reward": "box"}


def tube(name, length, width):
    return ObjectSpec(name, Kind.TUBE, 1.6, 0.0, length, width, 0.08)


def stick(length, width):
    return ObjectSpec("stick1", Kind.STICK, 0.5, 1.0, length, width, 0.03, colour="red")


AT_HAND = [tube("tube_a", 0.36, 0.107), tube("tube_b", 0.70, 0.13), tube("tube_c", 0.53, 0.075)]


def designer(demo_stick=None, at_hand=AT_HAND, makeable=MAKEABLE):
    demonstrated = {
        "stick1": demo_stick or stick(0.935, 0.062),
        "tube1": tube("tube1", 0.59, 0.096),
    }
    return Designer("stick1", demonstrated, ROLES, makeable, {"tube": at_hand})


def run(d, works, budget=30):
    """Run the designer against a rule of the physics; the trials it made."""
    trials = []
    while (made := d.next()) is not None and len(trials) < budget:
        ident, chosen = made
        trials.append(chosen)
        d.tell(ident, int(works(chosen["stick1"], chosen["tube1"])))
    return trials


def physics(length_margin, width_margin):
    def works(s, t):
        return s.length - t.length >= length_margin and t.width - s.width >= width_margin

    return works


def test_it_brackets_each_quantity_within_its_tolerance_in_few_trials():
    d = designer()
    trials = run(d, physics(0.09, 0.003))
    length, width = d.quantities
    assert length.attribute == "length" and width.attribute == "width"
    # The stick's length less the tube's: the boundary 0.09 lies in the bracket.
    assert length.bad < 0.09 <= length.good and length.good - length.bad <= 0.04 + 1e-9
    # The stick's width less the opening's: the boundary -0.003 lies in it.
    assert width.good <= -0.003 < width.bad and width.bad - width.good <= 0.01 + 1e-9
    assert len(trials) <= 8


def test_each_trial_varies_one_quantity_and_keeps_the_others_as_demonstrated():
    d = designer()
    for chosen in run(d, physics(0.09, 0.003)):
        s, t = chosen["stick1"], chosen["tube1"]
        length_as_shown = abs((s.length - t.length) - (0.935 - 0.59)) < 1e-3
        width_as_shown = abs((t.width - s.width) - (0.096 - 0.062)) < 1e-3
        assert length_as_shown or width_as_shown
        assert s.name.startswith("made") and s.kind is Kind.STICK and s.colour == "red"


def test_the_other_objects_are_taken_from_those_at_hand_in_turn():
    trials = run(designer(), physics(0.09, 0.003))
    tubes = [c["tube1"].name for c in trials]
    assert len(set(tubes[:3])) == 3  # a margin is told from a threshold by tubes of many sizes


def test_a_quantity_that_does_not_matter_is_settled_at_the_end_of_what_can_be_made():
    d = designer()
    run(d, physics(0.09, -1.0))  # any width goes in
    width = d.quantities[1]
    assert width.bad is None
    assert width.settled(0.096)


def test_the_same_outcomes_give_the_same_designs():
    first = [c["stick1"] for c in run(designer(), physics(0.09, 0.003))]
    again = [c["stick1"] for c in run(designer(), physics(0.09, 0.003))]
    assert first == again


def test_a_trial_that_said_nothing_is_designed_again():
    d = designer()
    ident, first = d.next()
    d.tell(ident, None)
    _, again = d.next()
    length = d.quantities[0]
    assert length.tried == []
    assert first["stick1"].length - first["tube1"].length == pytest.approx(0.0)
    assert again["stick1"].length - again["tube1"].length == pytest.approx(0.0)


def test_what_cannot_be_made_is_refused_and_a_role_it_cannot_make_too():
    with pytest.raises(InputError, match="cannot make a stick"):
        designer(makeable={"ramp": {"height": (0.1, 0.3, 0.01)}})


def test_a_quantity_without_a_counterpart_is_halved_from_the_start():
    q = Quantity("mass", None, 0.1, 3.0, 0.1, good=2.0, down=True)
    assert q.next_value(0.0) == pytest.approx((2.0 + 0.1) / 2)
    q.tell(1.05, True)
    assert q.good == pytest.approx(1.05)
    assert q.next_value(0.0) == pytest.approx((1.05 + 0.1) / 2)
