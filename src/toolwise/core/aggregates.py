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

In a learned action the group is its parameters, and each fact becomes a
function of them all: ``total_area(Box,Box2,Box3)``. An
:class:`~toolwise.core.state.AbstractState` works those out from the
objects' own ``length`` and ``width``, so the planner judges a grounding's
group as the Generaliser judged the examples'.
"""

from __future__ import annotations

from collections.abc import Sequence

# A group fact's name -> the function of the group's members it becomes in an action.
FUNCTIONS = {"count": "count_of", "area": "total_area", "size": "largest_size"}
# What those functions are worked out from: each member's own attributes.
MEMBER_ATTRIBUTES = ("length", "width")


def group_values(sizes: Sequence[tuple[float, float]]) -> dict[str, float]:
    """The group facts of objects with these (length, width)s."""
    return {
        "count": float(len(sizes)),
        "area": sum(length * width for length, width in sizes),
        "size": max((max(length, width) for length, width in sizes), default=0.0),
    }


def function_value(function: str, sizes: Sequence[tuple[float, float]]) -> float:
    """The value of one of :data:`FUNCTIONS`' functions for members of these sizes."""
    fact = next(f for f, name in FUNCTIONS.items() if name == function)
    return group_values(sizes)[fact]
