"""How the objects of an experiment lie against each other, as it is set up.

The Generaliser describes a trial by its objects' attributes; where it
matters how a tool lies against the others (which way a hook's tip faces,
against where the reward lies), it is told that too, as the perception box
sees it in the trial's own instance: the *pose relations* among the objects
described, those of the registered predicates in :data:`POSE_RELATIONS`
that hold at the start.
"""

from __future__ import annotations

from collections.abc import Mapping

from toolwise.core.primitive import BodyState, GripperState, PrimitiveState, quat_from_yaw
from toolwise.perception.abstract import arguments
from toolwise.perception.predicates import PREDICATES, View
from toolwise.world.scene import SceneSpec

POSE_RELATIONS = ("toward",)


def set_up(scene: SceneSpec) -> View:
    """The scene as it is set up: every object where its spec puts it, at rest."""
    bodies = [BodyState(o.name, (o.x, o.y, o.z), quat_from_yaw(o.yaw)) for o in scene.objects]
    robot = scene.robot
    bodies.append(BodyState(robot.name, (robot.x, robot.y, 0.0), quat_from_yaw(robot.yaw)))
    return View(scene, PrimitiveState(0.0, tuple(bodies), GripperState(0.0, 0.0, False)))


def pose_facts(view: View, described: Mapping[str, str]) -> tuple[tuple[str, tuple[str, str]], ...]:
    """The pose relations that hold among the ``described`` objects (name in the
    scene -> the constant that names it in the example), as facts."""
    out = []
    for name in POSE_RELATIONS:
        definition = PREDICATES[name]
        for a, b in arguments(view.scene, definition):
            if a in described and b in described and definition.holds(view, a, b):
                out.append((name, (described[a], described[b])))
    return tuple(out)
