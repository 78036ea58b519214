"""The runner: selection, parameter validation, atomic outputs, failure reports, interrupts, progress, overrides,
and the committed freshness record (a notebook re-executes exactly when something it read changed)."""
from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from aselib.pipeline.discovery import NotebookError, bind_overrides, discover, parameters_cell_sources, \
    read_parameters, select
from aselib.pipeline.reproduce import override_folder

from conftest import FIXTURE_NOTEBOOKS, REPO_ROOT, run_runner

NB = ["--notebooks-dir", str(FIXTURE_NOTEBOOKS)]


def snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def no_debris(out: Path) -> bool:
    return not (out / ".staging").exists() and not (out / ".trash").exists()


@pytest.fixture(scope="module")
def first_run(tmp_path_factory) -> Path:
    """One run of the fixture notebooks (one worker) into a folder of this module's own; never written to again."""
    out = tmp_path_factory.mktemp("first-run") / "out"
    done = run_runner(*NB, "--out", str(out), "-j", "1")
    assert done.returncode == 0, done.stderr
    return out


@pytest.fixture
def populated(first_run, tmp_path) -> Path:
    """An output folder with current outputs of the fixture notebooks: a copy of `first_run` (its freshness records
    are file digests, so a copy elsewhere is as current as the folder it was run into)."""
    out = tmp_path / "out"
    shutil.copytree(first_run, out, symlinks=True)
    return out


def test_discovery_reads_parameter_defaults():
    notebooks = discover(FIXTURE_NOTEBOOKS)
    assert [nb.slug for nb in notebooks] == ["01_tiny", "02_other"]
    assert notebooks[0].parameters == {"amplitude": 1.0, "fail": False, "sleep_seconds": 0.0, "label": "sine"}
    assert [nb.slug for nb in select(notebooks, ["02"])] == ["02_other"]
    with pytest.raises(NotebookError, match="no notebook '07'"):
        select(notebooks, ["07"])


def test_every_project_notebook_has_a_valid_parameters_cell():
    for notebook in discover(REPO_ROOT / "notebooks"):
        assert notebook.parameters, f"{notebook.slug} has no parameters cell"


def test_parameters_cell_with_code_is_rejected(tmp_path):
    path = tmp_path / "05_bad.py"
    path.write_text('# %% tags=["parameters"]\nx = 1\ny = compute()\n')
    with pytest.raises(NotebookError, match="line 2"):
        read_parameters(path)


def test_override_types_are_checked():
    notebooks = discover(FIXTURE_NOTEBOOKS)
    assert bind_overrides(notebooks, [("amplitude", "2")])["01_tiny"] == {"amplitude": 2.0}
    assert bind_overrides(notebooks, [("label", "cosine")])["01_tiny"] == {"label": "cosine"}
    with pytest.raises(NotebookError, match="expects float"):
        bind_overrides(notebooks, [("amplitude", "'big'")])
    with pytest.raises(NotebookError, match="expects bool"):
        bind_overrides(notebooks, [("fail", "1")])
    with pytest.raises(NotebookError, match="expects int"):
        bind_overrides(notebooks, [("count", "2.5")])
    with pytest.raises(NotebookError, match="not in the parameters cell"):
        bind_overrides(notebooks, [("amplitud", "2")])


def test_bad_command_lines_exit_2_before_any_kernel_starts(tmp_path):
    for args in (["-p", "amplitude", "'big'"], ["-p", "nope", "1"], ["09"]):
        start = time.perf_counter()
        done = run_runner(*NB, "--out", str(tmp_path / "x"), *args)
        assert done.returncode == 2 and "error:" in done.stderr
        assert time.perf_counter() - start < 15  # no notebook ran (a kernel start alone is ~1 s each)
        assert not (tmp_path / "x").exists()


def test_overrides_never_write_to_figures(tmp_path):
    done = run_runner(*NB, "-p", "amplitude", "2", "--out", str(REPO_ROOT / "figures"))
    assert done.returncode == 2 and "never written to figures/" in done.stderr


def test_failing_notebook_keeps_previous_outputs_and_names_the_cell(populated):
    before = snapshot(populated)
    done = run_runner(*NB, "01", "--out", str(populated), "--force", "-p", "fail", "True")
    assert done.returncode == 1
    assert "FAILED 01_tiny" in done.stderr and "RuntimeError: asked to fail" in done.stderr
    # named by its number and the line that raised (the cell's first line is the unrelated time.sleep)
    assert 'cell 5, line 3 (raise RuntimeError("asked to fail"))' in done.stderr
    assert snapshot(populated) == before and no_debris(populated)


def _ignore_sigint() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)


@pytest.mark.parametrize("inherited, selection, signum", [
    ("default", ["01"], signal.SIGINT),
    # A background job of a non-interactive shell (`cmd &`, nohup, some CI launchers) starts with SIGINT ignored,
    # and Python then installs no KeyboardInterrupt handler: the runner used to run on to the end and exit 0 (the
    # lost Ctrl-C). This case provokes that deterministically.
    ("ignored", ["01"], signal.SIGINT),
    ("ignored", [], signal.SIGINT),        # two notebooks, two workers
    ("default", [], signal.SIGTERM),
])
def test_interrupted_run_leaves_previous_outputs_and_no_staging(populated, inherited, selection, signum):
    before = snapshot(populated)
    env = dict(os.environ)
    env.pop("ASELIB_OUTPUT_DIR", None)
    proc = subprocess.Popen([sys.executable, "-m", "aselib.pipeline.reproduce", *NB, *selection, "--out",
                             str(populated), "--force", "-j", "2", "-p", "sleep_seconds", "30"], cwd=REPO_ROOT,
                            env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=_ignore_sigint if inherited == "ignored" else None)
    deadline = time.time() + 90
    while time.time() < deadline and not any((populated / ".staging").glob("01_tiny*/curve.png")):
        time.sleep(0.1)  # wait until the notebook has written part of its outputs
    assert any((populated / ".staging").glob("01_tiny*/curve.png")), "the notebook never started writing"
    sent = time.time()
    proc.send_signal(signum)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert time.time() - sent < 10      # not the 30 s the cell sleeps
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and "previous outputs are intact" in lines[0] and "Traceback" not in err, err
    assert snapshot(populated) == before and no_debris(populated)
    assert not list(populated.glob("01_tiny--*")), "an interrupted override run left a folder"


def _alive(pid: int) -> bool:
    """Whether a process runs (a zombie waiting for its reaper counts as gone)."""
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (FileNotFoundError, ProcessLookupError):
        return False
    return state != "Z"


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT])
def test_a_stopped_run_leaves_no_kernel_or_sweep_worker_behind(tmp_path, signum):
    # The kernel and the two sweep workers of a notebook busy in map_cases write their process ids; after the stop
    # none of them may still run (the sweep workers used to run on as orphans until their case ended).
    pid_file = tmp_path / "pid"
    env = dict(os.environ)
    env.pop("ASELIB_OUTPUT_DIR", None)
    proc = subprocess.Popen([sys.executable, "-m", "aselib.pipeline.reproduce", "--notebooks-dir",
                             str(FIXTURE_NOTEBOOKS.parent / "interrupt_notebooks"), "--out", str(tmp_path / "out"),
                             "--force", "-j", "1", "-p", "pid_file", repr(str(pid_file))], cwd=REPO_ROOT, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    files = [pid_file, pid_file.with_name("pid.0"), pid_file.with_name("pid.1")]
    deadline = time.time() + 120
    while time.time() < deadline and not all(f.exists() and f.read_text() for f in files):
        time.sleep(0.1)
    assert all(f.exists() for f in files), "the notebook's sweep never started"
    pids = [int(f.read_text()) for f in files]
    assert all(_alive(pid) for pid in pids)
    proc.send_signal(signum)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    deadline = time.time() + 10
    while time.time() < deadline and any(_alive(pid) for pid in pids):
        time.sleep(0.1)
    survivors = [pid for pid in pids if _alive(pid)]
    for pid in survivors:
        os.kill(pid, signal.SIGKILL)
    assert not survivors, f"processes {survivors} (of kernel {pids[0]}, workers {pids[1:]}) outlived the stopped run"


# Kills the worker that runs the kernel, then writes (as a notebook mid-cell would) a moment later, next to `out/`.
KILL_OWN_WORKER = """import os, pathlib, signal
survivor = pathlib.Path(os.environ["ASELIB_OUTPUT_DIR"]).parents[2] / "kernel-outlived-worker"
os.kill(os.getppid(), signal.SIGKILL)
time.sleep(0.2)
survivor.write_text("this kernel ran on after its worker died")
"""


def test_killed_worker_leaves_previous_outputs(populated, tmp_path):
    """A notebook that kills its own worker process: the run fails, nothing is half-written, the kernel dies too."""
    killer = tmp_path / "notebooks"
    killer.mkdir()
    for source in FIXTURE_NOTEBOOKS.glob("*.py"):
        text = source.read_text()
        if source.name == "01_tiny.py":
            text = text.replace("time.sleep(sleep_seconds)", KILL_OWN_WORKER)
        (killer / source.name).write_text(text)
    before = snapshot(populated / "01_tiny")
    done = run_runner("--notebooks-dir", str(killer), "--out", str(populated), "--force", "-j", "2")
    assert done.returncode == 1 and "01_tiny" in done.stderr and "worker process died" in done.stderr
    time.sleep(1.5)  # ipykernel's own parent poll (1 s) is too slow: a kernel alive in that second writes debris
    assert not (tmp_path / "kernel-outlived-worker").exists()
    assert snapshot(populated / "01_tiny") == before and no_debris(populated)


def test_two_runs_give_identical_files(first_run, tmp_path):
    # the module's first run had one worker, this one two: the files may depend on neither
    second = tmp_path / "b"
    assert run_runner(*NB, "--out", str(second), "-j", "2").returncode == 0
    a, b = snapshot(first_run), snapshot(second)
    a.pop(".lock"), b.pop(".lock")
    assert a.keys() == b.keys() and "01_tiny/curve.png" in a
    for name in a:  # tables, results.json, arrays and PNG pixels: byte for byte
        assert a[name] == b[name], name


def test_unchanged_inputs_are_cached_and_force_reruns(populated):
    again = run_runner(*NB, "--out", str(populated))
    assert again.returncode == 0 and "nothing to do" in again.stdout and "ran" not in again.stdout
    forced = run_runner(*NB, "01", "--out", str(populated), "--force")
    assert forced.returncode == 0 and "01_tiny" in forced.stdout and "ran" in forced.stdout


def test_outputs_record_what_the_run_read(populated):
    manifest = json.loads((populated / "01_tiny" / "inputs.json").read_text())
    inputs = manifest["inputs"]
    assert "tests/fixtures/notebooks/01_tiny.py" in inputs and "environment.lock" in inputs
    assert "aselib/pipeline/outputs.py" in inputs and "aselib/pipeline/style/aselib.mplstyle" in inputs
    assert "aselib/pipeline/reproduce.py" not in inputs        # the runner's machinery is not an input
    assert manifest["overrides"] == {} and "data/paper" in manifest["listed_folders"]
    assert all(name.startswith("data/paper/") for name in inputs if name.startswith("data/"))


def test_idle_run_imports_no_kernel_machinery(populated):
    """With nothing to do, the runner decides from file digests alone: no jupytext, nbformat, nbclient, numpy."""
    code = ("import sys; from aselib.pipeline.reproduce import main; code = main(sys.argv[1:]); "
            "heavy = sorted(m for m in sys.modules if m.split('.')[0] in "
            "{'jupytext', 'nbformat', 'nbclient', 'jupyter_client', 'zmq', 'numpy', 'jsonschema', 'yaml'}); "
            "print('HEAVY', heavy); sys.exit(code)")
    done = subprocess.run([sys.executable, "-c", code, *NB, "--out", str(populated)], cwd=REPO_ROOT,
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 0 and "nothing to do" in done.stdout, done.stdout + done.stderr
    assert "HEAVY []" in done.stdout, done.stdout


def test_override_runs_get_their_own_folder_and_state_the_overrides(populated):
    before = snapshot(populated / "01_tiny")
    for amplitude in ("2", "3"):
        done = run_runner(*NB, "01", "--out", str(populated), "-p", "amplitude", amplitude)
        assert done.returncode == 0, done.stderr
    assert snapshot(populated / "01_tiny") == before          # the default run's folder is untouched
    for amplitude in (2.0, 3.0):
        folder = populated / override_folder("01_tiny", {"amplitude": amplitude})
        assert folder.name == f"01_tiny--amplitude={amplitude}"
        results = json.loads((folder / "results.json").read_text())
        assert results["overrides"] == {"amplitude": amplitude}
        assert results["results"]["tiny.peak"]["value"] == pytest.approx(amplitude)
        assert f"parameters overridden: amplitude = {amplitude}" in (folder / "numbers.md").read_text()
        assert json.loads((folder / "inputs.json").read_text())["overrides"] == {"amplitude": amplitude}
    again = run_runner(*NB, "01", "--out", str(populated), "-p", "amplitude", "2")
    assert "nothing to do" in again.stdout                    # each study is current in its own folder


def test_override_folder_names():
    assert override_folder("06_x", {}) == "06_x"
    assert override_folder("06_x", {"r": 10.0, "a": True}) == "06_x--a=True,r=10.0"
    long = override_folder("06_x", {"weights": list(range(40))})
    assert long.startswith("06_x--overrides-") and len(long) < 40
    assert override_folder("06_x", {"label": "a/b"}) != override_folder("06_x", {"label": "a_b"})


def test_progress_lines_name_the_cell_and_the_time_left(tmp_path):
    out = tmp_path / "out"
    args = [*NB, "01", "--out", str(out), "-p", "sleep_seconds", "5", "--progress-seconds", "1.5"]
    first = run_runner(*args)
    assert first.returncode == 0, first.stderr
    assert "01_tiny                      started" in first.stdout
    progress = [line for line in first.stdout.splitlines() if "cell 5/6 (time.sleep(sleep_seconds))" in line]
    assert progress, first.stdout
    again = run_runner(*args, "--force")                      # now the previous run's cell timings are known
    assert any("cell 5/6" in line and "s left" in line for line in again.stdout.splitlines()), again.stdout
    assert "Unable to parse" not in first.stdout + first.stderr + again.stdout + again.stderr


def test_parameters_cell_is_read_as_jupytext_reads_it():
    """The runner reads parameters cells without jupytext (start-up time); on every notebook it agrees with it."""
    import jupytext

    for path in sorted((REPO_ROOT / "notebooks").glob("*.py")) + sorted(FIXTURE_NOTEBOOKS.glob("*.py")):
        cells = [c.source for c in jupytext.read(path).cells if "parameters" in c.metadata.get("tags", [])]
        assert parameters_cell_sources(path.read_text()) == cells, path.name
    text = '# %% [markdown] tags=["parameters"]\n# not code\n\n# %% tags=["parameters", "x"]\na = 1\n\n\n# %%\nb = 2\n'
    assert parameters_cell_sources(text) == ["a = 1"]


def test_without_timing_history_the_largest_notebook_starts_first(tmp_path):
    """A fresh clone (CI) has no durations: the source size stands in, so a long notebook is not left to the end."""
    nbdir = tmp_path / "nbs"
    shutil.copytree(FIXTURE_NOTEBOOKS, nbdir)
    other = nbdir / "02_other.py"
    other.write_text(other.read_text() + "\n# padding that makes this source the larger one\n" + "# " + "x" * 4000
                     + "\n")
    done = run_runner("--notebooks-dir", str(nbdir), "--out", str(tmp_path / "out"), "-j", "1")
    assert done.returncode == 0, done.stderr
    lines = [line for line in done.stdout.splitlines() if line.startswith("[")]
    assert lines[0].startswith("[1/2] 02_other"), done.stdout
