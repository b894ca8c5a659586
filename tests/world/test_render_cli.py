"""``toolwise render`` and ``toolwise problems`` as a user runs them."""

import json
import os
import subprocess
import sys

import imageio.v3 as iio
import numpy as np
import pytest

from toolwise.world.objects import Kind


def toolwise(*args, env=None):
    full = dict(os.environ)
    full.update(env or {})
    return subprocess.run(
        [sys.executable, "-m", "toolwise", *args],
        capture_output=True,
        text=True,
        env=full,
    )


def gl_available() -> bool:
    from toolwise.world._mujoco import GL_BACKEND

    return GL_BACKEND is not None


needs_gl = pytest.mark.skipif(not gl_available(), reason="no OpenGL platform on this machine")


@needs_gl
@pytest.mark.parametrize("camera", ["top", "perspective"])
def test_render_writes_a_picture_with_the_scene_in_it(tmp_path, camera):
    out = tmp_path / "x.png"
    result = toolwise("render", "stick-tube", "--seed", "1", "--camera", camera, "--out", str(out))
    assert result.returncode == 0, result.stderr
    from toolwise.problems import make_scene

    assert all(s.colour != "yellow" for s in make_scene("stick-tube", 1).of_kind(Kind.STICK))
    image = iio.imread(out)
    assert image.shape == (480, 640, 3)
    # The robot is red and the reward yellow (seen through the see-through tube):
    # both must show in the picture. In instance 1 no stick is yellow.
    rgb = image.astype(int)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    red = (r > 150) & (g < 80) & (b < 80)
    yellow = (r > 120) & (g > r - 40) & (b < r - 50)
    assert red.sum() > 50 and yellow.sum() > 10


def test_a_run_that_fails_before_its_first_frame_leaves_no_video_and_its_own_error(tmp_path):
    from toolwise.core.errors import InputError
    from toolwise.world.render import VideoWriter

    out = tmp_path / "demonstration.mp4"
    with pytest.raises(InputError, match="no frame yet"), VideoWriter(out):
        raise InputError("no frame yet")
    assert list(tmp_path.iterdir()) == []


@needs_gl
def test_render_writes_a_video_of_a_drive(tmp_path):
    out = tmp_path / "drive.mp4"
    result = toolwise(
        "render", "ramp", "--out", str(out), "--json", "--width", "320", "--height", "240"
    )
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    frames = iio.imread(out, index=None)
    assert len(frames) == report["frames"] == 130
    assert not np.array_equal(frames[0], frames[-1]), "the robot moved"


def test_without_opengl_render_fails_in_one_line_and_simulation_still_works(tmp_path):
    result = toolwise(
        "render", "stick-tube", "--out", str(tmp_path / "x.png"), env={"MUJOCO_GL": "bogus"}
    )
    assert result.returncode == 1
    assert result.stderr.count("\n") == 1 and "cannot render" in result.stderr
    code = (
        "from toolwise.problems import make_scene; from toolwise.world.sim import Simulator;"
        "print(Simulator(make_scene('stick-tube', 1)).run(0.3, 0, 1.0).body('robot').x)"
    )
    sim = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        env={**os.environ, "MUJOCO_GL": "bogus"},
    )
    assert sim.returncode == 0 and float(sim.stdout) > 0.2


def test_render_refuses_other_file_types(tmp_path):
    result = toolwise("render", "stick-tube", "--out", str(tmp_path / "x.gif"))
    assert result.returncode == 2 and ".png" in result.stderr


def test_problems_lists_every_scene_with_its_attributes():
    result = toolwise("problems")
    assert result.returncode == 0 and {"stick-tube", "ramp", "tray"} <= set(result.stdout.split())
    report = json.loads(toolwise("problems", "--json", "--seed", "2").stdout)
    by_name = {p["problem"]: p for p in report["problems"]}
    sticks = [o for o in by_name["stick-tube"]["objects"] if o["kind"] == "stick"]
    assert len(sticks) >= 4 and all(s["attributes"]["length_m"] > 0 for s in sticks)
    trays = [o for o in by_name["tray"]["objects"] if o["kind"] == "tray"]
    assert {"rim_m", "orientation", "area_m2"} <= set(trays[0]["attributes"])
    assert by_name["tray"]["rooms"] == ["room1", "room2"]


def test_unknown_problem_is_bad_input(tmp_path):
    result = toolwise("render", "teapot", "--out", str(tmp_path / "x.png"))
    assert result.returncode == 2 and "unknown problem" in result.stderr


@needs_gl
def test_rendering_does_not_change_the_run():
    from toolwise.problems import make_scene
    from toolwise.world.render import FrameRenderer
    from toolwise.world.sim import Simulator

    def drive(render):
        sim = Simulator(make_scene("stick-tube", 1))
        renderer = FrameRenderer(sim, width=64, height=48) if render else None
        states = []
        for v, omega in ((0.3, 0.0), (0.0, 0.8), (0.2, -0.3)):
            sim.drive(v, omega)
            for _ in range(10):
                states.append(sim.advance(0.05))
                if renderer is not None:
                    renderer.frame()
        return states

    assert drive(render=True) == drive(render=False)
