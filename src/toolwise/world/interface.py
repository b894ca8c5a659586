"""The narrow interface through which everything reaches the robot.

Behaviours and the Executor drive the robot only through this Protocol, as
the paper's robot was driven through Player. The simulator implements it; a
bridge to a real robot could implement it too.
"""

from __future__ import annotations

from typing import Protocol

from toolwise.core.primitive import PrimitiveState


class RobotInterface(Protocol):
    """Drive, grip, lift, observe and let time pass."""

    @property
    def time(self) -> float:
        """Seconds since the start of the episode."""
        ...

    def drive(self, v: float, omega: float) -> None:
        """Command forward speed ``v`` (m/s) and turn rate ``omega`` (rad/s)."""
        ...

    def set_gripper(self, closed: bool) -> None:
        """Close the fingers (grasping what is between them) or open them."""
        ...

    def set_lift(self, height: float) -> None:
        """Move the gripper's lift to ``height`` metres above the floor."""
        ...

    def observe(self) -> PrimitiveState:
        """Return the state as the robot senses it (with positioning noise, if any)."""
        ...

    def advance(self, duration: float) -> PrimitiveState:
        """Let ``duration`` seconds pass under the current commands; return the observation."""
        ...
