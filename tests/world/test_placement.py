"""Placing a made tool in a scene: on free floor within the region, from the seed."""

from toolwise.problems import make_scene
from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.placement import place_in

REGION = (-0.8, 0.7, -1.8, 1.8)


def test_a_made_tool_is_placed_within_the_region_and_the_rest_are_kept():
    scene = make_scene("hook-tube", 3)
    made = ObjectSpec("made_tool", Kind.HOOK, 0.0, 0.0, 0.7, 0.03, 0.03, tip=0.05)
    placed = place_in(scene, made, 5, REGION)
    tool = placed.object("made_tool")
    assert REGION[0] <= tool.x <= REGION[1] and REGION[2] <= tool.y <= REGION[3]
    assert placed.objects[:-1] == scene.objects
    assert place_in(scene, made, 5, REGION) == placed  # the same seed, the same place
    assert place_in(scene, made, 6, REGION).object("made_tool") != tool
