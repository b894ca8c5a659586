"""Solving a new instance with what was learned: choose a tool, plan, execute, repair.

The learned action's precondition says which tools will do. Before planning,
the agent judges every candidate tool against its static part (the
comparisons and attribute checks) and says why each that fails does. When
none satisfies it, that is the answer, and the robot does not flail. When
several do, it takes them in order of the margin by which they satisfy it
(the least relative slack of any comparison, widest first), and plans with
one at a time: the Executor runs the plan with monitoring and repair, and
the learned action itself is carried out by an attempt of the tool motion.
If the attempt fails, the robot puts that tool down and tries the next.
"""

from __future__ import annotations

import itertools
import time
from collections.abc import Callable
from contextlib import ExitStack
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from toolwise.agent.knowledge import KnowledgeBase, LearnedAction
from toolwise.agent.trials import attempt_with
from toolwise.core.errors import KnowledgeError
from toolwise.core.logic import (
    Comparison,
    CompOp,
    Const,
    Literal,
    Var,
    evaluate_term,
    substitute,
    substitute_atom,
)
from toolwise.core.state import AbstractState
from toolwise.core.syntax import parse_conditions
from toolwise.executor.behaviours import Context, Outcome, drop
from toolwise.executor.calibration import default_primitives
from toolwise.executor.executor import Executor, ExecutorConfig
from toolwise.executor.tasks import observed_state, scene_objects
from toolwise.perception.abstract import abstract_state
from toolwise.problems import get_problem, make_scene
from toolwise.strips.domain import Domain, Problem
from toolwise.world.scene import SceneSpec
from toolwise.world.sim import SimConfig, Simulator

MAX_TOOLS = 2  # tools tried, best first, before giving up
MAX_REPAIRS = 1  # replans of one tool's plan: a tool that fails twice is put down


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
        }


def solve(
    knowledge: KnowledgeBase,
    problem: str,
    seed: int,
    video: str | None = None,
    scene: SceneSpec | None = None,
    progress: Callable[[str], None] = lambda _: None,
) -> SolveResult:
    """Solve instance ``seed`` of ``problem`` (or ``scene``) with the learned actions."""
    started = time.perf_counter()
    learned = [a for a in knowledge.learned if a.problem == problem]
    if not learned:
        raise KnowledgeError(f"the knowledge base has no learned action for {problem}")
    scene = scene or make_scene(problem, seed)
    domain = knowledge.domain(problem)
    goal = parse_conditions(", ".join(get_problem(problem).goal(scene)), source="goal")
    sim = Simulator(scene, SimConfig(seed=seed))
    objects = scene_objects(scene, domain)
    state = observed_state(domain, objects, abstract_state(scene, sim.observe()))
    action = learned[0]
    tools = judge_tools(action, domain, objects, state)
    result = SolveResult(False, "failed", "", seed, tools)
    fit = sorted((t for t in tools if t.satisfies), key=lambda t: (-t.margin, t.tool))
    if not fit:
        result.answer = "no suitable tool"
        result.reason = "no candidate satisfies the learned precondition: " + "; ".join(
            f"{t.tool}: {t.why}" for t in tools
        )
        result.wall_time_s = time.perf_counter() - started
        return result
    tool_type = action.model.parameter_type(Var(action.tool_parameter))
    with ExitStack() as stack:
        on_frame = None
        if video:
            from toolwise.world.render import record_video

            on_frame = record_video(stack, sim, video)
        rng = np.random.default_rng(seed)
        behaviours = {a.model.name: _tool_behaviour(a, knowledge, seed) for a in learned}
        for choice in fit[:MAX_TOOLS]:
            held = sim.observe().gripper.held
            if held is not None and held != choice.tool:
                drop(Context(sim, scene, default_primitives(), rng), held)
            progress(f"planning with {choice.tool}")
            result.tried.append(choice.tool)
            others = {t.tool for t in tools} - {choice.tool}
            chosen_objects = tuple(o for o in objects if not (o[1] == tool_type and o[0] in others))
            now = observed_state(domain, chosen_objects, abstract_state(scene, sim.observe()))
            task = Problem(f"{scene.name}-{choice.tool}", domain, chosen_objects, now, goal)
            executor = Executor(
                sim,
                scene,
                task,
                default_primitives(),
                rng,
                ExecutorConfig(max_repairs=MAX_REPAIRS),
                None,
                on_frame,
                behaviours,
            )
            report = executor.run()
            result.plan = report.plan
            result.executed += report.executed
            result.repairs += report.repairs
            result.events += report.events
            if report.success:
                result.success, result.answer, result.reason = True, "solved", report.reason
                break
            result.reason = f"{choice.tool}: {report.reason}"
    result.sim_time_s = sim.time
    result.wall_time_s = time.perf_counter() - started
    return result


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
            margin, failed = _margin(static, theta, state)
            if failed is None and (best is None or margin > best[0]):
                best = (margin, "")
            elif failed is not None:
                why = failed
        if best is not None:
            out.append(ToolJudgement(tool, True, best[0], "satisfies it"))
        else:
            out.append(ToolJudgement(tool, False, 0.0, why))
    return out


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
        right += ground.offset
        if not ground.op.holds(left, right):
            return 0.0, f"{ground} is false ({left:g} against {right:g})"
        slack = (left - right) if ground.op in (CompOp.GT, CompOp.GE) else (right - left)
        margin = min(margin, slack / max(abs(right), 1e-6))
    return margin, None


def _tool_behaviour(
    action: LearnedAction, knowledge: KnowledgeBase, seed: int
) -> Callable[..., Outcome]:
    """The behaviour that carries out a learned action: attempt the tool motion."""
    params = [p.var.name for p in action.model.parameters]

    def run(ctx: Context, *args: str) -> Outcome:
        bound = dict(zip(params, args, strict=True))
        tool, obj = bound[action.tool_parameter], bound[action.object_parameter]
        theta = {Var(k): Const(v) for k, v in bound.items()}
        effects = tuple(Literal(substitute_atom(a, theta), False) for a in action.model.delete)
        effects += tuple(Literal(substitute_atom(a, theta)) for a in action.model.add)
        result = attempt_with(ctx, knowledge.tool_primitives, tool, obj, effects, seed)
        return Outcome(result.success, result.reason, replans=result.replans)

    return run
