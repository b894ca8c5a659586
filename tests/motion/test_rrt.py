"""The RRT over primitives, on hand-made workspaces (no simulator)."""

import numpy as np
import pytest

from toolwise.core.errors import PlanningFailure, PlanningTimeout
from toolwise.motion.geometry import Rect, Workspace
from toolwise.motion.primitives import ROBOT_PRIMITIVES, edge_points, kinematic, uncalibrated
from toolwise.motion.rrt import PoseGoal, RRTConfig, plan_rrt

PRIMS = uncalibrated()
WALL = Rect("wall", 0.0, 0.0, 0.0, 0.1, 1.5)  # a wall between start and goal
SPACE = Workspace([WALL], (-3, 3, -3, 3))


def sampler(rng):
    return (float(rng.uniform(-3, 3)), float(rng.uniform(-3, 3)), float(rng.uniform(-3.1, 3.1)))


ACROSS = PoseGoal(1.5, 0.0, None, 0.15)


def plan(seed, goal=ACROSS, space=SPACE, **config):
    return plan_rrt(
        (-1.5, 0.0, 0.0),
        goal,
        PRIMS,
        space.valid,
        sampler,
        np.random.default_rng(seed),
        RRTConfig(**config),
    )


def test_the_path_goes_around_the_wall_and_every_edge_is_clear():
    result = plan(1)
    assert np.hypot(result.poses[-1][0] - 1.5, result.poses[-1][1]) <= 0.15
    by_name = {p.name: p for p in PRIMS}
    for name, pose in zip(result.primitives, result.poses[:-1], strict=True):
        points = edge_points(np.array([pose]), by_name[name].mean, 8)
        assert SPACE.valid(points).all()
    assert max(abs(y) for _, y, _ in result.poses) > 1.4, "it had to go round the wall"


def test_same_seed_same_path_other_seed_other_path():
    assert plan(5).primitives == plan(5).primitives
    assert plan(5).poses == plan(5).poses
    assert plan(5).poses != plan(6).poses


def test_a_heading_goal_is_met():
    result = plan(2, goal=PoseGoal(1.5, 0.5, 1.5, 0.15, 0.3))
    x, y, th = result.poses[-1]
    assert np.hypot(x - 1.5, y - 0.5) <= 0.15 and abs(th - 1.5) <= 0.3


def test_failures_are_typed():
    boxed = Workspace([Rect("box", 0, 0, 0, 2.5, 2.5)], (-3, 3, -3, 3))
    with pytest.raises(PlanningFailure, match="start pose is in collision"):
        plan(0, space=boxed)
    sealed = Workspace([Rect("wall", 0, 0, 0, 0.1, 3.0)], (-3, 3, -3, 3))
    with pytest.raises(PlanningTimeout):
        plan(0, space=sealed, time_s=0.3)


def test_a_boxed_in_tree_stops_at_its_sample_budget_whatever_the_clock():
    # Sealed off, the tree grows a few nodes and then none: the node budget is
    # never reached, and only the count of samples drawn can stop it the same
    # way on a busy machine as on an idle one.
    sealed = Workspace([Rect("wall", 0, 0, 0, 0.1, 3.0)], (-3, 3, -3, 3))
    failures = []
    for _ in range(2):
        with pytest.raises(PlanningTimeout, match="sample budget of 2000") as caught:
            plan(0, space=sealed, max_samples=2_000, time_s=1e6)
        failures.append(caught.value.info["nodes"])
    assert failures[0] == failures[1] < 20_000


def test_the_kinematic_model_of_each_primitive():
    moves = {p.name: kinematic(p) for p in ROBOT_PRIMITIVES}
    assert moves["forward"].dx > 0 and moves["reverse"].dx < 0
    assert moves["turn-left"].dtheta > 0 > moves["turn-right"].dtheta
    assert moves["forward-left"].dy > 0 > moves["forward-right"].dy
    assert len(ROBOT_PRIMITIVES) == 8


def test_a_goal_can_be_any_region_of_poses():
    from toolwise.motion.rrt import RegionGoal

    # The far half of the arena, beyond the wall: a region, not a pose.
    region = RegionGoal(
        lambda p: p[..., 0] > 1.0,
        lambda rng: (float(rng.uniform(1.0, 3.0)), float(rng.uniform(-3, 3)), 0.0),
    )
    result = plan(3, goal=region)
    assert result.poses[-1][0] > 1.0
