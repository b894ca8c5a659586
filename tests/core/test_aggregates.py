"""A group of objects as a whole: its facts, and the functions a state works out."""

import pytest

from toolwise.core.aggregates import group_values
from toolwise.core.logic import Const, Func
from toolwise.core.state import AbstractState


def test_a_group_is_its_count_its_total_footprint_and_its_largest_side():
    values = group_values([(0.05, 0.04), (0.07, 0.03)])
    assert values["count"] == 2
    assert values["area"] == pytest.approx(0.05 * 0.04 + 0.07 * 0.03)
    assert values["size"] == 0.07


def test_a_state_works_group_functions_out_from_the_members_sizes():
    sizes = {"a": (0.05, 0.04), "b": (0.07, 0.03)}
    values = {
        Func(attr, (Const(o),)): v
        for o, lw in sizes.items()
        for attr, v in zip(("length", "width"), lw, strict=True)
    }
    state = AbstractState((), values)
    both = (Const("a"), Const("b"))
    assert state.value(Func("total_area", both)) == pytest.approx(0.0041)
    assert state.value(Func("largest_size", both)) == 0.07
    assert state.value(Func("count_of", both)) == 2
    assert state.value(Func("total_area", (Const("a"), Const("nobody")))) is None


def test_an_attribute_is_weighed_against_the_group_facts_in_its_unit_that_it_exceeds():
    from toolwise.core.aggregates import comparable

    facts = group_values([(0.05, 0.04), (0.07, 0.03)])  # size 0.07 m, area 0.0041 m2
    units = {"length": "m", "rim": "m", "area": "m2", "mass": "kg"}
    tray = {"length": 0.5, "rim": 0.02, "area": 0.2, "mass": 0.6}
    # The rim is lower than the largest load: no question of how much larger it must be.
    # The area is compared with the group's own area already, by its name.
    assert comparable(tray, facts, units) == {"length": frozenset({"size"})}
