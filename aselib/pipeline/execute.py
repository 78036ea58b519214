"""Executing one notebook in a fresh kernel: the part of the runner that runs in a worker process (or a Dask worker).

The driver (`aselib.pipeline.reproduce`) never executes a notebook itself, so that nothing in the kernel client
(nbclient's asyncio loop and its own signal handlers) stands between a Ctrl-C and the driver. This module imports
nbclient, nbformat and jupytext only inside :func:`execute_notebook`, in the worker.
"""
from __future__ import annotations

import io
import json
import math
import os
import re
import shutil
import signal
import sys
import tempfile
import threading
import time
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

from aselib.pipeline.freshness import RECORD_ENV
from aselib.pipeline.outputs import OUTPUT_DIR_ENV, OVERRIDES_ENV
from aselib.pipeline.sweep import THREAD_VARIABLES

# The kernel talks to its local driver over loopback; ipykernel's start-up warning about unencrypted TCP is noise
# here, and errors still reach stderr.
KERNEL_ARGUMENTS = ["--IPKernelApp.log_level=ERROR"]
if sys.platform.startswith("linux"):
    # A kernel must die with the worker that started it: ipykernel notices a dead parent only within a second, and
    # an orphan in that second runs on mid-cell and writes into a staging folder the driver has already removed.
    # prctl(PR_SET_PDEATHSIG = 1, SIGKILL) asks Linux to kill the kernel when its parent exits; the parent check
    # after it covers a worker that died before the kernel got this far. One expression: the notebook's namespace
    # stays empty.
    _KERNEL_GUARD = ("__import__('ctypes').CDLL(None).prctl(1, 9) == 0 and __import__('os').getppid() != "
                     "int(__import__('os').environ.get('JPY_PARENT_PID') or __import__('os').getppid()) and "
                     "__import__('os')._exit(1)")
    KERNEL_ARGUMENTS.append(f'--IPKernelApp.exec_lines=["{_KERNEL_GUARD}"]')
# What every kernel gets (the thread counts are set per run by the runner, see `thread_environment`).
KERNEL_ENV = {"MPLBACKEND": "Agg", "PYTHONHASHSEED": "0", "PYDEVD_DISABLE_FILE_VALIDATION": "1"}
READS_FILE = ".reads.json"
RUNNER_TAG = "aselib-runner"


def thread_environment(threads: int) -> dict[str, str]:
    """BLAS/OpenMP/numba thread limits for one worker's kernel (results must not depend on them).

    Parameters
    ----------
    threads : int
        Threads each numerical library may use.

    Returns
    -------
    dict of str to str
        Environment variable (``OMP_NUM_THREADS``, ``OPENBLAS_NUM_THREADS``, ...) -> `threads` as text.
    """
    return {name: str(threads) for name in THREAD_VARIABLES}


@dataclass
class RunResult:
    """What a worker sends back for one notebook.

    Attributes
    ----------
    status : str
        ``"ran"`` or ``"failed"``.
    seconds : float
        Wall time of the run, s.
    message : str
        For a failure, what failed and in which cell; empty otherwise.
    reads : dict
        What the notebook read, as the kernel's read recorder reported it (``"files"`` and ``"folders"``, paths
        relative to the repository).
    cell_seconds : list of float
        Execution time of each source cell, s (the runner's own cells counted with their neighbours).
    archive : bytes or None
        The outputs, zipped, when the worker does not share the target folder (a Dask worker); None otherwise.
    """

    status: str                      # ran | failed
    seconds: float
    message: str = ""
    reads: dict = field(default_factory=dict)
    cell_seconds: list = field(default_factory=list)
    archive: bytes | None = None     # the outputs, zipped, when the worker does not share the target folder


def kill_process_group(pid: int) -> None:
    """Kill a kernel and every process it started (its sweep workers): its whole process group when it leads one,
    else the process alone. A process already gone is not an error.

    Parameters
    ----------
    pid : int
        The kernel's process id.
    """
    try:
        if os.getpgid(pid) == pid:
            os.killpg(pid, signal.SIGKILL)
        else:
            os.kill(pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass


def _meaningful_line(source: str) -> str:
    """The first line of a cell that says what it does: not blank, not a comment, not an import or a timer."""
    lines = [line.strip() for line in source.splitlines()]
    lines = [line for line in lines if line and not line.startswith(("#", "%", "!"))]
    for line in lines:
        if not re.match(r"^(import |from \S+ import |\w+ = time\.(perf_counter|time|monotonic)\(\))", line):
            return line[:80]
    return (lines[0][:80] if lines else "empty cell")


def describe_cell(number: int, source: str, traceback=None) -> str:
    """'cell 12 (its first meaningful line)' or, when IPython's traceback names the line of the cell where the
    exception was raised ('Cell In[7], line 4'), 'cell 12, line 4 (that line)'.

    Parameters
    ----------
    number : int
        The cell's number in the notebook source (1-based).
    source : str
        The cell's source.
    traceback : list of str or str, optional
        IPython's traceback of the error raised in the cell (ANSI colours allowed).

    Returns
    -------
    str
        The description, the quoted line cut to 80 characters.
    """
    if traceback:
        text = "\n".join(traceback) if isinstance(traceback, list) else str(traceback)
        found = re.findall(r"Cell In\[\d+\], line (\d+)", re.sub(r"\x1b\[[0-9;]*m", "", text))
        lines = source.splitlines()
        if found and 0 < int(found[0]) <= len(lines):   # the first reference is the frame of the cell itself
            return f"cell {number}, line {found[0]} ({lines[int(found[0]) - 1].strip()[:80]})"
    return f"cell {number} ({_meaningful_line(source)})"


def inject_parameters(nb, parameters: dict):
    """Insert a cell assigning the overrides right after the cell tagged `parameters` (as papermill does).

    Parameters
    ----------
    nb : nbformat.NotebookNode
        The notebook, modified in place.
    parameters : dict
        Name -> value of the overrides (written with ``repr``).

    Returns
    -------
    nbformat.NotebookNode
        `nb` (unchanged when `parameters` is empty); the new cell is tagged ``injected-parameters`` and as the runner's.
    """
    import nbformat

    if not parameters:
        return nb
    tagged = [i for i, c in enumerate(nb.cells) if "parameters" in c.get("metadata", {}).get("tags", [])]
    at = tagged[0] + 1 if tagged else 0
    source = "# Parameters set by the runner\n" + "".join(f"{k} = {v!r}\n" for k, v in parameters.items())
    cell = nbformat.v4.new_code_cell(source, metadata={"tags": ["injected-parameters", RUNNER_TAG]})
    nb.cells.insert(at, cell)
    return nb


def execute_notebook(notebook_path: str, staging: str | None, executed: str, parameters: dict, timeout: float,
                     cwd: str, repo_root: str, env: dict[str, str], progress=None, source: bytes | None = None,
                     should_stop=None) -> RunResult:
    """Run one notebook in a fresh kernel; its outputs go to `staging` (or are returned zipped when `staging` is
    None: a Dask worker that may not share the target folder). `progress(kind, **info)` is called when a cell
    starts; `should_stop()`, when given, is asked every second and True kills the kernel (a Dask task cannot be
    killed from outside). Never touches the target folder.

    Parameters
    ----------
    notebook_path : str
        The jupytext percent file.
    staging : str or None
        Output folder of this run (set as the kernel's output folder); None to zip the outputs into the result.
    executed : str
        Path of the executed ``.ipynb`` to write (the readers' edition renders it).
    parameters : dict
        Overrides injected after the ``parameters`` cell.
    timeout : float
        Per-cell timeout, s.
    cwd : str
        Working folder of the kernel.
    repo_root : str
        The repository root (put first on the kernel's ``PYTHONPATH``).
    env : dict of str to str
        Extra environment of the kernel (thread limits, output folder, sweep share).
    progress : callable, optional
        ``progress(kind, **info)``, called when a cell starts.
    source : bytes, optional
        The notebook's text as read by the runner (default: read `notebook_path`), so that the run and its
        freshness record see the same bytes.
    should_stop : callable, optional
        Polled every second; True interrupts the run.

    Returns
    -------
    RunResult
        Status, time, failure message, what the notebook read, per-cell times and, without `staging`, the zipped
        outputs.
    """
    import jupytext
    import nbformat
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError

    start = time.perf_counter()
    own_staging = staging is None
    if own_staging:
        staging = tempfile.mkdtemp(prefix="aselib-staging-")
    text = (source if source is not None else Path(notebook_path).read_bytes()).decode("utf-8")
    nb = jupytext.reads(text, fmt="py:percent")
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    total = len(nb.cells)
    numbers = list(range(1, total + 1))       # source cell numbers, before the runner adds its own cells
    inject_parameters(nb, parameters)
    if parameters:
        at = next(i for i, c in enumerate(nb.cells) if RUNNER_TAG in c.metadata.get("tags", []))
        numbers.insert(at, numbers[at - 1] if at else 1)
    reads_path = Path(staging) / READS_FILE
    nb.cells.append(nbformat.v4.new_code_cell(
        f"__import__('aselib.pipeline.freshness', fromlist=['write_reads']).write_reads({str(reads_path)!r})",
        metadata={"tags": [RUNNER_TAG]}))
    numbers.append(total)
    kernel_env = dict(os.environ)
    kernel_env.update(KERNEL_ENV)
    kernel_env.update(env)
    kernel_env.update({OUTPUT_DIR_ENV: staging, RECORD_ENV: repo_root,
                       OVERRIDES_ENV: json.dumps(parameters, sort_keys=True)})
    # The kernel starts the recorder first thing (an audit hook sees only what happens after it is installed).
    arguments = list(KERNEL_ARGUMENTS)
    recorder_line = "__import__('aselib.pipeline.freshness', fromlist=['recorder']).recorder()"
    if arguments[-1].startswith("--IPKernelApp.exec_lines="):
        arguments[-1] = arguments[-1][:-1] + f', "{recorder_line}"]'
    else:
        arguments.append(f'--IPKernelApp.exec_lines=["{recorder_line}"]')
    cell_starts: dict[int, float] = {}
    current = {"index": None}

    def on_cell_execute(cell, cell_index, **_):
        current["index"] = cell_index
        cell_starts[cell_index] = time.perf_counter()
        if progress is not None and RUNNER_TAG not in cell.metadata.get("tags", []):
            progress("cell", cell=numbers[cell_index], cells=total, line=_meaningful_line(cell.source))

    def on_notebook_start(**_):
        # The kernel leads a process group of its own (jupyter_client starts it in a new session), which its sweep
        # workers join: the driver kills that group on a stop, so nothing the notebook started outlives the run.
        pid = getattr(getattr(client.km, "provisioner", None), "pid", None)
        if progress is not None and pid:
            progress("kernel", pid=int(pid))

    client = NotebookClient(nb, timeout=math.ceil(timeout), kernel_name="python3",   # nbclient wants whole seconds
                            resources={"metadata": {"path": cwd}}, extra_arguments=arguments,
                            on_cell_execute=on_cell_execute, on_notebook_start=on_notebook_start,
                            record_timing=False)
    status, message = "ran", ""
    finished = threading.Event()

    def watch() -> None:
        while not finished.wait(1.0):
            try:
                stop = should_stop()
            except Exception:  # the cluster is going away; the task's own end follows
                continue
            if stop:
                provisioner = getattr(client.km, "provisioner", None)
                pid = getattr(provisioner, "pid", None)
                if pid:
                    kill_process_group(pid)
                return

    if should_stop is not None:
        threading.Thread(target=watch, daemon=True, name="aselib-stop-watch").start()
    try:
        client.execute(env=kernel_env)
    except CellExecutionError as exc:
        index = current["index"]
        cell = nb.cells[index] if index is not None else None
        status = "failed"
        where = describe_cell(numbers[index], cell.source, exc.traceback) if cell is not None else "cell ?"
        if cell is not None and RUNNER_TAG in cell.metadata.get("tags", []):
            where = "the runner's own cell (parameters or read record)"
        message = f"{where}: {exc.ename}: {exc.evalue}"
    except Exception as exc:  # a cell timeout (CellTimeoutError), the kernel's death (DeadKernelError), ...
        index = current["index"]
        where = (describe_cell(numbers[index], nb.cells[index].source) + ": ") if index is not None else ""
        first = (str(exc).strip().splitlines() or [""])[0]
        status, message = "failed", f"{where}{type(exc).__name__}: {first}"
    finally:
        finished.set()
        try:
            Path(executed).parent.mkdir(parents=True, exist_ok=True)
            nbformat.write(nb, executed)
        except Exception:  # the executed notebook is a diagnostic; never mask the run's own outcome
            pass
    seconds = time.perf_counter() - start
    reads = {}
    if status == "ran":
        if not reads_path.is_file():
            status, message = "failed", "the notebook finished without the runner's read record"
        else:
            reads = json.loads(reads_path.read_text(encoding="utf-8"))
            reads_path.unlink()
            if not (Path(staging) / "results.json").is_file():
                status, message = "failed", "the notebook finished without calling out.finish() (no results.json)"
    ordered = sorted(cell_starts.items())
    cell_seconds = [0.0] * total
    for (index, t0), (_, t1) in zip(ordered, ordered[1:] + [(None, time.perf_counter())]):
        cell_seconds[numbers[index] - 1] += t1 - t0
    result = RunResult(status, seconds, message, reads, cell_seconds)
    if own_staging:
        if status == "ran":
            result.archive = zip_folder(Path(staging))
        shutil.rmtree(staging, ignore_errors=True)
    return result


def zip_folder(folder: Path) -> bytes:
    """Every file under `folder`, stored (uncompressed) in a zip archive with paths relative to it.

    Parameters
    ----------
    folder : pathlib.Path
        The folder to pack.

    Returns
    -------
    bytes
        The archive.
    """
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=zipfile.ZIP_STORED) as archive:
        for path in sorted(folder.rglob("*")):
            if path.is_file():
                archive.write(path, path.relative_to(folder).as_posix())
    return buffer.getvalue()


def unzip_into(data: bytes, folder: Path) -> None:
    """Unpack an archive made by :func:`zip_folder` into `folder`, creating subfolders.

    Parameters
    ----------
    data : bytes
        The archive.
    folder : pathlib.Path
        Target folder.

    Raises
    ------
    ValueError
        If an entry would land outside `folder` (a ``..`` or absolute path).
    """
    with zipfile.ZipFile(io.BytesIO(data)) as archive:
        for name in archive.namelist():
            target = folder / name
            if not target.resolve().is_relative_to(folder.resolve()):
                raise ValueError(f"archive entry {name!r} leaves its folder")
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(archive.read(name))
