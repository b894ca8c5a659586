"""The a-priori actions: each action's STRIPS model, and the behaviour that carries it out.

* ``pickup``, ``drop`` and ``goto``: :mod:`toolwise.executor.behaviours`;
* ``put_on(Obj,Tray)``, a held object put down on a tray:
  :mod:`toolwise.executor.placing`.

``goto`` is for scenes with rooms, ``put_on`` for scenes with trays
(:func:`toolwise.executor.domain.apriori_domain`).
"""

from __future__ import annotations

from toolwise.executor.behaviours import Behaviour, drop, goto_between_rooms, pickup
from toolwise.executor.models import DROP_MODEL, GOTO_MODEL, PICKUP_MODEL, PUT_ON_MODEL
from toolwise.executor.placing import put_on
from toolwise.strips.model import ActionModel

# action name -> (its STRIPS model, the behaviour that carries it out)
BEHAVIOURS: dict[str, tuple[ActionModel, Behaviour]] = {
    "pickup": (PICKUP_MODEL, pickup),
    "drop": (DROP_MODEL, drop),
    "goto": (GOTO_MODEL, goto_between_rooms),
    "put_on": (PUT_ON_MODEL, put_on),
}
ROOM_ACTIONS = frozenset({"goto"})  # only scenes with rooms need these
TRAY_ACTIONS = frozenset({"put_on"})  # only scenes with trays need these
