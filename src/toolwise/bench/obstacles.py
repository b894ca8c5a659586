"""``toolwise bench obstacles``: tool use where no straight push will do.

Two scene sets, each instance drawn from its seed:

* **stick**: a 10 cm box on open floor, to be pushed with a held stick into
  the dock, a room 1.1 m beyond it; a wall 0.9 m long stands across the
  straight way, off the middle by up to 0.2 m;
* **ramp**: the ramp problem's instance, with one of its ramps: turned 0.6
  to 1.0 rad from facing the platform (it must be turned on the way), or
  facing it with a wall across the way 0.45 m past its tall end.

Every instance is attempted twice, in fresh simulators: with the Motion
Generator as it is (the greedy chain of pushes, then the search over the
learned tool primitives where the chain finds no way), and with the chain
alone, the peer (``GeneratorConfig(search_expansions=0)``). The tool's
primitives are learned in each attempt, by experiment, as ``attempt`` does.
Reported for each set: both success rates, their difference, and the
median and 95th-percentile planning time of the tool motion.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from typing import Any

STICK_SEEDS = range(7000, 7010)
RAMP_SEEDS = range(4000, 4006)  # ramp instances; each gives a turned and a walled case


def stick_scene(seed: int) -> Any:
    """The stick set's instance ``seed``: box, wall, stick and the dock beyond."""
    import numpy as np

    from toolwise.world.objects import Kind, ObjectSpec
    from toolwise.world.robot import RobotSpec
    from toolwise.world.scene import Room, SceneSpec

    rng = np.random.default_rng(seed)
    box = ObjectSpec(
        "box1", Kind.BOX, float(rng.uniform(-0.4, 0.0)), float(rng.uniform(-0.3, 0.3)),
        0.1, 0.1, 0.08, mass=0.3, colour="red",
    )  # fmt: skip
    wall = ObjectSpec("wall1", Kind.WALL, 0.6, float(rng.uniform(-0.2, 0.2)), 0.05, 0.9, 0.3)
    stick = ObjectSpec("stick1", Kind.STICK, -1.2, 1.2, 0.9, 0.04, 0.03, colour="brown")
    return SceneSpec(
        f"obstacles-stick-{seed}",
        (box, wall, stick),
        RobotSpec("robot", -1.6, 0.0, 0.0),
        rooms=(Room("dock", 1.1, 1.6, -0.3, 0.3),),
        arena=3.0,
    )


def ramp_scene(seed: int, case: str) -> Any:
    """The ramp set's instance: ramp instance ``seed`` with its middle ramp alone,
    ``turned`` away from the platform or facing it with a wall across the way."""
    import numpy as np

    from toolwise.problems import make_scene
    from toolwise.world.objects import Kind, ObjectSpec

    scene = make_scene("ramp", seed)
    rng = np.random.default_rng(seed)
    ramp = scene.of_kind(Kind.RAMP)[1]
    rest = [o for o in scene.objects if o.kind != Kind.RAMP]
    if case == "turned":
        turn = float(rng.choice([-1.0, 1.0]) * rng.uniform(0.6, 1.0))
        objects = (*rest, dataclasses.replace(ramp, yaw=turn))
    else:
        across = ramp.y + float(rng.uniform(-0.15, 0.15))
        wall = ObjectSpec(
            "wall1", Kind.WALL, ramp.x + ramp.length / 2 + 0.45, across, 0.05, 0.7, 0.3
        )
        objects = (*rest, ramp, wall)
    return dataclasses.replace(scene, name=f"obstacles-ramp-{case}-{seed}", objects=objects)


def cases() -> list[tuple[str, str, int]]:
    """(set, case, seed) of every instance, in the order they are run."""
    stick = [("stick", "round a wall", s) for s in STICK_SEEDS]
    return stick + [("ramp", case, s) for case in ("turned", "walled") for s in RAMP_SEEDS]


def task(kind: str, case: str, seed: int) -> tuple[Any, str, str, Any]:
    """An instance's scene, tool, object and effect."""
    from toolwise.core.logic import Atom, Const
    from toolwise.world.objects import Kind

    if kind == "stick":
        return stick_scene(seed), "stick1", "box1", Atom("at", (Const("box1"), Const("dock")))
    scene = ramp_scene(seed, case)
    ramp, platform = scene.of_kind(Kind.RAMP)[0], scene.of_kind(Kind.PLATFORM)[0]
    return scene, ramp.name, ramp.name, Atom("against", (Const(ramp.name), Const(platform.name)))


def run_benchmark(progress: Callable[[str], None] = lambda _: None) -> dict[str, Any]:
    """Return each set's success with the search and with the greedy chain alone."""
    from toolwise.bench.runs import attempt_figures, attempt_row, rate
    from toolwise.core.logic import Literal
    from toolwise.executor.calibration import default_primitives
    from toolwise.motion.generator import GeneratorConfig

    primitives = default_primitives()
    peers = {"search": GeneratorConfig(), "greedy": GeneratorConfig(search_expansions=0)}
    rows: dict[str, dict[str, list[dict[str, Any]]]] = {}
    every = cases()
    for k, (kind, case, seed) in enumerate(every):
        scene, tool, obj, effect = task(kind, case, seed)
        for peer, config in peers.items():
            progress(f"{kind} {k + 1}/{len(every)} {peer}")
            row = attempt_row(scene, seed, tool, obj, (Literal(effect),), primitives, config)
            rows.setdefault(kind, {}).setdefault(peer, []).append({**row, "case": case})
    report: dict[str, Any] = {"benchmark": "obstacles"}
    for kind, by_peer in rows.items():
        search, greedy = by_peer["search"], by_peer["greedy"]
        report[kind] = {
            "instances": len(search),
            "success_rate": rate([r["success"] for r in search]),
            **attempt_figures(search),
            "peer": {
                "name": "the greedy chain alone",
                "success_rate": rate([r["success"] for r in greedy]),
            },
            "failures": [
                f"{r['seed']} {r['case']}: {r['reason']}" for r in search if not r["success"]
            ],
        }
    return report


def render_table(report: dict[str, Any]) -> str:
    lines = [
        "tool use where no straight push will do: the Motion Generator, and the greedy "
        "chain of pushes alone (the peer)",
        f"{'':<8}{'instances':>10}{'search':>8}{'greedy':>8}{'median plan s':>15}"
        f"{'p95 plan s':>12}",
    ]
    for kind in ("stick", "ramp"):
        r = report[kind]
        lines.append(
            f"{kind:<8}{r['instances']:>10}{r['success_rate']:>8.2f}"
            f"{r['peer']['success_rate']:>8.2f}{r['median_planning_s']:>15.2f}"
            f"{r['p95_planning_s']:>12.2f}"
        )
        lines.extend(f"    failed: {f}" for f in r["failures"][:6])
    return "\n".join(lines)
