"""Solving a new instance with what was learned: choose a tool, plan, execute, repair.

The planner is given every candidate object and every learned action, as
in the paper: the learned preconditions are what choose the tool, and when
no plan exists, no tool will do, which is the answer (the robot does not
flail). For the report, every candidate is judged against the static part
of each learned action that would use it (the comparisons and attribute
checks), with the reason each that fails does. Among tools that all qualify,
the one with the widest margin (the least relative slack of any comparison)
breaks the tie: the task executed leaves the others of its type out. The
Executor runs the plan with monitoring and repair; a learned action is
carried out by :func:`toolwise.agent.using.use_tool`, in the way the
demonstration used the tool. If it fails, the robot puts that tool down,
and the planner chooses again without it, among the tools judged again as
the scene is then (what failed may have moved what it works on), until two
tools have been tried in the world (one the motion planner refused, which
never moved, does not count). When no plan is left and the motion planner
refused every tool tried before it moved (no tool motion reaches the
object), the robot has found by its own planning that no tool at hand will
do, and says so: "no suitable tool", not "failed".
"""

from __future__ import annotations

import itertools
import time
from collections.abc import Callable
from contextlib import ExitStack
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from toolwise.agent.create import Made, design_tool
from toolwise.agent.knowledge import KnowledgeBase, LearnedAction
from toolwise.agent.using import use_tool
from toolwise.core.errors import (
    KnowledgeError,
    PlanningFailure,
    PlanningTimeout,
    SimulationError,
)
from toolwise.core.logic import (
    Comparison,
    CompOp,
    Const,
    Literal,
    Var,
    comparison_holds,
    evaluate_term,
    substitute,
    substitute_atom,
)
from toolwise.core.state import AbstractState
from toolwise.core.syntax import parse_conditions
from toolwise.executor.behaviours import Context, Outcome, drop
from toolwise.executor.calibration import default_primitives
from toolwise.executor.drive import settled
from toolwise.executor.executor import Executor, ExecutorConfig
from toolwise.executor.tasks import observed_state, scene_objects
from toolwise.perception.abstract import abstract_state
from toolwise.planning.base import Budget, Plan, get_planner
from toolwise.problems import get_problem, make_scene, makeable, makeable_symbols, with_made
from toolwise.strips.domain import Domain, Problem
from toolwise.world.scene import SceneSpec
from toolwise.world.sim import SimConfig, Simulator

MAX_TOOLS = 2  # tools tried in the world, best first, before giving up
MAX_REPAIRS = 1  # replans of one tool's plan: a tool that fails twice is put down
PLAN_BUDGET = Budget(time_s=10.0)


@dataclass
class ToolJudgement:
    """One candidate tool against the learned precondition."""

    tool: str
    satisfies: bool
    margin: float
    why: str

    def to_json(self) -> dict[str, Any]:
        return {
            "tool": self.tool,
            "satisfies": self.satisfies,
            "margin": self.margin,
            "why": self.why,
        }


@dataclass
class SolveResult:
    """How solving one instance went."""

    success: bool
    answer: str  # "solved", "no suitable tool" or "failed"
    reason: str
    seed: int
    tools: list[ToolJudgement] = field(default_factory=list)
    tried: list[str] = field(default_factory=list)
    plan: list[str] = field(default_factory=list)
    executed: list[str] = field(default_factory=list)
    repairs: int = 0
    events: list[str] = field(default_factory=list)
    sim_time_s: float = 0.0
    wall_time_s: float = 0.0
    made: dict[str, Any] | None = None  # the tool the robot made to solve it, if any

    def to_json(self) -> dict[str, Any]:
        return {
            "success": self.success,
            "answer": self.answer,
            "reason": self.reason,
            "seed": self.seed,
            "tools": [t.to_json() for t in self.tools],
            "tried": self.tried,
            "plan": self.plan,
            "executed": self.executed,
            "repairs": self.repairs,
            "events": self.events,
            "sim_time_s": self.sim_time_s,
            "wall_time_s": self.wall_time_s,
            "made": self.made,
        }


def solve(
    knowledge: KnowledgeBase,
    problem: str,
    seed: int,
    video: str | None = None,
    scene: SceneSpec | None = None,
    progress: Callable[[str], None] = lambda _: None,
    config: SimConfig | None = None,
    disturb: Callable[[Simulator], None] | None = None,
    create: bool = False,
) -> SolveResult:
    """Solve instance ``seed`` of ``problem`` (or ``scene``) with the learned actions.

    ``config`` sets the simulator's sensing noise and faults (its seed is
    ``seed``); ``disturb``, when given, is called with the simulator every
    tenth of a simulated second while the plan runs (``toolwise bench faults``).
    With ``create``, when no tool at hand will do, the robot makes one
    (:mod:`toolwise.agent.create`), adds it to the scene and solves with it.
    """
    started = time.perf_counter()
    learned = [a for a in knowledge.learned if a.problem == problem]
    if not learned:
        raise KnowledgeError(f"the knowledge base has no learned action for {problem}")
    scene = scene or make_scene(problem, seed)
    domain = knowledge.domain(problem)
    goal = parse_conditions(", ".join(get_problem(problem).goal(scene)), source="goal")
    sim = Simulator(scene, replace(config or SimConfig(), seed=seed))
    objects = scene_objects(scene, domain)

    def task(among: tuple[tuple[str, str], ...], name: object) -> Problem:
        """The task from what is observed now, with the objects ``among``."""
        now = observed_state(domain, among, abstract_state(scene, settled(sim)))
        return Problem(f"{scene.name}-{name}", domain, among, now, goal)

    whole = task(objects, seed)
    tools = judge_all(learned, domain, objects, whole.init)
    result = SolveResult(False, "failed", "", seed, tools)
    try:
        # The planner chooses: a plan exists only with a tool the learned
        # preconditions accept.
        plan = get_planner("auto").solve(whole, PLAN_BUDGET)
    except (PlanningFailure, PlanningTimeout) as exc:
        result.answer = "no suitable tool"
        result.reason = f"no plan reaches the goal ({exc}): " + "; ".join(
            f"{t.tool}: {t.why}" for t in tools
        )
        if create:  # nothing at hand will do: make a tool that will, and solve again
            made, why, placed = _made_and_placed(
                knowledge, problem, seed, scene, domain, objects, whole.init
            )
            if made is not None:
                progress(f"making a {made.spec.kind.value} for {made.action}")
                again = solve(knowledge, problem, seed, video, placed, progress, config, disturb)
                again.made = made.to_json()
                again.wall_time_s = time.perf_counter() - started
                return again
            result.reason += f"; and none can be made: {why}"
        result.wall_time_s = time.perf_counter() - started
        return result
    types = {n: t for n, t in objects}
    with ExitStack() as stack:
        on_frame = None
        if video:
            from toolwise.world.render import record_video

            on_frame = record_video(stack, sim, video)
        if disturb is not None:
            on_frame = _disturbed(sim, disturb, on_frame)
        rng = np.random.default_rng(seed)
        # For each tool tried, why the motion planner refused it, while it refused
        # every attempt (None once the tool moved).
        refused: dict[str, str | None] = {}
        behaviours = {a.model.name: _tool_behaviour(a, knowledge, seed, refused) for a in learned}
        put_down: set[str] = set()
        judged = tools  # the judgements the choice is made by, of the scene as it is now
        for _ in objects:  # each pass puts a tool down, or ends
            named = _tools_in(plan, learned)
            # A plan with no learned action (the goal is in reach without a
            # tool, as perceived) is carried out all the same.
            choice = _preferred(named[0], judged, types, put_down) if named else None
            label = choice or "with no tool"
            others: set[str] = set()
            if choice is not None:
                held = sim.observe().gripper.held
                if held is not None and held != choice:
                    drop(Context(sim, scene, default_primitives(), rng), held)
                progress(f"planning with {choice}")
                result.tried.append(choice)
                # Of the tools that would do, the one with the widest margin is
                # used: the others of its type are left out of the task executed.
                others = {
                    t.tool for t in judged if t.tool != choice and types[t.tool] == types[choice]
                }
            chosen = tuple(o for o in objects if o[0] not in others | put_down)
            executor = Executor(
                sim,
                scene,
                task(chosen, choice or "no-tool"),
                default_primitives(),
                rng,
                ExecutorConfig(max_repairs=MAX_REPAIRS),
                None,
                on_frame,
                behaviours,
            )
            try:
                report = executor.run()
            except SimulationError as exc:
                result.reason = f"{label}: the simulation diverged: {exc}"
                break
            result.plan = report.plan
            result.executed += report.executed
            result.repairs += report.repairs
            result.events += report.events
            if report.success:
                result.success, result.answer, result.reason = True, "solved", report.reason
                break
            result.reason = f"{label}: {report.reason}"
            if choice is None:
                break
            put_down.add(choice)
            # Tools tried in the world: one the motion planner refused never moved.
            if sum(refused.get(t) is None for t in result.tried) == MAX_TOOLS:
                break
            if sim.observe().gripper.held == choice:  # put down, so that another can be taken
                drop(Context(sim, scene, default_primitives(), rng), choice)
            rest = tuple(o for o in objects if o[0] not in put_down)
            now = task(rest, seed)
            # What failed may have moved things (a reward pushed across to the
            # other wall): the tools are judged again, as the scene is now.
            judged = judge_all(learned, domain, rest, now.init)
            try:
                plan = get_planner("auto").solve(now, PLAN_BUDGET)
            except (PlanningFailure, PlanningTimeout):
                if all(refused.get(t) for t in result.tried):
                    result.answer = "no suitable tool"
                    result.reason = (
                        "the motion planner refused every tool the learned preconditions "
                        "accept before it moved: "
                        + "; ".join(f"{t}: {refused[t]}" for t in result.tried)
                    )
                break
    result.sim_time_s = sim.time
    result.wall_time_s = time.perf_counter() - started
    return result


def tool_for(
    knowledge: KnowledgeBase, problem: str, seed: int, scene: SceneSpec | None = None
) -> tuple[Made | None, str, SceneSpec]:
    """The tool the robot would make for instance ``seed`` (or ``scene``), placed in it:
    the tool (None when none can be made), why not, and the scene with it."""
    scene = scene or make_scene(problem, seed)
    domain = knowledge.domain(problem)
    sim = Simulator(scene, SimConfig(seed=seed))
    objects = scene_objects(scene, domain)
    state = observed_state(domain, objects, abstract_state(scene, settled(sim)))
    return _made_and_placed(knowledge, problem, seed, scene, domain, objects, state)


def _made_and_placed(
    knowledge: KnowledgeBase,
    problem: str,
    seed: int,
    scene: SceneSpec,
    domain: Domain,
    objects: tuple[tuple[str, str], ...],
    state: AbstractState,
) -> tuple[Made | None, str, SceneSpec]:
    """The tool to make for ``scene`` as perceived (``state``), and the scene with it
    placed where the problem's tools lie; or None, why, and ``scene`` as it is."""
    at_hand = {o.name: o for o in scene.objects}
    made, why = design_tool(
        knowledge,
        problem,
        domain,
        objects,
        state,
        at_hand,
        makeable(problem),
        makeable_symbols(problem),
    )
    if made is None:
        return None, why, scene
    placed = with_made(problem, scene, made.spec, seed)
    return replace(made, spec=placed.object(made.spec.name)), "", placed


def _tools_in(plan: Plan, learned: list[LearnedAction]) -> list[str]:
    """The tools the plan's learned actions use, in the plan's order."""
    by_name = {a.model.name: a for a in learned}
    out: list[str] = []
    for step in plan.steps:
        action = by_name.get(step.name)
        if action is None:
            continue
        params = [p.var.name for p in action.model.parameters]
        tool = str(step.args[params.index(action.tool_parameter)])
        if tool not in out:
            out.append(tool)
    return out


def _preferred(
    planned: str, tools: list[ToolJudgement], types: dict[str, str], put_down: set[str]
) -> str:
    """The planned tool, or another of its type that satisfies as much with a wider margin."""
    fit = [
        t
        for t in tools
        if t.satisfies and types.get(t.tool) == types.get(planned) and t.tool not in put_down
    ]
    best = sorted(fit, key=lambda t: (-t.margin, t.tool))
    return best[0].tool if best else planned


def judge_all(
    learned: list[LearnedAction],
    domain: Domain,
    objects: tuple[tuple[str, str], ...],
    state: AbstractState,
) -> list[ToolJudgement]:
    """Judge every candidate tool against every learned action that would use it.

    A tool satisfies the learned preconditions when it satisfies each action
    of its type; its margin is the least of theirs, and a tool that fails
    says which action's precondition it fails and why.
    """
    merged: dict[str, ToolJudgement] = {}
    for action in learned:
        for judged in judge_tools(action, domain, objects, state):
            before = merged.get(judged.tool)
            if before is None or (before.satisfies and not judged.satisfies):
                merged[judged.tool] = judged
            elif before.satisfies:
                before.margin = min(before.margin, judged.margin)
    return list(merged.values())


def judge_tools(
    action: LearnedAction,
    domain: Domain,
    objects: tuple[tuple[str, str], ...],
    state: AbstractState,
) -> list[ToolJudgement]:
    """Judge every object of the tool's type against the precondition's static part.

    The static part is what no action changes: the comparisons of attributes,
    and literals of predicates no action adds or deletes (``colour``).
    """
    model = action.model
    fluent = domain.fluent_predicates()
    static = [
        c for c in model.precondition if isinstance(c, Comparison) or c.atom.predicate not in fluent
    ]
    between_objects = [c for c in static if isinstance(c, Comparison) and _objects_only(c)]
    numeric = [c for c in static if c not in between_objects]
    by_type = {p.var: [n for n, t in objects if t == p.type] for p in model.parameters}
    tool_var = Var(action.tool_parameter)
    others = [p.var for p in model.parameters if p.var != tool_var]
    out = []
    for tool in by_type[tool_var]:
        best: tuple[float, str] | None = None
        why = "no object to use it on"
        for combo in itertools.product(*(by_type[v] for v in others)):
            theta = {
                tool_var: Const(tool),
                **{v: Const(o) for v, o in zip(others, combo, strict=True)},
            }
            if not all(_holds(c, theta, state) for c in between_objects):
                continue  # not a grounding at all: a group's members are distinct
            margin, failed = _margin(numeric, theta, state)
            if failed is None and (best is None or margin > best[0]):
                best = (margin, "")
            elif failed is not None:
                why = failed
        if best is not None:
            out.append(ToolJudgement(tool, True, best[0], "satisfies it"))
        else:
            out.append(ToolJudgement(tool, False, 0.0, why))
    return out


def _objects_only(comparison: Comparison) -> bool:
    """Whether a comparison relates two objects (``Box != Box2``), not numbers."""
    return isinstance(comparison.left, Var) and isinstance(comparison.right, Var)


def _holds(comparison: Comparison, theta: dict[Var, Const], state: AbstractState) -> bool:
    return comparison_holds(substitute(comparison, theta), state)  # type: ignore[arg-type]


def _margin(
    conditions: list[Comparison | Literal], theta: dict[Var, Const], state: AbstractState
) -> tuple[float, str | None]:
    """The least relative slack of the comparisons, or the first condition that fails."""
    margin = float("inf")
    for cond in conditions:
        ground = substitute(cond, theta)
        if isinstance(ground, Literal):
            if (ground.atom in state) != ground.positive:
                return 0.0, f"{ground} does not hold"
            continue
        assert isinstance(ground, Comparison)
        left, right = evaluate_term(ground.left, state), evaluate_term(ground.right, state)
        if not isinstance(left, int | float) or not isinstance(right, int | float):
            return 0.0, f"{ground} cannot be judged: an attribute is unknown"
        right = ground.bound(right)
        if not ground.op.holds(left, right):
            return 0.0, f"{ground} is false ({left:g} against {right:g})"
        slack = (left - right) if ground.op in (CompOp.GT, CompOp.GE) else (right - left)
        margin = min(margin, slack / max(abs(right), 1e-6))
    return margin, None


def _tool_behaviour(
    action: LearnedAction, knowledge: KnowledgeBase, seed: int, refused: dict[str, str | None]
) -> Callable[..., Outcome]:
    """The behaviour that carries out a learned action: attempt the tool motion.
    ``refused`` keeps, for each tool, why the motion planner refused it while it
    refused every attempt with it, before the tool moved, and None after."""
    params = [p.var.name for p in action.model.parameters]

    def run(ctx: Context, *args: str) -> Outcome:
        bound = dict(zip(params, args, strict=True))
        tool, obj = bound[action.tool_parameter], bound[action.object_parameter]
        theta = {Var(k): Const(v) for k, v in bound.items()}
        effects = tuple(Literal(substitute_atom(a, theta), False) for a in action.model.delete)
        effects += tuple(Literal(substitute_atom(a, theta)) for a in action.model.add)
        result = use_tool(ctx, knowledge.tool_primitives, action.use, tool, obj, effects, seed)
        if refused.get(tool, "") is not None:
            refused[tool] = (result.reason or "refused") if result.refused else None
        return Outcome(result.success, result.reason, replans=result.replans)

    return run


def _disturbed(
    sim: Simulator, disturb: Callable[[Simulator], None], frame: Callable[[], None] | None
) -> Callable[[], None]:
    """A frame callback that disturbs the world, then records the frame (if recording)."""

    def on_frame() -> None:
        disturb(sim)
        if frame is not None:
            frame()

    return on_frame
