"""``toolwise execute PROBLEM --goal ...``: plan with the a-priori actions and run it."""

from __future__ import annotations

import argparse
import json
import sys
from contextlib import ExitStack
from pathlib import Path


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("problem", help="a built-in problem or a scene spec .toml file")
    parser.add_argument("--seed", type=int, default=0, help="instance and randomness")
    parser.add_argument(
        "--goal", required=True, help='goal in the text syntax, e.g. "holding(robot,stick2)"'
    )
    parser.add_argument(
        "--noise",
        type=float,
        default=0.0,
        metavar="SIGMA",
        help="positioning noise, metres (default 0)",
    )
    parser.add_argument("--video", metavar="FILE.mp4", help="record the run")
    parser.add_argument("--trace", metavar="FILE.json", help="write the observed trace")
    parser.add_argument("--json", action="store_true", help="print a JSON summary")


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from toolwise.core.errors import InputError
    from toolwise.executor.calibration import default_primitives
    from toolwise.executor.domain import apriori_domain
    from toolwise.executor.executor import Executor
    from toolwise.executor.tasks import task_for
    from toolwise.perception.abstract import abstract_state
    from toolwise.problems import make_scene
    from toolwise.world.sim import SimConfig, Simulator

    if not 0 <= args.noise <= 0.05:
        raise InputError(f"--noise {args.noise}: give a sigma between 0 and 0.05 m")
    if args.video and Path(args.video).suffix.lower() != ".mp4":
        raise InputError(f"--video {args.video}: videos are written as .mp4")
    scene = make_scene(args.problem, args.seed)
    sim = Simulator(scene, SimConfig(gps_sigma=args.noise, seed=args.seed))
    domain = apriori_domain(scene.name, rooms=bool(scene.rooms))
    task = task_for(scene, domain, args.goal, abstract_state(scene, sim.observe()))
    with ExitStack() as stack:
        on_frame = None
        if args.video:
            from toolwise.world.render import record_video

            on_frame = record_video(stack, sim, args.video)
        executor = Executor(
            sim,
            scene,
            task,
            default_primitives(),
            np.random.default_rng(args.seed),
            on_frame=on_frame,
        )
        report = executor.run()
    if args.trace:
        report.trace.problem = scene.name
        Path(args.trace).write_text(json.dumps(report.trace.to_json()))
    if args.json:
        print(
            json.dumps(
                {
                    "success": report.success,
                    "reason": report.reason,
                    "plan": report.plan,
                    "executed": report.executed,
                    "repairs": report.repairs,
                    "events": report.events,
                    "sim_time_s": report.sim_time_s,
                    "wall_time_s": report.wall_time_s,
                }
            )
        )
    else:
        print(("reached " if report.success else "did not reach ") + args.goal)
        for action in report.executed:
            print(f"  {action}")
        print(
            f"{report.repairs} repairs, {report.sim_time_s:.1f} s simulated in "
            f"{report.wall_time_s:.1f} s ({report.reason})"
        )
    if not report.success:
        print(f"toolwise execute: {report.reason}", file=sys.stderr)
    return 0 if report.success else 1
