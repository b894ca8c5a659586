"""``toolwise bench faults``: the Executor and a learned behaviour under the faults of a real robot.

The robot first learns the stick and tube from the rival's demonstration on
instance 0 (as ``toolwise learn stick-tube`` does). Then, for each fault, it
solves ``runs`` held-out solvable instances, drawn as ``toolwise evaluate``
draws them: the Executor runs the plan (pick a stick up, push the reward out
with it, put it down, pick the reward up) and the learned behaviour does the
push. The faults:

* ``none``: no fault, the reference;
* ``noise_1cm``, ``noise_2cm``: every observed position off by Gaussian noise
  of 1 or 2 cm (sigma);
* ``pushed``: the first object the gripper comes within 0.5 m of is knocked
  away from the robot at 1.2 m/s (it slides about 10 cm) as the robot arrives;
* ``failed_grasp``: the first grasp does not take hold;
* ``slip``: one second after the robot first holds something, it slides 4 cm
  along its long axis in the grip.

Target: a success rate of at least 0.9 under every fault, and a reason for
every failure (the Executor's own, in the report).
"""

from __future__ import annotations

import math
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

from toolwise.bench.backends import LOCAL, Where, run_jobs
from toolwise.bench.runs import learn_from_rival

TARGET_SUCCESS = 0.9
RUNS = 30
LEARN_SEED = 0
PROBLEM = "stick-tube"
FAULTS = ("none", "noise_1cm", "noise_2cm", "pushed", "failed_grasp", "slip")
PUSH_RADIUS_M = 0.5
PUSH_SPEED_M_S = 1.2
SLIP_M = 0.04
SLIP_AFTER_S = 1.0


class Push:
    """Knock the first object the gripper comes near away from the robot, once."""

    def __init__(self) -> None:
        self.done = False

    def __call__(self, sim: Any) -> None:
        from toolwise.world.robot import GRIPPER_X

        if self.done:
            return
        state = sim.true_state()
        robot = state.body(sim.scene.robot.name)
        grip = (
            robot.x + GRIPPER_X * math.cos(robot.yaw),
            robot.y + GRIPPER_X * math.sin(robot.yaw),
        )
        for obj in sim.scene.objects:
            if not obj.movable or obj.name == sim.held:
                continue
            body = state.body(obj.name)
            dx, dy = body.x - grip[0], body.y - grip[1]
            distance = math.hypot(dx, dy)
            if distance < PUSH_RADIUS_M:
                sim.kick(obj.name, PUSH_SPEED_M_S * dx / distance, PUSH_SPEED_M_S * dy / distance)
                self.done = True
                return


class Slip:
    """Let what is held slide in the grip, once, a while after it is first held."""

    def __init__(self) -> None:
        self.since: float | None = None
        self.done = False

    def __call__(self, sim: Any) -> None:
        if self.done or sim.held is None:
            return
        if self.since is None:
            self.since = sim.time
        elif sim.time - self.since >= SLIP_AFTER_S:
            sim.slip(SLIP_M)
            self.done = True


def _fault(name: str) -> tuple[Any, Callable[[Any], None] | None]:
    from toolwise.world.sim import SimConfig

    return {
        "none": (SimConfig(), None),
        "noise_1cm": (SimConfig(gps_sigma=0.01), None),
        "noise_2cm": (SimConfig(gps_sigma=0.02), None),
        "pushed": (SimConfig(), Push()),
        "failed_grasp": (SimConfig(slipping_grasps=1), None),
        "slip": (SimConfig(), Slip()),
    }[name]


def run_one(knowledge: str, fault: str, seed: int) -> dict[str, Any]:
    """Solve held-out instance ``seed`` under ``fault``; the row of the report."""
    from toolwise.agent.knowledge import KnowledgeBase
    from toolwise.agent.solve import solve
    from toolwise.problems import evaluation_scene

    config, disturb = _fault(fault)
    scene = evaluation_scene(PROBLEM, seed, True)
    result = solve(
        KnowledgeBase.load(knowledge), PROBLEM, seed, scene=scene, config=config, disturb=disturb
    )
    return {
        "fault": fault,
        "seed": seed,
        "success": result.success,
        "reason": result.reason,
        "repairs": result.repairs,
        "sim_time_s": result.sim_time_s,
    }


def run_benchmark(
    progress: Callable[[str], None] = lambda _: None,
    runs: int = RUNS,
    faults: tuple[str, ...] = FAULTS,
    where: Where = LOCAL,
    knowledge: Path | None = None,
) -> dict[str, Any]:
    with tempfile.TemporaryDirectory() as folder:
        if knowledge is None:
            progress(f"faults: learning {PROBLEM} from the rival (instance {LEARN_SEED})")
            knowledge, _ = learn_from_rival(PROBLEM, LEARN_SEED, Path(folder))
        jobs = [(str(knowledge), fault, seed) for fault in faults for seed in range(runs)]
        rows = run_jobs(
            run_one,
            jobs,
            where,
            done=lambda row: progress(f"faults: {row['fault']} {row['seed'] + 1}/{runs}"),
        )
    summary: list[dict[str, Any]] = []
    for fault in faults:
        mine = [r for r in rows if r["fault"] == fault]
        failures = [f"{r['seed']}: {r['reason']}" for r in mine if not r["success"]]
        summary.append(
            {
                "fault": fault,
                "runs": len(mine),
                "success_rate": sum(r["success"] for r in mine) / len(mine),
                "mean_repairs": sum(r["repairs"] for r in mine) / len(mine),
                "failures": failures,
            }
        )
    return {
        "benchmark": "faults",
        "problem": PROBLEM,
        "learned_from_seed": LEARN_SEED,
        "faults": summary,
        "runs": rows,
        "target": {
            "min_success_rate": TARGET_SUCCESS,
            "met": all(s["success_rate"] >= TARGET_SUCCESS for s in summary),
        },
    }


def render_table(report: dict[str, Any]) -> str:
    lines = ["fault          runs   success   repairs/run"]
    for s in report["faults"]:
        lines.append(
            f"{s['fault']:<14} {s['runs']:>4}   {s['success_rate']:7.2f}   {s['mean_repairs']:8.2f}"
        )
    for s in report["faults"]:
        for failure in s["failures"]:
            lines.append(f"  {s['fault']} failed on {failure}")
    target = report["target"]
    met = "met" if target["met"] else "NOT met"
    lines.append(f"target ({met}): success at least {target['min_success_rate']} under every fault")
    return "\n".join(lines)
