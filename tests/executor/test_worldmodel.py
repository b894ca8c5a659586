"""The executor's picture of the world: what is in the way, and what moves with the robot."""

from tests.world.helpers import empty_scene
from toolwise.executor.worldmodel import carried, workspace
from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.sim import Simulator


def test_loads_on_a_held_tray_move_with_it_and_are_not_obstacles():
    tray = ObjectSpec("tray1", Kind.TRAY, 1.0, 0.0, 0.4, 0.3, 0.05, rim=0.02)
    on_tray = ObjectSpec("item1", Kind.BOX, 1.05, 0.05, 0.05, 0.05, 0.05, z=0.01)
    on_floor = ObjectSpec("item2", Kind.BOX, 1.0, 0.6, 0.05, 0.05, 0.05)
    scene = empty_scene(tray, on_tray, on_floor)
    state = Simulator(scene).advance(0.3)
    assert carried(scene, state, "tray1") == {"item1"}
    names = {r.name.split("#")[0] for r in workspace(scene, state).obstacles}
    assert {"tray1", "item1", "item2"} <= names
