"""Mode declarations: how each predicate's arguments may be used in a clause.

As in Progol and Aleph, each argument of a predicate has a direction and a type:

* ``+T``: an input, a variable of type ``T`` already bound by the head or by
  an earlier literal;
* ``-T``: an output, a variable the literal may introduce;
* ``#T``: a constant, copied from the seed example into the bottom clause.

The types are ``id`` (the example), ``object``, ``number`` and ``symbol``.
A number has a *kind* as well, written ``-number:KIND`` and by default the
predicate's name, so that only numbers of one kind are compared: a length
with a length, never a length with a mass.

Modes are inferred from the examples' facts when the caller gives none:

* a position that always holds the example's own id is ``+id``;
* the objects are the names that appear in a fact next to the example's id
  (a role fact such as ``stick(e0,e0_s)``) or first in any other fact; in a
  role fact they are outputs (``-object``), elsewhere inputs (``+object``);
* numbers are ``-number`` outputs, and any other name is a ``#symbol``.

A caller's modes replace the inferred ones predicate by predicate.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from toolwise.core.errors import InputError
from toolwise.generaliser.examples import Example

TYPES = ("id", "object", "number", "symbol")


@dataclass(frozen=True, slots=True)
class ArgMode:
    """One argument's direction (``+``, ``-`` or ``#``), type and numeric kind."""

    io: str
    type: str
    kind: str = ""

    def __str__(self) -> str:
        kind = f":{self.kind}" if self.type == "number" and self.kind else ""
        return f"{self.io}{self.type}{kind}"


@dataclass(frozen=True, slots=True)
class Mode:
    """The mode of one predicate: ``length(+object,-number:length)``."""

    predicate: str
    args: tuple[ArgMode, ...]

    def __str__(self) -> str:
        return f"{self.predicate}({','.join(str(a) for a in self.args)})"


def parse_arg_mode(text: str, predicate: str, position: int) -> ArgMode:
    """Read ``+object``, ``-number:length`` or ``#symbol``."""
    if len(text) < 2 or text[0] not in "+-#":
        raise InputError(
            f"mode of {predicate}, argument {position + 1}: {text!r} is not +T, -T or #T"
        )
    typ, _, kind = text[1:].partition(":")
    if typ not in TYPES:
        raise InputError(
            f"mode of {predicate}, argument {position + 1}: unknown type {typ!r} "
            f"(one of {', '.join(TYPES)})"
        )
    if kind and typ != "number":
        raise InputError(f"mode of {predicate}: only a number has a kind, not {text!r}")
    if typ == "number" and not kind:
        kind = predicate
    return ArgMode(text[0], typ, kind)


def infer_modes(
    examples: Sequence[Example], given: Mapping[str, Sequence[str]] | None = None
) -> dict[str, Mode]:
    """Return a mode for every predicate of the examples' facts.

    ``given`` maps predicates to argument modes (``["+object", "-number"]``)
    and overrides what is inferred for those predicates.
    """
    arity: dict[str, int] = {}
    objects: set[str] = set()
    for e in examples:
        for pred, args in e.facts:
            arity.setdefault(pred, len(args))
            if e.id in args:
                objects.update(a for a in args if isinstance(a, str) and a != e.id)
            elif isinstance(args[0], str):
                objects.add(args[0])
    inferred: dict[str, list[set[str]]] = {p: [set() for _ in range(n)] for p, n in arity.items()}
    role: dict[str, bool] = dict.fromkeys(arity, False)
    for e in examples:
        for pred, args in e.facts:
            if e.id in args:
                role[pred] = True
            for i, a in enumerate(args):
                inferred[pred][i].add(_type_of(a, e.id, objects))
    modes: dict[str, Mode] = {}
    for pred, seen in inferred.items():
        numeric = sum(1 for s in seen if s == {"number"})
        arg_modes: list[ArgMode] = []
        for i, s in enumerate(seen):
            if len(s) != 1:
                raise InputError(
                    f"predicate {pred}, argument {i + 1} holds {' and '.join(sorted(s))} values: "
                    "give its mode in 'modes'"
                )
            (typ,) = s
            kind = (pred if numeric == 1 else f"{pred}/{i + 1}") if typ == "number" else ""
            io = {"id": "+", "number": "-", "symbol": "#"}.get(typ)
            if io is None:
                io = "-" if role[pred] else "+"
            arg_modes.append(ArgMode(io, typ, kind))
        modes[pred] = Mode(pred, tuple(arg_modes))
    for pred, texts in (given or {}).items():
        if pred in arity and len(texts) != arity[pred]:
            raise InputError(
                f"mode of {pred} has {len(texts)} arguments, its facts have {arity[pred]}"
            )
        modes[pred] = Mode(pred, tuple(parse_arg_mode(t, pred, i) for i, t in enumerate(texts)))
    return modes


def _type_of(value: object, ident: str, objects: set[str]) -> str:
    if value == ident:
        return "id"
    if not isinstance(value, str):
        return "number"
    return "object" if value in objects else "symbol"
