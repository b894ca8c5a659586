"""``toolwise bench attempt``: the tool-use attempt over random stick-tube instances.

The novel behaviour comes from the rival's first successful demonstration
among the instances, explained with the a-priori actions. Then, on every
instance, the robot attempts it with a suitable stick (one long and narrow
enough, the one the rival would take) and with a clearly unsuitable one
(shorter than the tube, or wider than its opening). Reported: the success
rate with suitable sticks (target at least 0.9), the rate of correct
failures with unsuitable ones (target at least 0.95), the median planning
time of the tool motion (target at most 0.2 s), and the wall time per
attempt. The peer is the rival itself on the same instances: its success
rate and wall time, which the learner's are divided by.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

TARGET_SUCCESS = 0.9
TARGET_CORRECT_FAILURE = 0.95
TARGET_PLANNING_S = 0.2
FIRST_SEED = 3000


def run_benchmark(
    instances: int = 30, progress: Callable[[str], None] = lambda _: None
) -> dict[str, Any]:
    """Return the attempt's success and failure rates, planning times and wall times."""
    from toolwise.bench.runs import attempt_figures, attempt_row, rate, rival_peer, watch_rival
    from toolwise.core.syntax import parse_literal
    from toolwise.executor.calibration import default_primitives
    from toolwise.problems import make_scene
    from toolwise.problems.stick_tube.rival import suitable_stick
    from toolwise.world.objects import Kind

    seeds = range(FIRST_SEED, FIRST_SEED + instances)
    rival_rows, novel = watch_rival("stick-tube", seeds, progress)
    demonstrated = novel is not None
    # Without a demonstration the effects are given, and the report says so.
    effects = novel.effects if novel is not None else (parse_literal("not in(reward,tube1)"),)
    primitives = default_primitives()
    suitable: list[dict[str, Any]] = []
    unsuitable: list[dict[str, Any]] = []
    for k, seed in enumerate(seeds):
        scene = make_scene("stick-tube", seed)
        tube = scene.of_kind(Kind.TUBE)[0]
        good = suitable_stick(scene, tube)
        bad = [
            s for s in scene.of_kind(Kind.STICK) if s.length < tube.length or s.width > tube.width
        ]
        for stick, rows in ((good, suitable), (bad[0] if bad else None, unsuitable)):
            if stick is None:
                continue
            progress(f"attempt {k + 1}/{instances} {stick.name}")
            rows.append(attempt_row(scene, seed, stick.name, "reward", tuple(effects), primitives))
    success_rate = rate([r["success"] for r in suitable])
    correct_failures = rate([not r["success"] for r in unsuitable])
    figures = attempt_figures(suitable + unsuitable)
    median_planning = figures["median_planning_s"]
    attempt_wall = figures["mean_wall_time_per_attempt_s"]
    peer = rival_peer("rival (scripted, knows the trick)", rival_rows, success_rate)
    return {
        "benchmark": "attempt",
        "instances": instances,
        "first_seed": FIRST_SEED,
        "demonstrated": demonstrated,
        "effects": [str(e) for e in effects],
        "suitable": {"attempts": len(suitable), "success_rate": success_rate},
        "unsuitable": {"attempts": len(unsuitable), "correct_failure_rate": correct_failures},
        **figures,
        "peer": {**peer, "wall_time_ratio": attempt_wall / peer["mean_wall_time_s"]},
        "failures": [
            f"{r['seed']} {r['tool']}: {r['reason']}" for r in suitable if not r["success"]
        ]
        + [
            f"{r['seed']} {r['tool']}: succeeded, but it is unsuitable"
            for r in unsuitable
            if r["success"]
        ],
        "target": {
            "min_success_rate": TARGET_SUCCESS,
            "min_correct_failure_rate": TARGET_CORRECT_FAILURE,
            "max_median_planning_s": TARGET_PLANNING_S,
            "met": success_rate >= TARGET_SUCCESS
            and correct_failures >= TARGET_CORRECT_FAILURE
            and median_planning <= TARGET_PLANNING_S,
        },
    }


def render_table(report: dict[str, Any]) -> str:
    s, u, p, t = report["suitable"], report["unsuitable"], report["peer"], report["target"]
    last = report["first_seed"] + report["instances"] - 1
    lines = [
        f"stick-tube instances {report['first_seed']}..{last}"
        f"; novel behaviour: {', '.join(report['effects'])}"
        + ("" if report["demonstrated"] else " (no demonstration succeeded: given)"),
        f"{'':<28}{'attempts':>9}{'rate':>8}",
        f"{'success, suitable stick':<28}{s['attempts']:>9}{s['success_rate']:>8.2f}",
        f"{'correct failure, unsuitable':<28}{u['attempts']:>9}{u['correct_failure_rate']:>8.2f}",
        f"median tool-motion planning: {report['median_planning_s'] * 1000:.0f} ms; "
        f"wall time per attempt: {report['mean_wall_time_per_attempt_s']:.1f} s",
        f"peer, the rival: success {p['success_rate']:.2f} "
        f"(learner/rival {p['success_ratio']:.2f}), "
        f"wall time {p['mean_wall_time_s']:.1f} s (learner/rival {p['wall_time_ratio']:.2f})",
    ]
    lines.extend(f"    failed: {f}" for f in report["failures"][:8])
    lines.append(
        f"\ntarget: success at least {t['min_success_rate']:.2f}, correct failures at least "
        f"{t['min_correct_failure_rate']:.2f}, median planning at most "
        f"{t['max_median_planning_s'] * 1000:.0f} ms: {'met' if t['met'] else 'NOT met'}"
    )
    return "\n".join(lines)
