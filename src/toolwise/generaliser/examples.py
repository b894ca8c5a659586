"""Labelled examples for the Generaliser, and the public file format they come in.

An example is an identifier, a label (1 positive, 0 negative) and the ground
facts that describe it. A fact is a predicate and its arguments: object
names, numbers and symbols. A fact may name the example's own identifier,
which is how role facts (``stick(e0,e0_s)``) tie the example's objects to it.
The learner reads nothing else: not how an example was made, nor why.

The file is JSON::

    {"target": "useful",
     "examples": [{"id": "e0", "label": 1,
                   "facts": [["stick", "e0", "e0_s"], ["length", "e0_s", 0.43], ...]},
                  ...],
     "modes": {"length": ["+object", "-number"], ...},
     "comparable": {"length": ["size"]}}

``modes`` is optional (see :mod:`toolwise.generaliser.modes`), and so is
``comparable``: numbers are compared only with numbers of their own kind,
and ``comparable`` lets a kind be compared with others as well (one
object's ``length`` with a group's largest ``size``, both in metres). Unknown
keys are ignored. Every problem with the file is an :class:`InputError` naming the
example and the fact.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from toolwise.core.errors import InputError
from toolwise.core.files import read_text
from toolwise.core.logic import Atom, Const, Value, finite_number
from toolwise.core.state import AbstractState

Fact = tuple[str, tuple[Value, ...]]


@dataclass(frozen=True, slots=True)
class Example:
    """One labelled example: its identifier, its label and its facts."""

    id: str
    label: int
    facts: tuple[Fact, ...]

    def state(self) -> AbstractState:
        """Return the facts as a state, for matching clauses against them."""
        return AbstractState(Atom(p, tuple(Const(a) for a in args)) for p, args in self.facts)


@dataclass(frozen=True, slots=True)
class ExampleSet:
    """The examples of one target concept, with the caller's modes if any."""

    target: str
    examples: tuple[Example, ...]
    modes: Mapping[str, Sequence[str]] | None = None
    labelled: bool = True  # every example came with its label
    # numeric kind -> other kinds its numbers may be compared with, on the right
    comparable: Mapping[str, frozenset[str]] | None = None

    @property
    def positives(self) -> tuple[Example, ...]:
        return tuple(e for e in self.examples if e.label == 1)

    @property
    def negatives(self) -> tuple[Example, ...]:
        return tuple(e for e in self.examples if e.label == 0)

    def require_both_labels(self) -> None:
        """Raise unless there is something to separate: a positive and a negative."""
        if not self.positives:
            raise InputError(f"no positive examples of {self.target}: there is nothing to learn")
        if not self.negatives:
            raise InputError(
                f"no negative examples of {self.target}: every clause would fit, "
                "so nothing can be learned"
            )

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "target": self.target,
            "examples": [
                {"id": e.id, "label": e.label, "facts": [[p, *args] for p, args in e.facts]}
                for e in self.examples
            ],
        }
        if self.modes is not None:
            out["modes"] = {k: list(v) for k, v in self.modes.items()}
        if self.comparable:
            out["comparable"] = {k: sorted(v) for k, v in self.comparable.items()}
        return out


# Names read as constants: a capital first letter would read as a variable.
_NAME = re.compile(r"[a-z][A-Za-z0-9_]*")
_NUMBERLIKE = re.compile(r"[0-9][A-Za-z0-9_]*")  # ids such as "3" or "0b"
_NAMES = "a lower-case letter, then letters, digits or _"


def load_examples(path: str | Path, *, labelled: bool = True) -> ExampleSet:
    """Read and check an example file; every problem is a one-line :class:`InputError`."""
    text = read_text(path, "example file")
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputError(f"{path}: not JSON ({exc.msg} at line {exc.lineno})") from None
    except RecursionError:
        raise InputError(f"{path}: nested too deeply to be an example file") from None
    return parse_examples(data, source=str(path), labelled=labelled)


def parse_examples(data: Any, *, source: str = "examples", labelled: bool = True) -> ExampleSet:
    """Check decoded JSON and turn it into an :class:`ExampleSet`.

    With ``labelled`` false a missing label is allowed (and read as 0): test
    files for prediction need none.
    """
    if not isinstance(data, dict):
        raise InputError(f"{source}: the top level must be an object with 'examples'")
    target = data.get("target", "target")
    if not isinstance(target, str) or not _NAME.fullmatch(target):
        raise InputError(f"{source}: 'target' {target!r} must be a predicate name ({_NAMES})")
    raw = data.get("examples")
    if not isinstance(raw, list) or not raw:
        raise InputError(f"{source}: 'examples' must be a non-empty list")
    examples = tuple(_example(e, i, source, labelled) for i, e in enumerate(raw))
    seen: set[str] = set()
    for e in examples:
        if e.id in seen:
            raise InputError(f"{source}: example id {e.id!r} is used twice")
        seen.add(e.id)
    check_arities(examples, source)
    modes = data.get("modes")
    if modes is not None and (
        not isinstance(modes, dict)
        or not all(
            isinstance(v, list) and all(isinstance(a, str) for a in v) for v in modes.values()
        )
    ):
        raise InputError(f"{source}: 'modes' maps predicates to lists like ['+object', '-number']")
    every = all(isinstance(e, dict) and "label" in e for e in raw)
    return ExampleSet(target, examples, modes, every, _comparable(data.get("comparable"), source))


def _comparable(raw: Any, source: str) -> dict[str, frozenset[str]] | None:
    if raw is None:
        return None
    if not isinstance(raw, dict) or not all(
        isinstance(k, str) and isinstance(v, list) and all(isinstance(a, str) for a in v)
        for k, v in raw.items()
    ):
        raise InputError(f"{source}: 'comparable' maps kinds to lists of kinds, like ['size']")
    return {k: frozenset(v) for k, v in raw.items()}


def check_arities(examples: Iterable[Example], source: str) -> None:
    """Raise if a predicate is used with two arities."""
    arity: dict[str, tuple[int, str]] = {}
    for e in examples:
        for pred, args in e.facts:
            known = arity.setdefault(pred, (len(args), e.id))
            if known[0] != len(args):
                raise InputError(
                    f"{source}: example {e.id}: fact {_show(pred, args)} has {len(args)} "
                    f"arguments, but {pred} has {known[0]} in example {known[1]}"
                )


def _example(raw: Any, index: int, source: str, labelled: bool) -> Example:
    where = f"{source}: example {index}"
    if not isinstance(raw, dict):
        raise InputError(f"{where} is not an object with 'id', 'label' and 'facts'")
    ident = raw.get("id")
    if not isinstance(ident, str) or not ident:
        raise InputError(f"{where} has no 'id' string")
    where = f"{source}: example {ident}"
    label = raw.get("label")
    if label is None:
        if labelled:
            raise InputError(f"{where} has no label")
        label = 0
    if isinstance(label, bool) or label not in (0, 1):
        raise InputError(f"{where}: label must be 0 or 1, not {label!r}")
    facts = raw.get("facts")
    if not isinstance(facts, list):
        raise InputError(f"{where}: 'facts' must be a list of [predicate, arg, ...]")
    return Example(ident, int(label), tuple(_fact(f, where) for f in facts))


def _fact(raw: Any, where: str) -> Fact:
    if not isinstance(raw, list) or not raw or not isinstance(raw[0], str) or not raw[0]:
        raise InputError(f"{where}: fact {raw!r} is not [predicate, arg, ...]")
    pred, args = raw[0], raw[1:]
    if not _NAME.fullmatch(pred):
        raise InputError(f"{where}: fact {raw!r}: the predicate {pred!r} is not a name ({_NAMES})")
    if not args:
        raise InputError(f"{where}: fact {raw!r} has no arguments")
    for a in args:
        if isinstance(a, str):
            if not _NAME.fullmatch(a) and not _NUMBERLIKE.fullmatch(a):
                raise InputError(f"{where}: fact {raw!r}: {a!r} is not a name ({_NAMES})")
        elif not finite_number(a):
            raise InputError(f"{where}: fact {raw!r}: {a!r} is not a name or a finite number")
    return pred, tuple(args)


def _show(pred: str, args: Sequence[Value]) -> str:
    return f"{pred}({','.join(str(a) for a in args)})"
