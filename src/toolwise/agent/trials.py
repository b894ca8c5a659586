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
from collections.abc import Callable, Collection, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from toolwise.agent.using import use_tool
from toolwise.core.aggregates import comparable, group_values
from toolwise.core.errors import SimulationError, SpecError, ToolwiseError
from toolwise.core.logic import Const, Literal
from toolwise.core.usage import ToolUse
from toolwise.executor.behaviours import Context
from toolwise.executor.calibration import default_primitives
from toolwise.generaliser.examples import Example, Fact
from toolwise.generaliser.experiments import Candidate, Outcome, Record
from toolwise.manipulation.attempt import AttemptResult
from toolwise.perception.poses import pose_facts, set_up
from toolwise.world.objects import ACROSS, ATTRIBUTE_UNITS, FACING, ObjectSpec
from toolwise.world.scene import SceneSpec
from toolwise.world.sim import SimConfig, Simulator

POSE_DRAWS = 12  # instances drawn at most for a trial that asks for a pose
POSE_STRIDE = 7_919  # between the seeds of those draws: apart from the next trials' seeds
# Role -> the objects on offer for it: single objects, or groups for a group role.
Pool = Mapping[str, Sequence[ObjectSpec] | Sequence[tuple[ObjectSpec, ...]]]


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
        groups: the roles several of the behaviour's objects share (the loads):
            each is varied, and described, as one group
            (:mod:`toolwise.core.aggregates`).
    """

    problem: str
    scene: SceneSpec
    roles: Mapping[str, str]
    tool: str
    obj: str
    effects: tuple[Literal, ...]
    use: ToolUse = ToolUse.HELD
    prior: tuple[Setting, ...] = ()
    groups: frozenset[str] = frozenset()

    def without(self, absent: Collection[str]) -> Setting:
        """This behaviour in a trial that leaves ``absent`` of its group roles' objects
        out (three loads, not five): the effects about those are dropped."""
        if not absent:
            return self
        kept = tuple(e for e in self.effects if not _consts(e) & set(absent))
        prior = tuple(p.without(absent) for p in self.prior)
        return replace(self, effects=kept, prior=prior)

    def comparable(self) -> dict[str, frozenset[str]]:
        """The group facts each of the tool's attributes may be weighed against, as the
        demonstration had them (:func:`toolwise.core.aggregates.comparable`); and
        any other measure across the tool (a hook's tip), against widths: what
        stands out of a tool must pass where it goes in, as its width must."""
        tool = self.scene.object(self.tool)
        out: dict[str, frozenset[str]] = {
            a: frozenset({"width"}) for a in sorted(ACROSS & set(tool.attributes())) if a != "width"
        }
        for role in sorted(self.groups):
            members = [self.scene.object(n) for n, r in self.roles.items() if r == role]
            facts = group_values([(m.length, m.width) for m in members])
            for attribute, against in comparable(tool.attributes(), facts, ATTRIBUTE_UNITS).items():
                out[attribute] = out.get(attribute, frozenset()) | against
        return out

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
    groups: Collection[str] = (),
) -> tuple[Fact, ...]:
    """Describe one example: a role fact and the attributes of each object.

    With ``varied``, an object's numeric attributes are those its role's
    objects on offer differ in (see :func:`varied_attributes`). The objects
    of a role in ``groups`` are described together, as one group named after
    the role (``x3_box``), by its group facts
    (:func:`toolwise.core.aggregates.group_values`).
    """
    facts: list[Fact] = []
    described: dict[str, tuple[str, dict[str, float], dict[str, str]]] = {}
    for name, spec in objects.items():
        role = roles[name]
        if role not in groups:
            described[name] = (role, spec.attributes(), spec.symbols())
    for role in sorted(set(groups) & {roles[n] for n in objects}):
        members = [spec for name, spec in objects.items() if roles[name] == role]
        described[role] = (role, group_values([(m.length, m.width) for m in members]), {})
    for name, (role, _, _) in described.items():
        facts.append((role, (ident, f"{ident}_{name}")))
    for name, (role, values, symbols) in described.items():
        key = f"{ident}_{name}"
        kept = None if varied is None else varied.get(role)
        for attr, value in values.items():
            if kept is not None and attr not in kept:
                continue
            facts.append((attr, (key, round(float(value), 4))))
        for attr, symbol in symbols.items():
            if attr not in FACING:
                facts.append((attr, (key, symbol)))
    return tuple(facts)


def varied_attributes(pool: Pool) -> dict[str, frozenset[str]]:
    """For each role on offer, the numeric attributes its objects differ in.

    What is the same for every object of a role (every platform at hand is as
    long as the next) can tell no experiment apart, and a comparison with it
    would be a threshold in disguise: it is not described. A role offered as
    groups of objects differs in its group facts.
    """
    out = {}
    for role, offered in pool.items():
        values: dict[str, set[float]] = {}
        for entry in offered:
            for attr, value in _values_of(entry).items():
                values.setdefault(attr, set()).add(round(float(value), 4))
        out[role] = frozenset(a for a, seen in values.items() if len(seen) > 1)
    return out


def _values_of(entry: ObjectSpec | tuple[ObjectSpec, ...]) -> dict[str, float]:
    if isinstance(entry, tuple):
        return group_values([(m.length, m.width) for m in entry])
    return entry.attributes()


def seen_in(
    scene: SceneSpec,
    chosen: Mapping[str, object],
    ident: str,
    roles: Mapping[str, str],
    groups: Collection[str] = (),
) -> tuple[Fact, ...]:
    """How the described objects (``chosen``'s, but those of a group role) lay
    against each other in ``scene`` as it was set up: pose relations, as facts
    about the constants that name them in example ``ident``."""
    described = {n: f"{ident}_{n}" for n in chosen if roles[n] not in groups}
    return pose_facts(set_up(scene), described)


def demonstrated_example(setting: Setting, pool: Pool) -> Example:
    """The rival's own tool on its own instance: it worked, so a positive example.

    Like every candidate, it describes the objects of the roles that are varied,
    in the attributes that vary: what stays the same in every experiment (the
    reward) can tell nothing apart.
    """
    objects = {n: setting.scene.object(n) for n, role in setting.roles.items() if role in pool}
    facts = facts_of("demo", objects, setting.roles, varied_attributes(pool), setting.groups)
    seen = seen_in(setting.scene, objects, "demo", setting.roles, setting.groups)
    return Example("demo", 1, facts + seen)


def candidates(setting: Setting, pool: Pool) -> list[Candidate]:
    """Every combination of offered objects, one per varied role, as candidates."""
    varied = varied_attributes(pool)
    return [candidate(setting, i, chosen, varied) for i, chosen in combinations(setting, pool)]


def candidate(
    setting: Setting,
    ident: str,
    chosen: Mapping[str, ObjectSpec],
    varied: Mapping[str, frozenset[str]],
) -> Candidate:
    """The candidate of ``chosen`` (demonstration name -> object, the varied roles only)."""
    about: dict[str, dict[str, Any]] = {}
    for n, spec in chosen.items():
        role = setting.roles[n]
        if role in setting.groups:
            members = [m for k, m in chosen.items() if setting.roles[k] == role]
            about[role] = {
                "names": [m.name for m in members],
                **_rounded(group_values([(m.length, m.width) for m in members])),
            }
        else:
            about[role] = {"name": spec.name, **_rounded(spec.attributes()), **spec.symbols()}
    facts = facts_of(ident, dict(chosen), setting.roles, varied, setting.groups)
    return Candidate(ident, facts, about)


def combinations(setting: Setting, pool: Pool) -> list[tuple[str, dict[str, ObjectSpec]]]:
    """``(id, {demonstration name: offered object})`` for every combination on offer.

    A role in ``setting.groups`` takes one offered group whole: its objects
    take the demonstration's names of that role in turn (a group of three
    loads is ``item1`` to ``item3``). Any other role's objects are chosen one
    by one.
    """
    slots: list[tuple[list[str], Sequence[Any]]] = []
    for role, offered in pool.items():
        names = [n for n, r in setting.roles.items() if r == role]
        if not names:
            continue
        if role in setting.groups:
            slots.append((names, offered))
        else:
            slots.extend(([n], [(o,) for o in offered]) for n in names)
    out = []
    for k, combo in enumerate(itertools.product(*(offered for _, offered in slots))):
        chosen: dict[str, ObjectSpec] = {}
        for (names, _), entry in zip(slots, combo, strict=True):
            members = entry if isinstance(entry, tuple) else (entry,)
            chosen.update(zip(names, members, strict=False))
        out.append((f"x{k}", chosen))
    return out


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
    pool: Pool
    make_scene: Callable[[Mapping[str, ObjectSpec], int], SceneSpec]
    primitives: list[dict[str, Any]]
    seed: int = 0
    frames: Path | None = None
    ran: int = field(default=0, init=False)
    by_id: dict[str, dict[str, ObjectSpec]] = field(default_factory=dict, init=False)
    # Candidate id -> whether its instance keeps the demonstration's pose relations
    # (True) or has none of them hold (False); by default, as the seed draws it.
    poses: dict[str, bool] = field(default_factory=dict, init=False)

    def __post_init__(self) -> None:
        self.by_id = dict(combinations(self.setting, self.pool))

    def candidates(self) -> list[Candidate]:
        return candidates(self.setting, self.pool)

    def preview(self, candidate: Candidate) -> tuple[Fact, ...]:
        """How the candidate's objects would lie against each other in the next
        trial's instance, as it would be set up (:func:`seen_in`)."""
        chosen = self.by_id[candidate.id]
        try:
            scene = self.make_scene(chosen, self.seed + self.ran)
        except SpecError:
            return ()
        return seen_in(scene, chosen, candidate.id, self.setting.roles, self.setting.groups)

    def add(
        self,
        ident: str,
        chosen: Mapping[str, ObjectSpec],
        made: str,
        pose: bool | None = None,
    ) -> Candidate:
        """A candidate with an object not in the pool: the one named ``made`` (its
        name in the demonstration), which the robot made for it. With ``pose``,
        its instance is drawn where the demonstration's pose relations hold as
        they did (True) or where none of them does (False): see :meth:`instance`."""
        if ident in self.by_id:
            raise ValueError(f"candidate {ident} exists already")
        self.by_id[ident] = dict(chosen)
        if pose is not None:
            self.poses[ident] = pose
        found = candidate(self.setting, ident, chosen, varied_attributes(self.pool))
        found.about[self.setting.roles[made]]["made"] = True
        return found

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

    def _absent(self, chosen: Mapping[str, ObjectSpec]) -> set[str]:
        """The group roles' demonstration names that this combination leaves out."""
        return {n for n, role in self.setting.roles.items() if role in self.setting.groups} - set(
            chosen
        )

    def instance(
        self, chosen: Mapping[str, ObjectSpec], ident: str, seed: int
    ) -> tuple[SceneSpec, int]:
        """The instance of trial ``ident`` from ``seed`` on, and the seed it took.

        Where the candidate asks for a pose (:meth:`add`), instances are drawn
        (``seed``, then every :data:`POSE_STRIDE` on, :data:`POSE_DRAWS` at
        most) until one has the pose relations the demonstration had among
        these objects, or none of them: the robot sets the trial up as it
        means to, as it would turn the tool over in its hand. Failing that, the
        first is taken, and the example says how it lay.
        """
        first = self.make_scene(chosen, seed)
        keep = self.poses.get(ident)
        if keep is None:
            return first, seed
        demonstrated = {n: self.setting.scene.object(n) for n in chosen}
        shown = _pose_of(self.setting.scene, demonstrated, self.setting)
        for k in range(POSE_DRAWS):
            drawn_seed = seed + POSE_STRIDE * k
            try:
                drawn = first if k == 0 else self.make_scene(chosen, drawn_seed)
            except SpecError:
                continue
            seen = _pose_of(drawn, chosen, self.setting)
            if (seen == shown) if keep else not seen & shown:
                return drawn, drawn_seed
        return first, seed

    def _trial(self, candidate: Candidate) -> Outcome:
        return self.attempt_objects(self.by_id[candidate.id], candidate.id)

    def attempt_objects(self, chosen: Mapping[str, ObjectSpec], ident: str) -> Outcome:
        """One trial with ``chosen`` (demonstration name -> object) in the next
        fresh instance; ``ident`` names its picture."""
        seed = self.seed + self.ran
        self.ran += 1
        try:
            scene, seed = self.instance(chosen, ident, seed)
        except SpecError as exc:  # a made ramp longer than the floor has room for
            return Outcome(None, f"inconclusive: the instance could not be set up: {exc}")
        setting = self.setting.without(self._absent(chosen))
        seen = seen_in(scene, chosen, ident, self.setting.roles, self.setting.groups)
        sim = Simulator(scene, SimConfig(seed=seed))
        ctx = Context(sim, scene, default_primitives(), np.random.default_rng(seed))
        # What each earlier behaviour did on the way: an example of its own.
        earlier: list[int | None] = []
        try:
            for before in setting.prior:
                done = use_setting(ctx, self.primitives, before, seed)
                earlier.append(int(done.success) if done.used_tool else None)
                if not done.success:
                    reason = f"inconclusive: could not first {_said(before)}: {done.reason}"
                    said = {"seed": seed, "sim_time_s": sim.time, "prior_labels": earlier}
                    return Outcome(None, reason, said)
            result = use_setting(ctx, self.primitives, setting, seed)
        except SimulationError as exc:
            return Outcome(None, f"inconclusive: the simulation diverged: {exc}", {"seed": seed})
        label = int(result.success) if result.used_tool else None
        reason = result.reason if result.used_tool else f"inconclusive: {result.reason}"
        details: dict[str, Any] = {
            "seed": seed,
            "refused": result.refused,
            "prior_labels": earlier,
            "replans": result.replans,
            "sim_time_s": sim.time,
            "wall_time_s": result.wall_time_s,
        }
        if self.frames is not None:
            # Each behaviour's trials are pictured apart: they share candidate ids.
            behaviour = len(self.setting.prior) + 1
            details["frame"] = _picture(sim, self.frames / f"b{behaviour}_{ident}.png")
        return Outcome(label, reason or ("it worked" if label else ""), details, seen)


def _pose_of(scene: SceneSpec, objects: Mapping[str, object], setting: Setting) -> frozenset[Fact]:
    return frozenset(seen_in(scene, objects, "pose", setting.roles, setting.groups))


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
        facts = facts_of(ident, objects, before.roles, varied, before.groups)
        out.append(Example(ident, labels[k], facts))
    return out


def use_setting(
    ctx: Context, primitives: list[dict[str, Any]], setting: Setting, seed: int
) -> AttemptResult[Any]:
    """Attempt ``setting``'s effects with its tool, used as the rival used its own."""
    return use_tool(ctx, primitives, setting.use, setting.tool, setting.obj, setting.effects, seed)


def _said(setting: Setting) -> str:
    return "make " + ", ".join(str(e) for e in setting.effects)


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


def _consts(literal: Literal) -> set[str]:
    return {str(a.value) for a in literal.atom.args if isinstance(a, Const)}


def _rounded(values: Mapping[str, float]) -> dict[str, float]:
    return {k: round(float(v), 4) for k, v in values.items()}
