import pytest
from hypothesis import given
from hypothesis import strategies as st

from toolwise.core.errors import ParseError
from toolwise.core.logic import Atom, Clause, Comparison, CompOp, Const, Func, Literal, Var
from toolwise.core.syntax import (
    format_value,
    parse_atom,
    parse_clause,
    parse_condition,
    parse_conditions,
    parse_ground_atom,
    parse_term,
)


def test_the_papers_examples_read_and_print_the_same():
    for text in [
        "holding(robot,stick1)",
        "not in(reward,tube1)",
        "Ls > Lt",
        "length(S) > length(T)",
        "width(S) < 0.2",
        "push-from-tube(p,s2,t1)",
        "free",
    ]:
        assert str(parse_condition(text)) == text


def test_clause_round_trip():
    text = (
        "useful(E) :- stick(E,S), tube(E,T), length(S,Ls), length(T,Lt), Ls > Lt, "
        "width(S,Ws), width(T,Wt), Ws < Wt"
    )
    clause = parse_clause(text)
    assert isinstance(clause, Clause) and len(clause.body) == 8
    assert str(clause) == text
    assert parse_clause(text + ".") == clause


def test_variables_are_capitalised_constants_are_not():
    a = parse_atom("in(X,tube1)")
    assert a.args == (Var("X"), Const("tube1"))
    assert parse_term("_Y") == Var("_Y")


def test_numbers_keep_their_type():
    assert parse_term("3") == Const(3)
    assert isinstance(parse_term("3.0"), Const) and parse_term("3.0").value == 3.0
    assert isinstance(parse_term("3.0").value, float)
    assert parse_term("-1e-3") == Const(-0.001)


def test_odd_strings_are_quoted():
    assert format_value("Red box") == '"Red box"'
    assert format_value("not") == '"not"'
    assert format_value("7") == '"7"'
    assert parse_term('"Red box"') == Const("Red box")


names = st.from_regex(r"[a-z][a-z0-9_]{0,6}(-[a-z0-9]{1,3})?", fullmatch=True).filter(
    lambda s: s != "not"
)
values = st.one_of(
    st.integers(min_value=-(10**12), max_value=10**12),
    st.floats(allow_nan=False, allow_infinity=False),
    st.text(max_size=12),
    names,
)


@given(values)
def test_every_value_round_trips_exactly(value):
    back = parse_term(format_value(value))
    assert isinstance(back, Const)
    assert back.value == value and type(back.value) is type(value)


variables = st.from_regex(r"[A-Z][a-z0-9]{0,4}", fullmatch=True).map(Var)
terms = st.one_of(variables, values.map(Const))


@given(names, st.lists(terms, max_size=4), st.booleans())
def test_every_literal_round_trips(pred, args, positive):
    lit = Literal(Atom(pred, tuple(args)), positive)
    assert parse_condition(str(lit)) == lit


@given(st.sampled_from(list(CompOp)), names, variables, st.floats(-5, 5))
def test_every_comparison_round_trips(op, fname, var, number):
    comp = Comparison(op, Func(fname, (var,)), Const(number))
    assert parse_condition(str(comp)) == comp


@given(
    st.sampled_from([CompOp.GT, CompOp.LT, CompOp.GE, CompOp.LE]),
    names,
    variables,
    variables,
    st.floats(-5, 5),
    st.one_of(st.just(1), st.integers(2, 9), st.floats(0.01, 9)),
)
def test_every_comparison_with_a_margin_and_a_factor_round_trips(
    op, fname, left, right, margin, factor
):
    comp = Comparison(op, Func(fname, (left,)), Func(fname, (right,)), margin, factor)
    assert parse_condition(str(comp)) == comp


def test_a_factor_is_written_before_the_right_side():
    comp = parse_condition("length(T) > 2*largest_size(B,B2)+0.29")
    assert (comp.factor, comp.offset) == (2, 0.29)
    assert str(comp) == "length(T) > 2 * largest_size(B,B2) + 0.29"
    assert parse_condition("Ls > Lt").factor == 1


def test_margins_are_written_with_their_sign():
    assert str(parse_condition("Ls > Lt+0.1")) == "Ls > Lt + 0.1"
    assert str(parse_condition("Ws < Wt -0.02")) == "Ws < Wt - 0.02"
    assert parse_condition("Ws < Wt - 0.02").offset == -0.02
    assert parse_condition("Ls > Lt").offset == 0.0


@pytest.mark.parametrize(
    "bad",
    [
        "in(reward,",
        "in(reward tube1)",
        "not",
        "in(a,b))",
        "3 >",
        "in(a,b) extra",
        "#",
        "Ls >> Lt",
        "Ls > Lt +",
        "Ls > Lt + Wt",
        "Ls + 0.1 > Lt",
        "2 * Ls > Lt",
        "Ls > 0 * Lt",
        "Ls > Lt * 2",
    ],
)
def test_malformed_text_is_a_parse_error_naming_the_column(bad):
    with pytest.raises(ParseError, match="column"):
        parse_conditions(bad)


def test_parse_error_names_source_and_line():
    with pytest.raises(ParseError) as info:
        parse_atom("in(,)", source="trace.json", line=7)
    assert str(info.value).startswith("trace.json:7:")
    assert info.value.info["line"] == 7


def test_ground_atom_rejects_variables():
    with pytest.raises(ParseError, match="ground"):
        parse_ground_atom("in(X,tube1)")
