"""``toolwise bench boundary``: fitting where success turns to failure, and one real run."""

import pytest

from toolwise.bench.boundary import fit_axis, render_table


def test_a_sharp_boundary_has_a_band_of_one_grid_step():
    fit = fit_axis(
        [(0.0, [False] * 3), (0.02, [False] * 3), (0.04, [True] * 3), (0.06, [True] * 3)]
    )
    assert fit.band == (0.02, 0.04) and fit.boundary == pytest.approx(0.03) and fit.monotone


def test_runs_that_disagree_widen_the_band_and_place_the_boundary_at_one_half():
    fit = fit_axis(
        [
            (0.0, [False, False]),
            (0.01, [True, False, False, False]),
            (0.02, [True, True, True, False]),
            (0.03, [True, True]),
        ]
    )
    assert fit.band == (0.0, 0.03) and not fit.monotone
    assert 0.01 < fit.boundary < 0.02


def test_a_failure_above_the_first_sure_success_widens_the_band_up_to_it():
    fit = fit_axis([(0.0, [False]), (0.01, [True]), (0.02, [False, True]), (0.03, [True])])
    assert fit.band == (0.0, 0.03)


def test_points_without_outcomes_are_left_out_and_a_sweep_that_never_crosses_is_an_error():
    fit = fit_axis([(0.0, [False]), (0.01, []), (0.02, [True])])
    assert fit.band == (0.0, 0.02)
    with pytest.raises(ValueError, match="did not cross"):
        fit_axis([(0.0, [True]), (0.1, [True])])


def test_an_axis_where_success_falls_with_the_value_is_fitted_mirrored():
    fit = fit_axis([(0.3, [True] * 3), (0.4, [True, False]), (0.5, [False] * 3)])
    assert fit.band == (0.3, 0.5) and not fit.rising and not fit.monotone
    assert fit.boundary == pytest.approx(0.4)


def test_a_sweep_whose_ends_never_worked_every_time_is_an_error_not_a_crash():
    with pytest.raises(ValueError, match="no end of the sweep"):
        fit_axis([(0.0, [False]), (0.1, [True, False]), (0.2, [True, False])])


@pytest.mark.slow
def test_a_point_runs_the_robots_own_trial_on_the_objects_the_truth_makes():
    from toolwise.bench.boundary import behaviour, run_point

    setting = behaviour("stick-tube", seeds=(0,))
    short = run_point(setting, "length_margin", -0.04, 0, 70_000)
    long = run_point(setting, "length_margin", 0.2, 0, 70_001)
    assert short["label"] == 0 and long["label"] == 1
    assert short["idealised"] is False and long["idealised"] is True
    assert long["objects"]["stick"]["length"] == pytest.approx(
        long["objects"]["tube"]["length"] + 0.2
    )
    report = {
        "problem": "stick-tube",
        "runs_per_point": 1,
        "axes": {},
        "peer": {
            "name": "ideal",
            "agrees_with_physics": 2,
            "judged_runs": 2,
            "agreement_rate": 1.0,
        },
    }
    assert "agrees with the physics on 2 of 2" in render_table(report)


@pytest.mark.slow
def test_the_ramps_sweep_climbs_what_is_gentle_and_fails_what_is_steep():
    from toolwise.bench.boundary import behaviour, run_point

    setting = behaviour("ramp", seeds=(0,))
    gentle = run_point(setting, "slope", 0.35, 1, 70_000)
    steep = run_point(setting, "slope", 0.6, 1, 70_001)
    assert gentle["label"] == 1 and steep["label"] == 0
    assert gentle["idealised"] and steep["idealised"]  # the peer cannot tell them apart
    fit = {"unit": "rad", "error": "no end of the sweep worked every time: widen it"}
    report = {
        "problem": "ramp",
        "runs_per_point": 1,
        "axes": {"slope": {**fit, "points": [], "inconclusive": []}},
        "peer": {
            "name": "ideal",
            "agrees_with_physics": 1,
            "judged_runs": 2,
            "agreement_rate": 0.5,
        },
    }
    assert "slope              no fit: no end" in render_table(report)


@pytest.mark.slow
def test_the_trays_sweep_loads_every_load_of_the_group():
    from toolwise.bench.boundary import behaviour, run_point

    setting = behaviour("tray", seeds=(0, 1))
    short = run_point(setting, "length_margin", -0.02, 0, 70_000)
    ample = run_point(setting, "rim", 0.02, 0, 70_001)
    assert short["label"] == 0 and ample["label"] == 1, (short["reason"], ample["reason"])
    assert short["idealised"] is False and ample["idealised"] is True
    assert len(ample["objects"]["box"]) == 5 and ample["objects"]["tray"]["rim"] == 0.02


@pytest.mark.slow
def test_the_hooks_sweep_pulls_with_the_tip_toward_the_reward_and_fails_turned_away():
    from toolwise.bench.boundary import behaviour, run_point

    setting = behaviour("hook-tube", seeds=(1,))
    away = run_point(setting, "facing", -1.0, 0, 70_000)
    toward = run_point(setting, "facing", 1.0, 0, 70_003)
    assert away["label"] == 0 and toward["label"] == 1, (away["reason"], toward["reason"])
    assert away["idealised"] is False and toward["idealised"] is True
