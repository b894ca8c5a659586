"""The a-priori STRIPS domain of the robot's behaviours, for any scene.

Types follow the object kinds (``stick`` and ``box`` are ``item``s, which the
gripper can hold); the actions are the models of the registered behaviours
(:data:`~toolwise.executor.behaviours.BEHAVIOURS`), with ``goto`` between
rooms only for scenes that have rooms. A problem may ship its own PDDL of
the same actions (``problems/stick_tube/apriori.pddl``); a test keeps the
two the same.
"""

from __future__ import annotations

from toolwise.executor.behaviours import BEHAVIOURS, ROOM_ACTIONS
from toolwise.strips.domain import Domain, Signature

TYPES = (
    ("item", "object"),
    ("stick", "item"),
    ("box", "item"),
    ("tube", "object"),
    ("tray", "object"),
    ("ramp", "object"),
    ("platform", "object"),
    ("wall", "object"),
    ("agent", "object"),
    ("hand", "object"),
    ("room", "object"),
)


def apriori_domain(name: str = "toolwise", rooms: bool = False) -> Domain:
    """Return the domain of the a-priori behaviours (with ``goto`` when there are rooms)."""
    actions = tuple(
        model for key, (model, _) in BEHAVIOURS.items() if rooms or key not in ROOM_ACTIONS
    )
    return Domain(
        name,
        TYPES,
        (("robot", "agent"), ("gripper", "hand")),
        (
            Signature("holding", ("agent", "item")),
            Signature("empty", ("hand",)),
            Signature("in", ("item", "tube")),
            Signature("at", ("object", "room")),
        ),
        (
            Signature("length", ("object",)),
            Signature("width", ("object",)),
            Signature("height", ("object",)),
        ),
        actions,
    )
