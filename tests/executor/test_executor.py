"""The Executor runs plans in the simulator, monitors them and repairs them."""

import json
import subprocess
import sys

import numpy as np

from toolwise.executor.calibration import default_primitives
from toolwise.executor.domain import apriori_domain
from toolwise.executor.executor import Executor
from toolwise.executor.tasks import task_for
from toolwise.perception.abstract import abstract_state
from toolwise.problems import make_scene, stick_tube
from toolwise.world.sim import Simulator


def executor_for(seed, goal, perturb=None):
    scene = make_scene("stick-tube", seed)
    sim = Simulator(scene)
    task = task_for(scene, apriori_domain(), goal, abstract_state(scene, sim.observe()))
    return Executor(
        sim, scene, task, default_primitives(), np.random.default_rng(seed), perturb=perturb
    ), sim


def test_a_plan_is_executed_and_traced():
    executor, _ = executor_for(2, "holding(robot,stick2)")
    report = executor.run()
    assert report.success and report.executed == ["pickup(stick2)"] and report.repairs == 0
    first, last = report.trace.steps[0].abstract, report.trace.steps[-1].abstract
    assert "empty(gripper)" in {str(a) for a in first.atoms}
    assert "holding(robot,stick2)" in {str(a) for a in last.atoms}
    times = [s.t for s in report.trace.steps]
    assert times == sorted(times) and len(times) > 10
    assert json.loads(json.dumps(report.trace.to_json()))["states"][0]["t"] == times[0]


def test_an_outside_push_mid_plan_is_seen_and_repaired():
    holder = {}

    def knock_the_stick_away(step, action):
        if step == 0 and "knocked" not in holder:
            holder["knocked"] = True
            sim = holder["sim"]
            sim.set_gripper(closed=False)  # the push knocks it out of the gripper...
            sim.advance(0.3)
            spec = sim.scene.object("stick2")  # ...and back where it first lay
            sim.place("stick2", spec.x, spec.y, spec.yaw)
            sim.advance(0.5)

    executor, sim = executor_for(1, "holding(robot,stick2)", knock_the_stick_away)
    holder["sim"] = sim
    report = executor.run()
    assert report.success, report.reason
    assert report.repairs == 1
    assert report.executed == ["pickup(stick2)", "pickup(stick2)"]
    assert any("did not achieve holding(robot,stick2)" in e for e in report.events)


def test_no_plan_is_reported_not_flailed():
    executor, sim = executor_for(1, "holding(robot,reward)")
    report = executor.run()
    assert not report.success and "not in(reward,tube1)" in report.reason
    assert report.executed == [] and sim.time < 0.1


def test_the_problems_pddl_has_the_behaviours_models():
    shipped = {a.name: a for a in stick_tube.apriori_domain().actions}
    generic = {a.name: a for a in apriori_domain(rooms=False).actions}
    assert shipped == generic


def test_execute_command_reports_json():
    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "toolwise",
            "execute",
            "stick-tube",
            "--seed",
            "1",
            "--goal",
            "holding(robot,stick2)",
            "--json",
        ],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stderr
    report = json.loads(out.stdout)
    assert report["success"] and report["plan"] == ["pickup(stick2)"]
    assert report["sim_time_s"] > 0 and report["wall_time_s"] > 0
    bad = subprocess.run(
        [sys.executable, "-m", "toolwise", "execute", "stick-tube", "--goal", "holding(robot,"],
        capture_output=True,
        text=True,
    )
    assert bad.returncode == 2 and "--goal" in bad.stderr
