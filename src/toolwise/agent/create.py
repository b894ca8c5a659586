"""Making a tool to solve: when nothing at hand will do, design one that will.

The learned precondition says what a tool must be like against the objects
it is used with: ``length(Stick) > length(Tube) + 0.1``,
``width(Stick) < width(Tube)``. Each comparison of one of the tool's own
attributes with something known in the scene is a bound on that attribute.
The tool is made to meet every bound with room to spare: the room is the
bracket at which the designed experiments stopped for that attribute
(``MAKEABLE``'s tolerance), the uncertainty that is left about where the
boundary lies. Where what can be made allows it, a second bracket is kept as
well, for the physics' own spread near the boundary (the measured bands are
a bracket or two wide): a stick made exactly one bracket narrower than the
tube had jammed (stick-tube instance 40). A test of a symbolic attribute
the problem can make (a tray's ``orientation(Tray,up)``) sets it. An attribute the precondition says
nothing of is the same as on the first tool of that kind at hand. Nothing is
made when the precondition tests the tool in a way that cannot be made (its
colour, an attribute the problem does not make), when the bounds leave no
room within what can be made, or when there is no tool of that kind at hand
to copy.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping
from dataclasses import dataclass, field

from toolwise.agent.knowledge import KnowledgeBase, LearnedAction
from toolwise.agent.making import Makeable, MakeableSymbols
from toolwise.core.logic import Comparison, CompOp, Const, Func, Literal, Var, substitute
from toolwise.core.state import AbstractState
from toolwise.strips.domain import Domain
from toolwise.world.objects import ATTRIBUTE_UNITS, ObjectSpec

MADE_NAME = "made_tool"


@dataclass(frozen=True)
class Made:
    """A tool designed to meet a learned action's precondition, and for what."""

    spec: ObjectSpec
    action: str
    used_with: dict[str, str]  # the action's other parameters -> the objects they stand for
    bounds: dict[str, tuple[float, float]]  # attribute -> (least, greatest) it had to be in
    symbols: dict[str, str] = field(default_factory=dict)  # symbolic attributes it had to have

    def to_json(self) -> dict[str, object]:
        out: dict[str, object] = {
            "name": self.spec.name,
            "kind": self.spec.kind.value,
            "attributes": {k: round(v, 4) for k, v in self.spec.attributes().items()},
            "action": self.action,
            "used_with": self.used_with,
            "bounds": {
                f"{k}_{ATTRIBUTE_UNITS.get(k, 'm')}": [round(a, 4), round(b, 4)]
                for k, (a, b) in self.bounds.items()
            },
        }
        if self.symbols:
            out["symbols"] = dict(self.symbols)
        return out


def design_tool(
    knowledge: KnowledgeBase,
    problem: str,
    domain: Domain,
    objects: tuple[tuple[str, str], ...],
    state: AbstractState,
    at_hand: Mapping[str, ObjectSpec],
    makeable: Makeable,
    symbols: MakeableSymbols | None = None,
) -> tuple[Made | None, str]:
    """The tool to make for ``problem``'s learned actions, or None, and why.

    ``objects`` and ``state`` are the scene as perceived; ``at_hand`` the
    scene's objects by name (a template for what the precondition leaves
    open).
    """
    reasons = []
    learned = [a for a in knowledge.learned if a.problem == problem]
    # The action that tests the tool most says most of what it must be: design for it first.
    # (The planner then checks the made tool against every action, as any other.)
    learned.sort(key=lambda a: -len(_tool_tests(a, domain)))
    for action in learned:
        made, why = _design_for(action, domain, objects, state, at_hand, makeable, symbols or {})
        if made is not None:
            return made, ""
        reasons.append(f"{action.model.name}: {why}")
    return None, "; ".join(reasons) or f"nothing is learned for {problem}"


def _design_for(
    action: LearnedAction,
    domain: Domain,
    objects: tuple[tuple[str, str], ...],
    state: AbstractState,
    at_hand: Mapping[str, ObjectSpec],
    makeable: Makeable,
    symbols: MakeableSymbols,
) -> tuple[Made | None, str]:
    model = action.model
    tool_var = Var(action.tool_parameter)
    kind = next(p.type for p in model.parameters if p.var == tool_var)
    if kind not in makeable:
        return None, f"the problem cannot make a {kind}"
    ranges = makeable[kind]
    tests = _tool_tests(action, domain)
    others = [p for p in model.parameters if p.var != tool_var]
    by_type = {p.var: [n for n, t in objects if t == p.type] for p in others}
    why = "no objects to use it with"
    for combo in itertools.product(*(by_type[p.var] for p in others)):
        theta = {p.var: Const(o) for p, o in zip(others, combo, strict=True)}
        if len(set(combo)) < len(combo):
            continue  # a group's members are distinct objects
        bounds, chosen, why = _bounds(tests, tool_var, theta, state, ranges, symbols.get(kind, {}))
        if bounds is None:
            continue
        spec = _made(kind, bounds, chosen, at_hand, _safer(bounds, ranges))
        if spec is None:
            why = f"the bounds leave no room within what can be made, or no {kind} is at hand"
            continue
        used_with = {p.var.name: o for p, o in zip(others, combo, strict=True)}
        return Made(spec, model.name, used_with, bounds, chosen), ""
    return None, why


def _tool_tests(action: LearnedAction, domain: Domain) -> list[Comparison | Literal]:
    """What the action's precondition tests of its tool: comparisons, and static facts."""
    tool_var = Var(action.tool_parameter)
    fluent = domain.fluent_predicates()
    return [
        c
        for c in action.model.precondition
        if (isinstance(c, Comparison) and tool_var in c.variables())
        or (
            isinstance(c, Literal)
            and c.atom.predicate not in fluent
            and tool_var in {a for a in c.atom.args if isinstance(a, Var)}
        )
    ]


def _bounds(
    tests: list[Comparison | Literal],
    tool: Var,
    theta: dict[Var, Const],
    state: AbstractState,
    ranges: Mapping[str, tuple[float, float, float]],
    symbols: Mapping[str, tuple[str, ...]],
) -> tuple[dict[str, tuple[float, float]] | None, dict[str, str], str]:
    """Each made attribute's (least, greatest) from the tests, given the other objects,
    and the symbolic attributes the tests ask for."""
    bounds = {a: (low, high) for a, (low, high, _) in ranges.items()}
    chosen: dict[str, str] = {}
    for test in tests:
        if isinstance(test, Literal):
            symbol = _symbol_asked(test, tool, symbols)
            if symbol is None:
                return None, chosen, f"{test} is about the tool, and cannot be made"
            chosen[symbol[0]] = symbol[1]
            continue
        ground = substitute(test, theta)
        assert isinstance(ground, Comparison)
        side = _tool_attribute(ground.left, tool)
        other, op, flipped = ground.right, ground.op, False
        if side is None:  # the tool on the right: turn it round
            side = _tool_attribute(ground.right, tool)
            other, op, flipped = ground.left, ground.op.flipped(), True
            if side is None:
                return None, chosen, f"{test} cannot be made true by making the tool"
        value = state.value(other) if isinstance(other, Func) else _number(other)
        if not isinstance(value, int | float):
            return None, chosen, f"{test}: {other} is not known"
        # tool OP factor * other + offset; or, turned round, other OP factor * tool +
        # offset, so tool OP' (other - offset) / factor
        limit = (value - ground.offset) / ground.factor if flipped else ground.bound(value)
        if side not in bounds:
            return None, chosen, f"{test}: the problem does not make the {side} of a tool"
        low, high = bounds[side]
        tolerance = ranges[side][2]
        if op in (CompOp.GT, CompOp.GE):
            low = max(low, limit + tolerance)
        elif op in (CompOp.LT, CompOp.LE):
            high = min(high, limit - tolerance)
        else:
            return None, chosen, f"{test} cannot be made true by making the tool"
        bounds[side] = (low, high)
    return bounds, chosen, ""


def _symbol_asked(
    test: Literal, tool: Var, symbols: Mapping[str, tuple[str, ...]]
) -> tuple[str, str] | None:
    """The symbolic attribute and value a test asks of the tool (``orientation(Tray,up)``),
    if the problem can make it so."""
    args = test.atom.args
    if not test.positive or len(args) != 2 or args[0] != tool or not isinstance(args[1], Const):
        return None
    value = str(args[1].value)
    if value not in symbols.get(test.atom.predicate, ()):
        return None
    return test.atom.predicate, value


def _safer(
    bounds: Mapping[str, tuple[float, float]], ranges: Mapping[str, tuple[float, float, float]]
) -> dict[str, tuple[float, float]]:
    """``bounds`` with a second bracket of room on each side a test bounds, where
    that leaves room within what can be made (else as they are)."""
    out = dict(bounds)
    for attribute, (low, high) in bounds.items():
        least, greatest, tolerance = ranges[attribute]
        safer = (
            low + tolerance if low > least else low,
            high - tolerance if high < greatest else high,
        )
        if safer[0] <= safer[1]:
            out[attribute] = safer
    return out


def _made(
    kind: str,
    bounds: Mapping[str, tuple[float, float]],
    symbols: Mapping[str, str],
    at_hand: Mapping[str, ObjectSpec],
    preferred: Mapping[str, tuple[float, float]] | None = None,
) -> ObjectSpec | None:
    """The tool within ``bounds``: each bounded attribute at its nearest safe value,
    inside ``preferred`` where that is given."""
    template = next((o for _, o in sorted(at_hand.items()) if o.kind.value == kind), None)
    if template is None:
        return None
    values: dict[str, float] = {}
    for attribute, (low, high) in bounds.items():
        if low > high + 1e-9:
            return None
        low, high = (preferred or {}).get(attribute, (low, high))
        kept = getattr(template, attribute)
        # The range the tests allow, from what can be made: as near the template as it may be.
        values[attribute] = round(min(max(kept, low), high), 4)
    return template.with_attributes(MADE_NAME, **values).with_symbols(**symbols)


def _tool_attribute(term: object, tool: Var) -> str | None:
    if isinstance(term, Func) and term.args == (tool,):
        return term.name
    return None


def _number(term: object) -> float | None:
    if isinstance(term, Const) and isinstance(term.value, int | float):
        value = float(term.value)
        return value if math.isfinite(value) else None
    return None
