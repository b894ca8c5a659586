"""``toolwise execute PROBLEM --goal ...``: plan with the a-priori actions and run it."""

from __future__ import annotations

import argparse
import json
import sys
from contextlib import ExitStack

from toolwise.commands import flags
from toolwise.core.files import write_text


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("problem", help="a built-in problem or a scene spec .toml file")
    parser.add_argument("--seed", type=flags.seed, default=0, help="instance and randomness")
    parser.add_argument(
        "--goal", required=True, help='goal in the text syntax, e.g. "holding(robot,stick2)"'
    )
    parser.add_argument(
        "--noise",
        type=flags.real(0.0, 0.05),
        default=0.0,
        metavar="SIGMA",
        help="positioning noise, metres (default 0)",
    )
    parser.add_argument(
        "--video", type=flags.out_file(".mp4"), metavar="FILE.mp4", help="record the run"
    )
    parser.add_argument(
        "--trace",
        type=flags.out_file(".json"),
        metavar="FILE.json",
        help="write the observed trace",
    )
    parser.add_argument("--json", action="store_true", help="print a JSON summary")


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from toolwise.executor.calibration import default_primitives
    from toolwise.executor.domain import apriori_domain
    from toolwise.executor.executor import Executor
    from toolwise.executor.tasks import task_for
    from toolwise.perception.abstract import abstract_state
    from toolwise.problems import make_scene
    from toolwise.world.objects import Kind
    from toolwise.world.sim import SimConfig, Simulator

    scene = make_scene(args.problem, args.seed)
    sim = Simulator(scene, SimConfig(gps_sigma=args.noise, seed=args.seed))
    trays = any(o.kind is Kind.TRAY for o in scene.objects)
    domain = apriori_domain(scene.name, rooms=bool(scene.rooms), trays=trays)
    with flags.naming(f"--goal {args.goal}"):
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
        write_text(args.trace, json.dumps(report.trace.to_json()))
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
