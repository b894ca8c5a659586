"""``toolwise demonstrate PROBLEM``: the rival solves an instance; record what is seen."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path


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
    from toolwise.core.errors import InputError
    from toolwise.problems.demonstration import demonstrate

    if not 0 <= args.noise <= 0.05:
        raise InputError(f"--noise {args.noise}: give a sigma between 0 and 0.05 m")
    if not args.every > 0:
        raise InputError(f"--every {args.every}: give a positive number of seconds")
    done = demonstrate(args.problem, args.seed, args.noise, args.every, args.watcher, args.video)
    outcome, states = done.outcome, done.trace["states"]
    if args.out:
        Path(args.out).write_text(json.dumps(done.trace))
    if args.json:
        print(
            json.dumps(
                {
                    "success": outcome.success,
                    "reason": outcome.reason,
                    "states": len(states),
                    "sim_time_s": done.sim_time_s,
                    "out": args.out,
                }
            )
        )
    elif outcome.success:
        print(
            f"the rival solved {args.problem} instance {args.seed} in {done.sim_time_s:.1f} s; "
            f"{len(states)} states recorded" + (f" in {args.out}" if args.out else "")
        )
    if not outcome.success:
        print(f"toolwise demonstrate: the rival failed: {outcome.reason}", file=sys.stderr)
        return 1
    return 0
