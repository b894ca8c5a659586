"""Carrying on a tray: which motions keep the loads on, and the attempt (slow).

The robot takes the tray by its handle with the loads on it, measures what
its primitives do to them, and carries them through the doorway with those
that keep them on. A tray with no rim loses its loads, and says so.
"""

import json

import pytest

from tests.manipulation.test_attempt import attempt as attempt_problem
from toolwise.core.errors import InputError
from toolwise.core.logic import Atom, Const, Literal
from toolwise.executor.behaviours import Context
from toolwise.executor.calibration import default_primitives
from toolwise.manipulation.carrying import attempt_carry, kept, riders_on, run_carry_experiments
from toolwise.motion.geometry import ROBOT_FOOTPRINT
from toolwise.problems.tray.scene import loaded, make_scene
from toolwise.world.sim import Simulator


def measured(seed, tray):
    scene = loaded(make_scene(seed), tray)
    sim = Simulator(scene)
    ctx = Context(sim, scene, default_primitives(), None)
    riders = riders_on(ctx, tray, sim.observe())
    return riders, run_carry_experiments(scene.object(tray), riders, seed=seed)


def test_the_loads_are_put_on_the_tray_and_a_small_tray_is_refused():
    scene = loaded(make_scene(2), "tray2")
    sim = Simulator(scene)
    ctx = Context(sim, scene, default_primitives(), None)
    assert {spec.name for spec, _ in riders_on(ctx, "tray2", sim.observe())} == {
        f"item{i}" for i in range(1, 6)
    }
    tiny = make_scene(2)
    from dataclasses import replace

    small = replace(tiny.object("tray1"), length=0.1, width=0.1)
    tiny = replace(tiny, objects=tuple(small if o.name == "tray1" else o for o in tiny.objects))
    with pytest.raises(InputError, match="too small"):
        loaded(tiny, "tray1")
    with pytest.raises(InputError, match="not a tray"):
        loaded(make_scene(2), "item1")


@pytest.mark.slow
def test_a_rimmed_tray_keeps_its_loads_where_a_flat_one_loses_them():
    _, rimmed = measured(2, "tray2")  # upright, a 3.5 cm rim
    _, flat = measured(2, "tray1")  # no rim
    assert len(rimmed) == len(flat) == 8
    assert {p.name for p in kept(rimmed)} >= {"forward", "forward-left", "reverse"}
    assert len(kept(flat)) < len(kept(rimmed))
    # With the tray in its grip the robot still drives: a forward run moves it ahead.
    forward = next(p for p in rimmed if p.name == "forward")
    assert forward.mean.dx > 0.1 and forward.samples > 1
    assert measured(2, "tray2")[1] == rimmed  # seeded: the same measurements again


def test_a_plate_footprint_covers_the_whole_tray():
    import numpy as np

    plate = ROBOT_FOOTPRINT.with_plate(0.44, 0.32, 0.3)
    row = ROBOT_FOOTPRINT.with_tool(0.44, 0.32, 0.3)

    def covered(footprint, x, y):
        return any(np.hypot(x - dx, y - dy) <= r + 1e-9 for dx, dy, r in footprint.discs)

    edges = [(0.3 + 0.44 * k / 20, side * 0.16) for k in range(21) for side in (-1, 1)]
    assert all(covered(plate, x, y) for x, y in edges)
    assert not all(covered(row, x, y) for x, y in edges)


def _at_room2():
    items = (Const(f"item{i}") for i in range(1, 6))
    return tuple(Literal(Atom("at", (item, Const("room2"))), True) for item in items)


def test_loads_not_on_the_tray_are_named():
    scene = make_scene(2)  # the loads lie about the room
    sim = Simulator(scene)
    ctx = Context(sim, scene, default_primitives(), None)
    result = attempt_carry(ctx, "tray2", _at_room2())
    assert not result.success
    assert "item1" in result.reason and "must be on tray2 first" in result.reason


def attempt(*args):
    return attempt_problem(*args, problem="tray")


@pytest.mark.slow
def test_the_rivals_tray_carries_the_loads_to_the_other_room(tmp_path):
    knowledge = tmp_path / "knowledge.json"
    code, report, err = attempt("--seed", "2", "--tool", "tray2", "--knowledge", str(knowledge))
    assert code == 0, err
    assert report["success"] and report["effects"][0] == "at(item1,room2)"
    assert len(report["primitives"]) == 8 and "forward" in report["carrying_primitives"]
    # What it measured is kept, and read back the next time instead of measured again.
    (entry,) = json.loads(knowledge.read_text())["carry_primitives"]
    assert entry["tool"] == "tray2" and len(entry["load_sizes_m"]) == 5
    code, again, err = attempt("--seed", "2", "--tool", "tray2", "--knowledge", str(knowledge))
    assert code == 0, err
    assert again["primitives"] == report["primitives"]


@pytest.mark.slow
def test_a_tray_with_no_rim_fails_with_the_reason():
    code, report, err = attempt("--seed", "2", "--tool", "tray1")
    assert code == 1 and not report["success"]
    # The loads slide about on a smooth plate: off it while loading, or while carrying.
    said = report["reason"]
    assert "keeps the load" in said or "fell off" in said or "did not come to rest" in said


def test_a_stick_is_not_a_tray():
    code, _, err = attempt("--seed", "2", "--tool", "item1")
    assert code == 2 and "carried the load on" in err and "of its kind" in err
