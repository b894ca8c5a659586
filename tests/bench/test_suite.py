"""A folder of IPC domains is read as pyperplan's benchmarks are laid out, and timed."""

from pathlib import Path

import pytest

from toolwise.bench.plan import CARRY_DOMAIN, BenchConfig, carry_problem_text, run_benchmark
from toolwise.bench.suite import suite_tasks
from toolwise.core.errors import InputError


def write(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


def test_each_problem_finds_its_own_domain_file(tmp_path: Path):
    write(tmp_path / "carry" / "domain.pddl", CARRY_DOMAIN)
    for n in (10, 2, 4):
        write(tmp_path / "carry" / f"task{n:02d}.pddl", carry_problem_text(n))
    own = tmp_path / "numbered"
    for n in (1, 2):
        write(own / f"domain{n:02d}.pddl", CARRY_DOMAIN)
        write(own / f"task{n:02d}.pddl", carry_problem_text(n))
    write(tmp_path / "dashed" / "p01-domain.pddl", CARRY_DOMAIN)
    write(tmp_path / "dashed" / "p01.pddl", carry_problem_text(3))
    write(tmp_path / "dashed" / "other-domain.pddl", CARRY_DOMAIN)
    write(tmp_path / "dashed" / "p02.pddl", carry_problem_text(3))  # two domains, neither its own
    tasks, left_out = suite_tasks(tmp_path, per_domain=2)
    found = {name: (domain.name, problem.name) for name, domain, problem in tasks}
    assert found == {
        "carry/task02": ("domain.pddl", "task02.pddl"),
        "carry/task04": ("domain.pddl", "task04.pddl"),  # natural order: task10 is third
        "numbered/task01": ("domain01.pddl", "task01.pddl"),
        "numbered/task02": ("domain02.pddl", "task02.pddl"),
        "dashed/p01": ("p01-domain.pddl", "p01.pddl"),
    }
    assert left_out == ["dashed/p02: no domain file can be told for it"]


def test_a_suite_that_is_not_a_folder_of_problems_is_refused(tmp_path: Path):
    with pytest.raises(InputError, match="not a folder"):
        suite_tasks(tmp_path / "missing", per_domain=3)
    write(tmp_path / "empty" / "domain.pddl", CARRY_DOMAIN)
    with pytest.raises(InputError, match="no PDDL problems"):
        suite_tasks(tmp_path / "empty", per_domain=3)


def test_the_suite_is_timed_against_pyperplan_and_its_median_is_the_target(tmp_path: Path):
    suite = tmp_path / "suite"
    write(suite / "carry" / "domain.pddl", CARRY_DOMAIN)
    write(suite / "carry" / "p01.pddl", carry_problem_text(2))
    # A requirement toolwise does not read: reported, and left out of the ratio.
    write(suite / "adl" / "domain.pddl", CARRY_DOMAIN.replace(":strips :typing", ":adl"))
    write(suite / "adl" / "p01.pddl", carry_problem_text(2))
    config = BenchConfig(repeats=1, sizes=(4,), backends=("auto",), suite=suite, suite_tasks=1)
    report = run_benchmark(config)
    rows = {row["task"]: row for row in report["tasks"]}
    carry = rows["carry/p01"]
    assert carry["suite"] and carry["pyperplan"]["outcome"] == "plan"
    assert carry["backends"]["auto"]["whole_process_ratio"] > 0
    assert rows["adl/p01"]["backends"]["auto"]["outcome"] == "cannot-read"
    assert "whole_process_s" not in rows["adl/p01"]["pyperplan"]
    target = report["target"]
    assert target["suite_tasks_timed"] == 1
    ratio = carry["backends"]["auto"]["whole_process_ratio"]
    assert target["suite_median_whole_process_ratio"] == ratio
    assert not list(suite.rglob("*.soln"))  # pyperplan wrote into the copies only
