"""Ground truth of the tray problem, for grading only.

Nothing on the learning path imports this. A tray is usable when the robot
can load all the loads on it with its own ``put_on`` and carry them through
the doorway without losing one:

* it lies the right way up, with a rim high enough: on a flat plate the
  loads slide off, and below about 6 mm the robot's carrying skill finds no
  motion that keeps them on;
* it has a place for every load: the places ``put_on`` lays out along the
  tray's long sides are spaced so that the open fingers clear the next load
  (:func:`toolwise.executor.placing.layout`), which is a limit of the body,
  not of the area. Each load in turn (by name, as the robot loads them)
  takes the first place laid out for its own size that is clear of those
  already on (:func:`toolwise.executor.placing.free_layout`), as ``put_on``
  does. Five loads 7 cm across need three places a row, about 0.43 m of
  tray; smaller ones fit two rows on a tray 0.23 m wide.

Measured by ``toolwise bench boundary tray`` (three runs a point, each with
the loads of an instance the generator draws, the tray ample on the other
sides; December 2026, 60 runs in about 5 minutes):

* length, less the least on which every load has a place: -0.02 m failed 3
  of 3 (``put_on`` finds no place for the fifth), from 0 m 3 of 3 (one run
  at +0.08 m lost a load in carrying). The rule is exact here;
* width, the same way: -0.02 m failed 3 of 3, 0 m worked 2 of 3 (a load
  that landed off its place took the fifth's), from 0.01 m 3 of 3 (a load
  fell off at 0.02 m). Band [0, 0.01) m;
* rim: up to 4 mm failed 3 of 3 (the carrying RRT finds no motion, or a load
  falls off), 6 mm worked 2 of 3, from 10 mm 3 of 3 (one carry lost its
  load at 20 mm). Band (4, 10) mm.

Three of the runs on trays ample in every way lost a load (two in
carrying, ``the load is not there after 6 replans``, one as it was put
down): the robot's loading and carrying fail about once in twenty, whatever
the tray. A tray beyond both bands is
usable, one short of the rule or of the rim's band is not, and one inside a
band is neither: an instance whose best tray is there is graded
``ambiguous`` and reported apart.

The doorway (0.8 m at the least) takes any tray the generator draws.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import replace
from typing import Any

from toolwise.core.errors import InputError
from toolwise.executor.placing import free_layout
from toolwise.problems.grading import graded
from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.scene import SceneSpec

RIM_BAND_M = (0.004, 0.01)  # up to the first every run failed, from the second every run worked
RULE_RIM_M = 0.004  # the rim the truth asked for before it was measured (the peer's)
WIDTH_BAND_M = 0.01  # m of width past the least that lays out every load, where runs disagreed

# The sweep ``toolwise bench boundary tray`` measures the truth with: the
# tray's length and width less the least that lays out a place for every
# load (the other side ample), and its rim. Each run has the loads of an
# instance the generator draws.
SWEEPS = {
    "length_margin": (-0.04, -0.02, 0.0, 0.01, 0.02, 0.04, 0.08),
    "width_margin": (-0.04, -0.02, 0.0, 0.01, 0.02, 0.04, 0.08),
    "rim": (0.0, 0.002, 0.004, 0.006, 0.01, 0.02),
}
SWEEP_RUNS = 3
SWEEP_FIRST_SEED = 500  # the instances whose loads the runs carry
UNITS = {"length_margin": "m", "width_margin": "m", "rim": "m"}
IDEALISED = "put_on's layout has a place for every load, upright with a rim of 4 mm or more"
AMPLE = {"length": 0.6, "width": 0.42, "rim": 0.02}  # m: a side or rim that never decides
STEP_M = 0.005  # the grid on which the least length or width is found


def fits(tray: ObjectSpec, loads: Sequence[ObjectSpec]) -> bool:
    """Whether ``put_on``'s layout has a place for every load, as the robot loads them."""
    taken: list[tuple[float, float, float]] = []
    for load in sorted(loads, key=lambda o: o.name):
        size = max(load.length, load.width)
        free = free_layout(tray, size, taken)
        if not free:
            return False
        taken.append((free[0][0], free[0][1], size))
    return True


def judged(tray: ObjectSpec, loads: Sequence[ObjectSpec]) -> bool | None:
    """Whether the robot can carry ``loads`` on ``tray``: True beyond both bands,
    False short of the rule or of the rim's band, None (ambiguous) inside a band."""
    if tray.upside_down or tray.rim <= RIM_BAND_M[0] or not fits(tray, loads):
        return False
    if tray.rim < RIM_BAND_M[1] or tray.width < least("width", loads, tray) + WIDTH_BAND_M:
        return None
    return True


def usable(tray: ObjectSpec, loads: Sequence[ObjectSpec]) -> bool:
    """Whether the tray is judged to do (ambiguous ones are not)."""
    return judged(tray, loads) is True


def solvable(scene: SceneSpec) -> bool:
    """Whether some tray of the instance is judged usable with its loads."""
    return grade(scene) == "solvable"


def judge(objects: Mapping[str, Any]) -> bool | None:
    """:func:`judged` of the objects by role (a ``tray`` and its group of ``box`` loads)."""
    return judged(objects["tray"], tuple(objects["box"]))


def grade(scene: SceneSpec) -> str:
    """``solvable`` when some tray is judged to do, ``unsolvable`` when every one is
    judged not to, else ``ambiguous``."""
    loads = scene.of_kind(Kind.BOX)
    return graded(judged(t, loads) for t in scene.of_kind(Kind.TRAY))


def idealised(objects: Mapping[str, Any]) -> bool:
    """The benchmark's peer: the layout rule, upright with a rim of more than 4 mm
    (the truth before it was measured)."""
    tray = objects["tray"]
    return not tray.upside_down and tray.rim >= RULE_RIM_M and fits(tray, tuple(objects["box"]))


def least(side: str, loads: Sequence[ObjectSpec], tray: ObjectSpec) -> float:
    """The least ``side`` (``length`` or ``width``) of ``tray`` on which every load has
    a place, on a grid of :data:`STEP_M` (1 m when none up to it will do)."""
    value = 0.1
    while value < 1.0:
        if fits(tray.with_attributes(tray.name, **{side: round(value, 3)}), loads):
            return round(value, 3)
        value += STEP_M
    return 1.0


def sweep_objects(axis: str, value: float, run: int) -> dict[str, Any]:
    """A tray ``value`` across the boundary on ``axis``, ample on the others, with the
    loads of the run's instance."""
    from toolwise.problems.tray.scene import make_scene

    drawn = make_scene(SWEEP_FIRST_SEED + run)
    loads = tuple(drawn.of_kind(Kind.BOX))
    tray = replace(drawn.of_kind(Kind.TRAY)[0], upside_down=False)
    tray = tray.with_attributes("tray", **AMPLE)
    if axis in ("length_margin", "width_margin"):
        side = axis.split("_")[0]
        tray = tray.with_attributes("tray", **{side: round(least(side, loads, tray) + value, 3)})
    elif axis == "rim":
        tray = tray.with_attributes("tray", rim=value)
    else:
        raise InputError(f"no sweep axis {axis!r} for the tray")
    return {"tray": tray, "box": loads}
