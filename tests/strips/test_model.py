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
