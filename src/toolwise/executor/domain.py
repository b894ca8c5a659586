"""The a-priori STRIPS domain of the robot's behaviours, for any scene.

Types follow the object kinds (``stick`` and ``box`` are ``item``s, which the
gripper can hold); the actions are the models of the registered behaviours
(:data:`~toolwise.executor.actions.BEHAVIOURS`), with ``goto`` between
rooms only for scenes that have rooms, and ``put_on`` only for scenes with
trays. A problem may ship its own PDDL of
the same actions (``problems/stick_tube/apriori.pddl``); a test keeps the
two the same.
"""

from __future__ import annotations

from toolwise.executor.actions import BEHAVIOURS, ROOM_ACTIONS, TRAY_ACTIONS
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


def apriori_domain(name: str = "toolwise", rooms: bool = False, trays: bool = False) -> Domain:
    """Return the domain of the a-priori behaviours (with ``goto`` when there are
    rooms, and ``put_on`` when there are trays)."""
    left_out = (set() if rooms else ROOM_ACTIONS) | (set() if trays else TRAY_ACTIONS)
    actions = tuple(model for key, (model, _) in BEHAVIOURS.items() if key not in left_out)
    on = (Signature("on", ("object", "object")),) if trays else ()
    return Domain(
        name,
        TYPES,
        (("robot", "agent"), ("gripper", "hand")),
        (
            Signature("holding", ("agent", "item")),
            Signature("empty", ("hand",)),
            Signature("in", ("item", "tube")),
            Signature("at", ("object", "room")),
            *on,
        ),
        (
            Signature("length", ("object",)),
            Signature("width", ("object",)),
            Signature("height", ("object",)),
        ),
        actions,
    )
