"""The learned domains with other tools: exported for numeric and classical planners,
read by the pddl package and unified-planning, solved by ENHSP and Fast Downward.

The domains are those `toolwise learn` wrote for each problem (tests/data/pddl);
the tasks are instances of the problems' scenes, as `toolwise export` writes them.
Each tool is tried where its extra is installed (`pip install 'toolwise[interop]'`).
"""

import importlib.util
import shutil

import pytest

from tests.conftest import DATA
from toolwise.commands.problems import instance_task
from toolwise.core.logic import Comparison
from toolwise.planning.base import Budget, get_planner
from toolwise.problems import make_scene
from toolwise.strips.export import classical, numeric
from toolwise.strips.grounding import ground_action
from toolwise.strips.pddl_read import load_domain, read_domain, read_problem
from toolwise.strips.pddl_write import domain_to_pddl, problem_to_pddl

# problem -> (its learned domain, an instance where a tool at hand will do)
LEARNED = {
    "stick-tube": ("stick_tube_as_learned.pddl", 3),
    "ramp": ("ramp_learned.pddl", 0),
    "tray": ("tray_learned.pddl", 1),
}


def installed(module: str):
    return pytest.mark.skipif(
        importlib.util.find_spec(module) is None, reason=f"{module} is not installed"
    )


def task(problem: str, strips: bool):
    name, seed = LEARNED[problem]
    domain = load_domain(DATA / "pddl" / name)
    task = instance_task(problem, domain, make_scene(problem, seed))
    return classical(task) if strips else numeric(task)


def plan_of(problem):
    return get_planner("auto").solve(problem, Budget(time_s=60)).text()


def is_valid(numeric, steps):
    """Whether ``steps`` ("name(arg,...)") reach the goal under toolwise's own semantics."""
    state = numeric.init
    for step in steps:
        name, _, rest = step.partition("(")
        args = tuple(a.strip() for a in rest.rstrip(")").split(",") if a.strip())
        ground = ground_action(numeric, numeric.domain.action(name), args)
        if ground is None or not ground.applicable(state):
            return False
        state = ground.apply(state)
    return numeric.goal_reached(state)


@pytest.mark.parametrize("problem", LEARNED)
def test_the_strips_export_has_no_numbers_and_the_same_plans(problem):
    numeric, strips = task(problem, False), task(problem, True)
    assert not strips.domain.functions and not strips.init.values
    assert not any(isinstance(c, Comparison) for a in strips.domain.actions for c in a.precondition)
    assert ":numeric-fluents" not in domain_to_pddl(strips.domain)
    again = read_problem(problem_to_pddl(strips), read_domain(domain_to_pddl(strips.domain)))
    assert again == strips
    steps = plan_of(strips)
    assert steps == plan_of(numeric) and is_valid(numeric, steps)


@installed("pddl")
@pytest.mark.parametrize("problem", LEARNED)
@pytest.mark.parametrize("strips", [False, True], ids=["numeric", "strips"])
def test_the_pddl_package_reads_the_export(problem, strips):
    from pddl.parser.domain import DomainParser
    from pddl.parser.problem import ProblemParser

    exported = task(problem, strips)
    domain = DomainParser()(domain_to_pddl(exported.domain))
    assert {a.name for a in domain.actions} == {a.name for a in exported.domain.actions}
    theirs = ProblemParser()(problem_to_pddl(exported))
    assert {o.name for o in theirs.objects} == {name for name, _ in exported.objects}


def _through_up(exported, tmp_path):
    from unified_planning.io import PDDLReader

    (tmp_path / "domain.pddl").write_text(domain_to_pddl(exported.domain))
    (tmp_path / "problem.pddl").write_text(problem_to_pddl(exported))
    return PDDLReader().parse_problem(str(tmp_path / "domain.pddl"), str(tmp_path / "problem.pddl"))


@installed("unified_planning")
@pytest.mark.parametrize("problem", LEARNED)
@pytest.mark.parametrize("strips", [False, True], ids=["numeric", "strips"])
def test_unified_planning_rewrites_it_and_toolwise_reads_it_back(problem, strips, tmp_path):
    from unified_planning.io import PDDLWriter

    exported = task(problem, strips)
    writer = PDDLWriter(_through_up(exported, tmp_path))
    domain = read_domain(writer.get_domain(), source="unified-planning")
    again = read_problem(writer.get_problem(), domain, source="unified-planning")
    steps = plan_of(again)
    assert len(steps) == len(plan_of(exported)) and is_valid(task(problem, False), steps)


def _solved_by(engine, exported, tmp_path):
    from unified_planning.shortcuts import OneshotPlanner, get_environment

    get_environment().credits_stream = None
    with OneshotPlanner(name=engine) as planner:
        result = planner.solve(_through_up(exported, tmp_path))
    assert result.plan is not None, result.status
    return [
        f"{a.action.name}({','.join(str(p) for p in a.actual_parameters)})"
        for a in result.plan.actions
    ]


@installed("up_fast_downward")
@pytest.mark.parametrize("problem", LEARNED)
def test_fast_downward_solves_the_strips_export(problem, tmp_path):
    steps = _solved_by("fast-downward", task(problem, True), tmp_path)
    assert is_valid(task(problem, False), steps)


@installed("up_enhsp")
@pytest.mark.skipif(shutil.which("java") is None, reason="ENHSP runs on Java")
@pytest.mark.parametrize("problem", LEARNED)
def test_enhsp_solves_the_numeric_export(problem, tmp_path):
    steps = _solved_by("enhsp", task(problem, False), tmp_path)
    assert is_valid(task(problem, False), steps)


@installed("unified_planning")
@pytest.mark.parametrize("problem", LEARNED)
def test_unified_plannings_validator_accepts_toolwises_plans_of_the_strips_export(
    problem, tmp_path
):
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import PlanValidator, get_environment

    get_environment().credits_stream = None
    exported = task(problem, True)
    theirs = _through_up(exported, tmp_path)
    steps = plan_of(exported)

    def verdict(steps):
        text = "".join(f"({s.replace('(', ' ').replace(',', ' ').rstrip(')')})\n" for s in steps)
        plan = PDDLReader().parse_plan_string(theirs, text)
        with PlanValidator(problem_kind=theirs.kind) as validator:
            return validator.validate(theirs, plan).status.name

    assert verdict(steps) == "VALID"
    assert verdict(steps[:-1]) == "INVALID"  # the goal is not reached one step short


def test_an_instance_goes_to_a_classical_planner_from_the_command_line(tmp_path):
    from tests.test_cli import toolwise

    done = toolwise("problems", "stick-tube", "--seed", "3", "--pddl")
    assert done.returncode == 0, done.stderr
    problem = tmp_path / "problem.pddl"
    problem.write_text(done.stdout)
    domain = DATA / "pddl" / "stick_tube_as_learned.pddl"
    out = tmp_path / "task"
    done = toolwise("export", str(domain), str(problem), "--strips", "--out", str(out))
    assert done.returncode == 0, done.stderr
    assert ":functions" not in (out / "domain.pddl").read_text()
    done = toolwise("plan", str(out / "domain.pddl"), str(out / "problem.pddl"))
    assert done.returncode == 0, done.stderr
    assert "stick_out_of_tube(" in done.stdout
    for bad in (["problems", "--pddl"], ["export", str(domain), "nope.pddl", "--out", str(out)]):
        refused = toolwise(*bad)
        assert refused.returncode == 2 and refused.stderr.count("\n") == 1, refused.stderr
