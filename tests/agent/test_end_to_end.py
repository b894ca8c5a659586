"""The agent end to end, as a user runs it: learn from one demonstration, then solve."""

import json

import pytest

from tests.test_cli import toolwise

SCENE = (
    "[robot]\nx = 0.0\ny = 0.0\n"
    '[[objects]]\nname = "tube1"\nkind = "tube"\nx = 1.6\ny = 0.0\nyaw = 1.5708\n'
    "length = {tube}\nwidth = 0.12\nheight = 0.08\n"
    '[[objects]]\nname = "reward"\nkind = "box"\nx = 1.6\ny = 0.0\n'
    "length = 0.06\nwidth = 0.06\nheight = 0.06\n"
    '[[objects]]\nname = "stick1"\nkind = "stick"\nx = 0.6\ny = 1.0\n'
    "length = {stick}\nwidth = 0.03\nheight = 0.03\n"
)


@pytest.fixture(scope="module")
def learned(tmp_path_factory):
    out = tmp_path_factory.mktemp("learned")
    done = toolwise("learn", "stick-tube", "--seed", "0", "--out", str(out), "--no-video", "--json")
    assert done.returncode == 0, done.stderr
    return out, json.loads(done.stdout)


def solve_scene(out, tmp_path, tube, stick, extra=()):
    spec = tmp_path / "scene.toml"
    spec.write_text(SCENE.format(tube=tube, stick=stick))
    knowledge = str(out / "knowledge.json")
    done = toolwise(
        "solve", "stick-tube", "--knowledge", knowledge, "--scene", str(spec), "--json", *extra
    )
    return done, json.loads(done.stdout)


@pytest.mark.slow
def test_learn_writes_the_knowledge_the_domain_and_the_report(learned):
    out, summary = learned
    for name in ("knowledge.json", "domain.pddl", "report.md", "learning_curve.png"):
        assert (out / name).exists(), name
    (action,) = summary["novel_actions"]
    # The explanation's preconditions, then what the experiments taught about the stick.
    assert action["precondition"][:2] == ["holding(robot,Stick)", "in(Box,Tube)"]
    learned_part = action["precondition"][2:]
    assert learned_part and all("Stick" in c for c in learned_part)
    assert action["effects"] == ["not in(Box,Tube)"]
    assert summary["n_experiments"] <= 10
    assert set(summary["timings"]) >= {
        "observe_s",
        "explain_s",
        "learn_manipulation_s",
        "experiment_s",
        "generalise_s",
        "incorporate_s",
        "total_s",
    }
    assert action["name"] in (out / "domain.pddl").read_text()
    report = (out / "report.md").read_text()
    assert "## Experiments" in report and action["name"] in report


@pytest.mark.slow
def test_solve_uses_the_learned_action_on_a_new_instance(learned, tmp_path):
    out, _ = learned
    done, result = solve_scene(out, tmp_path, tube=0.45, stick=0.95)
    assert done.returncode == 0, result["reason"]
    assert result["answer"] == "solved"
    assert any(step.startswith("stick_out_of_tube(") for step in result["executed"])
    assert result["plan"][-1] == "pickup(reward)"


@pytest.mark.slow
def test_solve_says_when_no_stick_will_do(learned, tmp_path):
    out, _ = learned
    done, result = solve_scene(out, tmp_path, tube=0.6, stick=0.3)
    assert done.returncode == 1
    assert result["answer"] == "no suitable tool"
    assert "stick1: " in result["reason"] and "is false" in result["reason"]
    assert result["executed"] == []


def test_a_corrupt_knowledge_file_is_a_one_line_error(tmp_path):
    bad = tmp_path / "knowledge.json"
    bad.write_text('{"format": "something-else"}')
    done = toolwise("solve", "stick-tube", "--knowledge", str(bad))
    assert done.returncode == 2
    assert "not a toolwise knowledge file" in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1


@pytest.fixture(scope="module")
def ramp_learned(learned, tmp_path_factory):
    """The ramp learned on top of what the stick and tube taught, in one knowledge file."""
    stick_out, _ = learned
    out = tmp_path_factory.mktemp("ramp")
    done = toolwise(
        "learn", "ramp", "--seed", "0", "--knowledge", str(stick_out / "knowledge.json"),
        "--out", str(out), "--no-video", "--json",
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    return out, json.loads(done.stdout)


@pytest.mark.slow
def test_learn_ramp_learns_the_push_and_the_climb(ramp_learned):
    out, summary = ramp_learned
    push, climb = summary["novel_actions"]
    # How each tool was used comes from the explanation, not from the ramp's kind.
    assert (push["use"], climb["use"]) == ("moved", "support")
    assert push["effects"] == ["against(Ramp,Platform)"]
    assert climb["effects"] == ["on(robot,Platform)"]
    # The climb needs the ramp against the platform, and a ramp high enough for it.
    assert "against(Ramp,Platform)" in climb["precondition"]
    assert any("height(Ramp)" in c and "height(Platform)" in c for c in climb["precondition"])
    # and bounds its steepness: the robot made the ramps it climbed, of every slope.
    assert any(c.startswith("slope(Ramp) <") for c in climb["precondition"])
    assert summary["strategy"] == "designed" and summary["n_made"] == summary["n_experiments"]
    assert summary["n_experiments"] <= 10  # each a climb (seed 0's takes 10)
    # Every climb's trial pushes its made ramp first: the push learns from those alone.
    pushing, climbing = summary["behaviours"]
    assert pushing["n_experiments"] == 0
    assert pushing["n_examples"] == climbing["n_examples"] > 1
    (solved,) = summary["solved"]
    assert solved["answer"] == "solved"
    assert solved["plan"][-1] == "pickup(reward,platform1)"
    assert any(step.startswith("ramp_to_on_platform(") for step in solved["executed"])


@pytest.mark.slow
def test_one_knowledge_file_solves_both_problems(ramp_learned, learned, tmp_path):
    out, _ = ramp_learned
    knowledge = json.loads((out / "knowledge.json").read_text())
    assert {a["problem"] for a in knowledge["learned_actions"]} == {"stick-tube", "ramp"}
    done, result = solve_scene(out, tmp_path, tube=0.45, stick=0.95)
    assert done.returncode == 0, result["reason"]
    done = toolwise(
        "solve", "ramp", "--seed", "2", "--knowledge", str(out / "knowledge.json"), "--json"
    )
    result = json.loads(done.stdout)
    assert done.returncode == 0, result["reason"]
    assert result["plan"][0].startswith("ramp_to_against_platform(")


@pytest.mark.slow
def test_faults_are_injected_while_the_learned_plan_runs(learned):
    from toolwise.agent.knowledge import KnowledgeBase
    from toolwise.agent.solve import solve
    from toolwise.bench.faults import Push, Slip
    from toolwise.problems import evaluation_scene

    out, _ = learned
    kb = KnowledgeBase.load(out / "knowledge.json")
    scene = evaluation_scene("stick-tube", 1, True)
    for fault in (Push(), Slip()):
        result = solve(kb, "stick-tube", 1, scene=scene, disturb=fault)
        assert fault.done, type(fault).__name__  # it happened, mid-plan
        assert result.answer in {"solved", "failed"} and result.reason


@pytest.mark.slow
def test_two_centimetres_of_noise_do_not_box_the_robot_in(learned):
    # Held-out instance 0 under 2 cm of positioning noise: after the push, the robot
    # read one noisy position per step while it went to the reward, saw itself in
    # the tube's wall, and gave up "still boxed in after 40 escapes".
    from toolwise.bench.faults import run_one

    out, _ = learned
    row = run_one(str(out / "knowledge.json"), "noise_2cm", 0)
    assert row["success"], row["reason"]


@pytest.fixture(scope="module")
def tray_learned(ramp_learned, tmp_path_factory):
    """The tray learned on top of the stick and the ramp, in the same knowledge file."""
    ramp_out, _ = ramp_learned
    out = tmp_path_factory.mktemp("tray")
    done = toolwise(
        "learn", "tray", "--seed", "0", "--knowledge", str(ramp_out / "knowledge.json"),
        "--out", str(out), "--no-video", "--json",
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    return out, json.loads(done.stdout)


@pytest.mark.slow
def test_learn_tray_loads_the_tray_itself_and_learns_which_trays_will_do(tray_learned):
    out, summary = tray_learned
    (carry,) = summary["novel_actions"]
    assert carry["use"] == "carries"
    assert sorted(carry["effects"])[0] == "at(Box,Room)" and len(carry["effects"]) == 5
    said = " ".join(carry["precondition"])
    # The loads must be on the tray first: the robot's own put_on does that.
    assert "on(Box,Tray)" in said and "on(Box5,Tray)" in said
    # What it learned speaks of the rim (or the orientation) and of the tray's size against
    # the loads: its length (or its area) against theirs (the robot made each trial's tray,
    # and loads of the least and the greatest size).
    assert "rim(Tray)" in said or "orientation(Tray" in said
    loads = "(Box,Box2,Box3,Box4,Box5)"
    assert f"length(Tray) > largest_size{loads}" in said or f"total_area{loads}" in said
    assert summary["strategy"] == "designed" and summary["n_made"] == summary["n_experiments"]
    assert summary["n_experiments"] <= 12
    (solved,) = summary["solved"]
    assert solved["answer"] == "solved"
    assert solved["plan"][:2] == ["pickup(item1)", solved["plan"][1]]
    assert solved["plan"][1].startswith("put_on(item1,")
    assert any(step.startswith("tray_to_at_room(") for step in solved["executed"])


@pytest.mark.slow
def test_one_knowledge_file_solves_all_three_problems(tray_learned, tmp_path):
    out, _ = tray_learned
    knowledge = out / "knowledge.json"
    problems = {a["problem"] for a in json.loads(knowledge.read_text())["learned_actions"]}
    assert problems == {"stick-tube", "ramp", "tray"}
    done, result = solve_scene(out, tmp_path, tube=0.45, stick=0.95)
    assert done.returncode == 0, result["reason"]
    for problem, seed in (("ramp", "2"), ("tray", "3")):
        done = toolwise("solve", problem, "--seed", seed, "--knowledge", str(knowledge), "--json")
        result = json.loads(done.stdout)
        assert done.returncode == 0, (problem, result["reason"])


@pytest.mark.slow
def test_learn_designs_its_experiments_and_counts_them_honestly(learned):
    _, summary = learned
    assert summary["strategy"] == "designed"
    assert summary["n_experiments"] <= 8
    assert summary["n_made"] == summary["n_experiments"]  # every trial's stick was made
    assert 0 <= summary["n_refused"] <= summary["n_experiments"]
    made = [e for e in summary["experiments"] if e["attributes"]["stick"].get("made")]
    assert len(made) == summary["n_experiments"]
    # Graded by the measured truth, the last theory is right on held-out candidates.
    assert summary["learning_curve"][-1] >= 0.95


@pytest.mark.slow
def test_the_learned_length_margin_is_near_the_measured_boundary(learned):
    from toolwise.problems.stick_tube.truth import LENGTH_BAND_M, LENGTH_BOUNDARY_M

    _, summary = learned
    (action,) = summary["novel_actions"]
    (length,) = [c for c in action["precondition"] if c.startswith("length(Stick) >")]
    margin = float(length.rsplit("+", 1)[1]) if "+" in length else 0.0
    low, high = LENGTH_BAND_M
    assert abs(margin - LENGTH_BOUNDARY_M) <= 0.02 or low <= margin <= high


@pytest.mark.slow
def test_create_makes_a_stick_that_will_do_where_none_at_hand_would(learned, tmp_path):
    import tomllib

    out, _ = learned
    spec = tmp_path / "scene.toml"
    spec.write_text(SCENE.format(tube=0.6, stick=0.3))
    knowledge = str(out / "knowledge.json")
    done = toolwise("create", "stick-tube", "--knowledge", knowledge, "--scene", str(spec))
    assert done.returncode == 0, done.stderr
    (made,) = tomllib.loads(done.stdout)["objects"]
    assert made["kind"] == "stick" and made["length"] > 0.7 and made["width"] < 0.12
    done, result = solve_scene(out, tmp_path, tube=0.6, stick=0.3, extra=("--create",))
    assert done.returncode == 0, result["reason"]
    assert result["made"]["name"] == "made_tool" and result["tried"] == ["made_tool"]


@pytest.mark.slow
def test_create_makes_a_ramp_the_robot_can_climb_where_none_at_hand_would(ramp_learned):
    from toolwise.problems import make_scene
    from toolwise.problems.ramp.truth import grade, judged
    from toolwise.world.objects import Kind, ObjectSpec

    out, _ = ramp_learned
    assert grade(make_scene("ramp", 10)) == "unsolvable"  # grading only: the robot never sees it
    knowledge = str(out / "knowledge.json")
    done = toolwise("create", "ramp", "--knowledge", knowledge, "--seed", "10", "--json")
    assert done.returncode == 0, done.stderr
    made = json.loads(done.stdout)["made"]
    assert made["action"] == "ramp_to_on_platform" and set(made["bounds"]) >= {"slope_rad"}
    size = made["attributes"]
    ramp = ObjectSpec("made_tool", Kind.RAMP, 0, 0, size["length"], size["width"], size["height"])
    (platform,) = make_scene("ramp", 10).of_kind(Kind.PLATFORM)
    assert judged(ramp, platform) is True


def test_create_says_when_nothing_can_be_made(tmp_path):
    knowledge = tmp_path / "knowledge.json"
    knowledge.write_text("{}")
    done = toolwise("create", "tray", "--knowledge", str(knowledge))
    assert done.returncode == 2 and done.stderr.count("\n") == 1


@pytest.mark.slow
def test_evaluate_grades_natural_instances_by_the_measured_truth(learned):
    out, _ = learned
    knowledge = str(out / "knowledge.json")
    done = toolwise("evaluate", "stick-tube", "--knowledge", knowledge, "--episodes", "3", "--json")
    assert done.returncode == 0, done.stderr
    summary = json.loads(done.stdout)
    assert summary["solvable"] + summary["unsolvable"] + summary["ambiguous"] == 3
    assert {r["grade"] for r in summary["runs"]} <= {"solvable", "unsolvable", "ambiguous"}
    assert summary["created_solved_rate"] is None


@pytest.mark.slow
@pytest.mark.skipif(
    __import__("importlib.util").util.find_spec("ray") is None, reason="Ray is not installed"
)
def test_evaluate_on_ray_matches_the_process_pool_instance_for_instance(learned):
    out, _ = learned
    knowledge = str(out / "knowledge.json")
    runs = {}
    for backend in ("process", "ray"):
        done = toolwise(
            "evaluate", "stick-tube", "--knowledge", knowledge, "--episodes", "3",
            "--seed", "5", "--backend", backend, "--json",
        )  # fmt: skip
        assert done.returncode == 0, done.stderr
        runs[backend] = [
            {k: v for k, v in row.items() if k != "wall_time_s"}
            for row in json.loads(done.stdout)["runs"]
        ]
    assert [r["episode_seed"] for r in runs["ray"]] == [5, 6, 7]
    assert runs["ray"] == runs["process"]


@pytest.mark.slow
def test_learn_hook_tube_learns_which_way_to_hold_the_hook_into_the_same_knowledge(ramp_learned):
    ramp_out, _ = ramp_learned
    out = ramp_out.parent / "hook"
    done = toolwise(
        "learn", "hook-tube", "--seed", "1", "--knowledge", str(ramp_out / "knowledge.json"),
        "--out", str(out), "--no-video", "--json",
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    summary = json.loads(done.stdout)
    (action,) = summary["novel_actions"]
    assert action["effects"] == ["not in(Box,Tube)"]
    # How the hook is held is part of what was learned: its tip toward the reward's
    # side of the tube, as perceived; and, from hooks made to the robot's design, its
    # tip against the tube's width and its handle's length.
    assert "toward(Hook,Tube)" in action["precondition"]
    tests = action["precondition"][3:]
    assert any(c.startswith("tip(Hook) < ") and "width(Tube)" in c for c in tests), tests
    assert any(c.startswith("length(Hook) > ") for c in tests), tests
    assert summary["strategy"] == "designed" and summary["n_experiments"] <= 12
    # The first trial turned the tip away, and failed; every other was set up as the
    # rival's was.
    poses = [e["pose"] for e in summary["experiments"]]
    assert poses[0] == [] and summary["experiments"][0]["label"] == 0
    assert all(p == ["toward(hook,tube)"] for p in poses[1:])
    pulls = [p for p in summary["primitives"] if p["contact"]["point"] == 1]
    assert pulls and pulls[0]["primitive"] == "reverse"
    # One knowledge file holds every problem learned so far.
    knowledge = json.loads((out / "knowledge.json").read_text())
    problems = {a["problem"] for a in knowledge["learned_actions"]}
    assert problems == {"stick-tube", "ramp", "hook-tube"}
    # And held-out hook instances are graded by the hook's measured truth.
    graded = toolwise(
        "evaluate", "hook-tube", "--knowledge", str(out / "knowledge.json"),
        "--seed", "1", "--episodes", "2", "--json",
    )  # fmt: skip
    assert graded.returncode == 0, graded.stderr
    rows = json.loads(graded.stdout)["runs"]
    assert [r["episode_seed"] for r in rows] == [1, 2]
    assert [r["grade"] for r in rows] == ["unsolvable", "solvable"]
    # On 1 the learned precondition turns every hook down, and none is tried.
    assert rows[0]["answer"] == "no suitable tool" and not rows[0]["tried"]
    # solve --instance runs an episode of evaluate again, to watch it.
    again = toolwise(
        "solve", "hook-tube", "--knowledge", str(out / "knowledge.json"), "--instance", "1",
        "--json",
    )  # fmt: skip
    assert again.returncode == 1 and "no suitable tool" in again.stderr
    solved = json.loads(again.stdout)
    assert {k: v for k, v in solved.items() if k != "wall_time_s"} == {
        k: v for k, v in rows[0].items() if k not in ("wall_time_s", "episode_seed", "grade")
    }
