"""What the agent knows, on disk: action models, tool primitives and learned concepts.

One versioned JSON file (the format ``toolwise attempt --knowledge`` reads
too)::

    {"format": "toolwise-knowledge", "version": 1,
     "apriori": {"stick-tube": "<PDDL of the actions given a priori>"},
     "domains": {"stick-tube": "<the same with the learned actions>"},
     "learned_actions": [{"name", "problem", "tool_parameter", "object_parameter",
                          "use", "clauses", "effects"}],
     "concepts": [{"action", "theory": {...}, "examples": {...}}],
     "tool_primitives": [...], "carry_primitives": [...]}

It is written atomically (a temporary file, then a rename), so a crash never
leaves half a file, and it is checked when it is read: a file that is not
JSON, not toolwise knowledge, of another version, or inconsistent (a learned
action missing from the domain) is a :class:`KnowledgeError`, never a
half-loaded agent.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from toolwise.core.errors import KnowledgeError, ToolwiseError
from toolwise.core.files import write_text
from toolwise.core.syntax import parse_clause
from toolwise.core.usage import ToolUse
from toolwise.generaliser.examples import ExampleSet, parse_examples
from toolwise.generaliser.ilp import Theory
from toolwise.generaliser.model import incorporate
from toolwise.manipulation.knowledge import FORMAT, VERSION, check_store, read_store
from toolwise.strips.domain import Domain
from toolwise.strips.model import ActionModel
from toolwise.strips.pddl_read import read_domain
from toolwise.strips.pddl_write import domain_to_pddl


@dataclass(frozen=True)
class LearnedAction:
    """A learned action: its model, and how the executor runs it with the tool.

    ``use`` is how the tool is used (read off the demonstration); the object
    parameter is what the tool works on (see :class:`toolwise.agent.trials.Setting`).
    """

    model: ActionModel
    problem: str
    tool_parameter: str
    object_parameter: str
    clauses: tuple[str, ...] = ()
    use: ToolUse = ToolUse.HELD

    def to_json(self) -> dict[str, Any]:
        return {
            "name": self.model.name,
            "problem": self.problem,
            "tool_parameter": self.tool_parameter,
            "object_parameter": self.object_parameter,
            "use": self.use.value,
            "clauses": list(self.clauses),
            "effects": [f"not {a}" for a in self.model.delete] + [str(a) for a in self.model.add],
        }


@dataclass(frozen=True)
class Concept:
    """What made a tool useful for an action: the theory and its examples."""

    action: str
    theory: Theory
    examples: ExampleSet

    def to_json(self) -> dict[str, Any]:
        return {
            "action": self.action,
            "theory": self.theory.to_json(),
            "examples": self.examples.to_json(),
        }


@dataclass
class KnowledgeBase:
    """The agent's knowledge: given and learned actions, primitives, concepts."""

    apriori: dict[str, Domain] = field(default_factory=dict)
    learned: list[LearnedAction] = field(default_factory=list)
    concepts: list[Concept] = field(default_factory=list)
    tool_primitives: list[dict[str, Any]] = field(default_factory=list)
    carry_primitives: list[dict[str, Any]] = field(default_factory=list)

    @property
    def problems(self) -> list[str]:
        return list(self.apriori)

    def domain(self, problem: str) -> Domain:
        """The problem's a-priori actions with every action learned for it."""
        if problem not in self.apriori:
            raise KnowledgeError(f"nothing is known about the {problem} problem yet")
        learned = [a.model for a in self.learned if a.problem == problem]
        return incorporate(self.apriori[problem], learned)

    def learned_action(self, name: str) -> LearnedAction | None:
        return next((a for a in self.learned if a.model.name == name), None)

    def add(self, action: LearnedAction, concept: Concept) -> None:
        """Add a learned action (replacing one of the same name) and its concept."""
        self.learned = [a for a in self.learned if a.model.name != action.model.name]
        self.concepts = [c for c in self.concepts if c.action != action.model.name]
        self.learned.append(action)
        self.concepts.append(concept)

    def to_json(self) -> dict[str, Any]:
        return {
            "format": FORMAT,
            "version": VERSION,
            "apriori": {p: domain_to_pddl(d) for p, d in self.apriori.items()},
            "domains": {p: domain_to_pddl(self.domain(p)) for p in self.apriori},
            "learned_actions": [a.to_json() for a in self.learned],
            "concepts": [c.to_json() for c in self.concepts],
            "tool_primitives": self.tool_primitives,
            "carry_primitives": self.carry_primitives,
        }

    def to_text(self) -> str:
        """The knowledge file's text."""
        return json.dumps(self.to_json(), indent=1)

    def save(self, path: str | Path) -> None:
        """Write atomically: a temporary file in the same folder, then a rename."""
        write_text(path, self.to_text())

    @classmethod
    def load(cls, path: str | Path) -> KnowledgeBase:
        """Read and check a knowledge file; any problem is a :class:`KnowledgeError`."""
        data = read_store(path)  # checked as far as the primitives
        try:
            return cls._from_store(data)
        except KnowledgeError as exc:
            raise KnowledgeError(f"{path}: {exc}") from None

    @classmethod
    def from_json(cls, data: Any) -> KnowledgeBase:
        """Check decoded JSON whole and build the knowledge base from it."""
        check_store(data)
        return cls._from_store(data)

    @classmethod
    def _from_store(cls, data: dict[str, Any]) -> KnowledgeBase:
        """The knowledge base from a store :func:`check_store` has passed."""
        if "apriori" not in data:
            raise KnowledgeError("it holds tool primitives only, no actions (learn first)")
        try:
            apriori = {
                p: read_domain(_text(data["apriori"], p), source=f"knowledge: apriori {p}")
                for p in _mapping(data, "apriori")
            }
            full = {
                p: read_domain(_text(data["domains"], p), source=f"knowledge: domain {p}")
                for p in _mapping(data, "domains")
            }
            learned = [_learned(entry, full) for entry in _list(data, "learned_actions")]
            concepts = [
                Concept(
                    _text(c, "action"),
                    Theory.from_json(c["theory"]),
                    parse_examples(c["examples"], source=f"concept {c.get('action')}"),
                )
                for c in _list(data, "concepts")
            ]
        except KnowledgeError:
            raise
        except (ToolwiseError, KeyError, TypeError, ValueError) as exc:
            raise KnowledgeError(f"its contents do not check out ({exc})") from None
        primitives = _list(data, "tool_primitives")
        carrying = _list(data, "carry_primitives")
        kb = cls(apriori, learned, concepts, primitives, carrying)
        try:
            for problem in kb.problems:
                kb.domain(problem)
        except ToolwiseError as exc:
            raise KnowledgeError(f"its learned actions do not fit its domain ({exc})") from None
        return kb


def check_file(path: str | Path) -> None:
    """Check a knowledge file whole, one that may hold tool primitives only
    (what ``toolwise attempt --knowledge`` writes); a missing file passes."""
    data = read_store(path, missing_ok=True)
    if "apriori" in data:
        try:
            KnowledgeBase._from_store(data)
        except KnowledgeError as exc:
            raise KnowledgeError(f"{path}: {exc}") from None


def _learned(entry: Any, domains: dict[str, Domain]) -> LearnedAction:
    name, problem = _text(entry, "name"), _text(entry, "problem")
    if problem not in domains:
        raise KnowledgeError(f"learned action {name} is for {problem}, which has no domain")
    try:
        model = domains[problem].action(name)
    except ToolwiseError:
        raise KnowledgeError(f"learned action {name} is not in its domain") from None
    params = {p.var.name for p in model.parameters}
    tool, obj = _text(entry, "tool_parameter"), _text(entry, "object_parameter")
    if tool not in params or obj not in params:
        raise KnowledgeError(f"learned action {name} has no parameter {tool} or {obj}")
    clauses = tuple(_clause(c, name) for c in _list(entry, "clauses"))
    use = entry.get("use", ToolUse.HELD.value)  # files from before there was another use
    if use not in {u.value for u in ToolUse}:
        known = ", ".join(u.value for u in ToolUse)
        raise KnowledgeError(f"learned action {name}: use {use!r} is none of {known}")
    return LearnedAction(model, problem, tool, obj, clauses, ToolUse(use))


def _clause(text: Any, action: str) -> str:
    """A learned clause's text, checked to parse."""
    if not isinstance(text, str):
        raise KnowledgeError(f"learned action {action}: a clause must be text, not {text!r}")
    try:
        parse_clause(text)
    except ToolwiseError as exc:
        raise KnowledgeError(
            f"learned action {action}: clause {text!r} does not parse ({exc})"
        ) from None
    return text


def _text(data: Any, key: str) -> str:
    value = data.get(key) if isinstance(data, dict) else None
    if not isinstance(value, str):
        raise KnowledgeError(f"'{key}' must be a string")
    return value


def _mapping(data: Any, key: str) -> dict[str, Any]:
    value = data.get(key) if isinstance(data, dict) else None
    if not isinstance(value, dict):
        raise KnowledgeError(f"'{key}' must map problems to PDDL")
    return value


def _list(data: Any, key: str) -> list[Any]:
    value = data.get(key, []) if isinstance(data, dict) else None
    if not isinstance(value, list):
        raise KnowledgeError(f"'{key}' must be a list")
    return value
