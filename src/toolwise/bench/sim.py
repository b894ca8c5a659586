"""``toolwise bench sim``: how much faster than real time each scene simulates.

For each built-in scene the robot runs the same scripted drive, observing
its primitive state every control step as a behaviour would. The real-time
factor is simulated seconds per wall-clock second, measured headless and
again while rendering a 640x480 frame every control step (the peer is real
time itself: 1.0). Target: at least 100 headless on the stick-tube scene.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

TARGET_SCENE = "stick-tube"
TARGET_FACTOR = 100.0
SCRIPT = ((0.3, 0.0, 3.0), (0.0, 0.8, 2.0), (0.25, -0.3, 3.0), (-0.2, 0.0, 2.0))


def _drive(sim: Any, each_step: Callable[[], object] | None = None) -> float:
    dt = sim.config.control_dt
    started = time.perf_counter()
    for v, omega, duration in SCRIPT:
        sim.drive(v, omega)
        for _ in range(round(duration / dt)):
            sim.advance(dt)
            if each_step is not None:
                each_step()
    return time.perf_counter() - started


def run_benchmark(
    repeats: int = 3, render: bool = True, progress: Callable[[str], None] = lambda _: None
) -> dict[str, Any]:
    """Return the real-time factors of every scene, the best of ``repeats`` runs."""
    from toolwise.problems import PROBLEMS, make_scene
    from toolwise.world.sim import Simulator

    rows = []
    for name in PROBLEMS:
        progress(name)
        scene = make_scene(name, 0)
        sim_time = sum(d for _, _, d in SCRIPT)
        headless = min(_drive(Simulator(scene)) for _ in range(repeats))
        row: dict[str, Any] = {
            "scene": name,
            "sim_time_s": sim_time,
            "headless_wall_s": headless,
            "headless_real_time_factor": sim_time / headless,
        }
        if render:
            row.update(_rendering(scene, sim_time))
        rows.append(row)
    target = next(r for r in rows if r["scene"] == TARGET_SCENE)
    return {
        "benchmark": "sim",
        "scenes": rows,
        "target": {
            "scene": TARGET_SCENE,
            "min_headless_real_time_factor": TARGET_FACTOR,
            "headless_real_time_factor": target["headless_real_time_factor"],
            "met": target["headless_real_time_factor"] >= TARGET_FACTOR,
        },
    }


def _rendering(scene: Any, sim_time: float) -> dict[str, Any]:
    from toolwise.world.render import FrameRenderer, RenderingUnavailable
    from toolwise.world.sim import Simulator

    sim = Simulator(scene)
    try:
        renderer = FrameRenderer(sim)
    except RenderingUnavailable as exc:
        return {"rendering_real_time_factor": None, "rendering_note": str(exc)}
    with renderer:
        wall = _drive(sim, renderer.frame)
    return {
        "rendering_wall_s": wall,
        "rendering_real_time_factor": sim_time / wall,
        "frames_per_s": round(sim_time / sim.config.control_dt) / wall,
    }


def render_table(report: dict[str, Any]) -> str:
    lines = [
        f"{'scene':<12}{'headless x real time':>22}{'rendering x real time':>24}{'frames/s':>10}"
    ]
    for row in report["scenes"]:
        rendering = row.get("rendering_real_time_factor")
        fps = row.get("frames_per_s")
        lines.append(
            f"{row['scene']:<12}{row['headless_real_time_factor']:>22.1f}"
            f"{'' if rendering is None else f'{rendering:.1f}':>24}"
            f"{'' if fps is None else f'{fps:.0f}':>10}"
        )
    t = report["target"]
    lines.append(
        f"\ntarget: {t['scene']} at least {t['min_headless_real_time_factor']:.0f}x "
        f"real time headless: {t['headless_real_time_factor']:.1f}x, "
        f"{'met' if t['met'] else 'NOT met'}"
    )
    return "\n".join(lines)
