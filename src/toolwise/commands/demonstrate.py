"""``toolwise demonstrate PROBLEM``: the rival solves an instance; record what is seen."""

from __future__ import annotations

import argparse
import json
import sys

from toolwise.commands import flags
from toolwise.core.files import write_text


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("problem", help="a built-in problem with a rival")
    parser.add_argument("--seed", type=flags.seed, default=0, help="instance and randomness")
    parser.add_argument(
        "--out",
        type=flags.out_file(".json"),
        metavar="TRACE.json",
        help="write the observed trace here",
    )
    parser.add_argument(
        "--video", type=flags.out_file(".mp4"), metavar="FILE.mp4", help="record the demonstration"
    )
    parser.add_argument(
        "--noise",
        type=flags.real(0.0, 0.05),
        default=0.0,
        metavar="SIGMA",
        help="positioning noise of the observations, metres",
    )
    parser.add_argument(
        "--every",
        type=flags.real(0.0, 10.0, above=True),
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
    from toolwise.problems.demonstration import demonstrate

    done = demonstrate(args.problem, args.seed, args.noise, args.every, args.watcher, args.video)
    outcome, states = done.outcome, done.trace["states"]
    if args.out:
        write_text(args.out, json.dumps(done.trace))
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
