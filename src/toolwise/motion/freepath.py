"""Free paths to a line-up pose for the tool-use Motion Generator.

The robot's free primitives bring it to where an approach starts. Reaching
a pose heading and all is hard for the RRT (its primitives turn in coarse
steps); reaching its position is easy, and the approach lines up with a
turn on the spot anyway. So the RRT is asked for the position first, and
the turn there is checked to be clear; only where it is not is the RRT
asked for the whole pose.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

import numpy as np

from toolwise.core.errors import PlanningFailure, PlanningTimeout
from toolwise.motion.primitives import CalibratedPrimitive, Pose, wrap
from toolwise.motion.rrt import MotionPlan, PoseGoal, RRTConfig, plan_rrt

if TYPE_CHECKING:
    from toolwise.motion.generator import GeneratorConfig
    from toolwise.motion.holding import AvoidingObject

TURN_STEP_RAD = 0.1  # between the headings checked along a turn on the spot


def free_path(
    start: Pose,
    lineup: Pose,
    free: Sequence[CalibratedPrimitive],
    space: AvoidingObject,
    sample: Callable[[np.random.Generator], Pose],
    rng: np.random.Generator,
    config: GeneratorConfig,
) -> MotionPlan:
    """A free path to the line-up pose: to its position, when the robot can turn
    on the spot there to the line's heading (the approach lines up); otherwise to
    the pose itself, heading and all, which is much harder for the RRT to find."""
    budget = RRTConfig(
        max_nodes=config.rrt_nodes, max_samples=config.rrt_samples, time_s=config.rrt_time_s
    )
    to_position = PoseGoal(lineup[0], lineup[1], None, config.lineup_m)
    try:
        path = plan_rrt(start, to_position, free, space.valid, sample, rng, budget)
        if turn_is_clear(path.poses[-1], lineup[2], space) and turn_is_clear(
            lineup, path.poses[-1][2], space
        ):
            return path
    except (PlanningFailure, PlanningTimeout):
        pass
    to_pose = PoseGoal(*lineup, config.lineup_m, config.lineup_rad)
    return plan_rrt(start, to_pose, free, space.valid, sample, rng, budget)


def turn_is_clear(pose: Pose, heading: float, space: AvoidingObject) -> bool:
    """Whether turning on the spot at ``pose`` to ``heading`` sweeps nothing."""
    turn = wrap(heading - pose[2])
    steps = max(2, int(math.ceil(abs(turn) / TURN_STEP_RAD)) + 1)
    sweep = np.array([(pose[0], pose[1], pose[2] + turn * k / (steps - 1)) for k in range(steps)])
    return bool(space.valid(sweep).all())
