"""``toolwise solve PROBLEM --knowledge FILE``: a new instance, solved with what was learned.

The instance is the problem's generator's ``--seed``, a held-out instance as
``toolwise evaluate`` draws it (``--instance N``, its episode N, to watch one it
graded), or a scene file. The robot judges each candidate tool against the
learned action's precondition, plans with one that satisfies it (the widest
margin first), and executes with monitoring and repair; when no tool
satisfies the precondition it says so, and why, and does not try.
With ``--create`` it makes one that does instead (:mod:`toolwise.agent.create`),
places it where the problem's tools lie, and solves with it.
"""

from __future__ import annotations

import argparse
import json
import sys

from toolwise.commands import flags


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("problem", help="a built-in problem (stick-tube, ramp, tray, hook-tube)")
    parser.add_argument(
        "--knowledge", required=True, metavar="FILE.json", help="what `toolwise learn` wrote"
    )
    # None when not given, so that --instance can tell it was not.
    parser.add_argument(
        "--seed", type=flags.seed, help="the instance to solve, and the randomness (default: 1)"
    )
    parser.add_argument(
        "--instance",
        type=flags.seed,
        metavar="N",
        help="held-out instance N, as `toolwise evaluate` draws it (its episode N)",
    )
    parser.add_argument("--scene", metavar="FILE.toml", help="solve this scene instead")
    parser.add_argument(
        "--video", type=flags.out_file(".mp4"), metavar="FILE.mp4", help="record the run"
    )
    parser.add_argument(
        "--create",
        action="store_true",
        help="when no tool at hand will do, make one that meets the learned precondition",
    )
    parser.add_argument("--json", action="store_true", help="print a JSON summary")
    parser.add_argument("--quiet", action="store_true", help="no progress messages")


def run(args: argparse.Namespace) -> int:
    from toolwise.agent.knowledge import KnowledgeBase
    from toolwise.agent.solve import solve
    from toolwise.core.errors import InputError
    from toolwise.problems import get_problem

    get_problem(args.problem)  # a name mistyped is named as such, before the knowledge
    if args.instance is not None and (args.seed is not None or args.scene):
        raise InputError(
            "--instance N is an instance with its own randomness: not with --seed or --scene"
        )
    kb = KnowledgeBase.load(args.knowledge)

    def say(text: str) -> None:
        if not (args.quiet or args.json):
            print(text, file=sys.stderr, flush=True)

    scene, seed = None, 1 if args.seed is None else args.seed
    if args.scene:
        from toolwise.problems import make_scene

        scene = make_scene(args.scene)
    elif args.instance is not None:
        from toolwise.problems import natural_instance

        scene, seed = natural_instance(args.problem, args.instance), args.instance
    result = solve(
        kb, args.problem, seed, video=args.video, scene=scene, progress=say, create=args.create
    )
    if args.json:
        print(json.dumps(result.to_json()))
    else:
        for t in result.tools:
            print(f"{t.tool}: {t.why}" + (f" (margin {t.margin:.2f})" if t.satisfies else ""))
        if result.made is not None:
            sizes = ", ".join(f"{k} {v:.3f}" for k, v in result.made["attributes"].items())
            print(f"made {result.made['name']}, a {result.made['kind']}: {sizes}")
        if result.success:
            print(f"solved with {result.tried[-1]}: {', '.join(result.plan)}")
            print(f"{result.sim_time_s:.1f} s simulated, {result.repairs} repairs")
    if not result.success:
        print(f"toolwise solve: {result.answer}: {result.reason}", file=sys.stderr)
        return 1
    return 0
