"""``toolwise bench designed``: experiments to a held-out accuracy, by strategy."""

from toolwise.bench import designed


def fake_learn(seed, strategy):
    curves = {
        "designed": [0.6, 0.9, 0.97],
        "informative": [0.6, 0.7, 0.8, 0.96],
        "random": [0.5, 0.6, 0.7, 0.8, 0.9, 0.9],
    }
    return designed.learned_row(seed, strategy, curves[strategy], [])


class Shown:
    def __init__(self, success):
        self.outcome = type("Outcome", (), {"success": success})()


def test_the_summary_counts_experiments_to_the_target_and_the_ratio_to_random(monkeypatch):
    import concurrent.futures

    import toolwise.problems.demonstration as demonstration

    monkeypatch.setattr(demonstration, "demonstrate", lambda p, s: Shown(s != 1))
    monkeypatch.setattr(designed, "learn_one", fake_learn)
    # The fakes live in this process: run the jobs on threads.
    monkeypatch.setattr(
        concurrent.futures, "ProcessPoolExecutor", concurrent.futures.ThreadPoolExecutor
    )
    report = designed.run_benchmark(seeds=2)
    assert report["seeds"] == [0, 2]  # the rival did not demonstrate on 1
    s = report["strategies"]
    assert s["designed"]["mean_experiments_to_target"] == 3
    assert s["informative"]["mean_experiments_to_target"] == 4
    # random never reached it: counted as the budget plus one
    assert s["random"]["mean_experiments_to_target"] == designed.BUDGET + 1
    assert report["peer"]["experiments_ratio"] == 3 / (designed.BUDGET + 1)
    assert report["target"]["met"]
    ratio = f"designed/random experiments: {3 / (designed.BUDGET + 1):.2f}"
    assert ratio in designed.render_table(report)
