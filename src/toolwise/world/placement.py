"""Random placement of objects on free floor, for seeded instance generators.

Generators propose poses from a ``np.random.Generator`` and keep one only if
the scene it makes is valid (no overlaps). The number of tries is bounded, so
a crowded request fails with a clear :class:`SpecError` instead of looping.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace

import numpy as np

from toolwise.core.errors import SpecError
from toolwise.world.objects import ObjectSpec
from toolwise.world.scene import SceneSpec

MAX_TRIES = 200
CLEARANCE = 0.08  # m kept free around every placed object, so the robot can get at it
ROBOT_CLEARANCE = 0.55  # m from the robot's start to any placed object's nearest corner


def place_all(
    rng: np.random.Generator,
    make: Callable[[tuple[ObjectSpec, ...]], SceneSpec],
    fixed: tuple[ObjectSpec, ...],
    loose: list[ObjectSpec],
    region: tuple[float, float, float, float],
    yaw_range: tuple[float, float] = (-math.pi, math.pi),
) -> SceneSpec:
    """Place each of ``loose`` at a random free pose within ``region``.

    Args:
        rng: the seeded generator every draw comes from.
        make: builds (and so validates) a scene from a tuple of objects.
        fixed: objects already placed.
        loose: objects to place; their x, y and yaw are drawn here.
        region: (x_min, x_max, y_min, y_max) of floor to place them on.
        yaw_range: (min, max) of the headings drawn, radians.
    """
    placed = list(fixed)
    for obj in loose:
        for _ in range(MAX_TRIES):
            x = float(rng.uniform(region[0], region[1]))
            y = float(rng.uniform(region[2], region[3]))
            yaw = float(rng.uniform(*yaw_range))
            candidate = replace(obj, x=x, y=y, yaw=yaw)
            if _too_close_to_start(candidate, make(tuple(placed))):
                continue
            try:
                make((*placed, candidate.padded(CLEARANCE)))
            except SpecError:
                continue
            placed.append(candidate)
            break
        else:
            raise SpecError(
                f"could not place {obj.name!r} on free floor in {MAX_TRIES} tries",
                field="objects",
                value=obj.name,
            )
    return make(tuple(placed))


def place_in(
    scene: SceneSpec, obj: ObjectSpec, seed: int, region: tuple[float, float, float, float]
) -> SceneSpec:
    """``scene`` with ``obj`` added at a free pose within ``region``, drawn from ``seed``
    (a tool the robot made, placed where the problem's tools lie)."""

    def make(objects: tuple[ObjectSpec, ...]) -> SceneSpec:
        return replace(scene, objects=objects)

    return place_all(np.random.default_rng(seed), make, scene.objects, [obj], region)


def _too_close_to_start(obj: ObjectSpec, scene: SceneSpec) -> bool:
    """Keep a free circle around the robot's start, wide enough to turn in."""
    cover = obj.padded(0.0)
    reach = math.hypot(cover.length, cover.width) / 2
    gap = math.hypot(cover.x - scene.robot.x, cover.y - scene.robot.y) - reach
    return gap < ROBOT_CLEARANCE
