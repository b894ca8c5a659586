"""The search over tool primitives finds a way round an obstacle where the greedy chain cannot."""

import math

import numpy as np
import pytest

from toolwise.core.errors import PlanningFailure
from toolwise.motion.generator import GeneratorConfig, plan_tool_motion
from toolwise.motion.geometry import Rect, Workspace
from toolwise.motion.holding import HeldTool, object_discs
from toolwise.motion.primitives import Displacement, uncalibrated
from toolwise.motion.tools import Contact, ToolPrimitive
from toolwise.motion.toolsearch import _Field

# A 10 cm box in the open, to be pushed into a disc of 15 cm round (2, 0); a
# wall a metre long stands across the straight way there.
BOUNDS = (-3.0, 3.0, -3.0, 3.0)
WALL = Rect("wall", 1.0, 0.0, 0.0, 0.05, 0.5)
SPACE = Workspace([WALL], BOUNDS)
BOX, HALF = (0.0, 0.0, 0.0), (0.05, 0.05)
GOAL = (2.0, 0.0)


def push(name, face):
    """A push square to one face: the box goes 15 cm straight away from the tip."""
    d = Displacement(0.15, 0.0, 0.0)
    return ToolPrimitive(name, "forward", Contact(face, 0.0, 0.0), d, d, Displacement(0, 0, 0), 3)


PUSHES = [push(f"T{face + 1}", face) for face in range(4)]


def in_goal(pose):
    return math.dist(pose[:2], GOAL) < 0.15


def plan(iterations, seed=0, goal=in_goal, obj=(BOX, HALF), tools=PUSHES, space=SPACE):
    """Plan with a 0.5 m stick held from (-1.5, -1, 0), the greedy chain and the
    search with ``iterations`` expansions, in ``space`` (the robot's, the tool's
    and the object's alike)."""
    held = HeldTool(Displacement(0.19 + 0.5, 0.0, 0.0), 0.5, 0.03)
    return plan_tool_motion(
        (-1.5, -1.0, 0.0),
        *obj,
        goal,
        held,
        uncalibrated(),
        tools,
        space,
        space,
        space,
        np.random.default_rng(seed),
        GeneratorConfig(search_expansions=iterations, rrt_nodes=5_000),
    )


def test_the_greedy_chain_alone_cannot_push_the_box_round_the_wall():
    with pytest.raises(PlanningFailure, match="could not be brought into the goal region"):
        plan(iterations=0)


def test_the_search_pushes_the_box_round_the_wall_into_the_goal():
    steps = plan(iterations=600).steps
    assert in_goal(steps[-1].object)
    tool = [s for s in steps if s.kind == "tool"]
    assert len({s.name for s in tool}) >= 2  # pushed from more than one face: round the wall
    box = SPACE.with_footprint(object_discs(HALF))
    for step in tool:
        assert box.clearance_ok(*step.object)  # never through the wall
    kinds = [s.kind for s in steps]
    assert kinds.count("approach") >= 2 and "free" in kinds  # let go, go round, touch again


def test_the_same_seed_gives_the_same_plan():
    first, again = plan(300, seed=2).steps, plan(300, seed=2).steps
    assert [(s.kind, s.name, s.robot, s.object) for s in first] == [
        (s.kind, s.name, s.robot, s.object) for s in again
    ]


# A ramp-like object, 18 cm by 40 cm, turned a radian from square to a long
# platform, to be pushed against it square. A push at its front face, off the
# middle, turns it 0.35 rad as it goes, back the way it came (as the ramp's
# fingers do); every push takes it 13 to 15 cm.
PLATFORM = Rect("platform", 2.3, 0.0, 0.0, 0.5, 2.0)
BESIDE = Workspace([PLATFORM], BOUNDS)
WIDE = (0.09, 0.2)
FACE_X = PLATFORM.x - PLATFORM.half_length - WIDE[0]  # the object's x, square against it


def turning(name, offset, dtheta):
    d = Displacement(0.13, 0.0, dtheta)
    contact = Contact(0, offset, 0.0)
    return ToolPrimitive(name, "forward", contact, d, d, Displacement(0, 0, 0), 3)


TURNING = [*PUSHES, turning("T5", 0.05, -0.35), turning("T6", -0.05, 0.35)]


def square_against(pose):
    return abs(pose[2]) < 0.1 and FACE_X - 0.04 < pose[0] <= FACE_X + 0.005 and abs(pose[1]) < 1.5


def plan_turn(expansions=600, seed=0):
    turned = ((0.0, 0.0, 1.0), WIDE)
    return plan(expansions, seed, square_against, turned, TURNING, BESIDE)


def test_the_search_turns_an_object_on_the_way_to_stand_square_against_a_platform():
    steps = plan_turn().steps
    assert square_against(steps[-1].object)
    slab = BESIDE.with_footprint(object_discs(WIDE))
    assert all(slab.clearance_ok(*s.object) for s in steps if s.kind == "tool")
    assert {"T5", "T6"} & {s.name for s in steps if s.kind == "tool"}  # it was turned


def test_the_distance_field_starts_at_goal_poses_the_object_fits_only_turned_as_they_are():
    # Square against the platform; turned a radian as it starts, a corner would be in it.
    goals = [(FACE_X, y, 0.0) for y in (-0.5, 0.0, 0.5)]
    slab = BESIDE.with_footprint(object_discs(WIDE))
    assert not slab.clearance_ok(FACE_X, 0.0, 1.0)
    field = _Field(goals, slab, heading=1.0)
    assert all(field.metres_from(g) == 0.0 for g in goals)
    far = field.metres_from((0.0, 0.0, 1.0))
    assert far is not None and far == pytest.approx(FACE_X, abs=0.1)
