"""``toolwise bench plan``: every planner back end against pyperplan, same run.

Tasks: the project's own domains (stick-tube with its a-priori actions, one
solvable goal and the unsolvable reward goal) and carry-N, a robot carrying
N balls one at a time between two rooms, for N from 4 to 20.

For each task and back end it measures

* in-process time: parse, ground and search inside this process;
* whole-process time: ``python -m toolwise plan`` as a user runs it, start-up
  included;

and, for pure STRIPS tasks, the same for pyperplan itself
(``python -m pyperplan -s gbf -H hff``). Whole-process runs are interleaved
between the peers after a warm-up run each, and toolwise's bytecode is
compiled first (as ``pip install`` does), so neither side pays for a cold
cache. Whole-process ratios compare the fastest of ``repeats`` runs: on a
shared machine interference only ever adds time, so the minimum is the
estimate of what a process costs (medians are reported beside it). The
target: the default back end takes at most 1.0x pyperplan's whole-process
time up to N = 12, and, given a folder of IPC domains (``--suite``, read by
:mod:`toolwise.bench.suite`), at most 1.0x as the median over the suite's
tasks that both planners solve. pyperplan runs on copies of the tasks, so
its ``.soln`` files never land in the user's folder.
"""

from __future__ import annotations

import compileall
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from toolwise.bench.suite import suite_tasks
from toolwise.core.errors import InputError, PlanningFailure, PlanningTimeout
from toolwise.planning.base import DEFAULT_PLANNER, PLANNERS, Budget, get_planner
from toolwise.strips.pddl_read import load_domain, load_problem
from toolwise.strips.pddl_write import problem_to_pddl

TARGET_RATIO = 1.0
TARGET_MAX_N = 12
SUITE_TASKS = 3  # the first problems of each domain of a --suite
CARRY_SIZES = (4, 6, 8, 10, 12, 16, 20)
# A suite's tasks (name, domain file, problem file) and the notes on problems left out.
Suite = tuple[list[tuple[str, Path, Path]], list[str]]

CARRY_DOMAIN = """(define (domain carry)
  (:requirements :strips :typing)
  (:types room ball)
  (:predicates (at-robot ?r - room) (at ?b - ball ?r - room) (free) (carrying ?b - ball))
  (:action move :parameters (?from ?to - room)
    :precondition (at-robot ?from) :effect (and (at-robot ?to) (not (at-robot ?from))))
  (:action pick :parameters (?b - ball ?r - room)
    :precondition (and (at ?b ?r) (at-robot ?r) (free))
    :effect (and (carrying ?b) (not (at ?b ?r)) (not (free))))
  (:action drop :parameters (?b - ball ?r - room)
    :precondition (and (carrying ?b) (at-robot ?r))
    :effect (and (at ?b ?r) (free) (not (carrying ?b)))))
"""


@dataclass(frozen=True, slots=True)
class BenchConfig:
    """What the planning benchmark runs."""

    repeats: int = 10
    sizes: tuple[int, ...] = CARRY_SIZES
    backends: tuple[str, ...] = tuple(sorted(PLANNERS))
    budget_s: float = 10.0
    suite: Path | None = None  # a folder of IPC domains (see bench/suite.py)
    suite_tasks: int = SUITE_TASKS  # the first problems of each of its domains


@dataclass(frozen=True, slots=True)
class Task:
    name: str
    domain: Path
    problem: Path
    strips_only: bool
    size: int | None = None
    suite: bool = False


def carry_problem_text(n: int) -> str:
    balls = " ".join(f"b{i}" for i in range(n))
    init = " ".join(f"(at b{i} rooma)" for i in range(n))
    goal = " ".join(f"(at b{i} roomb)" for i in range(n))
    return (
        f"(define (problem carry-{n}) (:domain carry)\n"
        f"  (:objects rooma roomb - room {balls} - ball)\n"
        f"  (:init (at-robot rooma) (free) {init})\n  (:goal (and {goal})))\n"
    )


def make_tasks(folder: Path, sizes: tuple[int, ...]) -> list[Task]:
    """Write every benchmark task into ``folder`` and return them."""
    from toolwise.problems import stick_tube

    tasks = []
    st_domain = folder / "stick-tube.pddl"
    st_domain.write_text(stick_tube.apriori_domain_text())
    base = stick_tube.default_problem()
    for goal, label in (
        ("(holding robot stick2)", "stick-tube-stick"),
        ("(holding robot reward)", "stick-tube-reward"),
    ):
        text = problem_to_pddl(base).replace("(:goal (holding robot reward))", f"(:goal {goal})")
        path = folder / f"{label}.pddl"
        path.write_text(text)
        tasks.append(Task(label, st_domain, path, strips_only=False))
    carry = folder / "carry.pddl"
    carry.write_text(CARRY_DOMAIN)
    for n in sizes:
        path = folder / f"carry-{n}.pddl"
        path.write_text(carry_problem_text(n))
        tasks.append(Task(f"carry-{n}", carry, path, strips_only=True, size=n))
    return tasks


def _median_time(run: Callable[[], object], repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def _subprocess(cmd: list[str], cwd: Path) -> Callable[[], int]:
    env = dict(os.environ)
    env.pop("PYTHONDONTWRITEBYTECODE", None)

    def run() -> int:
        return subprocess.run(
            cmd, cwd=cwd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False
        ).returncode

    return run


def _in_process(task: Task, backend: str, budget: Budget) -> dict[str, Any]:
    outcome: dict[str, Any] = {}

    def run() -> None:
        try:
            domain = load_domain(task.domain)
            problem = load_problem(task.problem, domain)
            plan = get_planner(backend).solve(problem, budget)
            outcome.update(outcome="plan", plan_length=len(plan.steps), nodes=plan.nodes)
        except PlanningFailure:
            outcome.update(outcome="no-plan")
        except PlanningTimeout:
            outcome.update(outcome="timeout")
        except InputError as exc:  # a suite's domain may use PDDL that toolwise does not read
            outcome.update(outcome="cannot-read", reason=str(exc))

    outcome["in_process_s"] = _median_time(run, 1)
    return outcome


def _pyperplan_in_process(task: Task) -> float:
    import logging

    from pyperplan.heuristics.relaxation import hFFHeuristic
    from pyperplan.planner import search_plan
    from pyperplan.search import greedy_best_first_search

    logging.disable(logging.CRITICAL)
    try:
        return _median_time(
            lambda: search_plan(
                str(task.domain), str(task.problem), greedy_best_first_search, hFFHeuristic
            ),
            1,
        )
    finally:
        logging.disable(logging.NOTSET)


def run_benchmark(
    config: BenchConfig,
    progress: Callable[[str], None] = lambda _: None,
    suite: Suite | None = None,
) -> dict[str, Any]:
    """Run the planning benchmark and return its figures (JSON-ready).

    ``suite`` is what :func:`find_suite` found in ``config.suite``, when the
    caller has it already (to size a progress bar); else it is looked for here.
    """
    package = Path(__file__).resolve().parent.parent
    compileall.compile_dir(str(package), quiet=1)
    budget = Budget(time_s=config.budget_s)
    results: list[dict[str, Any]] = []
    timed_out: set[str] = set()
    tasks, left_out = find_suite(config) if suite is None else suite
    with tempfile.TemporaryDirectory(prefix="toolwise-bench-") as tmp:
        folder = Path(tmp)
        for task in make_tasks(folder, config.sizes):
            progress(task.name)
            results.append(_measure(task, config.backends, config, folder, budget, timed_out))
        for label, domain, problem in tasks:
            progress(label)
            task = Task(label, domain, problem, strips_only=True, suite=True)
            results.append(_measure(task, (DEFAULT_PLANNER,), config, folder, budget, set()))
    return {
        "benchmark": "plan",
        "default": DEFAULT_PLANNER,
        "repeats": config.repeats,
        "suite": None if config.suite is None else str(config.suite),
        "suite_left_out": left_out,
        "tasks": results,
        "target": _target(results, suite_run=config.suite is not None),
    }


def find_suite(config: BenchConfig) -> Suite:
    """The tasks of ``config.suite`` (none without one); see :mod:`toolwise.bench.suite`."""
    if config.suite is None:
        return [], []
    return suite_tasks(config.suite, config.suite_tasks)


def task_count(config: BenchConfig, suite: Suite) -> int:
    """How many tasks :func:`run_benchmark` will measure with ``suite`` (for a progress bar)."""
    return len(config.sizes) + 2 + len(suite[0])


def _measure(
    task: Task,
    backends: tuple[str, ...],
    config: BenchConfig,
    folder: Path,
    budget: Budget,
    timed_out: set[str],
) -> dict[str, Any]:
    """One task's row: each back end in process, then every peer's whole process."""
    row: dict[str, Any] = {"task": task.name, "n": task.size, "backends": {}}
    if task.suite:
        row["suite"] = True
    peers: dict[str, Callable[[], int]] = {}
    for backend in backends:
        if backend in timed_out:
            row["backends"][backend] = {"outcome": "skipped", "note": "timed out on a smaller task"}
            continue
        figures = _in_process(task, backend, budget)
        row["backends"][backend] = figures
        if figures["outcome"] == "timeout":
            timed_out.add(backend)
            continue
        if figures["outcome"] == "cannot-read":
            continue
        peers[backend] = _subprocess(
            [
                sys.executable,
                "-m",
                "toolwise",
                "plan",
                str(task.domain),
                str(task.problem),
                "--planner",
                backend,
                "--timeout",
                str(config.budget_s),
            ],
            folder,
        )
    if task.strips_only:
        # pyperplan runs on copies: its .soln files land here, not beside a user's task.
        copy = folder / "pyperplan" / task.name
        copy.mkdir(parents=True, exist_ok=True)
        shutil.copy(task.domain, copy / "domain.pddl")
        shutil.copy(task.problem, copy / "task.pddl")
        command = [sys.executable, "-m", "pyperplan", "-s", "gbf", "-H", "hff"]
        command += ["domain.pddl", "task.pddl"]
        if task.suite:
            row["pyperplan"] = {"outcome": _pyperplan_outcome(command, copy, config.budget_s)}
        else:
            row["pyperplan"] = {"outcome": "plan", "in_process_s": _pyperplan_in_process(task)}
        if row["pyperplan"]["outcome"] == "plan":
            peers["pyperplan-cli"] = _subprocess(command, copy)
    if task.suite and (len(peers) < 2 or row["backends"][DEFAULT_PLANNER]["outcome"] != "plan"):
        return row  # a suite task is timed only when both peers plan for it
    whole = _interleaved(peers, config.repeats)
    for name, times in whole.items():
        target = row["pyperplan"] if name == "pyperplan-cli" else row["backends"][name]
        target["whole_process_s"] = min(times)
        target["whole_process_median_s"] = statistics.median(times)
    _ratios(row)
    return row


def _pyperplan_outcome(command: list[str], cwd: Path, budget_s: float) -> str:
    """Run pyperplan once: ``plan``, ``no-plan``, ``cannot-read`` or ``timeout``."""
    try:
        done = subprocess.run(
            command, cwd=cwd, capture_output=True, text=True, timeout=budget_s, check=False
        )
    except subprocess.TimeoutExpired:
        return "timeout"
    if (cwd / "task.pddl.soln").exists():
        return "plan"
    return "no-plan" if done.returncode == 0 else "cannot-read"


def _interleaved(peers: dict[str, Callable[[], int]], repeats: int) -> dict[str, list[float]]:
    """Time each peer's whole process, alternating between peers run by run."""
    for run in peers.values():
        run()  # warm-up: file caches, bytecode
    times: dict[str, list[float]] = {name: [] for name in peers}
    for _ in range(repeats):
        for name, run in peers.items():
            start = time.perf_counter()
            run()
            times[name].append(time.perf_counter() - start)
    return times


def _ratios(row: dict[str, Any]) -> None:
    peer = row.get("pyperplan")
    if peer is None:
        return
    for figures in row["backends"].values():
        if "whole_process_s" in figures:
            figures["whole_process_ratio"] = figures["whole_process_s"] / peer["whole_process_s"]
        if "in_process_s" in figures and "in_process_s" in peer and figures["outcome"] == "plan":
            figures["in_process_ratio"] = figures["in_process_s"] / peer["in_process_s"]


def _target(results: list[dict[str, Any]], *, suite_run: bool) -> dict[str, Any]:
    worst = 0.0
    for row in results:
        n = row.get("n")
        if n is None or n > TARGET_MAX_N:
            continue
        ratio = row["backends"].get(DEFAULT_PLANNER, {}).get("whole_process_ratio")
        if ratio is not None:
            worst = max(worst, ratio)
    suite = [
        row["backends"][DEFAULT_PLANNER]["whole_process_ratio"]
        for row in results
        if row.get("suite") and "whole_process_ratio" in row["backends"][DEFAULT_PLANNER]
    ]
    median = statistics.median(suite) if suite else None
    met = 0 < worst <= TARGET_RATIO
    if suite_run:
        met = met and median is not None and median <= TARGET_RATIO
    return {
        "backend": DEFAULT_PLANNER,
        "max_whole_process_ratio": TARGET_RATIO,
        "up_to_n": TARGET_MAX_N,
        "worst_whole_process_ratio": worst,
        "suite_tasks_timed": len(suite),
        "suite_median_whole_process_ratio": median,
        "suite_worst_whole_process_ratio": max(suite) if suite else None,
        "met": met,
    }


def render_table(report: dict[str, Any]) -> str:
    """Return the report as a plain-text table with the ratios."""
    lines = ["(peer) is pyperplan's own command: python -m pyperplan -s gbf -H hff", ""]
    width = max([20, *(len(row["task"]) + 2 for row in report["tasks"])])
    lines += [
        f"{'task':<{width}}{'back end':<12}{'outcome':<12}{'in-proc s':>10}{'whole s':>9}"
        f"{'x pyperplan':>12}"
    ]
    for row in report["tasks"]:
        peer = row.get("pyperplan")
        for name, fig in row["backends"].items():
            ratio = fig.get("whole_process_ratio")
            lines.append(
                f"{row['task']:<{width}}{name:<12}{fig.get('outcome', ''):<12}"
                f"{_fmt(fig.get('in_process_s')):>10}{_fmt(fig.get('whole_process_s')):>9}"
                f"{'' if ratio is None else f'{ratio:.2f}':>12}"
            )
        if peer:
            timed = "whole_process_s" in peer
            lines.append(
                f"{row['task']:<{width}}{'(peer)':<12}{peer['outcome']:<12}"
                f"{_fmt(peer.get('in_process_s')):>10}{_fmt(peer.get('whole_process_s')):>9}"
                f"{'1.00' if timed else '':>12}"
            )
    t = report["target"]
    verdict = "met" if t["met"] else "NOT met"
    lines.append(
        f"\ntarget: {t['backend']} within {t['max_whole_process_ratio']}x pyperplan's "
        f"whole-process time up to N={t['up_to_n']}: worst "
        f"{t['worst_whole_process_ratio']:.2f}x"
    )
    if report["suite"] is None:
        lines.append("IPC suite: not run (give --suite DIR, see docs/commands.md)")
    elif t["suite_median_whole_process_ratio"] is None:
        lines.append("IPC suite: no task that both planners solve")
    else:
        lines.append(
            f"IPC suite ({t['suite_tasks_timed']} tasks both solve): median "
            f"{t['suite_median_whole_process_ratio']:.2f}x, worst "
            f"{t['suite_worst_whole_process_ratio']:.2f}x"
        )
    for note in report["suite_left_out"]:
        lines.append(f"left out: {note}")
    lines.append(f"target {verdict}")
    return "\n".join(lines)


def _fmt(seconds: float | None) -> str:
    return "" if seconds is None else f"{seconds:.3f}"
