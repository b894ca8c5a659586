"""The hook's truth: which hooks pull the reward out, how instances are graded, the sweep."""

from dataclasses import replace

import pytest

from toolwise.problems import grade, natural_instance, truth_of
from toolwise.problems.hook_tube import truth
from toolwise.world.objects import Kind, ObjectSpec

TUBE = replace(ObjectSpec("tube", Kind.TUBE, 1.5, 0.0, 0.4, 0.25, 0.08), closed=True)
LEFT = ObjectSpec("reward", Kind.BOX, 1.6, 0.09, 0.06, 0.06, 0.06)  # against the +y wall


def hook(length=0.8, tip=0.07, width=0.03):
    return ObjectSpec("hook", Kind.HOOK, 0.0, 0.0, length, width, 0.03, tip=tip)


def test_a_hook_beyond_every_band_facing_the_reward_will_do_and_one_short_of_any_will_not():
    assert truth.judged(hook(), TUBE, LEFT) is True
    assert truth.judged(hook(tip=-0.07), TUBE, LEFT) is False  # its tip faces away
    assert truth.judged(hook(tip=0.2), TUBE, LEFT) is False  # too long to pass beside it
    assert truth.judged(hook(tip=0.005), TUBE, LEFT) is False  # too short to catch it
    assert truth.judged(hook(length=0.35), TUBE, LEFT) is False  # does not reach past it
    stick = ObjectSpec("stick", Kind.STICK, 0.0, 0.0, 0.8, 0.03, 0.03)
    assert truth.judged(stick, TUBE, LEFT) is False  # only pushes it further in


def test_inside_a_band_is_neither():
    assert truth.judged(hook(tip=sum(truth.CATCH_BAND_M) / 2), TUBE, LEFT) is None
    assert truth.judged(hook(length=TUBE.length + sum(truth.LENGTH_BAND_M) / 2), TUBE, LEFT) is None


def test_facing_is_read_in_the_tubes_own_frame():
    turned = replace(TUBE, yaw=3.141592653589793)  # gone into from +x: its left is -y
    assert truth.judged(hook(tip=-0.07), turned, replace(LEFT, x=1.4)) is True


def test_whether_a_hook_faces_the_reward_cannot_be_said_of_the_objects_alone():
    assert truth.judge({"hook": hook(), "tube": TUBE}) is None
    assert truth.judge({"hook": hook(), "tube": TUBE, "box": LEFT}) is True


def test_natural_instances_are_the_generators_and_hold_every_grade():
    assert truth_of("hook-tube") is truth
    grades = [grade("hook-tube", natural_instance("hook-tube", k)) for k in range(60)]
    assert {"solvable", "unsolvable", "ambiguous"} <= set(grades)


def test_the_sweep_turns_the_hook_toward_the_reward_or_away_on_the_facing_axis():
    for value in (1.0, -1.0):
        objects = truth.sweep_objects("facing", value, 0)
        named = {"hook3": objects["hook"], "tube1": objects["tube"]}
        for seed in range(6):  # the reward's side is the instance's
            scene = truth.sweep_scene(named, seed)
            tube, reward, turned = (scene.object(n) for n in ("tube1", "reward", "hook3"))
            assert truth.facing(turned, tube, reward) is (value > 0)


@pytest.mark.parametrize("axis", ["pass_margin", "tip", "length_margin"])
def test_the_sweep_moves_one_measure_and_keeps_the_others_safe(axis):
    for run in range(truth.SWEEP_RUNS):
        for value in truth.SWEEPS[axis]:
            objects = truth.sweep_objects(axis, value, run)
            h, t = objects["hook"], objects["tube"]
            measures = {
                "pass_margin": t.width - h.tip - h.width,
                "tip": h.tip,
                "length_margin": h.length - t.length,
            }
            wanted = max(value, 0.001) if axis == "tip" else value  # a tip of 0 is 1 mm
            assert measures[axis] == pytest.approx(wanted, abs=1e-3)
            for other, measured in measures.items():
                if other != axis:
                    band = {
                        "pass_margin": truth.PASS_BAND_M,
                        "tip": truth.CATCH_BAND_M,
                        "length_margin": truth.LENGTH_BAND_M,
                    }[other]
                    assert measured >= band[1], (axis, value, run, other)
