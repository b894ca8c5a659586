"""What a clause learned so far says of the tool: which of its attributes it tests.

A designed campaign asks for a check (:meth:`toolwise.agent.design.Designer.check`)
where the clause and the bisections may disagree: where it tests an
attribute of the tool that was not made, or leaves out one that a bisection
saw fail.
"""

from __future__ import annotations

from collections.abc import Collection

from toolwise.core.logic import Literal
from toolwise.generaliser.ilp import Theory
from toolwise.world.objects import ATTRIBUTE_UNITS


def tested(theory: Theory, role: str) -> list[set[str]]:
    """For each clause of ``theory``, the attributes it tests of the ``role`` object."""
    out = []
    for learned in theory.clauses:
        body = [c for c in learned.clause.body if isinstance(c, Literal)]
        tools = {c.atom.args[1] for c in body if c.atom.predicate == role and len(c.atom.args) == 2}
        out.append(
            {
                c.atom.predicate
                for c in body
                if len(c.atom.args) == 2
                and c.atom.args[0] in tools
                and c.atom.predicate in ATTRIBUTE_UNITS
            }
        )
    return out


def tests_unmade(theory: Theory, role: str, made: Collection[str]) -> bool:
    """Whether a clause tests a number of the tool that is none of the ``made``
    attributes: ``area(T,At)`` beside a tray's length."""
    return any(attributes - set(made) for attributes in tested(theory, role))


def leaves_out(theory: Theory, role: str, bracketed: Collection[str]) -> bool:
    """Whether a clause leaves out one of the tool's ``bracketed`` attributes, those a
    bisection saw fail: it drew the line with another, on trials that moved with
    it (a hook's tip against the narrow tube a short handle was tried in)."""
    return any(set(bracketed) - attributes for attributes in tested(theory, role))
