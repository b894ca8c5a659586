"""Designed experiments: the tool of each trial made to halve what is still uncertain."""

import pytest

from toolwise.agent.bisection import Quantity
from toolwise.agent.design import Designer
from toolwise.core.errors import InputError
from toolwise.world.objects import Kind, ObjectSpec

MAKEABLE = {"stick": {"length": (0.25, 1.4, 0.04), "width": (0.015, 0.16, 0.01)}}
ROLES = {"stick1": "stick", "tube1": "tube", "reward": "box"}


def tube(name, length, width):
    return ObjectSpec(name, Kind.TUBE, 1.6, 0.0, length, width, 0.08)


def stick(length, width):
    return ObjectSpec("stick1", Kind.STICK, 0.5, 1.0, length, width, 0.03, colour="red")


AT_HAND = [tube("tube_a", 0.36, 0.107), tube("tube_b", 0.70, 0.13), tube("tube_c", 0.53, 0.075)]


def designer(demo_stick=None, at_hand=AT_HAND, makeable=MAKEABLE):
    demonstrated = {
        "stick1": demo_stick or stick(0.935, 0.062),
        "tube1": tube("tube1", 0.59, 0.096),
    }
    return Designer("stick1", demonstrated, ROLES, makeable, {"tube": at_hand})


def run(d, works, budget=30):
    """Run the designer against a rule of the physics; the trials it made."""
    trials = []
    while (made := d.next()) is not None and len(trials) < budget:
        ident, chosen = made
        trials.append(chosen)
        d.tell(ident, int(works(chosen["stick1"], chosen["tube1"])))
    return trials


def physics(length_margin, width_margin):
    def works(s, t):
        return s.length - t.length >= length_margin and t.width - s.width >= width_margin

    return works


def test_it_brackets_each_quantity_within_its_tolerance_in_few_trials():
    d = designer()
    trials = run(d, physics(0.09, 0.003))
    length, width = d.quantities
    assert length.attribute == "length" and width.attribute == "width"
    # The stick's length less the tube's: the boundary 0.09 lies in the bracket.
    assert length.bad < 0.09 <= length.good and length.good - length.bad <= 0.04 + 1e-9
    # The stick's width less the opening's: the boundary -0.003 lies in it.
    assert width.good <= -0.003 < width.bad and width.bad - width.good <= 0.01 + 1e-9
    assert len(trials) <= 8


def test_each_trial_varies_one_quantity_and_keeps_the_others_as_demonstrated():
    d = designer()
    for chosen in run(d, physics(0.09, 0.003)):
        s, t = chosen["stick1"], chosen["tube1"]
        length_as_shown = abs((s.length - t.length) - (0.935 - 0.59)) < 1e-3
        width_as_shown = abs((t.width - s.width) - (0.096 - 0.062)) < 1e-3
        assert length_as_shown or width_as_shown
        assert s.name.startswith("made") and s.kind is Kind.STICK and s.colour == "red"


def test_the_other_objects_are_taken_from_those_at_hand_in_turn():
    trials = run(designer(), physics(0.09, 0.003))
    tubes = [c["tube1"].name for c in trials]
    assert len(set(tubes[:3])) == 3  # a margin is told from a threshold by tubes of many sizes


def test_a_quantity_that_does_not_matter_is_settled_at_the_end_of_what_can_be_made():
    d = designer()
    run(d, physics(0.09, -1.0))  # any width goes in
    width = d.quantities[1]
    assert width.bad is None
    assert width.settled(0.096)


def test_the_same_outcomes_give_the_same_designs():
    first = [c["stick1"] for c in run(designer(), physics(0.09, 0.003))]
    again = [c["stick1"] for c in run(designer(), physics(0.09, 0.003))]
    assert first == again


def test_a_trial_that_said_nothing_is_designed_again():
    d = designer()
    ident, first = d.next()
    d.tell(ident, None)
    _, again = d.next()
    length = d.quantities[0]
    assert length.tried == []
    assert first["stick1"].length - first["tube1"].length == pytest.approx(0.0)
    assert again["stick1"].length - again["tube1"].length == pytest.approx(0.0)


def test_what_cannot_be_made_is_refused_and_a_role_it_cannot_make_too():
    with pytest.raises(InputError, match="cannot make a stick"):
        designer(makeable={"ramp": {"height": (0.1, 0.3, 0.01)}})


def test_a_quantity_without_a_counterpart_tries_the_end_of_what_can_be_made_first():
    q = Quantity("mass", None, 0.1, 3.0, 0.1, good=2.0, down=True)
    assert q.next_value(0.0) == pytest.approx(0.1)  # the side with more room
    q.tell(0.1, False)
    assert q.next_value(0.0) == pytest.approx((2.0 + 0.1) / 2)  # then it halves
    q.tell(1.05, True)
    assert q.good == pytest.approx(1.05)
    assert q.next_value(0.0) == pytest.approx((1.05 + 0.1) / 2)


def test_when_one_end_works_a_lone_quantity_looks_the_other_way():
    q = Quantity("mass", None, 0.1, 3.0, 0.1, good=2.0, down=True)
    q.tell(q.next_value(0.0), True, far=True)  # the light end worked
    assert not q.settled(0.0) and not q.down and q.good == pytest.approx(2.0)
    assert q.next_value(0.0) == pytest.approx(3.0)
    q.tell(3.0, True, far=True)  # and the heavy one
    assert not q.settled(0.0) and q.next_value(0.0) == pytest.approx(0.1)  # the light, again
    q.tell(0.1, True)  # it worked again: the mass does not matter
    assert q.settled(0.0)


def test_where_naught_and_the_end_beyond_it_work_the_failures_are_sought_the_other_way():
    # The demonstration's ramp was 1.3 cm below the platform: which side fails is unknown.
    q = Quantity("height", "platform1", 0.06, 0.34, 0.015, good=-0.013, down=False)
    assert q.next_value(0.16) == pytest.approx(0.0)
    q.tell(0.0, True)
    assert q.next_value(0.16) == pytest.approx(0.34 - 0.16)  # the highest that can be made
    q.tell(0.18, True, far=True)
    assert q.down and q.good == pytest.approx(-0.013)
    assert q.next_value(0.16) == pytest.approx(-0.028)  # galloping down from the demonstration
    q.tell(-0.028, False)
    assert q.settled(0.16)  # bracketed to the tolerance


RAMP_MAKEABLE = {"ramp": {"height": (0.04, 0.34, 0.015), "slope": (0.07, 0.7, 0.044)}}


def platform(name, height):
    return ObjectSpec(name, Kind.PLATFORM, 2.4, 0.0, 1.2, 4.4, height)


def test_a_slope_is_made_through_the_length_and_bracketed_like_any_quantity():
    ramp = ObjectSpec("ramp1", Kind.RAMP, 0.0, 0.0, 0.8, 0.5, 0.18)
    d = Designer(
        "ramp1",
        {"ramp1": ramp, "platform1": platform("platform1", 0.16)},
        {"ramp1": "ramp", "platform1": "platform"},
        RAMP_MAKEABLE,
        {"platform": [platform("platform_a", 0.13), platform("platform_b", 0.19)]},
        {"platform": frozenset({"height"})},
    )
    trials = []
    while (made := d.next()) is not None and len(trials) < 20:
        ident, chosen = made
        r, p = chosen["ramp1"], chosen["platform1"]
        trials.append((r.height - p.height, r.slope))
        d.tell(ident, int(r.height - p.height >= -0.025 and r.slope <= 0.47))
    rise, slope = d.quantities
    assert rise.other == "platform1" and slope.other is None
    assert rise.bad < -0.025 <= rise.good and rise.good - rise.bad <= 0.015 + 1e-9
    assert slope.good <= 0.47 < slope.bad and slope.bad - slope.good <= 0.044 + 1e-9
    assert len(trials) <= 10
    for r_, s_ in trials:  # one quantity varied at a time
        assert r_ == pytest.approx(0.02, abs=1e-3) or s_ == pytest.approx(ramp.slope, abs=1e-3)


def test_an_end_that_worked_once_by_luck_is_not_taken_not_to_matter():
    # A steep ramp worked once, by luck; the slope is bounded.
    ramp = ObjectSpec("ramp1", Kind.RAMP, 0.0, 0.0, 0.8, 0.5, 0.18)
    at_hand = [platform(f"platform_{k}", h) for k, h in zip("abc", (0.12, 0.16, 0.2), strict=True)]
    d = Designer(
        "ramp1",
        {"ramp1": ramp, "platform1": platform("platform1", 0.16)},
        {"ramp1": "ramp", "platform1": "platform"},
        RAMP_MAKEABLE,
        {"platform": at_hand},
        {"platform": frozenset({"height"})},
    )
    d.quantities[0].settled = lambda offset: True  # the height is known: look at the slope
    slope = d.quantities[1]
    tried = []
    while (made := d.next()) is not None:
        ident, chosen = made
        r, p = chosen["ramp1"], chosen["platform1"]
        tried.append((round(r.slope, 3), p.name))
        d.tell(ident, int(r.slope <= 0.47 or len(tried) == 1))
    # The steepest ramp was made first and worked; so did the gentlest. Tried again (in
    # turn, up to another platform), the steepest failed.
    (steep, first), (gentle, _), (again, other) = tried[:3]
    assert steep == again == 0.7 and gentle == 0.07 and other != first
    assert slope.good <= 0.47 < slope.bad and slope.bad - slope.good <= 0.044 + 1e-9
    assert not slope.end_worked


def test_a_quantity_whose_both_ends_work_twice_does_not_matter():
    d = tray_designer()
    d.quantities[0].settled = lambda offset: True
    width = d.quantities[1]
    made = run_trays(d, lambda t: True)
    assert width.end_worked and width.bad is None
    assert len(made) == 3  # one end, the other, and the first again


def test_an_end_of_what_can_be_made_that_told_nothing_is_not_made_again():
    # A stick as wide as the opening worked; the widest that can be made cannot be gripped.
    d = designer(demo_stick=stick(0.935, 0.09))
    d.quantities[0].settled = lambda offset: True  # the length is known: look at the width
    ident, first = d.next()
    assert first["tube1"].width - first["stick1"].width == pytest.approx(0.0)
    d.tell(ident, 1)
    ident, widest = d.next()
    assert widest["stick1"].width - widest["tube1"].width == pytest.approx(0.16 - 0.096)
    d.tell(ident, None)
    _, then = d.next()
    assert then["tube1"].width - then["stick1"].width == pytest.approx(-0.01)  # a gallop instead


TRAYS = {"tray": {"length": (0.2, 0.7, 0.04), "width": (0.18, 0.44, 0.1)}}


def tray(length=0.55, width=0.33, upside_down=False):
    return ObjectSpec(
        "tray1", Kind.TRAY, -2.4, 0.0, length, width, 0.03, rim=0.02, upside_down=upside_down
    )


def tray_designer(symbols=None):
    demonstrated = {"tray1": tray(), "item1": ObjectSpec("item1", Kind.BOX, 0, 1, 0.05, 0.05, 0.05)}
    roles = {"tray1": "tray", "item1": "box"}
    # The loads are offered as groups: they differ in their group's facts, not their length.
    varied = {"tray": frozenset({"length", "width"}), "box": frozenset({"count"})}
    return Designer("tray1", demonstrated, roles, TRAYS, {}, varied, symbols)


def run_trays(d, works):
    made = []
    while (trial := d.next()) is not None:
        ident, chosen = trial
        made.append(chosen["tray1"])
        d.tell(ident, int(works(chosen["tray1"])))
    return made


def test_a_symbol_that_can_be_made_is_tried_once_at_each_other_value_first():
    d = tray_designer({"tray": {"orientation": ("up", "down")}})
    ident, chosen = d.next()
    made = chosen["tray1"]
    assert made.upside_down and (made.length, made.width) == (0.55, 0.33)
    d.tell(ident, 0)
    _, after = d.next()
    assert not after["tray1"].upside_down  # then the numbers, the right way up


def test_a_clause_that_drew_the_line_with_another_attribute_is_checked():
    # The physics needs the tray 0.42 long; every trial but the check keeps the width,
    # so a clause on the area fits them all as well as one on the length.
    d = tray_designer()

    def works(t):
        return t.length >= 0.42 and t.width >= 0.2

    while (made := d.next()) is not None:
        ident, chosen = made
        d.tell(ident, int(works(chosen["tray1"])))
    length, width = d.quantities
    assert length.bad < 0.42 <= length.good
    by_area = lambda objects: objects["tray1"].length * objects["tray1"].width > 0.14  # noqa: E731
    # First, whatever the clause: both at the value nearest their boundary that worked.
    ident, corner = d.check(by_area)
    assert (corner["tray1"].length, corner["tray1"].width) == (length.good, width.good)
    ident, chosen = d.check(by_area)
    checked = chosen["tray1"]
    # The length where the bisection failed, and the width as wide as can be made:
    # the area says it would work, and the physics says it does not.
    assert checked.length == round(length.bad, 4) and checked.width == 0.44
    assert by_area(chosen) and not works(checked)
    # A clause that bounds the length itself agrees with the bisection: nothing to check.
    again = tray_designer()
    while (made := again.next()) is not None:
        again.tell(made[0], int(works(made[1]["tray1"])))
    assert again.check(lambda objects: works(objects["tray1"])) is not None  # the corner
    assert again.check(lambda objects: works(objects["tray1"])) is None


def test_a_clause_is_checked_only_where_it_tests_what_was_not_made_or_leaves_out_what_failed():
    from toolwise.agent.clauses import leaves_out, tests_unmade
    from toolwise.core.syntax import parse_clause
    from toolwise.generaliser.ilp import LearnedClause, Theory

    def theory(text):
        return Theory("useful", (LearnedClause(parse_clause(text), 3, 0, "e1"),))

    made = {"length", "width", "rim"}
    by_area = "useful(E) :- tray(E,T), box(E,B), area(T,At), area(B,Ab), At > Ab + 0.12"
    by_length = "useful(E) :- tray(E,T), length(T,Lt), Lt > 0.44, rim(T,Rt), Rt > 0.004"
    assert tests_unmade(theory(by_area), "tray", made)
    assert not tests_unmade(theory(by_length), "tray", made)
    # The loads' own area is theirs, not the tool's.
    loads = "useful(E) :- tray(E,T), box(E,B), area(B,Ab), Ab < 0.02"
    assert not tests_unmade(theory(loads), "tray", made)
    # A bisection saw a short handle fail; a clause that bounds only the tip left it out.
    tip = "useful(E) :- hook(E,H), tube(E,T), toward(H,T), tip(H,Th), width(T,Wt), Th < Wt - 0.1"
    both = tip + ", length(H,Lh), length(T,Lt), Lh > Lt"
    assert leaves_out(theory(tip), "hook", ["length", "tip"])
    assert not leaves_out(theory(both), "hook", ["length", "tip"])
    assert not leaves_out(theory(tip), "hook", ["tip"])


def test_alone_an_end_near_the_demonstration_is_tried_before_it_is_taken_to_fail():
    # The rival's tray had a rim of 1 cm; the rim's tolerance is 2 cm. Without trying
    # a rimless tray, nothing would say that a rim matters at all.
    demo = ObjectSpec("tray1", Kind.TRAY, -2.4, 0.0, 0.55, 0.33, 0.03, rim=0.01)
    loads = ObjectSpec("item1", Kind.BOX, 0, 1, 0.05, 0.05, 0.05)
    d = Designer(
        "tray1",
        {"tray1": demo, "item1": loads},
        {"tray1": "tray", "item1": "box"},
        {"tray": {"rim": (0.0, 0.05, 0.02)}},
        {},
        {"tray": frozenset({"rim"}), "box": frozenset({"count"})},
    )
    rims = []
    while (made := d.next()) is not None:
        rims.append(made[1]["tray1"].rim)
        d.tell(made[0], int(made[1]["tray1"].rim >= 0.004))
    assert 0.0 in rims and len(rims) <= 3


LOADS = {"box": {"length": (0.04, 0.07, 0.005), "width": (0.04, 0.07, 0.005)}}


def grouped_designer():
    loads = {
        f"item{i}": ObjectSpec(f"item{i}", Kind.BOX, 0, i, side, 0.05, 0.05)
        for i, side in enumerate((0.05, 0.06, 0.045), start=1)
    }
    demonstrated = {"tray1": tray(), **loads}
    roles = {"tray1": "tray", **dict.fromkeys(loads, "box")}
    makeable = {"tray": {"length": (0.2, 0.7, 0.02)}, **LOADS}
    return Designer(
        "tray1", demonstrated, roles, makeable, {}, None, None, ("box",), {"length": {"size"}}
    )


def test_made_groups_keep_the_members_and_put_each_at_an_end_of_what_can_be_made():
    from toolwise.agent.making import made_groups

    members = {
        n: ObjectSpec(n, Kind.BOX, 0, 0, 0.05, side, 0.05)
        for n, side in (("a", 0.06), ("b", 0.045))
    }
    small, large = made_groups(members, LOADS["box"])
    assert {(m.length, m.width) for m in small.values()} == {(0.04, 0.04)}
    assert {(m.length, m.width) for m in large.values()} == {(0.07, 0.07)}  # the hardest
    assert set(small) == set(members) and small["a"].height == members["a"].height


def test_a_tool_larger_than_its_group_is_bracketed_against_the_largest_group_made():
    d = grouped_designer()
    (length,) = d.quantities
    assert (length.other, length.against) == ("box", "size")
    assert length.good == pytest.approx(0.55 - 0.06)
    assert d.weighs_groups and not designer().weighs_groups

    def largest(objects):
        return max(max(o.length, o.width) for n, o in objects.items() if n != "tray1")

    def works(objects):  # the physics: longer than twice the largest load by 0.29
        return objects["tray1"].length >= 2 * largest(objects) + 0.29

    sizes = set()
    while (made := d.next()) is not None:
        ident, chosen = made
        sizes.add(largest(chosen))
        d.tell(ident, int(works(chosen)))
    # Every trial carried the loads made at their largest, the hardest case.
    assert sizes == {0.07}
    assert length.bad < 0.43 - 0.07 <= length.good and length.good - length.bad <= 0.02 + 1e-9
    # A clause that bounds the length alone, where the bracket lies for those loads, is
    # checked with the smallest loads made: the margin says the tray works there.
    cut = 0.07 + (length.good + length.bad) / 2

    def alone(objects):
        return objects["tray1"].length > cut

    ident, chosen = d.check(alone)
    assert largest(chosen) == 0.04 and not alone(chosen) and works(chosen)
    # A clause that weighs the length against the loads agrees: nothing more to check.
    by_margin = lambda objects: objects["tray1"].length > largest(objects) + cut - 0.07  # noqa: E731
    assert d.check(by_margin) is None


HOOK_ROLES = {"hook1": "hook", "tube1": "tube", "reward": "box"}
HOOK_MAKEABLE = {"hook": {"length": (0.35, 1.0, 0.04), "tip": (0.015, 0.17, 0.015)}}


def hook_designer(posed=False, width=0.25, at_hand=(0.22, 0.28)):
    hook = ObjectSpec("hook1", Kind.HOOK, 0.5, 1.0, 0.8, 0.03, 0.03, tip=-0.07)
    demonstrated = {"hook1": hook, "tube1": tube("tube1", 0.4, width)}
    at_hand = [tube(f"tube_{chr(97 + k)}", 0.4, w) for k, w in enumerate(at_hand)]
    return Designer(
        "hook1",
        demonstrated,
        HOOK_ROLES,
        HOOK_MAKEABLE,
        {"tube": at_hand},
        comparable={"tip": frozenset({"width"})},
        posed=posed,
    )


def test_a_measure_with_no_namesake_is_bracketed_against_one_it_is_comparable_with():
    d = hook_designer()
    length, tip = d.quantities
    assert (length.other, length.against) == ("tube1", "length")
    # The tip against the tube's width: the demonstration's fitted with 0.18 to spare.
    assert (tip.other, tip.against) == ("tube1", "width")
    assert tip.good == pytest.approx(0.07 - 0.25) and tip.down is False
    # Naught (a tip as long as the tube is wide) lies past what can be made: the tip's
    # bracket reaches as far as the tubes at hand allow; the handle's gallops from naught.
    assert d.reaching == {"tip"} and not designer().reaching

    def works(h, t):  # passes where the tube is 0.13 wider than the tip
        return h.length - t.length >= 0.05 and t.width - abs(h.tip) >= 0.13

    trials = []
    while (made := d.next()) is not None and len(trials) < 30:
        trials.append(made[1])
        d.tell(made[0], int(works(made[1]["hook1"], made[1]["tube1"])))
    assert tip.good <= -0.13 < tip.bad and tip.bad - tip.good <= 0.015 + 1e-9
    # Made tips keep the demonstration's side, and tubes of both widths were tried.
    assert all(t["hook1"].tip < 0 for t in trials)
    assert len({t["tube1"].width for t in trials}) >= 2


def test_a_bracket_reaches_as_far_as_a_tool_can_be_made_against_any_object_at_hand():
    # In the demonstration's wide tube the longest tip that can be made fits; in the
    # narrow one at hand it does not.
    d = hook_designer(width=0.3, at_hand=(0.2, 0.3))
    d.quantities[0].settled = lambda offset: True  # the handle is known: look at the tip
    tip = d.quantities[1]
    while (made := d.next()) is not None and len(tip.tried) < 20:
        ident, chosen = made
        d.tell(ident, int(chosen["tube1"].width - abs(chosen["hook1"].tip) >= 0.1))
    assert tip.bad is not None and tip.good <= -0.1 < tip.bad
    assert tip.bad - tip.good <= 0.015 + 1e-9


def test_once_a_reaching_bracket_is_settled_its_other_end_is_tried_and_then_halfway():
    # A tip too long to pass fails, and so may one too short to catch: the tip's
    # bisection looked on the long side; the shortest tip that can be made is then
    # tried, in the demonstration's tube, the handle as demonstrated, and where it
    # failed, one halfway back to the demonstration's.
    def trials_with(shortest_that_catches):
        d = hook_designer()

        def works(h, t):
            catches = abs(h.tip) >= shortest_that_catches
            return h.length - t.length >= 0.05 and catches and abs(h.tip) <= t.width - 0.13

        trials = []
        while (made := d.next()) is not None and len(trials) < 30:
            trials.append(made[1])
            d.tell(made[0], int(works(made[1]["hook1"], made[1]["tube1"])))
        return d, trials

    d, trials = trials_with(0.05)
    last = trials[-2:]
    assert [t["hook1"].tip for t in last] == [pytest.approx(-0.015), pytest.approx(-0.0425)]
    assert d.ends == {"tip": [0.015, 0.0425]}
    assert all(t["hook1"].length == d.demonstrated["hook1"].length for t in last)
    assert all(t["tube1"] is d.demonstrated["tube1"] for t in last)
    assert sum(abs(t["hook1"].tip) < 0.02 for t in trials) == 1
    # Where the shortest tip catches too, it is tried once: it does not matter.
    d, trials = trials_with(0.0)
    assert trials[-1]["hook1"].tip == pytest.approx(-0.015) and d.ends == {"tip": [0.015]}


def test_a_check_that_cannot_be_made_as_asked_is_not_made():
    # In the narrow tube at hand the demonstration's tip, less as much as that tube
    # is narrower, is under what can be made: made at the least, the check would
    # try a tip too short to catch, not what the bisections said.
    d = hook_designer(at_hand=(0.1, 0.3))

    def works(h, t):
        return h.length - t.length >= 0.05 and abs(h.tip) <= t.width - 0.13

    while (made := d.next()) is not None:
        d.tell(made[0], int(works(made[1]["hook1"], made[1]["tube1"])))
    checks = []
    while (made := d.check(lambda objects: False)) is not None and len(checks) < 10:
        checks.append(made[1])
    assert checks and all(abs(c["hook1"].tip) > 0.02 for c in checks)


def test_where_a_pose_held_the_first_trial_asks_whether_it_matters():
    d = hook_designer(posed=True)
    ident, first = d.next()
    assert d.turned == {ident}
    assert first["hook1"].attributes() == hook_designer().demonstrated["hook1"].attributes()
    second, _ = d.next()
    assert second not in d.turned
    unposed = hook_designer()
    unposed.next()
    assert not unposed.turned
