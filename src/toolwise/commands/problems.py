"""``toolwise problems [PROBLEM]``: the built-in problems, and what their scenes contain.

With ``--pddl``, the instance ``--seed N`` of ``PROBLEM`` as a PDDL problem
for the learned domain (``--knowledge``; the a-priori actions without it):
its objects, what the robot perceives at the start, every value a numeric
planner needs (:func:`toolwise.strips.export.numeric`), and the goal.
"""

from __future__ import annotations

import argparse
import json
from typing import TYPE_CHECKING

from toolwise.commands import flags
from toolwise.problems import PROBLEMS, get_problem, make_scene
from toolwise.world.objects import ATTRIBUTE_UNITS

if TYPE_CHECKING:
    from toolwise.strips.domain import Domain, Problem
    from toolwise.world.scene import SceneSpec


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "problem", nargs="?", help="one problem (all of them by default; needed with --pddl)"
    )
    parser.add_argument("--pddl", action="store_true", help="print the instance as a PDDL problem")
    parser.add_argument(
        "--knowledge",
        metavar="FILE.json",
        help="with --pddl, the learned domain (default: the a-priori actions)",
    )
    parser.add_argument(
        "--seed", type=flags.seed, default=0, help="instance to describe (default 0)"
    )
    parser.add_argument(
        "--json", action="store_true", help="print each scene's objects and attributes as JSON"
    )


def run(args: argparse.Namespace) -> int:
    from toolwise.core.errors import InputError

    names = [args.problem] if args.problem else list(PROBLEMS)
    for name in names:
        get_problem(name)
    if args.pddl:
        if not args.problem:
            raise InputError("--pddl writes one instance: name its problem")
        print(_pddl(args.problem, args.seed, args.knowledge), end="")
        return 0
    if args.knowledge:
        raise InputError("--knowledge is the domain of --pddl")
    if not args.json:
        for name in names:
            print(f"{name:<12} {get_problem(name).DESCRIPTION}")
        return 0
    out = []
    for name in names:
        scene = make_scene(name, args.seed)
        out.append(
            {
                "problem": name,
                "description": get_problem(name).DESCRIPTION,
                "seed": args.seed,
                "robot": {"x_m": scene.robot.x, "y_m": scene.robot.y, "yaw_rad": scene.robot.yaw},
                "rooms": [r.name for r in scene.rooms],
                "objects": [
                    {
                        "name": o.name,
                        "kind": o.kind.value,
                        "x_m": o.x,
                        "y_m": o.y,
                        "z_m": o.z,
                        "yaw_rad": o.yaw,
                        "movable": o.movable,
                        "attributes": {
                            **{f"{k}_{ATTRIBUTE_UNITS[k]}": v for k, v in o.attributes().items()},
                            **o.symbols(),
                        },
                    }
                    for o in scene.objects
                ],
            }
        )
    print(json.dumps({"problems": out}, indent=2))
    return 0


def _pddl(problem: str, seed: int, knowledge: str | None) -> str:
    from toolwise.problems import apriori_domain
    from toolwise.strips.export import numeric
    from toolwise.strips.pddl_write import problem_to_pddl

    if knowledge is not None:
        from toolwise.agent.knowledge import KnowledgeBase

        domain = KnowledgeBase.load(knowledge).domain(problem)
    else:
        domain = apriori_domain(problem)
    return problem_to_pddl(numeric(instance_task(problem, domain, make_scene(problem, seed))))


def instance_task(problem: str, domain: Domain, scene: SceneSpec) -> Problem:
    """The task of ``scene`` over ``domain``, as the robot perceives it at the start."""
    from toolwise.executor.tasks import task_for
    from toolwise.perception.abstract import abstract_state
    from toolwise.world.sim import Simulator

    state = abstract_state(scene, Simulator(scene).observe())
    return task_for(scene, domain, ", ".join(get_problem(problem).goal(scene)), state)
