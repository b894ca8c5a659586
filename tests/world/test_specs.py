"""Bad scene specs are SpecErrors that name the file, the field and the value."""

import math
import subprocess
import sys

import pytest

from tests.world.helpers import empty_scene
from toolwise.core.errors import SpecError
from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.spec import load_scene

GOOD = """name = "mine"
[robot]
x = 0.0
y = 0.0
[[objects]]
name = "tube1"
kind = "tube"
x = 1.5
y = 0.0
yaw = 1.5708
length = 0.5
width = 0.1
height = 0.08
[[objects]]
name = "reward"
kind = "box"
x = 1.5
y = 0.0
length = 0.06
width = 0.06
height = 0.06
colour = "yellow"
"""


def write(tmp_path, text):
    path = tmp_path / "scene.toml"
    path.write_text(text)
    return path


def test_a_good_spec_loads(tmp_path):
    scene = load_scene(write(tmp_path, GOOD))
    assert scene.name == "mine" and scene.object("reward").colour == "yellow"


@pytest.mark.parametrize(
    "change,field,value",
    [
        (("length = 0.5", "length = -0.5"), "objects[0].length", -0.5),
        (("width = 0.06", "width = 0.0"), "objects[1].width", 0.0),
        (('kind = "tube"', 'kind = "teapot"'), "objects[0].kind", "teapot"),
        (("height = 0.08\n", ""), "objects[0].height", None),
        (('colour = "yellow"', 'colour = "plaid"'), "objects[1].colour", "plaid"),
        (("x = 1.5\ny = 0.0\nyaw", 'x = "far"\ny = 0.0\nyaw'), "objects[0].x", "far"),
    ],
)
def test_bad_fields_are_named(tmp_path, change, field, value):
    path = write(tmp_path, GOOD.replace(*change, 1))
    with pytest.raises(SpecError) as info:
        load_scene(path)
    message = str(info.value)
    assert message.startswith(str(path)) and field in message
    assert info.value.info["field"] == field and info.value.info["value"] == value


def test_overlapping_bodies_are_refused(tmp_path):
    crowded = GOOD + GOOD[GOOD.index('[[objects]]\nname = "reward"') :].replace(
        '"reward"', '"reward2"'
    )
    with pytest.raises(SpecError, match="'reward' and 'reward2' overlap"):
        load_scene(write(tmp_path, crowded))


def test_an_object_on_the_robot_is_refused():
    box = ObjectSpec("box1", Kind.BOX, 0.0, 0.0, 0.1, 0.1, 0.1)
    with pytest.raises(SpecError, match="overlap"):
        empty_scene(box)


def test_a_reward_in_a_tube_is_not_an_overlap(tmp_path):
    load_scene(write(tmp_path, GOOD))


def test_malformed_toml_names_the_file(tmp_path):
    path = write(tmp_path, "name = \n")
    with pytest.raises(SpecError, match="not valid TOML"):
        load_scene(path)


def test_the_cli_reports_a_bad_spec_in_one_line(tmp_path):
    path = write(tmp_path, GOOD.replace("length = 0.5", "length = -0.5"))
    out = subprocess.run(
        [sys.executable, "-m", "toolwise", "render", str(path), "--out", str(tmp_path / "x.png")],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 2
    assert len(out.stderr.strip().splitlines()) == 1 and "objects[0].length" in out.stderr


def test_the_watch_place_must_be_free():
    from toolwise.world.robot import RobotSpec
    from toolwise.world.scene import SceneSpec

    box = ObjectSpec("box1", Kind.BOX, 2.0, 2.0, 0.1, 0.1, 0.1)
    with pytest.raises(SpecError, match="'box1' and 'learner' overlap"):
        SceneSpec("s", (box,), watch=RobotSpec("learner", 2.0, 2.0, 0.0))


def test_a_trays_orientation_is_set_by_name_and_nothing_else_symbolic_but_colour():
    tray = ObjectSpec("tray1", Kind.TRAY, 0.0, 0.0, 0.5, 0.3, 0.03, rim=0.02)
    down = tray.with_symbols(orientation="down")
    assert down.upside_down and down.symbols()["orientation"] == "down"
    assert down.with_symbols(orientation="up") == tray
    assert tray.with_symbols(colour="red").colour == "red"
    with pytest.raises(SpecError, match="cannot set orientation"):
        tray.with_symbols(orientation="sideways")
    with pytest.raises(SpecError, match="cannot set orientation"):
        ObjectSpec("stick1", Kind.STICK, 0, 0, 0.5, 0.03, 0.03).with_symbols(orientation="up")


def test_attributes_are_set_by_name_a_ramps_slope_through_its_length():
    ramp = ObjectSpec("ramp1", Kind.RAMP, 0.0, 0.0, 0.6, 0.5, 0.15)
    made = ramp.with_attributes("made1", height=0.2, slope=math.radians(20.0))
    assert made.name == "made1" and made.height == 0.2 and made.width == 0.5
    assert made.slope == pytest.approx(math.radians(20.0), abs=1e-3)
    with pytest.raises(SpecError, match="cannot set area"):
        ramp.with_attributes("made2", area=0.3)
    with pytest.raises(SpecError, match="cannot set slope"):
        ObjectSpec("stick1", Kind.STICK, 0, 0, 0.5, 0.03, 0.03).with_attributes("s", slope=0.2)
    with pytest.raises(SpecError, match="slope must lie"):
        ramp.with_attributes("made3", slope=2.0)


def test_a_made_tray_prints_as_toml_that_loads_as_the_same_tray(tmp_path):
    from toolwise.commands.create import to_toml

    tray = ObjectSpec(
        "made_tool", Kind.TRAY, 2.0, 1.0, 0.49, 0.41, 0.05, mass=0.6, rim=0.022, upside_down=True
    )
    text = to_toml(tray)
    assert "rim = 0.022" in text and "upside_down = true" in text
    path = tmp_path / "made.toml"
    path.write_text("[robot]\nx = 0.0\ny = 0.0\n" + text + "\n")
    (loaded,) = load_scene(path).objects
    assert loaded == tray


def test_a_hook_has_its_tip_across_the_far_end_on_the_side_its_sign_says():
    hook = ObjectSpec("hook1", Kind.HOOK, 0.0, 0.0, 0.6, 0.03, 0.03, tip=-0.08)
    handle, tip = hook.parts()
    assert tip.x == pytest.approx(0.3 - 0.015) and tip.y == pytest.approx(-(0.015 + 0.04))
    assert tip.half[1] == pytest.approx(0.04)
    assert hook.attributes()["tip"] == pytest.approx(0.08)
    assert hook.symbols()["tip_side"] == "right"
    left = hook.with_symbols(tip_side="left")
    assert left.tip == pytest.approx(0.08) and left.with_symbols(tip_side="right") == hook
    assert hook.with_attributes("made1", tip=0.05).tip == pytest.approx(-0.05)  # keeps its side


def test_a_hook_needs_a_tip_a_tip_needs_a_hook_and_only_a_tube_is_closed():
    with pytest.raises(SpecError, match="tip must be nonzero on a hook"):
        ObjectSpec("hook1", Kind.HOOK, 0.0, 0.0, 0.6, 0.03, 0.03)
    with pytest.raises(SpecError, match="tip must be nonzero on a hook"):
        ObjectSpec("stick1", Kind.STICK, 0.0, 0.0, 0.6, 0.03, 0.03, tip=0.05)
    with pytest.raises(SpecError, match="closed must be true or false"):
        ObjectSpec("box1", Kind.BOX, 0.0, 0.0, 0.1, 0.1, 0.1, closed=True)
    with pytest.raises(SpecError, match="cannot set tip"):
        ObjectSpec("stick1", Kind.STICK, 0.0, 0.0, 0.6, 0.03, 0.03).with_attributes("s", tip=0.1)


def test_a_closed_tube_has_an_end_wall_at_its_far_end_and_still_holds_a_reward(tmp_path):
    from dataclasses import replace

    closed = GOOD.replace("height = 0.08", "height = 0.08\nclosed = true")
    tube = load_scene(write(tmp_path, closed)).object("tube1")
    assert tube.closed and len(tube.parts()) == len(replace(tube, closed=False).parts()) + 1
    end = tube.parts()[-1]
    assert end.x == pytest.approx(0.25 + 0.01) and end.half[1] > tube.width / 2


def test_a_hook_and_a_closed_tube_print_as_toml_that_loads_the_same(tmp_path):
    from toolwise.commands.create import to_toml

    hook = ObjectSpec("hook1", Kind.HOOK, 0.5, 0.5, 0.6, 0.03, 0.03, mass=0.15, tip=0.07)
    tube = ObjectSpec("tube1", Kind.TUBE, 1.5, 0.0, 0.4, 0.2, 0.08, closed=True)
    path = tmp_path / "hook.toml"
    path.write_text("[robot]\nx = 0.0\ny = 0.0\n" + to_toml(hook) + "\n" + to_toml(tube) + "\n")
    assert load_scene(path).objects == (hook, tube)


def test_a_hooks_room_when_placed_covers_its_tip():
    hook = ObjectSpec("hook1", Kind.HOOK, 1.0, 2.0, 0.6, 0.03, 0.03, yaw=0.7, tip=0.12)
    cover = hook.padded(0.0)
    assert cover.kind is Kind.STICK and cover.width == pytest.approx(0.15)
    # The tip's outer end, in the world, lies inside the cover.
    c, s = math.cos(hook.yaw), math.sin(hook.yaw)
    px, py = 0.29, 0.015 + 0.12
    wx, wy = hook.x + c * px - s * py, hook.y + s * px + c * py
    lx = c * (wx - cover.x) + s * (wy - cover.y)
    ly = -s * (wx - cover.x) + c * (wy - cover.y)
    assert abs(lx) <= cover.length / 2 and abs(ly) <= cover.width / 2 + 1e-9
