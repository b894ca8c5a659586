"""The tray problem's instances, experiment pool, experiment scenes and truth."""

import math
from dataclasses import replace

import pytest

from toolwise.core.errors import InputError
from toolwise.problems import evaluation_scene
from toolwise.problems.tray import truth
from toolwise.problems.tray.rival import suitable_tray
from toolwise.problems.tray.scene import experiment_pool, experiment_scene, make_scene
from toolwise.problems.tray.truth import solvable, usable
from toolwise.world.objects import Kind

SEEDS = range(60)


def test_about_two_in_three_instances_have_a_usable_tray():
    scenes = [make_scene(s) for s in SEEDS]
    assert 0.55 * len(SEEDS) <= sum(map(solvable, scenes)) <= 0.8 * len(SEEDS)
    # Whatever the rival would use is usable by the truth too.
    for scene in scenes:
        tray = suitable_tray(scene)
        if tray is not None:
            assert usable(tray, scene.of_kind(Kind.BOX))


def test_trays_lie_in_lanes_with_their_handles_toward_the_robot_and_room_around():
    for scene in map(make_scene, range(10)):
        trays = scene.of_kind(Kind.TRAY)
        assert len({round(t.y) for t in trays}) == len(trays)  # a lane each
        for tray in trays:
            assert abs(math.remainder(tray.yaw - math.pi, 2 * math.pi)) <= 0.15 + 1e-9
        for load in scene.of_kind(Kind.BOX):
            assert all(math.dist((load.x, load.y), (t.x, t.y)) > 0.35 for t in trays)


def test_a_tray_needs_a_rim_the_right_way_up_and_a_place_for_every_load():
    scene = make_scene(3)
    loads = scene.of_kind(Kind.BOX)
    tray1, tray2, tray3 = (scene.object(f"tray{i}") for i in (1, 2, 3))
    assert usable(tray1, loads)  # 0.47 m, a 27 mm rim
    assert tray2.upside_down and not usable(tray2, loads)
    assert tray3.length < 0.4 and not usable(tray3, loads)  # four places, five loads
    assert usable(tray3, loads[:4])


def test_the_pool_offers_trays_of_every_kind_and_load_sets_of_several_sizes():
    pool = experiment_pool(0)
    trays, sets = pool["tray"], pool["box"]
    assert len(trays) == 10 and len(sets) == 4
    assert any(t.rim == 0 for t in trays) and any(t.upside_down for t in trays)
    assert len({len(s) for s in sets}) > 1 and all(2 <= len(s) <= 5 for s in sets)
    assert min(t.length for t in trays) < 0.3 < 0.5 < max(t.length for t in trays)


def test_an_experiment_scene_puts_the_given_objects_under_the_given_names():
    pool = experiment_pool(0)
    tray, loads = pool["tray"][2], pool["box"][0]
    objects = {"tray2": tray, **{f"item{i + 1}": o for i, o in enumerate(loads)}}
    scene = experiment_scene(objects, seed=4)
    assert scene.object("tray2").length == tray.length
    assert {o.name for o in scene.of_kind(Kind.BOX)} == {f"item{i + 1}" for i in range(len(loads))}
    with pytest.raises(InputError, match="trays and some loads"):
        experiment_scene({"tray2": tray}, seed=4)


def test_evaluation_instances_are_graded_by_the_truth():
    assert solvable(evaluation_scene("tray", 3, True))
    assert not solvable(evaluation_scene("tray", 4, False))


def test_a_made_tray_takes_the_lane_of_a_tray_at_hand():
    from toolwise.problems.tray.scene import with_made

    scene = make_scene(5)  # the rival finds no tray here it would use
    like = min(scene.of_kind(Kind.TRAY), key=lambda t: t.name)
    made = like.with_attributes("made_tool", length=0.5, width=0.33, rim=0.02)
    placed = with_made(scene, made.with_symbols(orientation="up"))
    trays = {t.name: t for t in placed.of_kind(Kind.TRAY)}
    assert "made_tool" in trays and len(trays) == len(scene.of_kind(Kind.TRAY))
    assert (trays["made_tool"].x, trays["made_tool"].y) == (like.x, like.y)
    assert usable(trays["made_tool"], placed.of_kind(Kind.BOX))
    with pytest.raises(InputError, match="no lane"):  # far too long for any lane's room
        with_made(scene, like.with_attributes("made_tool", length=3.5))


def test_each_load_is_laid_out_at_its_own_size_as_put_on_lays_it_out():
    # Natural instance 33: a tray 0.23 m wide, loads of 4.7 to 6.9 cm. Laid out at the
    # largest size it has one row of three places; the robot loaded all five on it.
    from toolwise.problems import natural_instance

    instance = natural_instance("tray", 33)
    tray = instance.object("tray3")
    loads = instance.of_kind(Kind.BOX)
    assert 0.22 < tray.width < 0.235 and truth.fits(tray, loads)
    big = [replace(o, length=0.069, width=0.069) for o in loads]
    assert not truth.fits(tray, big)  # five as large as the largest do not fit


def test_the_sweep_sets_a_tray_at_its_least_side_and_across_it():
    for side in ("length", "width"):
        at = truth.sweep_objects(f"{side}_margin", 0.0, 1)
        short = truth.sweep_objects(f"{side}_margin", -0.02, 1)
        assert truth.fits(at["tray"], at["box"]) and not truth.judge(short)
        assert getattr(at["tray"], side) - getattr(short["tray"], side) == pytest.approx(0.02)
        other = "width" if side == "length" else "length"
        assert getattr(at["tray"], other) == truth.AMPLE[other]
    flat = truth.sweep_objects("rim", 0.0, 1)
    assert not truth.judge(flat) and not flat["tray"].upside_down
    drawn = make_scene(truth.SWEEP_FIRST_SEED + 1).of_kind(Kind.BOX)
    assert flat["box"] == tuple(drawn), "each run carries the loads of an instance drawn"


def test_inside_a_measured_band_a_tray_is_judged_neither_way():
    ample = truth.sweep_objects("rim", 0.02, 0)
    tray, loads = ample["tray"], ample["box"]
    assert truth.judged(tray, loads) is True
    assert truth.judged(replace(tray, rim=0.004), loads) is False  # failed 3 of 3
    assert truth.judged(replace(tray, rim=0.006), loads) is None  # worked 2 of 3
    least = truth.least("width", loads, tray)
    assert truth.judged(replace(tray, width=least), loads) is None
    assert truth.judged(replace(tray, width=least + truth.WIDTH_BAND_M), loads) is True
    assert truth.judged(replace(tray, width=least - 0.005), loads) is False


@pytest.mark.parametrize("seed", [425, 455, 1439])
def test_a_tray_turned_toward_its_neighbour_is_drawn_again(seed):
    # These draws left no room between two trays' sides; they failed to build.
    scene = make_scene(seed)
    assert len(scene.of_kind(Kind.TRAY)) == 3
