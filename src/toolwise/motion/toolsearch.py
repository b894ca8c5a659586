"""The tool-use Motion Generator's search: over the joint state, with the tool primitives as edges.

The greedy chain of :mod:`.generator` pushes the object straight toward a
goal pose it can see along a ray. Where no straight push will do (an
obstacle stands between the object and the goal, or the object must turn on
the way) the generator searches instead, as the paper's Motion Generator
does, in the joint state of the robot, with its tool, and the object.

A node is that state. Its edges are the ones the generator knows:

* a **push**: a learned tool primitive from a node where the tip is at its
  contact. The object moves by the primitive's measured displacement and the
  robot by :mod:`.pushes`' model (the one hand-written part: a steered
  straight push needs the robot's own travel, which the primitive, measured
  at the tip, does not give). The object is checked against the static
  scene at the push's end and halfway; robot and tool at its end;
* a **re-contact**: let go, go round, touch again: an approach
  (:mod:`.approach`) to another contact at the object where it lies, and
  its first push. It costs ``RECONTACT`` pushes, so the search goes round
  only when it must.

The search is weighted A* (``f = g + WEIGHT * h``), where ``h`` is the
object's distance to the nearest goal pose (its heading counted at
``HEADING_M_PER_RAD``), in pushes. The goal poses are the targets the rays
of :mod:`.targets` found and the poses among ``GOAL_DRAWS`` random ones at
which the goal holds: the search is drawn toward the goal region, and
toward the contacts whose primitive moves the object there. States are told
apart on a grid of ``CELL_M`` and ``CELL_RAD``.

Free paths to a re-contact's line-up pose are planned lazily, once a node
in the goal region is reached, in order along its branch. A branch whose
free path cannot be found is cut off there and the search goes on. Budgets
are counted (expansions and free-path attempts), so the same seed gives the
same plan on any machine.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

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
from toolwise.motion.geometry import Workspace
from toolwise.motion.holding import AvoidingObject, Both, HeldTool
from toolwise.motion.primitives import CalibratedPrimitive, Pose, wrap
from toolwise.motion.targets import Targets
from toolwise.motion.tools import ToolPrimitive

if TYPE_CHECKING:
    from toolwise.motion.generator import GeneratorConfig

WEIGHT = 4.0  # of the heuristic: greedy, and still round obstacles (the field goes round)
RECONTACT = 6.0  # what letting go and touching again costs, in pushes
HEADING_M_PER_RAD = 0.3  # what a radian of the object's heading counts, in metres
TURN_PUSHES = 3.0  # what the heuristic counts a turning push as, in pushes (see heuristic)
MIN_TURN_RAD = 0.02  # a push that turns the object less leaves its heading out of the heuristic
GOAL_DRAWS = 2000  # random positions drawn to find goal poses, a round
GOAL_ROUNDS = 5  # rounds of draws, while neither they nor the rays found any
SAME_HEADING_RAD = 0.05  # headings tried for goal poses are at least this far apart
CELL_M = 0.03  # m: states closer than this (and CELL_RAD) are the same
CELL_RAD = 0.1
FIELD_M = 0.05  # m: the grid of the heuristic's distance field


@dataclass
class _Node:
    robot: Pose
    obj: Pose
    parent: int
    tool: ToolPrimitive | None  # the primitive of the push that led here
    scale: float = 1.0
    lineup: LineUp | None = None  # the re-contact this push started with, if any
    cost: float = 0.0
    cut: bool = False  # a free path on the way here could not be found


class _Field:
    """How far the object is from the goal poses going round what is in the way: the
    length of the shortest 8-connected path over a ``FIELD_M`` grid of the positions
    its footprint fits at, at its heading at the start or at a goal pose's heading.

    A goal pose is where the field starts even where its cell's centre does not fit
    (the pose itself does, a little off the centre). Counting a cell free at any of
    those headings keeps the field a relaxation: an object turned as it starts may
    not fit against what the goal is about, where turned as the goal is it does."""

    def __init__(self, goals: list[Pose], space: Workspace, heading: float) -> None:
        x0, x1, y0, y1 = space.bounds
        self.origin, self.shape = (
            (x0, y0),
            (
                int(math.ceil((x1 - x0) / FIELD_M)) + 1,
                int(math.ceil((y1 - y0) / FIELD_M)) + 1,
            ),
        )
        xs = x0 + FIELD_M * np.arange(self.shape[0])
        ys = y0 + FIELD_M * np.arange(self.shape[1])
        grid = np.stack(np.meshgrid(xs, ys, indexing="ij"), axis=-1)
        free = np.zeros(self.shape, dtype=bool)
        for h in {wrap(heading), *(wrap(g[2]) for g in goals)}:
            free |= space.valid(np.concatenate([grid, np.full(grid.shape[:2] + (1,), h)], axis=-1))
        self.metres = np.full(self.shape, np.inf)
        frontier: list[tuple[float, int, int]] = []
        for g in goals:
            i, j = self._cell(g)
            if self._inside(i, j) and self.metres[i, j] > 0.0:
                free[i, j] = True
                self.metres[i, j] = 0.0
                frontier.append((0.0, i, j))
        heapq.heapify(frontier)
        steps = [(di, dj, FIELD_M * math.hypot(di, dj)) for di in (-1, 0, 1) for dj in (-1, 0, 1)]
        while frontier:
            d, i, j = heapq.heappop(frontier)
            if d > self.metres[i, j]:
                continue
            for di, dj, length in steps:
                a, b = i + di, j + dj
                if length and self._inside(a, b) and free[a, b] and d + length < self.metres[a, b]:
                    self.metres[a, b] = d + length
                    heapq.heappush(frontier, (d + length, a, b))

    def _cell(self, pose: Pose) -> tuple[int, int]:
        return (
            int(round((pose[0] - self.origin[0]) / FIELD_M)),
            int(round((pose[1] - self.origin[1]) / FIELD_M)),
        )

    def _inside(self, i: int, j: int) -> bool:
        return 0 <= i < self.shape[0] and 0 <= j < self.shape[1]

    def metres_from(self, pose: Pose) -> float | None:
        """The path length to the nearest goal pose, or None where none is known."""
        i, j = self._cell(pose)
        if not self._inside(i, j) or not math.isfinite(self.metres[i, j]):
            return None
        return float(self.metres[i, j])


@dataclass
class _Search:
    nodes: list[_Node]
    goals: list[Pose]
    step_m: float  # how far one push moves the object, the longest a primitive does
    turn_rad: float  # how far one push turns it, the most a primitive does (0: none will)
    distances: _Field
    seen: set[tuple[int, int, int]] = field(default_factory=set)
    counts: ApproachCounts = field(default_factory=ApproachCounts)

    def heuristic(self, obj: Pose) -> float:
        """Pushes to the goal, about: round what is in the way where the field knows
        the way, straight otherwise; and the pushes that turn the object to the
        nearest goal pose's heading, at the most a primitive turns it.

        A turning push counts ``TURN_PUSHES``: it moves the object as well, and
        a goal against something leaves no room to turn in beside it, so an
        object that arrives turned must be backed off and come again. Counted
        as one push, the search turns late: three ramps in six turned by 0.6 to
        1 rad reach the platform in ``bench obstacles``; counted as two, five;
        as three, all six."""
        if not self.goals:
            return 0.0
        nearest = min(self.goals, key=lambda g: _distance(obj, g))
        metres = self.distances.metres_from(obj)
        if metres is None:
            metres = math.dist(obj[:2], nearest[:2])
        turns = abs(wrap(obj[2] - nearest[2])) / self.turn_rad if self.turn_rad else 0.0
        return metres / self.step_m + TURN_PUSHES * turns


def search_tool_motion(
    robot: Pose,
    obj: Pose,
    half: tuple[float, float],
    goal: Callable[[Pose], bool],
    held: HeldTool,
    free: Sequence[CalibratedPrimitive],
    tools: Sequence[ToolPrimitive],
    with_tool: Both,
    carrying: Both,
    obj_space: Workspace,
    targets: Targets,
    straight: frozenset[str],
    rng: np.random.Generator,
    config: GeneratorConfig,
) -> list[Step] | None:
    """Search from the robot and object poses; return the plan's steps, or None.

    The spaces are the generator's: ``with_tool`` the robot's body and the
    tool held low, ``carrying`` the same with the tool carried high (free
    edges), ``obj_space`` the static scene for the object's footprint.
    """
    step_m = max((t.moves_object_m for t in tools), default=0.0)
    if step_m <= 0.0:
        return None
    turn_rad = max((abs(t.object.dtheta) for t in tools), default=0.0)
    goals = _goal_poses(goal, targets, obj_space, obj[2], rng)
    search = _Search(
        [_Node(robot, obj, -1, None)],
        goals,
        step_m,
        turn_rad if turn_rad > MIN_TURN_RAD else 0.0,
        _Field(goals, obj_space, obj[2]),
    )
    frontier = [(WEIGHT * search.heuristic(obj), 0, 0)]
    counter, planned = 1, 0
    for _ in range(config.search_expansions):
        if not frontier:
            return None
        _, _, index = heapq.heappop(frontier)
        if not _alive(search.nodes, index):
            continue
        children = _children(
            search, index, half, held, tools, with_tool, carrying, obj_space, straight
        )
        for child in children:
            search.nodes.append(child)
            if goal(child.obj):
                planned += 1
                end = len(search.nodes) - 1
                steps = _materialise(search.nodes, end, half, carrying, free, rng, config)
                if steps is not None:
                    return steps
                if planned >= config.search_free_paths:
                    return None
                continue
            f = child.cost + WEIGHT * search.heuristic(child.obj)
            heapq.heappush(frontier, (f, counter, len(search.nodes) - 1))
            counter += 1
    return None


def _goal_poses(
    goal: Callable[[Pose], bool],
    targets: Targets,
    space: Workspace,
    heading: float,
    rng: np.random.Generator,
) -> list[Pose]:
    """Poses in the goal region: the rays' targets, and random positions at which the
    goal holds at one of a few headings, the object's own first.

    A goal about where an object stands against something usually wants it
    square to that thing, so the other headings are the axes of the arena and
    of each obstacle, not headings drawn at random (which would almost never
    fall in a narrow band).
    """
    headings = _headings(heading, space)
    x0, x1, y0, y1 = space.bounds
    found: list[Pose] = []
    for _ in range(GOAL_ROUNDS):  # a small region may take more than one round to hit
        xs, ys = rng.uniform(x0, x1, GOAL_DRAWS), rng.uniform(y0, y1, GOAL_DRAWS)
        rows = [np.stack([xs, ys, np.full(GOAL_DRAWS, h)], axis=1) for h in headings]
        fits = space.valid(np.stack(rows, axis=1))
        for k in range(GOAL_DRAWS):
            for j, h in enumerate(headings):
                pose = (float(xs[k]), float(ys[k]), h)
                if fits[k, j] and goal(pose):
                    found.append(pose)
                    break
        if found or targets.poses:
            break
    return [*targets.poses, *found]


def _headings(heading: float, space: Workspace) -> list[float]:
    """The object's heading, then the axes of the arena and of the obstacles, once each."""
    out = [wrap(heading)]
    for yaw in (0.0, *(r.yaw for r in space.obstacles)):
        for quarter in range(4):
            h = wrap(yaw + quarter * math.pi / 2)
            if all(abs(wrap(h - o)) > SAME_HEADING_RAD for o in out):
                out.append(h)
    return out


def _distance(a: Pose, b: Pose) -> float:
    return math.dist(a[:2], b[:2]) + HEADING_M_PER_RAD * abs(wrap(a[2] - b[2]))


def _alive(nodes: list[_Node], index: int) -> bool:
    while index >= 0:
        if nodes[index].cut:
            return False
        index = nodes[index].parent
    return True


def _children(
    search: _Search,
    index: int,
    half: tuple[float, float],
    held: HeldTool,
    tools: Sequence[ToolPrimitive],
    with_tool: Both,
    carrying: Both,
    obj_space: Workspace,
    straight: frozenset[str],
) -> list[_Node]:
    """The nodes one push away: from where the tip is, and from every free re-contact."""
    node = search.nodes[index]
    starts: list[tuple[LineUp | None, Pose, ToolPrimitive, float]] = [
        (None, node.robot, t, 1.0) for t in tools if at_contact(node.robot, node.obj, t, held, half)
    ]
    around = AvoidingObject(carrying, node.obj, half, carrying.body.footprint)
    for approach in lineups(node.obj, half, held, tools, with_tool, search.counts):
        if around.clearance_ok(*approach.start):  # where its free path must end is free
            starts.append((approach, approach.contact, approach.tool, 1.0 + RECONTACT))
    out = []
    for lineup, robot, tool, cost in starts:
        pushed = push_once(robot, node.obj, tool, held, half, straight, with_tool, obj_space)
        if pushed is None:
            continue
        moved_robot, moved_obj, scale = pushed
        halfway = ((node.obj[0] + moved_obj[0]) / 2, (node.obj[1] + moved_obj[1]) / 2, moved_obj[2])
        if not obj_space.clearance_ok(*halfway):
            continue
        key = (
            round(moved_obj[0] / CELL_M),
            round(moved_obj[1] / CELL_M),
            round(wrap(moved_obj[2]) / CELL_RAD),
        )
        if key in search.seen:
            continue
        search.seen.add(key)
        out.append(
            _Node(moved_robot, moved_obj, index, tool, scale, lineup, node.cost + cost * scale)
        )
    return out


def _materialise(
    nodes: list[_Node],
    end: int,
    half: tuple[float, float],
    carrying: Both,
    free: Sequence[CalibratedPrimitive],
    rng: np.random.Generator,
    config: GeneratorConfig,
) -> list[Step] | None:
    """The steps from the root to ``end``, with the free paths to each re-contact
    planned in order; None (and the branch cut where it failed) when one has none."""
    branch = []
    while end > 0:
        branch.append(end)
        end = nodes[end].parent
    steps: list[Step] = []
    for index in reversed(branch):
        node, parent = nodes[index], nodes[nodes[index].parent]
        assert node.tool is not None
        lineup = node.lineup
        if lineup is not None:
            via = parent.robot
            if not on_line(parent.robot, lineup):
                route = free_route(
                    parent.robot, parent.obj, half, lineup, carrying, free, rng, config
                )
                if isinstance(route, str):
                    node.cut = True
                    return None
                steps += [Step("free", name, pose, parent.obj) for name, pose in route]
                via = lineup.start
            steps.append(approach_step(lineup, parent.obj, via))
        tool = node.tool
        steps.append(
            Step(
                "tool", tool.name, node.robot, node.obj, primitive=tool.primitive, scale=node.scale
            )
        )
    return steps
