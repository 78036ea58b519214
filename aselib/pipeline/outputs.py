"""What a notebook saves: figures with their arrays, tables, and results beside the source's numbers.

Every notebook makes one :class:`NotebookOutputs` and saves through it, so that all outputs are deterministic
(CONTRIBUTING.md, "Figures and the comparison tests"): one style file, the Agg renderer, a fixed dpi, PNG metadata stripped,
`.npz` archives with fixed time stamps, numbers in tables formatted to fixed significant digits.

Where outputs go: the runner (`python -m aselib.pipeline.reproduce`) sets ``ASELIB_OUTPUT_DIR`` to a staging folder that
replaces ``figures/NN_slug/`` only when the whole notebook succeeded. A notebook run by hand in JupyterLab writes
to ``build/interactive/NN_slug/`` instead, so editing never overwrites the committed figures.
"""
from __future__ import annotations

import csv
import fnmatch
import io
import json
import math
import os
import re
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from aselib import datafile

from aselib.pipeline.provenance import SourceValue, Tolerance, load_all_paper_values, relative_error, \
    rule_violations

DATA_DIR, REPO_ROOT = datafile.DATA_DIR, datafile.REPO_ROOT
PAPER_DIR = DATA_DIR / "paper"
FIGURES_DIR = REPO_ROOT / "figures"
STYLE_FILE = Path(__file__).resolve().parent / "style" / "aselib.mplstyle"
FIGURE_DPI = 100
# Backends that draw nothing on screen: in a kernel on one of these, a saved figure is displayed from its PNG.
NON_INTERACTIVE_BACKENDS = {"agg", "cairo", "pdf", "pgf", "ps", "svg", "template"}
OUTPUT_DIR_ENV = "ASELIB_OUTPUT_DIR"
OVERRIDES_ENV = "ASELIB_OVERRIDES"   # the runner's parameter overrides (JSON), stated in results.json and tables
_NAME = re.compile(r"^[a-z0-9][a-z0-9_]*$")
_FIXED_ZIP_TIME = (1980, 1, 1, 0, 0, 0)


def format_number(value, digits: int = 6) -> str:
    """A number as text with `digits` significant digits; the same text on every run and machine.

    Parameters
    ----------
    value : float, int, bool or object
        The value; None gives an empty cell, a bool ``True``/``False``, an int its digits, any other object ``str``.
    digits : int, optional
        Significant digits of a float. Default 6.

    Returns
    -------
    str
        The text (``"nan"`` for NaN, ``"0"`` for zero).
    """
    if value is None:
        return ""
    if isinstance(value, (bool, np.bool_)):
        return str(bool(value))
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        value = float(value)
        if math.isnan(value):
            return "nan"
        if value == 0:
            return "0"
        return f"{value:.{digits}g}"
    return str(value)


def _check_name(name: str, what: str) -> str:
    if not isinstance(name, str) or not _NAME.match(name):
        raise ValueError(f"{what} name must be lowercase letters, digits and underscores, got {name!r}")
    return name


def write_npz(path: Path, arrays: dict[str, np.ndarray]) -> None:
    """Write arrays to an uncompressed `.npz` whose bytes depend only on the arrays (fixed zip time stamps).

    Parameters
    ----------
    path : pathlib.Path
        The ``.npz`` file to write.
    arrays : dict of str to numpy.ndarray
        Name -> array, stored in sorted name order without pickling.
    """
    with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_STORED) as archive:
        for key in sorted(arrays):
            buffer = io.BytesIO()
            np.lib.format.write_array(buffer, np.asarray(arrays[key]), allow_pickle=False)
            info = zipfile.ZipInfo(f"{key}.npy", date_time=_FIXED_ZIP_TIME)
            info.external_attr = 0o644 << 16
            archive.writestr(info, buffer.getvalue())


@dataclass
class Table:
    """A saved table; shows itself as Markdown in JupyterLab.

    Attributes
    ----------
    name : str
        File stem of its ``.csv`` and ``.md``.
    columns : list of str
        Column headings.
    rows : list of list of str
        The cells, already formatted as text.
    caption : str
        Caption shown above the Markdown table (empty for none).
    shown : bool
        Whether it has been displayed in the notebook already (so that it is shown once).
    """

    name: str
    columns: list[str]
    rows: list[list[str]]
    caption: str = ""
    shown: bool = field(default=False, repr=False, compare=False)

    def to_markdown(self) -> str:
        """The table as Markdown, caption in bold above it (``|`` escaped, newlines flattened in the cells).

        Returns
        -------
        str
            The Markdown text, ending with a newline.
        """
        def cell(text: str) -> str:
            return text.replace("|", "\\|").replace("\n", " ")

        lines = [f"**{self.caption}**", ""] if self.caption else []
        lines.append("| " + " | ".join(cell(c) for c in self.columns) + " |")
        lines.append("|" + "|".join(" --- " for _ in self.columns) + "|")
        lines += ["| " + " | ".join(cell(c) for c in row) + " |" for row in self.rows]
        return "\n".join(lines) + "\n"

    def to_csv(self) -> str:
        """The table as CSV, headings first (Unix line ends).

        Returns
        -------
        str
            The CSV text.
        """
        buffer = io.StringIO()
        writer = csv.writer(buffer, lineterminator="\n")
        writer.writerow(self.columns)
        writer.writerows(self.rows)
        return buffer.getvalue()

    def _repr_markdown_(self) -> str:
        return self.to_markdown()

    def _ipython_display_(self) -> None:
        """In a notebook a saved table is shown once, where `out.table` made it (so a cell that ends with it does
        not show it a second time)."""
        if self.shown:
            return
        self.shown = True
        from IPython.display import display

        display({"text/markdown": self.to_markdown(), "text/plain": self.to_csv()}, raw=True)


@dataclass
class Result:
    """One recorded row: a number (with the source's value when the source prints one), a claim's evaluation, or
    a requirement checked against our design.

    Attributes
    ----------
    id : str
        Dotted id (a data/paper id when the source has the number).
    value : float or None
        Our value in `unit` (None for a claim and a not-reproducible result).
    unit : str
        Unit (``"-"`` when dimensionless).
    status : str or None
        Status word (CONTRIBUTING.md); None for a number the source does not print.
    note : str
        Why the status, how the value was obtained.
    source : aselib.pipeline.provenance.SourceValue or None
        The ledger entry it is compared with.
    tolerance : aselib.pipeline.provenance.Tolerance or None
        The tolerance applied (the notebook's, or the entry's).
    knob : str or None
        The calibrated knob(s) this row depends on, ``"; "``-separated.
    sweep : tuple of float or None
        A bracketed row's lowest and highest value over the sweep of `unknown`.
    unknown : str or None
        The swept unknown input of a bracketed row.
    from_input : str or None
        The input that makes the match (a coincident row).
    holds : bool or None
        A claim: whether its form holds on our values.
    evidence : str or None
        A claim: the evaluation in words.
    values : dict or None
        A claim: the numbers it was evaluated on.
    rel_error : float or None
        |value - source value| / |source value|, None without both or for a zero source value (property).
    """

    id: str
    value: float | None
    unit: str
    status: str | None
    note: str
    source: SourceValue | None = None
    tolerance: Tolerance | None = None
    knob: str | None = None                  # the calibrated knob this row depends on
    sweep: tuple[float, float] | None = None  # a bracketed row's range over the sweep of `unknown`
    unknown: str | None = None
    from_input: str | None = None            # the input that makes the match (never 'reproduced')
    holds: bool | None = None                # a claim: whether its form holds on our values
    evidence: str | None = None              # a claim: the evaluation in words
    values: dict | None = None               # a claim: the numbers it was evaluated on

    @property
    def rel_error(self) -> float | None:
        if self.source is None or self.value is None or self.source.value is None:
            return None
        return relative_error(self.value, self.source.value)

    def as_dict(self) -> dict:
        """The row as saved in results.json: value, unit, status, note, the source's value, locator and kind, the
        relative error, the tolerance, and the optional fields that are set.

        Returns
        -------
        dict
            The record (JSON-serialisable).
        """
        record = {"value": self.value, "unit": self.unit, "status": self.status, "note": self.note}
        if self.source is not None:
            record.update(source_value=self.source.value, where=self.source.where, seed=self.source.seed,
                          kind=self.source.kind, rel_error=self.rel_error)
        record["tolerance"] = self.tolerance.as_dict() if self.tolerance else None
        for key in ("knob", "unknown", "from_input", "holds", "evidence", "values"):
            if getattr(self, key) is not None:
                record[key] = getattr(self, key)
        if self.sweep is not None:
            record["sweep"] = list(self.sweep)
        if self.source is not None and self.source.kind == "claim":
            record["form"] = self.source.form.describe()
        return record


@dataclass
class NotebookOutputs:
    """The output folder of one notebook and the only way a notebook saves figures, tables and results.

    >>> out = NotebookOutputs("06_b747_tail_loss")          # doctest: +SKIP
    >>> out.figure(fig, "critical_mu_vs_r", r=r_grid, mu=mu_crit)
    >>> out.table("modes", columns=[...], rows=[...])
    >>> out.result("b747.critical_mu.qs", 0.21, "-", status="bracketed", note="x0/rho sweep spans it")
    >>> out.finish()                                         # results.json and the comparison table

    Attributes
    ----------
    notebook : str
        The notebook's slug ``NN_slug``.
    paper_dir : pathlib.Path
        The ledger folder (default data/paper).
    directory : pathlib.Path
        Where the outputs go: the runner's staging folder, else ``build/interactive/NN_slug`` (never figures/ by
        hand).
    results : dict of str to Result
        The rows recorded so far, by id.

    Raises
    ------
    ValueError
        If `notebook` is not a slug ``NN_name``.
    """

    notebook: str
    paper_dir: Path = PAPER_DIR
    directory: Path = field(init=False)
    results: dict[str, Result] = field(init=False, default_factory=dict)

    def __post_init__(self):
        if not re.match(r"^\d\d_[a-z0-9_]+$", self.notebook):
            raise ValueError(f"notebook must be its slug like '06_b747_tail_loss', got {self.notebook!r}")
        staged = os.environ.get(OUTPUT_DIR_ENV)
        self.overrides = json.loads(os.environ.get(OVERRIDES_ENV) or "{}")
        self.directory = Path(staged) if staged else REPO_ROOT / "build" / "interactive" / self.notebook
        self.directory.mkdir(parents=True, exist_ok=True)
        self._paper = load_all_paper_values(self.paper_dir)
        self._finished = False
        self._comparison: dict | None = None
        self._sensitive: dict[str, str] = {}
        self._saved: set[str] = set()           # figure and table names written so far
        self._calibrations: dict[str, dict] = {}  # knob -> what it was fitted to and which rows depend on it
        apply_style()

    def cross_machine_tolerance(self, rtol: float, reason: str) -> None:
        """Declare that this notebook's outputs agree between machine types only to `rtol` (relative, for numbers;
        rtol times each array's scale for arrays), with the measured reason. Saved in results.json; the portable
        comparison (aselib.pipeline.compare) then uses it instead of its defaults when it is looser.

        Parameters
        ----------
        rtol : float
            Relative tolerance, in (0, 1).
        reason : str
            The measurement that justifies it.

        Raises
        ------
        ValueError
            For an `rtol` that is not a float in (0, 1), or an empty reason.
        """
        if not (isinstance(rtol, float) and 0 < rtol < 1):
            raise ValueError(f"rtol must be a float in (0, 1), got {rtol!r}")
        if not reason or not isinstance(reason, str):
            raise ValueError("a cross-machine tolerance needs its measured reason")
        self._comparison = {"rtol": rtol, "reason": reason}

    def round_off_sensitive(self, names, reason: str) -> None:
        """Declare outputs (figure, table or result names) that round-off alone moves beyond the portable
        tolerance, with the measured reason: e.g. time histories past a saturation episode, where twin runs that
        differ by round-off part. The portable comparison (aselib.pipeline.compare) then checks only their structure
        (array names, shapes and finiteness; table shape and text cells; a result's status; for a result, its row
        of the comparison table likewise); the strict comparison still checks every value. Saved in results.json;
        each name must be an output of this notebook by `finish`.

        Parameters
        ----------
        names : str or iterable of str
            Figure, table or result names.
        reason : str
            The measurement that shows the sensitivity.

        Raises
        ------
        ValueError
            For an empty reason or a name that is not a non-empty string.
        """
        if not reason or not isinstance(reason, str):
            raise ValueError("a round-off-sensitive output needs its measured reason")
        names = [names] if isinstance(names, str) else list(names)
        for name in names:
            if not isinstance(name, str) or not name:
                raise ValueError(f"round-off-sensitive outputs are named by strings, got {name!r}")
            self._sensitive[name] = reason

    # -- figures and tables -------------------------------------------------------------------------------
    def figure(self, fig, name: str, **arrays) -> Path:
        """Save `fig` as `name.png` and the arrays it plots as `name.npz`; both deterministic.

        Every figure must come with at least one array: the comparison tests compare arrays first.

        Parameters
        ----------
        fig : matplotlib.figure.Figure
            The figure.
        name : str
            File stem: lowercase letters, digits and underscores.
        **arrays : array_like
            The plotted data, by name (numeric).

        Returns
        -------
        pathlib.Path
            The PNG written.

        Raises
        ------
        ValueError
            For no arrays (or an invalid name).
        TypeError
            For an array that is not numeric.
        """
        _check_name(name, "figure")
        if not arrays:
            raise ValueError(f"figure {name!r}: pass the plotted arrays as keyword arguments")
        clean = {}
        for key, value in arrays.items():
            array = np.asarray(value)
            if array.dtype == object:
                raise TypeError(f"figure {name!r}: array {key!r} is not numeric (object dtype)")
            clean[key] = array
        png = self.directory / f"{name}.png"
        fig.savefig(png, dpi=FIGURE_DPI, metadata={"Software": None})
        write_npz(self.directory / f"{name}.npz", clean)
        self._saved.add(name)
        show_saved_png(png)
        return png

    def table(self, name: str, columns, rows, caption: str = "", digits: int = 6) -> Table:
        """Save a table as `name.csv` and `name.md`; numbers formatted to `digits` significant digits.

        Parameters
        ----------
        name : str
            File stem: lowercase letters, digits and underscores.
        columns : sequence
            Column headings.
        rows : iterable of sequence or dict
            The rows: one cell per column, or a mapping column -> cell (missing ones empty).
        caption : str, optional
            Caption (the runner's overrides, if any, are appended to it).
        digits : int, optional
            Significant digits of float cells. Default 6.

        Returns
        -------
        Table
            The saved table (displayed once in a kernel).

        Raises
        ------
        ValueError
            For a row with unknown columns or the wrong number of cells (or an invalid name).
        """
        _check_name(name, "table")
        columns = [str(c) for c in columns]
        text_rows = []
        for index, row in enumerate(rows):
            if isinstance(row, dict):
                unknown = set(row) - set(columns)
                if unknown:
                    raise ValueError(f"table {name!r}: row {index} has unknown column(s) {sorted(unknown)}")
                row = [row.get(c) for c in columns]
            row = list(row)
            if len(row) != len(columns):
                raise ValueError(f"table {name!r}: row {index} has {len(row)} cells for {len(columns)} columns")
            text_rows.append([format_number(cell, digits) for cell in row])
        if self.overrides:
            stated = ", ".join(f"{key} = {value!r}" for key, value in sorted(self.overrides.items()))
            caption = f"{caption} (parameters overridden: {stated})" if caption else f"parameters overridden: {stated}"
        table = Table(name, columns, text_rows, caption)
        (self.directory / f"{name}.csv").write_text(table.to_csv(), encoding="utf-8")
        (self.directory / f"{name}.md").write_text(table.to_markdown(), encoding="utf-8")
        self._saved.add(name)
        if running_in_kernel():
            from IPython.display import display

            display(table)
        return table

    # -- results ------------------------------------------------------------------------------------------
    def calibration(self, knob: str, fitted_to: str, affects=(), note: str = "") -> None:
        """Declare a knob fitted to a number of the same source, wherever the fit happens (here or in a data file).

        `fitted_to` says to what (a data/paper id, or the source's locator of the number); `affects` lists the ids
        (shell patterns, e.g. ``"mdo.*.off"``) of every source row whose value depends on the fitted knob. Those rows
        cannot be ``reproduced``: within tolerance they default to ``calibrated`` with this knob named, and a claim
        evaluated on them is ``calibrated`` too. Saved in results.json.

        Parameters
        ----------
        knob : str
            Name of the fitted knob (no ``;``).
        fitted_to : str
            What it was fitted to.
        affects : str or iterable of str, optional
            Source ids or shell patterns of the rows that depend on it.
        note : str, optional
            How the fit is made.

        Raises
        ------
        ValueError
            For an empty knob name or one with ``;``, a knob declared twice, an empty `fitted_to`, or an `affects` entry
            that is neither a data/paper id nor a pattern.
        """
        if not isinstance(knob, str) or not knob.strip() or ";" in knob:
            raise ValueError(f"a calibration names its knob (without ';'), got {knob!r}")
        if knob in self._calibrations:
            raise ValueError(f"calibration {knob!r} declared twice")
        if not isinstance(fitted_to, str) or not fitted_to.strip():
            raise ValueError(f"calibration {knob!r}: say what the knob was fitted to (fitted_to=...)")
        patterns = [affects] if isinstance(affects, str) else list(affects)
        if not all(isinstance(p, str) and p for p in patterns):
            raise ValueError(f"calibration {knob!r}: affects lists id patterns (strings)")
        for pattern in patterns:
            if pattern in self._paper or any(c in pattern for c in "*?["):
                continue
            raise ValueError(f"calibration {knob!r}: {pattern!r} is no source id of data/paper")
        self._calibrations[knob] = {"fitted_to": fitted_to, "affects": patterns, "note": note}

    def _knob_for(self, id: str, calibrated_by: str | None) -> str | None:
        if calibrated_by is not None:
            if calibrated_by not in self._calibrations:
                raise ValueError(f"result {id!r}: calibrated_by={calibrated_by!r} is not declared with "
                                 "out.calibration(knob, fitted_to, ...) first")
            return calibrated_by
        matching = [k for k, c in self._calibrations.items()
                    if any(fnmatch.fnmatchcase(id, p) for p in c["affects"])]
        return "; ".join(sorted(matching)) if matching else None

    def result(self, id: str, value, unit: str, *, status: str | None = None, note: str = "",
               tolerance: dict | None = None, calibrated_by: str | None = None, sweep=None,
               unknown: str | None = None, from_input: str | None = None) -> Result:
        """Record a number. When `data/paper` has the id, it is compared with the source's value.

        For a source result the status defaults to ``reproduced`` when within the source entry's tolerance (or on
        the right side of its bound; an axis limit is such a bound: our curve within the source's axes), and to
        ``calibrated`` when a declared calibration affects it. Outside it the caller must say ``differs``,
        ``bracketed`` (with `sweep` = this result's lowest and highest value over the sweep of the named `unknown`,
        which must have the source's value strictly inside) or ``not-reproducible``, with the reason in `note`. A
        match that follows from an input (`from_input` names it) or whose note calls it a coincidence is
        ``coincident``; ``calibrated`` names its knob (`calibrated_by`, declared with :meth:`calibration`). For a
        source input the status is ``used``, ``corrected`` or ``not-used``. Numbers the source does not print
        (model mass, a benchmark) have no status. Every rule is :func:`aselib.pipeline.provenance.rule_violations`;
        a row that breaks one is an error naming it.

        Parameters
        ----------
        id : str
            Dotted id (a data/paper id to compare with the source).
        value : float or None
            Our value, in the source's unit; None only for ``not-reproducible``.
        unit : str
            Unit (``"-"`` when dimensionless); must equal the source entry's.
        status : str, optional
            Status word; default computed as above.
        note : str, optional
            Why the status; required for every status but reproduced, used, calibrated.
        tolerance : dict, optional
            ``{"rel": r}`` or ``{"abs": a}`` replacing the entry's tolerance (not for an axis limit).
        calibrated_by : str, optional
            The declared knob this row depends on.
        sweep : tuple of float, optional
            A bracketed row's (lowest, highest) value over the sweep of `unknown`.
        unknown : str, optional
            The swept unknown input.
        from_input : str, optional
            The input that makes a coincident match.

        Returns
        -------
        Result
            The recorded row.

        Raises
        ------
        ValueError
            For an id recorded twice, an empty unit or one other than the source's, a non-finite value, a status given to
            a number the source does not print, a claim or requirement id, a value outside tolerance without a status, or
            a row that breaks a status rule.
        """
        if id in self.results:
            raise ValueError(f"result {id!r} recorded twice")
        if not isinstance(unit, str) or not unit:
            raise ValueError(f"result {id!r}: unit must be a non-empty string ('-' for dimensionless)")
        if value is not None:
            if isinstance(value, (bool, np.bool_)) or not np.isscalar(value) or not math.isfinite(float(value)):
                raise ValueError(f"result {id!r}: value must be a finite number, got {value!r}")
            value = float(value)
        source = self._paper.get(id)
        tol = Tolerance(**tolerance) if tolerance else None
        if source is None:
            if status is not None or calibrated_by or sweep is not None or unknown or from_input:
                raise ValueError(f"result {id!r} is not in data/paper/, so it takes no status (got {status!r})")
            if value is None:
                raise ValueError(f"result {id!r}: a value is required")
            record = Result(id, value, unit, None, note, None, tol)
        else:
            if source.kind in ("claim", "requirement"):
                raise ValueError(f"{id!r} is a source {source.kind}: record it with out.{source.kind}(...)")
            record = self._compare(id, value, unit, status, note, source, tol, calibrated_by, sweep, unknown,
                                   from_input)
        self.results[id] = record
        return record

    def source(self, id: str) -> SourceValue:
        """The data/paper entry `id` of this notebook (to decide, e.g., whether a value is within its tolerance).

        Parameters
        ----------
        id : str
            The entry's id.

        Returns
        -------
        aselib.pipeline.provenance.SourceValue
            The entry.

        Raises
        ------
        KeyError
            If `id` is not an entry of this notebook's data/paper file.
        """
        source = self._paper.get(id)
        if source is None or source.notebook != self.notebook:
            raise KeyError(f"{id!r} is not an entry of data/paper/{self.notebook}.yaml")
        return source

    def _own(self, id: str, kind: str) -> SourceValue:
        source = self._paper.get(id)
        if source is None:
            raise ValueError(f"{kind} {id!r} is not in data/paper/")
        if source.kind != kind:
            raise ValueError(f"{id!r} is a source {source.kind}, not a {kind}")
        if source.notebook != self.notebook:
            raise ValueError(f"{kind} {id!r} belongs to data/paper/{source.notebook}.yaml, not {self.notebook}")
        if id in self.results:
            raise ValueError(f"{kind} {id!r} recorded twice")
        return source

    def _check(self, source: SourceValue, record: Result) -> Result:
        problems = rule_violations(source, record.as_dict(), self._calibrations)
        if problems:
            raise ValueError(f"{source.kind} {source.id!r} ({record.status}): " + "; ".join(problems))
        return record

    def _compare(self, id, value, unit, status, note, source: SourceValue, tol, calibrated_by, sweep, unknown,
                 from_input) -> Result:
        if source.notebook != self.notebook:
            raise ValueError(f"result {id!r} belongs to data/paper/{source.notebook}.yaml, not {self.notebook}")
        if unit != source.unit:
            raise ValueError(f"result {id!r}: unit {unit!r} differs from the source's {source.unit!r}; "
                             "convert to the source's unit before recording")
        if tol is not None and source.axis:
            raise ValueError(f"result {id!r}: an axis limit is a bound with zero margin; it takes no tolerance")
        tol = tol or source.tolerance
        knob = self._knob_for(id, calibrated_by) if source.kind == "result" else None
        if sweep is not None:
            sweep = tuple(float(x) for x in sweep)
        if status is None:
            if value is None:
                raise ValueError(f"result {id!r}: only a 'not-reproducible' result may have no value")
            if not source.admits(value, tol):
                raise ValueError(
                    f"result {id!r} = {value:.6g} {unit} does not match the source's {source.value:.6g} "
                    f"({_describe(source, tol)}): record it with an explicit status and the reason in note")
            status = "used" if source.kind == "input" else "calibrated" if knob else "reproduced"
        record = Result(id, value, unit, status, note, source, tol, knob=knob, sweep=sweep, unknown=unknown,
                        from_input=from_input)
        return self._check(source, record)

    def claim(self, id: str, *, values=None, grid=None, observed=None, status: str | None = None,
              note: str = "", calibrated_by: str | None = None) -> Result:
        """Evaluate a claim of the source (``kind: claim`` in data/paper) on our values, and record it.

        The entry's ``form`` says what is checked (see :class:`aselib.pipeline.provenance.ClaimForm`): ``values``
        maps the form's names to our numbers (a dotted name is a result id already recorded here, filled in from
        it); ``values`` and ``grid`` are our growth rates (or monotone quantity) along the named parameter for
        ``stable``/``unstable``/``increasing``/``decreasing``; ``observed`` is the boolean of a ``holds`` claim.
        The status is computed: ``reproduced`` when the form holds (``calibrated`` when a value it uses depends on
        a calibrated knob); when it does not hold, say ``status="contradicted"`` with the reason. ``coincident``
        (holds, but under a different physical case) and ``not-reproducible`` (no evaluation possible: no values)
        need a note.

        Parameters
        ----------
        id : str
            The claim's id in this notebook's data/paper file.
        values : dict or array_like, optional
            Our numbers, as the form needs them (see above).
        grid : array_like, optional
            The grid of the named parameter (grid forms).
        observed : bool, optional
            The outcome of a ``holds`` claim's check.
        status : str, optional
            ``contradicted``, ``coincident`` or ``not-reproducible`` when said; default computed.
        note : str, optional
            Why the status.
        calibrated_by : str, optional
            A declared knob the evaluation depends on.

        Returns
        -------
        Result
            The recorded claim, with its evaluation.

        Raises
        ------
        ValueError
            For values given to a not-reproducible claim, a recorded result's value passed by hand or one not yet
            recorded, a claim that does not hold without ``status="contradicted"``, or a row that breaks a status rule
            (and as :meth:`aselib.pipeline.provenance.ClaimForm.evaluate` for malformed values).
        """
        source = self._own(id, "claim")
        form = source.form
        if status == "not-reproducible":
            if values is not None or grid is not None or observed is not None:
                raise ValueError(f"claim {id!r}: a 'not-reproducible' claim takes no values")
            return self._record_claim(source, Result(id, None, "-", status, note, source))
        knobs = set()
        if form.kind in ("ordering", "less_than", "greater_than"):
            values = dict(values or {})
            for name in form.names:
                if "." in name:
                    if name in values:
                        raise ValueError(f"claim {id!r}: {name!r} is a recorded result; do not pass its value")
                    recorded = self.results.get(name)
                    if recorded is None or recorded.value is None:
                        raise ValueError(f"claim {id!r}: result {name!r} must be recorded (with a value) first")
                    values[name] = recorded.value
                    if recorded.knob:
                        knobs.add(recorded.knob)
        evaluation = form.evaluate(values, grid, observed)
        if calibrated_by is not None:
            knobs.add(self._knob_for(id, calibrated_by))
        own = self._knob_for(id, None)
        if own:
            knobs.add(own)
        knob = "; ".join(sorted(knobs)) or None
        if status is None:
            if not evaluation.holds:
                raise ValueError(f"claim {id!r} ({form.describe()}) does not hold on our values "
                                 f"({evaluation.evidence}): record it with status='contradicted' and the reason")
            status = "calibrated" if knob else "reproduced"
        numbers = None
        if isinstance(values, dict):
            numbers = {k: float(v) for k, v in sorted(values.items())}
        record = Result(id, None, "-", status, note, source, knob=knob, holds=evaluation.holds,
                        evidence=evaluation.evidence, values=numbers)
        return self._record_claim(source, record)

    def _record_claim(self, source, record) -> Result:
        self.results[source.id] = self._check(source, record)
        return record

    def requirement(self, id: str, value, unit: str, *, note: str = "") -> Result:
        """Check our design against a requirement the source states (``kind: requirement``): ``met`` or ``not-met``,
        computed from the bound; counted apart from the source's results (meeting it reproduces nothing).

        Parameters
        ----------
        id : str
            The requirement's id in this notebook's data/paper file.
        value : float
            Our design's value, in the source's unit.
        unit : str
            Unit; must equal the source entry's.
        note : str, optional
            Why, when not met (required then).

        Returns
        -------
        Result
            The recorded row, ``met`` or ``not-met``.

        Raises
        ------
        ValueError
            For another unit, a non-finite value, or a requirement not met without a note.
        """
        source = self._own(id, "requirement")
        if unit != source.unit:
            raise ValueError(f"requirement {id!r}: unit {unit!r} differs from the source's {source.unit!r}")
        if isinstance(value, (bool, np.bool_)) or not np.isscalar(value) or not math.isfinite(float(value)):
            raise ValueError(f"requirement {id!r}: value must be a finite number, got {value!r}")
        value = float(value)
        status = "met" if source.admits(value) else "not-met"
        if status == "not-met" and not note.strip():
            raise ValueError(f"requirement {id!r} is not met ({value:.6g} vs {source.bound} bound "
                             f"{source.value:.6g}): say why in note")
        record = self._check(source, Result(id, value, unit, status, note, source, source.tolerance))
        self.results[id] = record
        return record

    def finish(self) -> Table:
        """Write `results.json`, the comparison table (source value, ours, error, tolerance, status) and, when the
        section has claims, the claims table (what the source says, its checkable form, our evidence, status).

        Returns
        -------
        Table
            The comparison table: every entry of this notebook's data/paper file with ours (``pending`` when not
            recorded).

        Raises
        ------
        ValueError
            If a name declared round-off sensitive is not a figure, table or result of this notebook.
        """
        rows, claim_rows = [], []
        mine = [sv for sv in self._paper.values() if sv.notebook == self.notebook]
        for sv in sorted(mine, key=lambda s: s.id):
            record = self.results.get(sv.id)
            if sv.kind == "claim":
                claim_rows.append([sv.id, sv.where, sv.says, sv.form.describe(),
                                   record.evidence if record else "", record.status if record else "pending",
                                   record.note if record else ""])
            elif record is None:
                rows.append([sv.id, sv.where, sv.value, None, None, _describe(sv, sv.tolerance), "pending", sv.unit,
                             ""])
            else:
                rows.append([sv.id, sv.where, sv.value, record.value, record.rel_error,
                             _describe(sv, record.tolerance), record.status, sv.unit, record.note])
        payload = {"notebook": self.notebook,
                   "results": {key: self.results[key].as_dict() for key in sorted(self.results)}}
        if self._calibrations:
            payload["calibrations"] = {k: self._calibrations[k] for k in sorted(self._calibrations)}
        if self._comparison is not None:
            payload["cross_machine_tolerance"] = self._comparison
        if self.overrides:
            payload["overrides"] = dict(sorted(self.overrides.items()))
        unknown = sorted(set(self._sensitive) - self._saved - set(self.results))
        if unknown:
            raise ValueError(f"round-off-sensitive output(s) {unknown} are not figures, tables or results of "
                             f"{self.notebook}")
        if self._sensitive:
            payload["round_off_sensitive"] = dict(sorted(self._sensitive.items()))
        (self.directory / "results.json").write_text(
            json.dumps(payload, indent=1, sort_keys=True, allow_nan=False) + "\n", encoding="utf-8")
        self._finished = True
        if claim_rows:
            self.table("claims", ["id", "where", "the source says", "checked form", "ours", "status", "note"],
                       claim_rows, caption=f"{self.notebook}: the source's claims, checked on our values")
        return self.table("comparison", ["id", "where", "source", "ours", "rel. error", "tolerance", "status",
                                         "unit", "note"], rows, caption=f"{self.notebook}: source vs reproduced")


def running_in_kernel() -> bool:
    """Whether this runs in a Jupyter kernel (the runner's or JupyterLab's), where outputs can be displayed.

    Returns
    -------
    bool
        True inside an IPython kernel; False in a plain interpreter or without IPython.
    """
    try:
        from IPython import get_ipython
    except ImportError:
        return False
    shell = get_ipython()
    return shell is not None and getattr(shell, "kernel", None) is not None


def show_saved_png(path: Path) -> bool:
    """Show a saved PNG inline when running in a Jupyter kernel that draws nothing itself (the runner's Agg).

    The executed notebook then holds the very bytes of the saved file, so its inline figure is the committed one
    and the file does not depend on how the kernel displays. With an interactive backend (JupyterLab's inline
    one) the figure shows itself and nothing is added. Returns whether it displayed.

    Parameters
    ----------
    path : pathlib.Path
        The saved PNG.

    Returns
    -------
    bool
        Whether the PNG was displayed.
    """
    if not running_in_kernel():
        return False
    import matplotlib

    if matplotlib.get_backend().lower() not in NON_INTERACTIVE_BACKENDS:
        return False
    from IPython.display import Image, display

    display(Image(data=Path(path).read_bytes(), format="png"))
    return True


def _describe(source: SourceValue, tol: Tolerance) -> str:
    if source.axis:
        return f"axis limit: {source.bound} bound, no margin"
    if source.kind == "requirement":
        return f"requirement: {source.bound} bound" + ("" if tol == Tolerance(abs=0.0) else f" (margin {tol})")
    if source.bound is None:
        return str(tol)
    return f"{source.bound} bound (margin {tol})"


def apply_style() -> None:
    """Use the project's matplotlib style (one file for every figure)."""
    import matplotlib.style

    matplotlib.style.use(STYLE_FILE)
