"""``toolwise export DOMAIN PROBLEM --out DIR``: a task as PDDL for other planners.

It reads a domain and a problem (the ``domain.pddl`` that ``toolwise learn``
wrote, and an instance from ``toolwise problems PROBLEM --pddl``) and writes
``DIR/domain.pddl`` and ``DIR/problem.pddl``:

* by default a numeric task, for ENHSP and other numeric planners, with the
  value of every group's function written out
  (:func:`toolwise.strips.export.numeric`);
* with ``--strips`` a classical task, with each comparison settled into
  static facts for this problem (:func:`toolwise.strips.export.classical`),
  for planners that refuse ``:functions`` (Fast Downward, pyperplan).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from toolwise.commands import flags


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("domain", metavar="DOMAIN.pddl", help="a PDDL domain")
    parser.add_argument("problem", metavar="PROBLEM.pddl", help="a PDDL problem of that domain")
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
    from toolwise.strips.export import classical, numeric
    from toolwise.strips.pddl_read import load_domain, load_problem
    from toolwise.strips.pddl_write import domain_to_pddl, problem_to_pddl

    task = load_problem(args.problem, load_domain(args.domain))
    task = classical(task) if args.strips else numeric(task)
    out = Path(args.out)
    files: dict[Path, str] = {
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
