"""A group of objects taken as a whole: how many, their total footprint, the largest.

A novel behaviour may be about several objects in one role (five loads
carried on a tray). The Generaliser should be able to say what the group
must be like, not what the third load must be like, so an example describes
a group by a few numbers about all of it, each a fact about the group:

* ``count``: how many objects are in it;
* ``area``: their total footprint, the sum of length times width (m^2). It
  shares its name, and so its numeric kind, with an object's own ``area``
  (a tray's), so that the two can be compared;
* ``size``: the largest side of any of them (m).

A group's ``size`` is a length, so it may be weighed against another
object's lengths, where that object is the larger: a tray longer than its
largest load by enough (:func:`comparable`). The Generaliser compares numbers
of one kind only unless told so.

In a learned action the group is its parameters, and each fact becomes a
function of them all: ``total_area(Box,Box2,Box3)``. An
:class:`~toolwise.core.state.AbstractState` works those out from the
objects' own ``length`` and ``width``, so the planner judges a grounding's
group as the Generaliser judged the examples'.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

# A group fact's name -> the function of the group's members it becomes in an action.
FUNCTIONS = {"count": "count_of", "area": "total_area", "size": "largest_size"}
# What those functions are worked out from: each member's own attributes.
MEMBER_ATTRIBUTES = ("length", "width")
# The SI unit of each group fact ("" for a count).
UNITS = {"count": "", "area": "m2", "size": "m"}


def group_values(sizes: Sequence[tuple[float, float]]) -> dict[str, float]:
    """The group facts of objects with these (length, width)s."""
    return {
        "count": float(len(sizes)),
        "area": sum(length * width for length, width in sizes),
        "size": max((max(length, width) for length, width in sizes), default=0.0),
    }


def comparable(
    attributes: Mapping[str, float], facts: Mapping[str, float], units: Mapping[str, str]
) -> dict[str, frozenset[str]]:
    """The group facts each of an object's ``attributes`` may be weighed against: those
    in the same unit (``units``: name -> SI unit) that the attribute exceeds in the
    group's ``facts``. A tool larger than its group raises the question how much
    larger it must be; a rim lower than the loads are large raises none."""
    out = {}
    for attribute, value in attributes.items():
        unit = units.get(attribute)
        against = frozenset(
            f
            for f, v in facts.items()
            if f != attribute and UNITS.get(f) and UNITS[f] == unit and value > v
        )
        if against:
            out[attribute] = against
    return out


def function_value(function: str, sizes: Sequence[tuple[float, float]]) -> float:
    """The value of one of :data:`FUNCTIONS`' functions for members of these sizes."""
    fact = next(f for f, name in FUNCTIONS.items() if name == function)
    return group_values(sizes)[fact]
