"""Frozen value classes behave as frozen slotted dataclasses do, and cost less to define."""

import copy
import pickle

import pytest

from toolwise.core.logic import Atom, Const
from toolwise.core.values import FrozenError, frozen, frozen_hashed, replace


@frozen
class Pair:
    """Two fields, one with a default."""

    left: str
    right: tuple[int, ...] = ()

    def __post_init__(self) -> None:
        if not isinstance(self.left, str):
            raise TypeError("left is a string")


@frozen_hashed
class Hashed:
    name: str
    size: int = 0


def test_fields_defaults_equality_hash_and_repr():
    a, b = Pair("x"), Pair("x", ())
    assert a == b and hash(a) == hash(b) and a != Pair("x", (1,))
    assert a != ("x", ())  # a value equals only values of its own class
    assert repr(a) == "Pair(left='x', right=())"
    assert Pair.__doc__ == "Two fields, one with a default."
    assert Pair.__slots__ == ("left", "right") and not hasattr(a, "__dict__")
    assert Pair(right=(2,), left="y").right == (2,)
    match a:
        case Pair(left, right):
            assert (left, right) == ("x", ())


def test_assignment_is_refused_and_post_init_runs():
    a = Pair("x")
    with pytest.raises(FrozenError):
        a.left = "y"
    with pytest.raises(AttributeError):
        del a.right
    with pytest.raises(TypeError, match="left is a string"):
        Pair(3)  # type: ignore[arg-type]


def test_pickle_copy_and_replace_keep_the_value():
    a = Pair("x", (1, 2))
    assert pickle.loads(pickle.dumps(a)) == a
    assert copy.deepcopy(a) == a and copy.copy(a) == a
    assert replace(a, right=(3,)) == Pair("x", (3,))
    with pytest.raises(TypeError, match="no field 'middle'"):
        replace(a, middle=1)


def test_a_cached_hash_is_the_fields_hash_and_survives_pickling():
    h = Hashed("box", 2)
    assert hash(h) == hash(("box", 2)) and h == Hashed("box", 2) and h != Hashed("box", 3)
    again = pickle.loads(pickle.dumps(h))
    assert again == h and hash(again) == hash(h)
    atom = Atom("in", (Const("reward"), Const("tube1")))
    assert {atom: 1}[pickle.loads(pickle.dumps(atom))] == 1


def test_what_a_value_class_cannot_be_is_refused():
    with pytest.raises(TypeError, match="without a default after one with"):

        @frozen
        class Bad:
            a: int = 0
            b: int

    with pytest.raises(TypeError, match="no base class"):

        @frozen
        class Derived(Pair):  # type: ignore[misc]
            c: int
