"""aselib.pipeline.sweep.map_cases: the results of a sweep in case order, the same wherever the cases ran."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from aselib.pipeline.sweep import WORKERS_ENV, SweepError, local_workers, map_cases

from conftest import REPO_ROOT


def eigen_case(seed: int) -> np.ndarray:
    """A case with real linear algebra: the sorted |eigenvalues| of a seeded random 30 x 30 matrix."""
    rng = np.random.default_rng(seed)
    return np.sort(np.abs(np.linalg.eigvals(rng.standard_normal((30, 30)))))


def test_processes_give_the_serial_results_in_case_order():
    cases = [5, 1, 4, 2, 3]
    serial = [eigen_case(c) for c in cases]
    for workers in (1, 2):
        parallel = map_cases(eigen_case, cases, workers=workers)
        assert len(parallel) == len(cases)
        for a, b in zip(parallel, serial):
            assert np.array_equal(a, b)          # bit for bit: one BLAS thread per worker, the same function
    assert map_cases(eigen_case, [], workers=2) == []


def test_a_function_defined_here_and_closures_work_in_worker_processes():
    offset = 10.0
    assert map_cases(lambda x: x * x + offset, range(4), workers=2) == [10.0, 11.0, 14.0, 19.0]


def _where(_case):
    return os.getpid(), os.environ.get("OMP_NUM_THREADS"), os.environ.get("OPENBLAS_NUM_THREADS")


def test_workers_are_separate_processes_with_one_blas_thread(monkeypatch):
    monkeypatch.setenv("OMP_NUM_THREADS", "4")          # the workers set their own limit, whatever the parent's
    monkeypatch.setenv("OPENBLAS_NUM_THREADS", "4")
    found = map_cases(_where, range(4), workers=2)
    assert all(pid != os.getpid() for pid, _, _ in found)
    assert {(omp, blas) for _, omp, blas in found} == {("1", "1")}
    assert {pid for pid, _, _ in map_cases(_where, range(3), workers=1)} == {os.getpid()}


def test_worker_count_comes_from_the_runner(monkeypatch):
    monkeypatch.setenv(WORKERS_ENV, "3")
    assert local_workers() == 3
    monkeypatch.setenv(WORKERS_ENV, "1")
    assert {pid for pid, _, _ in map_cases(_where, range(3))} == {os.getpid()}
    monkeypatch.setenv(WORKERS_ENV, "two")
    with pytest.raises(SweepError, match="not a whole number"):
        local_workers()
    monkeypatch.delenv(WORKERS_ENV)
    assert local_workers() == (os.cpu_count() or 1)


def _fails_on_three(case):
    if case == 3:
        raise ValueError("three is not allowed")
    return case


def _warning_case(x):
    import warnings

    warnings.warn(f"case {x} is inaccurate", UserWarning)
    return x


def test_warnings_of_worker_processes_are_issued_in_the_caller(capfd):
    # A worker's stderr is the runner's terminal; its warnings must come back and be issued here (in a notebook:
    # into the cell's output), once per case as a plain loop gives them, and not on the workers' stderr.
    with pytest.warns(UserWarning) as caught:
        assert map_cases(_warning_case, [1, 2, 3], workers=2) == [1, 2, 3]
    assert sorted(str(w.message) for w in caught) == ["case 1 is inaccurate", "case 2 is inaccurate",
                                                      "case 3 is inaccurate"]
    assert "inaccurate" not in capfd.readouterr().err


def test_a_failing_case_is_named():
    for workers in (1, 2):
        with pytest.raises(SweepError, match=r"case 2 \(3\) failed.*three is not allowed"):
            map_cases(_fails_on_three, [1, 2, 3, 4], workers=workers)
    with pytest.raises(SweepError, match="workers must be >= 1"):
        map_cases(_fails_on_three, [1, 2], workers=0)


def test_files_read_by_worker_processes_join_the_notebooks_read_record(tmp_path):
    """The runner's freshness key must cover a data file that only a sweep worker opened."""
    for name in ("a.yaml", "b.yaml"):
        (tmp_path / name).write_text(name)
    code = f"""
import json, sys
from pathlib import Path
from aselib.pipeline.freshness import install_recorder
from aselib.pipeline.sweep import map_cases
recorder = install_recorder(Path({str(tmp_path)!r}))
texts = map_cases(lambda name: (Path({str(tmp_path)!r}) / name).read_text(), ["a.yaml", "b.yaml"], workers=2)
print(json.dumps({{"texts": texts, "files": recorder.snapshot()["files"]}}))
"""
    env = dict(os.environ, PYTHONPATH=str(REPO_ROOT))
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, env=env)
    assert done.returncode == 0, done.stderr
    found = json.loads(done.stdout.strip().splitlines()[-1])
    assert found["texts"] == ["a.yaml", "b.yaml"]
    assert {"a.yaml", "b.yaml"} <= set(found["files"])


def test_sweep_workers_exit_when_their_parent_is_killed(tmp_path):
    # A worker busy in a long case never reads its queue: it must notice that its parent (a notebook's kernel)
    # is gone and exit, not run on as an orphan.
    script = (
        "import os, pathlib, time, sys\n"
        "from aselib.pipeline.sweep import map_cases\n"
        f"out = pathlib.Path({str(tmp_path)!r})\n"
        "def case(c):\n"
        "    (out / f'w{c}').write_text(str(os.getpid()))\n"
        "    time.sleep(300)\n"
        "map_cases(case, [0, 1], workers=2)\n")
    parent = subprocess.Popen([sys.executable, "-c", script], cwd=REPO_ROOT)
    files = [tmp_path / "w0", tmp_path / "w1"]
    deadline = time.time() + 60
    while time.time() < deadline and not all(f.exists() and f.read_text() for f in files):
        time.sleep(0.1)
    pids = [int(f.read_text()) for f in files]
    parent.kill()
    parent.wait()

    def alive(pid):
        try:
            return (Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]) != "Z"
        except FileNotFoundError:
            return False

    deadline = time.time() + 10
    while time.time() < deadline and any(alive(p) for p in pids):
        time.sleep(0.1)
    survivors = [p for p in pids if alive(p)]
    for p in survivors:
        os.kill(p, 9)
    assert not survivors, f"sweep workers {survivors} outlived their parent"


def _fails(case):
    raise ValueError("bad case")


def test_a_failing_case_with_a_large_repr_is_named_briefly():
    big = list(range(100000))          # a case holding a long list (e.g. a gust history)
    with pytest.raises(SweepError, match=r"case 0 \(\[0, 1, 2") as caught:
        map_cases(_fails, [big], workers=1)
    assert len(str(caught.value)) < 400


def _pid_and_square(case):
    return os.getpid(), case * case


def _exit_abruptly(_case):
    os._exit(3)


def test_a_worker_pool_keeps_its_processes_for_every_sweep_and_gives_map_cases_results():
    """The processes start once, at the first sweep that needs them, and serve the next sweeps (the same process
    ids, started once); the results are map_cases' in case order; a sweep that a single process can do runs here;
    a failing case is named and leaves the pool usable; after close the next sweep starts new processes."""
    from aselib.pipeline.sweep import WorkerPool

    cases = [5, 1, 4, 2, 3]
    with WorkerPool(2) as pool:
        assert pool.starts == 0
        first = pool.map(_pid_and_square, range(6))
        second = pool.map(_pid_and_square, range(6))
        assert [sq for _, sq in first] == [sq for _, sq in second] == [k * k for k in range(6)]
        pids = {pid for pid, _ in first + second}
        assert os.getpid() not in pids and 1 <= len(pids) <= 2 and pool.starts == 1
        for a, b in zip(pool.map(eigen_case, cases), map_cases(eigen_case, cases, workers=2)):
            assert np.array_equal(a, b)
        assert pool.map(_pid_and_square, [7]) == [(os.getpid(), 49)]       # one case: in this process
        with pytest.raises(SweepError, match=r"case 2 \(3\) failed.*three is not allowed"):
            pool.map(_fails_on_three, [1, 2, 3, 4])
        assert {pid for pid, _ in pool.map(_pid_and_square, range(4))} <= pids and pool.starts == 1
    assert pool.starts == 1
    again = {pid for pid, _ in pool.map(_pid_and_square, range(4))}
    assert pool.starts == 2 and not again & pids
    pool.close()
    assert {pid for pid, _, _ in WorkerPool(1).map(_where, range(3))} == {os.getpid()}
    with pytest.raises(SweepError, match="workers must be >= 1"):
        WorkerPool(0)


def test_a_worker_pool_whose_process_died_starts_new_ones():
    """A worker that dies breaks a process pool for good: the sweep fails naming its case, the next one starts
    new processes."""
    from aselib.pipeline.sweep import WorkerPool

    with WorkerPool(2) as pool:
        with pytest.raises(SweepError, match="case 0"):
            pool.map(_exit_abruptly, [0, 1])
        assert [sq for _, sq in pool.map(_pid_and_square, [2, 3])] == [4, 9] and pool.starts == 2
