"""``toolwise bench tray``: carrying the five loads to the other room on a tray.

The novel behaviour comes from the rival's first successful demonstration
among the instances (``at(item, room2)`` for every load, the tray its tool).
Then, on every instance, the robot attempts it with every tray, the loads
already on it (as a-priori pickups and drops would leave them), learning
what its motions do to the loads on that tray in free space. The trays are
graded, for the report only: a tray is "rimmed" when it lies upright with a
rim, which is what keeps loads on in a drag. With a rimmed tray the robot
should succeed; with another, the loads slide off, and it should fail
saying why. Reported: the success rate with rimmed trays, the rate of
failures with the others, the median planning time, the replans and the
wall time per attempt. The peer is the rival on the same instances (it
loads the tray itself first): its success rate and wall time.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

FIRST_SEED = 5000


def run_benchmark(
    instances: int = 8,
    progress: Callable[[str], None] = lambda _: None,
    first_seed: int = FIRST_SEED,
) -> dict[str, Any]:
    """Return the success and failure rates, planning times and wall times of carries."""
    from toolwise.bench.runs import (
        attempt_figures,
        attempt_row,
        rate,
        rival_peer,
        row_of,
        watch_rival,
    )
    from toolwise.core.errors import InputError
    from toolwise.core.logic import Atom, Const, Literal, renamed
    from toolwise.executor.calibration import default_primitives
    from toolwise.manipulation.attempt import AttemptResult
    from toolwise.problems import loaded_scene, make_scene
    from toolwise.world.objects import Kind

    seeds = range(first_seed, first_seed + instances)
    rival_rows, novel = watch_rival("tray", seeds, progress)
    demonstrated = novel is not None
    loads = [o.name for o in make_scene("tray", first_seed).of_kind(Kind.BOX)]
    # Without a demonstration the effects are given, and the report says so.
    effects = tuple(
        novel.effects
        if novel is not None
        else tuple(Literal(Atom("at", (Const(n), Const("room2")))) for n in loads)
    )
    primitives = default_primitives()
    rows: list[dict[str, Any]] = []
    for k, seed in enumerate(seeds):
        scene = make_scene("tray", seed)
        for tray in scene.of_kind(Kind.TRAY):
            progress(f"attempt {k + 1}/{instances} {tray.name}")
            has_rim = tray.rim > 0 and not tray.upside_down
            try:
                ready = loaded_scene("tray", scene, tray.name)
            except InputError as exc:  # too small to hold the loads apart
                refused = row_of(seed, AttemptResult(False, tray.name, str(exc)), 0.0)
                rows.append({**refused, "rimmed": has_rim})
                continue
            mine = renamed(effects, novel.tool, tray.name) if novel is not None else effects
            row = attempt_row(ready, seed, tray.name, None, mine, primitives)
            rows.append({**row, "rimmed": has_rim})
    rimmed = [r for r in rows if r["rimmed"]]
    other = [r for r in rows if not r["rimmed"]]
    rimmed_rate = rate([r["success"] for r in rimmed])
    return {
        "benchmark": "tray",
        "instances": instances,
        "first_seed": first_seed,
        "demonstrated": demonstrated,
        "rimmed": {"attempts": len(rimmed), "success_rate": rimmed_rate},
        "other": {
            "attempts": len(other),
            "correct_failure_rate": rate([not r["success"] for r in other]),
        },
        **attempt_figures(rows),
        "peer": rival_peer(
            "rival (scripted, knows the trick; loads the tray, then drags it)",
            rival_rows,
            rimmed_rate,
        ),
        "failures": [f"{r['seed']} {r['tool']}: {r['reason']}" for r in rimmed if not r["success"]],
        "wrong_successes": [f"{r['seed']} {r['tool']}" for r in other if r["success"]],
    }


def render_table(report: dict[str, Any]) -> str:
    from toolwise.bench.runs import figure_lines

    r, o = report["rimmed"], report["other"]
    last = report["first_seed"] + report["instances"] - 1
    lines = [
        f"tray instances {report['first_seed']}..{last}: the robot carries the five loads "
        "to the other room on each tray"
        + ("" if report["demonstrated"] else " (no demonstration succeeded: given)"),
        f"{'':<30}{'attempts':>9}{'rate':>9}",
        f"{'upright, rimmed: success':<30}{r['attempts']:>9}{r['success_rate']:>9.2f}",
        f"{'others: correct failure':<30}{o['attempts']:>9}{o['correct_failure_rate']:>9.2f}",
        *figure_lines(report, "carry", "rimmed trays"),
    ]
    lines.extend(f"    failed: {f}" for f in report["failures"][:8])
    lines.extend(f"    succeeded without a rim: {f}" for f in report["wrong_successes"][:8])
    return "\n".join(lines)
