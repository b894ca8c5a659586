"""Ground truth of the hook problem, for grading only.

Nothing on the learning path imports this. A hook is usable when the robot,
with its own pick-up, swing and pull, brings the reward out of the closed
tube. The truth is what that body does, measured by ``toolwise bench
boundary hook-tube`` (three runs a point, each with its own tube, widths
and lengths spread over what the generator draws, each in a fresh instance
with the reward against a wall on a side drawn from its seed; December
2026, 87 runs in about 14 minutes on 2 cores):

* facing: with the tip turned away from the reward every run failed (the
  tool never reached it: no swing brings the inside of the tip behind it),
  turned toward it 2 of 3 worked (the third, in the longest and narrowest
  tube, pulled 20 times and never had the reward out);
* passing, the tube's width less the tip's reach and the handle's width
  (the tip 7 cm): up to 0.07 m every run failed (no approach in beside the
  reward is free), 0.085 m worked 1 of 3, 0.1 m 2 of 3, from 0.115 m 3 of 3
  (one run at 0.16 m did not get the reward out). Band (0.07, 0.115) m;
* catching, the tip's reach (in the widest tube): up to 7.5 mm every run
  failed (the tip slips past the reward's corner), 1.5 to 3.75 cm 2 of 3
  each, from 4.5 cm 3 of 3. Band (0.0075, 0.045) m;
* reaching, the handle's length less the tube's: up to 0 every run failed
  (no approach reaches behind the reward with the palm out of the mouth),
  from +0.05 m 3 of 3. Band (0, 0.05) m.

On the 36 runs safe on every axis, 34 worked: the robot's pull fails about
once in eighteen whatever the hook. A straight stick never brings the
reward out: it can only push it further in. A hook beyond every band is
suitable, one short of any band is not, and one inside a band is neither:
an instance whose best hook is there is graded ``ambiguous`` and reported
apart.

``idealised`` is the benchmark's peer: the rival's rule of thumb, a tip
toward the reward that fits beside it, whatever its length and the
handle's. It agrees with the robot on 54 of the 87 runs (0.62).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import replace

from toolwise.core.errors import InputError
from toolwise.motion.primitives import relative
from toolwise.problems.grading import graded
from toolwise.problems.hook_tube.scene import (
    REWARD,
    TOOL_HEIGHT,
    TUBE_HEIGHT,
    TUBE_LENGTHS,
    TUBE_WIDTHS,
    WALL_GAP,
    experiment_scene,
)
from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.scene import SceneSpec

PASS_BAND_M = (0.07, 0.115)  # the tube's width less the tip and the handle's width
CATCH_BAND_M = (0.0075, 0.045)  # the tip's reach
LENGTH_BAND_M = (0.0, 0.05)  # the handle's length less the tube's

# The sweep ``toolwise bench boundary hook-tube`` measures the truth with.
SWEEPS = {
    "facing": (-1.0, 1.0),
    "pass_margin": tuple(round(0.04 + 0.015 * k, 3) for k in range(9)),
    "tip": tuple(round(0.0075 * k, 4) for k in range(9)),
    "length_margin": tuple(round(-0.2 + 0.05 * k, 3) for k in range(9)),
}
SWEEP_RUNS = 3  # runs a point, each with its own tube: widths and lengths spread
UNITS = {"facing": "sign", "pass_margin": "m", "tip": "m", "length_margin": "m"}
IDEALISED = "the rival's rule of thumb (tip toward the reward, fitting beside it)"
SAFE = {"tip": 0.07, "length_margin": 0.3, "width": 0.03}  # m: a side that never decides
WIDE_TUBE_M = TUBE_WIDTHS[1]  # the tube of the tip axis, so that short tips always pass


def facing(hook: ObjectSpec, tube: ObjectSpec, reward: ObjectSpec) -> bool:
    """Whether the hook's tip stands out toward the wall the reward lies against."""
    if hook.kind is not Kind.HOOK or not hook.tip:
        return False
    side = _side(tube, reward)
    return side != 0 and math.copysign(1.0, side) == math.copysign(1.0, hook.tip)


def _side(tube: ObjectSpec, reward: ObjectSpec) -> float:
    """How far the reward lies to the tube's left (its +y), seen going in."""
    return relative((tube.x, tube.y, tube.yaw), (reward.x, reward.y, 0.0)).dy


def judged(hook: ObjectSpec, tube: ObjectSpec, reward: ObjectSpec) -> bool | None:
    """Whether the robot can pull the reward out with ``hook``: True beyond every
    band, False short of any, None (ambiguous) inside one."""
    if not facing(hook, tube, reward):
        return False
    measures = (
        (tube.width - abs(hook.tip) - hook.width, PASS_BAND_M),
        (abs(hook.tip), CATCH_BAND_M),
        (hook.length - tube.length, LENGTH_BAND_M),
    )
    if any(value <= band[0] for value, band in measures):
        return False
    if all(value >= band[1] for value, band in measures):
        return True
    return None


def judge(objects: Mapping[str, ObjectSpec]) -> bool | None:
    """:func:`judged` of the objects by role (``hook``, ``tube`` and the reward, ``box``).

    Without the reward there is no saying: whether a hook faces it is a matter
    of the instance, not of the objects alone."""
    if "box" not in objects:
        return None
    return judged(objects["hook"], objects["tube"], objects["box"])


def grade(scene: SceneSpec) -> str:
    """``solvable`` when some tool is judged to do, ``unsolvable`` when every one is
    judged not to, else ``ambiguous``."""
    (tube,) = scene.of_kind(Kind.TUBE)
    (reward,) = scene.of_kind(Kind.BOX)
    tools = scene.of_kind(Kind.HOOK) + scene.of_kind(Kind.STICK)
    return graded(judged(tool, tube, reward) for tool in tools)


def sweep_objects(axis: str, value: float, run: int) -> dict[str, ObjectSpec]:
    """The tube of run ``run`` and a hook ``value`` across the boundary on ``axis``,
    safe on the others. The runs' tubes spread over the generator's widths and
    lengths (the widest the shortest); on the ``pass_margin`` axis a tube is
    widened where the tip would be shorter than the safe one. A tip of positive reach here faces the
    reward once :func:`sweep_scene` sets the hook in the instance, a negative
    one (the ``facing`` axis at -1) faces away."""
    at = (run % SWEEP_RUNS + 0.5) / SWEEP_RUNS
    width = TUBE_WIDTHS[1] - at * (TUBE_WIDTHS[1] - TUBE_WIDTHS[0])
    length = TUBE_LENGTHS[0] + at * (TUBE_LENGTHS[1] - TUBE_LENGTHS[0])
    if axis == "tip":
        width = WIDE_TUBE_M
    elif axis == "pass_margin":  # widened where the tip would be too short to catch
        width = max(width, value + SAFE["width"] + SAFE["tip"])
    tube = ObjectSpec(
        "tube",
        Kind.TUBE,
        0.0,
        0.0,
        round(length, 3),
        round(width, 3),
        TUBE_HEIGHT,
        colour="grey",
        closed=True,
    )
    tip, handle = SAFE["tip"], tube.length + SAFE["length_margin"]
    if axis == "pass_margin":
        tip = tube.width - SAFE["width"] - value
    elif axis == "tip":
        tip = value
    elif axis == "length_margin":
        handle = tube.length + value
    elif axis == "facing":
        tip *= value
    else:
        raise InputError(f"no sweep axis {axis!r} for the hook")
    hook = ObjectSpec(
        "hook",
        Kind.HOOK,
        0.0,
        0.0,
        round(handle, 4),
        SAFE["width"],
        TOOL_HEIGHT,
        colour="red",
        tip=round(tip, 4) or 0.001,
    )
    return {"tube": tube, "hook": hook}


def sweep_scene(objects: Mapping[str, ObjectSpec], seed: int) -> SceneSpec:
    """The experiment scene of ``objects``, each hook turned so that a tip of
    positive reach stands out toward the reward, a negative one away from it."""
    scene = experiment_scene(objects, seed)
    (tube,) = scene.of_kind(Kind.TUBE)
    (reward,) = scene.of_kind(Kind.BOX)
    side = math.copysign(1.0, _side(tube, reward))
    turned = tuple(
        replace(o, tip=side * o.tip) if o.kind is Kind.HOOK else o for o in scene.objects
    )
    return replace(scene, objects=turned)


def idealised(objects: Mapping[str, ObjectSpec]) -> bool:
    """The peer's verdict on a sweep run's objects, before :func:`sweep_scene` turns
    the hook: facing the reward when its tip's reach is positive."""
    hook, tube = objects["hook"], objects["tube"]
    fits = hook.tip + hook.width < tube.width - REWARD - WALL_GAP  # in the gap beside it
    return hook.tip > 0 and fits
