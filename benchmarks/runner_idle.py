"""Benchmark (not a test): wall time of a runner invocation with nothing to do. Budget: under 2 s.

    .venv/bin/python benchmarks/runner_idle.py                 # figures/ as committed (must be current)
    .venv/bin/python benchmarks/runner_idle.py --upper-bound   # a scratch copy of figures/ whose inputs.json list
                                                               # every file of aselib/, data/ and the lock

The first form is what a user of a fresh clone meets (`./ase.sh regenerate` also checks the environment's stamp,
timed separately). It needs figures/ to carry an inputs.json per notebook, written by the runner. The second form
measures the decision's cost with the largest possible input set (every notebook "read" every file), in a scratch
folder; it does not touch figures/. Each form runs the runner `--repeat` times in a fresh interpreter and prints
the median and worst wall time; a run that executed anything is reported as such, not timed. ``--quick``: the
second form (a scratch copy, so it never executes a notebook even when figures/ is stale), two runs each; the last
line prints the idle run's wall time as a multiple of a bare interpreter start.
"""
from __future__ import annotations

import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def upper_bound_figures(scratch: Path) -> Path:
    """A copy of figures/ whose manifests name every file under aselib/ and data/, and the lock."""
    from aselib.pipeline.discovery import discover
    from aselib.pipeline.freshness import build_manifest, write_manifest

    out = scratch / "figures"
    shutil.copytree(ROOT / "figures", out, ignore=shutil.ignore_patterns(".lock", ".staging", ".trash"))
    shutil.copy(ROOT / "REPRODUCTION.md", out / "REPRODUCTION.md")   # present: an idle run does not rewrite it
    files = sorted(p.relative_to(ROOT).as_posix() for folder in ("aselib", "data")
                   for p in (ROOT / folder).rglob("*") if p.is_file() and "__pycache__" not in p.parts)
    folders = sorted({str(Path(f).parent) for f in files})
    for nb in discover(ROOT / "notebooks"):
        write_manifest(out / nb.slug, build_manifest(nb.slug, nb.path, nb.path.read_bytes(), {},
                                                     {"files": files, "folders": folders}))
    return out


def _cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def time_runs(command: list[str], repeat: int) -> tuple[list[float], list[float]]:
    """Wall and CPU seconds of `repeat` idle runs (CPU time barely depends on what else the machine runs)."""
    seconds, cpu = [], []
    for _ in range(repeat):
        start, cpu0 = time.perf_counter(), _cpu()
        done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
        elapsed = time.perf_counter() - start
        if done.returncode != 0 or "nothing to do" not in done.stdout:
            raise SystemExit(f"not an idle run (exit {done.returncode}):\n{done.stdout}{done.stderr}")
        seconds.append(elapsed)
        cpu.append(_cpu() - cpu0)
    return seconds, cpu


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--upper-bound", action="store_true", help="every notebook depends on every file")
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--quick", action="store_true", help="--upper-bound with two runs each")
    args = parser.parse_args()
    if args.quick:
        args.repeat, args.upper_bound = 2, True
    runner = [sys.executable, "-m", "aselib.pipeline.reproduce"]
    with tempfile.TemporaryDirectory() as scratch:
        if args.upper_bound:
            out = upper_bound_figures(Path(scratch))
            command, label = runner + ["--out", str(out)], "idle run, every file an input of every notebook"
        else:
            command, label = runner, "idle run on figures/"
        seconds, cpu = time_runs(command, args.repeat)
    bare = time_runs_bare(args.repeat)
    print(f"{label}: wall median {statistics.median(seconds):.2f} s, worst {max(seconds):.2f} s; CPU median "
          f"{statistics.median(cpu):.2f} s ({args.repeat} runs); the interpreter alone (python -c pass): wall "
          f"median {statistics.median(bare):.2f} s; load average {os.getloadavg()[0]:.1f}")
    if (ROOT / "ase.sh").is_file() and os.access(ROOT / "ase.sh", os.X_OK) and not args.upper_bound \
            and not args.quick:
        start = time.perf_counter()
        subprocess.run([str(ROOT / "ase.sh"), "regenerate"], cwd=ROOT, capture_output=True, text=True)
        print(f"./ase.sh regenerate (environment stamp check + idle run): {time.perf_counter() - start:.2f} s")
    print(f"runner idle run ({label}): {statistics.median(seconds) / statistics.median(bare):.1f}x a bare "
          f"interpreter start (wall medians; budget 2 s: {'met' if max(seconds) < 2 else 'NOT met'})")


def time_runs_bare(repeat: int) -> list[float]:
    seconds = []
    for _ in range(repeat):
        start = time.perf_counter()
        subprocess.run([sys.executable, "-c", "pass"], cwd=ROOT)
        seconds.append(time.perf_counter() - start)
    return seconds


if __name__ == "__main__":
    main()
