"""How a tool was used in a novel behaviour: the shared vocabulary of the learning path.

The Observer reads it off the demonstration, the learned action stores it,
and whatever carries the action out (an experiment, ``attempt``, ``solve``)
dispatches on it. Nothing dispatches on a problem's name or an object's kind.
"""

from __future__ import annotations

from enum import Enum


class ToolUse(Enum):
    """The ways a novel behaviour used its tool.

    * ``HELD``: the robot holds the tool, and the tool moves another object
      (a stick pushes the reward out of a tube);
    * ``MOVED``: the tool is itself what the behaviour moved; the robot
      pushes it with its open fingers (a ramp pushed against a platform);
    * ``CARRIES``: the tool carries the objects the effects are about (the
      loads on a tray);
    * ``SUPPORT``: the effects are about the robot itself, which got there
      over the tool (up a ramp onto a platform).
    """

    HELD = "held"
    MOVED = "moved"
    CARRIES = "carries"
    SUPPORT = "support"
