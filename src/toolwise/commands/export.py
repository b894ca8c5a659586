"""``toolwise export PROBLEM --out DIR``: an instance as PDDL, for another planner.

It writes ``domain.pddl`` and ``problem.pddl``: the learned domain (from
``--knowledge``; the a-priori actions without it) and the task of instance
``--seed`` (or ``--scene``) as the robot perceives it at the start, with the
problem's goal. The problem lists every value a numeric planner needs,
groups' functions included (:func:`toolwise.strips.export.numeric`).
``--strips`` writes a classical task instead, with each comparison settled
into static facts for this instance (:func:`toolwise.strips.export.classical`),
for planners that refuse ``:functions`` (Fast Downward, pyperplan).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import TYPE_CHECKING

from toolwise.commands import flags

if TYPE_CHECKING:
    from toolwise.strips.domain import Domain, Problem
    from toolwise.world.scene import SceneSpec


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("problem", help="a built-in problem (see `toolwise problems`)")
    parser.add_argument(
        "--knowledge",
        metavar="FILE.json",
        help="what `toolwise learn` wrote (default: the a-priori actions only)",
    )
    parser.add_argument("--seed", type=flags.seed, default=0, help="the instance (default 0)")
    parser.add_argument("--scene", metavar="FILE.toml", help="export this scene instead")
    parser.add_argument(
        "--out", required=True, type=flags.out_folder, metavar="DIR", help="where to write"
    )
    parser.add_argument(
        "--strips",
        action="store_true",
        help="a classical task: comparisons settled into facts, no :functions",
    )
    parser.add_argument("--json", action="store_true", help="print what was written as JSON")


def run(args: argparse.Namespace) -> int:
    from toolwise.core.files import write_together
    from toolwise.problems import apriori_domain, get_problem, make_scene
    from toolwise.strips.pddl_write import domain_to_pddl, problem_to_pddl

    get_problem(args.problem)
    if args.knowledge is not None:
        from toolwise.agent.knowledge import KnowledgeBase

        domain = KnowledgeBase.load(args.knowledge).domain(args.problem)
    else:
        domain = apriori_domain(args.problem)
    scene = make_scene(args.scene) if args.scene else make_scene(args.problem, args.seed)
    task = instance_task(args.problem, domain, scene, strips=args.strips)
    out = Path(args.out)
    files = {
        out / "domain.pddl": domain_to_pddl(task.domain),
        out / "problem.pddl": problem_to_pddl(task),
    }
    write_together(files)  # type: ignore[arg-type]
    if args.json:
        print(json.dumps({"written": [str(p) for p in files], "strips": args.strips}))
    else:
        for path in files:
            print(path)
    return 0


def instance_task(problem: str, domain: Domain, scene: SceneSpec, *, strips: bool) -> Problem:
    """The task of ``scene`` over ``domain`` as the robot first perceives it, made
    ready for a numeric planner or, with ``strips``, a classical one."""
    from toolwise.executor.tasks import task_for
    from toolwise.perception.abstract import abstract_state
    from toolwise.problems import get_problem
    from toolwise.strips.export import classical, numeric
    from toolwise.world.sim import Simulator

    state = abstract_state(scene, Simulator(scene).observe())
    task = task_for(scene, domain, ", ".join(get_problem(problem).goal(scene)), state)
    return classical(task) if strips else numeric(task)
