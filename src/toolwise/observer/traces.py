"""Read demonstration traces in their public JSON format, strictly.

The format (``toolwise demonstrate`` writes it; anyone can write one)::

    {"problem": "stick-tube",                 optional: names the a-priori domain
     "objects": {"stick1": "stick", ...},     optional: object types
     "goal": ["at(item1,room2)", ...],        optional: what the rival achieved
     "states": [{"t": 0.0, "atoms": ["empty(gripper)", "in(reward,tube1)"]}, ...]}

Atoms are in toolwise's text syntax. Unknown keys are ignored. Every error
names the state index and, where there is one, the atom.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from toolwise.core.errors import InputError, ParseError
from toolwise.core.files import read_text
from toolwise.core.logic import Atom, Literal, finite_number
from toolwise.core.state import AbstractState
from toolwise.core.syntax import parse_ground_atom, parse_literal
from toolwise.strips.domain import Domain


@dataclass(frozen=True, slots=True)
class Observation:
    """One observed moment: its time and the atoms that held."""

    t: float
    state: AbstractState


@dataclass(frozen=True, slots=True)
class Demonstration:
    """A parsed trace: the problem's name (if given), object types, observations."""

    problem: str | None
    objects: dict[str, str]
    observations: tuple[Observation, ...]
    goal: tuple[Literal, ...] = ()


def load_trace(path: str | Path) -> Demonstration:
    """Read a trace file; errors name the file."""
    source = str(path)
    text = read_text(path, "trace")
    try:
        raw = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ParseError(f"not valid JSON: {exc.msg}", source=source, line=exc.lineno) from None
    except RecursionError:
        raise InputError(f"{source}: nested too deeply to be a trace") from None
    return parse_trace(raw, source)


def parse_trace(raw: Any, source: str = "<trace>") -> Demonstration:
    """Validate a decoded trace and return it."""
    if not isinstance(raw, dict) or not isinstance(raw.get("states"), list):
        raise InputError(f'{source}: a trace is an object with a list of "states"')
    if not raw["states"]:
        raise InputError(f"{source}: the trace is empty: it has no states")
    problem = raw.get("problem")
    if problem is not None and not isinstance(problem, str):
        raise InputError(f'{source}: "problem" must be a name, not {problem!r}')
    objects = raw.get("objects", {})
    if not isinstance(objects, dict) or not all(
        isinstance(k, str) and isinstance(v, str) for k, v in objects.items()
    ):
        raise InputError(f'{source}: "objects" must map object names to type names')
    goal = []
    raw_goal = raw.get("goal", [])
    if not isinstance(raw_goal, list):
        raise InputError(f'{source}: "goal" must be a list of literals, not {raw_goal!r}')
    for text in raw_goal:
        if not isinstance(text, str):
            raise InputError(f"{source}: goal {text!r} is not a literal")
        try:
            literal = parse_literal(text)
        except ParseError as exc:
            raise InputError(f"{source}: goal {text!r}: {exc.reason}") from None
        if literal.atom.variables():
            raise InputError(f"{source}: goal {text!r} must be ground (no variables)")
        goal.append(literal)
    observations: list[Observation] = []
    for i, entry in enumerate(raw["states"]):
        where = f"{source}: state {i}"
        if not isinstance(entry, dict) or "t" not in entry or "atoms" not in entry:
            raise InputError(f'{where}: each state has "t" and "atoms"')
        t = entry["t"]
        if not finite_number(t):
            raise InputError(f"{where}: t = {t!r} is not a time in seconds")
        if observations and t < observations[-1].t:
            raise InputError(f"{where}: time goes backwards ({t} after {observations[-1].t})")
        if not isinstance(entry["atoms"], list):
            raise InputError(f'{where}: "atoms" must be a list')
        atoms: list[Atom] = []
        for text in entry["atoms"]:
            if not isinstance(text, str):
                raise InputError(f"{where}: atom {text!r} is not text")
            try:
                atoms.append(parse_ground_atom(text))
            except ParseError as exc:
                raise InputError(f"{where}: malformed atom {text!r}: {exc.reason}") from None
        observations.append(Observation(float(t), AbstractState(atoms)))
    return Demonstration(problem, dict(objects), tuple(observations), tuple(goal))


def check_against(demo: Demonstration, domain: Domain, source: str = "<trace>") -> None:
    """Refuse atoms whose predicate the domain does not declare, or of the wrong arity."""
    known = {sig.name: sig.arity for sig in domain.predicates}

    def check(atom: Atom, where: str) -> None:
        if atom.predicate not in known:
            raise InputError(
                f"{source}: {where}: atom {atom}: predicate "
                f"{atom.predicate!r} is not in domain {domain.name}"
            )
        if known[atom.predicate] != atom.arity:
            raise InputError(
                f"{source}: {where}: atom {atom}: {atom.predicate} takes "
                f"{known[atom.predicate]} arguments"
            )

    for literal in demo.goal:
        check(literal.atom, "goal")
    for i, obs in enumerate(demo.observations):
        for atom in sorted(obs.state.atoms, key=str):
            check(atom, f"state {i}")
