"""Where the study's cases run: ``concurrent.futures``-style executors.

``open_executor(engine, workers=None, scheduler=None)`` is a context manager
yielding an object with the :class:`concurrent.futures.Executor` interface
(``submit(fn, *args) -> Future``; the futures work with
:func:`concurrent.futures.as_completed`):

=========== ==================================================================
engine      executor
=========== ==================================================================
``process`` (default) a local :class:`~concurrent.futures.ProcessPoolExecutor`
            of ``workers`` processes (default: the CPU count), started with
            the ``spawn`` method so every worker imports NumPy afresh with
            ``OPENBLAS_NUM_THREADS=1`` (and the OpenMP/MKL equivalents) in its
            environment: a worker is one core.
``serial``  :class:`SerialExecutor`: runs each case when it is submitted, in
            this process (debugging, profiling, tiny studies).
``dask``    a Dask ``distributed`` cluster through
            ``Client.get_executor()``: the existing cluster at ``scheduler``
            (``tcp://host:8786``; start its workers with
            ``OPENBLAS_NUM_THREADS=1``), or without an address a
            ``LocalCluster`` of ``workers`` single-threaded worker processes
            started here.  Needs ``pip install 'dask[distributed]'``
            (the ``dask`` extra of discon_py).
``mpi``     :class:`mpi4py.futures.MPIPoolExecutor` for HPC; run the study
            under MPI, e.g.
            ``mpiexec -n 17 python -m mpi4py.futures -m discon_py.cli study ...``
            (one manager, 16 workers).  Needs ``pip install mpi4py`` and an
            MPI library (the ``mpi`` extra).
=========== ==================================================================

Results do not depend on the engine: a case is a pure function of
(parameters, controller, wind speed, seed, duration, time step) with no
shared state, the wind is generated from its own seeded generator in the
worker, and the study puts results back in case order, not completion
order — the tests check serial, process and local-Dask runs for bit-identical
metrics.
"""
from __future__ import annotations

import concurrent.futures as cf
import contextlib
import multiprocessing
import os
from typing import Callable, Iterator

ENGINES = ("process", "serial", "dask", "mpi")

#: set in every worker's environment before it imports NumPy
THREAD_ENVIRONMENT = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1",
                      "NUMBA_NUM_THREADS": "1"}


class EngineError(RuntimeError):
    """An engine cannot be used (missing optional package, bad option)."""


class SerialExecutor(cf.Executor):
    """Runs every submitted call immediately in this process and returns a completed Future."""

    def __init__(self):
        self._shutdown = False

    def submit(self, fn: Callable, /, *args, **kwargs) -> cf.Future:
        if self._shutdown:
            raise RuntimeError("cannot submit after shutdown")
        future: cf.Future = cf.Future()
        try:
            future.set_result(fn(*args, **kwargs))
        except BaseException as e:  # noqa: BLE001 - delivered through the future like a pool would
            future.set_exception(e)
        return future

    def shutdown(self, wait: bool = True, *, cancel_futures: bool = False) -> None:
        self._shutdown = True


def default_workers() -> int:
    """Cores this process may use (``sched_getaffinity``), at least 1."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


@contextlib.contextmanager
def _worker_environment() -> Iterator[None]:
    """Put :data:`THREAD_ENVIRONMENT` into os.environ while workers are started (they inherit it)."""
    saved = {k: os.environ.get(k) for k in THREAD_ENVIRONMENT}
    os.environ.update(THREAD_ENVIRONMENT)
    try:
        yield
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def _check_workers(workers) -> int | None:
    if workers is None:
        return None
    workers = int(workers)
    if workers < 1:
        raise EngineError(f"--workers must be >= 1, found {workers}")
    return workers


@contextlib.contextmanager
def open_executor(engine: str = "process", workers: int | None = None,
                  scheduler: str | None = None) -> Iterator[cf.Executor]:
    """The executor of ``engine`` (see the module docstring), shut down on exit."""
    workers = _check_workers(workers)
    if engine not in ENGINES:
        raise EngineError(f"unknown engine {engine!r}; choose one of {', '.join(ENGINES)}")
    if scheduler is not None and engine != "dask":
        raise EngineError(f"--scheduler is a Dask scheduler address; it needs --engine dask, not {engine!r}")
    if engine == "serial":
        ex = SerialExecutor()
        try:
            yield ex
        finally:
            ex.shutdown()
        return
    if engine == "process":
        with _worker_environment():
            ex = cf.ProcessPoolExecutor(max_workers=workers or default_workers(),
                                        mp_context=multiprocessing.get_context("spawn"))
            # start the workers now, inside the environment
            for f in [ex.submit(os.getpid) for _ in range(workers or default_workers())]:
                f.result()
        try:
            yield ex
        finally:
            ex.shutdown(wait=True, cancel_futures=True)
        return
    if engine == "dask":
        try:
            from distributed import Client, LocalCluster
        except ImportError:
            raise EngineError("--engine dask needs Dask's distributed scheduler: "
                              "pip install 'dask[distributed]' (or discon_py[dask])") from None
        cluster = None
        if scheduler:
            client = Client(scheduler)
        else:
            with _worker_environment():
                cluster = LocalCluster(n_workers=workers or default_workers(), threads_per_worker=1,
                                       processes=True, dashboard_address=None)
                client = Client(cluster)
        try:
            yield client.get_executor()
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
        return
    # mpi
    try:
        from mpi4py.futures import MPIPoolExecutor
    except ImportError:
        raise EngineError("--engine mpi needs mpi4py and an MPI library: pip install mpi4py (or discon_py[mpi]); "
                          "then run under MPI, e.g. mpiexec -n 17 python -m mpi4py.futures -m discon_py.cli "
                          "study PARAMS.yaml -o DIR --engine mpi") from None
    with _worker_environment():
        ex = MPIPoolExecutor(max_workers=workers)
    try:
        yield ex
    finally:
        ex.shutdown(wait=True)


def describe(engine: str, workers: int | None, scheduler: str | None) -> str:
    """One line for the report: which engine ran the cases."""
    if engine == "serial":
        return "serial (this process)"
    if engine == "process":
        return f"local process pool, {workers or default_workers()} workers (spawn, OPENBLAS_NUM_THREADS=1)"
    if engine == "dask":
        return (f"Dask cluster at {scheduler}" if scheduler else
                f"local Dask cluster, {workers or default_workers()} single-threaded worker processes")
    return f"MPI pool (mpi4py.futures){'' if workers is None else f', {workers} workers'}"
