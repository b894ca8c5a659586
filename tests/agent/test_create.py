"""Making a tool: within the learned bounds, with room to spare."""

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
