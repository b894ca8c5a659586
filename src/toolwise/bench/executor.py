"""``toolwise bench executor``: pickup success over random placements, and speed.

For each graspable kind, ``placements`` random instances (sticks in
stick-tube scenes, small boxes in tray scenes): pick the object up and drop
it. Reports the success rate of pickup (target at least 0.98) and how much
faster than real time a whole pickup-and-drop runs (target above 20x).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import numpy as np

TARGET_SUCCESS = 0.98
TARGET_FACTOR = 20.0
KINDS = (
    ("stick", "stick-tube", ("stick1", "stick2", "stick3", "stick4")),
    ("box", "tray", ("item1", "item2", "item3", "item4", "item5")),
)


def run_benchmark(
    placements: int = 50, progress: Callable[[str], None] = lambda _: None
) -> dict[str, Any]:
    """Return pickup success rates and pickup-and-drop real-time factors."""
    from toolwise.executor.behaviours import Context, drop, pickup
    from toolwise.executor.calibration import default_primitives
    from toolwise.problems import make_scene
    from toolwise.world.sim import Simulator

    primitives = default_primitives()
    rows: list[dict[str, Any]] = []
    for kind, problem, names in KINDS:
        successes = 0
        sim_time = wall = 0.0
        failures: list[str] = []
        for i in range(placements):
            progress(f"{kind} {i + 1}/{placements}")
            scene = make_scene(problem, 1000 + i)
            obj = names[i % len(names)]
            sim = Simulator(scene)
            ctx = Context(sim, scene, primitives, np.random.default_rng(i))
            began = time.perf_counter()
            picked = pickup(ctx, obj)
            if picked.success and drop(ctx, obj).success:
                successes += 1
            elif not picked.success:
                failures.append(f"{problem} {1000 + i} {obj}: {picked.reason}")
            wall += time.perf_counter() - began
            sim_time += sim.time
        rows.append(
            {
                "kind": kind,
                "problem": problem,
                "placements": placements,
                "success_rate": successes / placements,
                "real_time_factor": sim_time / wall,
                "mean_sim_time_s": sim_time / placements,
                "failures": failures,
            }
        )
    worst = min(r["success_rate"] for r in rows)
    slowest = min(r["real_time_factor"] for r in rows)
    return {
        "benchmark": "executor",
        "kinds": rows,
        "target": {
            "min_success_rate": TARGET_SUCCESS,
            "success_rate": worst,
            "min_real_time_factor": TARGET_FACTOR,
            "real_time_factor": slowest,
            "met": worst >= TARGET_SUCCESS and slowest > TARGET_FACTOR,
        },
    }


def render_table(report: dict[str, Any]) -> str:
    lines = [f"{'kind':<8}{'scene':<12}{'tries':>7}{'success':>9}{'x real time':>13}"]
    for r in report["kinds"]:
        lines.append(
            f"{r['kind']:<8}{r['problem']:<12}{r['placements']:>7}"
            f"{r['success_rate']:>9.2f}{r['real_time_factor']:>13.1f}"
        )
        lines.extend(f"    failed: {f}" for f in r["failures"][:5])
    t = report["target"]
    lines.append(
        f"\ntarget: pickup success at least {t['min_success_rate']:.2f} "
        f"({t['success_rate']:.2f}) and pickup-and-drop faster than "
        f"{t['min_real_time_factor']:.0f}x real time ({t['real_time_factor']:.1f}x): "
        f"{'met' if t['met'] else 'NOT met'}"
    )
    return "\n".join(lines)
