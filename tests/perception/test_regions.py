"""Goal regions: the poses of an object in which a behaviour's effects hold."""

import math

from toolwise.core.logic import Atom, Const, Literal
from toolwise.core.primitive import BodyState, GripperState, PrimitiveState, quat_from_yaw
from toolwise.perception.regions import object_region
from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.scene import SceneSpec

TUBE = ObjectSpec("tube1", Kind.TUBE, 1.5, 0.0, 0.5, 0.1, 0.08, yaw=math.pi / 2)
REWARD = ObjectSpec("reward", Kind.BOX, 1.5, 0.0, 0.06, 0.06, 0.06)
SCENE = SceneSpec("hand", (TUBE, REWARD))
OUT = Literal(Atom("in", (Const("reward"), Const("tube1"))), False)


def start() -> PrimitiveState:
    bodies = (
        BodyState("robot", (0.0, 0.0, 0.0), quat_from_yaw(0.0)),
        BodyState("tube1", (1.5, 0.0, 0.0), quat_from_yaw(math.pi / 2)),
        BodyState("reward", (1.5, 0.0, 0.0), quat_from_yaw(0.0)),
    )
    return PrimitiveState(0.0, bodies, GripperState(0.0, 0.1, False, None), frozenset())


def test_room_to_spare_does_not_hang_on_how_the_object_is_turned():
    reached = object_region(SCENE, start(), "reward", [OUT])
    aim = object_region(SCENE, start(), "reward", [OUT], settle_m=0.08)
    # Turned by a radian just past the mouth (the tube ends at y = -0.25): out,
    # and 8 cm back a corner still pokes out; squared up there, it is in.
    turned = (1.5, -0.315, 1.0)
    assert reached(turned)
    assert not aim(turned)
    assert aim((1.5, -0.40, 1.0)) and aim((1.5, -0.40, 0.0))  # well out, either way round
    assert not aim((1.5, -0.30, 0.0))  # squared up just past the mouth: no room to spare
