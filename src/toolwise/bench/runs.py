"""What the attempt benchmarks share: the rival watched, one attempt, and rates.

``bench attempt`` (a held stick), ``bench ramp`` (a ramp pushed with the
fingers) and ``bench tray`` (loads carried on a tray) all run the rival over
their instances, taking the novel
behaviour from its first successful demonstration, then time the robot's
attempts in fresh simulators. Modules are imported inside the functions,
so that ``toolwise bench --help`` stays fast.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any


def watch_rival(
    problem: str, seeds: Sequence[int], progress: Callable[[str], None]
) -> tuple[list[tuple[bool, float]], Any]:
    """Run the rival on every seed; return (success, wall time) per seed, and the
    first novel behaviour explained from a successful demonstration (or None)."""
    from toolwise.core.errors import SimulationError
    from toolwise.observer.explain import explain
    from toolwise.observer.traces import parse_trace
    from toolwise.problems import apriori_domain
    from toolwise.problems.demonstration import demonstrate

    rows, novel = [], None
    for k, seed in enumerate(seeds):
        progress(f"rival {k + 1}/{len(seeds)}")
        began = time.perf_counter()
        try:
            shown = demonstrate(problem, seed)
        except SimulationError:
            rows.append((False, time.perf_counter() - began))
            continue
        rows.append((shown.outcome.success, time.perf_counter() - began))
        if shown.outcome.success and novel is None:
            novel = explain(parse_trace(shown.trace), apriori_domain(problem)).novel[0]
    return rows, novel


def learn_from_rival(problem: str, seed: int, folder: Path) -> tuple[Path, Any]:
    """Learn ``problem`` from the rival's demonstration on instance ``seed``, as
    ``toolwise learn`` does; the knowledge file written in ``folder``, and the lesson."""
    from toolwise.agent.agent import Agent, LearnConfig
    from toolwise.core.errors import ToolwiseError
    from toolwise.problems import make_scene
    from toolwise.problems.demonstration import demonstrate

    def watch() -> tuple[dict[str, Any], Any]:
        shown = demonstrate(problem, seed)
        if not shown.outcome.success:
            raise ToolwiseError(f"the rival could not demonstrate: {shown.outcome.reason}")
        return shown.trace, make_scene(problem, seed)

    agent = Agent(None)
    lesson = agent.learn(problem, watch, LearnConfig(seed=seed))
    path = folder / "knowledge.json"
    agent.knowledge.save(path)
    return path, lesson


def attempt_row(
    scene: Any,
    seed: int,
    tool: str,
    obj: str | None,
    effects: tuple[Any, ...],
    primitives: Any,
    config: Any = None,
) -> dict[str, Any]:
    """Attempt ``effects`` with ``tool`` on ``obj`` in a fresh simulator of ``scene``
    (with ``obj`` None, by carrying what the effects are about on ``tool``), the tool
    motion planned with ``config`` (None: the default); return what the benchmarks
    report of it (a blow-up is a failure)."""
    import numpy as np

    from toolwise.core.errors import SimulationError
    from toolwise.executor.behaviours import Context
    from toolwise.manipulation.attempt import AttemptResult, attempt
    from toolwise.manipulation.carrying import attempt_carry
    from toolwise.world.sim import SimConfig, Simulator

    sim = Simulator(scene, SimConfig(seed=seed))
    ctx = Context(sim, scene, primitives, np.random.default_rng(seed))
    result: AttemptResult[Any]
    try:
        if obj is None:
            result = attempt_carry(ctx, tool, effects, seed=seed)
        else:
            result = attempt(ctx, tool, obj, effects, seed=seed, config=config)
    except SimulationError as exc:
        result = AttemptResult(False, tool, f"the simulation diverged: {exc}")
    return row_of(seed, result, sim.time)


def row_of(seed: int, result: Any, sim_time_s: float) -> dict[str, Any]:
    """What the benchmarks report of one attempt's result."""
    return {
        "seed": seed,
        "tool": result.tool,
        "success": result.success,
        "reason": result.reason,
        "replans": result.replans,
        "planning_s": result.planning_s,
        "wall_time_s": result.wall_time_s,
        "sim_time_s": sim_time_s,
    }


def attempt_figures(rows: list[dict[str, Any]]) -> dict[str, float]:
    """The median and 95th-percentile planning time, and the mean replans and wall
    time, over attempt rows."""
    plans = [t for r in rows for t in r["planning_s"]]
    nan = float("nan")
    return {
        "median_planning_s": statistics.median(plans) if plans else nan,
        "p95_planning_s": _p95(plans) if plans else nan,
        "mean_replans": statistics.fmean(r["replans"] for r in rows) if rows else nan,
        "mean_wall_time_per_attempt_s": (
            statistics.fmean(r["wall_time_s"] for r in rows) if rows else nan
        ),
    }


def rival_peer(name: str, rival_rows: list[tuple[bool, float]], success: float) -> dict[str, Any]:
    """The rival as the peer: its success rate and wall time, and the robot's
    ``success`` rate over its own."""
    rival_rate = rate([ok for ok, _ in rival_rows])
    return {
        "name": name,
        "success_rate": rival_rate,
        "mean_wall_time_s": statistics.fmean(w for _, w in rival_rows),
        "success_ratio": success / rival_rate if rival_rate else float("nan"),
    }


def figure_lines(report: dict[str, Any], planning: str, learner: str) -> list[str]:
    """The report's :func:`attempt_figures` and :func:`rival_peer` as two lines of text;
    ``planning`` names what was planned, ``learner`` the attempts set against the rival."""
    p = report["peer"]
    return [
        f"median {planning} planning: {report['median_planning_s'] * 1000:.0f} ms "
        f"(95th percentile {report['p95_planning_s'] * 1000:.0f} ms); "
        f"replans per attempt: {report['mean_replans']:.1f}; "
        f"wall time per attempt: {report['mean_wall_time_per_attempt_s']:.1f} s",
        f"peer, the rival: success {p['success_rate']:.2f} "
        f"(learner with {learner}/rival {p['success_ratio']:.2f}), "
        f"wall time {p['mean_wall_time_s']:.1f} s",
    ]


def _p95(values: list[float]) -> float:
    """The 95th percentile, interpolated between the nearest ranks (one value is its own)."""
    if len(values) == 1:
        return values[0]
    return statistics.quantiles(values, n=20, method="inclusive")[-1]


def share(flags: list[bool]) -> float | None:
    """The share of true flags, or None for none (``null`` in JSON)."""
    return sum(flags) / len(flags) if flags else None


def rate(flags: list[bool]) -> float:
    """The share of true flags, or NaN for none."""
    found = share(flags)
    return float("nan") if found is None else found
