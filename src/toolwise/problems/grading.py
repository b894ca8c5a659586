"""Held-out instances for grading, drawn as a problem's generator draws them.

For grading only (``toolwise evaluate``, the benchmarks): the truth a
problem sorts them by is never on the learning path.
"""

from __future__ import annotations

from collections.abc import Callable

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
