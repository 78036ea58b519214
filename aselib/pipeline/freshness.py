"""Which inputs made a notebook's outputs, recorded with them, so that a checkout knows which outputs are current.

A run of a notebook is a function of what it reads: its source, the parameter overrides, the aselib modules it
imports, the files it opens and the folders it lists inside the repository (data files, the style file, another
notebook's outputs), and the installed packages (``environment.lock``). The kernel records the last three while the
notebook runs (:func:`install_recorder`, an audit hook, :pep:`578`: it sees every ``open`` and folder listing of
Python code, however the path was built), and the runner writes them, each with its SHA-256, into
``figures/NN_slug/inputs.json`` beside the outputs. That file is committed with them, so a fresh clone knows that
its figures are current; a notebook is executed again only when one of the files it read has changed (or its source,
the lock, the overrides). If none of them changed, nothing the notebook reads can differ, so neither can its
outputs; a change that makes it read a new file is a change to a file it read.

Not seen: files read by compiled code itself (JSBSim's C++ reads its aircraft from its package, covered by the lock)
and by processes the notebook starts other than through :func:`aselib.pipeline.sweep.map_cases` (which records its
workers' reads too).

This module is imported by the runner's idle check and by every kernel: it imports nothing heavy.
"""
from __future__ import annotations

import hashlib
import json
import os
import sys
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
MANIFEST = "inputs.json"
FORMAT = 1
LOCK_FILE = "environment.lock"
# Inside the repository but not inputs: the environment (the lock stands for it), run products, caches.
_SKIPPED_PARTS = {".venv", ".git", "build", "__pycache__", ".staging", ".trash", ".ipynb_checkpoints"}
_WRITE_MODES = set("wax+")
# The runner's own machinery, imported by kernels and workers but not by what a notebook computes.
RUNNER_MODULES = {"aselib/pipeline/freshness.py", "aselib/pipeline/execute.py", "aselib/pipeline/reproduce.py",
                  "aselib/pipeline/discovery.py"}


def _relative(path: Path, root: Path) -> str:
    try:
        return path.relative_to(root).as_posix()
    except ValueError:
        return path.as_posix()


def _absolute(name: str, root: Path) -> Path:
    path = Path(name)
    return path if path.is_absolute() else root / path


def file_digest(path: Path) -> str:
    """SHA-256 of a file's bytes.

    Parameters
    ----------
    path : pathlib.Path
        The file.

    Returns
    -------
    str
        The hexadecimal digest.
    """
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def listing_digest(path: Path) -> str:
    """SHA-256 of a folder's sorted entry names (what a glob over it can see).

    Parameters
    ----------
    path : pathlib.Path
        The folder.

    Returns
    -------
    str
        The hexadecimal digest of its entry names, one a line.
    """
    names = sorted(entry.name for entry in os.scandir(path))
    return hashlib.sha256("\n".join(names).encode()).hexdigest()


class ReadRecorder:
    """Collects the files opened for reading and the folders listed under `root` (skipping .venv, build, ...).

    Installed once per kernel by :func:`install_recorder`; an audit hook cannot be removed, so the recorder lives
    as long as its process (a fresh kernel per notebook).

    Parameters
    ----------
    root : pathlib.Path
        Only reads under this folder (the repository) are recorded, relative to it.
    exclude : list of pathlib.Path, optional
        Folders under `root` whose reads are ignored.
    """

    def __init__(self, root: Path, exclude: list[Path] = ()):
        self.root = Path(os.path.realpath(root))
        self._prefix = str(self.root) + os.sep
        self._exclude = [os.path.realpath(p) + os.sep for p in exclude]
        self.files: set[str] = set()
        self.folders: set[str] = set()

    def _inside(self, path) -> str | None:
        if isinstance(path, bytes):
            path = os.fsdecode(path)
        elif not isinstance(path, str):
            try:
                path = os.fspath(path)
            except TypeError:  # a file descriptor
                return None
            if isinstance(path, bytes):
                path = os.fsdecode(path)
        path = os.path.abspath(path)
        if not path.startswith(self._prefix) or any(path.startswith(p) for p in self._exclude):
            return None
        relative = path[len(self._prefix):]
        if _SKIPPED_PARTS.intersection(relative.split(os.sep)):
            return None
        return relative

    def __call__(self, event: str, args: tuple) -> None:
        if event == "open":
            path, mode, flags = args
            if isinstance(mode, str):
                if _WRITE_MODES.intersection(mode):
                    return
            elif flags is not None and flags & os.O_ACCMODE != os.O_RDONLY:
                return
            relative = self._inside(path)
            if relative is not None and not relative.endswith((".py", ".pyc")):  # modules: see `modules`
                self.files.add(relative)
        elif event in ("os.listdir", "os.scandir"):
            relative = self._inside(args[0] if args and args[0] is not None else ".")
            if relative is not None and not _listed_by_the_import_system():
                self.folders.add(relative)

    def modules(self) -> set[str]:
        """The Python source files under the root of every module imported so far in this process.

        Returns
        -------
        set of str
            Their paths relative to the root (the runner's own modules left out).
        """
        found = set()
        for module in list(sys.modules.values()):
            name = getattr(module, "__file__", None)
            if name and name.endswith(".py"):
                relative = self._inside(name)
                if relative is not None and relative not in RUNNER_MODULES:
                    found.add(relative)
        return found

    def snapshot(self) -> dict[str, list[str]]:
        """What was read so far: {'files': [...], 'folders': [...]} (paths relative to the root, sorted).

        Returns
        -------
        dict of str to list of str
            ``"files"`` (files read, modules imported) and ``"folders"`` (folders listed), those that still exist.
        """
        files = {f for f in self.files | self.modules() if os.path.isfile(self.root / f)}
        folders = {d for d in self.folders if os.path.isdir(self.root / d)}
        return {"files": sorted(files), "folders": sorted(folders)}

    def merge(self, snapshot: dict) -> None:
        """Add what another process (a sweep worker) read.

        Parameters
        ----------
        snapshot : dict
            A :meth:`snapshot` of the other process.
        """
        self.files.update(snapshot.get("files", ()))
        self.folders.update(snapshot.get("folders", ()))


def _listed_by_the_import_system() -> bool:
    """Whether the folder listing under way is importlib's (its path finder lists every folder it searches): the
    modules found are recorded as modules; the listing itself is not an input."""
    frame = sys._getframe(2)
    while frame is not None:
        if frame.f_code.co_filename.startswith("<frozen importlib"):
            return True
        frame = frame.f_back
    return False


_RECORDER: ReadRecorder | None = None
RECORD_ENV = "ASELIB_RECORD_READS"


def install_recorder(root: Path = REPO_ROOT, exclude: list[Path] = ()) -> ReadRecorder:
    """Start recording this process's reads under `root` (once per process; later calls return the same).

    Parameters
    ----------
    root : pathlib.Path, optional
        Folder whose reads are recorded. Default the repository root.
    exclude : list of pathlib.Path, optional
        Folders under `root` that are not recorded.

    Returns
    -------
    ReadRecorder
        The process's recorder (the existing one when already installed; then the arguments are ignored).
    """
    global _RECORDER
    if _RECORDER is None:
        _RECORDER = ReadRecorder(root, exclude)
        sys.addaudithook(_RECORDER)
    return _RECORDER


def recorder() -> ReadRecorder | None:
    """The recorder of this process, if the runner asked for one (kernels, sweep workers).

    Returns
    -------
    ReadRecorder or None
        The recorder, installed on first call when the runner's ``ASELIB_RECORD_READS`` variable names a root; None
        outside a recorded process.
    """
    if _RECORDER is None and os.environ.get(RECORD_ENV):
        install_recorder(Path(os.environ[RECORD_ENV]))
    return _RECORDER


def write_reads(path: str) -> None:
    """Called by the runner in the kernel after the notebook's last cell: what it read, as JSON.

    Parameters
    ----------
    path : str
        The JSON file to write (the recorder's :meth:`ReadRecorder.snapshot`).

    Raises
    ------
    RuntimeError
        If this process records no reads.
    """
    rec = recorder()
    if rec is None:
        raise RuntimeError("no read recorder in this kernel")
    Path(path).write_text(json.dumps(rec.snapshot(), indent=1) + "\n", encoding="utf-8")


# -- the manifest ------------------------------------------------------------------------------------------
def build_manifest(notebook: str, source_path: Path, source_bytes: bytes, overrides: dict, reads: dict,
                   root: Path = REPO_ROOT) -> dict:
    """The inputs.json of one run: every input with its digest (the notebook source as it was run).

    Parameters
    ----------
    notebook : str
        The notebook's slug.
    source_path : pathlib.Path
        Its source file.
    source_bytes : bytes
        The source as it was run (its digest is recorded, not that of the file now).
    overrides : dict
        The parameter overrides of the run.
    reads : dict
        What the kernel read (:meth:`ReadRecorder.snapshot`).
    root : pathlib.Path, optional
        Repository root the paths are relative to. Default the repository.

    Returns
    -------
    dict
        The manifest: format, notebook, sorted overrides, ``inputs`` (path -> SHA-256: the source,
        ``environment.lock``, every file read) and ``listed_folders`` (path -> digest of its listing).
    """
    inputs = {_relative(Path(source_path), root): hashlib.sha256(source_bytes).hexdigest()}
    lock = root / LOCK_FILE
    if lock.is_file():
        inputs[LOCK_FILE] = file_digest(lock)
    for name in reads.get("files", ()):
        path = _absolute(name, root)
        if path.is_file():
            inputs[name] = file_digest(path)
    folders = {name: listing_digest(_absolute(name, root)) for name in reads.get("folders", ())
               if _absolute(name, root).is_dir()}
    return {"format": FORMAT, "notebook": notebook, "overrides": dict(sorted(overrides.items())),
            "inputs": dict(sorted(inputs.items())), "listed_folders": dict(sorted(folders.items()))}


def write_manifest(folder: Path, manifest: dict) -> None:
    """Write a run's manifest as ``inputs.json`` in its output folder (sorted keys, one-space indent).

    Parameters
    ----------
    folder : pathlib.Path
        The notebook's output folder.
    manifest : dict
        As :func:`build_manifest` returns it.
    """
    (Path(folder) / MANIFEST).write_text(json.dumps(manifest, indent=1, sort_keys=True) + "\n", encoding="utf-8")


def read_manifest(folder: Path) -> dict | None:
    """The manifest (``inputs.json``) of an output folder, if it has one in the current format.

    Parameters
    ----------
    folder : pathlib.Path
        The notebook's output folder.

    Returns
    -------
    dict or None
        The manifest; None when the file is missing, unreadable or of another format.
    """
    try:
        manifest = json.loads((Path(folder) / MANIFEST).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return manifest if isinstance(manifest, dict) and manifest.get("format") == FORMAT else None


class Digests:
    """File and folder digests computed at most once per runner invocation (many notebooks share inputs).

    Parameters
    ----------
    root : pathlib.Path, optional
        Repository root the names are relative to. Default the repository.
    """

    def __init__(self, root: Path = REPO_ROOT):
        self.root = root
        self._files: dict[str, str | None] = {}
        self._folders: dict[str, str | None] = {}

    def file(self, name: str) -> str | None:
        """SHA-256 of a file named relative to the root, computed once.

        Parameters
        ----------
        name : str
            Path relative to the root.

        Returns
        -------
        str or None
            The digest; None when the file does not exist.
        """
        if name not in self._files:
            path = _absolute(name, self.root)
            self._files[name] = file_digest(path) if path.is_file() else None
        return self._files[name]

    def folder(self, name: str) -> str | None:
        """Digest of a folder's listing (:func:`listing_digest`), computed once.

        Parameters
        ----------
        name : str
            Path relative to the root.

        Returns
        -------
        str or None
            The digest; None when the folder does not exist.
        """
        if name not in self._folders:
            path = _absolute(name, self.root)
            self._folders[name] = listing_digest(path) if path.is_dir() else None
        return self._folders[name]


def stale_reason(folder: Path, source_path: Path, overrides: dict, digests: Digests) -> str | None:
    """Why the outputs in `folder` are not current (None when they are): the first input that differs.

    Parameters
    ----------
    folder : pathlib.Path
        The notebook's output folder.
    source_path : pathlib.Path
        The notebook source that would be run.
    overrides : dict
        The parameter overrides of this run.
    digests : Digests
        Digests of the current inputs (shared between notebooks).

    Returns
    -------
    str or None
        A short reason (no outputs, no or another-format manifest, other overrides, another source, a changed or
        removed input, a changed folder listing); None when every recorded input is unchanged.
    """
    if not (Path(folder) / "results.json").is_file():
        return "no outputs"
    manifest = read_manifest(folder)
    if manifest is None:
        return f"no {MANIFEST} (inputs unknown)"
    if manifest.get("overrides", {}) != dict(sorted(overrides.items())):
        return "other parameter overrides"
    inputs = manifest.get("inputs", {})
    source = _relative(Path(source_path), digests.root)
    if source not in inputs:
        return f"made from another notebook source than {source}"
    if LOCK_FILE not in inputs and (digests.root / LOCK_FILE).is_file():
        return f"{LOCK_FILE} not recorded"
    for name, digest in inputs.items():
        now = digests.file(name)
        if now != digest:
            return f"{name} {'changed' if now else 'removed'}"
    for name, digest in manifest.get("listed_folders", {}).items():
        if digests.folder(name) != digest:
            return f"files added to or removed from {name}/"
    return None
