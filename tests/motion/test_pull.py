"""Pulling with a hook: the Motion Generator swings the tip in behind the object
(a hand-made closed tube, no simulator)."""

import numpy as np
import pytest

from toolwise.core.errors import PlanningFailure
from toolwise.manipulation.working import held_tool
from toolwise.motion.generator import GeneratorConfig, plan_tool_motion
from toolwise.motion.geometry import Rect, Workspace
from toolwise.motion.holding import clear_of_object
from toolwise.motion.primitives import Displacement, uncalibrated
from toolwise.motion.tools import Contact, ToolPrimitive
from toolwise.world.objects import Kind, ObjectSpec

# A tube 0.4 m long along x at (1.5, 0), 0.25 m wide inside, walled up at +x;
# a 6 cm box against its -y wall, 8 cm short of the end wall.
LENGTH, PASSAGE, WALL = 0.4, 0.25, 0.01
WALLS = [
    Rect("tube#0", 1.5, PASSAGE / 2 + WALL, 0.0, LENGTH / 2, WALL),
    Rect("tube#1", 1.5, -PASSAGE / 2 - WALL, 0.0, LENGTH / 2, WALL),
    Rect("tube#3", 1.5 + LENGTH / 2 + WALL, 0.0, 0.0, WALL, PASSAGE / 2 + 2 * WALL),
]
ROOF = Rect("tube#2", 1.5, 0.0, 0.0, LENGTH / 2, PASSAGE / 2 + 2 * WALL)
BOUNDS = (-3.0, 3.0, -3.0, 3.0)
BODY = Workspace([*WALLS, ROOF], BOUNDS)
LOW = Workspace(WALLS, BOUNDS)
HALF = (0.03, 0.03)
BOX = (1.5 + LENGTH / 2 - 0.08 - HALF[0], -PASSAGE / 2 + HALF[1] + 0.002, 0.0)
# Reversing with the inside of the tip at the box's +x face draws it 14 cm out.
PULL = ToolPrimitive(
    "T1",
    "reverse",
    Contact(0, 0.0, 0.0, point=1),
    Displacement(0.14, 0.0, 0.0),
    Displacement(0.14, 0.0, 0.0),
    Displacement(0.002, 0.002, 0.01),
    3,
)


def out_of_tube(pose):
    return pose[0] < 1.5 - LENGTH / 2 - HALF[0] - 0.05


def hook(tip):
    spec = ObjectSpec("hook1", Kind.HOOK, 0, 0, length=0.7, width=0.03, height=0.03, tip=tip)
    return held_tool(spec, Displacement(0.19 + 0.7, 0.0, 0.0))


def plan(held, box=BOX):
    return plan_tool_motion(
        (0.0, 0.8, 0.0),
        box,
        HALF,
        out_of_tube,
        held,
        uncalibrated(),
        [PULL],
        BODY,
        LOW,
        Workspace([], BOUNDS),
        np.random.default_rng(0),
        GeneratorConfig(time_s=20.0, rrt_nodes=20_000, rrt_time_s=20.0, search_expansions=0),
    )


def test_a_hook_with_its_tip_toward_the_box_swings_in_behind_it_and_pulls_it_out():
    held = hook(-0.07)  # the tip on the right: toward the box
    steps = plan(held).steps
    approach = next(s for s in steps if s.kind == "approach")
    assert approach.swing is not None  # in beside the box, then turned behind it
    # Straight in to the contact, the tip would pass through the box; the swing's
    # line keeps the whole hook clear of it.
    x, y, heading = approach.robot
    back = np.linspace(0.0, 0.3, 16)
    straight_in = np.stack(
        [x - back * np.cos(heading), y - back * np.sin(heading), np.full(16, heading)], axis=1
    )
    assert not clear_of_object(straight_in[1:], BOX, HALF, held).all()
    assert clear_of_object(np.array([approach.swing]), BOX, HALF, held).all()
    pulls = [s for s in steps if s.kind == "tool"]
    assert pulls and all(s.primitive == "reverse" for s in pulls)
    assert out_of_tube(pulls[-1].object)


def test_the_same_hook_with_its_tip_the_other_way_finds_no_way_in():
    with pytest.raises(PlanningFailure, match="no approach"):
        plan(hook(+0.07))


def test_with_little_room_behind_the_box_the_swing_turns_nearer_its_face():
    held = hook(-0.07)
    box = (1.5 + LENGTH / 2 - 0.05 - HALF[0], BOX[1], 0.0)  # 5 cm to the end wall
    steps = plan(held, box).steps
    approach = next(s for s in steps if s.kind == "approach")
    past = approach.swing[0] - approach.robot[0]  # the robot heads along +x, into the tube
    assert 0.0 <= past < 0.03


def test_a_swings_line_in_leaves_room_beside_the_box_for_the_steerings_error():
    from toolwise.motion.approach import SWING_CLEAR_M

    held = hook(-0.07)
    approach = next(s for s in plan(held).steps if s.kind == "approach")
    (x0, y0, _), (x1, y1, heading) = approach.via, approach.swing
    along = np.linspace(0.0, 1.0, 40)
    line = np.stack([x0 + along * (x1 - x0), y0 + along * (y1 - y0), np.full(40, heading)], 1)
    wider = (HALF[0] + SWING_CLEAR_M, HALF[1] + SWING_CLEAR_M)
    assert SWING_CLEAR_M >= 0.01
    assert clear_of_object(line, BOX, wider, held).all()
