"""The ramp problem (monkey and bananas): a reward on a platform out of reach.

The robot can get up only by pushing a suitable ramp against the platform
and driving up it. The a-priori actions are in ``apriori.pddl``, the scenes
in :mod:`.scene`, and the rival that knows how in :mod:`.rival`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from toolwise.world.scene import SceneSpec


NAME = "ramp"
DESCRIPTION = "a reward on a platform out of reach; ramps lie around"


def goal(scene: SceneSpec) -> list[str]:
    """Return what the rival achieves in ``scene``: holding the reward."""
    return ["holding(robot,reward)"]
