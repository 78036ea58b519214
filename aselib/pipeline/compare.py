"""Compare a regenerated output folder with the committed `figures/`: arrays first, then numbers, then pixels.

    python -m aselib.pipeline.compare /tmp/regen            # against figures/, all notebooks found in both
    python -m aselib.pipeline.compare /tmp/regen 06 07
    python -m aselib.pipeline.compare --strict /tmp/regen   # the same-machine tolerances

Two sets of tolerances, stated once and used by the comparison tests.

**Portable** (the default, what the tests use): the committed figures are regenerated on other machines, whose
round-off differs, and adaptive ODE solvers then take other steps. Measured between two machine types of this
project (2026-12-17): notebook 07's ONERA limit-cycle time histories differ pointwise by up to 1.9 % of their
scale, its scalar results by up to 2e-4 relative; round-off-sized arrays (identities checked to 1e-15) differ
entirely. So:

* arrays in `.npz`: |new - committed| <= 1e-6 |committed| + 0.02 * (largest magnitude of the committed array);
* numbers in `results.json` and in table cells: relative 1e-3 (absolute 1e-12 below that);
* PNG pixels: RMS difference at most 2.0, checked when the figure's arrays agree at the strict tolerances (then a
  pixel change is a rendering change); when its data moved within the portable tolerance the pixels follow the
  data and are not compared;
* statuses, ids, file sets and table shapes: exactly.

A notebook whose outputs vary more between machines declares it, with the measured reason
(``NotebookOutputs.cross_machine_tolerance``, saved in its committed results.json): its rtol then replaces both
portable numbers when it is looser. Outputs that round-off alone moves beyond any useful tolerance (twin runs that
part, measured in the notebook) are declared by name (``NotebookOutputs.round_off_sensitive``): the portable
comparison checks only their structure (array names, shapes, finiteness; table shape and text; result statuses).

**Strict** (same machine type): arrays numpy.allclose with rtol 1e-6 and atol 1e-9 times the largest magnitude;
numbers rtol 1e-6 (a table cell may also differ by one unit of its last printed digit); pixels RMS <= 2.0 (a 1 %
data change gives about 3.5, measured on this project's figures when the tolerance was set).
"""
from __future__ import annotations

import csv
import io
import json
import math
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from aselib.datafile import REPO_ROOT

ARRAY_RTOL, ARRAY_ATOL_SCALE = 1e-6, 1e-9            # strict
NUMBER_RTOL = 1e-6
PORTABLE_ATOL_SCALE = 0.02                           # portable: 2 % of the array's scale
PORTABLE_NUMBER_RTOL = 1e-3
PIXEL_RMS_TOL = 2.0
IGNORED = {".lock", "inputs.json"}   # inputs.json: what the run read (aselib.pipeline.freshness), not an output


@dataclass
class Comparison:
    """Differences between one regenerated notebook folder and its committed reference.

    Attributes
    ----------
    notebook : str
        The notebook folder's name (``NN_slug``).
    problems : list of str
        Each difference found, naming the file and the entry.
    checked : int
        Number of output files compared.
    ok : bool
        No problem found (property).
    """

    notebook: str
    problems: list[str] = field(default_factory=list)
    checked: int = 0

    @property
    def ok(self) -> bool:
        return not self.problems


def _close(a: float, b: float, rtol: float = NUMBER_RTOL) -> bool:
    return math.isclose(a, b, rel_tol=rtol, abs_tol=1e-12)


def declared_tolerance(ref_dir: Path) -> float:
    """The cross-machine rtol a committed notebook folder declares in results.json (0 when none).

    Parameters
    ----------
    ref_dir : pathlib.Path
        The committed notebook folder.

    Returns
    -------
    float
        Its declared ``cross_machine_tolerance`` rtol; 0 when it declares none or has no results.json.
    """
    path = ref_dir / "results.json"
    if not path.exists():
        return 0.0
    declared = json.loads(path.read_text()).get("cross_machine_tolerance")
    return float(declared["rtol"]) if declared else 0.0


def declared_sensitive(ref_dir: Path) -> set[str]:
    """Names of the outputs a committed notebook folder declares round-off sensitive (NotebookOutputs.
    round_off_sensitive): the portable comparison checks only their structure.

    Parameters
    ----------
    ref_dir : pathlib.Path
        The committed notebook folder.

    Returns
    -------
    set of str
        The declared names (array files, tables, result ids); empty when none.
    """
    path = ref_dir / "results.json"
    if not path.exists():
        return set()
    return set(json.loads(path.read_text()).get("round_off_sensitive", {}))


def compare_arrays(new: Path, ref: Path, strict: bool = True, loosen: float = 0.0,
                   structure_only: bool = False) -> list[str]:
    """Compare the arrays of a regenerated ``.npz`` with the committed one, key by key.

    Parameters
    ----------
    new : pathlib.Path
        The regenerated file.
    ref : pathlib.Path
        The committed file of the same name.
    strict : bool, optional
        Same-machine tolerances (default) or the portable ones (module docstring).
    loosen : float, optional
        The folder's declared cross-machine rtol, used as the portable absolute scale when it is larger. Default 0.
    structure_only : bool, optional
        Compare only shapes and where the entries are not finite (a declared round-off-sensitive output).

    Returns
    -------
    list of str
        One line per difference (keys, shape, finiteness, largest absolute difference against the array's scale).
    """
    atol_scale = ARRAY_ATOL_SCALE if strict else max(PORTABLE_ATOL_SCALE, loosen)
    problems = []
    with np.load(new) as a, np.load(ref) as b:
        if set(a.files) != set(b.files):
            return [f"{ref.name}: arrays {sorted(a.files)} != committed {sorted(b.files)}"]
        for key in b.files:
            x, y = a[key], b[key]
            if x.shape != y.shape:
                problems.append(f"{ref.name}[{key}]: shape {x.shape} != committed {y.shape}")
                continue
            if structure_only:
                if y.dtype.kind in "fc" and not np.array_equal(np.isfinite(x), np.isfinite(y)):
                    problems.append(f"{ref.name}[{key}]: non-finite entries differ from the committed ones")
                continue
            if y.dtype.kind in "biufc":
                scale = float(np.max(np.abs(y))) if y.size and np.all(np.isfinite(y)) else 0.0
                if not np.allclose(x, y, rtol=ARRAY_RTOL, atol=atol_scale * scale, equal_nan=True):
                    worst = float(np.nanmax(np.abs(x.astype(complex) - y.astype(complex))))
                    problems.append(f"{ref.name}[{key}]: max abs difference {worst:.3g} (scale {scale:.3g})")
            elif not np.array_equal(x, y):
                problems.append(f"{ref.name}[{key}]: differs")
    return problems


def compare_results(new: Path, ref: Path, strict: bool = True, loosen: float = 0.0,
                    sensitive: frozenset = frozenset()) -> list[str]:
    """Compare the recorded rows of a regenerated results.json with the committed one: ids, statuses, values.

    Parameters
    ----------
    new : pathlib.Path
        The regenerated file.
    ref : pathlib.Path
        The committed file of the same name.
    strict : bool, optional
        Same-machine tolerances (default) or the portable ones (module docstring).
    loosen : float, optional
        The folder's declared cross-machine rtol, used when looser than the portable one. Default 0.
    sensitive : frozenset of str, optional
        Result ids declared round-off sensitive: their values are not compared in the portable comparison.

    Returns
    -------
    list of str
        One line per difference.
    """
    rtol = NUMBER_RTOL if strict else max(PORTABLE_NUMBER_RTOL, loosen)
    a = json.loads(new.read_text())["results"]
    b = json.loads(ref.read_text())["results"]
    problems = []
    if set(a) != set(b):
        problems.append(f"results.json ids differ: new {sorted(set(a) - set(b))}, missing {sorted(set(b) - set(a))}")
    for key in sorted(set(a) & set(b)):
        x, y = a[key], b[key]
        if x["status"] != y["status"]:
            problems.append(f"results.json {key}: status {x['status']!r} != committed {y['status']!r}")
        if (x["value"] is None) != (y["value"] is None) or (
                x["value"] is not None and not _close(x["value"], y["value"], rtol)
                and (strict or key not in sensitive)):
            problems.append(f"results.json {key}: value {x['value']!r} != committed {y['value']!r}")
    return problems


_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def _last_digit(token: str) -> float:
    """One unit in the last printed digit of a number as written ('1.2e-03' -> 1e-4, '224' -> 1)."""
    mantissa, _, exponent = token.lower().partition("e")
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    return 10.0 ** (int(exponent or 0) - decimals)


def _cells_match(x: str, y: str, rtol: float = NUMBER_RTOL) -> bool:
    """Equal text; or numbers equal to rtol or one unit apart in the 6th significant digit (rounding); or text
    with the same words around numbers that match so (notes that quote computed values)."""
    if x == y:
        return True
    try:
        a, b = float(x), float(y)
    except ValueError:
        xs, ys = _NUMBER.findall(x), _NUMBER.findall(y)
        if not ys or _NUMBER.sub("#", x) != _NUMBER.sub("#", y) or len(xs) != len(ys):
            return False
        return all(_close(float(p), float(q), rtol) or abs(float(p) - float(q)) <= 1.01 * _last_digit(q)
                   for p, q in zip(xs, ys))
    if not (math.isfinite(a) and math.isfinite(b)):
        return False
    last_digit = 10.0 ** (math.floor(math.log10(abs(b))) - 5) if b else 0.0
    return _close(a, b, rtol) or abs(a - b) <= 1.01 * last_digit


def _same_text(x: str, y: str) -> bool:
    """The cells agree once every number in them is blanked (the structure-only check of a sensitive cell)."""
    return _NUMBER.sub("#", x) == _NUMBER.sub("#", y)


def compare_tables(new: Path, ref: Path, strict: bool = True, loosen: float = 0.0, structure_only: bool = False,
                   sensitive_rows: frozenset = frozenset()) -> list[str]:
    """Cell by cell; a structure-only table, or a row whose first cell names a round-off-sensitive result (the
    comparison table), is compared with its numbers blanked.

    Parameters
    ----------
    new : pathlib.Path
        The regenerated file.
    ref : pathlib.Path
        The committed file of the same name.
    strict : bool, optional
        Same-machine tolerances (default) or the portable ones (module docstring).
    loosen : float, optional
        The folder's declared cross-machine rtol, used when looser than the portable one. Default 0.
    structure_only : bool, optional
        Compare the whole table with its numbers blanked (a declared round-off-sensitive table).
    sensitive_rows : frozenset of str, optional
        Result ids whose rows are compared with their numbers blanked (portable comparison only).

    Returns
    -------
    list of str
        One line per differing cell (or one for a different table shape).
    """
    rtol = NUMBER_RTOL if strict else max(PORTABLE_NUMBER_RTOL, loosen)
    a = list(csv.reader(io.StringIO(new.read_text())))
    b = list(csv.reader(io.StringIO(ref.read_text())))
    if len(a) != len(b) or any(len(r) != len(s) for r, s in zip(a, b)):
        return [f"{ref.name}: table shape differs from the committed one"]
    problems = []
    for i, (r, s) in enumerate(zip(a, b)):
        loose = not strict and (structure_only or (s and s[0] in sensitive_rows))
        for j, (x, y) in enumerate(zip(r, s)):
            if not (_same_text(x, y) if loose else _cells_match(x, y, rtol)):
                problems.append(f"{ref.name}: row {i} column {j}: {x!r} != committed {y!r}")
    return problems


def compare_pixels(new: Path, ref: Path) -> list[str]:
    """Compare two PNG figures by the RMS difference of their pixels (0-255 scale).

    Parameters
    ----------
    new : pathlib.Path
        The regenerated figure.
    ref : pathlib.Path
        The committed figure.

    Returns
    -------
    list of str
        Empty when the sizes agree and the RMS is at most ``PIXEL_RMS_TOL``; else one line saying why.
    """
    from matplotlib.testing.compare import calculate_rms
    from matplotlib.image import imread

    x, y = imread(new), imread(ref)
    if x.shape != y.shape:
        return [f"{ref.name}: image size {x.shape} != committed {y.shape}"]
    rms = calculate_rms((y * 255).astype(np.int16), (x * 255).astype(np.int16))
    return [f"{ref.name}: pixel RMS {rms:.2f} > {PIXEL_RMS_TOL}"] if rms > PIXEL_RMS_TOL else []


def compare_folder(new_dir: Path, ref_dir: Path, strict: bool = False) -> Comparison:
    """Compare every output file of one notebook folder with the committed reference folder (module docstring for
    the portable and strict tolerances).

    Parameters
    ----------
    new_dir : pathlib.Path
        The regenerated notebook folder.
    ref_dir : pathlib.Path
        The committed folder ``figures/NN_slug``.
    strict : bool, optional
        Same-machine tolerances; default the portable ones (with the folder's declared loosening).

    Returns
    -------
    Comparison
        The differences and the number of files checked.
    """
    result = Comparison(ref_dir.name)
    new_files = {p.name for p in new_dir.iterdir() if p.name not in IGNORED}
    ref_files = {p.name for p in ref_dir.iterdir() if p.name not in IGNORED}
    if new_files != ref_files:
        result.problems.append(f"files differ: new {sorted(new_files - ref_files)}, "
                               f"not regenerated {sorted(ref_files - new_files)}")
    loosen = 0.0 if strict else declared_tolerance(ref_dir)
    sensitive = frozenset() if strict else frozenset(declared_sensitive(ref_dir))
    for name in sorted(new_files & ref_files):
        new, ref = new_dir / name, ref_dir / name
        stem = name.rsplit(".", 1)[0]
        if name.endswith(".npz"):
            result.problems += compare_arrays(new, ref, strict, loosen, structure_only=stem in sensitive)
        elif name == "results.json":
            result.problems += compare_results(new, ref, strict, loosen, sensitive)
        elif name.endswith(".csv"):
            result.problems += compare_tables(new, ref, strict, loosen, structure_only=stem in sensitive,
                                              sensitive_rows=sensitive)
        elif name.endswith(".png"):
            twin = name[:-4] + ".npz"
            data_identical = twin not in (new_files & ref_files) or not compare_arrays(new_dir / twin, ref_dir / twin)
            if strict or data_identical:
                result.problems += compare_pixels(new, ref)
        else:
            continue  # Markdown twins of the CSV tables
        result.checked += 1
    return result


def main(argv: list[str] | None = None) -> int:
    """Command line: compare the folders of a regeneration with the committed figures/ (module docstring).

    Parameters
    ----------
    argv : list of str, optional
        ``[--strict] NEW_ROOT [NN or slug ...]``; default ``sys.argv[1:]``.

    Returns
    -------
    int
        Exit status: 0 when every compared folder agrees, 1 when one differs or was not regenerated, 2 for no
        arguments (the usage is printed).
    """
    argv = sys.argv[1:] if argv is None else argv
    strict = "--strict" in argv
    argv = [a for a in argv if a != "--strict"]
    if not argv:
        print(__doc__)
        return 2
    new_root, names = Path(argv[0]), argv[1:]
    ref_root = REPO_ROOT / "figures"
    folders = sorted(p.name for p in ref_root.iterdir() if p.is_dir() and not p.name.startswith("."))
    if names:
        folders = [f for f in folders if f[:2] in names or f in names]
    bad = 0
    for name in folders:
        if not (new_root / name).is_dir():
            print(f"{name}: not regenerated in {new_root}")
            bad += 1
            continue
        outcome = compare_folder(new_root / name, ref_root / name, strict)
        print(f"{name}: {'ok' if outcome.ok else 'DIFFERS'} ({outcome.checked} files)")
        for problem in outcome.problems:
            print(f"    {problem}")
        bad += not outcome.ok
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
