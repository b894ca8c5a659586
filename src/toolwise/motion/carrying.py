"""Carrying: planning motions of a held tool that things ride on (a tray and its loads).

A pushing tool moves an object through contact, and the generator plans
in the joint space of the robot and the object. A carrying tool is simpler
and harder at once: what rides on it keeps its place on it, so the riders'
poses follow from the robot's, but only through those of the robot's
motions that do not throw them off, and the robot moves differently with
the tool in its grip (a loaded tray drags on the floor).

A :class:`CarryPrimitive` is one robot primitive as measured with the tool
held and loaded: its mean displacement of the robot, the spread of that,
and the worst slip of any rider relative to the tool over a run of it (or
that one fell off). The Manipulation Learner measures them
(``manipulation/carrying.py``); :func:`plan_carry` plans with those that keep
the riders on, by an RRT over the robot's pose (with the tool in its
footprint) into the poses where every rider is in its goal region.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from toolwise.core.errors import PlanningFailure
from toolwise.motion.escape import uniform_sampler
from toolwise.motion.geometry import Workspace
from toolwise.motion.primitives import (
    ROBOT_PRIMITIVES,
    CalibratedPrimitive,
    Displacement,
    Pose,
    Primitive,
    compose,
)
from toolwise.motion.rrt import MotionPlan, RegionGoal, RRTConfig, plan_rrt

GOAL_SAMPLE_TRIES = 4_000  # uniform draws to find one pose in the goal region
# The full default budget, not the behaviours' smaller one: dragging a tray
# through a doorway takes room.
CARRY_RRT = RRTConfig()


@dataclass(frozen=True, slots=True)
class CarryPrimitive:
    """A robot primitive as it runs with the loaded tool held, and what it does to the load."""

    primitive: Primitive
    mean: Displacement  # of the robot, in its frame at the start
    std: Displacement
    samples: int
    slip_m: float  # the most any rider moved on the tool over a run of this primitive

    @property
    def name(self) -> str:
        return self.primitive.name

    def calibrated(self) -> CalibratedPrimitive:
        """The primitive as the RRT takes it: its displacement with the tool held."""
        return CalibratedPrimitive(self.primitive, self.mean, self.std, self.samples)

    def to_json(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "kind": "carry",
            "robot": {"dx_m": self.mean.dx, "dy_m": self.mean.dy, "dtheta_rad": self.mean.dtheta},
            "robot_std": {
                "dx_m": self.std.dx,
                "dy_m": self.std.dy,
                "dtheta_rad": self.std.dtheta,
            },
            "samples": self.samples,
            "slip_m": self.slip_m,
        }

    @staticmethod
    def from_json(raw: dict[str, Any]) -> CarryPrimitive:
        by_name = {p.name: p for p in ROBOT_PRIMITIVES}
        if raw.get("name") not in by_name:
            raise ValueError(f"no robot primitive named {raw.get('name')!r}")

        def disp(d: dict[str, Any]) -> Displacement:
            return Displacement(float(d["dx_m"]), float(d["dy_m"]), float(d["dtheta_rad"]))

        return CarryPrimitive(
            by_name[raw["name"]],
            disp(raw["robot"]),
            disp(raw["robot_std"]),
            int(raw["samples"]),
            float(raw["slip_m"]),
        )


def rider_poses(robot: Pose, riders: Sequence[Displacement]) -> list[Pose]:
    """Where riders held at ``riders`` (each in the robot's frame) are, the robot at ``robot``."""
    return [compose(robot, r) for r in riders]


def carry_goal(
    riders: Sequence[Displacement],
    regions: Sequence[Callable[[Pose], bool]],
    space: Workspace,
    rng: np.random.Generator,
) -> RegionGoal:
    """The robot poses that put every rider in its region, with a sampler of them.

    Raises:
        PlanningFailure: no free pose of the robot found in ``GOAL_SAMPLE_TRIES``
            draws puts every rider in its region.
    """

    def inside(robot: Pose) -> bool:
        return all(region(p) for region, p in zip(regions, rider_poses(robot, riders), strict=True))

    def contains(poses: np.ndarray) -> np.ndarray:
        flat = poses.reshape(-1, 3)
        out = np.array([inside((float(p[0]), float(p[1]), float(p[2]))) for p in flat])
        return out.reshape(poses.shape[:-1])

    draw = uniform_sampler(space.bounds)
    found: list[Pose] = []
    for _ in range(GOAL_SAMPLE_TRIES):
        pose = draw(rng)
        if inside(pose) and bool(space.valid(np.array([pose]))[0]):
            found.append(pose)
            if len(found) >= 32:
                break
    if not found:
        raise PlanningFailure(
            "no free pose of the robot puts every load in the goal region",
            reason="no goal pose",
        )

    def sample(r: np.random.Generator) -> Pose:
        return found[int(r.integers(len(found)))]

    return RegionGoal(contains, sample)


def plan_carry(
    start: Pose,
    riders: Sequence[Displacement],
    regions: Sequence[Callable[[Pose], bool]],
    primitives: Sequence[CarryPrimitive],
    space: Workspace,
    rng: np.random.Generator,
    config: RRTConfig = CARRY_RRT,
) -> MotionPlan:
    """Plan the robot's primitives, the loaded tool held, until every rider is in its region.

    Raises:
        PlanningFailure: no primitive keeps the riders on, or no goal pose is free.
        PlanningTimeout: the RRT's budget ran out.
    """
    if not primitives:
        raise PlanningFailure(
            "none of the robot's motions keeps the load on the tool", reason="no primitive"
        )
    goal = carry_goal(riders, regions, space, rng)
    calibrated = [p.calibrated() for p in primitives]
    sample_state = uniform_sampler(space.bounds)
    return plan_rrt(start, goal, calibrated, space.valid, sample_state, rng, config)
