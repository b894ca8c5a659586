"""Binding constraints of a partial plan: codesignation, separation, comparisons.

Variables and object constants fall into codesignation classes (union-find).
Every class has a finite domain, the objects it may still stand for: a
constant's class is ``{c}``; a variable's starts as the objects of its type.
A class whose domain has one object is bound.

Separation constraints are disjunctions "not all of these pairs codesignate",
which is what both separating a threat and keeping a negative goal apart from
an initial fact need. Comparisons between static attributes
(``length(S) > length(T)``) are checked as soon as their variables are bound
and, when one class is still open, used to filter its domain (forward
checking), so a learned precondition picks its tool early in the search.

Values are persistent: every change returns a new :class:`Bindings`.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping

from toolwise.core.logic import Atom, Comparison, Const, Func, Term, Var

Key = Var | Const


class Bindings:
    """A persistent set of binding constraints over variables and objects."""

    __slots__ = ("_parent", "_domain", "_separations", "_comparisons", "_values")

    def __init__(self, values: Mapping[Func, int | float]) -> None:
        self._parent: dict[Key, Key] = {}
        self._domain: dict[Key, frozenset[str]] = {}
        self._separations: tuple[tuple[tuple[Key, Key], ...], ...] = ()
        self._comparisons: tuple[Comparison, ...] = ()
        self._values = values

    def _copy(self) -> Bindings:
        new = Bindings.__new__(Bindings)
        new._parent = dict(self._parent)
        new._domain = dict(self._domain)
        new._separations = self._separations
        new._comparisons = self._comparisons
        new._values = self._values
        return new

    # -- queries -----------------------------------------------------------

    def find(self, key: Key) -> Key:
        """Return the representative of ``key``'s class."""
        parent = self._parent
        while key in parent:
            key = parent[key]
        return key

    def domain(self, key: Key) -> frozenset[str]:
        """Return the objects ``key`` may still stand for."""
        root = self.find(key)
        if root in self._domain:
            return self._domain[root]
        if isinstance(root, Const):
            return frozenset((str(root.value),))
        raise KeyError(f"variable {root} has no declared domain")

    def value(self, key: Key) -> Const | None:
        """Return the object ``key`` is bound to, or ``None`` while it is open."""
        dom = self.domain(key)
        if len(dom) == 1:
            return Const(next(iter(dom)))
        return None

    def same(self, a: Key, b: Key) -> bool:
        """Return whether ``a`` and ``b`` necessarily stand for the same object."""
        if self.find(a) == self.find(b):
            return True
        da, db = self.domain(a), self.domain(b)
        return len(da) == 1 and da == db

    def may_unify(self, a: Atom, b: Atom) -> bool:
        """Return whether ``a`` and ``b`` could be made equal."""
        return self.unify_atoms(a, b) is not None

    def necessarily_equal(self, a: Atom, b: Atom) -> bool:
        return (
            a.predicate == b.predicate
            and len(a.args) == len(b.args)
            and all(self.same(x, y) for x, y in zip(a.args, b.args, strict=True))
        )

    def open_keys(self, keys: Iterable[Key]) -> list[Key]:
        """Return the representatives among ``keys`` that are not yet bound, sorted."""
        roots = {self.find(k) for k in keys}
        return sorted((r for r in roots if len(self.domain(r)) > 1), key=str)

    # -- changes -----------------------------------------------------------

    def declare(self, var: Var, objects: Iterable[str]) -> Bindings | None:
        """Return bindings where ``var`` ranges over ``objects``."""
        new = self._copy()
        new._domain[var] = frozenset(objects)
        return new if new._domain[var] else None

    def unify(self, a: Key, b: Key) -> Bindings | None:
        """Return bindings where ``a`` and ``b`` codesignate, or ``None``."""
        ra, rb = self.find(a), self.find(b)
        if ra == rb:
            return self
        dom = self.domain(ra) & self.domain(rb)
        if not dom:
            return None
        new = self._copy()
        # Keep a constant as the representative so that ``find`` shows it.
        if isinstance(ra, Const):
            ra, rb = rb, ra
        new._parent[ra] = rb
        new._domain.pop(ra, None)
        new._domain[rb] = dom
        return new._propagate()

    def unify_atoms(self, a: Atom, b: Atom) -> Bindings | None:
        """Return bindings that make ``a`` and ``b`` equal, or ``None``."""
        if a.predicate != b.predicate or len(a.args) != len(b.args):
            return None
        out: Bindings | None = self
        for x, y in zip(a.args, b.args, strict=True):
            assert out is not None
            out = out.unify(x, y)
            if out is None:
                return None
        return out

    def separate(self, pairs: Iterable[tuple[Key, Key]]) -> Bindings | None:
        """Return bindings where not every pair codesignates, or ``None`` if they must."""
        pairs = tuple(pairs)
        if any(self._apart(x, y) for x, y in pairs):
            return self
        if all(self.same(x, y) for x, y in pairs):
            return None
        new = self._copy()
        new._separations = self._separations + (pairs,)
        return new._propagate()

    def separate_atoms(self, a: Atom, b: Atom) -> Bindings | None:
        """Return bindings under which ``a`` and ``b`` can never be equal."""
        if a.predicate != b.predicate or len(a.args) != len(b.args):
            return self
        return self.separate(zip(a.args, b.args, strict=True))

    def compare(self, comparison: Comparison) -> Bindings | None:
        """Return bindings that also require ``comparison``, or ``None`` if it fails."""
        new = self._copy()
        new._comparisons = self._comparisons + (comparison,)
        return new._propagate()

    def _apart(self, x: Key, y: Key) -> bool:
        return not (self.domain(x) & self.domain(y))

    def _restrict(self, key: Key, allowed: frozenset[str]) -> bool:
        """Narrow ``key``'s domain in place; return whether it changed."""
        root = self.find(key)
        dom = self.domain(root)
        narrowed = dom & allowed
        if narrowed == dom:
            return False
        self._domain[root] = narrowed
        return True

    def _propagate(self) -> Bindings | None:
        """Filter domains by separations and comparisons until nothing changes."""
        changed = True
        while changed:
            changed = False
            for pairs in self._separations:
                if any(self._apart(x, y) for x, y in pairs):
                    continue
                undecided = [(x, y) for x, y in pairs if not self.same(x, y)]
                if not undecided:
                    return None
                if len(undecided) == 1:
                    x, y = undecided[0]
                    for a, b in ((x, y), (y, x)):
                        bound = self.value(a)
                        if bound is not None and self._restrict(
                            b, self.domain(b) - {str(bound.value)}
                        ):
                            changed = True
                            if not self.domain(b):
                                return None
            for comp in self._comparisons:
                keys = self.open_keys(_comparison_keys(comp))
                if not keys:
                    if not self._holds(comp, {}):
                        return None
                elif len(keys) == 1:
                    key = keys[0]
                    allowed = frozenset(
                        obj for obj in self.domain(key) if self._holds(comp, {key: obj})
                    )
                    if self._restrict(key, allowed):
                        changed = True
                        if not allowed:
                            return None
        return self

    def _holds(self, comp: Comparison, extra: Mapping[Key, str]) -> bool:
        left = self._evaluate(comp.left, extra)
        right = self._evaluate(comp.right, extra)
        if left is None or right is None:
            return False
        return comp.holds_between(left, right)

    def _evaluate(self, term: Term, extra: Mapping[Key, str]) -> int | float | str | None:
        if isinstance(term, Func):
            args = []
            for a in term.args:
                root = self.find(a)
                obj = extra.get(root)
                if obj is None:
                    bound = self.value(root)
                    if bound is None:
                        return None
                    obj = str(bound.value)
                args.append(Const(obj))
            return self._values.get(Func(term.name, tuple(args)))
        if isinstance(term, Const):
            return term.value
        root = self.find(term)
        obj = extra.get(root)
        if obj is not None:
            return obj
        bound = self.value(root)
        return None if bound is None else bound.value

    # -- final grounding ---------------------------------------------------

    def groundings(self, keys: Iterable[Key]) -> Iterator[Bindings]:
        """Yield every way to bind all of ``keys`` consistently, in sorted order."""
        open_keys = self.open_keys(keys)
        if not open_keys:
            yield self
            return
        first = open_keys[0]
        for obj in sorted(self.domain(first)):
            narrowed = self._copy()
            narrowed._domain[narrowed.find(first)] = frozenset((obj,))
            checked = narrowed._propagate()
            if checked is not None:
                yield from checked.groundings(keys)


def _comparison_keys(comp: Comparison) -> list[Key]:
    out: list[Key] = []
    for term in (comp.left, comp.right):
        if isinstance(term, Func):
            out.extend(a for a in term.args if isinstance(a, Var))
        elif isinstance(term, Var):
            out.append(term)
    return out
