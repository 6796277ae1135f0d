"""``compare.py jobs=N``: the method x seed runs scheduled through joblib (thesis 6.5's comparison, in parallel).

``backend=loky`` (the default) runs them in joblib's worker processes on this
machine; ``backend=ray`` through Ray's joblib backend (``ray.util.joblib``) on
the Ray cluster ``RAY_ADDRESS`` names (or a local one).  Each worker composes the
task once, runs with one torch thread, and inherits one BLAS / OpenMP thread
(``one_thread_each``; joblib keeps those variables when they are set).  Every run
draws only from its own seeded generators, so its numbers are the same whatever
the scheduling (a test compares ``jobs=2`` with ``jobs=1`` row by row).
"""

from __future__ import annotations

import contextlib
import functools
import os
from collections.abc import Callable, Iterator

from torchgrow.baselines import METHODS, BaselineResult, Task, load_task

THREAD_VARIABLES = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")
BACKENDS = ("loky", "ray")
"""The joblib backends ``compare.py backend=`` takes."""


@contextlib.contextmanager
def one_thread_each() -> Iterator[None]:
    """Workers started inside inherit one BLAS / OpenMP thread each (numpy reads these when it loads)."""
    saved = {k: os.environ.get(k) for k in THREAD_VARIABLES}
    os.environ.update({k: "1" for k in THREAD_VARIABLES})
    try:
        yield
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


@functools.lru_cache(maxsize=4)
def _task(name: str, overrides: tuple[str, ...]) -> Task:
    """The task composed once per worker process, with one torch thread there."""
    import torch

    torch.set_num_threads(1)
    return load_task(name, overrides=list(overrides))


def run_one(index: int, name: str, overrides: tuple[str, ...], method: str, seed: int, budget: int) -> tuple:
    """Run ``index``: one method on one seed in a worker; ``(index, result)``."""
    return index, METHODS[method](_task(name, overrides), seed=seed, budget=budget)


def run_parallel(
    name: str,
    overrides: tuple[str, ...],
    runs: list[tuple[str, int]],
    budget: int,
    *,
    jobs: int,
    backend: str = "loky",
    done: Callable[[BaselineResult], None] = lambda r: None,
) -> list[BaselineResult]:
    """Every ``(method, seed)`` of ``runs``, ``jobs`` at a time; results in order.

    ``done`` sees each result as its run ends (loky), or all once the last has (Ray's backend).
    """
    from joblib import Parallel, delayed, parallel_config

    if backend == "ray":
        from ray.util.joblib import register_ray

        register_ray()
    results: dict[int, BaselineResult] = {}
    order = "generator_unordered" if backend == "loky" else "list"  # Ray's backend returns no generator
    with one_thread_each(), parallel_config(backend=backend, n_jobs=min(jobs, len(runs))):
        calls = (delayed(run_one)(i, name, overrides, m, s, budget) for i, (m, s) in enumerate(runs))
        for index, result in Parallel(return_as=order)(calls):
            results[index] = result
            done(result)
    return [results[i] for i in range(len(runs))]
