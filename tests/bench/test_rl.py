"""`toolwise bench rl`: PPO beside toolwise, on the same held-out instances."""

import importlib.util

import pytest

from tests.agent.test_knowledge import kb  # noqa: F401  (a fixture)
from tests.test_cli import toolwise
from toolwise.bench import rl
from toolwise.bench.backends import Where
from toolwise.core.errors import InputError

needs_sb3 = pytest.mark.skipif(
    importlib.util.find_spec("stable_baselines3") is None,
    reason="stable-baselines3 is not installed (toolwise[rl])",
)


def test_without_the_extra_it_says_what_to_install(monkeypatch):
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None)
    with pytest.raises(InputError, match=r"pip install 'toolwise\[rl\]'"):
        rl.run_benchmark(steps=8)


def test_its_flags_are_checked_before_any_work():
    done = toolwise("bench", "ilp", "--steps", "10")
    assert done.returncode == 2 and "--steps is PPO's training budget" in done.stderr
    done = toolwise("bench", "rl", "--steps", "0")
    assert done.returncode == 2 and done.stderr.count("\n") == 1


@needs_sb3
@pytest.mark.slow
def test_it_reports_ppo_beside_toolwise_on_the_same_instances(kb, tmp_path):  # noqa: F811
    path = tmp_path / "knowledge.json"
    kb.save(path)
    report = rl.run_benchmark(steps=64, instances=2, knowledge=path, where=Where(1))
    ppo = report["ppo"]
    assert ppo["training_steps"] == 64 and ppo["training_sim_time_s"] >= 64 * 0.5
    assert [r["instance"] for r in report["runs"]] == [0, 1]
    assert sum(report["grades"].values()) == 2
    assert report["toolwise"]["experiments"] is None  # it was given its knowledge
    assert "PPO" in rl.render_table(report)
