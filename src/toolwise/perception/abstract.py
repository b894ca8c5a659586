"""From primitive state to abstract state: every registered predicate, evaluated.

The abstract state holds every true ground atom of the registered predicates
over the scene's objects (closed world: what is not listed is false), the
symbolic attributes as atoms (``colour(stick1,red)``,
``orientation(tray1,up)``) and the numeric attributes as values
(``length(stick1) = 0.43``). The attributes are the background facts the
Generaliser learns from later.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from itertools import product

from toolwise.core.logic import Atom, Const, Func
from toolwise.core.primitive import PrimitiveState
from toolwise.core.state import AbstractState
from toolwise.perception.predicates import GRIPPER, PREDICATES, ROBOT, ROOM, PredicateDef, View
from toolwise.world.scene import SceneSpec


def abstract_state(
    scene: SceneSpec,
    state: PrimitiveState,
    predicates: Iterable[str] | None = None,
    *,
    attributes: bool = True,
) -> AbstractState:
    """Return the abstract state of ``scene`` in primitive state ``state``.

    Args:
        scene: the scene's specs (object kinds, sizes, rooms).
        state: the primitive state to read.
        predicates: names of the predicates to evaluate (all registered ones by default).
        attributes: include colour, orientation and the numeric attributes.
    """
    view = View(scene, state)
    names = list(PREDICATES) if predicates is None else list(predicates)
    atoms: list[Atom] = []
    for name in names:
        definition = PREDICATES[name]
        for args in arguments(scene, definition):
            if definition.holds(view, *args):
                atoms.append(Atom(name, tuple(Const(a) for a in args)))
    values: dict[Func, int | float] = {}
    if attributes:
        symbols, values = attribute_facts(scene)
        atoms.extend(symbols)
    return AbstractState(atoms, values)


def arguments(scene: SceneSpec, definition: PredicateDef) -> Iterator[tuple[str, ...]]:
    """Yield every tuple of names whose kinds fit the predicate's arguments."""
    pools = [_names_of(scene, kinds) for kinds in definition.arg_kinds]
    for combo in product(*pools):
        if len(set(combo)) == len(combo):
            yield combo


def _names_of(scene: SceneSpec, kinds: frozenset[str]) -> list[str]:
    out = [o.name for o in scene.objects if o.kind.value in kinds]
    if ROBOT in kinds:
        out.append(scene.robot.name)
    if GRIPPER in kinds:
        out.append(GRIPPER)
    if ROOM in kinds:
        out.extend(r.name for r in scene.rooms)
    return out


def attribute_facts(scene: SceneSpec) -> tuple[list[Atom], dict[Func, int | float]]:
    """Return the symbolic attributes as atoms and the numeric ones as values."""
    atoms: list[Atom] = []
    values: dict[Func, int | float] = {}
    for obj in scene.objects:
        for key, symbol in obj.symbols().items():
            atoms.append(Atom(key, (Const(obj.name), Const(symbol))))
        for key, value in obj.attributes().items():
            values[Func(key, (Const(obj.name),))] = value
    return atoms, values
