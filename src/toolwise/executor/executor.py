"""The Executor: run a plan's actions in the world, monitor them, repair the plan.

The loop::

    observe; plan from the observed state
    repeat:
        judge the plan against what is observed (planning.monitor.assess)
        goal holds          -> done
        plan broken         -> replan from the observed state (at most max_repairs times)
        otherwise           -> run the next action's behaviour, observe again

Learned actions are carried out by the behaviours given in ``learned``, by
action name (the agent passes one that attempts the tool motion).

Every observation is logged in a :class:`~toolwise.core.trace.Trace` of
abstract (and primitive) states. An action whose behaviour fails counts as a
missing effect: the next judgement sees it and the plan is repaired.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np

from toolwise.core.errors import PlanningFailure, PlanningTimeout
from toolwise.core.trace import Trace, TraceStep
from toolwise.executor.actions import BEHAVIOURS
from toolwise.executor.behaviours import Behaviour, BehaviourConfig, Context
from toolwise.executor.drive import settled
from toolwise.executor.recorder import RecordingRobot
from toolwise.executor.tasks import observed_state, scene_objects
from toolwise.motion.primitives import CalibratedPrimitive
from toolwise.perception.abstract import abstract_state
from toolwise.planning.base import Budget, Plan, get_planner
from toolwise.planning.monitor import Verdict, assess, repair
from toolwise.strips.domain import Problem
from toolwise.world.interface import RobotInterface
from toolwise.world.scene import SceneSpec

Perturbation = Callable[[int, str], None]


@dataclass(frozen=True, slots=True)
class ExecutorConfig:
    """How the Executor plans, repairs and records."""

    planner: str = "auto"
    plan_budget: Budget = Budget(time_s=10.0)
    max_repairs: int = 3
    record_every_s: float = 0.25
    behaviours: BehaviourConfig = BehaviourConfig()


@dataclass
class ExecutionReport:
    """What happened: success, the plans, the actions run, repairs and timings."""

    success: bool
    reason: str
    plan: list[str]
    executed: list[str] = field(default_factory=list)
    repairs: int = 0
    sim_time_s: float = 0.0
    wall_time_s: float = 0.0
    trace: Trace = field(default_factory=Trace)
    events: list[str] = field(default_factory=list)


class Executor:
    """Run plans for one task in one world."""

    def __init__(
        self,
        robot: RobotInterface,
        scene: SceneSpec,
        problem: Problem,
        primitives: tuple[CalibratedPrimitive, ...],
        rng: np.random.Generator,
        config: ExecutorConfig = ExecutorConfig(),
        perturb: Perturbation | None = None,
        on_frame: Callable[[], None] | None = None,
        learned: Mapping[str, Behaviour] | None = None,
    ) -> None:
        self.recorder = RecordingRobot(robot, config.record_every_s, on_frame)
        self.scene = scene
        self.problem = problem
        self.objects = problem.objects or scene_objects(scene, problem.domain)
        self.config = config
        self.perturb = perturb
        self.context = Context(self.recorder, scene, primitives, rng, config.behaviours)
        self.planner = get_planner(config.planner)
        self.behaviours = {name: run for name, (_, run) in BEHAVIOURS.items()}
        self.behaviours.update(learned or {})
        missing = [a.name for a in problem.domain.actions if a.name not in self.behaviours]
        if missing:
            raise PlanningFailure(
                f"no behaviour carries out {', '.join(missing)}", reason="unknown action"
            )

    def observe(self) -> Problem:
        """Return the task as it stands now: the observed state as the initial one.

        The robot is standing still between actions, so the state is perceived
        from several position readings averaged (:func:`drive.settled`): one
        noisy reading can put an object out of the tube it is in.
        """
        state = settled(self.recorder)
        full = abstract_state(self.scene, state)
        return self.problem.with_init(observed_state(self.problem.domain, self.objects, full))

    def run(self) -> ExecutionReport:
        """Plan, execute with monitoring, and repair; return what happened."""
        started = time.perf_counter()
        t0 = self.recorder.time
        report = ExecutionReport(False, "", [])
        current = self.observe()
        self._log(report, current)
        try:
            plan = self.planner.solve(current, self.config.plan_budget)
        except (PlanningFailure, PlanningTimeout) as exc:
            return self._finish(report, False, str(exc), started, t0)
        report.plan = plan.text()
        step = 0
        while True:
            judged = assess(current, plan, step, current.init)
            if judged.verdict is Verdict.GOAL_REACHED:
                return self._finish(report, True, "the goal holds", started, t0)
            if judged.verdict.needs_repair or step >= len(plan.steps):
                report.events.append(judged.describe())
                if report.repairs >= self.config.max_repairs:
                    return self._finish(
                        report,
                        False,
                        f"gave up after {report.repairs} repairs: {judged.describe()}",
                        started,
                        t0,
                    )
                report.repairs += 1
                try:
                    plan = self._repair(current)
                except (PlanningFailure, PlanningTimeout) as exc:
                    return self._finish(report, False, f"repair failed: {exc}", started, t0)
                report.plan = plan.text()
                step = 0
                continue
            action = plan.steps[step]
            outcome = self.behaviours[action.name](self.context, *action.args)
            report.executed.append(str(action))
            if not outcome.success:
                report.events.append(f"{action} failed: {outcome.reason}")
            if self.perturb is not None:
                self.perturb(step, str(action))
            step += 1
            current = self.observe()
            self._log(report, current)

    def _repair(self, current: Problem) -> Plan:
        return repair(current, current.init, self.planner, self.config.plan_budget)

    def _log(self, report: ExecutionReport, current: Problem) -> None:
        for state in self.recorder.log:
            full = abstract_state(self.scene, state, attributes=False)
            report.trace.append(TraceStep(state.time, full, state))
        self.recorder.log.clear()
        now = self.recorder.observe()
        if not report.trace.steps or now.time > report.trace.steps[-1].t:
            report.trace.append(TraceStep(now.time, current.init, now))

    def _finish(
        self, report: ExecutionReport, success: bool, reason: str, started: float, t0: float
    ) -> ExecutionReport:
        report.success = success
        report.reason = reason
        report.sim_time_s = self.recorder.time - t0
        report.wall_time_s = time.perf_counter() - started
        return report
