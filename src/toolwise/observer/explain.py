"""Explain a demonstration with the robot's own actions (the paper's Figure 5).

``generate_explanation`` follows the figure::

    pre_lits             <- literals that occur in any action's precondition
    currently_applicable <- actions applicable in the start state
    S_prev <- S_0
    for each state S:
        if some A in currently_applicable terminates in S   (applicable, and
                its effects, not all true in S_prev, are all true in S):
            append A; currently_applicable <- actions applicable in S; S_prev <- S
        else:
            unexplained <- (S - S_prev) intersected with pre_lits
            if unexplained is not empty (it makes some action's precondition
                    literal true: it "activates" that precondition), and is not
                    part of the effects of an action in currently_applicable:
                append a novel behaviour whose effects are unexplained
                currently_applicable <- actions applicable in S; S_prev <- S

and adds what the paper says was needed in practice, and what the issue asks:

* jitter is removed first (:mod:`.jitter`);
* when several actions terminate at once, every choice is followed, and the
  explanation kept is one where every step supports a precondition of a later
  step, or the goal (the support constraint), the shortest such; one that is
  not supported names the first step that lacks support;
* the robot's hold on a tool is read off the actions explained, not off
  predicate names: an action that added a fact about one object and took
  away a fact about none (a free hand) took hold of that object while the
  fact lasts (:func:`.tools.hold_in`); only where none did (a tray taken by
  its handle, which no action of the robot's does) are the project's own
  ``holding`` and ``touching`` read;
* a novel behaviour lasts while the rival keeps hold of its tool: the
  changes in that time are all its effects, and so is letting go of it,
  unless one of the robot's own actions does that. Without a tool in hand,
  or once it is let go, the changes of one behaviour come in a burst, each
  within ``BURST_S`` of the last and about the same objects; a burst that
  undoes itself (a flicker longer than the jitter window) is no behaviour;
* of explanations as short, the one whose actions account for more of the
  changes is kept (``put_on`` over ``drop`` for a load let go on a tray);
* several novel behaviours: a novel behaviour's own preconditions are what
  it needed (its hold on the tool, what it changed, the robot's own state,
  and what came about since the trace began, about its objects), and the
  scan is repeated with those added to ``pre_lits``, so that a change which
  enables a later novel behaviour (the ramp arriving against the platform)
  is found too;
* each novel behaviour records its effects, the objects involved, the tool
  and its time window.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from enum import Enum

from toolwise.core.errors import ToolwiseError
from toolwise.core.logic import Atom, Const, Literal
from toolwise.core.state import AbstractState
from toolwise.core.usage import ToolUse
from toolwise.observer.jitter import remove_jitter
from toolwise.observer.tools import hold_in, interacts, objects_of, tool_in, use_of
from toolwise.observer.traces import Demonstration, Observation
from toolwise.strips.domain import Domain, Problem
from toolwise.strips.grounding import ground
from toolwise.strips.model import OBJECT, GroundAction

MAX_ROUNDS = 3  # rounds of "novel preconditions" before the explanation is final
MAX_EXPLANATIONS = 64  # alternative explanations followed when actions tie
BURST_S = 1.0  # s: changes with no tool in hand this close together are one behaviour
# Contact and proximity say how the rival acts, not what it achieves: they are
# never a novel behaviour's effect or precondition.
INTERACTION = frozenset({"touching", "next_to"})


class ExplanationFailure(ToolwiseError):
    """The trace cannot be explained; ``info["state"]`` is where it stops making sense."""


class StepKind(Enum):
    ACTION = "action"
    NOVEL = "novel"


@dataclass(frozen=True, slots=True)
class Step:
    """One step of an explanation: a known action, or a novel behaviour."""

    kind: StepKind
    name: str
    t_start: float
    t_end: float
    effects: tuple[Literal, ...] = ()
    objects: tuple[str, ...] = ()
    tool: str | None = None
    preconditions: tuple[Literal, ...] = field(default=(), compare=False)
    use: ToolUse | None = None

    def to_json(self) -> dict[str, object]:
        out: dict[str, object] = {
            "kind": self.kind.value,
            "name": self.name,
            "t_start": self.t_start,
            "t_end": self.t_end,
        }
        if self.kind is StepKind.NOVEL:
            out.update(
                effects=[str(e) for e in self.effects],
                objects=list(self.objects),
                tool=self.tool,
                use=self.use.value if self.use else None,
            )
        return out


@dataclass(frozen=True, slots=True)
class Explanation:
    """The steps that explain a trace, and whether the support constraint holds:
    if not, ``unsupported`` is the first step that supports nothing later."""

    steps: tuple[Step, ...]
    supported: bool
    unsupported: str | None = None

    @property
    def novel(self) -> tuple[Step, ...]:
        return tuple(s for s in self.steps if s.kind is StepKind.NOVEL)

    def names(self) -> list[str]:
        return [s.name for s in self.steps]


def explain(demo: Demonstration, domain: Domain, jitter_s: float = 0.5) -> Explanation:
    """Return the explanation of ``demo`` with ``domain``'s actions."""
    observations = remove_jitter(demo.observations, jitter_s)
    actions = _ground_actions(demo, domain, observations)
    scanner = _Scanner(observations, actions, {c for c, _ in domain.constants}, demo.goal)
    extra: frozenset[tuple[bool, Atom]] = frozenset()
    best: Explanation | None = None
    for _ in range(MAX_ROUNDS):
        best = scanner.best(extra)
        grown = extra | {(lit.positive, lit.atom) for s in best.novel for lit in s.preconditions}
        if grown == extra:
            break
        extra = grown
    assert best is not None
    return best


def _accounted(steps: list[Step] | tuple[Step, ...]) -> int:
    """How many changes the known actions among ``steps`` account for."""
    return sum(len(s.effects) for s in steps if s.kind is StepKind.ACTION)


def _ground_actions(
    demo: Demonstration, domain: Domain, observations: tuple[Observation, ...]
) -> tuple[GroundAction, ...]:
    objects = infer_types(demo, domain, observations)
    problem = Problem(
        "demonstration", domain, tuple(sorted(objects.items())), observations[0].state, ()
    )
    return ground(problem, prune_static=False).actions


def infer_types(
    demo: Demonstration, domain: Domain, observations: tuple[Observation, ...]
) -> dict[str, str]:
    """Type every object: as the trace says, else the most specific its atoms allow."""
    constants = {c for c, _ in domain.constants}
    signatures = {s.name: s.arg_types for s in domain.predicates}
    seen: dict[str, list[str]] = {}
    for obs in observations:
        for atom in obs.state.atoms:
            for arg, typ in zip(atom.args, signatures.get(atom.predicate, ()), strict=False):
                name = str(arg.value) if isinstance(arg, Const) else str(arg)
                if name not in constants:
                    seen.setdefault(name, []).append(typ)
    out = {}
    for name, types in seen.items():
        specific = [t for t in set(types) if all(domain.is_subtype(t, u) for u in types)]
        out[name] = demo.objects.get(name, specific[0] if specific else OBJECT)
    for name, typ in demo.objects.items():
        out.setdefault(name, typ)
    return out


class _Scanner:
    """The scan of Figure 5 over one trace, with its alternatives."""

    def __init__(
        self,
        observations: tuple[Observation, ...],
        actions: tuple[GroundAction, ...],
        constants: set[str],
        goal: tuple[Literal, ...] = (),
    ) -> None:
        self.obs = observations
        # The goal, when the trace names one, is the precondition of a last
        # pseudo-action: reaching it is as interesting as enabling an action.
        if goal:
            actions = actions + (
                GroundAction(
                    "goal",
                    (),
                    frozenset(g.atom for g in goal if g.positive),
                    frozenset(g.atom for g in goal if not g.positive),
                    frozenset(),
                    frozenset(),
                ),
            )
        self.actions = actions
        self.goal = goal
        self.constants = constants
        self.pre_lits: frozenset[tuple[bool, Atom]] = frozenset(
            {(True, a) for act in actions for a in act.positive}
            | {(False, a) for act in actions for a in act.negative}
        )
        self.effect_atoms = frozenset(a for act in actions for a in act.add | act.delete)
        self.deletable = frozenset(a for act in actions for a in act.delete)
        self.relevant_atoms = self.effect_atoms | {a for _, a in self.pre_lits}

    def best(self, extra: frozenset[tuple[bool, Atom]]) -> Explanation:
        pre_lits = self.pre_lits | extra
        found = []
        for steps, prev in self._scan(0, 0, self._applicable(0), [], pre_lits):
            self._check_complete(prev, pre_lits)
            lacking = _unsupported(steps, self.goal)
            found.append(Explanation(tuple(steps), lacking is None, lacking))
            if len(found) >= MAX_EXPLANATIONS:
                break
        # Of two as short, the one whose actions account for more of what
        # changed: a load put on a tray, not merely dropped there.
        found.sort(key=lambda e: (not e.supported, len(e.steps), -_accounted(e.steps)))
        return found[0]

    def _applicable(self, index: int) -> list[GroundAction]:
        state = self.obs[index].state
        return [a for a in self.actions if a.name != "goal" and a.applicable(state)]

    def _scan(
        self,
        start: int,
        prev: int,
        applicable: list[GroundAction],
        steps: list[Step],
        pre_lits: frozenset[tuple[bool, Atom]],
    ) -> Iterator[tuple[list[Step], int]]:
        steps = list(steps)
        novel_count = sum(1 for s in steps if s.kind is StepKind.NOVEL)
        i = max(start, 1) - 1
        while i + 1 < len(self.obs):
            i += 1
            state, before = self.obs[i].state, self.obs[prev].state
            terminated = [a for a in applicable if _terminates(a, state, before)]
            if len(terminated) > 1:
                for action in terminated:
                    branch = steps + [self._action_step(action, prev, i)]
                    yield from self._scan(i + 1, i, self._applicable(i), branch, pre_lits)
                return
            if terminated:
                steps.append(self._action_step(terminated[0], prev, i))
                applicable, prev = self._applicable(i), i
                continue
            unexplained = _changes(before, state, pre_lits)
            # Figure 5's "activates preconditions": each unexplained literal makes
            # some action's precondition literal true (the intersection above); the
            # action itself may still wait on other literals (pickup(reward) waits
            # for the stick to be dropped).
            # A change that is part of what an applicable action achieves is that
            # action under way (a grasp holds before the lift takes the object
            # off its support): it is not a novel behaviour.
            if unexplained and not any(unexplained <= _effects(a) for a in applicable):
                hold = hold_in(
                    [x.effects for x in steps if x.kind is StepKind.ACTION],
                    self.obs[prev].state,
                    self.constants,
                    self.deletable,
                )
                end = self._gather(prev, i, applicable, pre_lits, hold)
                unexplained = _changes(before, self.obs[end].state, pre_lits)
                if unexplained:  # a burst that undid itself (a flicker) is no behaviour
                    novel_count += 1
                    steps.append(self._novel_step(novel_count, unexplained, prev, i, end, hold))
                applicable, prev, i = self._applicable(end), end, end
        yield steps, prev

    def _gather(
        self,
        prev: int,
        first: int,
        applicable: list[GroundAction],
        pre_lits: frozenset[tuple[bool, Atom]],
        hold: Atom | None,
    ) -> int:
        """Return the state where the novel behaviour whose first change is at ``first`` ends.

        One behaviour lasts while the rival keeps hold of, or touching, the
        tool it started with, and no action of its own finishes: every change
        in that time is one of its effects (the five loads of a tray reach the
        other room one after another). It ends at the last such change.
        Without a tool in hand, or once the rival lets go of it, it lasts
        while its changes come in a burst: each within ``BURST_S`` of the
        last, about an object the changes so far are about (a pushed object
        moves, then comes to rest against something).
        """
        tool, _ = self._tool(prev, first, hold)
        end = first
        about = self._about(_changes(self.obs[prev].state, self.obs[first].state, pre_lits))
        # Actions the behaviour's changes so far have made applicable may finish too.
        waiting = applicable + self._applicable(first)
        bursting = tool is None
        for j in range(first + 1, len(self.obs)):
            state = self.obs[j].state
            ends = any(_terminates(a, state, self.obs[end].state) for a in waiting)
            changed = _changes(self.obs[end].state, state, pre_lits)
            if not bursting and tool is not None and not interacts(state, tool, hold):
                # Letting go of the tool is one of the behaviour's changes, unless an
                # action of the robot's own does it (drop the stick); what follows
                # in a burst is too.
                if ends:
                    break
                bursting = True
                if changed:
                    end, about = j, about | self._about(changed)
                continue
            if ends or (bursting and self.obs[j].t - self.obs[end].t > BURST_S):
                break
            if changed and (not bursting or self._about(changed) & about):
                end, about = j, about | self._about(changed)
                waiting = applicable + self._applicable(j)
        return end

    def _about(self, changes: Iterable[tuple[bool, Atom]]) -> set[str]:
        """The objects (not the domain's constants) that ``changes`` name."""
        return {n for _, atom in changes for n in objects_of(atom, self.constants)}

    def _tool(self, start: int, end: int, hold: Atom | None) -> tuple[str | None, bool]:
        states = [o.state for o in self.obs[start : end + 1]]
        return tool_in(states, hold, self.constants)

    def _action_step(self, action: GroundAction, start: int, end: int) -> Step:
        effects = tuple(Literal(a) for a in sorted(action.add, key=str)) + tuple(
            Literal(a, False) for a in sorted(action.delete, key=str)
        )
        pre = tuple(Literal(a) for a in sorted(action.positive, key=str)) + tuple(
            Literal(a, False) for a in sorted(action.negative, key=str)
        )
        return Step(
            StepKind.ACTION,
            str(action),
            self.obs[start].t,
            self.obs[end].t,
            effects,
            tuple(str(x) for x in action.args),
            None,
            pre,
        )

    def _novel_step(
        self,
        k: int,
        unexplained: frozenset[tuple[bool, Atom]],
        start: int,
        first: int,
        end: int,
        hold: Atom | None,
    ) -> Step:
        effects = tuple(
            Literal(a, positive)
            for positive, a in sorted(unexplained, key=lambda e: (str(e[1]), e[0]))
        )
        tool, held = self._tool(start, end, hold)
        involved: list[str] = [tool] if tool else []
        for lit in effects:
            for arg in lit.atom.args:
                name = str(arg.value) if isinstance(arg, Const) else str(arg)
                if name not in self.constants and name not in involved:
                    involved.append(name)
        # What it needed: of what held just before the effects appeared about its
        # objects, the robot's own state (an empty gripper), its hold on the tool,
        # what it changed, and what came about since the trace began (the ramp
        # against the platform, whether a step explains that yet or not); contact
        # and proximity are excepted. What held all along about its objects (a rake
        # that was loose from the start) is not.
        before = self.obs[first - 1].state
        at_first = self.obs[0].state.atoms
        changed = {atom for positive, atom in unexplained if not positive}

        def needed(atom: Atom) -> bool:
            names = objects_of(atom, self.constants)
            if not all(n in involved for n in names):
                return False
            return not names or atom == hold or atom in changed or atom not in at_first

        pre = tuple(
            Literal(a)
            for a in sorted(before.atoms, key=str)
            if a.predicate not in INTERACTION and needed(a)
        )
        name = f"novel_{k}({','.join(involved)})"
        return Step(
            StepKind.NOVEL,
            name,
            self.obs[start].t,
            self.obs[end].t,
            effects,
            tuple(involved),
            tool,
            pre,
            use_of(tool, held, effects, pre, self.constants),
        )

    def _check_complete(self, prev: int, pre_lits: frozenset[tuple[bool, Atom]]) -> None:
        """Refuse an explanation that leaves relevant changes unaccounted for."""
        last = self.obs[-1].state
        atoms = self.relevant_atoms | {a for _, a in pre_lits}
        relevant = {lit for lit in _diff(self.obs[prev].state, last) if lit[1] in atoms}
        if not relevant:
            return
        for i in range(prev + 1, len(self.obs)):
            changed = {
                lit for lit in _diff(self.obs[prev].state, self.obs[i].state) if lit in relevant
            }
            if changed:
                shown = ", ".join(sorted(("" if p else "not ") + str(a) for p, a in changed))
                raise ExplanationFailure(
                    f"the trace stops making sense at state {i} (t = {self.obs[i].t:g} s): "
                    f"{shown} changed, and no action explains it or enables anything",
                    state=i,
                    t_s=self.obs[i].t,
                )


def _terminates(action: GroundAction, state: AbstractState, before: AbstractState) -> bool:
    """An action terminates in ``state`` when its effects, not all true before, all hold."""

    def done(s: AbstractState) -> bool:
        return action.add <= s.atoms and not (action.delete & s.atoms)

    return done(state) and not done(before)


def _effects(action: GroundAction) -> frozenset[tuple[bool, Atom]]:
    return frozenset({(True, a) for a in action.add} | {(False, a) for a in action.delete})


def _changes(
    before: AbstractState, after: AbstractState, pre_lits: frozenset[tuple[bool, Atom]]
) -> frozenset[tuple[bool, Atom]]:
    """What changed that some action (or the goal) needs, contact and proximity apart."""
    return frozenset(
        lit for lit in _diff(before, after) & pre_lits if lit[1].predicate not in INTERACTION
    )


def _diff(before: AbstractState, after: AbstractState) -> frozenset[tuple[bool, Atom]]:
    return frozenset(
        {(True, a) for a in after.atoms - before.atoms}
        | {(False, a) for a in before.atoms - after.atoms}
    )


def _unsupported(steps: list[Step], goal: tuple[Literal, ...]) -> str | None:
    """The first step that supports nothing later, or None when every step does.

    A step supports what a later step needs (its preconditions) or, when the
    trace names one, the goal; without a goal the last step is not checked.
    """
    needs = [{(p.positive, p.atom) for p in s.preconditions} for s in steps]
    wanted = {(g.positive, g.atom) for g in goal}
    for i, step in enumerate(steps):
        later = set(wanted).union(*needs[i + 1 :])
        if i + 1 == len(steps) and not goal:
            break
        if not any((e.positive, e.atom) in later for e in step.effects):
            return step.name
    return None


def explanation_json(explanation: Explanation) -> dict[str, object]:
    """Return the explanation in the public JSON form of ``toolwise explain``."""
    return {
        "explanation": [s.to_json() for s in explanation.steps],
        "supported": explanation.supported,
        "unsupported_step": explanation.unsupported,
    }
