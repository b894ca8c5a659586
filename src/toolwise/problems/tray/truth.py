"""Ground truth of the tray problem, for grading only.

Nothing on the learning path imports this. A tray is usable when the robot
can load all the loads on it with its own ``put_on`` and carry them through
the doorway without losing one:

* it lies the right way up, with a rim: on a flat plate (no rim, or a tray
  upside down) the loads slide off as the robot starts and stops. Measured
  with the robot's own loading and carrying (:func:`toolwise.agent.trials.use_tool`)
  on experiment scenes, two runs a point, trays 0.45 x 0.3 m with the five
  loads of instances 100 and 101: no rim failed 2 of 2 and upside down 2 of 2;
  rims of 4, 8, 12, 20 mm worked 2 of 2 (one run at 20 mm diverged);
* it has a place for every load: the places ``put_on`` lays out along the
  tray's long sides are spaced so that the open fingers clear the next load
  (:func:`toolwise.executor.placing.layout`), which is a limit of the body,
  not of the area. Each load in turn (by name, as the robot loads them)
  takes the first place laid out for its own size that is clear of those
  already on (:func:`toolwise.executor.placing.free_layout`), as ``put_on``
  does. Five loads 7 cm across need three places a row, about 0.43 m of
  tray; smaller ones fit two rows on a tray 0.23 m wide. (Until December
  2026 every load was laid out at the largest one's size, which turned
  down narrow trays the robot loaded with all five.)

The doorway (0.8 m at the least) takes any tray the generator draws.
Issue "Precise concepts" turns such sweeps into ``toolwise bench boundary``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import replace
from typing import Any

from toolwise.core.errors import InputError
from toolwise.executor.placing import free_layout
from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.scene import SceneSpec

MIN_RIM_M = 0.004  # the lowest rim measured to keep the loads on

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
IDEALISED = "put_on's layout has a place for every load, upright with a rim of 4 mm"
AMPLE = {"length": 0.6, "width": 0.42, "rim": 0.02}  # m: a side or rim that never decides
STEP_M = 0.005  # the grid on which the least length or width is found


def usable(tray: ObjectSpec, loads: Sequence[ObjectSpec]) -> bool:
    """Upright, rimmed, and with a place for every load."""
    if tray.upside_down or tray.rim < MIN_RIM_M:
        return False
    taken: list[tuple[float, float, float]] = []
    for load in sorted(loads, key=lambda o: o.name):
        size = max(load.length, load.width)
        free = free_layout(tray, size, taken)
        if not free:
            return False
        taken.append((free[0][0], free[0][1], size))
    return True


def solvable(scene: SceneSpec) -> bool:
    """Whether some tray of the instance is usable with its loads."""
    loads = scene.of_kind(Kind.BOX)
    return any(usable(t, loads) for t in scene.of_kind(Kind.TRAY))


def judge(objects: Mapping[str, Any]) -> bool:
    """:func:`usable` of the objects by role (a ``tray`` and its group of ``box`` loads)."""
    return usable(objects["tray"], tuple(objects["box"]))


def grade(scene: SceneSpec) -> str:
    """``solvable`` when some tool of the instance is usable, else ``unsolvable``
    (no band is measured yet, so nothing is ambiguous)."""
    return "solvable" if solvable(scene) else "unsolvable"


def idealised(objects: Mapping[str, Any]) -> bool:
    """The rule above, the benchmark's peer: it is what the sweep measures."""
    return judge(objects)


def least(side: str, loads: Sequence[ObjectSpec], tray: ObjectSpec) -> float:
    """The least ``side`` (``length`` or ``width``) of ``tray`` on which every load has
    a place, on a grid of :data:`STEP_M` (the tray's greatest makeable side if none)."""
    value = 0.1
    while value < 1.0:
        if usable(tray.with_attributes(tray.name, **{side: round(value, 3)}), loads):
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
