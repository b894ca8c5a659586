"""The tool-use Motion Generator: plans over (robot with held tool, object).

A plan is a sequence of three kinds of edge over the joint state of the
robot's pose (the tool moves rigidly with it) and the object's pose:

* **free**: the robot's eight calibrated primitives, planned with the RRT of
  :mod:`.rrt`; the object stays put, and robot, tool and object must stay
  clear of each other and of the static scene;
* **approach**: from a line-up pose, drive straight in until the tool's tip
  is at a contact of a learned tool primitive (the executor steers the tip
  along the line); the tool may pass where the robot's body cannot, into a
  tube, but it must fit;
* **tool**: a learned :class:`~toolwise.motion.tools.ToolPrimitive`, from a
  node where the tool is at its contact; the object moves by the primitive's
  mean displacement, and must itself stay clear of the static scene. A push
  that would collide is tried at a half and a quarter of its length.

The search goes stage by stage: the free approaches to the object's current
pose, nearest first; a free RRT path to the line-up pose; the approach; then
tool edges while one is at its contact and the goal is not reached. When the
pushes stall short of the goal it goes on from there (the object has moved)
for up to ``max_stages`` stages. The goal is a region of object poses, given
as a function (the caller builds it from a novel behaviour's effects through
the predicate definitions); :mod:`.targets` gives it a direction, and only
pushes that make progress toward it are taken. It is seeded, bounded in
time, and says why it failed: no approach is free (the tool does not fit),
or the object could not be brought into the goal region.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import partial

import numpy as np

from toolwise.core.errors import PlanningFailure, PlanningTimeout
from toolwise.motion.approach import (
    ApproachCounts,
    LineUp,
    Step,
    approach_step,
    at_contact,
    free_route,
    lineups,
    on_line,
    push_once,
)
from toolwise.motion.geometry import Footprint, Workspace
from toolwise.motion.holding import (
    Both,
    HeldTool,
    object_discs,
    tool_discs,
)
from toolwise.motion.primitives import (
    CalibratedPrimitive,
    Pose,
)
from toolwise.motion.pushes import SCALES, scaled_apply
from toolwise.motion.targets import Targets, goal_targets
from toolwise.motion.tools import ToolPrimitive
from toolwise.motion.toolsearch import search_tool_motion


@dataclass(frozen=True, slots=True)
class GeneratorConfig:
    # Budgets are counted (stages, line-ups, nodes and samples), so that the
    # same seed gives the same plan however loaded the machine is; the times
    # are only safety nets, far above what the counts take.
    time_s: float = 120.0  # for the whole plan
    rrt_nodes: int = 2_500  # for one free path to a line-up pose (about 1 s here)
    rrt_samples: int = 30_000  # for one free path (about 4 s here when boxed in)
    rrt_time_s: float = 30.0
    max_lineups: int = 4  # tried per stage, nearest first
    max_stages: int = 6  # a heavy object drifts off the tip: a long push takes several
    lineup_m: float = 0.1  # m from a line-up pose that the free path must reach
    lineup_rad: float = 0.2
    search_expansions: int = 600  # of the search (motion/toolsearch.py), when the chain fails
    search_free_paths: int = 6  # branches to the goal whose free paths are planned, at most


@dataclass
class ToolPlan:
    steps: list[Step]
    nodes: int
    planning_s: float
    approaches_tried: int = 0
    approaches_free: int = 0


@dataclass
class _Node:
    robot: Pose
    obj: Pose
    parent: int
    step: Step | None


@dataclass
class _Search:
    nodes: list[_Node] = field(default_factory=list)
    counts: ApproachCounts = field(default_factory=ApproachCounts)
    tool_moves: int = 0
    free_failure: str = ""
    targets: Targets = Targets()  # where pushes should take the object


def plan_tool_motion(
    robot: Pose,
    obj: Pose,
    object_half: tuple[float, float],
    goal: Callable[[Pose], bool],
    held: HeldTool,
    free: Sequence[CalibratedPrimitive],
    tools: Sequence[ToolPrimitive],
    scene: Workspace,
    low: Workspace,
    raised: Workspace,
    rng: np.random.Generator,
    config: GeneratorConfig = GeneratorConfig(),
) -> ToolPlan:
    """Plan free, approach and tool edges that bring the object into ``goal``.

    ``scene`` holds the static obstacles (not the tool, not the object) with
    the robot's footprint; ``low`` holds those low enough to hit the tool held
    low to push, which passes under a tube's roof where the robot's body
    cannot; ``raised`` those tall enough to hit it carried high, as it is on
    free edges (over sticks lying about, and over the object, round which
    the robot's body goes wherever the object lies at the time). Raises
    :class:`PlanningFailure` with the reason when no plan is found.
    """
    started = time.perf_counter()
    deadline = started + config.time_s
    discs = Footprint(tool_discs(held))
    with_tool = Both(scene, low.with_footprint(discs))
    carrying = Both(scene, raised.with_footprint(discs))
    if goal(obj):
        return ToolPlan([], 1, 0.0)
    targets = goal_targets(goal, obj, low.with_footprint(object_discs(object_half)))
    search = _Search([_Node(robot, obj, -1, None)], targets=targets)
    straight = frozenset(p.name for p in free if p.primitive.omega == 0.0)
    # Replanning part-way through a push, the tool may be at the object already.
    if any(at_contact(robot, obj, t, held, object_half) for t in tools):
        end = _push_on(search, 0, tools, held, object_half, goal, with_tool, low, straight)
        if goal(search.nodes[end].obj):
            return ToolPlan(_steps(search, end), len(search.nodes), time.perf_counter() - started)
    frontier = [0]
    for _ in range(config.max_stages):
        reached: list[int] = []
        for index in frontier:
            node = search.nodes[index]
            # A line-up counts if its push, whole or cut short (the last few
            # centimetres to a platform), takes the object toward a target.
            ready = [
                lu
                for lu in lineups(node.obj, object_half, held, tools, with_tool, search.counts)
                if any(
                    targets.towards(
                        node.obj,
                        scaled_apply(
                            lu.tool, node.obj, k, held.pushes(lu.contact, lu.tool.contact.point)
                        ),
                    )
                    for k in SCALES
                )
            ]
            # Nearest first (to 0.3 m); among those, the simplest tool primitive.
            rank = {t.name: i for i, t in enumerate(tools)}
            ready.sort(
                key=lambda lu: (
                    round(math.dist(lu.start[:2], node.robot[:2]) / 0.3),
                    rank[lu.tool.name],
                )
            )
            for lineup in ready[: config.max_lineups]:
                if time.perf_counter() > deadline:
                    raise PlanningTimeout(
                        f"tool motion: {_reason(search)} (time budget of {config.time_s:g} s)"
                    )
                lined = _reach_lineup(
                    search, index, lineup, object_half, carrying, free, rng, config
                )
                if lined is None:
                    continue
                end = _push_on(
                    search, lined, tools, held, object_half, goal, with_tool, low, straight
                )
                if goal(search.nodes[end].obj):
                    return ToolPlan(
                        _steps(search, end),
                        len(search.nodes),
                        time.perf_counter() - started,
                        search.counts.tried,
                        search.counts.free,
                    )
                if search.nodes[end].obj != node.obj:
                    reached.append(end)
        if not reached:
            break
        # Go on from where the pushes got furthest toward the goal.
        reached.sort(key=lambda i: targets.distance(search.nodes[i].obj))
        frontier = []
        for i in reached:  # different lineups often end in the same push
            if all(search.nodes[i].obj != search.nodes[j].obj for j in frontier):
                frontier.append(i)
        frontier = frontier[:2]
    if search.counts.free and config.search_expansions:  # reachable: a search may go round
        obj_space = low.with_footprint(object_discs(object_half))
        steps = search_tool_motion(
            robot,
            obj,
            object_half,
            goal,
            held,
            free,
            tools,
            with_tool,
            carrying,
            obj_space,
            targets,
            straight,
            rng,
            config,
        )
        if steps is not None:
            return ToolPlan(
                steps,
                len(search.nodes),
                time.perf_counter() - started,
                search.counts.tried,
                search.counts.free,
            )
    raise PlanningFailure(f"tool motion: {_reason(search)}")


def _reach_lineup(
    search: _Search,
    index: int,
    lineup: LineUp,
    half: tuple[float, float],
    carrying: Both,
    free: Sequence[CalibratedPrimitive],
    rng: np.random.Generator,
    config: GeneratorConfig,
) -> int | None:
    """Plan a free path from node ``index`` to the line-up pose and add the approach.

    The tool is carried high on the way (``carrying``). Return the node at
    the contact, or None when no free path was found in time.
    """
    node = search.nodes[index]
    if on_line(node.robot, lineup):
        via = node.robot
    else:
        route = free_route(node.robot, node.obj, half, lineup, carrying, free, rng, config)
        if isinstance(route, str):
            search.free_failure = route
            return None
        for name, pose in route:
            search.nodes.append(_Node(pose, node.obj, index, Step("free", name, pose, node.obj)))
            index = len(search.nodes) - 1
        via = lineup.start
    step = approach_step(lineup, node.obj, via)
    search.nodes.append(_Node(lineup.contact, node.obj, index, step))
    return len(search.nodes) - 1


def _reason(search: _Search) -> str:
    counts = search.counts
    if counts.tried and not counts.free:
        if counts.tool_blocked and not counts.body_blocked:
            return "no approach to the object is free: the tool does not fit"
        if counts.body_blocked and not counts.tool_blocked:
            return (
                "no approach to the object is free: the tool is too short to reach it "
                "without the robot running into something"
            )
        return "no approach to the object is free: the tool does not fit, or is too short"
    if search.tool_moves:
        return "the object could not be brought into the goal region"
    if search.free_failure:
        return f"no free path to line up with the object ({search.free_failure})"
    return "the tool never reached the object"


def _push_on(
    search: _Search,
    index: int,
    tools: Sequence[ToolPrimitive],
    held: HeldTool,
    half: tuple[float, float],
    goal: Callable[[Pose], bool],
    with_tool: Both,
    low: Workspace,
    straight: frozenset[str],
    depth: int = 40,
) -> int:
    """From a node at a contact, apply tool primitives greedily; return the last node.

    Of the primitives at the contact that make progress (each pushed once by
    :func:`~toolwise.motion.approach.push_once`, at the largest of ``SCALES``
    that collides with nothing and makes progress), the one that leaves the
    object nearest a target is taken; without targets, the first.
    """
    obj_space = low.with_footprint(object_discs(half))
    current = index
    for _ in range(depth):
        node = search.nodes[current]
        moves: list[tuple[float, int, ToolPrimitive, Pose, Pose, float]] = []
        for tool in tools:
            if not at_contact(node.robot, node.obj, tool, held, half):
                continue
            search.tool_moves += 1
            toward = partial(search.targets.towards, node.obj)  # progress only
            pushed = push_once(
                node.robot, node.obj, tool, held, half, straight, with_tool, obj_space, toward
            )
            if pushed is not None:
                robot, obj, scale = pushed
                moves.append((search.targets.cost(obj), len(moves), tool, robot, obj, scale))
        if not moves:
            return current
        _, _, tool, robot, obj, scale = min(moves)
        step = Step("tool", tool.name, robot, obj, primitive=tool.primitive, scale=scale)
        search.nodes.append(_Node(robot, obj, current, step))
        current = len(search.nodes) - 1
        if goal(obj):
            return current
    return current


def _steps(search: _Search, index: int) -> list[Step]:
    out = []
    while index > 0:
        node = search.nodes[index]
        assert node.step is not None
        out.append(node.step)
        index = node.parent
    return out[::-1]
