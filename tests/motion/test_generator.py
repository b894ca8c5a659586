"""The tool-use Motion Generator on a hand-made tube (no simulator)."""

import math

import numpy as np
import pytest

from toolwise.core.errors import PlanningFailure
from toolwise.motion.generator import GeneratorConfig, plan_tool_motion
from toolwise.motion.geometry import Rect, Workspace
from toolwise.motion.holding import HeldTool
from toolwise.motion.primitives import Displacement, uncalibrated
from toolwise.motion.tools import Contact, ToolPrimitive

# A tube 0.6 m long along x at (1.5, 0), its passage 0.1 m wide, a roof the
# robot's body cannot pass but a tool held low can; a 6 cm box in the middle.
TUBE_LENGTH, PASSAGE = 0.6, 0.1
WALLS = [
    Rect("tube#0", 1.5, PASSAGE / 2 + 0.005, 0.0, TUBE_LENGTH / 2, 0.005),
    Rect("tube#1", 1.5, -PASSAGE / 2 - 0.005, 0.0, TUBE_LENGTH / 2, 0.005),
]
ROOF = Rect("tube#2", 1.5, 0.0, 0.0, TUBE_LENGTH / 2, PASSAGE / 2 + 0.01)
BOUNDS = (-3.0, 3.0, -3.0, 3.0)
BODY = Workspace([*WALLS, ROOF], BOUNDS)
LOW = Workspace(WALLS, BOUNDS)
RAISED = Workspace([], BOUNDS)
BOX = (1.5, 0.0, 0.0)
HALF = (0.03, 0.03)
PUSH = ToolPrimitive(
    "T1",
    "forward",
    Contact(2, 0.0, 0.0),  # the -x face, the tool square to it
    Displacement(0.15, 0.0, 0.0),
    Displacement(0.15, 0.0, 0.0),
    Displacement(0.002, 0.002, 0.01),
    3,
)
PUSH_BACK = ToolPrimitive(
    "T2", "forward", Contact(0, 0.0, 0.0), PUSH.tool, PUSH.object, PUSH.spread, 3
)  # the +x face


def out_of_tube(pose):
    return abs(pose[0] - 1.5) > TUBE_LENGTH / 2 + HALF[0] + 0.05


def plan(length, width, seed=0, start=(0.0, 1.0, 0.0)):
    held = HeldTool(Displacement(0.19 + length, 0.0, 0.0), length, width)
    return plan_tool_motion(
        start,
        BOX,
        HALF,
        out_of_tube,
        held,
        uncalibrated(),
        [PUSH, PUSH_BACK],
        BODY,
        LOW,
        RAISED,
        np.random.default_rng(seed),
        GeneratorConfig(time_s=20.0, rrt_nodes=20_000, rrt_time_s=20.0),
    )


def test_a_long_narrow_stick_pushes_the_box_out_through_the_tube():
    result = plan(0.9, 0.03)
    kinds = [s.kind for s in result.steps]
    assert "approach" in kinds and kinds[-1] == "tool"
    assert out_of_tube(result.steps[-1].object)
    # The robot's body never enters the tube: only the tool does.
    for step in result.steps:
        assert BODY.clearance_ok(*step.robot)


def test_a_stick_too_wide_for_the_tube_fails_with_the_reason():
    with pytest.raises(PlanningFailure, match="the tool does not fit"):
        plan(0.9, 0.12)


def test_a_stick_too_short_fails_with_the_reason():
    with pytest.raises(PlanningFailure, match="too short to reach it"):
        plan(0.3, 0.03)
    # Long enough to reach the box, not to push it out before the robot meets the tube.
    with pytest.raises(PlanningFailure, match="could not be brought into the goal region"):
        plan(0.6, 0.03)


def test_the_same_seed_gives_the_same_plan():
    first, again = plan(0.9, 0.03, seed=4), plan(0.9, 0.03, seed=4)
    assert [(s.kind, s.name, s.robot) for s in first.steps] == [
        (s.kind, s.name, s.robot) for s in again.steps
    ]
    assert math.isfinite(first.planning_s)


def test_a_robot_on_the_line_drives_straight_in_from_where_it_is():
    reach = 0.19 + 0.9
    start = (BOX[0] - HALF[0] - reach - 0.3, 0.0, 0.0)  # 0.3 m short of the box's face
    first = plan(0.9, 0.03, start=start).steps[0]
    assert first.kind == "approach" and first.via == start


def test_a_tool_that_slid_past_the_object_is_lined_up_again():
    reach = 0.19 + 0.9
    start = (BOX[0] + 0.05 - reach, 0.0, 0.0)  # the tip 5 cm past the box's centre
    steps = plan(0.9, 0.03, start=start).steps
    approach = next(s for s in steps if s.kind == "approach")
    assert approach.via != start
    assert approach.via[0] < BOX[0] - HALF[0] - reach  # backed off behind the face
