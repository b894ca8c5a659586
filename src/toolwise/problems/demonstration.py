"""Run a problem's rival on an instance and record what the watching learner sees.

This is the environment's side of a demonstration: the rival acts in the
simulator, and the trace holds only the abstract states the learner
observes (restricted to the problem's a-priori predicates), with the
problem's goal. ``toolwise demonstrate`` writes it; ``toolwise attempt``
explains it to find the novel behaviour to try.
"""

from __future__ import annotations

import importlib
from contextlib import ExitStack
from dataclasses import dataclass
from typing import Any

import numpy as np

from toolwise.core.errors import InputError
from toolwise.executor.behaviours import Context, Outcome
from toolwise.executor.calibration import default_primitives
from toolwise.executor.drive import settled
from toolwise.executor.recorder import RecordingRobot
from toolwise.perception.abstract import abstract_state
from toolwise.problems import apriori_domain, get_problem, make_scene
from toolwise.world.sim import SimConfig, Simulator

WATCHER_READINGS = 8  # positions averaged per recorded state (sixteen under noise)
RIVALS = {
    "stick-tube": "toolwise.problems.stick_tube.rival",
    "ramp": "toolwise.problems.ramp.rival",
    "tray": "toolwise.problems.tray.rival",
    "hook-tube": "toolwise.problems.hook_tube.rival",
}


@dataclass
class Demonstration:
    """What a demonstration run gave: the rival's outcome, the trace, and sim time."""

    outcome: Outcome
    trace: dict[str, Any]
    sim_time_s: float


def demonstrate(
    problem: str,
    seed: int = 0,
    noise: float = 0.0,
    every: float = 0.1,
    watcher: bool = True,
    video: str | None = None,
) -> Demonstration:
    """Run ``problem``'s rival on instance ``seed`` and return the recorded trace."""
    if problem not in RIVALS:
        known = ", ".join(sorted(RIVALS))
        raise InputError(f"no rival for {problem!r} yet (rivals: {known})")
    rival = importlib.import_module(RIVALS[problem])
    scene = make_scene(problem, seed)
    predicates = [sig.name for sig in apriori_domain(problem).predicates]
    sim = Simulator(scene, SimConfig(gps_sigma=noise, seed=seed, watcher=watcher))
    with ExitStack() as stack:
        on_frame = None
        if video:
            from toolwise.world.render import record_video

            on_frame = record_video(stack, sim, video)
        # The learner watches standing by: it perceives each moment from several readings.
        robot = RecordingRobot(sim, every, on_frame, readings=WATCHER_READINGS)
        robot.log.append(settled(sim, WATCHER_READINGS))
        ctx = Context(robot, scene, default_primitives(), np.random.default_rng(seed))
        outcome = rival.demonstrate(ctx)
        robot.log.append(settled(sim, WATCHER_READINGS))
    states = [
        {
            "t": s.time,
            "atoms": sorted(
                str(a) for a in abstract_state(scene, s, predicates, attributes=False).atoms
            ),
        }
        for s in robot.log
    ]
    trace = {
        "problem": problem,
        "objects": {o.name: o.kind.value for o in scene.objects},
        "goal": get_problem(problem).goal(scene),
        "states": states,
    }
    return Demonstration(outcome, trace, sim.time)
