"""From a scene and what the robot perceives to a STRIPS task it can plan for.

Objects become PDDL objects of the type named after their kind (when the
domain declares it); the abstract state, restricted to the domain's
predicates, becomes the initial state; attributes the domain declares as
functions become its values. The same function gives the Executor the
observed state to monitor a plan against.
"""

from __future__ import annotations

from toolwise.core.errors import InputError
from toolwise.core.logic import Condition, Const
from toolwise.core.state import AbstractState
from toolwise.core.syntax import parse_conditions
from toolwise.strips.domain import Domain, Problem
from toolwise.strips.model import OBJECT
from toolwise.world.scene import SceneSpec


def scene_objects(scene: SceneSpec, domain: Domain) -> tuple[tuple[str, str], ...]:
    """Return the scene's objects typed by the domain (untyped kinds are left out)."""
    declared = {child for child, _ in domain.types} | {OBJECT}
    constants = {name for name, _ in domain.constants}
    objects: list[tuple[str, str]] = [
        (o.name, o.kind.value)
        for o in scene.objects
        if o.kind.value in declared and o.name not in constants
    ]
    if "room" in declared:
        objects += [(r.name, "room") for r in scene.rooms]
    return tuple(objects)


def observed_state(
    domain: Domain, objects: tuple[tuple[str, str], ...], state: AbstractState
) -> AbstractState:
    """Restrict ``state`` to the domain's predicates, functions and objects."""
    known = {name for name, _ in objects} | {name for name, _ in domain.constants}
    predicates = {sig.name for sig in domain.predicates}
    functions = {sig.name for sig in domain.functions}
    atoms = [
        a
        for a in state.atoms
        if a.predicate in predicates
        and all(isinstance(x, Const) and x.value in known for x in a.args)
    ]
    values = {
        f: v
        for f, v in state.values.items()
        if f.name in functions and all(isinstance(x, Const) and x.value in known for x in f.args)
    }
    return AbstractState(atoms, values)


def task_for(
    scene: SceneSpec, domain: Domain, goal: str | tuple[Condition, ...], state: AbstractState
) -> Problem:
    """Return the STRIPS problem of reaching ``goal`` in ``scene`` from ``state``."""
    conditions = parse_conditions(goal, source="--goal") if isinstance(goal, str) else goal
    if not conditions:
        raise InputError("the goal is empty")
    objects = scene_objects(scene, domain)
    return Problem(
        f"{scene.name}-task",
        domain,
        objects,
        observed_state(domain, objects, state),
        tuple(conditions),
    )
