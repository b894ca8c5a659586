"""A partial-order causal-link planner over lifted actions (Penberthy & Weld 1992).

The loop reads like the paper's POP procedure::

    plan <- the null plan (start, finish; the goal is open)
    repeat:
        if plan has no flaws:           bind what is left and return it
        flaw <- a certain threat, else the open condition with fewest
                resolvers, else a possible threat
        for each resolver of flaw:      demote, promote or separate a threat;
                                        support an open condition from an
                                        existing step or a new one
            add the refined plan to the queue

The queue is best first on (steps + the h_add cost of the open conditions,
see :mod:`.heuristic`), ties broken first-in first-out, so the search is
deterministic; a plan with an open condition the relaxation cannot reach is
dropped. Negative conditions are read under
the closed world: the start supports ``not p`` as long as ``p`` is kept apart
from every initial fact. "For no value" literals are expanded over the
objects of their type when the step is added. Comparisons between static
attributes are binding constraints (see :mod:`.bindings`).

Before searching, a delete-relaxed reachability test proves most unsolvable
tasks unsolvable at once and says why (:mod:`toolwise.planning.diagnose`).
"""

from __future__ import annotations

import heapq
import time
from collections.abc import Iterator

from toolwise.core.errors import PlanningFailure, PlanningTimeout
from toolwise.core.logic import Atom, Comparison, CompOp, Const, Func, Literal, Var, substitute_atom
from toolwise.planning.base import Budget, Plan, transitive_reduction
from toolwise.planning.pop.bindings import Bindings
from toolwise.planning.pop.heuristic import INFINITY, AdditiveCosts
from toolwise.planning.pop.plan import FINISH, START, Link, OpenCondition, PartialPlan, Threat
from toolwise.strips.domain import Problem
from toolwise.strips.grounding import ground_action
from toolwise.strips.model import ActionModel, GroundAction


class PartialOrderPlanner:
    """The paper's planner: lifted partial-order planning with causal links."""

    name = "pop"

    def solve(self, problem: Problem, budget: Budget) -> Plan:
        from toolwise.planning.diagnose import explain_unreachable

        started = time.perf_counter()
        reason = explain_unreachable(problem)
        if reason is not None:
            raise PlanningFailure(f"no plan: {reason}", reason=reason)
        pop = _POP(problem)
        partial, bindings, nodes = pop.search(budget, started)
        steps, ordering = pop.linearise(partial, bindings)
        return Plan(steps, ordering, self.name, nodes, time.perf_counter() - started)


class _POP:
    def __init__(self, problem: Problem) -> None:
        self.problem = problem
        self.typed = problem.objects_of_type()
        self.costs = AdditiveCosts(problem)
        self.init_by_pred: dict[str, list[Atom]] = {}
        for atom in sorted(problem.init.atoms, key=str):
            self.init_by_pred.setdefault(atom.predicate, []).append(atom)

    # -- the loop ----------------------------------------------------------

    def search(self, budget: Budget, started: float) -> tuple[PartialPlan, Bindings, int]:
        root = self.null_plan()
        queue: list[tuple[float, int, PartialPlan]] = [(self.rank(root), 0, root)]
        counter = 1
        nodes = 0
        deadline = started + budget.time_s
        while queue:
            _, _, plan = heapq.heappop(queue)
            nodes += 1
            if nodes > budget.max_nodes:
                raise PlanningTimeout(f"node budget of {budget.max_nodes} exhausted", nodes=nodes)
            if nodes & 63 == 0 and time.perf_counter() > deadline:
                raise PlanningTimeout(f"time budget of {budget.time_s:g} s exhausted", nodes=nodes)
            threat = self.first_threat(plan, definite=True)
            if threat is None and not plan.agenda:
                threat = self.first_threat(plan, definite=False)
            if threat is not None:
                children = list(self.resolve_threat(plan, threat))
            elif plan.agenda:
                children = self.support_cheapest(plan)
            else:
                bound = self.bind_all(plan)
                if bound is not None:
                    return plan, bound, nodes
                continue
            for child in children:
                rank = self.rank(child)
                if rank < INFINITY:
                    heapq.heappush(queue, (rank, counter, child))
                    counter += 1
        raise PlanningFailure(
            f"no plan: every partial plan was refined to a dead end ({nodes} nodes)",
            reason="the partial-order search space is exhausted",
        )

    def null_plan(self) -> PartialPlan:
        start = ActionModel("start", (), (), tuple(sorted(self.problem.init.atoms, key=str)))
        goal_literals = tuple(c for c in self.problem.goal if isinstance(c, Literal))
        finish = ActionModel("finish", (), goal_literals)
        agenda = tuple(OpenCondition(lit, FINISH) for lit in goal_literals)
        return PartialPlan(
            (start, finish), frozenset(), (), agenda, Bindings(self.problem.init.values)
        )

    def rank(self, plan: PartialPlan) -> float:
        """Return steps so far plus the estimated steps still needed."""
        estimate = 0.0
        for cond in plan.agenda:
            estimate += self.costs.cost(cond.literal, plan.bindings)
            if estimate == INFINITY:
                break
        return len(plan.steps) - 2 + 2 * estimate

    # -- threats -----------------------------------------------------------

    def first_threat(self, plan: PartialPlan, *, definite: bool) -> Threat | None:
        """Return a step that would undo a causal link if it came in between.

        With ``definite``, only threats whose effect is necessarily the linked
        literal; the others may vanish as variables are bound, so they wait
        until no open condition is left.
        """
        for link in plan.links:
            for step in plan.action_steps():
                if step in (link.producer, link.consumer):
                    continue
                if not (
                    plan.can_order(link.producer, step) and plan.can_order(step, link.consumer)
                ):
                    continue
                model = plan.steps[step]
                undoing = model.delete if link.literal.positive else model.add
                for effect in undoing:
                    if definite:
                        found = plan.bindings.necessarily_equal(effect, link.literal.atom)
                    else:
                        found = plan.bindings.may_unify(effect, link.literal.atom)
                    if found:
                        return Threat(link, step, effect)
        return None

    def resolve_threat(self, plan: PartialPlan, threat: Threat) -> Iterator[PartialPlan]:
        link = threat.link
        if link.producer != START:
            demoted = plan.order(threat.step, link.producer)
            if demoted is not None:
                yield demoted
        if link.consumer != FINISH:
            promoted = plan.order(link.consumer, threat.step)
            if promoted is not None:
                yield promoted
        separated = plan.bindings.separate_atoms(threat.effect, link.literal.atom)
        if separated is not None and separated is not plan.bindings:
            yield plan.with_bindings(separated)

    # -- open conditions ---------------------------------------------------

    def support_cheapest(self, plan: PartialPlan) -> list[PartialPlan]:
        best: list[PartialPlan] | None = None
        for i, cond in enumerate(plan.agenda):
            rest = plan.agenda[:i] + plan.agenda[i + 1 :]
            options = list(self.supports(plan, cond, rest))
            if best is None or len(options) < len(best):
                best = options
            if len(best) <= 1:
                break
        return best or []

    def supports(
        self, plan: PartialPlan, cond: OpenCondition, rest: tuple[OpenCondition, ...]
    ) -> Iterator[PartialPlan]:
        """Yield every refinement that gives ``cond`` a causal link."""
        lit, consumer = cond.literal, cond.consumer
        if not lit.positive:
            closed = self.closed_world(plan.bindings, lit.atom)
            if closed is not None:
                yield self.link(plan, START, lit, consumer, closed, rest)
        for step in [START, *plan.action_steps()]:
            if step == consumer or not plan.can_order(step, consumer):
                continue
            if step == START and not lit.positive:
                continue
            effects = plan.steps[step].add if lit.positive else plan.steps[step].delete
            for effect in effects:
                unified = plan.bindings.unify_atoms(effect, lit.atom)
                if unified is not None:
                    yield self.link(plan, step, lit, consumer, unified, rest)
        for action in self.problem.domain.actions:
            effects = action.add if lit.positive else action.delete
            for k, effect in enumerate(effects):
                if effect.predicate != lit.atom.predicate:
                    continue
                added = self.add_step(plan, action)
                if added is None:
                    continue
                grown, step = added
                model = grown.steps[step]
                renamed = (model.add if lit.positive else model.delete)[k]
                unified = grown.bindings.unify_atoms(renamed, lit.atom)
                if unified is not None:
                    yield self.link(grown, step, lit, consumer, unified, rest + grown.agenda)

    def closed_world(self, bindings: Bindings, atom: Atom) -> Bindings | None:
        """Return bindings that keep ``atom`` apart from every initial fact."""
        out: Bindings | None = bindings
        for fact in self.init_by_pred.get(atom.predicate, ()):
            assert out is not None
            out = out.separate_atoms(atom, fact)
            if out is None:
                return None
        return out

    @staticmethod
    def link(
        plan: PartialPlan,
        producer: int,
        lit: Literal,
        consumer: int,
        bindings: Bindings,
        agenda: tuple[OpenCondition, ...],
    ) -> PartialPlan:
        ordered = PartialPlan(
            plan.steps, plan.before, plan.links + (Link(producer, lit, consumer),), agenda, bindings
        )
        result = ordered.order(producer, consumer)
        assert result is not None, "a support is only offered when it can be ordered"
        return result

    def add_step(self, plan: PartialPlan, action: ActionModel) -> tuple[PartialPlan, int] | None:
        """Return ``plan`` with a fresh copy of ``action`` and its preconditions open."""
        step = len(plan.steps)
        model = action.rename(f"_{step}")
        bindings: Bindings | None = plan.bindings
        for param in model.parameters:
            assert bindings is not None
            bindings = bindings.declare(param.var, self.typed.get(param.type, ()))
            if bindings is None:
                return None
        agenda: list[OpenCondition] = []
        for cond in model.precondition:
            assert bindings is not None
            if isinstance(cond, Comparison):
                bindings = self.constrain(bindings, cond)
                if bindings is None:
                    return None
                continue
            for literal in self.expand(model, cond):
                agenda.append(OpenCondition(literal, step))
        assert bindings is not None
        grown = PartialPlan(plan.steps + (model,), plan.before, plan.links, tuple(agenda), bindings)
        return grown, step

    @staticmethod
    def constrain(bindings: Bindings, comp: Comparison) -> Bindings | None:
        objects = (
            not comp.offset
            and comp.factor == 1
            and isinstance(comp.left, Var | Const)
            and isinstance(comp.right, Var | Const)
        )
        if objects and not any(
            isinstance(t, Const) and t.is_number for t in (comp.left, comp.right)
        ):
            left, right = comp.left, comp.right
            assert not isinstance(left, Func) and not isinstance(right, Func)
            if comp.op is CompOp.EQ:
                return bindings.unify(left, right)
            if comp.op is CompOp.NE:
                return bindings.separate([(left, right)])
        return bindings.compare(comp)

    def expand(self, model: ActionModel, literal: Literal) -> list[Literal]:
        """Expand the "for no value" variables of a negated literal over their types."""
        quantified = [p for p in model.quantified if p.var in literal.variables()]
        out = [literal]
        for param in quantified:
            out = [
                Literal(substitute_atom(lit.atom, {param.var: Const(obj)}), lit.positive)
                for lit in out
                for obj in self.typed.get(param.type, ())
            ]
        return out

    # -- the end -----------------------------------------------------------

    def bind_all(self, plan: PartialPlan) -> Bindings | None:
        keys = [p.var for model in plan.steps for p in model.parameters]
        for bound in plan.bindings.groundings(keys):
            return bound
        return None

    def linearise(
        self, plan: PartialPlan, bindings: Bindings
    ) -> tuple[tuple[GroundAction, ...], frozenset[tuple[int, int]]]:
        """Return the ground steps in a topological order, and their ordering."""
        ids = plan.action_steps()
        order: list[int] = []
        placed: set[int] = set()
        while len(order) < len(ids):
            ready = [
                s
                for s in ids
                if s not in placed and not any(plan.precedes(o, s) for o in ids if o not in placed)
            ]
            order.append(min(ready))
            placed.add(order[-1])
        position = {step: i for i, step in enumerate(order)}
        steps = []
        for step in order:
            model = plan.steps[step]
            args = []
            for param in model.parameters:
                value = bindings.value(param.var)
                assert value is not None, "every parameter is bound before linearising"
                args.append(value.value)
            base = self.problem.domain.action(model.name)
            steps.append(ground_action(self.problem, base, tuple(args)))
        pairs = [(position[a], position[b]) for a in ids for b in ids if plan.precedes(a, b)]
        return tuple(steps), transitive_reduction(len(order), pairs)
