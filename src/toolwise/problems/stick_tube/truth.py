"""Ground truth of the stick-and-tube problem, for grading only.

Nothing on the learning path imports this. The truth is what the robot's
own body does, measured by ``toolwise bench boundary stick-tube`` (the
robot's own pick-up and push, five runs a point, each with its own tube,
their lengths and widths spread over what the generator draws, in a fresh
instance):

* length, the stick's less the tube's (the stick 3.5 cm narrower than the
  opening): up to +0.04 m failed 5 of 5 runs (the tool motion cannot bring
  the reward out with room to grasp it), +0.06 m worked 2 of 5, from
  +0.08 m 5 of 5. Boundary 0.0633 m (where half the runs work), band
  [0.04, 0.08] m. Near the boundary it is the motion planner that decides.
  (Measured in December 2026, once the generator searched over its pushes
  and re-contacts where the greedy chain of pushes finds no way,
  ``motion/toolsearch.py``: a stick too short to push the reward out in
  one line now takes it part way, lets go and pushes again. With the chain
  alone, up to +0.10 m failed 5 of 5, +0.12 m worked 4 of 5, from +0.14 m 5
  of 5: boundary 0.1125 m, band [0.10, 0.14] m.);
* width, the tube's opening less the stick's (the stick 0.3 m longer than
  the tube): -0.01 and -0.005 m failed 4 of 4 (the fifth could not be picked
  up), 0 worked 1 of 5, +0.005 m 2 of 5, +0.01 m 4 of 5, +0.015 m 3 of 5 (a
  loose stick lets the reward turn and jam), from +0.02 m 5 of 5. Boundary
  0.006 m, band [-0.005, 0.02] m.

A stick beyond both bands is suitable, one short of either band is not, and
one inside a band is neither: an instance whose best stick is there is
graded ``ambiguous`` and reported apart.

``useful`` is the idealised concept of the paper's Figure 3 (longer than the
tube, narrower than its opening); it is the benchmark's peer, not the truth.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace

from toolwise.core.errors import InputError
from toolwise.problems.grading import graded
from toolwise.problems.stick_tube.scene import TUBE_LENGTHS, TUBE_WIDTHS, make_scene
from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.scene import SceneSpec

LENGTH_BOUNDARY_M = 0.0633
LENGTH_BAND_M = (0.04, 0.08)
WIDTH_BOUNDARY_M = 0.006
WIDTH_BAND_M = (-0.005, 0.02)

# The sweep ``toolwise bench boundary stick-tube`` measures the truth with: the
# stick's length less the tube's, and the tube's width less the stick's.
SWEEPS = {
    "length_margin": tuple(round(0.02 * k, 3) for k in range(9)),
    "width_margin": tuple(round(-0.01 + 0.005 * k, 4) for k in range(9)),
}
SWEEP_RUNS = (
    5  # runs a point, each with its own tube: lengths and widths spread over the generator's
)
IDEALISED = "Figure 3's concept (Ls > Lt, Ws < Wt)"
SAFE_LENGTH_M = 0.3  # how much longer than the tube a stick is on the width axis
SAFE_WIDTH_M = 0.035  # how much narrower than the opening a stick is on the length axis


def useful(stick: ObjectSpec, tube: ObjectSpec) -> bool:
    """Figure 3's idealised concept: longer than the tube, narrower than its opening."""
    return stick.length > tube.length and stick.width < tube.width


def judged(stick: ObjectSpec, tube: ObjectSpec) -> bool | None:
    """Whether the robot can push the reward out with ``stick``: True beyond both
    bands, False short of either, None (ambiguous) inside a band."""
    length = stick.length - tube.length
    width = tube.width - stick.width
    if length <= LENGTH_BAND_M[0] or width <= WIDTH_BAND_M[0]:
        return False
    if length >= LENGTH_BAND_M[1] and width >= WIDTH_BAND_M[1]:
        return True
    return None


def judge(objects: Mapping[str, ObjectSpec]) -> bool | None:
    """:func:`judged` of the objects by role (``stick`` and ``tube``)."""
    return judged(objects["stick"], objects["tube"])


def grade(scene: SceneSpec) -> str:
    """``solvable`` when some stick is judged to do, ``unsolvable`` when every one is
    judged not to, else ``ambiguous``."""
    (tube,) = scene.of_kind(Kind.TUBE)
    return graded(judged(stick, tube) for stick in scene.of_kind(Kind.STICK))


def sweep_objects(axis: str, value: float, run: int) -> dict[str, ObjectSpec]:
    """The tube of run ``run`` and a stick ``value`` across the boundary on ``axis``,
    clearly inside it on the other axis. The runs' tubes spread over the lengths
    and widths the generator draws, the longest the narrowest."""
    (drawn,) = make_scene(0).of_kind(Kind.TUBE)
    at = (run % SWEEP_RUNS + 0.5) / SWEEP_RUNS
    length = TUBE_LENGTHS[0] + at * (TUBE_LENGTHS[1] - TUBE_LENGTHS[0])
    width = TUBE_WIDTHS[1] - at * (TUBE_WIDTHS[1] - TUBE_WIDTHS[0])
    tube = replace(drawn, length=round(length, 3), width=round(width, 3))
    if axis == "length_margin":
        length, width = tube.length + value, tube.width - SAFE_WIDTH_M
    elif axis == "width_margin":
        length, width = tube.length + SAFE_LENGTH_M, tube.width - value
    else:
        raise InputError(f"no sweep axis {axis!r} for the stick and tube")
    stick = ObjectSpec(
        "stick", Kind.STICK, 0.0, 0.0, round(length, 4), round(width, 4), 0.03, colour="red"
    )
    return {"tube": tube, "stick": stick}


def idealised(objects: Mapping[str, ObjectSpec]) -> bool:
    """Figure 3's concept, the benchmark's peer."""
    return useful(objects["stick"], objects["tube"])
