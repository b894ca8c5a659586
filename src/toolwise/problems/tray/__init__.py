"""The tray problem: carry five small objects to the other room in one trip.

Only a suitable tray, the right way up, carries them all at once. The
a-priori actions are in ``apriori.pddl``, the scenes in :mod:`.scene`, and
the rival that knows how in :mod:`.rival`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from toolwise.world.scene import SceneSpec


NAME = "tray"
DESCRIPTION = "five small objects to carry to the other room in one trip; trays lie around"


def goal(scene: SceneSpec) -> list[str]:
    """Return what the rival achieves in ``scene``: every load in the other room."""
    from toolwise.world.objects import Kind

    loads = sorted(o.name for o in scene.of_kind(Kind.BOX))
    return [f"at({name},{scene.rooms[-1].name})" for name in loads]
