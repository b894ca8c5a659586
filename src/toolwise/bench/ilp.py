"""``toolwise bench ilp``: held-out accuracy and learning time of the ILP learner.

For each of the three problems' concepts (``problems/concepts.py``: two
objects, the attributes that matter and five distractors), without noise,
with 10% of the labels flipped either way, and with 10% of the successes
labelled failures (the robot's own kind of noise: a tool that would do can
fail, one that cannot does not succeed by chance), the learner is trained
on 8, 16, 32 and 64 generated examples, several times with different
draws, and tested on 1,000 held-out examples. The peer, measured on the
same data in the same run, is a 1-nearest-neighbour classifier over the
examples' numeric attributes (scaled to unit range): ``accuracy_ratio`` is
the learner's accuracy over the peer's. The target is at most 1 s to learn
from 64 examples.
"""

from __future__ import annotations

import statistics
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

SIZES = (8, 16, 32, 64)
NOISE = (("none", 0.0), ("flipped", 0.1), ("missed", 0.1))  # kind, share
TARGET_TIME_S = 1.0
HELD_OUT = 1000


def run_benchmark(
    repeats: int = 5, progress: Callable[[str], None] = lambda _: None
) -> dict[str, Any]:
    from toolwise.generaliser.ilp import learn
    from toolwise.problems.concepts import CONCEPTS, make_examples

    rows: list[dict[str, Any]] = []
    for name in CONCEPTS:
        test = make_examples(name, HELD_OUT, seed=10_000, prefix="t", balanced=False).examples
        for kind, noise in NOISE:
            progress(f"{name}, noise {noise} ({kind})")
            for n in SIZES:
                accuracy, peer, times, exact = [], [], [], 0
                for r in range(repeats):
                    flipped = noise if kind == "flipped" else 0.0
                    missed = noise if kind == "missed" else 0.0
                    train = make_examples(name, n, seed=1 + r, noise=flipped, missed=missed)
                    theory = learn(train)
                    times.append(theory.time_s)
                    accuracy.append(theory.accuracy(test))
                    peer.append(_nearest_neighbour(train.examples, test))
                    exact += len(theory.clauses) == 1 and _comparisons(str(theory)) == 2
                rows.append(
                    {
                        "concept": name,
                        "noise": noise,
                        "noise_kind": kind,
                        "examples": n,
                        "accuracy": statistics.mean(accuracy),
                        "min_accuracy": min(accuracy),
                        "peer_accuracy": statistics.mean(peer),
                        "accuracy_ratio": statistics.mean(accuracy) / statistics.mean(peer),
                        "two_comparison_clauses": exact / repeats,
                        "median_time_s": statistics.median(times),
                        "max_time_s": max(times),
                    }
                )
    at_64 = [r["max_time_s"] for r in rows if r["examples"] == 64]
    return {
        "benchmark": "ilp",
        "repeats": repeats,
        "held_out": HELD_OUT,
        "peer": "1-nearest-neighbour on scaled numeric attributes",
        "rows": rows,
        "max_time_64_s": max(at_64),
        "target_time_64_s": TARGET_TIME_S,
        "time_ratio_to_target": max(at_64) / TARGET_TIME_S,
        "met": max(at_64) <= TARGET_TIME_S,
    }


def render_table(report: dict[str, Any]) -> str:
    lines = [
        f"ILP learner, {report['repeats']} draws each, {report['held_out']} held-out examples; "
        f"peer: {report['peer']}",
        f"{'concept':<11} {'noise':>13} {'n':>3} {'accuracy':>8} {'min':>6} {'peer':>6} "
        f"{'ratio':>6} {'exact':>6} {'median s':>9} {'max s':>7}",
    ]
    for r in report["rows"]:
        lines.append(
            f"{r['concept']:<11} {r['noise_kind']:>7} {r['noise']:>5.2f} {r['examples']:>3} "
            f"{r['accuracy']:>8.3f} "
            f"{r['min_accuracy']:>6.3f} {r['peer_accuracy']:>6.3f} {r['accuracy_ratio']:>6.2f} "
            f"{r['two_comparison_clauses']:>6.2f} {r['median_time_s']:>9.3f} "
            f"{r['max_time_s']:>7.3f}"
        )
    verdict = "met" if report["met"] else "NOT met"
    lines.append(
        f"slowest with 64 examples: {report['max_time_64_s']:.3f} s "
        f"(target {report['target_time_64_s']:.1f} s: {verdict})"
    )
    return "\n".join(lines)


def _comparisons(text: str) -> int:
    return sum(text.count(op) for op in (" > ", " < ", " >= ", " <= "))


def _vectors(examples: Sequence[Any]) -> tuple[list[str], np.ndarray]:
    keys: list[str] = []
    rows: list[dict[str, float]] = []
    for e in examples:
        roles = {args[1]: pred for pred, args in e.facts if args[0] == e.id}
        row = {}
        for pred, args in e.facts:
            if args[0] in roles and isinstance(args[1], int | float):
                key = f"{roles[args[0]]}.{pred}"
                row[key] = float(args[1])
                if key not in keys:
                    keys.append(key)
        rows.append(row)
    return keys, np.asarray([[r.get(k, 0.0) for k in keys] for r in rows])


def _nearest_neighbour(train: Sequence[Any], test: Sequence[Any]) -> float:
    keys, x = _vectors(train)
    _, y = _vectors(test)
    low, span = x.min(axis=0), np.ptp(x, axis=0)
    span[span == 0] = 1.0
    x, y = (x - low) / span, (y - low) / span
    labels = np.asarray([e.label for e in train])
    distances = ((y[:, None, :] - x[None, :, :]) ** 2).sum(axis=2)
    predicted = labels[distances.argmin(axis=1)]
    truth = np.asarray([e.label for e in test])
    return float((predicted == truth).mean())
