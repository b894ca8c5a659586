"""The ramp problem's instances, experiment pool and experiment scenes."""

import math

import pytest

from toolwise.core.errors import InputError
from toolwise.problems import evaluation_scene
from toolwise.problems.ramp.rival import suitable_ramp
from toolwise.problems.ramp.scene import experiment_pool, experiment_scene, make_scene
from toolwise.problems.ramp.truth import solvable, usable
from toolwise.world.objects import Kind

SEEDS = range(60)


def test_most_instances_have_a_ramp_the_rival_can_use():
    # The rival demonstrated on 45 of seeds 0-59 when this was written
    # (docs/commands.md, "The ramp"); its choice of ramp is the part that needs no physics.
    chosen = [suitable_ramp(s, s.of_kind(Kind.PLATFORM)[0]) for s in map(make_scene, SEEDS)]
    assert sum(r is not None for r in chosen) >= 0.7 * len(SEEDS)


def test_instances_mix_usable_ramps_with_ones_that_will_not_do():
    ramps = [
        (r, s.of_kind(Kind.PLATFORM)[0])
        for s in map(make_scene, SEEDS)
        for r in s.of_kind(Kind.RAMP)
    ]
    good = sum(usable(r, p) for r, p in ramps)
    assert 0.4 * len(ramps) < good < 0.9 * len(ramps)
    assert 0.6 * len(SEEDS) <= sum(map(solvable, map(make_scene, SEEDS))) < len(SEEDS)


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
