"""The committed freshness record: what a notebook's run read, and the decision to execute it again.

The end-to-end test works in a copy of the repository (aselib, data, the lock) with notebooks of its own, so that
editing a module or a data file there touches nothing of this checkout.
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

from aselib.pipeline.freshness import Digests, ReadRecorder, build_manifest, stale_reason, write_manifest

from conftest import REPO_ROOT


def test_recorder_keeps_reads_inside_the_repository_only(tmp_path):
    root = tmp_path / "repo"
    for name in ("data/a.yaml", "data/b.yaml", "build/x.txt", ".venv/lib/y.py", "aselib/m.py", "notes.txt"):
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        (root / name).write_text(name)
    outside = tmp_path / "elsewhere.txt"
    outside.write_text("x")
    rec = ReadRecorder(root, exclude=[root / "out"])
    rec("open", (str(root / "data" / "a.yaml"), "r", os.O_RDONLY))
    rec("open", (os.fsencode(root / "data" / "b.yaml"), None, os.O_RDONLY))       # os.open, bytes path
    rec("open", (str(root / "notes.txt"), "w", os.O_WRONLY))                      # written, not read
    rec("open", (str(root / "data" / "a.yaml"), None, os.O_RDWR))                 # opened for writing too
    rec("open", (str(root / "build" / "x.txt"), "rb", os.O_RDONLY))               # run products
    rec("open", (str(root / ".venv" / "lib" / "y.py"), "rb", os.O_RDONLY))        # the environment
    rec("open", (str(outside), "r", os.O_RDONLY))
    rec("open", (3, "r", os.O_RDONLY))                                            # a file descriptor
    rec("os.scandir", (str(root / "data"),))
    rec("os.listdir", (str(root / "out"),))                                       # excluded folder
    snapshot = rec.snapshot()
    assert set(snapshot["files"]) >= {"data/a.yaml", "data/b.yaml"}
    assert not {"notes.txt", "build/x.txt", ".venv/lib/y.py"} & set(snapshot["files"])
    assert snapshot["folders"] == ["data"]


def test_recorder_sees_imports_as_modules_and_globs_as_listings(tmp_path):
    """In a real process (an audit hook stays for the process's life): an imported module is an input, the folder
    the import system searched is not; a folder the code globbed is, with the files it opened."""
    (tmp_path / "lib").mkdir()
    (tmp_path / "lib" / "helper.py").write_text("VALUE = 3\n")
    (tmp_path / "data").mkdir()
    (tmp_path / "data" / "x.yaml").write_text("k: 1\n")
    code = f"""
import json, sys
from pathlib import Path
from aselib.pipeline.freshness import install_recorder
recorder = install_recorder(Path({str(tmp_path)!r}))
sys.path.insert(0, {str(tmp_path / "lib")!r})
import helper
texts = [p.read_text() for p in sorted(Path({str(tmp_path / "data")!r}).glob("*.yaml"))]
print(json.dumps(recorder.snapshot()))
"""
    env = dict(os.environ, PYTHONPATH=str(REPO_ROOT))
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, env=env)
    assert done.returncode == 0, done.stderr
    snapshot = json.loads(done.stdout.strip().splitlines()[-1])
    assert snapshot == {"files": ["data/x.yaml", "lib/helper.py"], "folders": ["data"]}


def _manifest(root: Path, files: list[str], folders: list[str] = (), overrides: dict | None = None) -> Path:
    out = root / "figures" / "01_x"
    out.mkdir(parents=True)
    (out / "results.json").write_text("{}")
    source = root / "notebooks" / "01_x.py"
    write_manifest(out, build_manifest("01_x", source, source.read_bytes(), overrides or {},
                                       {"files": files, "folders": list(folders)}, root=root))
    return out


def test_stale_reason_names_the_input_that_changed(tmp_path):
    root = tmp_path
    for name, text in {"notebooks/01_x.py": "# %%\nx = 1\n", "data/a.yaml": "k: 1\n", "data/b.yaml": "k: 2\n",
                       "environment.lock": "numpy==2\n"}.items():
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        (root / name).write_text(text)
    out = _manifest(root, ["data/a.yaml"], ["data"])
    source = root / "notebooks" / "01_x.py"

    def reason(overrides=None):
        return stale_reason(out, source, overrides or {}, Digests(root))

    assert reason() is None
    assert reason({"x": 2}) == "other parameter overrides"
    (root / "data" / "b.yaml").write_text("k: 3\n")          # not read by this notebook
    assert reason() is None
    (root / "data" / "a.yaml").write_text("k: 9\n")
    assert reason() == "data/a.yaml changed"
    (root / "data" / "a.yaml").write_text("k: 1\n")
    assert reason() is None
    (root / "data" / "c.yaml").write_text("new\n")            # the notebook listed data/: a new file may matter
    assert reason() == "files added to or removed from data/"
    (root / "data" / "c.yaml").unlink()
    (root / "environment.lock").write_text("numpy==3\n")
    assert reason() == "environment.lock changed"
    (root / "environment.lock").write_text("numpy==2\n")
    source.write_text("# %%\nx = 2\n")
    assert reason() == "notebooks/01_x.py changed"
    (out / "inputs.json").unlink()
    assert reason() == "no inputs.json (inputs unknown)"


NOTEBOOK = '''# %% tags=["parameters"]
scale = 1.0  # a knob

# %%
import yaml

from aselib.datafile import DATA_DIR
from aselib.dynamics import {module}
from aselib.pipeline.outputs import NotebookOutputs

out = NotebookOutputs("{slug}")
with open(DATA_DIR / "{slug}.yaml", encoding="utf-8") as handle:
    value = yaml.safe_load(handle)["value"]
out.result("{slug}.value", scale * value, "-")
out.finish()
'''


def _runner(repo: Path, *args: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONPATH=str(repo))
    env.pop("ASELIB_OUTPUT_DIR", None)
    done = subprocess.run([sys.executable, "-m", "aselib.pipeline.reproduce", "--notebooks-dir",
                           str(repo / "nbs"), "-j", "2", *args], cwd=repo, env=env, capture_output=True, text=True,
                          timeout=600)
    assert done.returncode == 0, done.stdout + done.stderr
    return done


def _executed(done: subprocess.CompletedProcess) -> set[str]:
    return {line.split()[1] for line in done.stdout.splitlines() if line.startswith("[") and " ran " in line}


def test_a_change_reexecutes_exactly_the_notebooks_that_read_it(tmp_path):
    """Two notebooks, each reading its own data file and importing its own module (plus the shared outputs):
    editing one data file or one module re-executes only the notebook that read it; the lock, both; a fresh
    clone (another path, new file times) with the committed outputs executes nothing."""
    repo = tmp_path / "repo"
    shutil.copytree(REPO_ROOT / "aselib", repo / "aselib", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(REPO_ROOT / "data" / "paper", repo / "data" / "paper")
    shutil.copy(REPO_ROOT / "environment.lock", repo / "environment.lock")
    (repo / "nbs").mkdir()
    for slug, module in (("01_alpha", "atmosphere"), ("02_beta", "frames")):
        (repo / "data" / f"{slug}.yaml").write_text("value: 1.5\n")
        (repo / "nbs" / f"{slug}.py").write_text(NOTEBOOK.format(module=module, slug=slug))
    assert _executed(_runner(repo)) == {"01_alpha", "02_beta"}
    inputs = json.loads((repo / "figures" / "01_alpha" / "inputs.json").read_text())["inputs"]
    assert "data/01_alpha.yaml" in inputs and "aselib/dynamics/atmosphere.py" in inputs
    assert "data/02_beta.yaml" not in inputs and "aselib/dynamics/frames.py" not in inputs
    idle = _runner(repo)
    assert _executed(idle) == set() and "nothing to do" in idle.stdout

    (repo / "data" / "01_alpha.yaml").write_text("value: 2.5\n")
    assert _executed(_runner(repo)) == {"01_alpha"}
    assert json.loads((repo / "figures" / "01_alpha" / "results.json").read_text()
                      )["results"]["01_alpha.value"]["value"] == 2.5
    with open(repo / "aselib" / "dynamics" / "frames.py", "a") as handle:
        handle.write("# an edit\n")
    assert _executed(_runner(repo)) == {"02_beta"}
    with open(repo / "aselib" / "pipeline" / "outputs.py", "a") as handle:
        handle.write("# an edit\n")
    assert _executed(_runner(repo)) == {"01_alpha", "02_beta"}
    with open(repo / "environment.lock", "a") as handle:
        handle.write("# an edit\n")
    assert _executed(_runner(repo)) == {"01_alpha", "02_beta"}

    clone = tmp_path / "clone"   # another path, new file times, no build/ (no local cache of any kind)
    shutil.copytree(repo, clone, ignore=shutil.ignore_patterns("__pycache__", "build", ".lock"))
    for path in clone.rglob("*"):
        os.utime(path, (1, 1))
    fresh = _runner(clone)
    assert _executed(fresh) == set() and "nothing to do" in fresh.stdout


def test_the_committed_figures_are_current():
    """Every notebook's committed outputs were made from this checkout's inputs: each `figures/NN_slug/inputs.json`
    records the digests of the files its run read, and none of those files (source, aselib modules, data, ledger,
    lock) has changed since. The regeneration test compares a fresh run with `figures/` only at portable tolerances
    and would not notice an edit that moved no output beyond them; this one notices any edit made after the run."""
    from aselib.pipeline.discovery import discover

    digests = Digests(REPO_ROOT)
    stale = {}
    for notebook in discover(REPO_ROOT / "notebooks"):
        reason = stale_reason(REPO_ROOT / "figures" / notebook.slug, notebook.path, {}, digests)
        if reason is not None:
            stale[notebook.slug] = reason
    assert not stale, ("committed figures are not current (run ./ase.sh regenerate and commit figures/ and "
                       f"REPRODUCTION.md): {stale}")
