"""Goal regions: the object poses in which literals hold, through the predicate definitions.

A novel behaviour's effects are literals such as ``not in(reward,tube1)``.
For the Motion Generator they become a test on the moved object's floor pose:
put the object there in a copy of the observed state and evaluate each
literal's predicate. Contact is not part of a pose, so the ``touching``
predicate is not allowed here.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import replace

from toolwise.core.errors import InputError
from toolwise.core.logic import Const, Literal
from toolwise.core.primitive import PrimitiveState, quat_from_yaw
from toolwise.perception.predicates import PREDICATES, View
from toolwise.world.scene import SceneSpec

Pose = tuple[float, float, float]


def object_region(
    scene: SceneSpec,
    state: PrimitiveState,
    obj: str,
    literals: Sequence[Literal],
    settle_m: float = 0.0,
) -> Callable[[Pose], bool]:
    """Return a test of whether ``literals`` hold with ``obj`` moved to a floor pose.

    With ``settle_m``, they must also hold with the object ``settle_m`` back
    toward where it starts, turned as it is and as it started: the effect
    must be reached with room to spare, not on its very edge. Turned as it
    started too, since a box turned by a radian just out of a tube's mouth
    pokes a corner out even 8 cm back, and squares up again as it is taken.
    """
    checks = []
    for lit in literals:
        name = lit.atom.predicate
        if name not in PREDICATES or name == "touching":
            raise InputError(f"{lit}: no pose of an object decides {name!r}")
        args = tuple(str(a.value) if isinstance(a, Const) else str(a) for a in lit.atom.args)
        checks.append((PREDICATES[name], args, lit.positive))
    start = state.body(obj)
    others = tuple(b for b in state.bodies if b.name != obj)

    def holds_at(pose: Pose) -> bool:
        moved = replace(
            start, position=(pose[0], pose[1], start.z), quaternion=quat_from_yaw(pose[2])
        )
        view = View(scene, replace(state, bodies=(*others, moved)))
        return all(d.holds(view, *args) == positive for d, args, positive in checks)

    def region(pose: Pose) -> bool:
        if not holds_at(pose):
            return False
        if settle_m <= 0:
            return True
        dx, dy = pose[0] - start.x, pose[1] - start.y
        travelled = math.hypot(dx, dy)
        if travelled < 1e-9:
            return True
        back = min(settle_m, travelled) / travelled
        x, y = pose[0] - dx * back, pose[1] - dy * back
        turned = holds_at((x, y, pose[2]))
        return turned and (pose[2] == start.yaw or holds_at((x, y, start.yaw)))

    return region
