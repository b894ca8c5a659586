"""``toolwise bench ramp``: pushing ramps against the platform with the robot's fingers.

The novel behaviour comes from the rival's first successful demonstration
among the instances (``against(ramp, platform)``, the ramp being what the
rival moved itself). Then, on every instance, the robot attempts it with
every ramp, learning each ramp's primitives by pushing it in free space.
The ramps are graded, for the report only: a ramp is "clear" when the
rival's own test finds a straight push to the platform that sweeps nothing,
and the ramp would then be against the platform (facing it, within 45
degrees of its middle). With a clear ramp the robot should succeed; with
another the way is blocked by another ramp, or the push would have to turn
the ramp on the way.
Reported: the success rate with clear ramps and with the others, the median
planning time of the tool motion, the replans and the wall time per
attempt. The peer is the rival on the same instances (it only ever pushes a
clear ramp, and then climbs it): its success rate and wall time.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

FIRST_SEED = 4000


def run_benchmark(
    instances: int = 12,
    progress: Callable[[str], None] = lambda _: None,
    first_seed: int = FIRST_SEED,
) -> dict[str, Any]:
    """Return the success rates, planning times and wall times of ramp pushes."""
    from toolwise.bench.runs import attempt_figures, attempt_row, rate, rival_peer, watch_rival
    from toolwise.core.logic import Atom, Const, Literal
    from toolwise.executor.calibration import default_primitives
    from toolwise.problems import make_scene
    from toolwise.world.objects import Kind
    from toolwise.world.sim import Simulator

    seeds = range(first_seed, first_seed + instances)
    rival_rows, novel = watch_rival("ramp", seeds, progress)
    demonstrated = novel is not None
    # Without a demonstration the predicate is given, and the report says so.
    predicate = novel.effects[0].atom.predicate if novel is not None else "against"
    primitives = default_primitives()
    rows: list[dict[str, Any]] = []
    for k, seed in enumerate(seeds):
        scene = make_scene("ramp", seed)
        platform = scene.of_kind(Kind.PLATFORM)[0]
        start = Simulator(scene).observe()
        for ramp in scene.of_kind(Kind.RAMP):
            progress(f"attempt {k + 1}/{instances} {ramp.name}")
            effects = (Literal(Atom(predicate, (Const(ramp.name), Const(platform.name)))),)
            row = attempt_row(scene, seed, ramp.name, ramp.name, effects, primitives)
            rows.append({**row, "clear": _clear(scene, start, ramp, platform, effects)})
    clear = [r for r in rows if r["clear"]]
    other = [r for r in rows if not r["clear"]]
    clear_rate = rate([r["success"] for r in clear])
    return {
        "benchmark": "ramp",
        "instances": instances,
        "first_seed": first_seed,
        "demonstrated": demonstrated,
        "clear": {"attempts": len(clear), "success_rate": clear_rate},
        "other": {"attempts": len(other), "success_rate": rate([r["success"] for r in other])},
        **attempt_figures(rows),
        "peer": rival_peer(
            "rival (scripted, knows the trick; pushes and climbs)", rival_rows, clear_rate
        ),
        "failures": [f"{r['seed']} {r['tool']}: {r['reason']}" for r in clear if not r["success"]],
    }


def _clear(scene: Any, start: Any, ramp: Any, platform: Any, effects: Any) -> bool:
    """Whether a straight push sweeps nothing and leaves the ramp against the platform
    (``start`` is the instance's state before anything moves)."""
    import math

    from toolwise.perception.regions import object_region
    from toolwise.problems.ramp.rival import clear_push

    distance = clear_push(scene, ramp, platform)
    if distance is None:
        return False
    region = object_region(scene, start, ramp.name, effects)
    c, s = math.cos(ramp.yaw), math.sin(ramp.yaw)
    return bool(region((ramp.x + distance * c, ramp.y + distance * s, ramp.yaw)))


def render_table(report: dict[str, Any]) -> str:
    from toolwise.bench.runs import figure_lines

    c, o = report["clear"], report["other"]
    last = report["first_seed"] + report["instances"] - 1
    lines = [
        f"ramp instances {report['first_seed']}..{last}: the robot pushes each ramp "
        "against the platform with its fingers"
        + ("" if report["demonstrated"] else " (no demonstration succeeded: given)"),
        f"{'':<34}{'attempts':>9}{'success':>9}",
        f"{'a clear straight push':<34}{c['attempts']:>9}{c['success_rate']:>9.2f}",
        f"{'blocked, or would have to turn':<34}{o['attempts']:>9}{o['success_rate']:>9.2f}",
        *figure_lines(report, "tool-motion", "clear ramps"),
    ]
    lines.extend(f"    failed: {f}" for f in report["failures"][:8])
    return "\n".join(lines)
