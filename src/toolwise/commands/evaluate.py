"""``toolwise evaluate PROBLEM --knowledge FILE --episodes N``: solve held-out instances.

Every fifth instance has no suitable tool by the problem's ground truth
(``problems/*/truth.py``: for the stick and tube, every stick shorter than
the tube or wider than its opening; for the ramp, no ramp wide, gentle and
high enough; for the tray, no tray upright, rimmed and with a place for
every load); the others have at least one that will do. The instances are
drawn by the problem's generator and sorted by the ground truth, which
grades the run and which the robot never sees. Episodes run in parallel
processes (``--workers``), each loading the knowledge file.
"""

from __future__ import annotations

import argparse
import json
import statistics
from typing import Any

from toolwise.commands import flags

UNSOLVABLE_EVERY = 5


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "problem", help="a built-in problem with a ground truth (stick-tube, ramp, tray)"
    )
    parser.add_argument(
        "--knowledge", required=True, metavar="FILE.json", help="what `toolwise learn` wrote"
    )
    parser.add_argument("--episodes", type=flags.count(1, 100_000), default=50, metavar="N")
    parser.add_argument("--seed", type=flags.seed, default=0, help="the first held-out instance")
    parser.add_argument(
        "--workers", type=flags.count(1, 64), default=2, metavar="K", help="processes"
    )
    parser.add_argument("--json", action="store_true", help="print a JSON summary")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")


def run(args: argparse.Namespace) -> int:
    from concurrent.futures import ProcessPoolExecutor, as_completed

    from toolwise.agent.knowledge import KnowledgeBase
    from toolwise.core.errors import InputError
    from toolwise.problems import evaluation_scene

    kb = KnowledgeBase.load(args.knowledge)  # fail here, once, if it is bad
    if not any(a.problem == args.problem for a in kb.learned):
        raise InputError(f"{args.knowledge}: nothing is learned for {args.problem} in it")
    evaluation_scene(args.problem, args.seed, True)  # and here if it cannot be graded
    jobs = [
        (args.knowledge, args.problem, args.seed + k, (k + 1) % UNSOLVABLE_EVERY != 0)
        for k in range(args.episodes)
    ]
    rows: list[dict[str, Any]] = []
    progress = None if (args.quiet or args.json) else _bar(len(jobs))
    with ProcessPoolExecutor(max_workers=args.workers) as pool:
        futures = [pool.submit(episode, *job) for job in jobs]
        for future in as_completed(futures):
            rows.append(future.result())
            if progress is not None:
                progress()
    rows.sort(key=lambda r: r["episode_seed"])
    solvable = [r for r in rows if r["solvable"]]
    unsolvable = [r for r in rows if not r["solvable"]]
    summary = {
        "problem": args.problem,
        "episodes": len(rows),
        "solvable": len(solvable),
        "unsolvable": len(unsolvable),
        "success_rate": _rate([r["success"] for r in solvable]),
        "correct_no_tool_rate": _rate([r["answer"] == "no suitable tool" for r in unsolvable]),
        "mean_wall_time_s": statistics.fmean(r["wall_time_s"] for r in rows),
        "mean_sim_time_s": statistics.fmean(r["sim_time_s"] for r in rows),
        "failures": [
            f"{r['episode_seed']}: {r['answer']}: {r['reason']}"
            for r in rows
            if r["success"] != r["solvable"]
            or (not r["solvable"] and r["answer"] != "no suitable tool")
        ],
        "runs": rows,
    }
    if args.json:
        print(json.dumps(summary))
    else:
        print(
            f"{len(solvable)} solvable instances: success rate {summary['success_rate']:.2f}\n"
            f"{len(unsolvable)} with no suitable tool: correct 'no suitable tool' "
            f"{summary['correct_no_tool_rate']:.2f}\n"
            f"mean wall time {summary['mean_wall_time_s']:.1f} s per instance"
        )
        for line in summary["failures"]:
            print(f"  {line}")
    return 0


def episode(knowledge: str, problem: str, seed: int, solvable: bool) -> dict[str, Any]:
    """Solve one held-out instance (in a worker process)."""
    from toolwise.agent.knowledge import KnowledgeBase
    from toolwise.agent.solve import SolveResult, solve
    from toolwise.core.errors import KnowledgeError, SimulationError, ToolwiseError
    from toolwise.problems import evaluation_scene

    kb = KnowledgeBase.load(knowledge)
    scene = evaluation_scene(problem, seed, solvable)
    try:
        result = solve(kb, problem, seed, scene=scene)
    except SimulationError as exc:
        result = SolveResult(False, "failed", f"the simulation diverged: {exc}", seed)
    except KnowledgeError:
        raise
    except ToolwiseError as exc:  # one episode's failure is that episode's, not the run's
        result = SolveResult(False, "failed", f"{type(exc).__name__}: {exc}", seed)
    row = result.to_json()
    row.update({"episode_seed": seed, "solvable": solvable})
    return row


def _rate(flags: list[bool]) -> float | None:
    return sum(flags) / len(flags) if flags else None


def _bar(total: int):  # type: ignore[no-untyped-def]
    from rich.progress import Progress

    progress = Progress(transient=True, console=None)
    task = progress.add_task("solving", total=total)
    progress.start()
    done = [0]

    def step() -> None:
        done[0] += 1
        progress.advance(task)
        if done[0] >= total:
            progress.stop()

    return step
