"""A kinodynamic RRT whose edges are motion primitives (Kuffner & LaValle 2000).

The planner sees a start pose, a goal region, the primitives, a validity
callback over poses, a state sampler and a budget, never the world. The loop
reads like the algorithm::

    tree <- {start}
    repeat until the budget is spent:
        target <- a goal sample (with probability goal_bias) or a random state
        near   <- the tree node nearest target
        for every primitive: the edge from near, checked along its length
        new    <- the end of the valid edge that gets closest to target
        add new to the tree; if new is in the goal region, return the path
        if new is at the goal's position but not its heading: try to turn there
        while target is the goal and the edges keep getting closer: extend again

Randomness comes only from the generator passed in, so the same seed gives
the same path.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from toolwise.core.errors import PlanningFailure, PlanningTimeout
from toolwise.motion.primitives import CalibratedPrimitive, Pose, edge_points

Validity = Callable[[np.ndarray], np.ndarray]
Sampler = Callable[[np.random.Generator], Pose]


class GoalRegion(Protocol):
    """Where the RRT must get to: a test over poses and a way to sample it.

    :class:`PoseGoal` is one; :class:`RegionGoal` wraps any predicate.
    """

    @property
    def theta(self) -> float | None: ...

    def reached(self, poses: np.ndarray) -> np.ndarray: ...

    def near(self, poses: np.ndarray) -> np.ndarray: ...

    def sample(self, rng: np.random.Generator) -> Pose: ...


@dataclass(frozen=True, slots=True)
class RegionGoal:
    """A goal given as a predicate over poses, with a sampler of poses in it.

    Args:
        contains: maps poses of shape (..., 3) to booleans.
        sampler: draws a pose inside the region.
    """

    contains: Callable[[np.ndarray], np.ndarray]
    sampler: Sampler
    theta: float | None = None

    def reached(self, poses: np.ndarray) -> np.ndarray:
        return self.contains(poses)

    def near(self, poses: np.ndarray) -> np.ndarray:
        return self.contains(poses)

    def sample(self, rng: np.random.Generator) -> Pose:
        return self.sampler(rng)


@dataclass(frozen=True, slots=True)
class PoseGoal:
    """Reach (x, y) within ``tolerance_m`` and, unless ``theta`` is None, the heading."""

    x: float
    y: float
    theta: float | None = None
    tolerance_m: float = 0.1
    tolerance_rad: float = 0.3

    def near(self, poses: np.ndarray) -> np.ndarray:
        """Return whether poses are within the position tolerance, heading aside."""
        result: np.ndarray = (
            np.hypot(poses[..., 0] - self.x, poses[..., 1] - self.y) <= self.tolerance_m
        )
        return result

    def reached(self, poses: np.ndarray) -> np.ndarray:
        near = self.near(poses)
        if self.theta is None:
            return near
        turn = np.abs(np.remainder(poses[..., 2] - self.theta + np.pi, 2 * np.pi) - np.pi)
        within: np.ndarray = near & (turn <= self.tolerance_rad)
        return within

    def sample(self, rng: np.random.Generator) -> Pose:
        theta = self.theta if self.theta is not None else float(rng.uniform(-np.pi, np.pi))
        return (self.x, self.y, theta)


@dataclass(frozen=True, slots=True)
class RRTConfig:
    """The RRT's budget and knobs.

    The budget is counted: nodes grown, and samples drawn (a tree boxed in
    grows no nodes, however long it samples). So the same seed gives the same
    plan, or the same failure, however loaded the machine is. The time is
    only a safety net, far above what the counts take.
    """

    max_nodes: int = 20_000
    max_samples: int = 50_000  # about 7 s of sampling with a tray in the grip, here
    time_s: float = 60.0
    goal_bias: float = 0.3
    edge_samples: int = 4
    angle_weight: float = 0.3
    min_spacing: float = 0.02
    max_greedy_steps: int = 40


@dataclass(frozen=True, slots=True)
class MotionPlan:
    """A path: the primitives to run, the poses they should reach, and its cost."""

    primitives: tuple[str, ...]
    poses: tuple[Pose, ...]
    nodes: int
    time_s: float


def plan_rrt(
    start: Pose,
    goal: GoalRegion,
    primitives: Sequence[CalibratedPrimitive],
    is_valid: Validity,
    sample_state: Sampler,
    rng: np.random.Generator,
    config: RRTConfig = RRTConfig(),
) -> MotionPlan:
    """Return a sequence of primitives from ``start`` into ``goal``.

    Raises:
        PlanningFailure: the start pose itself is not valid.
        PlanningTimeout: the node or time budget ran out first.
    """
    started = time.perf_counter()
    tree = _Tree(start, config.max_nodes)
    if not bool(is_valid(np.array([start]))[0]):
        raise PlanningFailure("the start pose is in collision", reason="start in collision")
    if bool(goal.reached(np.array(start))):
        return MotionPlan((), (start,), 1, time.perf_counter() - started)
    edges = _EdgeModel(primitives, config.edge_samples)
    deadline = started + config.time_s
    for _ in range(config.max_samples):
        if tree.size >= config.max_nodes:
            raise PlanningTimeout(
                f"RRT node budget of {config.max_nodes} exhausted", nodes=tree.size
            )
        if time.perf_counter() > deadline:
            raise PlanningTimeout(
                f"RRT time budget of {config.time_s:g} s exhausted", nodes=tree.size
            )
        greedy = rng.random() < config.goal_bias
        target = goal.sample(rng) if greedy else sample_state(rng)
        node = tree.nearest(target, config.angle_weight)
        steps = config.max_greedy_steps if greedy else 1
        best = math.inf
        for _ in range(steps):
            extended = _extend(tree, node, target, edges, is_valid, config)
            if extended is None:
                break
            node, distance = extended
            if bool(goal.reached(tree.poses[node])):
                return _path(tree, node, edges, started)
            if goal.theta is not None and bool(goal.near(tree.poses[node])):
                finished = _complete(tree, node, goal, edges, is_valid)
                if finished is not None:
                    return _path(tree, finished, edges, started)
            if distance >= best:
                break
            best = distance
    raise PlanningTimeout(
        f"RRT sample budget of {config.max_samples} exhausted ({tree.size} nodes grown)",
        nodes=tree.size,
    )


class _Tree:
    """The RRT's nodes in preallocated arrays."""

    def __init__(self, start: Pose, capacity: int) -> None:
        self.poses = np.empty((capacity + 1, 3))
        self.parent = np.full(capacity + 1, -1, dtype=int)
        self.edge = np.full(capacity + 1, -1, dtype=int)
        self.poses[0] = start
        self.size = 1

    def nearest(self, target: Pose, angle_weight: float) -> int:
        p = self.poses[: self.size]
        turn = np.abs(np.remainder(p[:, 2] - target[2] + np.pi, 2 * np.pi) - np.pi)
        cost = np.hypot(p[:, 0] - target[0], p[:, 1] - target[1]) + angle_weight * turn
        return int(np.argmin(cost))

    def add(self, pose: np.ndarray, parent: int, edge: int) -> int:
        i = self.size
        self.poses[i] = pose
        self.parent[i] = parent
        self.edge[i] = edge
        self.size += 1
        return i


class _EdgeModel:
    """Every primitive's edge, precomputed in the robot frame."""

    def __init__(self, primitives: Sequence[CalibratedPrimitive], samples: int) -> None:
        self.names = tuple(p.name for p in primitives)
        origin = np.zeros((1, 3))
        self.local = np.stack([edge_points(origin, p.mean, samples)[0] for p in primitives])

    def from_pose(self, pose: np.ndarray) -> np.ndarray:
        """Return every primitive's edge points from ``pose``: shape (P, samples, 3)."""
        c, s = math.cos(pose[2]), math.sin(pose[2])
        lx, ly = self.local[..., 0], self.local[..., 1]
        out = np.empty_like(self.local)
        out[..., 0] = pose[0] + c * lx - s * ly
        out[..., 1] = pose[1] + s * lx + c * ly
        out[..., 2] = pose[2] + self.local[..., 2]
        return out


def _extend(
    tree: _Tree,
    node: int,
    target: Pose,
    edges: _EdgeModel,
    is_valid: Validity,
    config: RRTConfig,
) -> tuple[int, float] | None:
    """Add the best valid primitive edge from ``node`` toward ``target``; return it."""
    points = edges.from_pose(tree.poses[node])
    ok = is_valid(points).all(axis=1)
    if not ok.any():
        return None
    ends = points[:, -1, :]
    turn = np.abs(np.remainder(ends[:, 2] - target[2] + np.pi, 2 * np.pi) - np.pi)
    cost = np.hypot(ends[:, 0] - target[0], ends[:, 1] - target[1]) + config.angle_weight * turn
    cost[~ok] = np.inf
    choice = int(np.argmin(cost))
    end = ends[choice].copy()
    end[2] = math.remainder(end[2], 2 * math.pi)
    existing = tree.poses[: tree.size]
    if (
        np.min(
            np.hypot(existing[:, 0] - end[0], existing[:, 1] - end[1])
            + config.angle_weight
            * np.abs(np.remainder(existing[:, 2] - end[2] + np.pi, 2 * np.pi) - np.pi)
        )
        < config.min_spacing
    ):
        return None
    return tree.add(end, node, choice), float(cost[choice])


def _complete(
    tree: _Tree,
    node: int,
    goal: GoalRegion,
    edges: _EdgeModel,
    is_valid: Validity,
    max_steps: int = 8,
) -> int | None:
    """From a node at the goal's position, turn toward its heading with valid edges.

    Each step takes the primitive whose end is closest to the goal pose, as long
    as that gets closer; the nodes are added to the tree only if the goal is met.
    """
    added: list[tuple[np.ndarray, int]] = []
    pose = tree.poses[node].copy()
    target = goal.sample(np.random.default_rng(0))
    best = math.inf
    for _ in range(max_steps):
        points = edges.from_pose(pose)
        ok = is_valid(points).all(axis=1)
        ends = points[:, -1, :]
        turn = np.abs(np.remainder(ends[:, 2] - target[2] + np.pi, 2 * np.pi) - np.pi)
        cost = np.hypot(ends[:, 0] - target[0], ends[:, 1] - target[1]) + turn
        cost[~ok] = np.inf
        choice = int(np.argmin(cost))
        if not cost[choice] < best:
            return None
        best = float(cost[choice])
        pose = ends[choice].copy()
        pose[2] = math.remainder(pose[2], 2 * math.pi)
        added.append((pose, choice))
        if bool(goal.reached(pose)):
            parent = node
            for p, edge in added:
                if tree.size >= len(tree.poses):
                    return None
                parent = tree.add(p, parent, edge)
            return parent
    return None


def _path(tree: _Tree, node: int, edges: _EdgeModel, started: float) -> MotionPlan:
    names: list[str] = []
    poses: list[Pose] = []
    while node > 0:
        names.append(edges.names[tree.edge[node]])
        poses.append(tuple(float(v) for v in tree.poses[node]))  # type: ignore[arg-type]
        node = int(tree.parent[node])
    poses.append(tuple(float(v) for v in tree.poses[0]))  # type: ignore[arg-type]
    return MotionPlan(
        tuple(names[::-1]), tuple(poses[::-1]), tree.size, time.perf_counter() - started
    )
