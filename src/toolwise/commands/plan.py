"""``toolwise plan DOMAIN PROBLEM``: plan with any back end and print the plan."""

from __future__ import annotations

import argparse
import sys
import time

from toolwise.commands import flags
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
        type=flags.real(0.0, 1e6, above=True),
        default=60.0,
        metavar="S",
        help="give up after S seconds of planning (default: %(default)s)",
    )
    parser.add_argument(
        "--max-nodes",
        type=flags.count(1),
        default=1_000_000,
        metavar="N",
        help="give up after N search nodes (default: %(default)s)",
    )
    parser.add_argument("--json", action="store_true", help="print a JSON summary on stdout")


def run(args: argparse.Namespace) -> int:
    started = time.perf_counter()
    parse_s = 0.0
    planner = get_planner(args.planner)
    if args.json:
        import json  # only when asked for: it is start-up time otherwise
    try:
        try:
            _alarm(args.timeout)  # --timeout covers reading and grounding, not only the search
            domain = load_domain(args.domain)
            problem = load_problem(args.problem, domain)
            parse_s = time.perf_counter() - started
            left = max(1e-3, args.timeout - parse_s)
            plan = planner.solve(problem, Budget(time_s=left, max_nodes=args.max_nodes))
        finally:
            _alarm(0)  # nothing after the work is cut short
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


def _alarm(seconds: float) -> None:
    """Raise :class:`PlanningTimeout` wherever the command is once ``seconds`` have
    passed (0 cancels)."""
    import signal

    def expire(signum: int, frame: object) -> None:
        raise PlanningTimeout(f"gave up after the --timeout of {seconds:g} s")

    if hasattr(signal, "setitimer"):
        signal.signal(signal.SIGALRM, expire)
        signal.setitimer(signal.ITIMER_REAL, seconds)
