"""The architecture as one robot: watch, explain, learn the manipulation, experiment,
generalise, incorporate.

Each stage is a method named after the paper's module that does it, and
each is timed. The agent never sees the rival's controller: it is handed a
``watch`` function that returns what it saw (the trace of abstract states)
and the scene as it perceived it, and everything after that it works out
from the trace and from its own experiments in the simulator.

Learning adds to a :class:`KnowledgeBase`, which may already hold what was
learned before, for this problem or another.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from toolwise.agent.knowledge import Concept, KnowledgeBase, LearnedAction
from toolwise.agent.trials import Setting, Trials, demonstrated_example
from toolwise.core.errors import InputError
from toolwise.core.logic import Const
from toolwise.generaliser.examples import ExampleSet
from toolwise.generaliser.experiments import Campaign, ExperimentConfig, Record, experiment
from toolwise.generaliser.ilp import ILPConfig, Theory, learn
from toolwise.generaliser.model import Behaviour, action_name, learned_actions
from toolwise.manipulation.experiments import run_experiments
from toolwise.manipulation.knowledge import find_primitives, with_primitives
from toolwise.manipulation.learner import learn_tool_primitives
from toolwise.motion.tools import ToolPrimitive, contacts
from toolwise.observer.explain import Explanation, Step, explain
from toolwise.observer.traces import Demonstration, parse_trace
from toolwise.problems import apriori_domain, experiment_pool, experiment_scene
from toolwise.world.scene import SceneSpec

Watch = Callable[[], tuple[dict[str, Any], SceneSpec]]
TARGET = "useful"


@dataclass(frozen=True)
class LearnConfig:
    """How the agent learns.

    Attributes:
        strategy: ``informative`` or ``random`` choice of experiments.
        max_experiments: the experiment budget.
        seed: seeds the experiments' instances and their choice.
        pool_seed: which objects are at hand (default: ``seed``).
        frames: a folder for a picture of each experiment's end, or None.
        ilp: the Generaliser's settings.
    """

    strategy: str = "informative"
    max_experiments: int = 10
    seed: int = 0
    pool_seed: int | None = None
    frames: Path | None = None
    ilp: ILPConfig = ILPConfig()


@dataclass
class Lesson:
    """What one run of learning found, stage by stage."""

    problem: str
    scene: SceneSpec
    explanation: Explanation
    step: Step
    setting: Setting
    primitives: tuple[ToolPrimitive, ...] = ()
    campaign: Campaign | None = None
    theory: Theory | None = None
    actions: list[LearnedAction] = field(default_factory=list)
    timings: dict[str, float] = field(default_factory=dict)


class Agent:
    """A robot that learns tool actions from a demonstration and its own experiments."""

    def __init__(
        self,
        knowledge: KnowledgeBase | None = None,
        progress: Callable[[str], None] = lambda _: None,
    ) -> None:
        self.knowledge = knowledge or KnowledgeBase()
        self.progress = progress

    def learn(self, problem: str, watch: Watch, config: LearnConfig | None = None) -> Lesson:
        """Run every stage once; the knowledge base gains the learned action."""
        config = config or LearnConfig()
        timings: dict[str, float] = {}
        self.knowledge.apriori.setdefault(problem, apriori_domain(problem))
        with _timed(timings, "observe"):
            self.progress("watching the rival")
            demo, scene = self.observe(watch)
        with _timed(timings, "explain"):
            self.progress("explaining what it did")
            explanation, step = self.explain(demo, problem)
        setting = self.setting(problem, demo, scene, step)
        lesson = Lesson(problem, scene, explanation, step, setting, timings=timings)
        with _timed(timings, "learn_manipulation"):
            self.progress(f"learning how {setting.tool} moves {setting.obj}")
            lesson.primitives = self.learn_manipulation(setting)
        with _timed(timings, "experiment"):
            lesson.campaign = self.experiment(setting, config)
        with _timed(timings, "generalise"):
            self.progress("generalising")
            lesson.theory = self.generalise(lesson.campaign, config)
        with _timed(timings, "incorporate"):
            lesson.actions = self.incorporate(lesson)
        return lesson

    def observe(self, watch: Watch) -> tuple[Demonstration, SceneSpec]:
        """Watch the rival: the trace of what it did, and the scene it did it in."""
        trace, scene = watch()
        return parse_trace(trace, "the demonstration"), scene

    def explain(self, demo: Demonstration, problem: str) -> tuple[Explanation, Step]:
        """Explain the demonstration with the robot's own actions; find the novel behaviour."""
        explanation = explain(demo, self.knowledge.domain(problem))
        if not explanation.novel:
            raise InputError("the demonstration has no novel behaviour to learn")
        return explanation, explanation.novel[0]

    def setting(self, problem: str, demo: Demonstration, scene: SceneSpec, step: Step) -> Setting:
        """The behaviour's objects in their roles, its tool and the object it moved."""
        if step.tool is None:
            raise InputError(f"the novel behaviour {step.name} used no tool")
        roles = {
            name: demo.objects.get(name, scene.object(name).kind.value) for name in step.objects
        }
        moved = [
            str(a.value)
            for lit in step.effects
            for a in lit.atom.args
            if isinstance(a, Const) and str(a.value) in roles and str(a.value) != step.tool
        ]
        movable = [m for m in moved if scene.object(m).kind.movable]
        if not movable:
            raise InputError(f"the novel behaviour {step.name} moves nothing the tool could push")
        return Setting(problem, scene, roles, step.tool, movable[0], step.effects)

    def learn_manipulation(self, setting: Setting) -> tuple[ToolPrimitive, ...]:
        """The demonstrated tool's primitives on the object (Manipulation Learner)."""
        tool, obj = setting.scene.object(setting.tool), setting.scene.object(setting.obj)
        known = find_primitives(self.knowledge.tool_primitives, tool, obj)
        if known is not None:
            return known
        trials = run_experiments(tool, obj, contacts(obj.length / 2, obj.width / 2))
        primitives = learn_tool_primitives(trials)
        self.knowledge.tool_primitives = with_primitives(
            self.knowledge.tool_primitives, tool, obj, primitives
        )
        return primitives

    def experiment(self, setting: Setting, config: LearnConfig) -> Campaign:
        """Try other tools (and tubes) on instances of its own, chosen to be informative."""
        pool_seed = config.seed if config.pool_seed is None else config.pool_seed
        trials = Trials(
            setting,
            experiment_pool(setting.problem, pool_seed),
            lambda objects, seed: experiment_scene(setting.problem, objects, seed),
            self.knowledge.tool_primitives,
            seed=10_000 + 100 * config.seed,
            frames=config.frames,
        )
        chosen = ExperimentConfig(
            config.strategy, config.max_experiments, seed=config.seed, ilp=config.ilp
        )
        done = [0]

        def report(record: Record) -> None:
            done[0] += 1
            tool = record.candidate.about.get(setting.roles[setting.tool], {}).get("name", "?")
            outcome = record.outcome
            said = "worked" if outcome.label == 1 else f"{outcome.verdict} ({outcome.reason})"
            self.progress(f"experiment {done[0]}: {tool} {said}")

        return experiment(
            trials.candidates(),
            trials,
            chosen,
            known=[demonstrated_example(setting, trials.pool)],
            target=TARGET,
            on_record=report,
        )

    def generalise(self, campaign: Campaign, config: LearnConfig) -> Theory:
        """Learn what made the tool work from every example (Generaliser)."""
        examples = ExampleSet(TARGET, tuple(campaign.examples))
        return learn(examples, config.ilp)

    def incorporate(self, lesson: Lesson) -> list[LearnedAction]:
        """Make the theory a STRIPS action and add it to the knowledge base."""
        setting, theory, campaign = lesson.setting, lesson.theory, lesson.campaign
        if theory is None or campaign is None or not theory.clauses:
            return []
        step = lesson.step
        objects = tuple((name, setting.roles[name]) for name in step.objects)
        behaviour = Behaviour(
            objects,
            step.preconditions,
            step.effects,
            {role: name for name, role in setting.roles.items()},
        )
        tool_type = setting.roles[setting.tool]
        name = action_name(tool_type, step.effects, setting.roles)
        models = learned_actions(name, behaviour, theory)
        params = {n: p.var.name for (n, _), p in zip(objects, models[0].parameters, strict=True)}
        actions = []
        examples = ExampleSet(TARGET, tuple(campaign.examples))
        for model in models:
            action = LearnedAction(
                model,
                lesson.problem,
                params[setting.tool],
                params[setting.obj],
                tuple(str(c.clause) for c in theory.clauses),
            )
            self.knowledge.add(action, Concept(model.name, theory, examples))
            actions.append(action)
        return actions


@contextmanager
def _timed(timings: dict[str, float], stage: str) -> Iterator[None]:
    began = time.perf_counter()
    try:
        yield
    finally:
        timings[f"{stage}_s"] = time.perf_counter() - began
