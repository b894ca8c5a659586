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
from typing import Any

from toolwise.executor.placing import free_layout
from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.scene import SceneSpec

MIN_RIM_M = 0.004  # the lowest rim measured to keep the loads on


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
