"""Hook scenes: a reward against one side wall of a tube closed at its far end.

The tube lies along the x axis ahead of the robot, its mouth toward it. The
reward lies near the closed end, against the left or the right wall, with a
gap beside it on the other side and room behind it. Around lie a straight
stick and hooks of varied handle length, tip length and tip side, some with
a tip too long to pass in the gap and some too short to catch the reward.
Sizes, sides, colours and positions come from the seeded generator: the same
seed gives the same instance.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace

import numpy as np

from toolwise.core.errors import InputError
from toolwise.problems.sampling import named, spread
from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.placement import place_all, place_in
from toolwise.world.robot import RobotSpec
from toolwise.world.scene import SceneSpec

TOOL_COLOURS = ("red", "green", "blue", "orange", "purple", "brown")
TUBE_X = 1.5  # m: the tube's centre; its mouth faces the robot, at -x
TUBE_LENGTHS = (0.3, 0.5)  # m: inside
TUBE_WIDTHS = (0.2, 0.3)  # m: inside
TUBE_HEIGHT = 0.08  # m under the roof
REWARD = 0.06  # m: the reward's side
WALL_GAP = 0.004  # m between the reward and the wall it lies against
BEHIND = (0.07, 0.11)  # m of room between the reward and the closed end
HANDLE_LENGTHS = (0.35, 1.0)  # m
HANDLE_WIDTH = (0.025, 0.04)  # m
TIPS = (0.015, 0.17)  # m: how far a tip reaches out from its handle
TOOL_HEIGHT = 0.03  # m
TOOL_REGION = (-0.8, 0.7, -1.8, 1.8)  # m: x_min, x_max, y_min, y_max where tools lie
# What the robot can make for its designed experiments: a hook's handle length and
# tip, (least, greatest, tolerance) in metres. The tip keeps the side of the hook it
# was made from.
MAKEABLE = {"hook": {"length": (0.35, 1.0, 0.04), "tip": (0.015, 0.17, 0.015)}}


def make_scene(seed: int = 0, n_hooks: int = 4) -> SceneSpec:
    """Return the hook instance of ``seed``: the tube, the reward, a stick and hooks."""
    rng = np.random.default_rng(seed)
    tube = _tube(rng, "tube1")
    reward = _reward(rng, tube)
    tools = [_tool(rng, "stick1", hook=False)]
    tools += [_tool(rng, f"hook{i + 1}", hook=True) for i in range(n_hooks)]
    return _placed(rng, tube, reward, tools)


def experiment_pool(
    seed: int = 0, n_hooks: int = 10, n_sticks: int = 2, n_tubes: int = 3
) -> dict[str, list[ObjectSpec]]:
    """Objects at hand for the robot's own experiments: hooks (and a few straight
    sticks, in the hook's place) and closed tubes of varied sizes.

    Handle lengths and tip lengths are spread over their ranges jointly
    (:func:`toolwise.problems.sampling.spread`), and so are the tubes' lengths
    and widths; half the hooks have their tip on the left, half on the right.
    """
    rng = np.random.default_rng(seed)
    tubes = [
        replace(_tube(rng, f"tube_{chr(97 + i)}"), length=length, width=width)
        for i, (length, width) in enumerate(spread(rng, [TUBE_LENGTHS, TUBE_WIDTHS], n_tubes))
    ]
    sides = [float(v) for v in rng.permutation([1.0 if k % 2 else -1.0 for k in range(n_hooks)])]
    hooks = [
        replace(_tool(rng, f"hook_{chr(97 + i)}", hook=True), length=length, tip=tip * side)
        for i, ((length, tip), side) in enumerate(
            zip(spread(rng, [HANDLE_LENGTHS, TIPS], n_hooks), sides, strict=True)
        )
    ]
    sticks = [_tool(rng, f"stick_{chr(97 + i)}", hook=False) for i in range(n_sticks)]
    return {"tube": tubes, "hook": hooks + sticks}


def experiment_scene(objects: Mapping[str, ObjectSpec], seed: int = 0) -> SceneSpec:
    """An instance set up for one experiment: the given closed tube with the reward
    in it, against a wall on a side drawn from ``seed``, and the tool to try.

    ``objects`` maps the names the objects take in the scene (those of the
    demonstration, so that the behaviour's effects still name them) to the
    tube and the tool (a hook, or a stick in its place).
    """
    rng = np.random.default_rng(seed)
    tubes = named(objects, Kind.TUBE)
    tools = named(objects, Kind.HOOK) + named(objects, Kind.STICK)
    if len(tubes) != 1 or not tools:
        raise InputError("a hook-tube experiment needs one tube and at least one tool")
    tube = replace(tubes[0], x=TUBE_X, y=0.0, yaw=0.0, closed=True)
    return _placed(rng, tube, _reward(rng, tube), tools)


def with_made(scene: SceneSpec, made: ObjectSpec, seed: int = 0) -> SceneSpec:
    """``scene`` with ``made`` (a hook the robot made) placed where the tools lie."""
    return place_in(scene, made, seed, TOOL_REGION)


def _tube(rng: np.random.Generator, name: str) -> ObjectSpec:
    return ObjectSpec(
        name,
        Kind.TUBE,
        TUBE_X,
        0.0,
        round(float(rng.uniform(*TUBE_LENGTHS)), 3),
        round(float(rng.uniform(*TUBE_WIDTHS)), 3),
        TUBE_HEIGHT,
        colour="grey",
        closed=True,
    )


def _reward(rng: np.random.Generator, tube: ObjectSpec) -> ObjectSpec:
    """The reward against the left (+y) or the right wall, near the closed end."""
    side = float(rng.choice([-1.0, 1.0]))
    behind = float(rng.uniform(*BEHIND))
    x = tube.x + tube.length / 2 - behind - REWARD / 2
    y = tube.y + side * (tube.width / 2 - WALL_GAP - REWARD / 2)
    return ObjectSpec(
        "reward", Kind.BOX, round(x, 4), round(y, 4), REWARD, REWARD, REWARD, colour="yellow"
    )


def _tool(rng: np.random.Generator, name: str, hook: bool) -> ObjectSpec:
    colour = TOOL_COLOURS[int(rng.integers(len(TOOL_COLOURS)))]
    length = round(float(rng.uniform(*HANDLE_LENGTHS)), 3)
    width = round(float(rng.uniform(*HANDLE_WIDTH)), 3)
    if not hook:
        return ObjectSpec(name, Kind.STICK, 0.0, 0.0, length, width, TOOL_HEIGHT, colour=colour)
    tip = round(float(rng.uniform(*TIPS)), 3) * float(rng.choice([-1.0, 1.0]))
    return ObjectSpec(name, Kind.HOOK, 0.0, 0.0, length, width, TOOL_HEIGHT, colour=colour, tip=tip)


def _placed(
    rng: np.random.Generator, tube: ObjectSpec, reward: ObjectSpec, tools: list[ObjectSpec]
) -> SceneSpec:
    def make(objects: tuple[ObjectSpec, ...]) -> SceneSpec:
        return SceneSpec(
            "hook-tube",
            objects,
            RobotSpec("robot", 0.0, 0.0, 0.0),
            watch=RobotSpec("learner", -1.2, 1.6, -0.6),
            arena=4.0,
        )

    return place_all(rng, make, (tube, reward), tools, TOOL_REGION)
