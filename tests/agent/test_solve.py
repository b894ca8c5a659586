"""Judging candidate tools against a learned precondition, before any planning, and
what solving does when the tools it takes fail."""

from tests.agent.test_knowledge import kb  # noqa: F401 - the fixture
from toolwise.agent.solve import judge_tools
from toolwise.core.logic import Atom, Const, Func
from toolwise.core.state import AbstractState


def state(sticks):
    values = {Func("length", (Const("tube1"),)): 0.5, Func("width", (Const("tube1"),)): 0.1}
    for name, (length, width) in sticks.items():
        values[Func("length", (Const(name),))] = length
        values[Func("width", (Const(name),))] = width
    atoms = [Atom("in", (Const("reward"), Const("tube1"))), Atom("empty", (Const("gripper"),))]
    return AbstractState(atoms, values)


def test_each_stick_is_judged_with_the_reason(kb):  # noqa: F811
    sticks = {"s1": (0.3, 0.04), "s2": (0.7, 0.05), "s3": (0.8, 0.15), "s4": (0.9, 0.02)}
    objects = (("reward", "box"), ("tube1", "tube"), *((n, "stick") for n in sticks))
    (action,) = kb.learned
    judged = {
        j.tool: j for j in judge_tools(action, kb.domain("stick-tube"), objects, state(sticks))
    }
    assert not judged["s1"].satisfies and "length(s1) > length(tube1) is false" in judged["s1"].why
    assert not judged["s3"].satisfies and "width(s3) < width(tube1)" in judged["s3"].why
    assert judged["s2"].satisfies and judged["s4"].satisfies
    # s4 is longer and narrower: the wider margin, so it is tried first.
    assert judged["s4"].margin > judged["s2"].margin


def test_a_tray_is_judged_on_distinct_loads_and_by_what_it_lacks():
    from toolwise.agent.knowledge import LearnedAction
    from toolwise.core.syntax import parse_clause, parse_literal
    from toolwise.core.usage import ToolUse
    from toolwise.generaliser.ilp import LearnedClause, Theory
    from toolwise.generaliser.model import Behaviour, incorporate, learned_actions
    from toolwise.problems import apriori_domain

    loads = ("item1", "item2", "item3")
    behaviour = Behaviour(
        objects=(("tray1", "tray"), *((n, "box") for n in loads), ("room2", "room")),
        preconditions=(),
        effects=tuple(parse_literal(f"at({n},room2)") for n in loads),
        roles={"tray": "tray1", "box": "item3", "room": "room2"},
        groups={"box": loads},
    )
    clause = parse_clause(
        "useful(E) :- tray(E,T), box(E,B), area(T,At), area(B,Ab), At > Ab + 0.05, "
        "rim(T,R), R > 0.005"
    )
    (model,) = learned_actions(
        "carry", behaviour, Theory("useful", (LearnedClause(clause, 3, 0, "e"),))
    )
    action = LearnedAction(model, "tray", "Tray", "Box", (str(clause),), ToolUse.CARRIES)
    domain = incorporate(apriori_domain("tray"), [model])
    values = {}
    for name, (length, width) in {n: (0.05, 0.05) for n in loads}.items():
        values[Func("length", (Const(name),))] = length
        values[Func("width", (Const(name),))] = width
    trays = {"big": (0.2, 0.02), "flat": (0.2, 0.0), "small": (0.05, 0.02)}
    for name, (area, rim) in trays.items():
        values[Func("area", (Const(name),))] = area
        values[Func("rim", (Const(name),))] = rim
    objects = (*((n, "tray") for n in trays), *((n, "box") for n in loads), ("room2", "room"))
    judged = {j.tool: j for j in judge_tools(action, domain, objects, AbstractState((), values))}
    assert judged["big"].satisfies and judged["big"].margin > 0
    assert not judged["flat"].satisfies and "rim(flat) > 0.005 is false" in judged["flat"].why
    assert not judged["small"].satisfies and "total_area(" in judged["small"].why


def _refused_or_not(kb, monkeypatch, refused):  # noqa: F811
    """Instance 0 of the stick and tube, where three sticks will do, with every
    tool attempt failing, refused by the motion planner or after moving: the
    result, the sticks accepted and the sticks used."""
    from toolwise.agent import solve as solving
    from toolwise.manipulation.attempt import AttemptResult

    used = []

    def attempt(ctx, primitives, use, tool, obj, effects, seed):
        used.append(tool)
        return AttemptResult(False, tool, "no tool motion reaches it", refused=refused)

    monkeypatch.setattr(solving, "use_tool", attempt)
    result = solving.solve(kb, "stick-tube", 0)
    accepted = [t.tool for t in result.tools if t.satisfies]
    assert len(accepted) == 3
    return result, accepted, used


def test_a_tool_that_failed_is_put_down_and_the_next_one_tried(kb, monkeypatch):  # noqa: F811
    """Two tools are tried in the world, the first put down before the second is taken."""
    from toolwise.agent.solve import MAX_TOOLS

    result, accepted, used = _refused_or_not(kb, monkeypatch, refused=False)
    assert len(result.tried) == len(set(result.tried)) == MAX_TOOLS == 2
    assert set(result.tried) < set(accepted) and set(used) == set(result.tried)
    assert not result.success and result.answer == "failed"


def test_every_tool_refused_before_it_moved_is_no_suitable_tool(kb, monkeypatch):  # noqa: F811
    """A refused tool never moved, so it does not count among those tried: every one
    accepted is, and all refused is the robot's own finding that none will do."""
    result, accepted, used = _refused_or_not(kb, monkeypatch, refused=True)
    assert sorted(result.tried) == sorted(accepted) and set(used) == set(accepted)
    assert not result.success and result.answer == "no suitable tool"
    assert "refused every tool" in result.reason and "no tool motion reaches it" in result.reason


def _hook_knowledge():
    """Knowledge of the hook whose one condition is the pose: the tip toward the reward."""
    from toolwise.agent.knowledge import KnowledgeBase, LearnedAction
    from toolwise.core.syntax import parse_clause, parse_literal
    from toolwise.generaliser.ilp import LearnedClause, Theory
    from toolwise.generaliser.model import Behaviour, learned_actions
    from toolwise.problems import apriori_domain

    behaviour = Behaviour(
        objects=(("hook1", "hook"), ("reward", "box"), ("tube1", "tube")),
        preconditions=(parse_literal("holding(robot,hook1)"), parse_literal("in(reward,tube1)")),
        effects=(parse_literal("not in(reward,tube1)"),),
        roles={"hook": "hook1", "tube": "tube1", "box": "reward"},
    )
    clause = parse_clause("useful(E) :- tube(E,T), hook(E,H), toward(H,T)")
    theory = Theory("useful", (LearnedClause(clause, 3, 0, "e"),))
    (model,) = learned_actions("hook_out_of_tube", behaviour, theory)
    knowledge = KnowledgeBase({"hook-tube": apriori_domain("hook-tube")})
    knowledge.learned.append(LearnedAction(model, "hook-tube", "Hook", "Box", (str(clause),)))
    return knowledge


def test_after_a_failure_the_tools_are_judged_as_the_scene_is_now(monkeypatch):
    """The first hook's failed pull shoves the reward across to the other wall: the
    hook taken next is one whose tip is toward it there, not one chosen at the start."""
    from toolwise.agent import solve as solving
    from toolwise.manipulation.attempt import AttemptResult
    from toolwise.problems import natural_instance

    scene = natural_instance("hook-tube", 16)
    tube, reward = scene.object("tube1"), scene.object("reward")
    used = []

    def attempt(ctx, primitives, use, tool, obj, effects, seed):
        used.append(tool)
        if len(used) == 1:  # across the tube's axis, against the other wall
            ctx.robot.robot.place("reward", reward.x, 2 * tube.y - reward.y, reward.yaw)
        return AttemptResult(False, tool, "the object could not be brought out")

    monkeypatch.setattr(solving, "use_tool", attempt)
    result = solving.solve(_hook_knowledge(), "hook-tube", 16, scene=scene)
    at_start = {t.tool for t in result.tools if t.satisfies}
    facing = {o.name for o in scene.objects if o.tip * (reward.y - tube.y) > 0}
    assert at_start == facing
    first, second = result.tried  # each tried again once, where a plan is left with it
    assert first in at_start and second not in at_start  # toward the reward where it is now
    assert set(used) == {first, second} and result.answer == "failed"
