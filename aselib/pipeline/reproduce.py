"""The runner: execute the notebooks headlessly and regenerate figures/, tables, results and REPRODUCTION.md.

    python -m aselib.pipeline.reproduce                 # every notebook whose inputs changed, then REPRODUCTION.md
    python -m aselib.pipeline.reproduce 06 07 -j 2      # two notebooks in two worker processes
    python -m aselib.pipeline.reproduce 06 -p lqr_weight_r 10.0   # an override: build/custom/06_...--lqr_weight_r=10.0/
    python -m aselib.pipeline.reproduce --force --out /tmp/regen  # everything, into another folder (comparison tests)
    python -m aselib.pipeline.reproduce --scheduler tcp://host:8786   # the notebooks as tasks on a Dask cluster

Each notebook runs in a fresh kernel in a worker process (local) or as a task on a Dask cluster; the driver only
schedules, reports progress and publishes. A notebook writes into a staging folder that replaces its folder
(`figures/NN_slug/`) only when it succeeded, so a failed or interrupted run keeps the last good outputs and leaves no
debris. Beside its outputs each folder holds `inputs.json`: every input the run read, with its digest
(aselib.pipeline.freshness); a notebook whose recorded inputs are all unchanged is not executed again unless --force
is given. Deciding that imports nothing heavy: a run with nothing to do takes about the interpreter's start-up.
"""
from __future__ import annotations

import argparse
import fcntl
import hashlib
import json
import os
import re
import shutil
import signal
import sys
import time
import uuid
from dataclasses import dataclass
from pathlib import Path

from aselib.pipeline.discovery import Notebook, NotebookError, bind_overrides, discover, select
from aselib.pipeline.freshness import REPO_ROOT, Digests, build_manifest, stale_reason, write_manifest

EXIT_FAILED, EXIT_USAGE, EXIT_INTERRUPTED = 1, 2, 130
PROGRESS_SECONDS = 12.0      # a progress line per running notebook at least this often (the issue asks <= 15 s)
POLL_SECONDS = 0.2
CACHE_DIR = REPO_ROOT / "build" / "cache"


@dataclass
class Outcome:
    """What happened to one notebook.

    Attributes
    ----------
    slug : str
        The notebook's slug.
    status : str
        ``"ran"``, ``"cached"`` (outputs current, not run), ``"failed"`` or ``"interrupted"``.
    seconds : float
        Execution time, s (0 when not run).
    message : str
        For a failure, what failed and where.
    folder : str
        The output folder's name (the slug, plus the overrides).
    """

    slug: str
    status: str  # ran | cached | failed | interrupted
    seconds: float = 0.0
    message: str = ""
    folder: str = ""


def run_record_path(executed_dir: Path, folder: str) -> Path:
    """Where the record of a run's end sits, beside its executed notebook `<folder>.ipynb`.

    Parameters
    ----------
    executed_dir : pathlib.Path
        Folder of the executed notebooks (build/executed).
    folder : str
        The run's output folder name.

    Returns
    -------
    pathlib.Path
        ``<executed_dir>/<folder>.run.json``.
    """
    return Path(executed_dir) / f"{folder}.run.json"


def write_run_record(executed_dir: Path, folder: str, *, status: str, output_dir: Path, message: str = "") -> Path:
    """Record how the executed notebook `<folder>.ipynb` ended: its status, the output folder and the time (the
    readers' edition, aselib.pipeline.book, marks a page failed or stale from it and that folder's inputs.json).

    Parameters
    ----------
    executed_dir : pathlib.Path
        Folder of the executed notebooks (created if needed).
    folder : str
        The run's output folder name.
    status : str
        The run's :class:`Outcome` status.
    output_dir : pathlib.Path
        Where its outputs were published.
    message : str, optional
        The failure message, if any.

    Returns
    -------
    pathlib.Path
        The record written.
    """
    record = {"status": status, "output_dir": str(output_dir), "message": message,
              "finished": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())}
    path = run_record_path(executed_dir, folder)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(record, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    return path


def override_folder(slug: str, overrides: dict) -> str:
    """The folder of a run: the slug, plus its overrides (`06_b747--r=10.0,mu=0.2`) so that two studies never
    overwrite each other. Long or unusual values are replaced by a digest (the manifest holds them exactly).

    Parameters
    ----------
    slug : str
        The notebook's slug.
    overrides : dict
        Its parameter overrides (empty for a default run).

    Returns
    -------
    str
        The folder name: `slug` alone without overrides.
    """
    if not overrides:
        return slug
    tag = ",".join(f"{name}={value!r}" if isinstance(value, str) else f"{name}={value}"
                   for name, value in sorted(overrides.items()))
    tag = tag.replace("'", "").replace('"', "").replace(" ", "")
    if len(tag) > 80 or not re.fullmatch(r"[A-Za-z0-9_.,=+\-\[\]()]+", tag):
        tag = "overrides-" + hashlib.sha256(json.dumps(overrides, sort_keys=True).encode()).hexdigest()[:12]
    return f"{slug}--{tag}"


class Timings:
    """Per-notebook timings of the last good run into one output folder on this machine (build/cache/, not
    committed): the order of the run (longest first) and the expected remaining time in progress lines.

    Parameters
    ----------
    root : pathlib.Path
        The output folder the timings belong to (its resolved path names the cache folder).
    """

    def __init__(self, root: Path):
        self.folder = CACHE_DIR / hashlib.sha256(str(Path(root).resolve()).encode()).hexdigest()[:16]

    def get(self, slug: str) -> dict:
        """The recorded timings of a notebook's last good run.

        Parameters
        ----------
        slug : str
            The run's folder name.

        Returns
        -------
        dict
            ``{"seconds": total, "cells": [per-cell seconds]}``; empty when none is recorded or it is unreadable.
        """
        try:
            return json.loads((self.folder / f"{slug}.json").read_text())
        except (OSError, ValueError):
            return {}

    def put(self, slug: str, seconds: float, cells: list[float]) -> None:
        """Record a good run's timings (rounded to 0.01 s).

        Parameters
        ----------
        slug : str
            The run's folder name.
        seconds : float
            Total time, s.
        cells : list of float
            Per-cell times, s.
        """
        self.folder.mkdir(parents=True, exist_ok=True)
        (self.folder / f"{slug}.json").write_text(json.dumps({"seconds": round(seconds, 2),
                                                              "cells": [round(c, 2) for c in cells]}) + "\n")


class OutputRoot:
    """A folder of notebook outputs (figures/ by default) with its staging area, trash and run lock.

    Parameters
    ----------
    path : pathlib.Path
        The output folder (its ``.staging``, ``.trash`` and ``.lock`` sit inside it).
    """

    def __init__(self, path: Path):
        self.path = Path(path)
        self.staging_dir = self.path / ".staging"
        self.trash_dir = self.path / ".trash"
        self._lock_file = None

    def lock(self) -> None:
        """One runner at a time per output folder; then anything left in staging or trash is debris.

        Raises
        ------
        NotebookError
            If another runner holds the lock.
        """
        self.path.mkdir(parents=True, exist_ok=True)
        self._lock_file = open(self.path / ".lock", "w")
        try:
            fcntl.flock(self._lock_file, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise NotebookError(f"another runner is writing to {self.path}") from None
        self.recover()

    def recover(self) -> None:
        """Undo a swap that a kill interrupted halfway; delete staging debris."""
        if self.trash_dir.is_dir():
            for old in self.trash_dir.iterdir():
                target = self.path / old.name.rsplit(".", 1)[0]
                if not target.exists():
                    old.rename(target)
                else:
                    shutil.rmtree(old)
            shutil.rmtree(self.trash_dir)
        if self.staging_dir.is_dir():
            shutil.rmtree(self.staging_dir)

    def new_staging(self, name: str) -> Path:
        """A fresh, uniquely named staging folder for one run of `name`.

        Parameters
        ----------
        name : str
            The run's folder name.

        Returns
        -------
        pathlib.Path
            The new, empty folder under ``.staging``.
        """
        path = self.staging_dir / f"{name}.{uuid.uuid4().hex[:8]}"
        path.mkdir(parents=True)
        return path

    def publish(self, name: str, staging: Path) -> None:
        """Replace `<root>/<name>` by the staging folder: two renames on one file system.

        Parameters
        ----------
        name : str
            The run's folder name under the root.
        staging : pathlib.Path
            The finished staging folder (moved, so it no longer exists afterwards).
        """
        target = self.path / name
        if target.exists():
            self.trash_dir.mkdir(exist_ok=True)
            old = self.trash_dir / f"{name}.{uuid.uuid4().hex[:8]}"
            target.rename(old)
            staging.rename(target)
            shutil.rmtree(old)
        else:
            staging.rename(target)

    def close(self) -> None:
        """Remove the staging area and an empty trash, and release the lock."""
        if self.staging_dir.is_dir():
            shutil.rmtree(self.staging_dir, ignore_errors=True)
        if self.trash_dir.is_dir() and not any(self.trash_dir.iterdir()):
            self.trash_dir.rmdir()
        if self._lock_file is not None:
            self._lock_file.close()


class Interrupted(Exception):
    """The run was stopped by SIGINT or SIGTERM."""


class StopFlag:
    """SIGINT and SIGTERM set a flag that the driver's loop reads; nothing can absorb it.

    The handlers are installed whatever the inherited disposition: a process started in the background by a
    non-interactive shell inherits SIGINT *ignored*, and Python then installs no KeyboardInterrupt handler, so a
    runner that relied on the default silently ran on after `kill -INT` (the lost Ctrl-C of the runner tests).
    """

    def __init__(self):
        self.signal: int | None = None
        self._previous = {}

    def install(self) -> "StopFlag":
        """Install the handlers of SIGINT and SIGTERM (remembering the previous ones for :meth:`restore`).

        Returns
        -------
        StopFlag
            This flag.
        """
        for signum in (signal.SIGINT, signal.SIGTERM):
            self._previous[signum] = signal.signal(signum, self._handle)
        return self

    def _handle(self, signum, frame) -> None:
        if self.signal is not None and signum == signal.SIGINT:
            raise KeyboardInterrupt   # a second Ctrl-C while cleaning up: stop at once
        self.signal = signum

    def check(self) -> None:
        """Raise if a stop signal arrived.

        Raises
        ------
        Interrupted
            Named after the signal received (``SIGINT`` or ``SIGTERM``).
        """
        if self.signal is not None:
            raise Interrupted(signal.Signals(self.signal).name)

    def restore(self) -> None:
        """Put back the signal handlers that :meth:`install` replaced."""
        for signum, handler in self._previous.items():
            signal.signal(signum, handler)


# -- worker processes ----------------------------------------------------------------------------------------
_PROGRESS = None


def _worker_init(queue) -> None:
    # Workers leave SIGINT and SIGTERM to the driver, which kills them (their kernels die with them).
    global _PROGRESS
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _PROGRESS = queue


def _worker_task(slug: str, *args, **kwargs):
    from aselib.pipeline.execute import execute_notebook

    def progress(kind: str, **info) -> None:
        if _PROGRESS is not None:
            _PROGRESS.put((slug, kind, time.time(), info))

    progress("start")
    return execute_notebook(*args, progress=progress, **kwargs)


def _dask_task(slug: str, *args, stop_event: str, **kwargs):
    """A notebook as a Dask task: leaves the worker's thread pool (its sweep's cases may need that thread), stops
    its kernel when the driver sets the Dask event `stop_event`, and returns its outputs zipped (the worker may
    not share the target folder)."""
    from distributed import Event, get_client, secede

    from aselib.pipeline.execute import execute_notebook

    secede()
    event = Event(stop_event, client=get_client())
    return execute_notebook(*args, should_stop=event.is_set, **kwargs)


class LocalBackend:
    """N spawned worker processes; the driver never runs a kernel client itself.

    Parameters
    ----------
    workers : int
        Number of worker processes (spawned; each runs one notebook kernel at a time).
    """

    def __init__(self, workers: int):
        import concurrent.futures as cf
        import multiprocessing

        context = multiprocessing.get_context("spawn")
        self.queue = context.Queue()
        self.pool = cf.ProcessPoolExecutor(max_workers=workers, mp_context=context, initializer=_worker_init,
                                           initargs=(self.queue,))
        self.shares_folder = True
        self.kernels: dict[str, int] = {}     # slug -> its kernel's process id (the leader of its process group)

    def submit(self, slug, *args, **kwargs):
        """Run one notebook in a worker process.

        Parameters
        ----------
        slug : str
            The notebook's slug (for its progress events).
        *args, **kwargs
            Passed to :func:`aselib.pipeline.execute.execute_notebook`.

        Returns
        -------
        concurrent.futures.Future
            Its :class:`aselib.pipeline.execute.RunResult`.
        """
        return self.pool.submit(_worker_task, slug, *args, **kwargs)

    def events(self):
        """The progress events the workers have sent so far (cell starts), without waiting.

        Yields
        ------
        tuple
            ``(slug, kind, time, info)`` as the workers put them on the queue (``kind`` ``"cell"`` when a cell starts).
        """
        import queue as queue_module

        while True:
            try:
                event = self.queue.get_nowait()
            except (queue_module.Empty, OSError, ValueError):
                return
            if event[1] == "kernel":
                self.kernels[event[0]] = event[3]["pid"]
            yield event

    def stop(self) -> None:
        """Kill the kernels with everything they started (their process groups), then the worker processes, and
        cancel what has not started."""
        from aselib.pipeline.execute import kill_process_group

        for _ in self.events():       # a kernel that started since the driver last looked
            pass
        for pid in self.kernels.values():
            kill_process_group(pid)
        for process in list(getattr(self.pool, "_processes", {}).values()):
            try:
                process.kill()
            except (OSError, AttributeError):
                pass
        self.pool.shutdown(wait=False, cancel_futures=True)

    def close(self) -> None:
        """Wait for the workers to finish and close the progress queue."""
        self.pool.shutdown(wait=True)
        self.queue.close()


class DaskBackend:
    """The notebooks as tasks on a Dask distributed cluster (`--scheduler ADDRESS`).

    Parameters
    ----------
    address : str
        The Dask scheduler's address (``tcp://host:port``).
    """

    def __init__(self, address: str):
        from distributed import Client

        self.client = Client(address, timeout="30s", set_as_default=False)
        self.shares_folder = False
        self.stop_event = f"aselib-stop-{uuid.uuid4().hex}"
        self.futures = []

    def submit(self, slug, *args, **kwargs):
        """Run one notebook as a task on the cluster (its outputs come back zipped).

        Parameters
        ----------
        slug : str
            The notebook's slug (in the task's key).
        *args, **kwargs
            Passed to :func:`aselib.pipeline.execute.execute_notebook`.

        Returns
        -------
        distributed.Future
            Its :class:`aselib.pipeline.execute.RunResult`.
        """
        future = self.client.submit(_dask_task, slug, *args, pure=False, key=f"notebook-{slug}-{uuid.uuid4().hex}",
                                    stop_event=self.stop_event, **kwargs)
        self.futures.append(future)
        return future

    def events(self):
        """No progress events: a Dask task reports only its end.

        Returns
        -------
        iterator
            An empty iterator.
        """
        return iter(())

    def stop(self) -> None:
        """Tell the tasks to kill their kernels (a distributed Event), cancel them and close the client."""
        from distributed import Event

        try:
            Event(self.stop_event, client=self.client).set()   # the tasks kill their kernels within a second
            self.client.cancel(self.futures)
        finally:
            self.client.close(timeout=5)

    def close(self) -> None:
        """Close the client."""
        self.client.close(timeout=10)


def _failed_result(message: str):
    from aselib.pipeline.execute import RunResult

    return RunResult("failed", 0.0, message)


# -- the run -------------------------------------------------------------------------------------------------
def run(notebooks: list[Notebook], overrides: dict[str, dict], root: OutputRoot, *, jobs: int = 1,
        timeout: float = 600.0, force: bool = False, notebooks_dir: Path, scheduler: str | None = None,
        stop: StopFlag | None = None, log=print, timings: Timings | None = None,
        progress_seconds: float = PROGRESS_SECONDS) -> list[Outcome]:
    """Execute `notebooks` (those whose recorded inputs changed, or all with `force`) and publish their outputs.

    Parameters
    ----------
    notebooks : list of Notebook
        The selected notebooks.
    overrides : dict of str to dict
        Per-notebook parameter overrides (:func:`aselib.pipeline.discovery.bind_overrides`).
    root : OutputRoot
        The locked output folder.
    jobs : int, optional
        Notebooks run in parallel. Default 1.
    timeout : float, optional
        Per-cell timeout, s. Default 600.
    force : bool, optional
        Run even the notebooks whose outputs are current.
    notebooks_dir : pathlib.Path
        The notebooks folder.
    scheduler : str, optional
        Address of a Dask scheduler to run on instead of local workers.
    stop : StopFlag, optional
        The flag that SIGINT/SIGTERM set; a new one by default.
    log : callable, optional
        Takes each line of the run's log. Default ``print``.
    timings : Timings, optional
        Timing history (for the order and the time left); default that of `root`.
    progress_seconds : float, optional
        A progress line per running notebook at least this often, s.

    Returns
    -------
    list of Outcome
        One per notebook, in the order of `notebooks`.

    Raises
    ------
    Interrupted
        When stopped by a signal, carrying the outcomes interrupted (the finished ones are published, the running
        ones' kernels killed and their staging removed).
    """
    stop = stop or StopFlag()
    timings = timings or Timings(root.path)
    digests = Digests(REPO_ROOT)
    outcomes: dict[str, Outcome] = {}
    pending = []
    for nb in notebooks:
        folder = override_folder(nb.slug, overrides[nb.slug])
        reason = "forced" if force else stale_reason(root.path / folder, nb.path, overrides[nb.slug], digests)
        if reason is None:
            outcomes[nb.slug] = Outcome(nb.slug, "cached", folder=folder)
        else:
            pending.append((nb, folder, reason))
    stop.check()
    if not pending:
        log(f"nothing to do: the outputs of all {len(notebooks)} notebook(s) in {root.path} are current "
            "(their recorded inputs are unchanged)")
        return [outcomes[nb.slug] for nb in notebooks]
    for nb in notebooks:
        if nb.slug in outcomes:
            log(f"  {nb.slug:<28} current")
    # Longest first: with N workers the run then ends close to (total time) / N instead of waiting on a late long one.
    # Without a timing history (a fresh clone, CI) the source size stands in (the longest notebooks are the largest).
    pending.sort(key=lambda item: (-timings.get(item[1]).get("seconds", 0.0), -item[0].path.stat().st_size))
    workers = min(jobs, len(pending))
    cores = os.cpu_count() or 1
    from aselib.pipeline.execute import thread_environment
    from aselib.pipeline.sweep import SCHEDULER_ENV, WORKERS_ENV

    # One BLAS/OpenMP thread per kernel (results must not depend on the thread count); the cores a notebook's
    # worker does not use go to its sweep processes (aselib.pipeline.sweep), so workers x threads <= cores.
    kernel_env = thread_environment(1)
    kernel_env[WORKERS_ENV] = str(max(1, cores // workers))
    if scheduler:
        kernel_env[SCHEDULER_ENV] = scheduler
    executed_dir = REPO_ROOT / "build" / "executed"
    log(f"running {len(pending)} notebook(s) into {root.path} with "
        + (f"the Dask scheduler at {scheduler}" if scheduler else f"{workers} worker(s)")
        + f"; {len(outcomes)} current")
    backend = DaskBackend(scheduler) if scheduler else LocalBackend(workers)
    stagings: dict[str, Path] = {}
    running: dict = {}
    state: dict[str, dict] = {}
    done = len(outcomes)

    def finish(nb: Notebook, folder: str, source: bytes, result) -> None:
        nonlocal done
        done += 1
        staging = stagings.pop(nb.slug)
        if result.status == "ran":
            if result.archive is not None:
                from aselib.pipeline.execute import unzip_into

                unzip_into(result.archive, staging)
            write_manifest(staging, build_manifest(nb.slug, nb.path, source, overrides[nb.slug], result.reads))
            root.publish(folder, staging)
            timings.put(folder, result.seconds, result.cell_seconds)
        else:
            shutil.rmtree(staging, ignore_errors=True)
        outcomes[nb.slug] = Outcome(nb.slug, result.status, result.seconds, result.message, folder)
        write_run_record(executed_dir, folder, status=result.status, output_dir=root.path, message=result.message)
        line = f"[{done}/{len(notebooks)}] {nb.slug:<28} {result.status:<6} {result.seconds:7.1f} s"
        log(line + (f"  {result.message}" if result.message else ""))

    try:
        for nb, folder, reason in pending:
            source = nb.path.read_bytes()
            stagings[nb.slug] = root.new_staging(folder)
            run_record_path(executed_dir, folder).unlink(missing_ok=True)   # an interrupted run leaves no record
            args = (str(nb.path), str(stagings[nb.slug]) if backend.shares_folder else None,
                    str(executed_dir / f"{folder}.ipynb"), overrides[nb.slug], timeout, str(notebooks_dir),
                    str(REPO_ROOT), kernel_env)
            future = backend.submit(nb.slug, *args, source=source)
            running[future] = (nb, folder, source)
            state[nb.slug] = {"reason": reason, "started": None, "cell": None, "last_line": time.time(),
                              "history": timings.get(folder)}
            if scheduler:
                log(f"  {nb.slug:<28} submitted ({reason})")
        while running:
            stop.check()
            now = time.time()
            for slug, kind, stamp, info in backend.events():
                s = state[slug]
                if kind == "start":
                    s["started"] = stamp
                    log(f"  {slug:<28} started ({s['reason']})")
                elif kind == "cell":
                    s["cell"] = (info, stamp)
            for s_slug, s in state.items():
                if s_slug in outcomes or now - s["last_line"] < progress_seconds:
                    continue
                if s["started"] is None and not scheduler:
                    continue
                s["last_line"] = now
                log(progress_line(s_slug, s, now))
            for future in [f for f in running if f.done()]:
                nb, folder, source = running.pop(future)
                stop.check()
                try:
                    result = future.result()
                except Exception as exc:  # a worker died (killed, out of memory)
                    result = _failed_result(f"worker process died: {type(exc).__name__}: {exc}")
                finish(nb, folder, source, result)
            if running:
                time.sleep(POLL_SECONDS)
    except (Interrupted, KeyboardInterrupt):
        backend.stop()
        for nb, _, _ in pending:
            if nb.slug not in outcomes:
                outcomes[nb.slug] = Outcome(nb.slug, "interrupted")
        raise Interrupted([o for o in outcomes.values() if o.status == "interrupted"]) from None
    else:
        backend.close()
    finally:
        for staging in stagings.values():
            shutil.rmtree(staging, ignore_errors=True)
    return [outcomes[nb.slug] for nb in notebooks]


def progress_line(slug: str, s: dict, now: float) -> str:
    """'  09_bwb_lqr  cell 23/61 (sim = simulate(...)), 95 s, about 40 s left'.

    Parameters
    ----------
    slug : str
        The notebook's slug.
    s : dict
        Its running state: ``started`` (time), ``cell`` (None or (info of the running cell, its start time)) and
        ``history`` (:meth:`Timings.get` of its last run).
    now : float
        The current time, s since the epoch.

    Returns
    -------
    str
        The line; the time left is estimated from the last run's per-cell times (or its total).
    """
    started = s["started"] or now
    text = f"  {slug:<28} "
    if s["cell"] is None:
        text += "starting the kernel"
    else:
        info, cell_start = s["cell"]
        text += f"cell {info['cell']}/{info['cells']} ({info['line'][:50]})"
    text += f", {now - started:.0f} s"
    history = s["history"]
    if s["cell"] is not None and history.get("cells"):
        info, cell_start = s["cell"]
        cells = history["cells"]
        if len(cells) == info["cells"]:
            left = sum(cells[info["cell"]:]) + max(0.0, cells[info["cell"] - 1] - (now - cell_start))
            text += f", about {left:.0f} s left"
    elif history.get("seconds"):
        text += f", about {max(0.0, history['seconds'] - (now - started)):.0f} s left"
    return text


def summary(outcomes: list[Outcome]) -> str:
    """The table of outcomes printed at the end of a run: notebook, status, seconds, and the total.

    Parameters
    ----------
    outcomes : list of Outcome
        The run's outcomes.

    Returns
    -------
    str
        The table, one line per notebook.
    """
    lines = ["", f"{'notebook':<28} {'status':<11} {'seconds':>8}"]
    lines += [f"{o.slug:<28} {o.status:<11} {o.seconds:8.1f}" for o in outcomes]
    total = sum(o.seconds for o in outcomes)
    lines.append(f"{'total (notebook time)':<40} {total:8.1f}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """Command line of the runner (``python -m aselib.pipeline.reproduce --help``).

    Parameters
    ----------
    argv : list of str, optional
        The arguments; default ``sys.argv[1:]``.

    Returns
    -------
    int
        Exit status: 0 when every notebook ran or was current, ``EXIT_FAILED`` when one failed, ``EXIT_USAGE`` for a
        bad command line or parameter, ``EXIT_INTERRUPTED`` when stopped by a signal.
    """
    parser = argparse.ArgumentParser(prog="python -m aselib.pipeline.reproduce",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("notebooks", nargs="*", help="numbers ('06') or slugs; default: all")
    parser.add_argument("-p", "--parameter", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                        help="override a parameter of the notebook's parameters cell (a Python literal)")
    parser.add_argument("-j", "--jobs", type=int, default=min(2, os.cpu_count() or 1),
                        help="notebooks run in parallel worker processes (default: 2, or the cores if fewer)")
    parser.add_argument("--timeout", type=float, default=600.0, help="per-cell timeout in seconds (default 600)")
    parser.add_argument("--force", action="store_true", help="re-execute even when the inputs are unchanged")
    parser.add_argument("--out", type=Path, help="output folder (default figures/; build/custom/ with -p)")
    parser.add_argument("--scheduler", metavar="ADDRESS",
                        help="run the notebooks (and their sweeps) on the Dask scheduler at ADDRESS "
                             "(e.g. tcp://10.0.0.5:8786); its workers need this checkout and environment")
    parser.add_argument("--notebooks-dir", type=Path, default=REPO_ROOT / "notebooks", help=argparse.SUPPRESS)
    parser.add_argument("--progress-seconds", type=float, default=PROGRESS_SECONDS, help=argparse.SUPPRESS)
    parser.add_argument("--list", action="store_true", help="list the notebooks and their parameters, then stop")
    args = parser.parse_args(argv)
    if args.jobs < 1 or args.timeout <= 0:
        parser.error("--jobs must be >= 1 and --timeout > 0")
    stop = StopFlag().install()
    try:
        everything = discover(args.notebooks_dir)
        chosen = select(everything, args.notebooks)
        overrides = bind_overrides(chosen, [tuple(p) for p in args.parameter])
    except NotebookError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    if args.list:
        for nb in chosen:
            print(nb.slug)
            for name, value in nb.parameters.items():
                print(f"    {name} = {value!r}")
        return 0
    if not chosen:
        print(f"error: no notebooks in {args.notebooks_dir}", file=sys.stderr)
        return EXIT_USAGE
    default_root = REPO_ROOT / "figures"
    out = args.out or (REPO_ROOT / "build" / "custom" if args.parameter else default_root)
    if args.parameter and out.resolve() == default_root.resolve():
        print("error: overridden parameters are never written to figures/ (it holds the defaults); use another "
              "--out", file=sys.stderr)
        return EXIT_USAGE
    root = OutputRoot(out)
    try:
        root.lock()
    except NotebookError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    start = time.perf_counter()
    try:
        outcomes = run(chosen, overrides, root, jobs=args.jobs, timeout=args.timeout, force=args.force,
                       notebooks_dir=args.notebooks_dir, scheduler=args.scheduler, stop=stop,
                       log=lambda line: print(line, flush=True), progress_seconds=args.progress_seconds)
    except Interrupted as exc:
        stopped = exc.args[0] if exc.args and isinstance(exc.args[0], list) else []
        names = ", ".join(o.slug for o in stopped) or "none"
        print(f"interrupted: stopped {names}; their previous outputs are intact, notebooks that had finished are "
              "kept", file=sys.stderr)
        return EXIT_INTERRUPTED
    except KeyboardInterrupt:
        print("interrupted: previous outputs are intact", file=sys.stderr)
        return EXIT_INTERRUPTED
    finally:
        root.close()
    ran = [o for o in outcomes if o.status == "ran"]
    if ran or any(o.status == "failed" for o in outcomes):
        print(summary(outcomes))
    print(f"wall time {time.perf_counter() - start:.1f} s")
    if not args.parameter and args.notebooks_dir.resolve() == (REPO_ROOT / "notebooks").resolve():
        report_path = (out.parent / "REPRODUCTION.md" if out.resolve() == default_root.resolve()
                       else out / "REPRODUCTION.md")
        if ran or not report_path.is_file():
            from aselib.pipeline.report import write_report

            report = write_report(out, REPO_ROOT / "data" / "paper", report_path)
            print(f"report: {report}")
    failed = [o for o in outcomes if o.status == "failed"]
    for o in failed:
        print(f"FAILED {o.slug}: {o.message}\n    executed notebook: build/executed/{o.folder or o.slug}.ipynb",
              file=sys.stderr)
    return EXIT_FAILED if failed else 0


if __name__ == "__main__":
    sys.exit(main())
