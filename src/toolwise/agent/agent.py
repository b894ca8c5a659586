"""The architecture as one robot: watch, explain, learn the manipulation, experiment,
generalise, incorporate.

Each stage is a method named after the paper's module that does it, and
each is timed. The agent never sees the rival's controller: it is handed a
``watch`` function that returns what it saw (the trace of abstract states)
and the scene as it perceived it, and everything after that it works out
from the trace and from its own experiments in the simulator.

A demonstration may hold several novel behaviours (the ramp is pushed
against the platform, then the robot drives up it): each is learned in turn,
and becomes an action of its own.

Learning adds to a :class:`KnowledgeBase`, which may already hold what was
learned before, for this problem or another.
"""

from __future__ import annotations

import time
from collections import Counter
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from toolwise.agent.clauses import leaves_out, tests_unmade
from toolwise.agent.design import Designer
from toolwise.agent.knowledge import Concept, KnowledgeBase, LearnedAction
from toolwise.agent.trials import (
    Setting,
    Trials,
    candidate,
    demonstrated_example,
    prior_examples,
    seen_in,
    varied_attributes,
    worked_on,
)
from toolwise.core.errors import InputError
from toolwise.core.logic import Const
from toolwise.core.usage import ToolUse
from toolwise.generaliser.examples import Example, ExampleSet
from toolwise.generaliser.experiments import (
    Campaign,
    Candidate,
    ExperimentConfig,
    Outcome,
    Record,
    experiment,
)
from toolwise.generaliser.ilp import ILPConfig, Theory, learn, most_general
from toolwise.generaliser.model import Behaviour, action_name, learned_actions
from toolwise.manipulation.experiments import experiment_contacts, run_experiments
from toolwise.manipulation.knowledge import find_primitives, with_primitives
from toolwise.manipulation.learner import learn_tool_primitives
from toolwise.motion.tools import ToolPrimitive
from toolwise.observer.explain import Explanation, Step, explain
from toolwise.observer.traces import Demonstration, parse_trace
from toolwise.problems import (
    apriori_domain,
    experiment_pool,
    experiment_scene,
    makeable,
    makeable_symbols,
)
from toolwise.world.objects import ObjectSpec
from toolwise.world.scene import SceneSpec

Watch = Callable[[], tuple[dict[str, Any], SceneSpec]]
TARGET = "useful"


@dataclass(frozen=True)
class LearnConfig:
    """How the agent learns.

    Attributes:
        strategy: ``designed``, ``informative`` or ``random`` experiments (None:
            ``designed`` where the problem can make the tool, else ``informative``).
        max_experiments: the experiment budget, shared by the demonstration's
            novel behaviours (None: :func:`default_budget`).
        seed: seeds the experiments' instances and their choice.
        pool_seed: which objects are at hand (default: ``seed``).
        frames: a folder for a picture of each experiment's end, or None.
        ilp: the Generaliser's settings.
    """

    strategy: str | None = None
    max_experiments: int | None = None
    seed: int = 0
    pool_seed: int | None = None
    frames: Path | None = None
    ilp: ILPConfig = ILPConfig()


DESIGNED_BUDGET = 12  # at most; bisections stop sooner, once every quantity is settled


def default_budget(behaviours: int) -> int:
    """Experiments for a demonstration with that many novel behaviours: 10 for one,
    6 each for more (a later behaviour's trials redo the earlier ones first)."""
    return 10 if behaviours <= 1 else 6 * behaviours


@dataclass
class Part:
    """What was learned about one novel behaviour, stage by stage."""

    step: Step
    setting: Setting
    primitives: tuple[ToolPrimitive, ...] = ()
    trials: Trials | None = None
    campaign: Campaign | None = None
    later: list[Example] = field(default_factory=list)  # from later behaviours' trials
    theory: Theory | None = None
    actions: list[LearnedAction] = field(default_factory=list)

    @property
    def examples(self) -> list[Example]:
        """Every example of the behaviour: its own experiments', then the later ones'."""
        own = list(self.campaign.examples) if self.campaign is not None else []
        return own + self.later


@dataclass
class Lesson:
    """What one run of learning found: a part for each novel behaviour, in order."""

    problem: str
    scene: SceneSpec
    explanation: Explanation
    parts: list[Part] = field(default_factory=list)
    timings: dict[str, float] = field(default_factory=dict)

    @property
    def actions(self) -> list[LearnedAction]:
        return [a for part in self.parts for a in part.actions]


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
        """Run every stage; the knowledge base gains an action per novel behaviour.

        The demonstration's novel behaviours are learned in order, each with
        its share of the experiment budget, and a trial of a later one first
        does the earlier ones with the same objects. What those did is an
        example of them too, so an earlier behaviour takes a third of its
        share, and is generalised again at the end with every example it has.
        With designed experiments, an earlier behaviour whose tool a later one
        also uses (the ramp pushed, then climbed) has no trials of its own:
        every later trial makes that tool and does the earlier behaviour first.
        """
        config = config or LearnConfig()
        timings: dict[str, float] = {}
        self.knowledge.apriori.setdefault(problem, apriori_domain(problem))
        with _timed(timings, "observe"):
            self.progress("watching the rival")
            demo, scene = self.observe(watch)
        with _timed(timings, "explain"):
            self.progress("explaining what it did")
            explanation = self.explain(demo, problem)
        lesson = Lesson(problem, scene, explanation, timings=timings)
        steps = explanation.novel
        budget = config.max_experiments
        left = default_budget(len(steps)) if budget is None else budget
        prior: tuple[Setting, ...] = ()
        for k, step in enumerate(steps):
            setting = self.setting(problem, demo, scene, step, prior)
            part = Part(step, setting)
            lesson.parts.append(part)
            with _timed(timings, "learn_manipulation"):
                part.primitives = self.learn_manipulation(setting)
            share = left // (len(steps) - k)
            if k + 1 < len(steps):  # every later trial redoes it: an example of it too
                share = max(1, share // 3)
            if budget is None and strategy_for(setting, config.strategy) == "designed":
                # One behaviour has the whole designed budget; several share theirs.
                share = min(share, DESIGNED_BUDGET) if len(steps) > 1 else DESIGNED_BUDGET
                if any(later.tool == step.tool for later in steps[k + 1 :]):
                    # A later behaviour makes this one's tool for each of its trials and
                    # does this behaviour with it first: its examples come from those.
                    share = 0
            with _timed(timings, "experiment"):
                part.trials = self.trials(setting, config)
                part.campaign = self.experiment(part.trials, replace(config, max_experiments=share))
            left -= len(part.campaign.records)
            self._generalise_and_incorporate(lesson, part, config)
            prior = (*prior, setting)
        for k, part in enumerate(lesson.parts[:-1]):
            part.later = [
                example
                for later in lesson.parts[k + 1 :]
                if later.trials is not None and later.campaign is not None
                for example in prior_examples(later.trials, later.campaign.records, k)
            ]
            if part.later:
                self._generalise_and_incorporate(lesson, part, config)
        return lesson

    def _generalise_and_incorporate(self, lesson: Lesson, part: Part, config: LearnConfig) -> None:
        with _timed(lesson.timings, "generalise"):
            self.progress(f"generalising what made {part.step.name} work")
            part.theory = self.generalise(part.examples, config, part.setting)
        with _timed(lesson.timings, "incorporate"):
            part.actions = self.incorporate(lesson, part)

    def observe(self, watch: Watch) -> tuple[Demonstration, SceneSpec]:
        """Watch the rival: the trace of what it did, and the scene it did it in."""
        trace, scene = watch()
        return parse_trace(trace, "the demonstration"), scene

    def explain(self, demo: Demonstration, problem: str) -> Explanation:
        """Explain the demonstration with the robot's own actions; find the novel behaviours."""
        explanation = explain(demo, self.knowledge.domain(problem))
        if not explanation.novel:
            raise InputError("the demonstration has no novel behaviour to learn")
        return explanation

    def setting(
        self,
        problem: str,
        demo: Demonstration,
        scene: SceneSpec,
        step: Step,
        prior: tuple[Setting, ...] = (),
    ) -> Setting:
        """The behaviour's objects in their roles, its tool, how it was used and on what.

        The object the tool works on is chosen by :func:`worked_on`.
        """
        if step.tool is None:
            raise InputError(f"the novel behaviour {step.name} used no tool")
        if step.use is None:
            raise InputError(
                f"the novel behaviour {step.name}: cannot tell how {step.tool} was used"
            )
        rooms = {r.name for r in scene.rooms}

        def role(name: str) -> str:  # the type the demonstration gives it
            if name in demo.objects:
                return demo.objects[name]
            return "room" if name in rooms else scene.object(name).kind.value

        roles = {name: role(name) for name in step.objects}
        about = [
            str(a.value)
            for lit in step.effects
            for a in lit.atom.args
            if isinstance(a, Const) and str(a.value) in roles and str(a.value) != step.tool
        ]
        obj = worked_on(step.use, step.tool, about, lambda m: scene.object(m).kind.movable)
        if obj is None and step.use is ToolUse.HELD:
            raise InputError(f"the novel behaviour {step.name} moves nothing the tool could push")
        if obj is None:
            raise InputError(f"the novel behaviour {step.name} is about no object but its tool")
        # Several objects in one role (the loads) are varied and described as a group.
        counts = Counter(roles.values())
        groups = frozenset(r for r, n in counts.items() if n > 1 and r != roles[step.tool])
        return Setting(problem, scene, roles, step.tool, obj, step.effects, step.use, prior, groups)

    def learn_manipulation(self, setting: Setting) -> tuple[ToolPrimitive, ...]:
        """The demonstrated tool's primitives on the object (Manipulation Learner).

        Only a tool that moves an object has them; one the robot drives over
        has none.
        """
        if setting.use not in (ToolUse.HELD, ToolUse.MOVED):
            return ()
        self.progress(f"learning how {setting.tool} moves {setting.obj}")
        tool, obj = setting.scene.object(setting.tool), setting.scene.object(setting.obj)
        known = find_primitives(self.knowledge.tool_primitives, tool, obj)
        if known is not None:
            return known
        # A tool that is itself what moves is pushed with the open fingers.
        held = tool if setting.use is ToolUse.HELD else None
        trials = run_experiments(held, obj, experiment_contacts(held, obj))
        primitives = learn_tool_primitives(trials)
        self.knowledge.tool_primitives = with_primitives(
            self.knowledge.tool_primitives, tool, obj, primitives
        )
        return primitives

    def trials(self, setting: Setting, config: LearnConfig) -> Trials:
        """The robot's own trials of a behaviour: the objects at hand, and fresh instances."""
        pool_seed = config.seed if config.pool_seed is None else config.pool_seed
        # Each behaviour's trials have instances of their own.
        offset = 1_000 * len(setting.prior)
        return Trials(
            setting,
            experiment_pool(setting.problem, pool_seed),
            lambda objects, seed: experiment_scene(setting.problem, objects, seed),
            self.knowledge.tool_primitives,
            seed=10_000 + 100 * config.seed + offset,
            frames=config.frames,
        )

    def experiment(self, trials: Trials, config: LearnConfig) -> Campaign:
        """Try other tools (and objects) on instances of its own, chosen to be informative,
        or made to the robot's own design (:mod:`toolwise.agent.design`)."""
        setting = trials.setting
        strategy = strategy_for(setting, config.strategy)
        budget = config.max_experiments
        if budget is None:
            budget = DESIGNED_BUDGET if strategy == "designed" else default_budget(1)
        chosen = ExperimentConfig(strategy, budget, seed=config.seed, ilp=config.ilp)
        done = [0]
        propose = None
        if strategy == "designed":
            designer = designer_for(setting, trials)

            varied = varied_attributes(trials.pool)
            role = setting.roles[setting.tool]
            made_attributes = set(makeable(setting.problem)[role])

            def propose(theory: Theory | None) -> Candidate | None:
                made = designer.next()
                if (
                    made is None
                    and theory
                    and (
                        designer.weighs_groups
                        or tests_unmade(theory, role, made_attributes)
                        or leaves_out(theory, role, designer.bracketed)
                    )
                ):
                    # Settled, but the clause drew a line with an attribute the robot did not
                    # make (a tray's area), or may bound alone what was bracketed against a
                    # group: a trial where it and a bisection disagree.
                    made = designer.check(
                        lambda objects: theory.covers(
                            candidate(setting, "probe", objects, varied).example(1)
                        )
                    )
                if made is None:
                    return None
                # Set up as the demonstration was (the tip toward the reward), but the
                # trial that asks whether that matters.
                return trials.add(*made, made=setting.tool, pose=made[0] not in designer.turned)

            run = _told(trials, designer)
        else:
            run = trials

        def report(record: Record) -> None:
            done[0] += 1
            tool = setting.tool_tried(record.candidate) or "?"
            outcome = record.outcome
            said = "worked" if outcome.label == 1 else f"{outcome.verdict} ({outcome.reason})"
            self.progress(
                f"{setting.use.value} {setting.tool}, experiment {done[0]}: {tool} {said}"
            )

        return experiment(
            [] if strategy == "designed" else trials.candidates(),
            run,
            chosen,
            known=[demonstrated_example(setting, trials.pool)],
            target=TARGET,
            on_record=report,
            propose=propose,
            comparable=setting.comparable(),
            preview=None if strategy == "designed" else trials.preview,
        )

    def generalise(
        self, examples_seen: list[Example], config: LearnConfig, setting: Setting
    ) -> Theory:
        """Learn what made the tool work from every example (Generaliser)."""
        examples = ExampleSet(TARGET, tuple(examples_seen), comparable=setting.comparable())
        if examples.positives and not examples.negatives:
            return most_general(examples)  # every trial worked: any such objects will do
        return learn(examples, config.ilp)

    def incorporate(self, lesson: Lesson, part: Part) -> list[LearnedAction]:
        """Make the theory a STRIPS action and add it to the knowledge base."""
        setting, theory, campaign = part.setting, part.theory, part.campaign
        if theory is None or campaign is None or not theory.clauses:
            return []
        step = part.step
        objects = tuple((name, setting.roles[name]) for name in step.objects)
        behaviour = Behaviour(
            objects,
            step.preconditions,
            step.effects,
            {role: name for name, role in setting.roles.items()},
            {
                role: tuple(n for n in step.objects if setting.roles[n] == role)
                for role in setting.groups
            },
        )
        tool_type = setting.roles[setting.tool]
        name = action_name(tool_type, step.effects, setting.roles)
        models = learned_actions(name, behaviour, theory)
        params = {n: p.var.name for (n, _), p in zip(objects, models[0].parameters, strict=True)}
        actions = []
        examples = ExampleSet(TARGET, tuple(part.examples), comparable=setting.comparable())
        for model in models:
            action = LearnedAction(
                model,
                lesson.problem,
                params[setting.tool],
                params[setting.obj],
                tuple(str(c.clause) for c in theory.clauses),
                setting.use,
            )
            self.knowledge.add(action, Concept(model.name, theory, examples))
            actions.append(action)
        return actions


def strategy_for(setting: Setting, strategy: str | None) -> str:
    """The strategy asked for, or by default ``designed`` where the problem can make
    the behaviour's tool, else ``informative``."""
    if strategy is not None:
        if strategy == "designed" and setting.roles[setting.tool] not in makeable(setting.problem):
            raise InputError(
                f"the {setting.problem} problem cannot make a {setting.roles[setting.tool]}: "
                "choose --experiments informative or random"
            )
        return strategy
    return "designed" if setting.roles[setting.tool] in makeable(setting.problem) else "informative"


def designer_for(setting: Setting, trials: Trials) -> Designer:
    """A designer of the behaviour's tool, against the objects at hand in the other roles."""
    varied = {
        n: setting.scene.object(n) for n, role in setting.roles.items() if role in trials.pool
    }
    at_hand = {
        role: [o for o in offered if isinstance(o, ObjectSpec)]
        for role, offered in trials.pool.items()
        if role != setting.roles[setting.tool]
    }
    return Designer(
        setting.tool,
        varied,
        setting.roles,
        makeable(setting.problem),
        at_hand,
        varied_attributes(trials.pool),
        makeable_symbols(setting.problem),
        setting.groups,
        setting.comparable(),
        posed=bool(seen_in(setting.scene, varied, "demo", setting.roles, setting.groups)),
    )


def _told(trials: Trials, designer: Designer) -> Callable[[Candidate], Outcome]:
    """Run a designed candidate, and tell the designer how it went."""

    def run(candidate: Candidate) -> Outcome:
        outcome = trials(candidate)
        designer.tell(candidate.id, outcome.label)
        return outcome

    return run


@contextmanager
def _timed(timings: dict[str, float], stage: str) -> Iterator[None]:
    began = time.perf_counter()
    try:
        yield
    finally:
        key = f"{stage}_s"  # a stage done once per behaviour adds up
        timings[key] = timings.get(key, 0.0) + time.perf_counter() - began
