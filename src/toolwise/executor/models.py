"""The STRIPS models of the a-priori behaviours: what pickup, drop, goto and put_on do.

:mod:`toolwise.executor.actions` pairs each with the behaviour that
carries it out.
"""

from __future__ import annotations

from toolwise.core.logic import Atom, Var
from toolwise.core.syntax import parse_atom, parse_conditions
from toolwise.strips.model import ActionModel, Parameter


def _model(name: str, params: str, pre: str, add: str, delete: str, free: str = "") -> ActionModel:
    def typed(text: str) -> tuple[Parameter, ...]:
        out = []
        for item in filter(None, (p.strip() for p in text.split(","))):
            var, _, typ = item.partition(" - ")
            out.append(Parameter(Var(var.strip()), typ.strip() or "object"))
        return tuple(out)

    def atoms(text: str) -> tuple[Atom, ...]:
        return tuple(parse_atom(a.strip()) for a in text.split(";") if a.strip())

    return ActionModel(
        name, typed(params), parse_conditions(pre), atoms(add), atoms(delete), typed(free)
    )


PICKUP_MODEL = _model(
    "pickup",
    "Obj - item",
    "empty(gripper), not in(Obj,Tube)",
    "holding(robot,Obj)",
    "empty(gripper)",
    free="Tube - tube",
)
GOTO_MODEL = _model(
    "goto", "From - room, To - room", "at(robot,From)", "at(robot,To)", "at(robot,From)"
)
DROP_MODEL = _model(
    "drop", "Obj - item", "holding(robot,Obj)", "empty(gripper)", "holding(robot,Obj)"
)
PUT_ON_MODEL = _model(
    "put_on",
    "Obj - item, Tray - tray",
    "holding(robot,Obj)",
    "on(Obj,Tray); empty(gripper)",
    "holding(robot,Obj)",
)
