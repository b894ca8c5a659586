"""The stick-and-tube truth: the measured boundary, its band, and how instances are graded."""

from dataclasses import replace

import pytest

from toolwise.problems import evaluation_scene, grade, natural_instance
from toolwise.problems.stick_tube import truth
from toolwise.world.objects import Kind, ObjectSpec

TUBE = ObjectSpec("tube1", Kind.TUBE, 1.6, 0.0, 0.5, 0.1, 0.08)


def stick(length_margin, width_margin):
    return ObjectSpec("stick1", Kind.STICK, 0.0, 1.0, 0.5 + length_margin, 0.1 - width_margin, 0.03)


def test_a_stick_beyond_both_bands_will_do_and_one_short_of_either_will_not():
    assert truth.judged(stick(0.2, 0.03), TUBE) is True
    assert truth.judged(stick(0.03, 0.03), TUBE) is False  # too short by the physics
    assert truth.judged(stick(0.2, -0.005), TUBE) is False  # too wide
    assert truth.useful(stick(0.03, 0.03), TUBE)  # Figure 3's concept says it would do


def test_inside_a_band_is_neither():
    assert truth.judged(stick(sum(truth.LENGTH_BAND_M) / 2, 0.03), TUBE) is None
    assert truth.judged(stick(0.2, 0.01), TUBE) is None


def test_an_instance_is_graded_by_its_best_stick():
    scene = natural_instance("stick-tube", 0)
    (tube,) = scene.of_kind(Kind.TUBE)
    sticks = scene.of_kind(Kind.STICK)
    inside = sum(truth.LENGTH_BAND_M) / 2  # longer than the tube by a length inside the band
    ambiguous = replace(
        scene,
        objects=(
            tube,
            *(replace(s, length=tube.length + inside, width=tube.width - 0.05) for s in sticks),
        ),
    )
    assert truth.grade(ambiguous) == "ambiguous"
    none = replace(scene, objects=(tube, *(replace(s, length=tube.length) for s in sticks)))
    assert truth.grade(none) == "unsolvable"
    one = replace(
        none,
        objects=(
            *none.objects[:-1],
            replace(sticks[-1], length=tube.length + 0.3, width=tube.width - 0.04),
        ),
    )
    assert truth.grade(one) == "solvable"


def test_natural_instances_are_the_generators_and_hold_every_grade():
    grades = [grade("stick-tube", natural_instance("stick-tube", k)) for k in range(60)]
    assert {"solvable", "unsolvable", "ambiguous"} <= set(grades)
    assert natural_instance("stick-tube", 3) == natural_instance("stick-tube", 3)


def test_benchmarks_that_need_one_kind_take_the_first_graded_so():
    assert grade("stick-tube", evaluation_scene("stick-tube", 5, True)) == "solvable"
    assert grade("stick-tube", evaluation_scene("stick-tube", 5, False)) == "unsolvable"


def test_the_sweep_makes_a_stick_across_the_boundary_on_one_axis_only():
    objects = truth.sweep_objects("length_margin", 0.04, 1)
    s, t = objects["stick"], objects["tube"]
    assert s.length - t.length == pytest.approx(0.04)
    assert t.width - s.width == pytest.approx(truth.SAFE_WIDTH_M)
    assert truth.idealised(objects)
