"""How a tool lies against what it works on: the ``toward`` pose relation."""

from dataclasses import replace

from toolwise.perception.poses import pose_facts, set_up
from toolwise.perception.predicates import PREDICATES
from toolwise.world.objects import Kind, ObjectSpec
from toolwise.world.robot import RobotSpec
from toolwise.world.scene import SceneSpec

TUBE = ObjectSpec("tube1", Kind.TUBE, 1.5, 0.0, 0.4, 0.25, 0.08, closed=True)
HOOK = ObjectSpec("hook1", Kind.HOOK, 0.0, 1.0, 0.7, 0.03, 0.03, tip=0.06)  # tip on its left
STICK = ObjectSpec("stick1", Kind.STICK, 0.0, -1.0, 0.7, 0.03, 0.03)


def scene(reward_y, tube=TUBE, hook=HOOK):
    reward = ObjectSpec("reward", Kind.BOX, 1.6, reward_y, 0.06, 0.06, 0.06)
    return SceneSpec("hand", (tube, reward, hook, STICK), RobotSpec("robot"))


def toward(s, tool="hook1"):
    return PREDICATES["toward"].holds(set_up(s), tool, "tube1")


def test_a_hooks_tip_is_toward_a_reward_on_its_side_of_the_tube_seen_from_the_mouth():
    assert toward(scene(+0.09))  # against the left wall, seen going in at -x
    assert not toward(scene(-0.09))
    right = replace(HOOK, tip=-0.06)
    assert toward(scene(-0.09, hook=right)) and not toward(scene(+0.09, hook=right))


def test_nothing_is_toward_a_reward_in_the_middle_an_open_tube_or_for_a_straight_tool():
    assert not toward(scene(0.0))
    assert not toward(scene(+0.09, tube=replace(TUBE, closed=False)))
    assert not toward(scene(+0.09), tool="stick1")


def test_a_hook_turned_end_for_end_has_its_tip_on_the_other_side_of_the_holder():
    # Lying at yaw pi makes no difference: the relation is about the hook as held.
    assert toward(scene(+0.09, hook=replace(HOOK, yaw=3.14159)))


def test_pose_facts_name_the_objects_as_the_example_does():
    s = scene(+0.09)
    described = {"hook1": "x3_hook1", "tube1": "x3_tube1", "stick1": "x3_stick1"}
    assert pose_facts(set_up(s), described) == (("toward", ("x3_hook1", "x3_tube1")),)
    assert pose_facts(set_up(scene(-0.09)), described) == ()


def test_the_rivals_hook_is_toward_the_reward_and_the_others_on_the_wrong_side_are_not():
    from toolwise.problems import make_scene
    from toolwise.problems.hook_tube.rival import suitable_hook

    shown = 0
    for seed in range(20):
        s = make_scene("hook-tube", seed)
        tube, reward = s.object("tube1"), s.object("reward")
        hook = suitable_hook(s, tube, reward)
        if hook is not None:
            shown += 1
            assert toward(s, hook.name)
        for other in s.of_kind(Kind.HOOK):
            on_its_side = (other.tip > 0) == (reward.y > tube.y)
            assert toward(s, other.name) == on_its_side
    assert shown >= 5
