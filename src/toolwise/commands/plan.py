"""``toolwise plan DOMAIN PROBLEM``: plan with any back end and print the plan."""

from __future__ import annotations

import argparse
import sys
import time

from toolwise.core.errors import PlanningFailure, PlanningTimeout
from toolwise.planning.base import DEFAULT_PLANNER, PLANNERS, Budget, get_planner
from toolwise.strips.pddl_read import load_domain, load_problem


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("domain", help="PDDL domain file")
    parser.add_argument("problem", help="PDDL problem file")
    parser.add_argument(
        "--planner",
        default=DEFAULT_PLANNER,
        choices=sorted(PLANNERS),
        help="back end (default: %(default)s, the fastest in `toolwise bench plan`)",
    )
    parser.add_argument(
        "--timeout",
        type=float,
        default=60.0,
        metavar="S",
        help="give up after S seconds of planning (default: %(default)s)",
    )
    parser.add_argument(
        "--max-nodes",
        type=int,
        default=1_000_000,
        metavar="N",
        help="give up after N search nodes (default: %(default)s)",
    )
    parser.add_argument("--json", action="store_true", help="print a JSON summary on stdout")


def run(args: argparse.Namespace) -> int:
    started = time.perf_counter()
    domain = load_domain(args.domain)
    problem = load_problem(args.problem, domain)
    budget = Budget(time_s=args.timeout, max_nodes=args.max_nodes)
    planner = get_planner(args.planner)
    parse_s = time.perf_counter() - started
    if args.json:
        import json  # only when asked for: it is start-up time otherwise
    try:
        plan = planner.solve(problem, budget)
    except (PlanningFailure, PlanningTimeout) as exc:
        if args.json:
            outcome = "no-plan" if isinstance(exc, PlanningFailure) else "timeout"
            print(
                json.dumps(
                    {
                        "plan": None,
                        "outcome": outcome,
                        "reason": str(exc),
                        "planner": planner.name,
                        "parse_time_s": parse_s,
                        "time_s": time.perf_counter() - started - parse_s,
                    }
                )
            )
        print(f"toolwise plan: {exc}", file=sys.stderr)
        return 1
    if args.json:
        print(
            json.dumps(
                {
                    "plan": plan.text(),
                    "ordering": plan.sorted_ordering(),
                    "planner": plan.planner,
                    "nodes": plan.nodes,
                    "parse_time_s": parse_s,
                    "time_s": plan.time_s,
                }
            )
        )
    else:
        for step in plan.text():
            print(step)
    return 0
