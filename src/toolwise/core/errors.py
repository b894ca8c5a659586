"""Typed errors shared by every box of the architecture.

Every failure the library reports on purpose is a :class:`ToolwiseError`, so
the command line can print it in one line and choose its exit code without
catching anything broader. Each error carries an ``info`` dict with the
machine-readable facts behind its message (file, line, field, value, ...).
"""

from __future__ import annotations

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing (see core/values.py)
if TYPE_CHECKING:
    from typing import Any


class ToolwiseError(Exception):
    """Base class of every error toolwise raises on purpose."""

    def __init__(self, message: str, **info: Any) -> None:
        super().__init__(message)
        self.message = message
        self.info: dict[str, Any] = info


class InputError(ToolwiseError):
    """Bad input from a user: a file, a flag or a value that cannot be used.

    The command line maps every ``InputError`` to exit code 2.
    """


class ParseError(InputError):
    """Text that does not follow its syntax (logic text, PDDL, JSON, TOML).

    The message starts with ``file:line:`` when the source and line are known.
    """

    def __init__(
        self,
        message: str,
        *,
        source: str | None = None,
        line: int | None = None,
        column: int | None = None,
    ) -> None:
        where = ""
        if source is not None:
            where = f"{source}:{line}: " if line is not None else f"{source}: "
        elif line is not None:
            where = f"line {line}: "
        super().__init__(where + message, source=source, line=line, column=column)
        self.reason = message


class DomainError(InputError):
    """A model that parses but does not make sense: an unknown predicate or
    type, an arity mismatch, an undefined object, a variable out of scope."""


class SpecError(InputError):
    """A scene or problem specification with a bad field or value."""


class PlanningFailure(ToolwiseError):
    """The planner proved that no plan reaches the goal.

    ``info["reason"]`` says why, in words a user can act on.
    """


class PlanningTimeout(ToolwiseError):
    """The planner ran out of its budget (nodes, samples or time) before deciding."""


class ExecutionFailure(ToolwiseError):
    """A plan or behaviour did not achieve what it was meant to in the world."""


class SimulationError(ToolwiseError):
    """The physics simulation diverged or was driven outside its limits."""


class KnowledgeError(InputError):
    """A knowledge file that is corrupt, foreign or of an unknown version."""
