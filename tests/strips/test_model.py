import pytest

from toolwise.core.errors import DomainError
from toolwise.core.logic import Atom, Const, Literal, Var
from toolwise.core.state import AbstractState
from toolwise.core.syntax import parse_atom, parse_conditions
from toolwise.strips.model import ActionModel, Parameter

OBJ, T = Var("Obj"), Var("Tube")


def pickup() -> ActionModel:
    return ActionModel(
        "pickup",
        (Parameter(OBJ, "item"),),
        parse_conditions("empty(gripper), not in(Obj,Tube)"),
        (parse_atom("holding(robot,Obj)"),),
        (parse_atom("empty(gripper)"),),
        (Parameter(T, "tube"),),
    )


def test_for_no_value_blocks_an_object_in_any_tube():
    model = pickup()
    state = AbstractState([parse_atom("empty(gripper)"), parse_atom("in(reward,tube1)")])
    assert not model.applicable(state, model.binding(["reward"]))
    assert model.applicable(state, model.binding(["stick1"]))


def test_for_no_value_respects_the_quantified_type():
    model = pickup()
    state = AbstractState([parse_atom("empty(gripper)"), parse_atom("in(reward,box9)")])
    typed = {"tube": ["tube1"], "item": ["reward"]}
    assert model.applicable(state, model.binding(["reward"]), typed)
    assert not model.applicable(state, model.binding(["reward"]))


def test_apply_deletes_then_adds():
    model = pickup()
    state = AbstractState([parse_atom("empty(gripper)")])
    after = model.apply(state, model.binding(["stick1"]))
    assert after.atoms == {parse_atom("holding(robot,stick1)")}


def test_variables_out_of_scope_are_rejected():
    with pytest.raises(DomainError, match="not a parameter"):
        ActionModel("bad", (), (Literal(Atom("p", (Var("X"),))),))
    with pytest.raises(DomainError, match="effect"):
        ActionModel("bad", (), (), (Atom("p", (Var("X"),)),))
    with pytest.raises(DomainError, match="twice"):
        ActionModel("bad", (Parameter(OBJ), Parameter(OBJ)))


def test_binding_checks_arity():
    with pytest.raises(DomainError, match="takes 1"):
        pickup().binding(["a", "b"])


def test_describe_reads_like_figure_2():
    text = pickup().describe()
    assert "PRE: empty(gripper), not in(Obj,Tube)" in text
    assert "ADD: holding(robot,Obj)" in text and "DEL: empty(gripper)" in text


def test_rename_keeps_models_apart():
    renamed = pickup().rename("_3")
    assert renamed.parameters[0].var == Var("Obj_3")
    assert renamed.quantified[0].var == Var("Tube_3")
    assert renamed.add == (Atom("holding", (Const("robot"), Var("Obj_3"))),)


def _plain_enumeration(problem):
    """Every binding by type, tested as it grows: the reference the fast grounding must equal."""
    from toolwise.core.logic import Substitution
    from toolwise.strips.grounding import _ActionGrounder

    domain = problem.domain
    static = frozenset(s.name for s in domain.predicates) - domain.fluent_predicates()
    out = []
    for model in domain.actions:
        grounder = _ActionGrounder(model, problem.init, problem.objects_of_type(), static)
        out += [grounder.build(t) for t, failed in grounder._extend(Substitution(), 0, False)]
    return out


@pytest.mark.parametrize("n", [4, 5, 6])
def test_grounding_through_static_facts_equals_plain_enumeration(n):
    from toolwise.bench.ground import GRID_DOMAIN, grid_problem
    from toolwise.strips.grounding import ground
    from toolwise.strips.pddl_read import read_domain, read_problem

    problem = read_problem(grid_problem(n), read_domain(GRID_DOMAIN))
    fast = ground(problem).actions
    assert list(fast) == _plain_enumeration(problem)  # the same actions, in the same order
    assert len(fast) >= 2 * (n - 2) ** 2  # every inside cell can be stepped from


def test_grounding_keeps_static_tests_and_constants(learned):
    from tests.conftest import sticks_problem
    from toolwise.strips.grounding import ground

    problem = sticks_problem(learned, {"s1": (0.3, 0.04), "s2": (0.7, 0.05), "s3": (0.8, 0.15)})
    assert list(ground(problem).actions) == _plain_enumeration(problem)
