"""A robot that records: every observation goes into a log, and into a video.

The Executor wraps the robot in :class:`RecordingRobot`, so behaviours stay
unaware of recording. It is itself a :class:`RobotInterface`.
"""

from __future__ import annotations

from collections.abc import Callable

from toolwise.core.primitive import PrimitiveState
from toolwise.executor.drive import settled
from toolwise.world.interface import RobotInterface

FrameSink = Callable[[], None]


class RecordingRobot:
    """Pass commands through to ``robot``; log each observation after time passes.

    With ``readings`` above one, what is logged is what a watcher perceives
    standing by: under noise an average of that many readings (twice as many,
    :func:`~toolwise.executor.drive.averaged`), without noise the reading as
    it is.
    """

    def __init__(
        self,
        robot: RobotInterface,
        every_s: float = 0.25,
        on_frame: FrameSink | None = None,
        frame_every_s: float = 0.1,
        readings: int = 1,
    ) -> None:
        self.robot = robot
        self.readings = readings
        self.every_s = every_s
        self.log: list[PrimitiveState] = []
        self._next = 0.0
        self._on_frame = on_frame
        self._frame_every = frame_every_s
        self._next_frame = 0.0

    @property
    def time(self) -> float:
        return self.robot.time

    def drive(self, v: float, omega: float) -> None:
        self.robot.drive(v, omega)

    def set_gripper(self, closed: bool) -> None:
        self.robot.set_gripper(closed)

    def set_lift(self, height: float) -> None:
        self.robot.set_lift(height)

    def observe(self) -> PrimitiveState:
        return self.robot.observe()

    def advance(self, duration: float) -> PrimitiveState:
        state = self.robot.advance(duration)
        if state.time >= self._next - 1e-9:
            self.log.append(state if self.readings == 1 else settled(self.robot, self.readings))
            self._next = state.time + self.every_s
        if self._on_frame is not None and state.time >= self._next_frame - 1e-9:
            self._on_frame()
            self._next_frame = state.time + self._frame_every
        return state
