"""Calibrate the robot's motion primitives against the simulator.

Each primitive is run ``repeats`` times from rest, in an empty world, and its
displacement is recorded in the frame of its start pose. The mean is what the
RRT plans with; the spread says how far to trust it. Nothing is assumed from
the unicycle equations: :func:`~toolwise.motion.primitives.kinematic` is kept
only to show how far the real robot is from them.
"""

from __future__ import annotations

import functools

from toolwise.executor.drive import pose_of, run_primitive
from toolwise.motion.primitives import (
    ROBOT_PRIMITIVES,
    CalibratedPrimitive,
    Displacement,
    Primitive,
    mean_displacement,
    relative,
    spread_of,
)
from toolwise.world.interface import RobotInterface
from toolwise.world.scene import SceneSpec
from toolwise.world.sim import Simulator


def calibrate(
    primitives: tuple[Primitive, ...] = ROBOT_PRIMITIVES, repeats: int = 5
) -> tuple[CalibratedPrimitive, ...]:
    """Return each primitive with its measured mean and spread of displacement."""
    out = []
    for primitive in primitives:
        sim = Simulator(SceneSpec("calibration", ()))
        sim.advance(0.3)
        samples = [_one_run(sim, primitive) for _ in range(repeats)]
        out.append(
            CalibratedPrimitive(primitive, mean_displacement(samples), spread_of(samples), repeats)
        )
    return tuple(out)


@functools.lru_cache(maxsize=1)
def default_primitives() -> tuple[CalibratedPrimitive, ...]:
    """Return the calibrated robot primitives, measured once per process."""
    return calibrate()


def _one_run(robot: RobotInterface, primitive: Primitive) -> Displacement:
    start = pose_of(robot.observe(), "robot")
    end = pose_of(run_primitive(robot, primitive), "robot")
    return relative(start, end)
