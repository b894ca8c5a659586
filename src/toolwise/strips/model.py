"""STRIPS action models: the robot's knowledge of what its behaviours do.

An :class:`ActionModel` has typed parameters, a precondition of literals and
comparisons, and add and delete lists. Two readings go beyond plain STRIPS,
because the paper's own models need them:

* A negated precondition literal whose variables are not all parameters
  means "for no value". ``pickup(O)`` with ``not in(O,T)`` is applicable only
  when ``O`` is in no tube at all. Those variables are listed, with their
  types, in ``quantified``; in PDDL the literal reads
  ``(not (exists (?t - tube) (in ?o ?t)))``.
* Comparisons between static numeric attributes, such as
  ``length(S) > length(T)``, are allowed in the precondition; the learned
  tool actions need exactly these.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from toolwise.core.errors import DomainError
from toolwise.core.logic import (
    Atom,
    Comparison,
    Condition,
    Const,
    Literal,
    Substitution,
    Var,
    comparison_holds,
    match_atom,
    substitute,
    substitute_atom,
)
from toolwise.core.state import AbstractState
from toolwise.core.values import frozen

OBJECT = "object"
# A type under object that the writer puts every other type under, where an
# argument of any type must be typed (see strips/pddl_write.py); read as object.
ROOT = "object_"


@frozen
class Parameter:
    """A typed variable of an action: ``Stick - stick``."""

    var: Var
    type: str = OBJECT

    def __str__(self) -> str:
        return self.var.name if self.type == OBJECT else f"{self.var.name} - {self.type}"


@frozen
class ActionModel:
    """A lifted STRIPS action with negation-as-"for no value" and comparisons.

    Attributes:
        name: the action's name, as the executor knows the behaviour.
        parameters: the typed variables the action is applied to.
        precondition: literals and comparisons that must hold before it runs.
        add: atoms made true.
        delete: atoms made false (removed before ``add`` is applied).
        quantified: the typed "for no value" variables of negated literals.
    """

    name: str
    parameters: tuple[Parameter, ...]
    precondition: tuple[Condition, ...] = ()
    add: tuple[Atom, ...] = ()
    delete: tuple[Atom, ...] = ()
    quantified: tuple[Parameter, ...] = ()

    def __post_init__(self) -> None:
        params = [p.var for p in self.parameters]
        if len(set(params)) != len(params):
            raise DomainError(f"action {self.name}: a parameter is listed twice")
        allowed = set(params)
        quantified = {p.var for p in self.quantified}
        if allowed & quantified:
            raise DomainError(f"action {self.name}: a parameter is also quantified")
        used_in_negatives: set[Var] = set()
        for cond in self.precondition:
            free = cond.variables() - allowed
            if isinstance(cond, Literal) and not cond.positive:
                used_in_negatives |= free
                missing = free - quantified
            else:
                missing = free
            if missing:
                names = ", ".join(sorted(v.name for v in missing))
                raise DomainError(
                    f"action {self.name}: variable {names} in precondition {cond} "
                    "is not a parameter"
                )
        for atom in self.add + self.delete:
            free = atom.variables() - allowed
            if free:
                names = ", ".join(sorted(v.name for v in free))
                raise DomainError(
                    f"action {self.name}: variable {names} in effect {atom} is not a parameter"
                )
        unused = quantified - used_in_negatives
        if unused:
            names = ", ".join(sorted(v.name for v in unused))
            raise DomainError(f"action {self.name}: quantified variable {names} is never used")

    @property
    def variables(self) -> tuple[Var, ...]:
        return tuple(p.var for p in self.parameters)

    def parameter_type(self, var: Var) -> str:
        """Return the declared type of a parameter or quantified variable."""
        for p in self.parameters + self.quantified:
            if p.var == var:
                return p.type
        raise KeyError(var)

    def binding(self, args: Sequence[str | int | float]) -> Substitution:
        """Return the substitution that applies this action to ``args``."""
        if len(args) != len(self.parameters):
            raise DomainError(
                f"action {self.name} takes {len(self.parameters)} arguments, got {len(args)}"
            )
        return Substitution({p.var: Const(a) for p, a in zip(self.parameters, args, strict=True)})

    def applicable(
        self,
        state: AbstractState,
        theta: Mapping[Var, Var | Const],
        objects_of_type: Mapping[str, Sequence[str]] | None = None,
    ) -> bool:
        """Return whether the action, bound by ``theta``, may run in ``state``.

        "For no value" literals range over the objects of their declared type
        when ``objects_of_type`` is given, and over every object otherwise.
        """
        for cond in self.precondition:
            if isinstance(cond, Comparison):
                ground = substitute(cond, theta)
                assert isinstance(ground, Comparison)
                if ground.variables() or not comparison_holds(ground, state):
                    return False
            elif cond.positive:
                if substitute_atom(cond.atom, theta) not in state:
                    return False
            elif self._some_instance_holds(cond.atom, state, theta, objects_of_type):
                return False
        return True

    def _some_instance_holds(
        self,
        atom: Atom,
        state: AbstractState,
        theta: Mapping[Var, Var | Const],
        objects_of_type: Mapping[str, Sequence[str]] | None,
    ) -> bool:
        pattern = substitute_atom(atom, theta)
        if pattern.is_ground:
            return pattern in state
        for fact in state.atoms_of(pattern.predicate):
            found = match_atom(pattern, fact)
            if found is None:
                continue
            if objects_of_type is None or all(
                str(_value(found[v])) in objects_of_type.get(self.parameter_type(v), ())
                for v in pattern.variables()
            ):
                return True
        return False

    def apply(self, state: AbstractState, theta: Mapping[Var, Var | Const]) -> AbstractState:
        """Return the state after the action: delete list removed, then add list added."""
        return state.with_atoms(
            add=[substitute_atom(a, theta) for a in self.add],
            delete=[substitute_atom(a, theta) for a in self.delete],
        )

    def rename(self, suffix: str) -> ActionModel:
        """Return a copy whose variables all carry ``suffix``, apart from any other copy."""
        theta = {v: Var(v.name + suffix) for v in self.variables}
        theta.update({p.var: Var(p.var.name + suffix) for p in self.quantified})
        return ActionModel(
            self.name,
            tuple(Parameter(theta[p.var], p.type) for p in self.parameters),
            tuple(substitute(c, theta) for c in self.precondition),
            tuple(substitute_atom(a, theta) for a in self.add),
            tuple(substitute_atom(a, theta) for a in self.delete),
            tuple(Parameter(theta[p.var], p.type) for p in self.quantified),
        )

    def signature(self) -> str:
        """Return ``name(P1 - type, ...)``, the way the action is declared."""
        return f"{self.name}({', '.join(str(p) for p in self.parameters)})"

    def describe(self) -> str:
        """Return the model in the paper's PRE/ADD/DEL layout, in the text syntax."""
        return "\n".join(
            [
                f"{self.signature()}:",
                f"  PRE: {', '.join(str(c) for c in self.precondition)}",
                f"  ADD: {', '.join(str(a) for a in self.add)}",
                f"  DEL: {', '.join(str(a) for a in self.delete)}",
            ]
        )


@frozen
class GroundAction:
    """An action applied to objects, with "for no value" literals expanded.

    Comparisons are decided at grounding time, since they involve static
    attributes only, so a ground action carries atoms alone.
    """

    name: str
    args: tuple[str | int | float, ...]
    positive: frozenset[Atom]
    negative: frozenset[Atom]
    add: frozenset[Atom]
    delete: frozenset[Atom]

    def applicable(self, state: AbstractState) -> bool:
        """Return whether every positive atom holds and no negative one does."""
        atoms = state.atoms
        return self.positive <= atoms and not (self.negative & atoms)

    def apply(self, state: AbstractState) -> AbstractState:
        """Return the successor state (delete, then add)."""
        return state.with_atoms(add=self.add, delete=self.delete)

    def __str__(self) -> str:
        if not self.args:
            return self.name
        return f"{self.name}({','.join(str(Const(a)) for a in self.args)})"


def _value(term: Var | Const) -> object:
    return term.value if isinstance(term, Const) else term
