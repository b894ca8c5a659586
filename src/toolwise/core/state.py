"""States of the world as the planner and the learners see them.

An :class:`AbstractState` is a set of ground atoms (closed world: what is not
in the set is false) plus the numeric attributes of objects, such as
``length(stick1) = 0.43``. Symbolic attributes (``colour(stick1,red)``) are
plain atoms. The state is immutable: transitions return new states.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping

from toolwise.core.aggregates import FUNCTIONS, MEMBER_ATTRIBUTES, function_value
from toolwise.core.logic import Atom, Const, Func

GROUP_FUNCTIONS = frozenset(FUNCTIONS.values())

_NO_ATOMS: frozenset[Atom] = frozenset()


class AbstractState:
    """An immutable set of ground atoms with numeric object attributes.

    Args:
        atoms: the ground atoms that hold; every other atom is false.
        values: numeric attribute values, keyed by ground function terms.
    """

    __slots__ = ("_atoms", "_values", "_by_pred", "_hash")

    def __init__(
        self,
        atoms: Iterable[Atom] = (),
        values: Mapping[Func, int | float] | None = None,
    ) -> None:
        self._atoms = frozenset(atoms)
        for atom in self._atoms:
            if not atom.is_ground:
                raise ValueError(f"a state holds ground atoms only, not {atom}")
        self._values: Mapping[Func, int | float] = dict(values or {})
        by_pred: dict[str, set[Atom]] = {}
        for atom in self._atoms:
            by_pred.setdefault(atom.predicate, set()).add(atom)
        self._by_pred = {k: frozenset(v) for k, v in by_pred.items()}
        self._hash: int | None = None

    @property
    def atoms(self) -> frozenset[Atom]:
        return self._atoms

    @property
    def values(self) -> Mapping[Func, int | float]:
        return self._values

    def atoms_of(self, predicate: str) -> frozenset[Atom]:
        """Return the atoms of one predicate."""
        return self._by_pred.get(predicate, _NO_ATOMS)

    def value(self, term: Func) -> int | float | None:
        """Return a numeric attribute, or ``None`` when it is not known.

        A group function (:data:`toolwise.core.aggregates.FUNCTIONS`) is
        worked out from its members' lengths and widths.
        """
        if term.name in GROUP_FUNCTIONS:
            sizes = []
            for arg in term.args:
                length, width = (self._values.get(Func(a, (arg,))) for a in MEMBER_ATTRIBUTES)
                if length is None or width is None:
                    return None
                sizes.append((float(length), float(width)))
            return function_value(term.name, sizes)
        return self._values.get(term)

    def attribute(self, name: str, obj: str) -> int | float | None:
        """Return the attribute ``name`` of object ``obj``, or ``None``."""
        return self._values.get(Func(name, (Const(obj),)))

    def with_atoms(self, add: Iterable[Atom] = (), delete: Iterable[Atom] = ()) -> AbstractState:
        """Return a new state: ``delete`` removed first, then ``add`` added."""
        atoms = (self._atoms - frozenset(delete)) | frozenset(add)
        return AbstractState(atoms, self._values)

    def __contains__(self, atom: object) -> bool:
        return atom in self._atoms

    def __iter__(self) -> Iterator[Atom]:
        return iter(self._atoms)

    def __len__(self) -> int:
        return len(self._atoms)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, AbstractState):
            return NotImplemented
        return self._atoms == other._atoms and dict(self._values) == dict(other._values)

    def __hash__(self) -> int:
        if self._hash is None:
            self._hash = hash((self._atoms, frozenset(self._values.items())))
        return self._hash

    def __repr__(self) -> str:
        shown = ", ".join(sorted(str(a) for a in self._atoms))
        return f"AbstractState({{{shown}}})"
