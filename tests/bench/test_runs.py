"""The figures every attempt benchmark reports, over its rows."""

import math

from toolwise.bench.runs import attempt_figures


def row(planning, replans=0, wall=1.0):
    return {"planning_s": planning, "replans": replans, "wall_time_s": wall}


def test_the_planning_times_are_summed_up_by_their_median_and_95th_percentile():
    figures = attempt_figures([row([0.1, 0.2]), row([0.3, 0.4, 10.0], replans=2)])
    assert figures["median_planning_s"] == 0.3
    assert math.isclose(figures["p95_planning_s"], 0.4 + 0.8 * (10.0 - 0.4))  # 95% of 4 gaps
    assert figures["mean_replans"] == 1.0


def test_one_plan_is_its_own_percentile_and_none_gives_nan():
    assert attempt_figures([row([0.25])])["p95_planning_s"] == 0.25
    assert math.isnan(attempt_figures([row([])])["p95_planning_s"])
