"""``toolwise create PROBLEM --knowledge FILE --seed N``: the tool the robot would make.

When no object at hand satisfies a learned action's precondition, the robot
can make one (as a printer would): each attribute the precondition bounds is
set inside its bounds with room to spare, the rest as on a tool of that kind
at hand (:mod:`toolwise.agent.create`). This command prints that tool as a
scene spec's ``[[objects]]`` table, placed where the problem's tools lie, so
that it can be added to a scene of one's own. Exit 1 when nothing can be made.
"""

from __future__ import annotations

import argparse
import json
import sys

from toolwise.commands import flags

FIELDS = ("name", "kind", "x", "y", "yaw", "length", "width", "height", "mass", "colour")
SHAPE_FIELDS = ("rim", "upside_down", "tip", "closed")  # written when set


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "problem", help="a built-in problem that can make tools (stick-tube, ramp, tray, hook-tube)"
    )
    parser.add_argument(
        "--knowledge", required=True, metavar="FILE.json", help="what `toolwise learn` wrote"
    )
    parser.add_argument("--seed", type=flags.seed, default=1, help="the instance to make it for")
    parser.add_argument("--scene", metavar="FILE.toml", help="make it for this scene instead")
    parser.add_argument("--json", action="store_true", help="print a JSON summary")


def run(args: argparse.Namespace) -> int:
    from toolwise.agent.knowledge import KnowledgeBase
    from toolwise.agent.solve import tool_for
    from toolwise.core.errors import InputError
    from toolwise.problems import get_problem, make_scene, makeable

    get_problem(args.problem)
    kb = KnowledgeBase.load(args.knowledge)
    if not any(a.problem == args.problem for a in kb.learned):
        raise InputError(f"{args.knowledge}: nothing is learned for {args.problem} in it")
    if not makeable(args.problem):
        raise InputError(f"the {args.problem} problem cannot make tools")
    scene = make_scene(args.scene) if args.scene else None
    made, why, _ = tool_for(kb, args.problem, args.seed, scene)
    if args.json:
        print(json.dumps({"made": made.to_json() if made else None, "reason": why}))
    elif made is not None:
        print(f"# made for {made.action}, used with " + ", ".join(made.used_with.values()))
        print(to_toml(made.spec))
    if made is None:
        print(f"toolwise create: nothing can be made: {why}", file=sys.stderr)
        return 1
    return 0


def to_toml(spec: object) -> str:
    """An object as a scene spec's ``[[objects]]`` table (a tray's rim and orientation,
    a hook's tip and a tube's closed end too, where they are not the defaults)."""
    lines = ["[[objects]]"]
    for name in FIELDS + tuple(n for n in SHAPE_FIELDS if getattr(spec, n)):
        value = getattr(spec, name)
        if hasattr(value, "value"):  # an enum: the kind
            value = value.value
        if isinstance(value, bool):
            lines.append(f"{name} = {'true' if value else 'false'}")
        elif isinstance(value, str):
            lines.append(f'{name} = "{value}"')
        else:
            lines.append(f"{name} = {round(float(value), 4)}")
    return "\n".join(lines)
