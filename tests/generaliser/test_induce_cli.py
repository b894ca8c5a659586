"""``toolwise induce``: the public example format in, clauses and predictions out."""

import json

import pytest

from tests.test_cli import toolwise
from toolwise.problems.concepts import make_examples


@pytest.fixture()
def files(tmp_path):
    train = tmp_path / "train.json"
    test = tmp_path / "test.json"
    train.write_text(json.dumps(make_examples("stick-tube", 32, seed=1).to_json()))
    held = make_examples("stick-tube", 50, seed=2, prefix="t", balanced=False).to_json()
    for e in held["examples"]:
        del e["label"]  # test files need no labels
    test.write_text(json.dumps(held))
    return train, test


def test_induce_prints_the_clause(files):
    train, _ = files
    done = toolwise("induce", str(train))
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[0] == (
        "useful(E) :- stick(E,S), tube(E,T), length(S,Ls), length(T,Lt), Ls > Lt, "
        "width(S,Ws), width(T,Wt), Ws < Wt."
    )


def test_induce_json_predicts_every_test_example(files):
    train, test = files
    done = toolwise("induce", str(train), "--test", str(test), "--json")
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    assert set(out) >= {"clauses", "train_accuracy", "time_s", "predictions"}
    assert len(out["predictions"]) == 50 and set(out["predictions"].values()) <= {0, 1}
    assert out["train_accuracy"] == 1.0 and "test_accuracy" not in out


@pytest.mark.parametrize(
    "text, message",
    [
        ("{", "not JSON"),
        ('{"examples": [{"id": "a", "facts": []}]}', "no label"),
        (
            '{"examples": [{"id": "a", "label": 1, "facts": [["p", "a", 1]]},'
            '{"id": "b", "label": 0, "facts": [["p", "b"]]}]}',
            "arguments",
        ),
        ('{"examples": [{"id": "a", "label": 1, "facts": [["p", "a", 1]]}]}', "no negative"),
    ],
)
def test_bad_files_exit_2_in_one_line(tmp_path, text, message):
    bad = tmp_path / "bad.json"
    bad.write_text(text)
    done = toolwise("induce", str(bad))
    assert done.returncode == 2
    assert message in done.stderr and len(done.stderr.strip().splitlines()) == 1
