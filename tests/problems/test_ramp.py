"""The ramp problem's instances, experiment pool and experiment scenes."""

import math
from collections import Counter

import pytest

from toolwise.core.errors import InputError
from toolwise.problems import evaluation_scene
from toolwise.problems.ramp.rival import suitable_ramp
from toolwise.problems.ramp.scene import experiment_pool, experiment_scene, make_scene
from toolwise.problems.ramp.truth import grade, solvable, usable
from toolwise.world.objects import Kind

SEEDS = range(60)


def test_most_instances_have_a_ramp_the_rival_can_use():
    # Its choice of ramp is the part that needs no physics; the rival demonstrated
    # on 26 of seeds 0-39 when this was written (docs/commands.md, "The ramp").
    chosen = [suitable_ramp(s, s.of_kind(Kind.PLATFORM)[0]) for s in map(make_scene, SEEDS)]
    assert sum(r is not None for r in chosen) >= 0.65 * len(SEEDS)


def test_instances_drawn_naturally_mix_every_grade():
    # The ramps' heights and slopes are drawn across the measured boundaries, so some
    # instances have no ramp that will do and some have their best inside a band.
    ramps = [
        (r, s.of_kind(Kind.PLATFORM)[0])
        for s in map(make_scene, SEEDS)
        for r in s.of_kind(Kind.RAMP)
    ]
    good = sum(usable(r, p) for r, p in ramps)
    assert 0.2 * len(ramps) < good < 0.6 * len(ramps)
    grades = Counter(grade(make_scene(s)) for s in SEEDS)
    assert grades["solvable"] >= 0.6 * len(SEEDS)
    assert grades["unsolvable"] >= 0.05 * len(SEEDS) and grades["ambiguous"] > 0


def test_the_same_seed_gives_the_same_instance():
    assert make_scene(7) == make_scene(7)
    assert make_scene(7) != make_scene(8)


def test_the_pool_spreads_heights_lengths_and_widths_around_platforms_of_several_heights():
    pool = experiment_pool(3)
    assert len(pool["ramp"]) == 10 and len({p.height for p in pool["platform"]}) == 3
    heights = [r.height for r in pool["ramp"]]
    lows = min(p.height for p in pool["platform"])
    highs = max(p.height for p in pool["platform"])
    assert min(heights) < lows - 0.03 and max(heights) > highs  # some too low, some high
    assert max(r.slope for r in pool["ramp"]) > math.radians(27)  # and some too steep


def test_an_experiment_scene_puts_the_given_objects_under_the_given_names():
    pool = experiment_pool(0)
    ramp, platform = pool["ramp"][4], pool["platform"][1]
    scene = experiment_scene({"ramp2": ramp, "platform1": platform}, seed=5)
    assert scene.object("ramp2").height == ramp.height
    assert scene.object("platform1").height == platform.height
    assert scene.object("reward").on == "platform1"
    with pytest.raises(InputError, match="one platform"):
        experiment_scene({"ramp2": ramp}, seed=5)


def test_evaluation_instances_are_graded_by_the_truth():
    assert solvable(evaluation_scene("ramp", 3, True))
    assert not solvable(evaluation_scene("ramp", 4, False))


def test_the_boundary_sweep_makes_ramps_that_far_across_each_axis():
    from toolwise.problems.ramp.truth import SAFE_RISE_M, SAFE_SLOPE_RAD, sweep_objects

    low = sweep_objects("height_margin", -0.02, 0)
    assert low["ramp"].height - low["platform"].height == pytest.approx(-0.02, abs=1e-3)
    assert low["ramp"].slope == pytest.approx(SAFE_SLOPE_RAD, abs=1e-3)
    steep = sweep_objects("slope", 0.5, 4)
    assert steep["ramp"].slope == pytest.approx(0.5, abs=1e-3)
    assert steep["ramp"].height - steep["platform"].height == pytest.approx(SAFE_RISE_M, abs=1e-3)
    assert steep["platform"].height > low["platform"].height  # the runs spread the platforms
    with pytest.raises(InputError, match="no sweep axis"):
        sweep_objects("width", 0.4, 0)


def test_a_ramp_inside_a_measured_band_is_judged_neither_way():
    from toolwise.problems.ramp.truth import judged

    platform = make_scene(0).of_kind(Kind.PLATFORM)[0]
    ramp = make_scene(0).of_kind(Kind.RAMP)[0]

    def at(rise, slope):
        height = platform.height + rise
        return ramp.with_attributes("ramp1", height=height, slope=slope)

    assert judged(at(0.0, 0.3), platform) is True
    assert judged(at(-0.02, 0.3), platform) is None  # within the height band
    assert judged(at(0.0, 0.49), platform) is None  # within the slope band
    assert judged(at(-0.04, 0.3), platform) is False
    assert judged(at(0.0, 0.55), platform) is False


def test_a_made_ramp_takes_the_lane_of_one_at_hand_facing_the_platform():
    from toolwise.problems.ramp.scene import with_made

    scene = make_scene(9)
    like = scene.of_kind(Kind.RAMP)[0]
    made = like.with_attributes("made_tool", height=0.2, slope=0.4)
    placed = with_made(scene, made, seed=1)
    ramps = {r.name: r for r in placed.of_kind(Kind.RAMP)}
    assert "made_tool" in ramps and len(ramps) == len(scene.of_kind(Kind.RAMP))
    assert ramps["made_tool"].yaw == 0.0 and ramps["made_tool"].height == 0.2
    with pytest.raises(InputError, match="no lane"):
        with_made(scene, like.with_attributes("made_tool", height=0.3, slope=0.05), seed=1)
