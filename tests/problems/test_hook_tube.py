"""The hook problem's instances, and its rival pulling the reward out with a hook."""

import math

import pytest

from toolwise.manipulation.attempt import CLEAR_OF_M
from toolwise.motion.primitives import relative
from toolwise.perception.predicates import PREDICATES, View
from toolwise.problems import apriori_domain, make_scene
from toolwise.problems.hook_tube.rival import CATCH_MIN, layout, suitable_hook
from toolwise.world.objects import Kind

SEEDS = range(40)


def local(tube, obj):
    d = relative((tube.x, tube.y, tube.yaw), (obj.x, obj.y, 0.0))
    return d.dx, d.dy


def test_the_same_seed_gives_the_same_instance():
    assert make_scene("hook-tube", 5) == make_scene("hook-tube", 5)
    assert make_scene("hook-tube", 5) != make_scene("hook-tube", 6)


@pytest.mark.parametrize("seed", SEEDS)
def test_the_reward_lies_against_a_side_wall_of_a_closed_tube_with_room_beside_and_behind(seed):
    scene = make_scene("hook-tube", seed)
    (tube,) = scene.of_kind(Kind.TUBE)
    reward = scene.object("reward")
    assert tube.closed
    x, y = local(tube, reward)
    assert abs(y) + reward.width / 2 == pytest.approx(tube.width / 2 - 0.004, abs=1e-3)
    assert tube.length / 2 - (x + reward.length / 2) >= 0.07  # room behind it for a tip
    where = layout(tube, (x, y), reward.length / 2)
    assert where.gap >= 0.1  # room beside it for a handle and a tip
    assert len(scene.of_kind(Kind.STICK)) == 1 and len(scene.of_kind(Kind.HOOK)) == 4


def test_hooks_of_both_sides_and_of_every_kind_of_tip_are_drawn():
    scenes = [make_scene("hook-tube", s) for s in SEEDS]
    hooks = [(h, s) for s in scenes for h in s.of_kind(Kind.HOOK)]
    assert {h.symbols()["tip_side"] for h, _ in hooks} == {"left", "right"}
    too_short = [h for h, _ in hooks if abs(h.tip) < CATCH_MIN]
    too_long = [
        h
        for h, s in hooks
        if abs(h.tip)
        > layout(
            s.of_kind(Kind.TUBE)[0], local(s.of_kind(Kind.TUBE)[0], s.object("reward")), 0.03
        ).gap
        - h.width
    ]
    assert len(too_short) >= 0.1 * len(hooks) and len(too_long) >= 0.1 * len(hooks)


def test_about_half_the_instances_have_a_hook_the_rival_can_use():
    chosen = []
    for seed in SEEDS:
        scene = make_scene("hook-tube", seed)
        tube = scene.of_kind(Kind.TUBE)[0]
        reward = scene.object("reward")
        hook = suitable_hook(scene, tube, reward)
        chosen.append(hook)
        if hook is not None:  # its tip is on the reward's side of the gap
            side = layout(tube, local(tube, reward), reward.length / 2).side
            assert math.copysign(1.0, hook.tip) == side
    assert 0.3 * len(SEEDS) <= sum(h is not None for h in chosen) <= 0.8 * len(SEEDS)


def test_the_reward_starts_in_the_tube_and_nothing_a_priori_takes_it_out():
    from toolwise.world.sim import Simulator

    scene = make_scene("hook-tube", 0)
    view = View(scene, Simulator(scene).observe())
    assert PREDICATES["in"].holds(view, "reward", "tube1")
    names = {a.name for a in apriori_domain("hook-tube").actions}
    assert names == {"pickup", "drop"}


def test_the_rival_pulls_the_reward_out_with_a_hook_and_takes_it():
    from toolwise.problems.demonstration import demonstrate

    demo = demonstrate("hook-tube", 8, watcher=False)
    assert demo.outcome.success, demo.outcome.reason
    first, last = demo.trace["states"][0]["atoms"], demo.trace["states"][-1]["atoms"]
    assert "in(reward,tube1)" in first and "holding(robot,reward)" in last


def _pull_out_with(hook, seed=1, after=None):
    """Attempt to take the reward out of instance ``seed``'s tube with ``hook``
    standing in for the one of that name, its primitives learned afresh;
    ``after`` is called with the context once the attempt is over."""
    from dataclasses import replace

    import numpy as np

    from toolwise.core.syntax import parse_literal
    from toolwise.executor.behaviours import Context
    from toolwise.executor.calibration import default_primitives
    from toolwise.manipulation.attempt import attempt
    from toolwise.world.sim import SimConfig, Simulator

    scene = make_scene("hook-tube", seed)
    scene = replace(scene, objects=tuple(hook if o.name == hook.name else o for o in scene.objects))
    sim = Simulator(scene, SimConfig(seed=seed))
    ctx = Context(sim, scene, default_primitives(), np.random.default_rng(seed))
    effects = (parse_literal("not in(reward,tube1)"),)
    done = attempt(ctx, hook.name, "reward", effects, seed=seed)
    if after is not None:
        after(ctx)
    return done


def _tip_to_reward(ctx, hook):
    from toolwise.executor.drive import averaged, pose_of
    from toolwise.manipulation.experiments import tool_tip

    state = averaged(ctx.robot)
    tip = tool_tip(state, pose_of(state, ctx.scene.robot.name), hook)
    return math.dist(tip[:2], pose_of(state, "reward")[:2])


@pytest.mark.slow
def test_a_suitable_hook_pulls_the_reward_out_held_tip_toward_it_and_not_held_the_other_way():
    # Instance 1's reward lies against the tube's right wall; hook3's tip is on
    # its right, short enough to pass beside the reward, long enough to catch it.
    hook = make_scene("hook-tube", 1).object("hook3")
    assert hook.symbols()["tip_side"] == "right"
    left: list[float] = []
    done = _pull_out_with(hook, after=lambda ctx: left.append(_tip_to_reward(ctx, hook)))
    assert done.success, done.reason
    # The robot backed away until the hook, put down where it stands, would leave
    # it room to come in between the hook and the reward (the way back is open).
    assert left[0] >= CLEAR_OF_M - 0.05
    pulls = [p for p in done.primitives if p.contact.point == 1]
    assert pulls and pulls[0].primitive.startswith("reverse")
    # The same hook with its tip on the other side can go in beside the reward
    # only with its tip away from it: the planner finds no way to catch it, and
    # nothing is tried.
    wrong = hook.with_symbols(tip_side="left")
    failed = _pull_out_with(wrong)
    assert not failed.success and failed.refused, failed.reason
