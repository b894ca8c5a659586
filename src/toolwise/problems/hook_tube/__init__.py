"""The hook problem: a reward lies in a tube closed at its far end.

A stick can only push the reward further in. It comes out only pulled, by a
hook whose tip passes beside it and catches it from behind: held with the
tip toward the reward, the tip short enough to pass in the gap beside it and
long enough to catch it. The a-priori actions are in ``apriori.pddl``, the
scenes in :mod:`.scene`, and the rival that knows how in :mod:`.rival`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from toolwise.world.scene import SceneSpec

NAME = "hook-tube"
DESCRIPTION = "a reward in a tube closed at its far end; sticks and hooks lie around"
DEMO_SEED = 1  # `toolwise demo hook-tube` watches this instance: on 0 no hook will do


def goal(scene: SceneSpec) -> list[str]:
    """Return what the rival achieves in ``scene``: holding the reward."""
    return ["holding(robot,reward)"]
