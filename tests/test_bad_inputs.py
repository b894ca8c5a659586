"""Every bad input is refused in one line that names it, with exit code 2 and nothing written.

The commands run in this process (``toolwise.cli.main``), so the checks are
cheap: each case is refused before any simulation starts.
"""

from __future__ import annotations

import copy
import json
import os
from pathlib import Path

import pytest

from tests.agent.test_knowledge import kb  # noqa: F401  (a fixture)
from toolwise.cli import main
from toolwise.core.files import write_text
from toolwise.motion.primitives import Displacement
from toolwise.motion.tools import Contact, ToolPrimitive


def toolwise(*argv: str, capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    """Run the command line here; return the exit code, stdout and stderr."""
    try:
        code = main(list(argv))
    except SystemExit as done:  # argparse refuses a flag by exiting
        code = int(done.code or 0)
    out = capsys.readouterr()
    return code, out.out, out.err


def refused(code: int, err: str, *names: str) -> bool:
    """Exit 2, one line on stderr, naming every one of ``names``, no traceback."""
    lines = err.strip().splitlines()
    return (
        code == 2
        and len(lines) == 1
        and "Traceback" not in err
        and all(name in lines[0] for name in names)
    )


EXAMPLES = {"target": "useful", "examples": [{"id": "s1", "label": 1, "facts": [["long", "s1"]]}]}

SEEDED = [
    ["learn", "stick-tube"],
    ["demo"],
    ["demonstrate", "stick-tube"],
    ["execute", "stick-tube", "--goal", "holding(robot,reward)"],
    ["attempt", "stick-tube", "--tool", "stick1"],
    ["induce", "train.json"],
    ["solve", "stick-tube", "--knowledge", "k.json"],
    ["evaluate", "stick-tube", "--knowledge", "k.json"],
    ["create", "stick-tube", "--knowledge", "k.json"],
    ["problems"],
    ["render", "stick-tube", "--out", "x.png"],
]


@pytest.mark.parametrize("command", SEEDED, ids=lambda c: c[0])
@pytest.mark.parametrize("value", ["-1", "2e3", "nan", str(2**64)])
def test_a_bad_seed_is_refused_by_every_command(command, value, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, _, err = toolwise(*command, "--seed", value, capsys=capsys)
    assert refused(code, err, "--seed", value), err


@pytest.mark.parametrize(
    "argv,flag",
    [
        (["learn", "ramp", "--noise", "nan"], "--noise"),
        (["learn", "ramp", "--noise", "-0.01"], "--noise"),
        (["learn", "ramp", "--max-experiments", "0"], "--max-experiments"),
        (["demonstrate", "ramp", "--every", "0"], "--every"),
        (["demonstrate", "ramp", "--noise", "inf"], "--noise"),
        (["execute", "ramp", "--goal", "on(robot,platform1)", "--noise", "1"], "--noise"),
        (["explain", "t.json", "--jitter", "nan"], "--jitter"),
        (["explain", "t.json", "--jitter", "inf"], "--jitter"),
        (["explain", "t.json", "--jitter", "-1"], "--jitter"),
        (["induce", "t.json", "--noise", "1.5"], "--noise"),
        (["induce", "t.json", "--beam", "0"], "--beam"),
        (["induce", "t.json", "--max-tests", "x"], "--max-tests"),
        (["evaluate", "ramp", "--knowledge", "k", "--workers", "0"], "--workers"),
        (["evaluate", "ramp", "--knowledge", "k", "--episodes", "-3"], "--episodes"),
        (["solve", "ramp", "--knowledge", "k", "--instance", "-1"], "--instance"),
        (["plan", "d", "p", "--timeout", "nan"], "--timeout"),
        (["plan", "d", "p", "--timeout", "0"], "--timeout"),
        (["plan", "d", "p", "--max-nodes", "0"], "--max-nodes"),
        (["render", "ramp", "--out", "x.png", "--width", "99999"], "--width"),
        (["bench", "plan", "--repeats", "0"], "--repeats"),
        (["learn", "ramp", "--experiments", "nope"], "--experiments"),
    ],
)
def test_numeric_flags_must_be_finite_and_in_range(argv, flag, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, _, err = toolwise(*argv, capsys=capsys)
    assert refused(code, err, flag), err


@pytest.mark.parametrize("other", [["--seed", "1"], ["--scene", "s.toml"]])
def test_solve_takes_one_instance_only(other, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    argv = ["solve", "ramp", "--knowledge", "k", *other, "--instance", "2"]
    code, _, err = toolwise(*argv, capsys=capsys)
    assert refused(code, err, "--instance", other[0]), err


@pytest.mark.parametrize(
    "argv,names",
    [
        (["bench", "boundary", "nope"], ["nope"]),
        (["bench", "plan", "ramp"], ["boundary"]),
        (["create", "nope", "--knowledge", "k.json"], ["nope"]),
        (["render", ".", "--out", "x.png"], [".", ".toml"]),
    ],
)
def test_a_problem_that_cannot_be_measured_or_made_for_is_named(
    argv, names, capsys, tmp_path, monkeypatch
):
    monkeypatch.chdir(tmp_path)
    code, _, err = toolwise(*argv, capsys=capsys)
    assert refused(code, err, *names), err


@pytest.mark.parametrize("command", ["solve", "evaluate"])
def test_a_mistyped_problem_is_named_as_unknown(command, kb, capsys, tmp_path):  # noqa: F811
    path = tmp_path / "k.json"
    kb.save(path)
    code, _, err = toolwise(command, "stick_tube", "--knowledge", str(path), capsys=capsys)
    assert refused(code, err, "unknown problem 'stick_tube'", "stick-tube"), err


def test_a_problem_without_a_sweep_is_refused_before_any_work(capsys, tmp_path, monkeypatch):
    # Every problem shipped has its sweep; one added without SWEEPS has none.
    from toolwise.bench import boundary

    monkeypatch.setattr(boundary, "sweep_size", lambda problem: 0)
    monkeypatch.chdir(tmp_path)
    code, _, err = toolwise("bench", "boundary", "tray", capsys=capsys)
    assert refused(code, err, "tray", "sweep"), err


def test_designed_experiments_on_a_problem_that_makes_nothing_are_refused(
    capsys, tmp_path, monkeypatch
):
    # Every problem shipped makes its tools; one added without MAKEABLE makes none.
    from toolwise import problems

    monkeypatch.setattr(problems, "makeable", lambda problem: {})
    monkeypatch.chdir(tmp_path)
    code, _, err = toolwise(
        "learn", "tray", "--experiments", "designed", "--out", "o", capsys=capsys
    )
    assert refused(code, err, "tray", "informative"), err
    assert not (tmp_path / "o").exists()


@pytest.fixture
def odd_files(tmp_path: Path) -> dict[str, Path]:
    """A file that is not UTF-8, and a folder, where files are expected."""
    latin = tmp_path / "latin1.json"
    latin.write_bytes(b'{"states": [], "name": "caf\xe9"}')
    folder = tmp_path / "folder.json"
    folder.mkdir()
    return {"latin": latin, "folder": folder}


INPUTS = [
    ["explain", "{}"],
    ["explain", "t.json", "--domain", "{}"],
    ["induce", "{}"],
    ["induce", "train.json", "--test", "{}"],
    ["attempt", "stick-tube", "--tool", "stick1", "--demo", "{}"],
    ["attempt", "stick-tube", "--tool", "stick1", "--knowledge", "{}"],
    ["solve", "stick-tube", "--knowledge", "{}"],
    ["evaluate", "stick-tube", "--knowledge", "{}"],
    ["render", "{}", "--out", "x.png"],
    ["plan", "{}", "p.pddl"],
]


@pytest.mark.parametrize("argv", INPUTS, ids=lambda a: "-".join(a[:2]))
@pytest.mark.parametrize("kind", ["latin", "folder"])
def test_an_input_that_is_no_text_file_is_named(
    argv, kind, odd_files, capsys, tmp_path, monkeypatch
):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "t.json").write_text(json.dumps(TRACE))
    (tmp_path / "train.json").write_text(json.dumps(EXAMPLES))
    (tmp_path / "p.pddl").write_text("(define (problem p) (:domain d))")
    path = odd_files[kind]
    if argv[0] in {"render", "plan"} or "--domain" in argv:
        target = path.with_suffix(".toml" if argv[0] == "render" else ".pddl")
        if kind == "folder":
            target.mkdir()
        else:
            target.write_bytes(path.read_bytes())
        path = target
    code, _, err = toolwise(*[str(path) if a == "{}" else a for a in argv], capsys=capsys)
    assert refused(code, err, str(path)), err
    assert ("UTF-8" in err) if kind == "latin" else ("folder" in err)


@pytest.mark.parametrize("kind", ["latin", "folder"])
def test_learn_with_a_bad_knowledge_file_writes_nothing(kind, odd_files, capsys, tmp_path):
    out = tmp_path / "out"
    path = str(odd_files[kind])
    code, _, err = toolwise(
        "learn", "stick-tube", "--knowledge", path, "--out", str(out), capsys=capsys
    )
    assert refused(code, err, path), err
    assert not out.exists()


@pytest.mark.parametrize(
    "argv",
    [
        ["execute", "stick-tube", "--goal", "holding(robot,reward)", "--trace", "{}"],
        ["execute", "stick-tube", "--goal", "holding(robot,reward)", "--video", "{}"],
        ["demonstrate", "stick-tube", "--out", "{}"],
        ["attempt", "stick-tube", "--tool", "stick1", "--video", "{}"],
        ["solve", "stick-tube", "--knowledge", "k.json", "--video", "{}"],
        ["render", "stick-tube", "--out", "{}"],
    ],
    ids=lambda a: f"{a[0]}-{a[-2]}",
)
@pytest.mark.parametrize("where", ["missing folder", "a folder", "proc"])
def test_an_output_path_is_checked_before_any_work(argv, where, capsys, tmp_path):
    suffix = ".json" if argv[-2] in {"--trace", "--out"} and argv[0] != "render" else ".mp4"
    target = {
        "missing folder": tmp_path / "no" / "such" / f"x{suffix}",
        "a folder": tmp_path / f"dir{suffix}",
        "proc": Path("/proc") / f"x{suffix}",
    }[where]
    if where == "a folder":
        target.mkdir()
    code, _, err = toolwise(*[str(target) if a == "{}" else a for a in argv], capsys=capsys)
    assert refused(code, err, argv[-2], str(target)), err


def test_learn_out_must_be_a_folder(capsys, tmp_path):
    afile = tmp_path / "plain"
    afile.write_text("x")
    code, _, err = toolwise("learn", "stick-tube", "--out", str(afile), capsys=capsys)
    assert refused(code, err, "--out", "is a file"), err


def test_learn_refuses_to_replace_what_was_learned(capsys, tmp_path):
    knowledge = tmp_path / "knowledge.json"
    knowledge.write_text('{"kept": true}')
    code, _, err = toolwise("learn", "stick-tube", "--out", str(tmp_path), capsys=capsys)
    assert refused(code, err, "--knowledge", "--force"), err
    assert knowledge.read_text() == '{"kept": true}'


SCENE = """name = "bad"
{top}
[[objects]]
name = "box1"
kind = "box"
x = 1.0
y = 0.5
length = 0.2
width = 0.2
height = 0.2
{extra}
"""


@pytest.mark.parametrize(
    "top,extra,field",
    [
        ('arena = "big"', "", "arena"),
        ("arena = 1e9", "", "arena"),
        ("arena = nan", "", "arena"),
        ("rooms = 5", "", "rooms"),
        ("", "yaw = inf", "yaw"),
        ("", "x = nan", "x = nan"),
        ("", "mass = -5", "mass"),
        ("", "mass = nan", "mass"),
        ("", 'height = "tall"', "height"),
        ("", "colour = 5", "colour"),
        ("robot = {x = 0.0, y = 0.0, yaw = inf}", "", "robot.yaw"),
        ("robot = 3", "", "robot"),
        ('[[rooms]]\nname = "a"\nbounds = ["0", "1", "0", "1"]', "", "bounds"),
        ("[[rooms]]\nbounds = [0, 1]", "", "bounds"),
        ("name = 5", "", "name"),
    ],
)
def test_a_scene_spec_with_a_value_of_the_wrong_kind_is_named(top, extra, field, capsys, tmp_path):
    spec = tmp_path / "bad.toml"
    lines = SCENE.format(top="", extra="").splitlines()
    for key_value in (top, extra):  # a key given here replaces the valid one
        key = key_value.split(" = ")[0]
        lines = [line for line in lines if not line.startswith(f"{key} = ")]
    if top.startswith("[[rooms]]"):  # tables come after the top-level keys
        text = "\n".join(lines + [extra, top])
    else:
        text = "\n".join([top, *lines, extra])
    spec.write_text(text)
    code, _, err = toolwise("render", str(spec), "--out", str(tmp_path / "x.png"), capsys=capsys)
    assert refused(code, err, str(spec), field), err
    assert not (tmp_path / "x.png").exists()


def test_objects_must_be_a_list_and_on_the_floor(capsys, tmp_path):
    spec = tmp_path / "bad.toml"
    spec.write_text('name = "bad"\nobjects = 5\n')
    code, _, err = toolwise("render", str(spec), "--out", str(tmp_path / "x.png"), capsys=capsys)
    assert refused(code, err, "objects"), err
    spec.write_text(SCENE.format(top="", extra="").replace("x = 1.0", "x = 1e9"))
    code, _, err = toolwise("render", str(spec), "--out", str(tmp_path / "x.png"), capsys=capsys)
    assert refused(code, err, "box1", "off the floor"), err


TRACE = {"problem": "stick-tube", "states": [{"t": 0.0, "atoms": ["empty(gripper)"]}]}


@pytest.mark.parametrize(
    "goal,words",
    [
        (5, ['"goal" must be a list']),
        ("holding(robot,reward)", ['"goal" must be a list']),
        ([5], ["goal 5"]),
        (["holding(robot,"], ["goal"]),
        (["flying(robot)"], ["goal", "flying"]),
        (["holding(robot)"], ["goal", "holding takes 2"]),
        (["holding(X,reward)"], ["ground"]),
    ],
)
def test_a_trace_goal_is_checked_against_the_domain(goal, words, capsys, tmp_path):
    trace = tmp_path / "t.json"
    trace.write_text(json.dumps({**TRACE, "goal": goal}))
    code, _, err = toolwise("explain", str(trace), capsys=capsys)
    assert refused(code, err, str(trace), *words), err


def test_a_trace_time_too_big_for_a_float_is_named(capsys, tmp_path):
    trace = tmp_path / "t.json"
    trace.write_text(json.dumps({**TRACE, "states": [{"t": 10**400, "atoms": []}]}))
    code, _, err = toolwise("explain", str(trace), capsys=capsys)
    assert refused(code, err, str(trace), "state 0", "not a time in seconds"), err


def test_attempt_checks_a_demonstration_as_explain_does(capsys, tmp_path):
    trace = tmp_path / "t.json"
    trace.write_text(json.dumps({**TRACE, "states": [{"t": 0, "atoms": ["flying(robot)"]}]}))
    argv = ("attempt", "stick-tube", "--tool", "stick1", "--demo", str(trace))
    code, _, err = toolwise(*argv, capsys=capsys)
    assert refused(code, err, str(trace), "flying"), err
    trace.write_text(json.dumps({**TRACE, "problem": "ramp"}))
    code, _, err = toolwise(*argv, capsys=capsys)
    assert refused(code, err, str(trace), "ramp"), err


@pytest.mark.parametrize(
    "fact,words",
    [
        (["length", "s1", 10**400], ["finite number"]),
        (["Length", "s1", 0.5], ["predicate 'Length'", "lower-case"]),
        (["length", "S1", 0.5], ["'S1'", "lower-case"]),
        (["length", "s1", float("nan")], ["finite number"]),
    ],
)
def test_an_example_file_is_checked_whole(fact, words, capsys, tmp_path):
    train = tmp_path / "train.json"
    examples = [{"id": "s1", "label": 1, "facts": [fact]}]
    train.write_text(json.dumps({"target": "useful", "examples": examples}))
    code, _, err = toolwise("induce", str(train), capsys=capsys)
    assert refused(code, err, str(train), *words), err


def _primitive() -> dict:
    move = Displacement(0.1, 0.0, 0.0)
    return ToolPrimitive("T1", "forward", Contact(0, 0.0, 0.0), move, move, move, 3).to_json()


@pytest.mark.parametrize(
    "damage,words",
    [
        (lambda d: d["tool_primitives"].append({"tool": "s"}), ["tool_primitives[0]"]),
        (lambda d: d.update(tool_primitives=5), ["tool_primitives"]),
        (
            lambda d: d["tool_primitives"].append(
                {
                    "tool": "s",
                    "object": "b",
                    "tool_size_m": [1, 0.1, 0.1],
                    "object_size_m": [0.1, 0.1, 0.1],
                    "primitives": [{**_primitive(), "tool": {"dx_m": float("nan")}}],
                }
            ),
            ["tool_primitives[0]", "nan"],
        ),
        (
            lambda d: d["tool_primitives"].append(
                {
                    "tool": "s",
                    "object": "b",
                    "tool_size_m": [1, 0.1],
                    "object_size_m": [0.1, 0.1, 0.1],
                    "primitives": [_primitive()],
                }
            ),
            ["tool_size_m"],
        ),
        (lambda d: d["learned_actions"][0].update(clauses=["useful(E :- )"]), ["clause"]),
        (lambda d: d["learned_actions"][0].update(clauses=[7]), ["clause"]),
        (lambda d: d["carry_primitives"].append([1, 2]), ["carry_primitives[0]"]),
        (
            lambda d: d["tool_primitives"].append(
                {
                    "tool": "s",
                    "object": "b",
                    "tool_size_m": [1, 0.1, 0.1],
                    "object_size_m": [0.1, 0.1, 0.1],
                    "primitives": [{**_primitive(), "trials": 10**400}],
                }
            ),
            ["tool_primitives[0]", "a number is"],
        ),
    ],
)
def test_a_knowledge_file_is_checked_whole_on_load(damage, words, kb, capsys, tmp_path):  # noqa: F811
    path = tmp_path / "knowledge.json"
    data = copy.deepcopy(kb.to_json())
    damage(data)
    path.write_text(json.dumps(data))
    for argv in (
        ("solve", "stick-tube", "--knowledge", str(path)),
        ("evaluate", "stick-tube", "--knowledge", str(path)),
        ("attempt", "stick-tube", "--tool", "stick1", "--knowledge", str(path)),
    ):
        code, _, err = toolwise(*argv, capsys=capsys)
        assert refused(code, err, str(path), *words), (argv, err)


def test_json_always_prints_an_object_with_the_reason(capsys, tmp_path):
    code, out, err = toolwise(
        "solve", "stick-tube", "--knowledge", str(tmp_path / "none.json"), "--json", capsys=capsys
    )
    assert code == 2 and "none.json" in err
    failure = json.loads(out)
    assert failure["success"] is False and "none.json" in failure["reason"]
    assert failure["exit_code"] == 2


def test_files_are_written_whole_with_plain_permissions(tmp_path, monkeypatch):
    path = tmp_path / "out.json"
    write_text(path, "old")
    mask = os.umask(0o022)
    os.umask(mask)
    assert path.stat().st_mode & 0o777 == 0o666 & ~mask

    def broken(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", broken)
    with pytest.raises(OSError):
        write_text(path, "new")
    assert path.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["out.json"]  # no temporary left


def test_json_prints_the_reason_when_the_physics_fails(capsys, monkeypatch):
    from toolwise.commands import execute
    from toolwise.core.errors import SimulationError

    def diverge(args):
        raise SimulationError("the simulation diverged at t = 3.000 s: body 'robot_wheel_l'")

    monkeypatch.setattr(execute, "run", diverge)
    argv = ("execute", "stick-tube", "--goal", "holding(robot,reward)", "--json")
    code, out, err = toolwise(*argv, capsys=capsys)
    assert code == 1 and "diverged" in err
    assert json.loads(out) == {
        "success": False,
        "reason": "the simulation diverged at t = 3.000 s: body 'robot_wheel_l'",
        "error": "SimulationError",
        "exit_code": 1,
    }


def test_a_rival_that_fails_to_demonstrate_is_exit_1_everywhere(capsys, monkeypatch, tmp_path):
    from types import SimpleNamespace

    from toolwise.problems import demonstration

    failed = SimpleNamespace(outcome=SimpleNamespace(success=False, reason="it dropped the stick"))
    monkeypatch.setattr(demonstration, "demonstrate", lambda *a, **k: failed)
    for argv in (
        ("attempt", "stick-tube", "--tool", "stick1"),
        ("learn", "stick-tube", "--out", str(tmp_path / "out"), "--no-video"),
    ):
        code, _, err = toolwise(*argv, "--quiet", capsys=capsys)
        assert code == 1 and "dropped the stick" in err and "Traceback" not in err, (argv, err)


def test_errors_from_deep_in_the_library_name_the_file(capsys, tmp_path):
    train = tmp_path / "train.json"
    negative = {"id": "s2", "label": 0, "facts": [["long", "s2"]]}
    both = {**EXAMPLES, "examples": [*EXAMPLES["examples"], negative]}
    train.write_text(json.dumps({**both, "modes": {"long": ["+object", "#T"]}}))
    code, _, err = toolwise("induce", str(train), capsys=capsys)
    assert refused(code, err, str(train), "mode of long"), err
    only_positives = {**EXAMPLES, "examples": [{**EXAMPLES["examples"][0], "label": 0}]}
    train.write_text(json.dumps(only_positives))
    code, _, err = toolwise("induce", str(train), capsys=capsys)
    assert refused(code, err, str(train), "no positive examples"), err


def test_a_goal_that_is_no_goal_names_the_flag(capsys):
    code, _, err = toolwise("execute", "stick-tube", "--goal", "flying(robot)", capsys=capsys)
    assert refused(code, err, "--goal flying(robot)"), err
