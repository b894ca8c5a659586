"""The ``toolwise`` command as a user runs it: output, JSON, exit codes, errors."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import DATA

ROOT = Path(__file__).resolve().parent.parent
LEARNED = DATA / "pddl" / "stick_tube_learned.pddl"


def toolwise(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    env = dict(os.environ)
    return subprocess.run(
        [sys.executable, "-m", "toolwise", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        env=env,
    )


@pytest.fixture
def sticks(tmp_path: Path) -> Path:
    path = tmp_path / "sticks.pddl"
    path.write_text("""(define (problem three-sticks) (:domain stick-tube)
      (:objects reward - box s1 s2 s3 - stick tube1 - tube)
      (:init (empty gripper) (in reward tube1) (= (length tube1) 0.5) (= (width tube1) 0.1)
             (= (length s1) 0.3) (= (width s1) 0.04) (= (length s2) 0.7) (= (width s2) 0.05)
             (= (length s3) 0.8) (= (width s3) 0.15))
      (:goal (holding robot reward)))""")
    return path


def test_plan_prints_one_action_per_line(sticks):
    out = toolwise("plan", str(LEARNED), str(sticks))
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == [
        "pickup(s2)",
        "push-from-tube(reward,s2,tube1)",
        "drop(s2)",
        "pickup(reward)",
    ]


@pytest.mark.parametrize("planner", ["auto", "pop", "gbfs", "pyperplan"])
def test_plan_json(sticks, planner):
    out = toolwise("plan", str(LEARNED), str(sticks), "--json", "--planner", planner)
    assert out.returncode == 0, out.stderr
    report = json.loads(out.stdout)
    assert report["plan"][1] == "push-from-tube(reward,s2,tube1)"
    assert report["ordering"] == [[0, 1], [1, 2], [2, 3]]
    assert report["time_s"] >= 0 and report["planner"] in {planner, "gbfs"}


def test_no_plan_exits_1_with_the_reason(sticks):
    apriori = ROOT / "src" / "toolwise" / "problems" / "stick_tube" / "apriori.pddl"
    out = toolwise("plan", str(apriori), str(sticks))
    assert out.returncode == 1
    assert "no action deletes it" in out.stderr and "Traceback" not in out.stderr
    out = toolwise("plan", str(apriori), str(sticks), "--json")
    assert out.returncode == 1 and json.loads(out.stdout)["outcome"] == "no-plan"


@pytest.mark.parametrize(
    "text,message",
    [
        ("(define (domain d) (:predicates (p ?x)", "bad.pddl:1:"),
        (
            "(define (domain d)\n(:predicates (p ?x))\n(:action a :parameters (?x)\n"
            ":precondition (q ?x) :effect (p ?x)))",
            "bad.pddl:4: unknown predicate q",
        ),
    ],
)
def test_bad_pddl_is_one_line_and_exit_2(tmp_path, sticks, text, message):
    bad = tmp_path / "bad.pddl"
    bad.write_text(text)
    out = toolwise("plan", "bad.pddl", str(sticks), cwd=tmp_path)
    assert out.returncode == 2
    assert message in out.stderr
    assert len(out.stderr.strip().splitlines()) == 1 and "Traceback" not in out.stderr


def test_missing_file_and_bad_flags_exit_2(sticks):
    assert toolwise("plan", "nope.pddl", str(sticks)).returncode == 2
    assert toolwise("plan", str(LEARNED), str(sticks), "--planner", "magic").returncode == 2
    assert toolwise("plan", str(LEARNED), str(sticks), "--timeout", "0").returncode == 2


def test_plan_does_not_load_the_simulator_or_rich(sticks):
    heavy = ["mujoco", "rich", "numpy", "pddl", "pyperplan", "pathlib"]
    code = (
        "import sys; from toolwise.cli import main; "
        f"main(['plan', {str(LEARNED)!r}, {str(sticks)!r}]); "
        f"print(sorted(m for m in sys.modules if m.split('.')[0] in {heavy!r}))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.stdout.strip().splitlines()[-1] == "[]", out.stdout


def test_help_lists_the_commands():
    out = toolwise("--help")
    assert out.returncode == 0 and "plan" in out.stdout and "bench" in out.stdout


def test_plan_timeout_covers_reading_the_domain(tmp_path):
    """A domain too big to read within --timeout ends in a timeout, not after the whole read."""
    actions = "\n".join(
        f"(:action a{i} :parameters (?x - obj) :precondition (p ?x) :effect (q ?x))"
        for i in range(200_000)
    )
    domain = tmp_path / "huge.pddl"
    domain.write_text(
        f"(define (domain huge) (:requirements :strips :typing) (:types obj)\n"
        f"(:predicates (p ?x - obj) (q ?x - obj))\n{actions})"
    )
    problem = tmp_path / "p.pddl"
    problem.write_text(
        "(define (problem p) (:domain huge) (:objects o - obj) (:init (p o)) (:goal (q o)))"
    )
    out = toolwise("plan", str(domain), str(problem), "--timeout", "0.5", "--json")
    assert out.returncode == 1, out.stderr
    report = json.loads(out.stdout)
    assert report["outcome"] == "timeout" and report["parse_time_s"] == 0.0  # stopped mid-read
    assert "--timeout of 0.5 s" in report["reason"]


@pytest.mark.parametrize("create", [False, True])
def test_evaluate_says_how_to_watch_a_failed_episode_again(create):
    """The line ``evaluate`` prints after its failures is a ``solve`` command line
    for that held-out instance, as its episode ran (``--create`` too), on video."""
    import shlex

    from toolwise.cli import build_parser
    from toolwise.commands.evaluate import _watch

    line = _watch("hook-tube", "my runs/knowledge.json", 16, create)
    argv = shlex.split(line.split(": ", 1)[1])
    assert argv[0] == "toolwise"
    args = build_parser().parse_args(argv[1:])
    assert (args.command, args.problem, args.knowledge) == (
        "solve",
        "hook-tube",
        "my runs/knowledge.json",
    )
    assert (args.instance, args.seed, args.create) == (16, None, create)
    assert args.video.endswith("instance16.mp4")
