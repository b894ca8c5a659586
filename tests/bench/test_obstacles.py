"""bench obstacles: instances where no straight push will do, drawn from their seeds."""

import math

from toolwise.bench import obstacles
from toolwise.world.objects import Kind


def _crosses(a, b, wall):
    """Whether the segment from ``a`` to ``b`` passes through the wall's rectangle."""
    for k in range(101):
        x = a[0] + (b[0] - a[0]) * k / 100
        y = a[1] + (b[1] - a[1]) * k / 100
        if abs(x - wall.x) <= wall.length / 2 and abs(y - wall.y) <= wall.width / 2:
            return True
    return False


def test_every_stick_instance_has_a_wall_across_the_straight_way_to_the_dock():
    for seed in obstacles.STICK_SEEDS:
        scene, tool, obj, effect = obstacles.task("stick", "round a wall", seed)
        box, wall = scene.object(obj), scene.of_kind(Kind.WALL)[0]
        (dock,) = scene.rooms
        middle = ((dock.x_min + dock.x_max) / 2, (dock.y_min + dock.y_max) / 2)
        assert _crosses((box.x, box.y), middle, wall), seed
        assert scene.object(tool).kind is Kind.STICK and str(effect) == "at(box1,dock)"


def test_a_turned_ramp_does_not_face_the_platform_and_a_walled_one_is_blocked():
    for seed in obstacles.RAMP_SEEDS:
        turned, ramp, _, effect = obstacles.task("ramp", "turned", seed)
        assert abs(turned.object(ramp).yaw) >= 0.6 - 1e-9
        assert str(effect) == f"against({ramp},platform1)"
        walled, ramp, _, _ = obstacles.task("ramp", "walled", seed)
        r, wall = walled.object(ramp), walled.of_kind(Kind.WALL)[0]
        platform = walled.of_kind(Kind.PLATFORM)[0]
        ahead = (platform.x - platform.length / 2, r.y + math.tan(r.yaw) * (platform.x - r.x))
        assert _crosses((r.x, r.y), ahead, wall), seed


def test_the_same_seed_gives_the_same_instance():
    first = obstacles.task("stick", "round a wall", 7003)[0]
    assert first == obstacles.task("stick", "round a wall", 7003)[0]
    assert len(obstacles.cases()) == len(obstacles.STICK_SEEDS) + 2 * len(obstacles.RAMP_SEEDS)
