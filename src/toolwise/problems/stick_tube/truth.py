"""Ground truth of the stick-and-tube problem, for grading only.

Nothing on the learning path imports this. ``useful`` is the concept the
paper's Figure 3 states (longer than the tube, narrower than its opening);
``clearly_suitable`` and ``clearly_unsuitable`` leave a margin either side of
it, which is how evaluation instances are made to be solvable or not without
depending on where exactly the physics draws the line.
"""

from __future__ import annotations

from toolwise.core.errors import InputError
from toolwise.problems.stick_tube.scene import make_scene
from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.scene import SceneSpec

LENGTH_MARGIN_M = 0.1
WIDTH_MARGIN_M = 0.02


def useful(stick: ObjectSpec, tube: ObjectSpec) -> bool:
    """The stick is longer than the tube and narrower than its opening."""
    return stick.length > tube.length and stick.width < tube.width


def clearly_suitable(stick: ObjectSpec, tube: ObjectSpec) -> bool:
    """Long and narrow enough with room to spare: the rival's choice."""
    return (
        stick.length > tube.length + LENGTH_MARGIN_M and stick.width < tube.width - WIDTH_MARGIN_M
    )


def clearly_unsuitable(stick: ObjectSpec, tube: ObjectSpec) -> bool:
    """Shorter than the tube, or wider than its opening."""
    return stick.length < tube.length or stick.width > tube.width


def evaluation_scene(seed: int, solvable: bool) -> SceneSpec:
    """A held-out instance that has a clearly suitable stick, or only clearly unsuitable ones.

    Instances are drawn as :func:`make_scene` draws them, from seeds derived
    from ``seed``, until one is of the kind asked for. For grading only.
    """
    for k in range(10_000):
        scene = make_scene(1_000_003 * (seed + 1) + k)
        (tube,) = scene.of_kind(Kind.TUBE)
        sticks = scene.of_kind(Kind.STICK)
        if solvable and any(clearly_suitable(s, tube) for s in sticks):
            return scene
        if not solvable and all(clearly_unsuitable(s, tube) for s in sticks):
            return scene
    raise InputError(f"no evaluation instance of that kind near seed {seed}")
