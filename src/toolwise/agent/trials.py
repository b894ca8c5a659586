"""The robot's own experiments in the simulator: set up an instance, attempt, label.

The Generaliser chooses which candidate to try; this module makes a
candidate real. A candidate is one object per role of the novel behaviour
that the problem offers to vary (the stick and the tube), the other objects
kept as in the demonstration (the reward). It is described to the
Generaliser by facts about the varied objects: a role fact per object
(``stick(x3,x3_stick1)``, the constant named after the object's name in the
demonstration, so that several objects of one role stay apart) and the
object's attributes as perceived (``length(x3_stick1,0.62)``,
``colour(x3_stick1,red)``). To run it, the problem sets up an instance with
those objects under the demonstration's names, and the robot attempts the
behaviour's effects with the tool, used as the rival used its own
(:func:`use_tool`): success is a positive example, failure a negative one,
with the attempt's reason kept for the report. A trial in which the tool was
never used is no example at all.

When the demonstration showed earlier novel behaviours with the same objects
(the ramp pushed against the platform before the robot drove up it), a
trial first does those, as the rival did; if one fails, the trial says
nothing about this behaviour.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from toolwise.core.errors import InputError, SimulationError, ToolwiseError
from toolwise.core.logic import Literal
from toolwise.core.usage import ToolUse
from toolwise.executor.behaviours import Context
from toolwise.executor.calibration import default_primitives
from toolwise.generaliser.examples import Example, Fact
from toolwise.generaliser.experiments import Candidate, Outcome, Record
from toolwise.manipulation.attempt import AttemptResult, attempt
from toolwise.manipulation.crossing import attempt_cross
from toolwise.manipulation.knowledge import find_primitives, with_primitives
from toolwise.motion.tools import ToolPrimitive
from toolwise.world.objects import ObjectSpec
from toolwise.world.scene import SceneSpec
from toolwise.world.sim import SimConfig, Simulator


@dataclass(frozen=True)
class Setting:
    """The novel behaviour as the experiments need it.

    Attributes:
        problem: the problem's name.
        scene: the demonstration's scene, as the robot perceived it.
        roles: each behaviour object's name -> its role (its type: stick, tube, box).
        tool: the name of the tool in the demonstration.
        obj: the name of the object the tool works on: the one it moved (the
            tool itself when it was what moved), or where it took the robot.
        effects: the behaviour's effects, over the demonstration's names.
        use: how the rival used the tool.
        prior: the demonstration's earlier novel behaviours, done first in a trial.
    """

    problem: str
    scene: SceneSpec
    roles: Mapping[str, str]
    tool: str
    obj: str
    effects: tuple[Literal, ...]
    use: ToolUse = ToolUse.HELD
    prior: tuple[Setting, ...] = ()

    def tool_tried(self, candidate: Candidate) -> str | None:
        """The name of the object a candidate tries in the tool's role."""
        name = candidate.about.get(self.roles[self.tool], {}).get("name")
        return None if name is None else str(name)


def worked_on(
    use: ToolUse, tool: str, about: Sequence[str], movable: Callable[[str], bool]
) -> str | None:
    """The object a tool used that way works on, of the objects the effects are about.

    The tool itself when it is what moved; a movable object when the tool was
    held to move it; else the first (where the robot got to over the tool,
    or what the tool carried). None when there is no such object.
    """
    if use is ToolUse.MOVED:
        return tool
    if use is ToolUse.HELD:
        return next((a for a in about if movable(a)), None)
    return about[0] if about else None


def facts_of(
    ident: str,
    objects: Mapping[str, ObjectSpec],
    roles: Mapping[str, str],
    varied: Mapping[str, frozenset[str]] | None = None,
) -> tuple[Fact, ...]:
    """Describe one example: a role fact and the attributes of each object.

    With ``varied``, an object's numeric attributes are those its role's
    objects on offer differ in (see :func:`varied_attributes`).
    """
    facts: list[Fact] = []
    for name in objects:
        facts.append((roles[name], (ident, f"{ident}_{name}")))
    for name, spec in objects.items():
        key = f"{ident}_{name}"
        kept = None if varied is None else varied.get(roles[name])
        for attr, value in spec.attributes().items():
            if kept is not None and attr not in kept:
                continue
            facts.append((attr, (key, round(float(value), 4))))
        for attr, symbol in spec.symbols().items():
            facts.append((attr, (key, symbol)))
    return tuple(facts)


def varied_attributes(pool: Mapping[str, Sequence[ObjectSpec]]) -> dict[str, frozenset[str]]:
    """For each role on offer, the numeric attributes its objects differ in.

    What is the same for every object of a role (every platform at hand is as
    long as the next) can tell no experiment apart, and a comparison with it
    would be a threshold in disguise: it is not described.
    """
    out = {}
    for role, objects in pool.items():
        values: dict[str, set[float]] = {}
        for spec in objects:
            for attr, value in spec.attributes().items():
                values.setdefault(attr, set()).add(round(float(value), 4))
        out[role] = frozenset(a for a, seen in values.items() if len(seen) > 1)
    return out


def demonstrated_example(setting: Setting, pool: Mapping[str, Sequence[ObjectSpec]]) -> Example:
    """The rival's own tool on its own instance: it worked, so a positive example.

    Like every candidate, it describes the objects of the roles that are varied,
    in the attributes that vary: what stays the same in every experiment (the
    reward) can tell nothing apart.
    """
    objects = {n: setting.scene.object(n) for n, role in setting.roles.items() if role in pool}
    facts = facts_of("demo", objects, setting.roles, varied_attributes(pool))
    return Example("demo", 1, facts)


def candidates(setting: Setting, pool: Mapping[str, Sequence[ObjectSpec]]) -> list[Candidate]:
    """Every combination of offered objects, one per varied role, as candidates."""
    out = []
    varied = varied_attributes(pool)
    for ident, chosen in _combinations(setting, pool):
        objects = dict(chosen)  # the varied roles only, as for the demonstration
        about = {
            setting.roles[n]: {"name": spec.name, **_rounded(spec.attributes()), **spec.symbols()}
            for n, spec in chosen.items()
        }
        out.append(Candidate(ident, facts_of(ident, objects, setting.roles, varied), about))
    return out


def _combinations(
    setting: Setting, pool: Mapping[str, Sequence[ObjectSpec]]
) -> list[tuple[str, dict[str, ObjectSpec]]]:
    """``(id, {demonstration name: offered object})`` for every combination on offer."""
    varied = [name for name, role in setting.roles.items() if role in pool]
    choices = [pool[setting.roles[name]] for name in varied]
    return [
        (f"x{k}", dict(zip(varied, combo, strict=True)))
        for k, combo in enumerate(itertools.product(*choices))
    ]


@dataclass
class Trials:
    """Runs candidates as attempts in fresh simulated instances.

    Args:
        setting: the behaviour to attempt.
        pool: the objects on offer, by role.
        make_scene: the problem's experiment scene: names -> objects, seed -> scene.
        primitives: tool-primitive entries, shared with the knowledge base;
            found by shape, and added to when a new tool is learned.
        seed: the first instance's seed; each trial takes the next.
        frames: a folder for a picture of how each trial ended, or None.
    """

    setting: Setting
    pool: Mapping[str, Sequence[ObjectSpec]]
    make_scene: Callable[[Mapping[str, ObjectSpec], int], SceneSpec]
    primitives: list[dict[str, Any]]
    seed: int = 0
    frames: Path | None = None
    ran: int = field(default=0, init=False)
    by_id: dict[str, dict[str, ObjectSpec]] = field(default_factory=dict, init=False)

    def __post_init__(self) -> None:
        self.by_id = dict(_combinations(self.setting, self.pool))

    def candidates(self) -> list[Candidate]:
        return candidates(self.setting, self.pool)

    def __call__(self, candidate: Candidate) -> Outcome:
        """Attempt the behaviour with the candidate's objects; label it by the outcome.

        A trial in which the robot never got to use the tool (it could not
        pick it up) or the physics diverged says nothing about the tool: it
        is run once more in a fresh instance, and if that says nothing
        either, the outcome has no label.
        """
        outcome = self._trial(candidate)
        if outcome.label is not None:
            return outcome
        again = self._trial(candidate)
        if again.label is not None:
            return replace(again, details={**again.details, "retried": outcome.reason})
        return again

    def _trial(self, candidate: Candidate) -> Outcome:
        chosen = self.by_id[candidate.id]
        seed = self.seed + self.ran
        self.ran += 1
        scene = self.make_scene(chosen, seed)
        sim = Simulator(scene, SimConfig(seed=seed))
        ctx = Context(sim, scene, default_primitives(), np.random.default_rng(seed))
        # What each earlier behaviour did on the way: an example of its own.
        earlier: list[int | None] = []
        try:
            for before in self.setting.prior:
                done = use_setting(ctx, self.primitives, before, seed)
                earlier.append(int(done.success) if done.used_tool else None)
                if not done.success:
                    reason = f"inconclusive: could not first {_said(before)}: {done.reason}"
                    said = {"seed": seed, "sim_time_s": sim.time, "prior_labels": earlier}
                    return Outcome(None, reason, said)
            result = use_setting(ctx, self.primitives, self.setting, seed)
        except SimulationError as exc:
            return Outcome(None, f"inconclusive: the simulation diverged: {exc}", {"seed": seed})
        label = int(result.success) if result.used_tool else None
        reason = result.reason if result.used_tool else f"inconclusive: {result.reason}"
        details: dict[str, Any] = {
            "seed": seed,
            "prior_labels": earlier,
            "replans": result.replans,
            "sim_time_s": sim.time,
            "wall_time_s": result.wall_time_s,
        }
        if self.frames is not None:
            # Each behaviour's trials are pictured apart: they share candidate ids.
            behaviour = len(self.setting.prior) + 1
            details["frame"] = _picture(sim, self.frames / f"b{behaviour}_{candidate.id}.png")
        return Outcome(label, reason or ("it worked" if label else ""), details)


def prior_examples(trials: Trials, records: Sequence[Record], k: int) -> list[Example]:
    """Examples of the ``k``-th earlier behaviour from what the trials of a later one did first.

    A later behaviour's trial first does the earlier ones with its own
    objects; each that was done (or failed with the tool in use) is an
    example of that behaviour, described by its own objects.
    """
    before = trials.setting.prior[k]
    varied = varied_attributes(trials.pool)
    out = []
    for record in records:
        labels = record.outcome.details.get("prior_labels") or []
        if k >= len(labels) or labels[k] is None:
            continue
        chosen = trials.by_id[record.candidate.id]
        objects = {n: spec for n, spec in chosen.items() if n in before.roles}
        ident = f"{record.candidate.id}_{k + 1}"
        out.append(Example(ident, labels[k], facts_of(ident, objects, before.roles, varied)))
    return out


def use_tool(
    ctx: Context,
    primitives: list[dict[str, Any]],
    use: ToolUse,
    tool: str,
    obj: str,
    effects: tuple[Literal, ...],
    seed: int,
) -> AttemptResult[ToolPrimitive]:
    """Attempt ``effects`` with ``tool`` on ``obj``, used in the way ``use`` says.

    Held, the tool moves the object; moved (``obj`` is the tool), the robot
    pushes it with its fingers; as a support, the robot drives over it toward
    ``obj``. Tool primitives come from (and are added to) ``primitives``, as
    for :func:`attempt_with`. This is the one dispatch on how a tool is used:
    experiments, ``attempt`` and ``solve`` all go through it.
    """
    if use is ToolUse.SUPPORT:
        return attempt_cross(ctx, tool, obj, effects)
    if use is ToolUse.CARRIES:
        raise InputError(
            f"{tool} carried what the effects are about; "
            "the robot cannot yet load and carry a tool of its own to learn from"
        )
    return attempt_with(ctx, primitives, tool, obj, effects, seed)


def use_setting(
    ctx: Context, primitives: list[dict[str, Any]], setting: Setting, seed: int
) -> AttemptResult[ToolPrimitive]:
    """Attempt ``setting``'s effects with its tool, used as the rival used its own."""
    return use_tool(ctx, primitives, setting.use, setting.tool, setting.obj, setting.effects, seed)


def _said(setting: Setting) -> str:
    return "make " + ", ".join(str(e) for e in setting.effects)


def attempt_with(
    ctx: Context,
    primitives: list[dict[str, Any]],
    tool: str,
    obj: str,
    effects: tuple[Literal, ...],
    seed: int,
) -> AttemptResult[ToolPrimitive]:
    """Attempt with the tool primitives known for these shapes among ``primitives``;
    when there are none the attempt learns them, and they are added (in place)."""
    tool_spec, obj_spec = ctx.scene.object(tool), ctx.scene.object(obj)
    known = find_primitives(primitives, tool_spec, obj_spec)
    result = attempt(ctx, tool, obj, effects, known, seed=seed)
    if known is None and result.primitives:
        primitives[:] = with_primitives(primitives, tool_spec, obj_spec, result.primitives)
    return result


def _picture(sim: Simulator, path: Path) -> str | None:
    """A picture of the end of a trial, or None where nothing can render."""
    try:
        from toolwise.world.render import Camera, FrameRenderer, write_png

        path.parent.mkdir(parents=True, exist_ok=True)
        with FrameRenderer(sim, Camera.PERSPECTIVE, 400, 300) as renderer:
            write_png(renderer.frame(), path)
        return f"{path.parent.name}/{path.name}"  # relative to the folder the report is in
    except ToolwiseError:
        return None


def _rounded(values: Mapping[str, float]) -> dict[str, float]:
    return {k: round(float(v), 4) for k, v in values.items()}
