"""The layout is the architecture: imports go one way (DESIGN.md section 2)."""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "src" / "toolwise"

# package -> project packages (and third-party modules) it must never import
FORBIDDEN = {
    "core": {
        "strips",
        "planning",
        "world",
        "perception",
        "executor",
        "motion",
        "manipulation",
        "observer",
        "generaliser",
        "agent",
        "problems",
        "viz",
        "cli",
        "commands",
        "bench",
        "mujoco",
    },
    "strips": {"planning", "world", "executor", "problems", "mujoco", "agent"},
    "planning": {"world", "executor", "problems", "mujoco", "agent"},
    "observer": {"world", "executor", "problems", "mujoco"},
    "generaliser": {"world", "executor", "problems", "mujoco", "agent", "viz"},
    "agent": {"mujoco", "viz", "commands", "bench", "cli"},
    "viz": {"agent", "executor", "manipulation", "generaliser", "observer", "planning", "mujoco"},
    "manipulation": {"problems", "observer", "generaliser", "agent", "planning"},
    "motion": {
        "manipulation",
        "mujoco",
        "world",
        "perception",
        "executor",
        "strips",
        "planning",
        "problems",
        "observer",
        "generaliser",
        "agent",
    },
    "executor": {"observer", "generaliser", "agent", "manipulation", "problems", "mujoco"},
    "world": {
        "perception",
        "executor",
        "motion",
        "manipulation",
        "observer",
        "generaliser",
        "agent",
        "problems",
        "planning",
    },
    # An environment gives a learner the robot's body and nothing of toolwise's
    # own learning, nor its hand-written behaviours.
    "envs": {
        "executor",
        "manipulation",
        "observer",
        "generaliser",
        "agent",
        "planning",
        "mujoco",
        "viz",
        "commands",
        "bench",
        "cli",
    },
    "perception": {
        "executor",
        "motion",
        "manipulation",
        "observer",
        "generaliser",
        "agent",
        "problems",
        "planning",
        "mujoco",
    },
}


def imports_of(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.add(node.module)
    return out


def top_names(modules: set[str]) -> set[str]:
    out = set()
    for m in modules:
        parts = m.split(".")
        out.add(parts[1] if parts[0] == "toolwise" and len(parts) > 1 else parts[0])
    return out


@pytest.mark.parametrize("package", sorted(FORBIDDEN))
def test_imports_go_one_way(package):
    folder = PACKAGE / package
    if not folder.exists():
        pytest.skip(f"{package} does not exist yet")
    for path in folder.rglob("*.py"):
        bad = top_names(imports_of(path)) & FORBIDDEN[package]
        assert not bad, f"{path.relative_to(PACKAGE)} imports {sorted(bad)}"


def test_only_world_imports_mujoco():
    for path in PACKAGE.rglob("*.py"):
        if path.relative_to(PACKAGE).parts[0] == "world":
            continue
        assert "mujoco" not in top_names(imports_of(path)), path


def test_every_module_says_what_it_is():
    for path in PACKAGE.rglob("*.py"):
        tree = ast.parse(path.read_text())
        assert ast.get_docstring(tree), f"{path.relative_to(PACKAGE)} has no module docstring"


def test_modules_stay_readable_in_one_sitting():
    for path in PACKAGE.rglob("*.py"):
        lines = len(path.read_text().splitlines())
        assert lines <= 500, f"{path.relative_to(PACKAGE)} has {lines} lines"


LEARNING_PATH = (
    "observer",
    "manipulation",
    "generaliser",
    "agent",
    "strips",
    "planning",
    "perception",
    "motion",
    "executor",
    "world",
    "core",
)


# What knows the answers: the rivals' controllers, the recording of a demonstration
# (which runs a rival), and the ground truth that grades the learners.
ANSWERS = ("toolwise.problems.demonstration", "toolwise.problems.concepts")


def test_nothing_on_the_learning_path_imports_a_rival_or_the_ground_truth():
    for package in LEARNING_PATH:
        folder = PACKAGE / package
        if not folder.exists():
            continue
        for path in folder.rglob("*.py"):
            for module in imports_of(path):
                parts = module.split(".")
                where = f"{path.relative_to(PACKAGE)} imports {module}"
                assert "rival" not in parts and "truth" not in parts, where
                assert not module.startswith(ANSWERS), f"{where}: it knows the answers"
                if package != "agent":
                    # Only the agent sets up scenes of the problems, as the world it acts in.
                    assert not module.startswith("toolwise.problems"), where


def test_an_environment_gives_no_answers():
    # A learner in an environment sees the scene and the reward, not how to earn it.
    for path in (PACKAGE / "envs").rglob("*.py"):
        for module in imports_of(path):
            parts = module.split(".")
            where = f"{path.relative_to(PACKAGE)} imports {module}"
            assert "rival" not in parts and "truth" not in parts, where
            assert not module.startswith(ANSWERS), where


# The boxes that must work for any problem: a branch on a problem's name or an
# object's kind would tie them to one (DESIGN.md section 9).
GENERAL = ("agent", "generaliser", "observer")


def _code_strings_and_kinds(path: Path) -> tuple[set[str], int]:
    """The string literals of a module that are not docstrings, and its uses of ``Kind``."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    docstrings = {
        id(node.body[0].value)
        for node in ast.walk(tree)
        if isinstance(node, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef)
        and node.body
        and isinstance(node.body[0], ast.Expr)
        and isinstance(node.body[0].value, ast.Constant)
    }
    strings = {
        node.value
        for node in ast.walk(tree)
        if isinstance(node, ast.Constant)
        and isinstance(node.value, str)
        and id(node) not in docstrings
    }
    kinds = sum(isinstance(n, ast.Name) and n.id == "Kind" for n in ast.walk(tree))
    return strings, kinds


@pytest.mark.parametrize("package", GENERAL)
def test_the_general_boxes_never_name_a_problem_or_an_object_kind(package):
    from toolwise.problems import PROBLEMS
    from toolwise.world.objects import Kind

    names = set(PROBLEMS) | {k.value for k in Kind} | {p.replace("-", "_") for p in PROBLEMS}
    for path in (PACKAGE / package).rglob("*.py"):
        strings, kinds = _code_strings_and_kinds(path)
        where = path.relative_to(PACKAGE)
        assert not kinds, f"{where} uses Kind"
        named = strings & names
        assert not named, f"{where} names {sorted(named)}"
