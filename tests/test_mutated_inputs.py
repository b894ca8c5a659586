"""Mutated valid inputs never crash: every outcome is exit 0, 1 or 2, never a traceback.

Hypothesis splices characters into valid files and swaps values in valid
JSON for values of other kinds; the commands (run in this process) and the
loaders must take each result as valid or refuse it with a typed error. The
examples are drawn the same way on every run (``derandomize``), and a limit on
their number, not a deadline, bounds the work.
"""

from __future__ import annotations

import contextlib
import copy
import json
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.conftest import DATA
from tests.test_bad_inputs import EXAMPLES, TRACE, toolwise
from toolwise.core.errors import ToolwiseError

RUNS = settings(
    max_examples=300,
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)

SPLICES = st.lists(
    st.tuples(
        st.floats(0, 1),  # where, as a share of the text
        st.integers(0, 6),  # how many characters go
        st.text(alphabet="()?-:= \n\"'{}[],.0123456789eEnaiNfx\\\xe9", max_size=6),
    ),
    min_size=1,
    max_size=4,
)

JSON_VALUES = st.recursive(
    st.none()
    | st.booleans()
    | st.integers(-(10**400), 10**400)
    | st.floats(allow_nan=True, allow_infinity=True)
    | st.text(max_size=8),
    lambda inner: (
        st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=6), inner, max_size=3)
    ),
    max_leaves=6,
)


def spliced(text: str, splices: list[tuple[float, int, str]]) -> str:
    for where, cut, put in splices:
        k = int(where * len(text))
        text = text[:k] + put + text[k + cut :]
    return text


def swapped(data: Any, path: list[int], value: Any) -> Any:
    """``data`` with the value that ``path`` picks (child by child) replaced by ``value``."""
    out = copy.deepcopy(data)
    parent, key = None, None
    node = out
    for step in path:
        if not isinstance(node, dict | list) or not node:
            break
        children = list(node.items()) if isinstance(node, dict) else list(enumerate(node))
        key = children[step % len(children)][0]
        parent, node = node, node[key]
    if parent is None:
        return value
    parent[key] = value  # type: ignore[index]
    return out


def allowed(code: int, err: str) -> bool:
    return code in (0, 1, 2) and "Traceback" not in err


@pytest.fixture(scope="module")
def pddl() -> tuple[str, str]:
    domain = (DATA / "pddl" / "stick_tube_learned.pddl").read_text()
    problem = """(define (problem sticks) (:domain stick-tube)
      (:objects reward - box s1 s2 - stick tube1 - tube)
      (:init (empty gripper) (in reward tube1) (= (length tube1) 0.5) (= (width tube1) 0.1)
             (= (length s1) 0.3) (= (width s1) 0.04) (= (length s2) 0.7) (= (width s2) 0.05))
      (:goal (holding robot reward)))"""
    return domain, problem


@RUNS
@given(splices=SPLICES, which=st.booleans())
def test_mutated_pddl(pddl, splices, which, tmp_path_factory, capsys):
    folder = tmp_path_factory.mktemp("pddl")
    domain, problem = pddl
    if which:
        domain = spliced(domain, splices)
    else:
        problem = spliced(problem, splices)
    (folder / "d.pddl").write_text(domain)
    (folder / "p.pddl").write_text(problem)
    argv = ("plan", str(folder / "d.pddl"), str(folder / "p.pddl"), "--max-nodes", "2000")
    code, _, err = toolwise(*argv, capsys=capsys)
    assert allowed(code, err), err


def _mutate_json(
    data: Any, text_splices: list[tuple[float, int, str]] | None, path: list[int], value: Any
) -> str:
    if text_splices is not None:
        return spliced(json.dumps(data), text_splices)
    return json.dumps(swapped(data, path, value))


MUTATION = dict(
    text=st.none() | SPLICES,
    path=st.lists(st.integers(0, 50), min_size=1, max_size=4),
    value=JSON_VALUES,
)


@RUNS
@given(**MUTATION)
def test_mutated_traces(text, path, value, tmp_path_factory, capsys):
    trace = tmp_path_factory.mktemp("trace") / "t.json"
    demo = {
        **TRACE,
        "goal": ["holding(robot,reward)"],
        "states": [*TRACE["states"], {"t": 1.0, "atoms": ["holding(robot,stick1)"]}],
    }
    trace.write_text(_mutate_json(demo, text, path, value))
    code, _, err = toolwise("explain", str(trace), capsys=capsys)
    assert allowed(code, err), err


@RUNS
@given(**MUTATION)
def test_mutated_example_files(text, path, value, tmp_path_factory, capsys):
    train = tmp_path_factory.mktemp("examples") / "train.json"
    examples = {
        **EXAMPLES,
        "examples": [
            *EXAMPLES["examples"],
            {"id": "s2", "label": 0, "facts": [["long", "s2"], ["width", "s2", 0.1]]},
        ],
    }
    train.write_text(_mutate_json(examples, text, path, value))
    code, _, err = toolwise("induce", str(train), capsys=capsys)
    assert allowed(code, err), err


SCENE = {
    "name": "fuzz",
    "arena": 3.0,
    "robot": {"x": -1.0, "y": 0.0, "yaw": 0.0},
    "rooms": [{"name": "left", "bounds": [-3.0, 0.0, -3.0, 3.0]}],
    "objects": [
        {"name": "box1", "kind": "box", "x": 1.0, "y": 0.5, "length": 0.1, "width": 0.1,
         "height": 0.1},
        {"name": "stick1", "kind": "stick", "x": 1.0, "y": -0.5, "yaw": 0.3, "length": 0.8,
         "width": 0.03, "height": 0.03, "mass": 0.2},
    ],
}  # fmt: skip


def _toml(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float) and value != value:
        return "nan"
    if isinstance(value, float) and value in (float("inf"), float("-inf")):
        return "inf" if value > 0 else "-inf"
    if isinstance(value, int | float):
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, list):
        return "[" + ", ".join(_toml(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{json.dumps(k)} = {_toml(v)}" for k, v in value.items()) + "}"
    return '""'  # TOML has no null


@RUNS
@given(path=MUTATION["path"], value=MUTATION["value"])
def test_mutated_scene_specs(path, value, tmp_path_factory):
    from toolwise.world.sim import Simulator
    from toolwise.world.spec import load_scene

    spec = tmp_path_factory.mktemp("scene") / "s.toml"
    data = swapped(SCENE, path, value)
    if not isinstance(data, dict):
        data = {"objects": data}
    spec.write_text("\n".join(f"{json.dumps(k)} = {_toml(v)}" for k, v in data.items()))
    with contextlib.suppress(ToolwiseError):
        Simulator(load_scene(spec))


@pytest.fixture(scope="module")
def knowledge(kb) -> dict[str, Any]:  # noqa: F811
    return copy.deepcopy(kb.to_json())


from tests.agent.test_knowledge import kb  # noqa: E402, F401  (a fixture)


@RUNS
@given(**MUTATION)
def test_mutated_knowledge_files(knowledge, text, path, value, tmp_path_factory):
    from toolwise.agent.knowledge import KnowledgeBase, check_file

    target = tmp_path_factory.mktemp("knowledge") / "k.json"
    target.write_text(_mutate_json(knowledge, text, path, value))
    for load in (KnowledgeBase.load, check_file):
        with contextlib.suppress(ToolwiseError):
            load(target)


def test_the_mutations_reach_the_files(pddl):
    """The mutators change what they are given (else the tests above would test nothing)."""
    assert spliced("abc", [(0.5, 1, "X")]) == "aXc"
    assert swapped({"a": [1, 2]}, [0, 1], "Z") == {"a": [1, "Z"]}
    assert Path(DATA / "pddl" / "stick_tube_learned.pddl").is_file()
