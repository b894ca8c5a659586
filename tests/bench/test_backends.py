"""Where runs go: the process pool and Ray give the same results in the same order."""

import importlib.util

import pytest

from tests.test_cli import toolwise
from toolwise.bench.backends import Where, check_backend, run_jobs
from toolwise.core.errors import InputError

needs_ray = pytest.mark.skipif(
    importlib.util.find_spec("ray") is None, reason="Ray is not installed (toolwise[ray])"
)


def slow_square(k: int, wait: float) -> int:
    import time

    time.sleep(wait)  # the later jobs finish first
    return k * k


def refuse(k: int) -> int:
    raise InputError(f"job {k} refused")


JOBS = [(k, 0.05 * (3 - k)) for k in range(4)]


@pytest.mark.parametrize("backend", ["process", pytest.param("ray", marks=needs_ray)])
def test_results_come_back_in_the_order_of_the_jobs(backend):
    arrived = []
    results = run_jobs(slow_square, JOBS, Where(2, backend), done=arrived.append)
    assert results == [0, 1, 4, 9]
    assert sorted(arrived) == results


@pytest.mark.parametrize("backend", ["process", pytest.param("ray", marks=needs_ray)])
def test_a_run_that_fails_raises_what_it_raised(backend):
    with pytest.raises(InputError, match="job 0 refused"):
        run_jobs(refuse, [(0,)], Where(1, backend))


def test_a_backend_is_checked_before_any_work():
    with pytest.raises(InputError, match="unknown backend 'dask'"):
        check_backend("dask")
    with pytest.raises(InputError, match="--address names a Ray cluster"):
        run_jobs(slow_square, JOBS, Where(address="auto"))


def test_the_commands_refuse_a_bad_backend_in_one_line(tmp_path):
    done = toolwise("evaluate", "stick-tube", "--knowledge", "k.json", "--backend", "dask")
    assert done.returncode == 2 and done.stderr.count("\n") == 1
    assert "unknown backend 'dask'" in done.stderr
    done = toolwise("bench", "plan", "--backend", "process", "--address", "auto")
    assert done.returncode == 2 and "--backend is for the sweeps" in done.stderr
