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


def plan(iterations, seed=0, goal=in_goal):
    held = HeldTool(Displacement(0.19 + 0.5, 0.0, 0.0), 0.5, 0.03)
    return plan_tool_motion(
        (-1.5, -1.0, 0.0),
        BOX,
        HALF,
        goal,
        held,
        uncalibrated(),
        PUSHES,
        SPACE,
        SPACE,
        SPACE,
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
