"""``toolwise bench designed``: designed experiments against random ones, in the simulator.

On each of the first ``seeds`` instances on which the rival demonstrates the
stick and tube, the robot learns three times from the same demonstration:
with designed experiments (it makes each trial's stick), with informative
ones and with random ones (both choose among the objects at hand), the
latter two with a budget of ``BUDGET``. After each experiment its theory is
graded on held-out candidates by the measured truth (the learning curve of
:mod:`toolwise.bench.curve`). Reported, per strategy: how many experiments
it took to reach ``TARGET_ACCURACY`` held-out accuracy (a run that never
reached it counts as the budget plus one, the least it could have needed),
and the final accuracy. The peer is random choice. Target: designed needs
at most half the experiments that random needs.
"""

from __future__ import annotations

import statistics
from collections.abc import Callable
from typing import Any

from toolwise.bench.backends import LOCAL, Where, run_jobs

PROBLEM = "stick-tube"
STRATEGIES = ("designed", "informative", "random")
BUDGET = 20  # the peers': with 10, random reached the target on one run in four
TARGET_ACCURACY = 0.95
MAX_RATIO = 0.5


def learn_one(seed: int, strategy: str) -> dict[str, Any]:
    """Learn from the rival's demonstration on ``seed`` with ``strategy``: the curve."""
    from toolwise.agent.agent import Agent, LearnConfig
    from toolwise.bench.curve import held_out_curve
    from toolwise.problems import make_scene
    from toolwise.problems.demonstration import demonstrate

    shown = demonstrate(PROBLEM, seed)
    if not shown.outcome.success:
        return {"seed": seed, "strategy": strategy, "demonstrated": False}
    budget = None if strategy == "designed" else BUDGET
    lesson = Agent(None).learn(
        PROBLEM,
        lambda: (shown.trace, make_scene(PROBLEM, seed)),
        LearnConfig(strategy=strategy, max_experiments=budget, seed=seed),
    )
    return learned_row(
        seed, strategy, held_out_curve(lesson), [c for a in lesson.actions for c in a.clauses]
    )


def learned_row(seed: int, strategy: str, curve: list[float], clause: list[str]) -> dict[str, Any]:
    """One demonstrated run's row: its curve, and the experiments it took to the target."""
    reached = next((k + 1 for k, a in enumerate(curve) if a >= TARGET_ACCURACY), None)
    return {
        "seed": seed,
        "strategy": strategy,
        "demonstrated": True,
        "experiments": len(curve),
        "curve": curve,
        "to_target": reached,
        "final_accuracy": curve[-1] if curve else 0.0,
        "clause": clause,
    }


def run_benchmark(
    progress: Callable[[str], None] = lambda _: None,
    seeds: int = 4,
    where: Where = LOCAL,
) -> dict[str, Any]:
    from toolwise.problems.demonstration import demonstrate

    shown: list[int] = []
    seed = 0
    while len(shown) < seeds and seed < 10 * seeds:
        progress(f"designed: does the rival demonstrate on {seed}?")
        if demonstrate(PROBLEM, seed).outcome.success:
            shown.append(seed)
        seed += 1
    jobs = [(seed, strategy) for seed in shown for strategy in STRATEGIES]
    kept: list[dict[str, Any]] = run_jobs(
        learn_one,
        jobs,
        where,
        done=lambda row: progress(f"designed: seed {row['seed']}, {row['strategy']}"),
    )
    summary: dict[str, dict[str, Any]] = {}
    for strategy in STRATEGIES:
        mine = [r for r in kept if r["strategy"] == strategy]
        needed = [r["to_target"] or BUDGET + 1 for r in mine]
        summary[strategy] = {
            "runs": len(mine),
            "mean_experiments_to_target": statistics.fmean(needed) if needed else float("nan"),
            "reached": sum(r["to_target"] is not None for r in mine),
            "mean_final_accuracy": (
                statistics.fmean(r["final_accuracy"] for r in mine) if mine else float("nan")
            ),
        }
    ratio = (
        summary["designed"]["mean_experiments_to_target"]
        / summary["random"]["mean_experiments_to_target"]
    )
    return {
        "benchmark": "designed",
        "problem": PROBLEM,
        "seeds": shown,
        "target_accuracy": TARGET_ACCURACY,
        "strategies": summary,
        "peer": {"name": "random", "experiments_ratio": ratio},
        "target": {"max_ratio": MAX_RATIO, "met": ratio <= MAX_RATIO},
        "runs": kept,
    }


def render_table(report: dict[str, Any]) -> str:
    lines = [
        f"{report['problem']}, seeds {report['seeds']}: experiments to "
        f"{report['target_accuracy']:.0%} held-out accuracy (measured truth)",
        f"{'strategy':<12} {'runs':>4} {'reached':>8} {'to target':>10} {'final':>6}",
    ]
    for name, s in report["strategies"].items():
        lines.append(
            f"{name:<12} {s['runs']:>4} {s['reached']:>8} "
            f"{s['mean_experiments_to_target']:>10.1f} {s['mean_final_accuracy']:>6.2f}"
        )
    target = report["target"]
    met = "met" if target["met"] else "NOT met"
    lines.append(
        f"designed/random experiments: {report['peer']['experiments_ratio']:.2f} "
        f"(target {met}: at most {target['max_ratio']})"
    )
    return "\n".join(lines)
