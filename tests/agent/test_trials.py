"""The robot's own trials: what counts as evidence about the tool, and what does not."""

import pytest

import toolwise.agent.trials as trials
import toolwise.agent.using as using
from toolwise.agent.trials import Setting, Trials
from toolwise.core.errors import SimulationError, SpecError
from toolwise.manipulation.attempt import AttemptResult
from toolwise.problems import experiment_pool, experiment_scene, make_scene


def trials_with(monkeypatch, results):
    """Trials whose attempts return ``results`` in turn (an exception is raised)."""
    run, seeds = problem_trials(monkeypatch, results, "stick-tube", 0, "stick1", 100)
    return run, run.candidates()[0], seeds


def problem_trials(monkeypatch, results, problem, instance, tool, seed):
    """``problem``'s trials of its tool's behaviour on the reward in ``instance``,
    whose attempts return ``results`` in turn (an exception is raised), and the
    seeds they were run with."""
    seeds = []

    def fake(ctx, primitives, tool, obj, effects, seed):
        seeds.append(seed)
        result = results.pop(0)
        if isinstance(result, Exception):
            raise result
        return result

    monkeypatch.setattr(using, "attempt_with", fake)
    scene = make_scene(problem, instance)
    roles = {tool: scene.object(tool).kind.value, "tube1": "tube", "reward": "box"}
    setting = Setting(problem, scene, roles, tool, "reward", ())
    pool = experiment_pool(problem, instance)
    run = Trials(
        setting, pool, lambda objects, s: experiment_scene(problem, objects, s), [], seed=seed
    )
    return run, seeds


def test_a_tool_that_was_used_and_failed_is_a_negative(monkeypatch):
    run, candidate, seeds = trials_with(
        monkeypatch, [AttemptResult(False, "stick1", "not there", used_tool=True)]
    )
    outcome = run(candidate)
    assert outcome.label == 0 and outcome.reason == "not there" and seeds == [100]


@pytest.mark.parametrize(
    "first",
    [
        AttemptResult(False, "stick1", "could not pick up stick1: cannot reach it"),
        SimulationError("the simulation diverged at t = 1 s"),
    ],
)
def test_a_trial_that_never_used_the_tool_is_run_again_in_a_fresh_instance(monkeypatch, first):
    worked = AttemptResult(True, "stick1", used_tool=True)
    run, candidate, seeds = trials_with(monkeypatch, [first, worked])
    outcome = run(candidate)
    assert outcome.label == 1 and seeds == [100, 101]
    assert "retried" in outcome.details


def test_twice_without_using_the_tool_is_no_label(monkeypatch):
    never = AttemptResult(False, "stick1", "could not pick up stick1: cannot reach it")
    run, candidate, _ = trials_with(monkeypatch, [never, never])
    outcome = run(candidate)
    assert outcome.label is None and outcome.verdict == "inconclusive"
    assert outcome.reason.startswith("inconclusive: could not pick up")


def test_an_instance_that_cannot_be_set_up_is_no_label_and_is_tried_afresh(monkeypatch):
    run, candidate, seeds = trials_with(monkeypatch, [])
    made = []

    def no_room(objects, seed):
        made.append(seed)
        raise SpecError("could not place 'stick1' on free floor in 200 tries")

    run.make_scene = no_room
    outcome = run(candidate)
    assert outcome.label is None and outcome.verdict == "inconclusive"
    assert "could not be set up" in outcome.reason and made == [100, 101] and seeds == []


def test_a_role_of_several_objects_is_varied_and_described_as_one_group():
    from toolwise.agent.trials import candidates, facts_of
    from toolwise.core.aggregates import group_values
    from toolwise.core.syntax import parse_literal
    from toolwise.problems.tray.scene import experiment_pool
    from toolwise.problems.tray.scene import make_scene as tray_scene

    loads = [f"item{i}" for i in range(1, 6)]
    setting = Setting(
        "tray",
        tray_scene(3),
        {"tray1": "tray", **dict.fromkeys(loads, "box"), "room2": "room"},
        "tray1",
        "item1",
        tuple(parse_literal(f"at({n},room2)") for n in loads),
        groups=frozenset({"box"}),
    )
    pool = experiment_pool(0)
    offered = candidates(setting, pool)
    assert len(offered) == len(pool["tray"]) * len(pool["box"])  # a group is one choice
    run = Trials(setting, pool, lambda objects, seed: None, [])
    chosen = run.by_id[offered[0].id]
    group = pool["box"][0]
    assert [chosen[n] for n in loads[: len(group)]] == list(group)  # item1, item2, ...
    facts = dict(((p, a[0]), a[1]) for p, a in offered[0].facts if len(a) == 2)
    whole = group_values([(m.length, m.width) for m in group])
    assert facts[("area", "x0_box")] == round(whole["area"], 4)
    assert facts[("box", "x0")] == "x0_box"  # one constant for the whole group
    assert not any(a[0] == "x0_item1" for _, a in offered[0].facts)
    # A trial with fewer loads than the demonstration drops the effects about the others.
    fewer = setting.without(set(loads[len(group) :]))
    assert len(fewer.effects) == len(group)
    # Facts of objects that are not a group are as before.
    single = facts_of("d", {"tray1": setting.scene.object("tray1")}, setting.roles)
    assert ("tray", ("d", "d_tray1")) in single
    # The tray's lengths that exceed its loads' largest side may be weighed against it;
    # its rim, lower than the loads are large, is not.
    tray = setting.scene.object("tray1")
    largest = max(max(setting.scene.object(n).length, setting.scene.object(n).width) for n in loads)
    assert tray.rim < largest < min(tray.length, tray.width)
    assert setting.comparable() == {"length": {"size"}, "width": {"size"}}


def hook_trials(monkeypatch, results):
    """Hook-tube trials whose attempts return ``results`` in turn."""
    return problem_trials(monkeypatch, results, "hook-tube", 1, "hook3", 7)[0]


def test_which_way_a_hooks_tip_faces_describes_it_only_against_where_the_reward_lies(
    monkeypatch,
):
    run = hook_trials(monkeypatch, [AttemptResult(True, "hook3", used_tool=True)] * 40)
    facts = [f for c in run.candidates() for f in c.facts]
    assert not any(name == "tip_side" for name, _ in facts)  # its own side says nothing
    # What the next trial's instance would show of each candidate, and what it did show.
    for candidate in run.candidates()[:6]:
        seen = run.preview(candidate)
        assert all(name == "toward" for name, _ in seen)
        outcome = run(candidate)
        assert outcome.seen == seen
    # Both ways round come up: the reward's side is drawn afresh for each instance.
    sides = {bool(run.preview(c)) for c in run.candidates()}
    assert sides == {True, False}


def test_a_hooks_tip_is_weighed_against_widths_as_its_width_is(monkeypatch):
    assert hook_trials(monkeypatch, []).setting.comparable() == {"tip": frozenset({"width"})}
    stick, _, _ = trials_with(monkeypatch, [])
    assert stick.setting.comparable() == {}


def test_a_made_trial_is_set_up_with_the_pose_it_asks_for(monkeypatch):
    run = hook_trials(monkeypatch, [AttemptResult(True, "hook3", used_tool=True)] * 40)
    scene = run.setting.scene
    chosen = {
        "hook3": scene.object("hook3").with_attributes("made1"),
        "tube1": scene.object("tube1"),
    }
    shown = trials.seen_in(scene, chosen, "demo", run.setting.roles)
    assert shown == (("toward", ("demo_hook3", "demo_tube1")),)  # as the rival held it
    drawn = {}
    for k, keep in enumerate([True] * 5 + [False] * 3):
        made = run.add(f"m{k}", chosen, made="hook3", pose=keep)
        outcome = run(made)
        assert bool(outcome.seen) is keep, (k, outcome.seen)
        drawn[k] = outcome.details["seed"]
    # Not every instance was the first drawn: the seed alone would not have kept the pose.
    assert any(seed != 7 + k for k, seed in drawn.items())
    # A candidate that asks for nothing takes the instance its seed draws.
    plain = run.candidates()[0]
    assert run(plain).details["seed"] == 7 + run.ran - 1
