"""One way to map a function over the cases of a sweep: in local processes by default, on a Dask cluster when the
runner has one.

    from aselib.pipeline.sweep import map_cases
    margins = map_cases(flutter_margin, speeds)          # a list, in the order of `speeds`

The result does not depend on where the cases ran: each case is computed by the same function from the case alone
(a random case carries its own seed), with one BLAS/OpenMP thread per process, and the results come back in case
order. Where they run:

* the runner started with ``--scheduler ADDRESS`` passes the address to the kernel (``ASELIB_DASK_SCHEDULER``):
  the cases become tasks on that Dask cluster (``client=`` takes a ``distributed.Client`` explicitly);
* otherwise local worker processes, as many as the runner gives each notebook (``ASELIB_SWEEP_WORKERS``: the cores
  left to one notebook when N notebooks run at once) or, outside the runner, the machine's cores; with one
  worker (or one case) the cases run in this process, in order.

A notebook with several sweeps keeps one set of processes for all of them with :class:`WorkerPool`
(``pool = WorkerPool()``, then ``pool.map(func, cases)`` wherever ``map_cases`` would go): a spawned worker's start
(imports, compiled kernels loaded) is paid once instead of once per sweep.

The function and cases are sent with cloudpickle, so a function defined in a notebook cell works too. Files a case
reads in a worker process are added to the notebook's read record (aselib.pipeline.freshness), so that the
runner's freshness key covers them.
"""
from __future__ import annotations

import functools
import os
from collections.abc import Callable, Iterable

from aselib.pipeline.freshness import install_recorder, recorder

SCHEDULER_ENV = "ASELIB_DASK_SCHEDULER"
WORKERS_ENV = "ASELIB_SWEEP_WORKERS"
# BLAS/OpenMP/numba, and rayon's pool: Clarabel starts one rayon thread per core on its first solve without it
# (measured idle on a 30-state LMI: the same CPU time either way; limited like the others all the same)
THREAD_VARIABLES = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS",
                    "VECLIB_MAXIMUM_THREADS", "RAYON_NUM_THREADS")


class SweepError(RuntimeError):
    """A case of a sweep failed; the message names the case (its index and value)."""


def local_workers() -> int:
    """How many local processes a sweep may use: the runner's share for this notebook, else the cores.

    Returns
    -------
    int
        The number of processes, at least 1: the runner's ``ASELIB_SWEEP_WORKERS`` share when set, else the CPU count.

    Raises
    ------
    SweepError
        If that environment variable is set but is not a whole number.
    """
    text = os.environ.get(WORKERS_ENV)
    if text:
        try:
            return max(1, int(text))
        except ValueError:
            raise SweepError(f"{WORKERS_ENV}={text!r} is not a whole number") from None
    return max(1, os.cpu_count() or 1)


def _brief(case, limit: int = 200) -> str:
    """A case as an error message names it: its repr, cut to `limit` characters (a case may hold whole arrays)."""
    text = repr(case)
    return text if len(text) <= limit else text[:limit - 5] + " ...)"


def _worker_start(record_root: str | None) -> None:
    # One BLAS/OpenMP thread per worker process (set before the case function imports numpy).
    for name in THREAD_VARIABLES:
        os.environ[name] = "1"
    if record_root:
        install_recorder(record_root)
    _die_with_parent()


def _die_with_parent(poll_seconds: float = 0.5) -> None:
    """Exit this worker process when the process that started it (a notebook's kernel) is gone.

    A pool's worker busy in a long case never reads its queue, so it would run on as an orphan after its kernel was
    killed (a stopped runner, a Dask task's stop): a daemon thread watches the parent's process id instead."""
    import threading
    import time

    parent = os.getppid()

    def watch() -> None:
        while True:
            time.sleep(poll_seconds)
            if os.getppid() != parent:
                os._exit(1)

    threading.Thread(target=watch, daemon=True, name="aselib-parent-watch").start()


def _run_case(payload: bytes, case_payload: bytes, record_root: str | None):
    """In a worker: (result, what the worker read so far, the warnings the case raised)."""
    import warnings

    import cloudpickle

    if record_root:
        install_recorder(record_root)
    func = cloudpickle.loads(payload)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = func(cloudpickle.loads(case_payload))
    # A worker's stderr is the runner's terminal, not the notebook: its warnings go back with the result and are
    # issued again in the calling process, where they land in the notebook's cell output as in a plain loop.
    raised = [(str(w.message), w.category if _importable(w.category) else UserWarning, w.filename, w.lineno)
              for w in caught]
    rec = recorder() if record_root else None
    return cloudpickle.dumps(result), (rec.snapshot() if rec is not None else None), raised


def _importable(category: type) -> bool:
    """Whether a warning class can be sent back by reference (a class defined in a notebook cell cannot)."""
    import importlib

    try:
        return getattr(importlib.import_module(category.__module__), category.__qualname__) is category
    except (ImportError, AttributeError):
        return False


# Warnings forwarded from workers are issued through this registry, so each (text, class, line) is shown once,
# as Python's default filter does for a warning raised in a loop in this process.
_FORWARDED: dict = {}


def _reissue(raised) -> None:
    import warnings

    for message, category, filename, lineno in raised:
        warnings.warn_explicit(message, category, filename, lineno, registry=_FORWARDED)


@functools.lru_cache(maxsize=None)
def _dask_client(address: str):
    from distributed import Client

    return Client(address, set_as_default=False)


class WorkerPool:
    """Local worker processes kept for all the sweeps of one notebook: :meth:`map` is :func:`map_cases`, but the
    processes start once, at the first sweep that needs them, instead of once per sweep (a spawned worker imports
    the libraries and loads the compiled kernels anew: some seconds of CPU each). Each case is computed by the same
    function from the case alone, so the results do not depend on which process, or which sweep's, computed them.
    On a Dask cluster (``client=`` or the runner's scheduler) the pool stays unused and the cases go there.

    Parameters
    ----------
    workers : int, optional
        Processes (default: :func:`local_workers`); with one, every sweep runs in this process.

    Raises
    ------
    SweepError
        If `workers` is below 1.
    """

    def __init__(self, workers: int | None = None):
        self.workers = local_workers() if workers is None else int(workers)
        if self.workers < 1:
            raise SweepError(f"workers must be >= 1, got {workers}")
        self._executor = None
        self._record_root: str | None = None
        self.starts = 0                       # how many times the processes were started (one unless closed)

    def map(self, func: Callable, cases: Iterable, *, client=None) -> list:
        """:func:`map_cases` on this pool's processes.

        Parameters
        ----------
        func : callable
            Takes one case, returns its result (both picklable by cloudpickle).
        cases : iterable
            The cases.
        client : distributed.Client, optional
            Run on this Dask client instead (as :func:`map_cases`).

        Returns
        -------
        list
            ``func(case)`` for each case, in case order.
        """
        return map_cases(func, cases, client=client, pool=self)

    def _executor_for(self, record_root: str | None):
        """The running executor, started now if needed (anew if the read record's folder changed or a worker died,
        which breaks a process pool for good)."""
        if self._executor is not None and (record_root != self._record_root or getattr(self._executor, "_broken",
                                                                                        False)):
            self.close()
        if self._executor is None:
            import concurrent.futures as cf
            import multiprocessing

            # spawn: a kernel has threads (zmq, numba), and forking a threaded process is unsafe.
            self._executor = cf.ProcessPoolExecutor(max_workers=self.workers,
                                                    mp_context=multiprocessing.get_context("spawn"),
                                                    initializer=_worker_start, initargs=(record_root,))
            self._record_root = record_root
            self.starts += 1
        return self._executor

    def close(self) -> None:
        """Stop the processes (a later sweep starts them again)."""
        if self._executor is not None:
            self._executor.shutdown(wait=True, cancel_futures=True)
            self._executor = None

    def __enter__(self) -> "WorkerPool":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def map_cases(func: Callable, cases: Iterable, *, workers: int | None = None, client=None,
              pool: WorkerPool | None = None) -> list:
    """`[func(case) for case in cases]`, computed in parallel; the results in case order.

    Parameters
    ----------
    func : callable
        Takes one case, returns its result (both picklable by cloudpickle).
    cases : iterable
        The cases (numbers, tuples, dicts, dataclasses).
    workers : int, optional
        Local processes (default: :func:`local_workers`); ignored on a Dask client.
    client : distributed.Client, optional
        Run on this Dask client; default: the runner's scheduler (``ASELIB_DASK_SCHEDULER``) if set, else local.
    pool : WorkerPool, optional
        Run locally on this pool's processes (kept between sweeps; its size replaces `workers`); default a pool
        started for this call alone.

    Returns
    -------
    list
        ``func(case)`` for each case, in the order of `cases` (empty for no cases).

    Raises
    ------
    SweepError
        When a case raises; the message names the first failing case in case order, the cause is chained.
    """
    import cloudpickle

    cases = list(cases)
    if not cases:
        return []
    rec = recorder()
    record_root = str(rec.root) if rec is not None else None
    address = os.environ.get(SCHEDULER_ENV)
    if client is None and address:
        client = _dask_client(address)
    payload = cloudpickle.dumps(func)
    case_payloads = [cloudpickle.dumps(case) for case in cases]
    if client is not None:
        tag = os.urandom(6).hex()
        futures = client.map(_run_case, [payload] * len(cases), case_payloads, [record_root] * len(cases),
                             pure=False, key=[f"sweep-case-{index}-{tag}" for index in range(len(cases))])
        outcomes = []
        for index, future in enumerate(futures):
            try:
                outcomes.append(future.result())
            except Exception as exc:
                client.cancel(futures)
                raise SweepError(f"case {index} ({_brief(cases[index])}) failed on the Dask cluster: "
                                 f"{type(exc).__name__}: {exc}") from exc
    else:
        if pool is not None:
            workers = pool.workers
        workers = local_workers() if workers is None else int(workers)
        if workers < 1:
            raise SweepError(f"workers must be >= 1, got {workers}")
        if workers == 1 or len(cases) == 1:
            results = []
            for index, case in enumerate(cases):
                try:
                    results.append(func(case))
                except Exception as exc:
                    raise SweepError(f"case {index} ({_brief(case)}) failed: {type(exc).__name__}: {exc}") from exc
            return results
        own = WorkerPool(min(workers, len(cases))) if pool is None else None
        executor = (pool if own is None else own)._executor_for(record_root)
        outcomes = []
        try:
            futures = [executor.submit(_run_case, payload, c, record_root) for c in case_payloads]
            for index, future in enumerate(futures):
                try:
                    outcomes.append(future.result())
                except Exception as exc:
                    for other in futures:
                        other.cancel()
                    raise SweepError(f"case {index} ({_brief(cases[index])}) failed: {type(exc).__name__}: {exc}") \
                        from exc
        finally:
            if own is not None:
                own.close()
    results = []
    for data, reads, raised in outcomes:
        results.append(cloudpickle.loads(data))
        _reissue(raised)
        if reads and rec is not None:
            rec.merge(reads)
    return results
