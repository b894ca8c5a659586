"""Making a tool: within the learned bounds, with room to spare."""

import pytest

from toolwise.agent.create import _made, _safer
from toolwise.world.objects import Kind, ObjectSpec

RANGES = {"length": (0.25, 1.4, 0.04), "width": (0.015, 0.16, 0.01)}


def test_a_second_bracket_is_kept_where_what_can_be_made_allows():
    # length > 0.55 + one bracket, width < 0.083 - one bracket, as _bounds gives them
    bounds = {"length": (0.59, 1.4), "width": (0.015, 0.073)}
    assert _safer(bounds, RANGES) == {"length": (0.63, 1.4), "width": (0.015, 0.063)}
    tight = {"length": (0.59, 0.62), "width": (0.015, 0.073)}
    assert _safer(tight, RANGES)["length"] == (0.59, 0.62), "no room for a second: kept as is"


def test_the_made_tool_is_as_near_the_one_at_hand_as_the_room_to_spare_allows():
    wide = ObjectSpec("stick1", Kind.STICK, 0.0, 0.0, 0.4, 0.09, 0.03)
    bounds = {"length": (0.59, 1.4), "width": (0.015, 0.073)}
    made = _made("stick", bounds, {}, {"stick1": wide}, _safer(bounds, RANGES))
    assert made is not None and (made.length, made.width) == (0.63, 0.063)
    narrow = ObjectSpec("stick1", Kind.STICK, 0.0, 0.0, 0.8, 0.03, 0.03)
    made = _made("stick", bounds, {}, {"stick1": narrow}, _safer(bounds, RANGES))
    assert made is not None and (made.length, made.width) == (0.8, 0.03), "already inside"


def test_bounds_of_a_precondition_that_scales_the_other_side_either_way_round():
    from toolwise.agent.create import _bounds
    from toolwise.core.logic import Const, Func, Var
    from toolwise.core.state import AbstractState
    from toolwise.core.syntax import parse_condition

    trays = {"length": (0.1, 0.7, 0.02)}
    state = AbstractState((), {Func("length", (Const("b1"),)): 0.07})
    theta = {Var("Box"): Const("b1")}
    for text in ("length(Tray) > 2 * length(Box) + 0.29", "length(Tray) > 2.0 * length(Box)"):
        test = parse_condition(text)
        bounds, _, why = _bounds([test], Var("Tray"), theta, state, trays, {})
        assert bounds is not None, why
        least = 0.43 if test.offset else 0.14
        assert bounds["length"][0] == pytest.approx(least + 0.02)  # and one bracket to spare
    # The tool on the right, scaled: length(Box) < 0.5 * length(Tray) - 0.1 asks a
    # tray longer than (0.07 + 0.1) / 0.5.
    test = parse_condition("length(Box) < 0.5 * length(Tray) - 0.1")
    bounds, _, _ = _bounds([test], Var("Tray"), theta, state, trays, {})
    assert bounds["length"][0] == pytest.approx(0.34 + 0.02)


def test_a_hook_is_not_made_where_the_precondition_asks_how_it_lies():
    from toolwise.agent.create import _bounds
    from toolwise.core.logic import Var
    from toolwise.core.state import AbstractState
    from toolwise.core.syntax import parse_condition

    hooks = {"length": (0.35, 1.0, 0.04), "tip": (0.015, 0.17, 0.015)}
    toward = parse_condition("toward(Hook,Tube)")
    bounds, _, why = _bounds([toward], Var("Hook"), {}, AbstractState(()), hooks, {})
    assert bounds is None and why == "toward(Hook,Tube) is about the tool, and cannot be made"
