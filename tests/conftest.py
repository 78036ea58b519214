"""Shared fixtures of the test suite.

The full regeneration (every notebook re-executed and compared with the committed figures) and the readers'
edition built from it are by far the longest part of a session. When the collected tests need them, they start
in subprocesses as soon as the session is collected, and the tests that use them are run last: the unit tests run
meanwhile, on the core the regeneration leaves idle (both its workers are busy only part of the time) and instead of
after it. The `regenerated` fixture waits for the regeneration only, so the comparison tests run while the book is
built; the `book_built` fixture (the browser test's) waits for the book as well, and its tests run after all others.

The terminal summary ends with the session's timeline (when the regeneration started and finished, when the book
was built, when each group of tests finished, s from the session start) and its CPU time, so that a CI log shows the
critical path.

Set ``ASELIB_TESTS_NO_REGENERATION=1`` to run only the unit tests: the tests that need the regeneration (or the
book built from it) are then deselected, and nothing starts in the background (for profiling the unit tests, or a
quick check before the full session).
"""
from __future__ import annotations

import os
import pickle
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parent.parent
FIXTURE_NOTEBOOKS = Path(__file__).resolve().parent / "fixtures" / "notebooks"
REGENERATION_ARGS = ("--force", "-j", "2", "--timeout", "900")
REGENERATION_TIMEOUT = 3600.0       # s, the whole regeneration and the book
BOOK_SCRIPT = """import pickle, sys
from pathlib import Path
from aselib.pipeline.book import build_book
built = build_book(figures_dir=Path(sys.argv[1]), out=Path(sys.argv[2]))
Path(sys.argv[3]).write_bytes(pickle.dumps(built))
"""


def _runner_env() -> dict[str, str]:
    env = dict(os.environ)
    env.pop("ASELIB_OUTPUT_DIR", None)
    return env


def run_runner(*args: str, timeout: float = 300, **popen) -> subprocess.CompletedProcess:
    """`python -m aselib.pipeline.reproduce ARGS` in a subprocess, as a user would run it."""
    return subprocess.run([sys.executable, "-m", "aselib.pipeline.reproduce", *args], cwd=REPO_ROOT,
                          env=_runner_env(), capture_output=True, text=True, timeout=timeout, **popen)


class Regeneration:
    """Every notebook re-executed into `folder / "out"` by the runner, then the readers' edition built from that run
    into `folder / "site"` (if asked for and the run succeeded), in subprocesses; `start` returns at once.

    Parameters
    ----------
    folder : pathlib.Path
        An empty folder of the session's temporary space.
    book : bool
        Build the readers' edition after the run.
    """

    def __init__(self, folder: Path, book: bool = True):
        self.folder = Path(folder)
        self.book = book
        self.out = self.folder / "out"
        self.started = None
        #: when the regeneration and the book build finished (time.monotonic(); absent while they run)
        self.finished: dict[str, float] = {}
        self.done: subprocess.CompletedProcess | None = None
        self.book_error: str | None = None
        self._process: subprocess.Popen | None = None
        self._thread: threading.Thread | None = None
        self._stopping = threading.Event()
        self._regenerated = threading.Event()

    def regeneration_command(self) -> list[str]:
        """The runner's command line: every notebook into `out`."""
        return [sys.executable, "-m", "aselib.pipeline.reproduce", *REGENERATION_ARGS, "--out", str(self.out)]

    def book_command(self) -> list[str]:
        """The book build's command line: the site into `folder / "site"`, its Book pickled beside it."""
        return [sys.executable, "-c", BOOK_SCRIPT, str(self.out), str(self.folder / "site"),
                str(self.folder / "book.pickle")]

    def start(self) -> None:
        self.started = time.monotonic()
        self._thread = threading.Thread(target=self._run, name="regeneration", daemon=True)
        self._thread.start()

    def _popen(self, args: list[str], name: str) -> subprocess.CompletedProcess:
        stdout, stderr = self.folder / f"{name}.stdout", self.folder / f"{name}.stderr"
        with open(stdout, "w") as out, open(stderr, "w") as err:
            self._process = subprocess.Popen(args, cwd=REPO_ROOT, env=_runner_env(), stdout=out, stderr=err,
                                             text=True, start_new_session=True)
            code = self._process.wait()
        return subprocess.CompletedProcess(args, code, stdout.read_text(), stderr.read_text())

    def _run(self) -> None:
        try:
            self.done = self._popen(self.regeneration_command(), "regeneration")
        except BaseException as exc:   # reported by the fixtures that wait for it
            self.done = subprocess.CompletedProcess([], -1, "", f"the regeneration did not run: {exc!r}")
            self.book_error = f"{type(exc).__name__}: {exc}"
        finally:
            self.finished["regeneration"] = time.monotonic()
            self._regenerated.set()
        if self.book_error is not None:
            return
        try:
            if self._stopping.is_set():
                self.book_error = "stopped before the book was built"
            elif not self.book:
                self.book_error = "the book was not asked for when the session started"
            elif self.done.returncode == 0:
                built = self._popen(self.book_command(), "book")
                self.finished["book"] = time.monotonic()
                if built.returncode != 0:
                    self.book_error = f"the book build failed (exit {built.returncode}):\n{built.stderr[-4000:]}"
            else:
                self.book_error = "the regeneration failed, so the book was not built"
        except BaseException as exc:   # reported by the fixture that waits for the book
            self.book_error = self.book_error or f"{type(exc).__name__}: {exc}"

    def wait(self, book: bool = False) -> None:
        """Wait for the regeneration (`book` False) or for the regeneration and the book build (`book` True)."""
        if self._thread is None:
            self.start()
        remaining = max(0.0, REGENERATION_TIMEOUT - (time.monotonic() - self.started))
        if book:
            self._thread.join(remaining)
            running = self._thread.is_alive()
        else:
            running = not self._regenerated.wait(remaining)
        if running:
            self.stop()
            pytest.fail(f"the regeneration and book build took more than {REGENERATION_TIMEOUT:.0f} s")

    def stop(self) -> None:
        """Interrupt whatever still runs (the runner then stops its kernels and keeps no staging)."""
        self._stopping.set()
        process = self._process
        if process is not None and process.poll() is None:
            process.send_signal(signal.SIGINT)
            try:
                process.wait(60)
            except subprocess.TimeoutExpired:
                os.killpg(process.pid, signal.SIGKILL)
        if self._thread is not None:
            self._thread.join(5)


def _needs_regeneration(item) -> bool:
    return "regenerated" in getattr(item, "fixturenames", ())


def _needs_book(item) -> bool:
    return "book_built" in getattr(item, "fixturenames", ())


#: the session's test groups, in the order they run: the timeline reports when each finished
GROUPS = ("unit tests", "regeneration tests", "book tests")


def session_group(item) -> int:
    """0 for a unit test, 1 for a test of the regeneration (not of the book), 2 for a test of the book."""
    return 2 if _needs_book(item) else 1 if _needs_regeneration(item) else 0


def timeline(start: float, events: dict[str, float]) -> list[str]:
    """The lines of the session's timeline: each event's time after `start` (all time.monotonic()), in order.

    Parameters
    ----------
    start : float
        The session's start, s.
    events : dict
        Event name -> when it happened, s.

    Returns
    -------
    list of str
        One line per event, earliest first: the seconds (and minutes) after the start and the name.
    """
    return [f"{when - start:8.1f} s ({(when - start) / 60:5.1f} min)  {name}"
            for name, when in sorted(events.items(), key=lambda event: event[1])]


NO_REGENERATION_SWITCH = "ASELIB_TESTS_NO_REGENERATION"


def pytest_sessionstart(session):
    session.config._aselib_events = {"session started": time.monotonic()}


@pytest.hookimpl(trylast=True)
def pytest_collection_modifyitems(config, items):
    if os.environ.get(NO_REGENERATION_SWITCH, "") not in ("", "0"):
        deselected = [item for item in items if _needs_regeneration(item)]
        if deselected:
            config.hook.pytest_deselected(items=deselected)
            items[:] = [item for item in items if not _needs_regeneration(item)]
    # The tests that wait for the regeneration after the unit tests, those that wait for the book last (a stable
    # sort: each group keeps its order).
    items.sort(key=session_group)


def pytest_collection_finish(session):
    config = session.config
    if config.option.collectonly or hasattr(config, "workerinput"):
        return          # nothing runs, or a pytest-xdist worker (the fixture starts its own when it needs one)
    if any(_needs_regeneration(item) for item in session.items):
        config._aselib_regeneration = Regeneration(config._tmp_path_factory.mktemp("regenerated"),
                                                   book=any(_needs_book(item) for item in session.items))
        config._aselib_regeneration.start()
        config._aselib_events["regeneration started"] = config._aselib_regeneration.started


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_protocol(item, nextitem):
    yield
    events = getattr(item.config, "_aselib_events", None)
    if events is not None:      # the last test of each group to finish (setup, call and teardown)
        events[f"{GROUPS[session_group(item)]} finished"] = time.monotonic()


def pytest_sessionfinish(session):
    background = getattr(session.config, "_aselib_regeneration", None)
    if background is not None:
        background.stop()


@pytest.hookimpl(trylast=True)
def pytest_terminal_summary(terminalreporter, config):
    events = getattr(config, "_aselib_events", None)
    if events is None or hasattr(config, "workerinput"):
        return
    events = dict(events)
    background = getattr(config, "_aselib_regeneration", None)
    if background is not None:
        events.update({f"{name} finished": when for name, when in background.finished.items()})
    events["session finished"] = time.monotonic()
    terminalreporter.write_sep("-", "session timeline (the critical path)")
    for line in timeline(events.pop("session started"), events):
        terminalreporter.write_line(line)
    cpu = os.times()
    terminalreporter.write_line(f"CPU: this process {cpu.user + cpu.system:.1f} s, the child processes it waited "
                                f"for (the regeneration, the book build, tests' subprocesses) "
                                f"{cpu.children_user + cpu.children_system:.1f} s; load average "
                                f"{' '.join(f'{load:.1f}' for load in os.getloadavg())}")


@pytest.fixture
def fixture_notebooks() -> Path:
    return FIXTURE_NOTEBOOKS


@pytest.fixture(scope="session")
def _regeneration(request, tmp_path_factory) -> Regeneration:
    background = getattr(request.config, "_aselib_regeneration", None)
    if background is None:
        background = request.config._aselib_regeneration = Regeneration(tmp_path_factory.mktemp("regenerated"))
    background.wait()
    return background


@pytest.fixture(scope="session")
def regenerated(_regeneration) -> tuple[Path, subprocess.CompletedProcess]:
    """Every notebook re-executed once per session into a temporary folder (the comparison with the committed
    figures and the readers' edition's browser test both use it); its executed notebooks are in build/executed/.
    Waits for the regeneration only, not for the book built after it."""
    print(_regeneration.done.stdout)
    return _regeneration.out, _regeneration.done


@pytest.fixture(scope="session")
def book_built(_regeneration, regenerated):
    """The readers' edition built from the session's regeneration (aselib.pipeline.book.Book)."""
    out, done = regenerated
    assert done.returncode == 0, done.stdout + done.stderr
    _regeneration.wait(book=True)
    assert _regeneration.book_error is None, _regeneration.book_error
    return pickle.loads((_regeneration.folder / "book.pickle").read_bytes())
