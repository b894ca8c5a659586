"""Frozen value classes that cost little to define: the shared vocabulary's base.

``@frozen`` makes a class what ``@dataclass(frozen=True, slots=True)`` makes it:
the annotated names are the fields, in order, with their defaults; instances
have slots, compare and hash by their fields, print as ``Name(field=...)``,
refuse assignment, run ``__post_init__`` when the class has one, and pickle.

It exists for start-up time. ``toolwise plan`` is measured against pyperplan
as a whole process (``toolwise bench plan``), and on small tasks start-up is
most of it: importing ``dataclasses`` (which imports ``inspect``) took about
10 ms here, and each slotted dataclass about 0.8 ms more to define, because it
compiles each method apart and then builds the class a second time. ``frozen``
compiles one block of source per class and builds it once. The logic terms,
the STRIPS models and the planner's own records, everything ``toolwise plan``
imports, use it; the rest of the project keeps ``dataclasses``.

Part of ``core``: it imports nothing, not even ``typing`` at run time. The
modules on the plan path do the same: they write ``TYPE_CHECKING = False``
and import ``typing``'s names under ``if TYPE_CHECKING:``. mypy takes any
name ``TYPE_CHECKING`` for true, so the annotations are checked, and at run
time ``typing`` (about 3 ms here) is never loaded.
"""

from __future__ import annotations

TYPE_CHECKING = False
if TYPE_CHECKING:
    from typing import Any, TypeVar

    from typing_extensions import dataclass_transform

    T = TypeVar("T")
else:

    def dataclass_transform(**_: object):  # the type checker's marker only
        return lambda decorator: decorator


class FrozenError(AttributeError):
    """Raised on assignment to a field of a value."""


_NO_DEFAULT = object()
_HASH = "_hash"  # the slot a value that caches its hash keeps it in


@dataclass_transform(frozen_default=True)
def frozen(cls: type[T]) -> type[T]:
    """Return ``cls`` rebuilt as a frozen, slotted value class of its annotated fields."""
    return _build(cls, cache_hash=False)


@dataclass_transform(frozen_default=True)
def frozen_hashed(cls: type[T]) -> type[T]:
    """Like :func:`frozen`, and the hash is computed once, when the value is made.

    Values of unequal hash then compare unequal at once, too. That is for the
    values hashed over and over, such as atoms, which sets, states and fact
    tables hash far more often than they are made.
    """
    return _build(cls, cache_hash=True)


def _build(cls: type[T], cache_hash: bool) -> type[T]:
    names = tuple(cls.__dict__.get("__annotations__", {}))
    if cls.__bases__ != (object,) or type(cls) is not type:
        raise TypeError(f"a value class has no base class or metaclass: {cls.__qualname__}")
    defaults = {name: cls.__dict__.get(name, _NO_DEFAULT) for name in names}
    seen_default = False
    for name in names:
        if defaults[name] is _NO_DEFAULT and seen_default:
            raise TypeError(f"{cls.__qualname__}.{name}: a field without a default after one with")
        seen_default = seen_default or defaults[name] is not _NO_DEFAULT
    namespace: dict[str, Any] = {
        "_set": object.__setattr__,
        "_restore": _restore,
        "FrozenError": FrozenError,
    }
    namespace.update({f"_d_{name}": default for name, default in defaults.items()})
    exec(_source(cls, names, defaults, cache_hash), namespace)  # noqa: S102 - our own source
    body = {
        key: item
        for key, item in cls.__dict__.items()
        if key not in names and key not in ("__dict__", "__weakref__")
    }
    for method in ("__init__", "__setattr__", "__delattr__", "__eq__", "__hash__", "__repr__"):
        if method == "__init__" or method not in cls.__dict__:
            body[method] = namespace[method]
    body["__reduce__"] = namespace["__reduce__"]
    body["__slots__"] = (*names, _HASH) if cache_hash else names
    body["__match_args__"] = names
    rebuilt: type[T] = type(cls.__name__, (), body)
    rebuilt.__qualname__ = cls.__qualname__
    for method in ("__init__", "__repr__", "__eq__", "__hash__", "__reduce__"):
        getattr(rebuilt, method).__qualname__ = f"{cls.__qualname__}.{method}"
    return rebuilt


def _source(
    cls: type, names: tuple[str, ...], defaults: dict[str, object], cache_hash: bool
) -> str:
    params = ", ".join(
        name if defaults[name] is _NO_DEFAULT else f"{name}=_d_{name}" for name in names
    )
    sets = "".join(f"    _set(self, {name!r}, {name})\n" for name in names) or "    pass\n"
    post = "    self.__post_init__()\n" if hasattr(cls, "__post_init__") else ""
    fields = "".join(f"self.{name}, " for name in names)
    other = "".join(f"other.{name}, " for name in names)
    shown = ", ".join(f"{name}={{self.{name}!r}}" for name in names)
    if cache_hash:
        post += f"    _set(self, {_HASH!r}, hash(({fields})))\n"
        hashed = f"    return self.{_HASH}\n"
        same = f"self.{_HASH} == other.{_HASH} and ({fields}) == ({other})"
    else:
        hashed = f"    return hash(({fields}))\n"
        same = f"({fields}) == ({other})"
    return (
        f"def __init__(self, {params}):\n{sets}{post}"
        "def __setattr__(self, name, item):\n"
        "    raise FrozenError(f'cannot assign to field {name!r}')\n"
        "def __delattr__(self, name):\n"
        "    raise FrozenError(f'cannot delete field {name!r}')\n"
        "def __eq__(self, other):\n"
        f"    if other.__class__ is self.__class__:\n        return {same}\n"
        "    return NotImplemented\n"
        f"def __hash__(self):\n{hashed}"
        f'def __repr__(self):\n    return f"{{self.__class__.__qualname__}}({shown})"\n'
        f"def __reduce__(self):\n    return _restore, (self.__class__, ({fields}))\n"
    )


def _restore(cls: type[T], values: tuple[object, ...]) -> T:
    """Unpickle a value: set its fields as they were, without running ``__post_init__``.

    A cached hash is computed again: string hashes differ from process to process.
    """
    made = object.__new__(cls)
    for name, item in zip(cls.__match_args__, values, strict=True):  # type: ignore[attr-defined]
        object.__setattr__(made, name, item)
    if _HASH in cls.__slots__:  # type: ignore[attr-defined]
        object.__setattr__(made, _HASH, hash(values))
    return made


def replace(item: T, **changes: object) -> T:
    """Return a copy of the value ``item`` with ``changes`` to its fields."""
    names = type(item).__match_args__  # type: ignore[attr-defined]
    unknown = sorted(set(changes) - set(names))
    if unknown:
        raise TypeError(f"{type(item).__qualname__} has no field {unknown[0]!r}")
    return type(item)(**{name: changes.get(name, getattr(item, name)) for name in names})
