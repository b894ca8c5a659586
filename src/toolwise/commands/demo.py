"""``toolwise demo``: the whole pipeline on the stick and tube, in a few minutes.

First the gap: with its a-priori actions the robot cannot get the reward out
of the tube, and the planner says why. Then ``toolwise learn stick-tube``
with its defaults (watch the rival, explain, learn the tool's primitives,
experiment, generalise, incorporate), and three new instances solved with
the learned action. It prints a short summary and where the report is.
"""

from __future__ import annotations

import argparse
import json

SOLVE_SEEDS = (101, 102, 103)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", default="toolwise-demo", metavar="DIR", help="report folder")
    parser.add_argument("--seed", type=int, default=0, help="the demonstration's instance")
    parser.add_argument("--no-video", action="store_true", help="do not render videos")
    parser.add_argument("--json", action="store_true", help="print a JSON summary on stdout")
    parser.add_argument("--quiet", action="store_true", help="no progress messages")


def run(args: argparse.Namespace) -> int:
    from toolwise.commands.learn import learn_into
    from toolwise.core.errors import PlanningFailure
    from toolwise.planning.base import Budget, get_planner
    from toolwise.problems import stick_tube

    domain = stick_tube.apriori_domain()
    problem = stick_tube.default_problem(domain)
    try:
        get_planner("auto").solve(problem, Budget(time_s=30))
        gap = "a plan exists with the a-priori actions"
    except PlanningFailure as exc:
        gap = str(exc.info.get("reason", exc))
    if not (args.json or args.quiet):
        print("toolwise demo: the stick-and-tube problem (Brown & Sammut 2007)\n")
        print("With its a-priori actions (pickup, drop) the robot has no plan to get the reward:")
        for part in gap.split("; "):
            print(f"  - {part}")
        print("\nIt watches a rival do it, and learns.\n", flush=True)
    learn_args = argparse.Namespace(
        problem="stick-tube",
        seed=args.seed,
        out=args.out,
        noise=0.0,
        experiments="informative",
        max_experiments=10,
        knowledge=None,
        no_video=args.no_video,
        json=args.json,
        quiet=args.quiet,
    )
    summary, _ = learn_into(learn_args, solve_seeds=SOLVE_SEEDS)
    summary["apriori_gap"] = gap
    if args.json:
        print(json.dumps(summary))
        return 0 if summary["novel_actions"] else 1
    novel = next(s for s in summary["explanation"] if s["kind"] == "novel")
    print(f"\nNovel behaviour seen: {novel['name']}, effects {', '.join(novel['effects'])}")
    print(f"{len(summary['primitives'])} tool primitives, {summary['n_experiments']} experiments")
    for action in summary["novel_actions"]:
        print(f"\nLearned clause:  {action['clause'][0]}")
        print(f"\n{action['pddl']}")
    if not summary["novel_actions"]:
        print("Nothing was learned.")
        return 1
    for s in summary["solved"]:
        tool = s["tried"][-1] if s["tried"] else "-"
        print(f"new instance {s['seed']}: {s['answer']} with {tool}")
    print(f"\nIt took {summary['timings']['total_s']:.0f} s. The report: {summary['report']}")
    return 0
