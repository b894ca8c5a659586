"""``toolwise bench rrt``: how long the RRT takes to plan a goto, in each scene.

For each scene (several instances), goals are drawn at free positions all
over the arena, and the robot plans from its start with the calibrated
primitives. The peer is the 20 ms target itself: median planning time for
a goto across the stick-tube scene of at most 20 ms.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from typing import Any

import numpy as np

TARGET_SCENE = "stick-tube"
TARGET_MEDIAN_S = 0.020


def run_benchmark(
    instances: int = 5, goals: int = 20, progress: Callable[[str], None] = lambda _: None
) -> dict[str, Any]:
    """Return the RRT planning times of goto tasks in every scene."""
    from toolwise.core.errors import PlanningFailure, PlanningTimeout
    from toolwise.executor.calibration import default_primitives
    from toolwise.executor.worldmodel import workspace
    from toolwise.motion.escape import uniform_sampler
    from toolwise.motion.rrt import PoseGoal, RRTConfig, plan_rrt
    from toolwise.problems import PROBLEMS, make_scene
    from toolwise.world.sim import Simulator

    primitives = default_primitives()
    rows: list[dict[str, Any]] = []
    for name in PROBLEMS:
        progress(name)
        times: list[float] = []
        failures = 0
        for seed in range(instances):
            scene = make_scene(name, seed)
            state = Simulator(scene).observe()
            space = workspace(scene, state)
            body = state.body(scene.robot.name)
            start = (body.x, body.y, body.yaw)
            rng = np.random.default_rng(seed)
            sample = uniform_sampler(space.bounds)
            made = 0
            while made < goals:
                x, y = (float(v) for v in rng.uniform(-scene.arena + 0.5, scene.arena - 0.5, 2))
                if not space.clearance_ok(x, y, 0.0) or np.hypot(x - start[0], y - start[1]) < 1:
                    continue
                made += 1
                began = time.perf_counter()
                try:
                    plan_rrt(
                        start,
                        PoseGoal(x, y, None, 0.15),
                        primitives,
                        space.valid,
                        sample,
                        rng,
                        RRTConfig(time_s=1.0),
                    )
                    times.append(time.perf_counter() - began)
                except (PlanningFailure, PlanningTimeout):
                    failures += 1
        rows.append(
            {
                "scene": name,
                "tasks": instances * goals,
                "failures": failures,
                "median_s": statistics.median(times) if times else None,
                "p95_s": float(np.percentile(times, 95)) if times else None,
            }
        )
    target = next(r for r in rows if r["scene"] == TARGET_SCENE)
    return {
        "benchmark": "rrt",
        "scenes": rows,
        "target": {
            "scene": TARGET_SCENE,
            "max_median_s": TARGET_MEDIAN_S,
            "median_s": target["median_s"],
            "met": target["median_s"] is not None and target["median_s"] <= TARGET_MEDIAN_S,
        },
    }


def render_table(report: dict[str, Any]) -> str:
    lines = [f"{'scene':<12}{'tasks':>7}{'failed':>8}{'median ms':>11}{'p95 ms':>9}"]
    for r in report["scenes"]:
        med = "" if r["median_s"] is None else f"{r['median_s'] * 1e3:.1f}"
        p95 = "" if r["p95_s"] is None else f"{r['p95_s'] * 1e3:.1f}"
        lines.append(f"{r['scene']:<12}{r['tasks']:>7}{r['failures']:>8}{med:>11}{p95:>9}")
    t = report["target"]
    lines.append(
        f"\ntarget: median goto planning on {t['scene']} at most "
        f"{t['max_median_s'] * 1e3:.0f} ms: {t['median_s'] * 1e3:.1f} ms, "
        f"{'met' if t['met'] else 'NOT met'}"
    )
    return "\n".join(lines)
