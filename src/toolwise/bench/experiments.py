"""``toolwise bench experiments``: informative experiments against random ones.

For each concept of ``problems/concepts.py``, a campaign starts from one
positive (the rival's tool) and a pool of 40 candidates drawn as they come
(not balanced), and labels each chosen candidate by the true concept, which
stands in for an attempt in the simulator. After every experiment the
learned theory is tested on 1,000 held-out examples. The peer is the random
choice of experiments, run on the same pools in the same run. Reported:
mean held-out accuracy after each experiment, the experiments needed to
reach 95% accuracy (the budget plus one when never), and their ratio.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from typing import Any

BUDGET = 10
POOL = 40
GOAL_ACCURACY = 0.95


def run_benchmark(
    campaigns: int = 10, progress: Callable[[str], None] = lambda _: None
) -> dict[str, Any]:
    from toolwise.generaliser.experiments import Candidate, ExperimentConfig, experiment
    from toolwise.problems.concepts import CONCEPTS, make_examples

    rows: list[dict[str, Any]] = []
    for name in CONCEPTS:
        test = make_examples(name, 1000, seed=10_000, prefix="t", balanced=False).examples
        for strategy in ("informative", "random"):
            progress(f"{name}, {strategy}")
            curves, needed, used, times = [], [], [], []
            for k in range(campaigns):
                drawn = make_examples(name, POOL, seed=500 + k, prefix="c", balanced=False)
                truth = {e.id: e.label for e in drawn.examples}
                known = [e for e in drawn.examples if e.label == 1][:1]
                pool = [Candidate(e.id, e.facts) for e in drawn.examples if e not in known]
                config = ExperimentConfig(strategy=strategy, max_experiments=BUDGET, seed=k)
                began = time.perf_counter()
                campaign = experiment(pool, _oracle(truth), config, known)
                times.append(time.perf_counter() - began)
                curve = [t.accuracy(test) for t in campaign.theories]
                curve += [curve[-1] if curve else 0.0] * (BUDGET - len(curve))
                curves.append(curve)
                reached = [i + 1 for i, a in enumerate(curve) if a >= GOAL_ACCURACY]
                needed.append(reached[0] if reached else BUDGET + 1)
                used.append(len(campaign.records))
            rows.append(
                {
                    "concept": name,
                    "strategy": strategy,
                    "accuracy_after": [
                        statistics.mean(c[i] for c in curves) for i in range(BUDGET)
                    ],
                    "mean_experiments_to_95": statistics.mean(needed),
                    "reached_95": sum(n <= BUDGET for n in needed) / campaigns,
                    "mean_experiments_run": statistics.mean(used),
                    "mean_time_s": statistics.mean(times),
                }
            )
    ratios = {}
    for name in CONCEPTS:
        mine = next(r for r in rows if r["concept"] == name and r["strategy"] == "informative")
        peer = next(r for r in rows if r["concept"] == name and r["strategy"] == "random")
        ratios[name] = mine["mean_experiments_to_95"] / peer["mean_experiments_to_95"]
    return {
        "benchmark": "experiments",
        "campaigns": campaigns,
        "budget": BUDGET,
        "pool": POOL,
        "peer": "random choice of experiments",
        "rows": rows,
        "experiments_ratio_to_random": ratios,
    }


def render_table(report: dict[str, Any]) -> str:
    lines = [
        f"experiments: {report['campaigns']} campaigns per concept, pool {report['pool']}, "
        f"budget {report['budget']}; peer: {report['peer']}",
        f"{'concept':<11} {'strategy':<12} {'to 95%':>7} {'reached':>8} {'run':>5} "
        f"{'acc@3':>6} {'acc@6':>6} {'acc@10':>7} {'time s':>7}",
    ]
    for r in report["rows"]:
        acc = r["accuracy_after"]
        lines.append(
            f"{r['concept']:<11} {r['strategy']:<12} {r['mean_experiments_to_95']:>7.1f} "
            f"{r['reached_95']:>8.2f} {r['mean_experiments_run']:>5.1f} {acc[2]:>6.3f} "
            f"{acc[5]:>6.3f} {acc[-1]:>7.3f} {r['mean_time_s']:>7.2f}"
        )
    for name, ratio in report["experiments_ratio_to_random"].items():
        lines.append(f"{name}: informative needs {ratio:.2f}x the experiments random does")
    return "\n".join(lines)


def _oracle(truth: dict[str, int]) -> Callable[[Any], Any]:
    from toolwise.generaliser.experiments import Outcome

    return lambda candidate: Outcome(truth[candidate.id])
