"""``toolwise demo``: what toolwise can do today, on the stick-and-tube problem.

Until the learning pipeline exists, the demo shows the starting point of the
paper: the robot's a-priori actions cannot get the reward out of the tube,
and the planner says exactly why. That is the gap a tool action must fill.
"""

from __future__ import annotations

import argparse
import json

from toolwise.core.errors import PlanningFailure
from toolwise.planning.base import Budget, get_planner
from toolwise.problems import stick_tube


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print a JSON summary on stdout")


def run(args: argparse.Namespace) -> int:
    domain = stick_tube.apriori_domain()
    problem = stick_tube.default_problem(domain)
    planner = get_planner("auto")
    try:
        plan = planner.solve(problem, Budget(time_s=30))
        outcome, reason = "plan", None
        steps = plan.text()
    except PlanningFailure as exc:
        outcome, reason, steps = "no-plan", str(exc.info.get("reason", exc)), None
    if args.json:
        print(
            json.dumps(
                {
                    "problem": stick_tube.NAME,
                    "actions": [a.signature() for a in domain.actions],
                    "goal": [str(g) for g in problem.goal],
                    "outcome": outcome,
                    "plan": steps,
                    "reason": reason,
                }
            )
        )
        return 0
    print("toolwise demo: the stick-and-tube problem (Brown & Sammut 2007)\n")
    print("The robot's a-priori actions:\n")
    for action in domain.actions:
        print("  " + action.describe().replace("\n", "\n  "))
    facts = ", ".join(sorted(str(a) for a in problem.init.atoms))
    print(f"\nThe world: {facts}")
    print(f"The goal:  {', '.join(str(g) for g in problem.goal)}\n")
    if steps is not None:
        print("A plan: " + ", ".join(steps))
        return 0
    print("No plan exists with these actions. Why:")
    for part in (reason or "").split("; "):
        print(f"  - {part}")
    print("\nThe robot needs a new action that takes the reward out of the tube.")
    print("Learning it from a rival's demonstration is what the rest of toolwise is for.")
    return 0
