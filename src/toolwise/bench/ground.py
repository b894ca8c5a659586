"""``toolwise bench ground``: reading and grounding PDDL, against pyperplan in the same run.

Tasks: pushing stones on square grids of N x N cells (N from 5 to 10), the
shape of the IPC Sokoban tasks, written out here. Its push actions have six
parameters, so enumerating every binding of them by type grows as N^6 (an
8 x 8 grid: 16 million bindings); the static adjacency facts bind them in
a few thousand. For each grid it measures the fastest of ``repeats`` runs of

* toolwise: :func:`~toolwise.strips.pddl_read.read_domain` and
  :func:`~toolwise.strips.grounding.ground` (the operators a planner searches);
* pyperplan: its parser and its grounding, in the same process.

The target: an 8 x 8 grid (64 cells, like IPC Sokoban task 05) in under 5 s,
and at most pyperplan's time on every grid.
"""

from __future__ import annotations

import logging
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

TARGET_SIZE = 8
TARGET_S = 5.0
SIZES = (5, 6, 8, 10)

GRID_DOMAIN = """(define (domain stones)
  (:requirements :strips :typing)
  (:types cell way mover)
  (:predicates (next ?a - cell ?b - cell ?w - way) (empty ?c - cell) (at ?m - mover ?c - cell)
               (pusher ?m - mover) (stone ?m - mover) (target ?c - cell) (placed ?m - mover))
  (:action step
    :parameters (?p - mover ?from - cell ?to - cell ?w - way)
    :precondition (and (pusher ?p) (at ?p ?from) (empty ?to) (next ?from ?to ?w))
    :effect (and (at ?p ?to) (empty ?from) (not (at ?p ?from)) (not (empty ?to))))
  (:action shove
    :parameters (?p - mover ?s - mover ?behind - cell ?from - cell ?to - cell ?w - way)
    :precondition (and (pusher ?p) (stone ?s) (at ?p ?behind) (at ?s ?from) (empty ?to)
                       (next ?behind ?from ?w) (next ?from ?to ?w))
    :effect (and (at ?p ?from) (at ?s ?to) (empty ?behind)
                 (not (at ?p ?behind)) (not (at ?s ?from)) (not (empty ?to))))
  (:action shove-home
    :parameters (?p - mover ?s - mover ?behind - cell ?from - cell ?to - cell ?w - way)
    :precondition (and (pusher ?p) (stone ?s) (at ?p ?behind) (at ?s ?from) (empty ?to)
                       (next ?behind ?from ?w) (next ?from ?to ?w) (target ?to))
    :effect (and (at ?p ?from) (at ?s ?to) (empty ?behind) (placed ?s)
                 (not (at ?p ?behind)) (not (at ?s ?from)) (not (empty ?to)))))
"""

WAYS = {"up": (0, -1), "down": (0, 1), "left": (-1, 0), "right": (1, 0)}


def grid_problem(n: int) -> str:
    """A pusher and two stones on an ``n`` x ``n`` grid with walls round it."""
    inside = [(x, y) for x in range(1, n - 1) for y in range(1, n - 1)]
    cells = [(x, y) for x in range(n) for y in range(n)]
    name = {c: f"c{c[0]}-{c[1]}" for c in cells}
    nexts = [
        f"(next {name[(x, y)]} {name[(x + dx, y + dy)]} {way})"
        for (x, y) in inside
        for way, (dx, dy) in WAYS.items()
        if (x + dx, y + dy) in set(inside)
    ]
    pusher, stones, goals = inside[0], [inside[len(inside) // 2], inside[-n]], inside[-2:]
    taken = {pusher, *stones}
    init = [
        *nexts,
        "(pusher p)",
        "(stone s1)",
        "(stone s2)",
        f"(at p {name[pusher]})",
        *(f"(at s{k + 1} {name[c]})" for k, c in enumerate(stones)),
        *(f"(empty {name[c]})" for c in inside if c not in taken),
        *(f"(target {name[c]})" for c in goals),
    ]
    objects = " ".join(name[c] for c in cells)
    return (
        f"(define (problem grid-{n}) (:domain stones)\n"
        f"  (:objects {objects} - cell {' '.join(WAYS)} - way p s1 s2 - mover)\n"
        f"  (:init {' '.join(init)})\n"
        "  (:goal (and (placed s1) (placed s2))))\n"
    )


def _fastest(run: Callable[[], Any], repeats: int) -> tuple[float, Any]:
    best, result = float("inf"), None
    for _ in range(repeats):
        started = time.perf_counter()
        result = run()
        best = min(best, time.perf_counter() - started)
    return best, result


def _toolwise(domain: str, problem: str) -> int:
    from toolwise.strips.grounding import ground
    from toolwise.strips.pddl_read import read_domain, read_problem

    return len(ground(read_problem(problem, read_domain(domain))).actions)


def _pyperplan(domain_path: Path, problem_path: Path) -> int:
    from pyperplan.planner import _ground, _parse

    logging.disable(logging.CRITICAL)
    try:
        task = _ground(_parse(str(domain_path), str(problem_path)))
    finally:
        logging.disable(logging.NOTSET)
    return len(task.operators)


def run_benchmark(
    progress: Callable[[str], None] = lambda _: None,
    sizes: tuple[int, ...] = SIZES,
    repeats: int = 3,
) -> dict[str, Any]:
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        domain_path = Path(folder) / "domain.pddl"
        domain_path.write_text(GRID_DOMAIN)
        for n in sizes:
            progress(f"ground: grid {n} x {n}")
            text = grid_problem(n)
            problem_path = Path(folder) / f"grid{n}.pddl"
            problem_path.write_text(text)
            ours_s, ours = _fastest(lambda t=text: _toolwise(GRID_DOMAIN, t), repeats)  # type: ignore[misc]
            theirs_s, theirs = _fastest(
                lambda p=problem_path: _pyperplan(domain_path, p),  # type: ignore[misc]
                repeats,
            )
            rows.append(
                {
                    "size": n,
                    "toolwise_s": ours_s,
                    "pyperplan_s": theirs_s,
                    "ratio": ours_s / theirs_s,
                    "toolwise_operators": ours,
                    "pyperplan_operators": theirs,
                }
            )
    at_target = next((r for r in rows if r["size"] == TARGET_SIZE), None)
    return {
        "benchmark": "ground",
        "rows": rows,
        "target": {
            "size": TARGET_SIZE,
            "max_s": TARGET_S,
            "met": at_target is not None
            and at_target["toolwise_s"] < TARGET_S
            and all(r["ratio"] <= 1.0 for r in rows),
        },
    }


def render_table(report: dict[str, Any]) -> str:
    lines = [
        "grid     toolwise   pyperplan   ratio   operators (toolwise / pyperplan)",
        *(
            f"{r['size']:>2} x {r['size']:<2}  {r['toolwise_s']:7.3f} s  {r['pyperplan_s']:7.3f} s"
            f"  {r['ratio']:6.2f}   {r['toolwise_operators']} / {r['pyperplan_operators']}"
            for r in report["rows"]
        ),
    ]
    target = report["target"]
    met = "met" if target["met"] else "NOT met"
    lines.append(
        f"target ({met}): a {target['size']} x {target['size']} grid in under "
        f"{target['max_s']:g} s, and no slower than pyperplan"
    )
    return "\n".join(lines)
