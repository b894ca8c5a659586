"""``toolwise demo [PROBLEM]``: the whole pipeline on one problem, in a few minutes.

First the gap: with its a-priori actions the robot cannot reach the goal of
the demonstration's instance (the reward in the tube, or up on the
platform), and the planner says why. Then ``toolwise learn PROBLEM`` with
its defaults (watch the rival, explain, learn the tool's primitives,
experiment, generalise, incorporate), and three new instances solved with
the learned actions. It prints a short summary and where the report is.
The stick and tube is the default; ``toolwise demo ramp`` shows the ramp,
``toolwise demo hook-tube`` the hook (from its ``DEMO_SEED``: on instance 0
no hook will do, so there is nothing for the rival to show).
"""

from __future__ import annotations

import argparse
import json

from toolwise.commands import flags

SOLVE_SEEDS = (101, 102, 103)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "problem", nargs="?", default="stick-tube", help="a built-in problem (default %(default)s)"
    )
    parser.add_argument(
        "--out",
        type=flags.out_folder,
        metavar="DIR",
        help="report folder (default toolwise-demo, or toolwise-demo-PROBLEM)",
    )
    parser.add_argument(
        "--seed",
        type=flags.seed,
        default=None,
        help="the demonstration's instance (default: the problem's DEMO_SEED, else 0)",
    )
    parser.add_argument("--no-video", action="store_true", help="do not render videos")
    parser.add_argument("--json", action="store_true", help="print a JSON summary on stdout")
    parser.add_argument("--quiet", action="store_true", help="no progress messages")


def run(args: argparse.Namespace) -> int:
    from toolwise.commands.learn import learn_into
    from toolwise.core.files import check_output_folder
    from toolwise.problems import get_problem

    # A problem may name the instance its demo watches (one where the rival can show it).
    seed = getattr(get_problem(args.problem), "DEMO_SEED", 0) if args.seed is None else args.seed
    gap = apriori_gap(args.problem, seed)
    if not (args.json or args.quiet):
        print(f"toolwise demo: the {args.problem} problem (Brown & Sammut 2007)\n")
        print("With its a-priori actions the robot has no plan to reach the goal:")
        for part in gap.split("; "):
            print(f"  - {part}")
        print("\nIt watches a rival do it, and learns.\n", flush=True)
    out = args.out or check_output_folder(
        "toolwise-demo" if args.problem == "stick-tube" else f"toolwise-demo-{args.problem}",
        "--out",
    )
    learn_args = argparse.Namespace(
        problem=args.problem,
        seed=seed,
        out=out,
        noise=0.0,
        experiments=None,  # learn's default: designed where the problem can make the tool
        max_experiments=None,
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
    for novel in (s for s in summary["explanation"] if s["kind"] == "novel"):
        print(
            f"\nNovel behaviour seen: {novel['name']}, effects {', '.join(novel['effects'])} "
            f"(tool use: {novel['use']})"
        )
    from toolwise.viz.report import counted

    print(f"{len(summary['primitives'])} tool primitives, {counted(summary)}")
    for action in summary["novel_actions"]:
        print(f"\nLearned clause for {action['name']}:  {action['clause'][0]}")
        print(f"\n{action['pddl']}")
    if not summary["novel_actions"]:
        print("Nothing was learned.")
        return 1
    for s in summary["solved"]:
        tool = s["tried"][-1] if s["tried"] else "-"
        print(f"new instance {s['seed']}: {s['answer']} with {tool}")
    print(f"\nIt took {summary['timings']['total_s']:.0f} s. The report: {summary['report']}")
    return 0


def apriori_gap(problem: str, seed: int) -> str:
    """Why the a-priori actions alone reach no goal on the demonstration's instance."""
    from toolwise.core.errors import PlanningFailure
    from toolwise.executor.tasks import task_for
    from toolwise.perception.abstract import abstract_state
    from toolwise.planning.base import Budget, get_planner
    from toolwise.problems import apriori_domain, get_problem, make_scene
    from toolwise.world.sim import Simulator

    scene = make_scene(problem, seed)
    state = abstract_state(scene, Simulator(scene).observe())
    goal = ", ".join(get_problem(problem).goal(scene))
    task = task_for(scene, apriori_domain(problem), goal, state)
    try:
        get_planner("auto").solve(task, Budget(time_s=30))
    except PlanningFailure as exc:
        return str(exc.info.get("reason", exc))
    return "a plan exists with the a-priori actions"
