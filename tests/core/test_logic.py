import pytest

from toolwise.core.logic import (
    EMPTY,
    Atom,
    Comparison,
    CompOp,
    Const,
    Func,
    Literal,
    Substitution,
    Var,
    match,
    substitute,
    substitute_atom,
    unify,
)
from toolwise.core.state import AbstractState
from toolwise.core.syntax import parse_atom, parse_conditions

X, Y, S, T = Var("X"), Var("Y"), Var("S"), Var("T")


def atom(text: str) -> Atom:
    return parse_atom(text)


def test_unify_binds_variables_on_both_sides():
    theta = unify(Atom("in", (X, Const("tube1"))), Atom("in", (Const("reward"), Y)))
    assert theta is not None
    assert theta.walk(X) == Const("reward")
    assert theta.walk(Y) == Const("tube1")


def test_unify_fails_on_constant_clash_and_arity():
    assert unify(atom("in(reward,tube1)"), atom("in(reward,tube2)")) is None
    assert unify(atom("in(reward,tube1)"), atom("in(reward)")) is None
    assert unify(atom("in(X,X)"), atom("in(a,b)")) is None


def test_unify_follows_variable_chains():
    theta = unify(Atom("p", (X, Y)), Atom("p", (Y, Const("a"))))
    assert theta is not None
    assert theta.walk(X) == Const("a")


def test_substitution_is_persistent():
    one = EMPTY.bind(X, Const("a"))
    two = one.bind(Y, Const("b"))
    assert Y not in one and len(two) == 2
    assert one == Substitution({X: Const("a")})
    assert hash(one) == hash(Substitution({X: Const("a")}))


def test_match_joins_and_tests_negation_and_comparisons():
    state = AbstractState(
        [atom("stick(s1)"), atom("stick(s2)"), atom("tube(t1)"), atom("in(s2,t1)")],
        {
            Func("length", (Const("s1"),)): 0.3,
            Func("length", (Const("s2"),)): 0.7,
            Func("length", (Const("t1"),)): 0.5,
        },
    )
    conds = parse_conditions("stick(S), tube(T), length(S) > length(T)")
    found = [theta.walk(S) for theta in match(conds, state)]
    assert found == [Const("s2")]
    free = parse_conditions("stick(S), not in(S,T)")
    assert [theta.walk(S) for theta in match(free, state)] == [Const("s1")]


def test_comparison_with_unknown_value_is_false():
    state = AbstractState([atom("stick(s1)")])
    assert list(match(parse_conditions("stick(S), length(S) > 0.1"), state)) == []


def test_compop_negation_and_flip():
    for op in CompOp:
        assert op.negated().negated() is op
        for a, b in [(1, 2), (2, 1), (2, 2)]:
            assert op.holds(a, b) != op.negated().holds(a, b)
            assert op.holds(a, b) == op.flipped().holds(b, a)


def test_state_is_immutable_value():
    s = AbstractState([atom("p(a)")])
    t = s.with_atoms(add=[atom("q(a)")], delete=[atom("p(a)")])
    assert atom("p(a)") in s and atom("p(a)") not in t and atom("q(a)") in t
    assert AbstractState([atom("p(a)")]) == s and hash(AbstractState([atom("p(a)")])) == hash(s)


def test_substitute_atom_and_literal_text():
    lit = Literal(substitute_atom(Atom("in", (X, T)), {X: Const("reward")}), positive=False)
    assert str(lit) == "not in(reward,T)"
    assert str(Comparison(CompOp.GT, Var("Ls"), Var("Lt"))) == "Ls > Lt"


def test_a_margin_shifts_the_right_side():
    state = AbstractState(
        [atom("stick(s1)"), atom("stick(s2)"), atom("tube(t1)")],
        {
            Func("length", (Const("s1"),)): 0.55,
            Func("length", (Const("s2"),)): 0.7,
            Func("length", (Const("t1"),)): 0.5,
        },
    )
    longer = parse_conditions("stick(S), tube(T), length(S) > length(T) + 0.1")
    assert [theta.walk(S) for theta in match(longer, state)] == [Const("s2")]
    slack = parse_conditions("stick(S), tube(T), length(S) > length(T) - 0.1")
    assert len(list(match(slack, state))) == 2


def test_a_margin_is_a_finite_number_and_never_shifts_a_symbol():
    with pytest.raises(ValueError):
        Comparison(CompOp.GT, X, Y, float("inf"))
    with pytest.raises(TypeError):
        Comparison(CompOp.GT, X, Y, True)  # type: ignore[arg-type]
    assert not Comparison(CompOp.EQ, X, Y, 0.1).holds_between("red", "red")
    assert Comparison(CompOp.EQ, X, Y).holds_between("red", "red")


def test_a_factor_scales_the_right_side_before_the_margin_and_is_positive():
    twice = Comparison(CompOp.GT, X, Y, 0.29, 2)
    # 2 * 0.07 + 0.29 is 0.43 in decimal, so a tray 0.43 long is not longer.
    assert twice.holds_between(0.4301, 0.07) and not twice.holds_between(0.43, 0.07)
    assert not twice.holds_between(0.43, "red")
    assert substitute(twice, {X: Const("a")}).factor == 2
    for bad in (0, -1, float("nan")):
        with pytest.raises(ValueError):
            Comparison(CompOp.GT, X, Y, 0.0, bad)


def test_renamed_replaces_a_constant_wherever_it_is_an_argument():
    from toolwise.core.logic import renamed
    from toolwise.core.syntax import parse_literal

    effects = (parse_literal("at(tray3,room2)"), parse_literal("not holding(robot,tray3)"))
    out = renamed(effects, "tray3", "tray1")
    assert [str(e) for e in out] == ["at(tray1,room2)", "not holding(robot,tray1)"]
    assert renamed(effects, "tray9", "tray1") == effects
