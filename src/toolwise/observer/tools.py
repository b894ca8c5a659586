"""The tool of a novel behaviour, read off a trace in any vocabulary: what the robot
holds or works with, and how it used it.

The tool of a novel behaviour is the object the rival holds while it acts.
Which fact says so is not known by name: a domain may write
``holding(robot,stick)``, ``(holding ?o)`` or ``(carrying ?x)``. It is
found from the actions already explained instead (:func:`hold_in`). An
action that took hold of something added a fact about that object alone,
and took away a fact about no object at all: a free hand, written
``empty(gripper)`` or ``handempty``. That fact is the hold for as long as
it lasts, provided some action can take it away again. Going somewhere
also adds a fact about one object (``at(place2)``), but what it takes away
is about another object, so it is not a hold.

Where no explained action took hold (a tray taken by its handle, which no
action of the robot's does; a ramp pushed with the fingers), the project's
own vocabulary is read: the object ``holding`` names most often in the
window, or else the one the robot was ``touching`` most (:func:`tool_in`).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Sequence

from toolwise.core.logic import Atom, Const, Literal
from toolwise.core.state import AbstractState
from toolwise.core.usage import ToolUse


def objects_of(atom: Atom, constants: Iterable[str]) -> list[str]:
    """The objects ``atom`` names, the domain's constants left out."""
    fixed = set(constants)
    names = (str(x.value) if isinstance(x, Const) else str(x) for x in atom.args)
    return [n for n in names if n not in fixed]


def hold_in(
    explained: Sequence[Sequence[Literal]],
    state: AbstractState,
    constants: Iterable[str],
    deletable: frozenset[Atom],
) -> Atom | None:
    """The robot's hold on an object in ``state``: the fact the latest action that
    took hold of something added, while it still holds; None when there is none.

    ``explained`` is the effects of the actions explained so far, in order;
    ``deletable`` the facts some action of the domain can take away.
    """
    fixed = set(constants)
    for effects in reversed(explained):
        if not any(not e.positive and not objects_of(e.atom, fixed) for e in effects):
            continue  # it freed nothing of the robot's own
        for effect in effects:
            atom = effect.atom
            if (
                effect.positive
                and len(set(objects_of(atom, fixed))) == 1
                and atom in state.atoms
                and atom in deletable
            ):
                return atom
    return None


def tool_in(
    states: Sequence[AbstractState], hold: Atom | None, constants: Iterable[str]
) -> tuple[str | None, bool]:
    """The tool of a window of ``states``, and whether it was held: the object of
    ``hold`` when there is one, else as the project's own vocabulary says."""
    fixed = set(constants)
    if hold is not None:
        return objects_of(hold, fixed)[0], True
    held: Counter[str] = Counter()
    touched: Counter[str] = Counter()
    for state in states:
        for atom in state.atoms:
            names = [str(x.value) for x in atom.args if isinstance(x, Const)]
            if atom.predicate == "holding" and len(names) == 2:
                held[names[1]] += 1
            elif atom.predicate == "touching" and "robot" in names:
                other = [n for n in names if n != "robot"]
                if other and other[0] not in fixed:
                    touched[other[0]] += 1
    if held:
        return _top(held), True
    return (_top(touched) if touched else None), False


def interacts(state: AbstractState, tool: str, hold: Atom | None) -> bool:
    """Whether the robot still has ``tool`` in ``state``: its ``hold`` holds, or, in the
    project's own vocabulary, it holds or touches it."""
    if hold is not None:
        return hold in state.atoms
    for atom in state.atoms:
        if atom.predicate in ("holding", "touching"):
            names = {str(x.value) for x in atom.args if isinstance(x, Const)}
            if tool in names and "robot" in names:
                return True
    return False


def use_of(
    tool: str | None,
    held: bool,
    effects: tuple[Literal, ...],
    pre: tuple[Literal, ...],
    constants: set[str],
) -> ToolUse | None:
    """How the behaviour used its tool, read off its effects and what held before.

    The tool is what moved when the effects name it; the robot got somewhere
    over it when the effects are about the robot itself; it carried the
    effects' objects when something held before relates them to it; and
    otherwise, held, it moved them. None when none of these fits.
    """
    if tool is None:
        return None
    named = {str(a.value) for lit in effects for a in lit.atom.args if isinstance(a, Const)}
    about = named - constants
    if tool in about:
        return ToolUse.MOVED
    if named & constants:
        return ToolUse.SUPPORT
    for lit in pre:
        names = {str(a.value) for a in lit.atom.args if isinstance(a, Const)}
        if tool in names and names & about:
            return ToolUse.CARRIES
    return ToolUse.HELD if held else None


def _top(counts: Counter[str]) -> str:
    return sorted(counts.items(), key=lambda kv: (-kv[1], kv[0]))[0][0]
