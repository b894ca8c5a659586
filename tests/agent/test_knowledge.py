"""The knowledge base: versioned, atomic, validated, incremental."""

import json

import pytest

from tests.generaliser.test_model import STICK_BEHAVIOUR
from toolwise.agent.knowledge import Concept, KnowledgeBase, LearnedAction
from toolwise.core.errors import KnowledgeError
from toolwise.core.usage import ToolUse
from toolwise.core.values import replace
from toolwise.generaliser.ilp import learn
from toolwise.generaliser.model import learned_actions
from toolwise.problems import apriori_domain
from toolwise.problems.concepts import make_examples


@pytest.fixture(scope="module")
def kb():
    examples = make_examples("stick-tube", 32, seed=1)
    theory = learn(examples)
    (model,) = learned_actions("stick_out_of_tube", STICK_BEHAVIOUR, theory)
    kb = KnowledgeBase({"stick-tube": apriori_domain("stick-tube")})
    clauses = tuple(str(c.clause) for c in theory.clauses)
    kb.add(
        LearnedAction(model, "stick-tube", "Stick", "Box", clauses),
        Concept(model.name, theory, examples),
    )
    return kb


def test_round_trip(tmp_path, kb):
    path = tmp_path / "k" / "knowledge.json"
    kb.save(path)
    again = KnowledgeBase.load(path)
    assert again.domain("stick-tube") == kb.domain("stick-tube")
    assert again.learned[0].tool_parameter == "Stick"
    assert str(again.concepts[0].theory) == str(kb.concepts[0].theory)
    assert len(again.concepts[0].examples.examples) == 32
    assert not list(path.parent.glob(".*"))  # the temporary file is gone


def test_learned_action_is_in_the_saved_domain(tmp_path, kb):
    path = tmp_path / "knowledge.json"
    kb.save(path)
    data = json.loads(path.read_text())
    assert "stick_out_of_tube" in data["domains"]["stick-tube"]
    assert "stick_out_of_tube" not in data["apriori"]["stick-tube"]


def test_a_second_problem_adds_to_the_same_knowledge(tmp_path, kb):
    kb.apriori.setdefault("ramp", apriori_domain("ramp"))
    path = tmp_path / "knowledge.json"
    kb.save(path)
    again = KnowledgeBase.load(path)
    assert again.problems == ["stick-tube", "ramp"]
    assert "stick_out_of_tube" not in {a.name for a in again.domain("ramp").actions}
    del kb.apriori["ramp"]


@pytest.mark.parametrize(
    "mutate, message",
    [
        (lambda d: d.update(format="other"), "not a toolwise knowledge file"),
        (lambda d: d.update(version=99), "version 99"),
        (lambda d: d.pop("apriori"), "no actions"),
        (lambda d: d["learned_actions"][0].update(name="nope"), "not in its domain"),
        (lambda d: d["learned_actions"][0].update(tool_parameter="X"), "no parameter"),
        (lambda d: d.update(concepts=[{"action": "a"}]), "do not check out"),
        (lambda d: d["domains"].update({"stick-tube": "(define"}), "do not check out"),
        (lambda d: d["learned_actions"][0].update(use="thrown"), "use 'thrown' is none of"),
    ],
)
def test_corrupt_or_foreign_files_are_clear_errors(tmp_path, kb, mutate, message):
    data = kb.to_json()
    mutate(data)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(data))
    with pytest.raises(KnowledgeError, match=message):
        KnowledgeBase.load(path)


def test_how_the_tool_is_used_is_kept_and_old_files_mean_held(tmp_path, kb):
    (action,) = kb.learned
    assert kb.to_json()["learned_actions"][0]["use"] == "held"
    moved = KnowledgeBase(kb.apriori, [replace(action, use=ToolUse.MOVED)], kb.concepts)
    moved.save(tmp_path / "k.json")
    assert KnowledgeBase.load(tmp_path / "k.json").learned[0].use is ToolUse.MOVED
    old = kb.to_json()
    del old["learned_actions"][0]["use"]  # written before there was another way
    (tmp_path / "old.json").write_text(json.dumps(old))
    assert KnowledgeBase.load(tmp_path / "old.json").learned[0].use is ToolUse.HELD


def test_not_json_and_missing_files(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("{")
    with pytest.raises(KnowledgeError, match="not JSON"):
        KnowledgeBase.load(bad)
    with pytest.raises(KnowledgeError, match="no such knowledge file"):
        KnowledgeBase.load(tmp_path / "none.json")


def test_carrying_primitives_survive_the_agents_knowledge_base(tmp_path, kb):
    from toolwise.agent.knowledge import KnowledgeBase
    from toolwise.manipulation.knowledge import load_carrying, save_carrying
    from toolwise.motion.carrying import CarryPrimitive
    from toolwise.motion.primitives import ROBOT_PRIMITIVES, Displacement
    from toolwise.world.objects import Kind, ObjectSpec

    path = tmp_path / "knowledge.json"
    kb.save(path)
    tray = ObjectSpec("tray1", Kind.TRAY, 0.0, 0.0, 0.4, 0.3, 0.05, rim=0.02)
    load = ObjectSpec("item1", Kind.BOX, 0.0, 0.0, 0.05, 0.05, 0.05)
    move = Displacement(0.14, 0.0, 0.0)
    carry = (CarryPrimitive(ROBOT_PRIMITIVES[1], move, Displacement(0.0, 0.0, 0.0), 2, 0.03),)
    save_carrying(path, tray, [load], carry)
    KnowledgeBase.load(path).save(path)  # the agent loads and saves it: nothing is lost
    assert load_carrying(path, tray, [load]) == carry
    assert load_carrying(path, tray, []) is None  # other loads, another entry
