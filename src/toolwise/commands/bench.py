"""``toolwise bench NAME``: run a benchmark and print ratios against its peers."""

from __future__ import annotations

import argparse
import importlib
import json
import sys
from pathlib import Path
from typing import Any

from toolwise.commands import flags
from toolwise.core.errors import InputError

BENCHMARKS = (
    "plan",
    "ground",
    "sim",
    "rrt",
    "executor",
    "attempt",
    "ramp",
    "obstacles",
    "tray",
    "ilp",
    "experiments",
    "faults",
    "boundary",
    "designed",
)
# Benchmarks that need an optional extra, which `bench all` leaves out.
OPTIONAL = ("rl",)
# The benchmarks made of independent runs, which --backend may spread (the
# others time things, and stay on this machine).
SWEEPS = ("faults", "boundary", "designed")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("name", choices=[*BENCHMARKS, *OPTIONAL, "all"], help="which benchmark")
    parser.add_argument(
        "problem",
        nargs="?",
        default="stick-tube",  # the one default a problem-less benchmark sees
        help="the problem a `boundary` sweep measures (default: %(default)s)",
    )
    parser.add_argument("--json", action="store_true", help="print the figures as JSON")
    parser.add_argument(
        "--repeats",
        type=flags.count(1, 1000),
        default=10,
        metavar="K",
        help="whole-process runs per peer and task (default: %(default)s)",
    )
    flags.add_backend(parser, what="a sweep's runs (faults, boundary, designed)")
    parser.add_argument(
        "--steps",
        type=flags.count(1, 100_000_000),
        default=None,
        metavar="N",
        help="PPO's training budget in environment steps, for `bench rl` (default: 100000)",
    )
    parser.add_argument(
        "--suite",
        default=None,
        metavar="DIR",
        help="`bench plan` also on a folder of IPC domains, such as pyperplan's benchmarks/",
    )
    parser.add_argument(
        "--suite-tasks",
        type=flags.count(1, 10_000),
        default=None,
        metavar="K",
        help="the first K problems of each of the suite's domains (default: 3)",
    )
    parser.add_argument("--quiet", action="store_true", help="no progress on stderr")


def run(args: argparse.Namespace) -> int:
    if args.problem != "stick-tube" and args.name != "boundary":
        raise InputError(f"only `bench boundary` takes a problem (got {args.problem!r})")
    if args.name not in (*SWEEPS, "all") and (args.backend != "process" or args.address):
        raise InputError(f"`bench {args.name}` times its work here: --backend is for the sweeps")
    if args.steps is not None and args.name != "rl":
        raise InputError("--steps is PPO's training budget: use it with `bench rl`")
    if args.suite is not None and args.name != "plan":
        raise InputError("--suite is a folder of IPC domains for `bench plan`")
    if args.suite_tasks is not None and args.suite is None:
        raise InputError("--suite-tasks says how many of the --suite's problems to take")
    names = BENCHMARKS if args.name == "all" else (args.name,)
    reports: dict[str, Any] = {}
    for name in names:
        reports[name] = _run_one(name, args)
    if args.json:
        print(json.dumps(reports[names[0]] if len(names) == 1 else reports, indent=2))
    return 0


def _run_one(name: str, args: argparse.Namespace) -> dict[str, Any]:
    if name == "plan":
        from toolwise.bench import plan

        config = plan.BenchConfig(
            repeats=args.repeats,
            suite=None if args.suite is None else Path(args.suite),
            suite_tasks=args.suite_tasks or plan.SUITE_TASKS,
        )
        suite = plan.find_suite(config)  # read once: the bar's total, then the run
        report: dict[str, Any] = _with_progress(
            lambda say: plan.run_benchmark(config, say, suite),
            args.quiet,
            total=plan.task_count(config, suite),
        )
        if not args.json:
            print(plan.render_table(report))
        return report
    if name == "rl":
        from toolwise.bench import rl

        rl.check_installed()  # before any work
        steps = args.steps or rl.STEPS
        report = _with_progress(
            lambda say: rl.run_benchmark(say, steps=steps, where=flags.where(args)),
            args.quiet,
            total=3 + rl.INSTANCES,
        )
        if not args.json:
            print(rl.render_table(report))
        return report
    if name not in BENCHMARKS:
        raise InputError(f"unknown benchmark {name!r}")
    module = importlib.import_module(f"toolwise.bench.{name}")
    if name == "boundary":
        from toolwise.problems import get_problem

        get_problem(args.problem)  # a bad name fails before any work
        size = module.sweep_size(args.problem)
        if not size:
            raise InputError(f"the {args.problem} problem has no boundary sweep yet")
        report = _with_progress(
            lambda say: module.run_benchmark(args.problem, progress=say, where=flags.where(args)),
            args.quiet,
            total=1 + size,
        )
        if not args.json:
            print(module.render_table(report))
        return report
    total = {
        "executor": 100,
        "attempt": 90,
        "ramp": 48,
        "obstacles": 44,
        "tray": 32,
        "ilp": 9,
        "experiments": 6,
        "ground": 4,
        "faults": 1 + 6 * 30,
        "designed": 4 + 12,
    }.get(name, 3)
    spread = {"where": flags.where(args)} if name in SWEEPS else {}
    report = _with_progress(
        lambda say: module.run_benchmark(progress=say, **spread), args.quiet, total=total
    )
    if not args.json:
        print(module.render_table(report))
    return report


def _with_progress(work: Any, quiet: bool, total: int) -> dict[str, Any]:
    if quiet:
        return work(lambda _: None)  # type: ignore[no-any-return]
    from rich.progress import Progress

    with Progress(transient=True, console=_stderr_console()) as bar:
        task = bar.add_task("benchmark", total=total)

        def say(label: str) -> None:
            bar.update(task, advance=1, description=label)

        return work(say)  # type: ignore[no-any-return]


def _stderr_console() -> Any:
    from rich.console import Console

    return Console(file=sys.stderr)
