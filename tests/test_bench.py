"""The planning benchmark runs end to end and reports its figures."""

import subprocess
import sys

import pytest

from toolwise.bench.plan import BenchConfig, render_table, run_benchmark


def test_plan_benchmark_reports_ratios_against_pyperplan():
    report = run_benchmark(BenchConfig(repeats=1, sizes=(4,), backends=("auto", "gbfs")))
    rows = {row["task"]: row for row in report["tasks"]}
    carry = rows["carry-4"]
    assert carry["pyperplan"]["whole_process_s"] > 0
    for name in ("auto", "gbfs"):
        figures = carry["backends"][name]
        assert figures["outcome"] == "plan" and figures["plan_length"] == 15
        assert figures["whole_process_ratio"] > 0 and figures["in_process_ratio"] > 0
    assert rows["stick-tube-reward"]["backends"]["gbfs"]["outcome"] == "no-plan"
    assert report["target"]["up_to_n"] == 12
    assert "x pyperplan" in render_table(report)


def test_bench_command_rejects_unknown_names():
    out = subprocess.run(
        [sys.executable, "-m", "toolwise", "bench", "nope"], capture_output=True, text=True
    )
    assert out.returncode == 2
    ok = subprocess.run(
        [sys.executable, "-m", "toolwise", "bench", "plan", "--repeats", "0"],
        capture_output=True,
        text=True,
    )
    assert ok.returncode == 2 and "repeats" in ok.stderr


def test_sim_benchmark_reports_real_time_factors():
    from toolwise.bench.sim import render_table
    from toolwise.bench.sim import run_benchmark as run_sim
    from toolwise.problems import PROBLEMS

    report = run_sim(repeats=1, render=False)
    assert {row["scene"] for row in report["scenes"]} == set(PROBLEMS)
    for row in report["scenes"]:
        assert row["sim_time_s"] == 10.0 and row["headless_real_time_factor"] > 1.0
    assert report["target"]["min_headless_real_time_factor"] == 100.0
    assert "real time" in render_table(report)


def test_rrt_benchmark_reports_median_and_p95():
    from toolwise.bench.rrt import run_benchmark as run_rrt

    report = run_rrt(instances=1, goals=3)
    for row in report["scenes"]:
        assert row["tasks"] == 3 and row["median_s"] > 0 and row["p95_s"] >= row["median_s"]
    assert report["target"]["max_median_s"] == 0.020


def test_executor_benchmark_reports_success_rates():
    from toolwise.bench.executor import run_benchmark as run_executor

    report = run_executor(placements=2)
    assert {r["kind"] for r in report["kinds"]} == {"stick", "box"}
    for row in report["kinds"]:
        assert 0.0 <= row["success_rate"] <= 1.0 and row["real_time_factor"] > 1.0


@pytest.mark.slow
def test_attempt_benchmark_reports_rates_and_planning_times():
    from toolwise.bench.attempt import run_benchmark as run_attempt

    report = run_attempt(instances=2)
    assert report["suitable"]["attempts"] + report["unsuitable"]["attempts"] >= 2
    assert (
        report["median_planning_s"] >= 0.0
        or report["median_planning_s"] != report["median_planning_s"]
    )
    assert 0.0 <= report["peer"]["success_rate"] <= 1.0
    assert set(report["target"]) >= {"min_success_rate", "min_correct_failure_rate", "met"}


def test_ramp_benchmark_reports_rates_for_clear_and_other_ramps():
    from toolwise.bench.ramp import render_table
    from toolwise.bench.ramp import run_benchmark as run_ramp

    report = run_ramp(instances=1, first_seed=4003)
    assert report["demonstrated"]  # the rival manages instance 4003
    assert report["clear"]["attempts"] + report["other"]["attempts"] == 3
    assert report["clear"]["attempts"] >= 1  # graded clear: a straight push would do
    assert 0.0 <= report["clear"]["success_rate"] <= 1.0
    assert report["p95_planning_s"] >= report["median_planning_s"] > 0.0
    assert "clear straight push" in render_table(report) and "95th percentile" in render_table(
        report
    )


def test_tray_benchmark_grades_rimmed_trays_and_the_others():
    from toolwise.bench.tray import render_table
    from toolwise.bench.tray import run_benchmark as run_tray

    report = run_tray(instances=1, first_seed=3)
    assert report["demonstrated"]  # the rival manages instance 3
    # tray1 (the rival's own) and tray3 are rimmed and upright; tray2 lies upside down.
    assert report["rimmed"]["attempts"] == 2 and report["other"]["attempts"] == 1
    assert report["rimmed"]["success_rate"] == 1.0
    assert report["other"]["correct_failure_rate"] == 1.0
    assert report["median_planning_s"] > 0.0
    assert "upright, rimmed" in render_table(report)


def test_ilp_benchmark_reports_accuracy_time_and_the_peer():
    from toolwise.bench.ilp import render_table
    from toolwise.bench.ilp import run_benchmark as run_ilp

    report = run_ilp(repeats=1)
    assert len(report["rows"]) == 3 * 3 * 4
    assert {r["noise_kind"] for r in report["rows"]} == {"none", "flipped", "missed"}
    row = next(r for r in report["rows"] if r["concept"] == "stick-tube" and r["examples"] == 64)
    assert row["accuracy"] >= 0.9 and row["accuracy_ratio"] > 1
    assert report["max_time_64_s"] > 0 and isinstance(report["met"], bool)
    assert "slowest with 64 examples" in render_table(report)


def test_experiments_benchmark_compares_with_random_choice():
    from toolwise.bench.experiments import render_table
    from toolwise.bench.experiments import run_benchmark as run_experiments

    report = run_experiments(campaigns=1)
    strategies = {(r["concept"], r["strategy"]) for r in report["rows"]}
    assert ("stick-tube", "random") in strategies and ("tray", "informative") in strategies
    assert set(report["experiments_ratio_to_random"]) == {"stick-tube", "ramp", "tray"}
    assert "informative needs" in render_table(report)


def test_ground_benchmark_compares_operators_and_time_with_pyperplan():
    from toolwise.bench.ground import render_table as ground_table
    from toolwise.bench.ground import run_benchmark as run_ground

    report = run_ground(sizes=(5, 6), repeats=1)
    for row in report["rows"]:
        assert row["toolwise_operators"] == row["pyperplan_operators"] > 0
        assert row["toolwise_s"] > 0 and row["pyperplan_s"] > 0
    assert report["target"] == {"size": 8, "max_s": 5.0, "met": False}  # no 8 x 8 grid ran
    assert "pyperplan" in ground_table(report)
