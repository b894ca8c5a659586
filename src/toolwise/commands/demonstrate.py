"""``toolwise demonstrate PROBLEM``: the rival solves an instance; record what is seen."""

from __future__ import annotations

import argparse
import json
import sys
from contextlib import ExitStack
from pathlib import Path

RIVALS = {
    "stick-tube": "toolwise.problems.stick_tube.rival",
    "ramp": "toolwise.problems.ramp.rival",
    "tray": "toolwise.problems.tray.rival",
}


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("problem", help="a built-in problem with a rival")
    parser.add_argument("--seed", type=int, default=0, help="instance and randomness")
    parser.add_argument("--out", metavar="TRACE.json", help="write the observed trace here")
    parser.add_argument("--video", metavar="FILE.mp4", help="record the demonstration")
    parser.add_argument(
        "--noise",
        type=float,
        default=0.0,
        metavar="SIGMA",
        help="positioning noise of the observations, metres",
    )
    parser.add_argument(
        "--every",
        type=float,
        default=0.1,
        metavar="S",
        help="seconds between recorded states (default %(default)s)",
    )
    parser.add_argument(
        "--watcher",
        action=argparse.BooleanOptionalAction,
        default=True,
        help="park the learner, a second robot, at the scene's watch place (default: on)",
    )
    parser.add_argument("--json", action="store_true", help="print a JSON summary")


def run(args: argparse.Namespace) -> int:
    import importlib

    import numpy as np

    from toolwise.core.errors import InputError
    from toolwise.executor.behaviours import Context
    from toolwise.executor.calibration import default_primitives
    from toolwise.executor.recorder import RecordingRobot
    from toolwise.perception.abstract import abstract_state
    from toolwise.problems import apriori_domain, get_problem, make_scene
    from toolwise.world.sim import SimConfig, Simulator

    if args.problem not in RIVALS:
        known = ", ".join(sorted(RIVALS))
        raise InputError(f"no rival for {args.problem!r} yet (rivals: {known})")
    if not 0 <= args.noise <= 0.05:
        raise InputError(f"--noise {args.noise}: give a sigma between 0 and 0.05 m")
    if not args.every > 0:
        raise InputError(f"--every {args.every}: give a positive number of seconds")
    rival = importlib.import_module(RIVALS[args.problem])
    scene = make_scene(args.problem, args.seed)
    domain = apriori_domain(args.problem)
    predicates = [sig.name for sig in domain.predicates]
    config = SimConfig(gps_sigma=args.noise, seed=args.seed, watcher=args.watcher)
    sim = Simulator(scene, config)
    with ExitStack() as stack:
        on_frame = None
        if args.video:
            from toolwise.world.render import record_video

            on_frame = record_video(stack, sim, args.video)
        robot = RecordingRobot(sim, args.every, on_frame)
        robot.log.append(sim.observe())
        ctx = Context(robot, scene, default_primitives(), np.random.default_rng(args.seed))
        outcome = rival.demonstrate(ctx)
        robot.log.append(sim.observe())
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
        "problem": args.problem,
        "objects": {o.name: o.kind.value for o in scene.objects},
        "goal": get_problem(args.problem).goal(scene),
        "states": states,
    }
    if args.out:
        Path(args.out).write_text(json.dumps(trace))
    if args.json:
        print(
            json.dumps(
                {
                    "success": outcome.success,
                    "reason": outcome.reason,
                    "states": len(states),
                    "sim_time_s": sim.time,
                    "out": args.out,
                }
            )
        )
    elif outcome.success:
        print(
            f"the rival solved {args.problem} instance {args.seed} in {sim.time:.1f} s; "
            f"{len(states)} states recorded" + (f" in {args.out}" if args.out else "")
        )
    if not outcome.success:
        print(f"toolwise demonstrate: the rival failed: {outcome.reason}", file=sys.stderr)
        return 1
    return 0
