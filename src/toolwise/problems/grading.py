"""Held-out instances for grading, drawn as a problem's generator draws them.

For grading only (``toolwise evaluate``, the benchmarks): the truth a
problem sorts them by is never on the learning path.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable

from toolwise.core.errors import InputError
from toolwise.world.scene import SceneSpec


def drawn_instance(
    make_scene: Callable[[int], SceneSpec], wanted: Callable[[SceneSpec], bool], seed: int
) -> SceneSpec:
    """The first instance, from seeds derived from ``seed`` in turn, that is ``wanted``:
    nothing about the instances is filtered but that."""
    for k in range(10_000):
        scene = make_scene(1_000_003 * (seed + 1) + k)
        if wanted(scene):
            return scene
    raise InputError(f"no evaluation instance of that kind near seed {seed}")


def graded(said: Iterable[bool | None]) -> str:
    """An instance's grade from what the truth said of each of its tools (True will do,
    False will not, None inside a band): ``solvable`` when some tool will do,
    ``unsolvable`` when every one will not, else ``ambiguous``."""
    said = list(said)
    if any(s is True for s in said):
        return "solvable"
    return "unsolvable" if all(s is False for s in said) else "ambiguous"
