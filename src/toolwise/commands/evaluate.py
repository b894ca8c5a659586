"""``toolwise evaluate PROBLEM --knowledge FILE --episodes N``: solve held-out instances.

The instances are drawn as the problem's generator draws them, one seed
after another, with nothing filtered out (:func:`toolwise.problems.natural_instance`).
Each is graded by the problem's measured truth (``problems/*/truth.py``,
measured by ``toolwise bench boundary``), which the robot never sees:

* ``solvable``: some tool at hand will do; success is solving it;
* ``unsolvable``: no tool at hand will do; the right answer is "no suitable
  tool";
* ``ambiguous``: the best tool at hand lies inside the truth's uncertainty
  band, so neither answer is graded. Its outcomes are reported apart.

Episodes run in parallel processes (``--workers``), each loading the
knowledge file, or as Ray tasks (``--backend ray``, :mod:`toolwise.bench.backends`).
"""

from __future__ import annotations

import argparse
import json
import shlex
import statistics
from typing import Any

from toolwise.commands import flags


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "problem", help="a built-in problem with a ground truth (stick-tube, ramp, tray, hook-tube)"
    )
    parser.add_argument(
        "--knowledge", required=True, metavar="FILE.json", help="what `toolwise learn` wrote"
    )
    parser.add_argument("--episodes", type=flags.count(1, 100_000), default=50, metavar="N")
    parser.add_argument("--seed", type=flags.seed, default=0, help="the first held-out instance")
    flags.add_backend(parser, what="the episodes")
    parser.add_argument(
        "--create",
        action="store_true",
        help="where no tool at hand will do, let the robot make one (see `toolwise create`)",
    )
    parser.add_argument("--json", action="store_true", help="print a JSON summary")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")


def run(args: argparse.Namespace) -> int:
    from toolwise.agent.knowledge import KnowledgeBase
    from toolwise.core.errors import InputError
    from toolwise.problems import get_problem, grade, natural_instance

    get_problem(args.problem)  # a name mistyped is named as such, before the knowledge
    kb = KnowledgeBase.load(args.knowledge)  # fail here, once, if it is bad
    if not any(a.problem == args.problem for a in kb.learned):
        raise InputError(f"{args.knowledge}: nothing is learned for {args.problem} in it")
    grade(args.problem, natural_instance(args.problem, args.seed))  # and here if ungradable
    if args.create:
        from toolwise.problems import makeable

        if not makeable(args.problem):
            raise InputError(f"--create: the {args.problem} problem cannot make tools")
    jobs = [
        (args.knowledge, args.problem, args.seed + k, args.create) for k in range(args.episodes)
    ]
    from toolwise.bench.backends import run_jobs
    from toolwise.bench.runs import share

    progress = (lambda _: None) if (args.quiet or args.json) else _bar(len(jobs))
    rows: list[dict[str, Any]] = run_jobs(
        episode,
        jobs,
        flags.where(args),
        done=progress,
    )
    solvable = [r for r in rows if r["grade"] == "solvable"]
    unsolvable = [r for r in rows if r["grade"] == "unsolvable"]
    ambiguous = [r for r in rows if r["grade"] == "ambiguous"]
    failed = [r for r in solvable + unsolvable if _failed(r, args.create)]
    summary = {
        "problem": args.problem,
        "episodes": len(rows),
        "solvable": len(solvable),
        "unsolvable": len(unsolvable),
        "ambiguous": len(ambiguous),
        "success_rate": share([r["success"] for r in solvable]),
        "correct_no_tool_rate": share([r["answer"] == "no suitable tool" for r in unsolvable]),
        "ambiguous_solved_rate": share([r["success"] for r in ambiguous]),
        # With --create: of the instances where nothing at hand would do, the share
        # solved with a tool the robot made.
        "created_solved_rate": (
            share([r["success"] and r["made"] is not None for r in unsolvable])
            if args.create
            else None
        ),
        "made": sum(r["made"] is not None for r in rows),
        "mean_wall_time_s": statistics.fmean(r["wall_time_s"] for r in rows),
        "mean_sim_time_s": statistics.fmean(r["sim_time_s"] for r in rows),
        "failures": [
            f"{r['episode_seed']} ({r['grade']}): {r['answer']}: {r['reason']}" for r in failed
        ],
        "runs": rows,
    }
    if args.json:
        print(json.dumps(summary))
    else:
        print(
            f"{len(solvable)} solvable instances: success rate {_shown(summary['success_rate'])}\n"
            f"{len(unsolvable)} with no suitable tool: correct 'no suitable tool' "
            f"{_shown(summary['correct_no_tool_rate'])}\n"
            f"{len(ambiguous)} ambiguous (the best tool inside the truth's band): solved "
            f"{_shown(summary['ambiguous_solved_rate'])}\n"
            + (
                f"with --create, solved with a made tool where none at hand would do: "
                f"{_shown(summary['created_solved_rate'])} ({summary['made']} tools made)\n"
                if args.create
                else ""
            )
            + f"mean wall time {summary['mean_wall_time_s']:.1f} s per instance"
        )
        for line in summary["failures"]:
            print(f"  {line}")
        if failed:
            print(_watch(args.problem, args.knowledge, failed[0]["episode_seed"], args.create))
    return 0


def episode(knowledge: str, problem: str, seed: int, create: bool = False) -> dict[str, Any]:
    """Solve held-out instance ``seed`` and grade it (in a worker process)."""
    from toolwise.agent.knowledge import KnowledgeBase
    from toolwise.agent.solve import SolveResult, solve
    from toolwise.core.errors import KnowledgeError, SimulationError, ToolwiseError
    from toolwise.problems import grade, natural_instance

    kb = KnowledgeBase.load(knowledge)
    scene = natural_instance(problem, seed)
    try:
        result = solve(kb, problem, seed, scene=scene, create=create)
    except SimulationError as exc:
        result = SolveResult(False, "failed", f"the simulation diverged: {exc}", seed)
    except KnowledgeError:
        raise
    except ToolwiseError as exc:  # one episode's failure is that episode's, not the run's
        result = SolveResult(False, "failed", f"{type(exc).__name__}: {exc}", seed)
    row = result.to_json()
    row.update({"episode_seed": seed, "grade": grade(problem, scene)})
    return row


def _failed(row: dict[str, Any], create: bool) -> bool:
    """Whether a graded episode went wrong: a solvable one not solved; an unsolvable
    one not answered "no suitable tool" (with ``create``: not solved with a made tool)."""
    if row["grade"] == "solvable" or create:
        return not row["success"]
    return bool(row["answer"] != "no suitable tool")


def _watch(problem: str, knowledge: str, instance: int, create: bool) -> str:
    """The command that solves ``instance`` again, as its episode did, on video."""
    argv = ["toolwise", "solve", problem, "--knowledge", knowledge, "--instance", str(instance)]
    if create:
        argv.append("--create")
    argv += ["--video", f"instance{instance}.mp4"]
    return f"to watch instance {instance} again: {shlex.join(argv)}"


def _shown(rate: float | None) -> str:
    return "-" if rate is None else f"{rate:.2f}"


def _bar(total: int):  # type: ignore[no-untyped-def]
    from rich.progress import Progress

    progress = Progress(transient=True, console=None)
    task = progress.add_task("solving", total=total)
    progress.start()
    done = [0]

    def step(_: object) -> None:
        done[0] += 1
        progress.advance(task)
        if done[0] >= total:
            progress.stop()

    return step
