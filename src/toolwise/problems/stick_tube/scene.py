"""Stick-and-tube scenes: a reward in a horizontal tube, candidate sticks around it.

The tube lies along the y axis ahead of the robot, so the reward can be
pushed out of either end. Tube sizes, stick sizes, colours and positions are
drawn from the seeded generator: the same seed gives the same instance.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace

import numpy as np

from toolwise.core.errors import InputError
from toolwise.problems.sampling import named, spread
from toolwise.world.objects import COLOURS, Kind, ObjectSpec
from toolwise.world.placement import place_all, place_in
from toolwise.world.robot import RobotSpec
from toolwise.world.scene import SceneSpec

STICK_COLOURS = ("red", "green", "blue", "yellow", "orange", "purple", "brown")
TUBE_X = 1.6
TUBE_LENGTHS = (0.4, 0.7)  # m: an instance's tube
TUBE_WIDTHS = (0.08, 0.14)  # m: its opening
STICK_REGION = (-0.6, 1.0, -1.8, 1.8)  # m: x_min, x_max, y_min, y_max where sticks lie
# What designed experiments may make: a stick's length and width, each as
# (least, greatest, the bracket at which a bisection stops), in metres.
MAKEABLE = {"stick": {"length": (0.25, 1.4, 0.04), "width": (0.015, 0.16, 0.01)}}


def make_scene(seed: int = 0, n_sticks: int = 4) -> SceneSpec:
    """Return the stick-and-tube instance of ``seed``."""
    rng = np.random.default_rng(seed)
    tube = _tube(rng, "tube1")
    sticks = [_stick(rng, f"stick{i + 1}") for i in range(n_sticks)]
    return _placed(rng, tube, sticks)


def experiment_pool(
    seed: int = 0, n_sticks: int = 10, n_tubes: int = 3
) -> dict[str, list[ObjectSpec]]:
    """Objects at hand for the robot's own experiments: sticks and tubes of varied sizes.

    They vary more than an instance's do, as odds and ends lying about would:
    some sticks are wider than some tubes' openings, and some shorter. Lengths
    and widths are spread over their ranges jointly
    (:func:`toolwise.problems.sampling.spread`), so that a pool is never all
    long or all narrow, nor has its wide sticks all short.
    """
    rng = np.random.default_rng(seed)
    tubes = [
        replace(_tube(rng, f"tube_{chr(97 + i)}"), length=length, width=width)
        for i, (length, width) in enumerate(spread(rng, [(0.35, 0.7), (0.075, 0.13)], n_tubes))
    ]
    sticks = [
        replace(_stick(rng, f"stick_{chr(97 + i)}"), length=length, width=width)
        for i, (length, width) in enumerate(spread(rng, [(0.25, 1.0), (0.02, 0.12)], n_sticks))
    ]
    return {"tube": tubes, "stick": sticks}


def experiment_scene(objects: Mapping[str, ObjectSpec], seed: int = 0) -> SceneSpec:
    """An instance set up for one experiment: the reward in the given tube, one stick.

    ``objects`` maps the names the objects take in the scene (those of the
    demonstration, so that the behaviour's effects still name them) to the
    tube and the stick to use.
    """
    rng = np.random.default_rng(seed)
    tubes = named(objects, Kind.TUBE)
    sticks = named(objects, Kind.STICK)
    if len(tubes) != 1 or not sticks:
        raise InputError("a stick-tube experiment needs one tube and at least one stick")
    (tube,) = tubes
    return _placed(rng, replace(tube, x=TUBE_X, y=0.0, yaw=np.pi / 2), sticks)


def with_made(scene: SceneSpec, made: ObjectSpec, seed: int = 0) -> SceneSpec:
    """``scene`` with ``made`` (a stick the robot made) placed where sticks lie."""
    return place_in(scene, made, seed, STICK_REGION)


def _tube(
    rng: np.random.Generator,
    name: str,
    lengths: tuple[float, float] = TUBE_LENGTHS,
    widths: tuple[float, float] = TUBE_WIDTHS,
) -> ObjectSpec:
    length = round(float(rng.uniform(*lengths)), 3)
    width = round(float(rng.uniform(*widths)), 3)
    return ObjectSpec(
        name, Kind.TUBE, TUBE_X, 0.0, length, width, 0.08, yaw=np.pi / 2, colour="grey"
    )


def _stick(
    rng: np.random.Generator, name: str, widths: tuple[float, float] = (0.02, 0.09)
) -> ObjectSpec:
    colour = STICK_COLOURS[int(rng.integers(len(STICK_COLOURS)))]
    assert colour in COLOURS
    return ObjectSpec(
        name,
        Kind.STICK,
        0.0,
        0.0,
        length=round(float(rng.uniform(0.25, 1.0)), 3),
        width=round(float(rng.uniform(*widths)), 3),
        height=0.03,
        colour=colour,
    )


def _placed(rng: np.random.Generator, tube: ObjectSpec, sticks: list[ObjectSpec]) -> SceneSpec:
    reward = ObjectSpec("reward", Kind.BOX, tube.x, tube.y, 0.06, 0.06, 0.06, colour="yellow")

    def make(objects: tuple[ObjectSpec, ...]) -> SceneSpec:
        return SceneSpec(
            "stick-tube",
            objects,
            RobotSpec("robot", 0.0, 0.0, 0.0),
            watch=RobotSpec("learner", -1.2, 1.6, -0.6),
            arena=4.0,
        )

    return place_all(rng, make, (tube, reward), sticks, STICK_REGION)
