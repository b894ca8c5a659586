"""Traces: what was observed over time, as primitive and abstract states.

A trace is a time series. Each step holds the time and the abstract state,
and may hold the primitive state it came from. :meth:`Trace.to_json` writes
the public format that ``toolwise explain`` reads::

    {"problem": "stick-tube", "states": [{"t": 0.0, "atoms": ["empty(gripper)", ...]}, ...]}
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from toolwise.core.primitive import PrimitiveState
from toolwise.core.state import AbstractState


@dataclass(frozen=True, slots=True)
class TraceStep:
    """One observation: when, the abstract state, and (optionally) the primitive one."""

    t: float
    abstract: AbstractState
    primitive: PrimitiveState | None = None


@dataclass
class Trace:
    """An ordered series of observations of one run."""

    problem: str | None = None
    steps: list[TraceStep] = field(default_factory=list)

    def append(self, step: TraceStep) -> None:
        if self.steps and step.t < self.steps[-1].t:
            raise ValueError(f"time goes backwards in the trace: {step.t} after {self.steps[-1].t}")
        self.steps.append(step)

    def __len__(self) -> int:
        return len(self.steps)

    def to_json(self) -> dict[str, Any]:
        """Return the trace in its public JSON format (atoms in the text syntax)."""
        out: dict[str, Any] = {
            "states": [
                {"t": s.t, "atoms": sorted(str(a) for a in s.abstract.atoms)} for s in self.steps
            ]
        }
        if self.problem is not None:
            out = {"problem": self.problem, **out}
        return out
