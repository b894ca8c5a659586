"""Where independent runs go: a local process pool, or Ray for a cluster.

``evaluate`` and the sweeps of ``bench`` hand their runs here as a function
and its argument tuples. Every run is independent and seeded by its
arguments, so the backend changes where a run happens, never what it gives:
the results come back in the order of the jobs.

- ``process`` (the default): a :class:`ProcessPoolExecutor` of ``workers``
  processes on this machine.
- ``ray``: each run is a Ray task (``pip install 'toolwise[ray]'``). With no
  ``address`` a local Ray is started with ``workers`` CPUs and shut down
  afterwards; with one (``auto``, or ``ray://HEAD:10001``) the runs go to that
  cluster, whose nodes must have toolwise installed.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from toolwise.core.errors import InputError

BACKENDS = ("process", "ray")
RAY_MISSING = "the ray backend needs Ray: pip install 'toolwise[ray]'"


@dataclass(frozen=True)
class Where:
    """Where runs go: ``workers`` processes, or Ray (at ``address``, or a local one)."""

    workers: int = 2
    backend: str = "process"
    address: str | None = None


LOCAL = Where()


def check_backend(name: str) -> str:
    """Return ``name`` if it is a backend that can run here, else say why not."""
    import importlib.util

    if name not in BACKENDS:
        raise InputError(f"unknown backend {name!r} (known: {', '.join(BACKENDS)})")
    if name == "ray" and importlib.util.find_spec("ray") is None:
        raise InputError(RAY_MISSING)
    return name


def run_jobs(
    function: Callable[..., Any],
    jobs: Sequence[tuple[Any, ...]],
    where: Where = LOCAL,
    done: Callable[[Any], None] = lambda _: None,
) -> list[Any]:
    """Call ``function(*job)`` for every job, ``where`` says; return the results in
    the jobs' order.

    ``done`` is called with each result as it arrives (for a progress bar).
    ``function`` must be importable by name (a module's top-level function).
    """
    check_backend(where.backend)
    if where.address is not None and where.backend != "ray":
        raise InputError("--address names a Ray cluster: use it with --backend ray")
    if where.backend == "ray":
        return _on_ray(function, jobs, where.workers, where.address, done)
    from concurrent.futures import ProcessPoolExecutor, as_completed

    results: list[Any] = [None] * len(jobs)
    with ProcessPoolExecutor(max_workers=where.workers) as pool:
        futures = {pool.submit(function, *job): k for k, job in enumerate(jobs)}
        for future in as_completed(futures):
            results[futures[future]] = future.result()
            done(results[futures[future]])
    return results


def _on_ray(
    function: Callable[..., Any],
    jobs: Sequence[tuple[Any, ...]],
    workers: int,
    address: str | None,
    done: Callable[[Any], None],
) -> list[Any]:
    try:
        import ray
    except ImportError:
        raise InputError(RAY_MISSING) from None
    started = not ray.is_initialized()
    if started:
        options: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False}
        if address is None:
            options["num_cpus"] = workers
        try:
            ray.init(address=address, **options)
        except (ConnectionError, ValueError, RuntimeError) as exc:
            raise InputError(f"cannot reach a Ray cluster at {address!r}: {exc}") from None
    try:
        task = ray.remote(num_cpus=1)(function)
        refs = [task.remote(*job) for job in jobs]
        index = {ref: k for k, ref in enumerate(refs)}
        results: list[Any] = [None] * len(jobs)
        pending = list(refs)
        while pending:
            ready, pending = ray.wait(pending, num_returns=1)
            try:
                results[index[ready[0]]] = ray.get(ready[0])
            except ray.exceptions.RayTaskError as exc:
                # Raise what the run raised, as the process pool does.
                raise exc.cause from None
            done(results[index[ready[0]]])
        return results
    finally:
        if started:
            ray.shutdown()
