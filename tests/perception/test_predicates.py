"""Abstract predicates on hand-placed states, and on settled simulated ones."""

import math

from toolwise.core.primitive import BodyState, GripperState, PrimitiveState, quat_from_yaw
from toolwise.perception.abstract import abstract_state
from toolwise.perception.predicates import PREDICATES
from toolwise.world.objects import TRAY_PLATE, Kind, ObjectSpec
from toolwise.world.scene import Room, SceneSpec
from toolwise.world.sim import Simulator

TUBE = ObjectSpec("tube1", Kind.TUBE, 1.5, 0.0, 0.5, 0.1, 0.08, yaw=math.pi / 2)
REWARD = ObjectSpec("reward", Kind.BOX, 1.5, 0.0, 0.06, 0.06, 0.06)
TRAY = ObjectSpec("tray1", Kind.TRAY, -1.0, 1.0, 0.4, 0.3, 0.05, rim=0.03)
BOX = ObjectSpec("box1", Kind.BOX, -1.0, -1.0, 0.05, 0.05, 0.05)
SCENE = SceneSpec(
    "hand",
    (TUBE, REWARD, TRAY, BOX),
    rooms=(Room("room1", -3, 0, -3, 3), Room("room2", 0, 3, -3, 3)),
)


def body(name, x, y, z=0.0, yaw=0.0):
    return BodyState(name, (x, y, z), quat_from_yaw(yaw))


def facts(reward=(1.5, 0.0, 0.0), box=(-1.0, -1.0, 0.0), held=None, contacts=()):
    state = PrimitiveState(
        0.0,
        (
            body("robot", 0.0, 0.0),
            body("tube1", 1.5, 0.0, yaw=math.pi / 2),
            body("reward", *reward),
            body("tray1", -1.0, 1.0),
            body("box1", *box),
        ),
        GripperState(0.0, 0.1, held is not None, held),
        frozenset(contacts),
    )
    return {str(a) for a in abstract_state(SCENE, state).atoms}


def test_a_reward_in_and_out_of_the_tube():
    assert "in(reward,tube1)" in facts()
    assert "in(reward,tube1)" not in facts(reward=(1.5, 0.4, 0.0))  # pushed out of an end
    assert "in(reward,tube1)" not in facts(reward=(1.8, 0.0, 0.0))  # beside the tube
    assert "in(reward,tube1)" not in facts(reward=(1.5, 0.0, 0.2))  # on the roof


def test_objects_on_and_off_a_tray():
    assert "on(box1,tray1)" in facts(box=(-0.95, 1.05, TRAY_PLATE))
    assert "on(box1,tray1)" not in facts(box=(-1.5, 1.0, 0.0))  # on the floor beside
    assert "on(box1,tray1)" not in facts(box=(-0.95, 1.05, 0.2))  # held above it


def test_holding_and_empty_are_exclusive():
    assert {"empty(gripper)"} <= facts() and not any(f.startswith("holding") for f in facts())
    held = facts(held="box1", box=(0.3, 0.0, 0.05))
    assert "holding(robot,box1)" in held and "empty(gripper)" not in held


def test_rooms_proximity_and_contact():
    f = facts(box=(0.32, 0.0, 0.0), contacts=[("box1", "robot")])
    assert {"at(robot,room2)", "at(box1,room2)", "at(tray1,room1)"} <= f
    assert "next_to(box1,robot)" in f and "touching(box1,robot)" in f
    assert "next_to(box1,tray1)" not in f and "touching(box1,tray1)" not in f


def test_attributes_are_facts():
    state = abstract_state(
        SCENE,
        PrimitiveState(
            0.0,
            (
                body("robot", 0, 0),
                body("tube1", 1.5, 0, yaw=math.pi / 2),
                body("reward", 1.5, 0),
                body("tray1", -1, 1),
                body("box1", -1, -1),
            ),
            GripperState(0, 0.1, False),
        ),
    )
    assert state.attribute("length", "tube1") == 0.5 and state.attribute("rim", "tray1") == 0.03
    assert {"colour(reward,grey)", "orientation(tray1,up)"} <= {str(a) for a in state.atoms}


def test_a_box_dropped_onto_a_tray_in_the_simulator_is_on_it():
    tray = ObjectSpec("tray1", Kind.TRAY, 1.0, 1.0, 0.4, 0.3, 0.05, rim=0.03)
    box = ObjectSpec("box1", Kind.BOX, 1.0, 1.0, 0.05, 0.05, 0.05, on="tray1")
    scene = SceneSpec("drop", (tray, box))
    state = Simulator(scene).advance(1.0)
    assert "on(box1,tray1)" in {str(a) for a in abstract_state(scene, state).atoms}


def test_every_predicate_is_documented():
    for definition in PREDICATES.values():
        assert definition.holds.__doc__, definition.name
