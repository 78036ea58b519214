"""Source numbers, claims and requirements with their provenance: the `data/paper/NN_slug.yaml` files.

Each file lists what one section of a source document says about its results (CONTRIBUTING.md, "Provenance"):
the numbers it prints (``kind: result``), the data it gives (``kind: input``), its claims about results that need
no number (``kind: claim``: an ordering, a stability statement, a comparison, a trend, a failure, each with a
checkable ``form``) and the design requirements it states (``kind: requirement``: a limit a design must meet). An
entry is validated strictly here, so that a typo in a file is an error naming the file and the entry, not a
silently missing row in REPRODUCTION.md. A file may carry a one-line ``verdict`` on its section, in plain words.

The status words and their one rule each are :data:`STATUS_RULES`; :func:`rule_violations` is the one
implementation of those rules, applied by `aselib.pipeline.outputs` when a notebook records a row and by
`aselib.pipeline.report` to every committed row, so that no notebook can break them.
"""
from __future__ import annotations

import fnmatch
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

RESULT_STATUSES = ("reproduced", "calibrated", "bracketed", "coincident", "differs", "not-reproducible", "pending")
INPUT_STATUSES = ("used", "corrected", "not-used", "pending")
CLAIM_STATUSES = ("reproduced", "calibrated", "coincident", "contradicted", "not-reproducible", "pending")
REQUIREMENT_STATUSES = ("met", "not-met", "pending")
KINDS = ("result", "input", "claim", "requirement")
STATUSES = {"result": RESULT_STATUSES, "input": INPUT_STATUSES, "claim": CLAIM_STATUSES,
            "requirement": REQUIREMENT_STATUSES}

#: One rule per status word; README "Status words" states the same, and :func:`rule_violations` enforces it.
STATUS_RULES = {
    "reproduced": "a source result within tolerance (or on the right side of a bound), with nothing fitted to it or "
                  "to any number it depends on, and not a coincidence; a claim whose checkable form holds on our "
                  "values, none of them calibrated",
    "calibrated": "depends on a named knob fitted to a number of the same source, wherever the fit happened "
                  "(the knob is named in the row); within tolerance, or the claim holds; the other numbers are "
                  "then predictions",
    "bracketed": "not matched, but a shown sweep of a named unknown gives values strictly on both sides of the "
                 "source's value (a sweep that only reaches it at an end point does not bracket it)",
    "coincident": "within tolerance (or the claim holds) but not evidence: the match follows from an input, or "
                  "the rest of the same table differs (its note says coincidence), or it holds under a different "
                  "physical case than the source's",
    "differs": "a source result outside tolerance (or on the wrong side of a bound), investigated, reason stated",
    "contradicted": "a claim whose checkable form does not hold on our values, reason stated",
    "not-reproducible": "the source lacks the data needed to compare, reason stated; a value of ours shown beside "
                        "it is not within tolerance (that would be coincident) and is never an axis limit's curve "
                        "(an axis limit is a bound, always checked)",
    "pending": "not done yet",
    "used": "a source input taken as printed and used by our model",
    "corrected": "a source input whose typo was corrected; the note says why",
    "not-used": "a source input recorded for completeness that our model does not use; the note says why",
    "met": "a design requirement the source states, met by our own design: not a source result reproduced",
    "not-met": "a design requirement the source states that our design does not meet",
}
#: the two source documents, by the key an entry's ``seed`` field names, with their bibliographic citations
SOURCES = {
    "talk": "H. H. T. Liu, Active Control for Very Flexible Aircraft: An Aeroservoelastic Modeling and Control Study, "
            "talk (100 slides), University of Toronto Institute for Aerospace Studies, 5 August 2014",
    "thesis": "P. A. Chiego, Vibration Control and Gust Alleviation of Highly Flexible Blended-Wing-Body Aircraft, "
              "M.S. thesis, The University of Alabama (committee chair W. Su)",
}
ID_PATTERN = re.compile(r"^[a-z0-9_]+(\.[a-z0-9_]+)+$")
NAME_PATTERN = re.compile(r"^[a-z0-9_]+(\.[a-z0-9_]+)*$")
NOTEBOOK_PATTERN = re.compile(r"^\d\d_[a-z0-9_]+$")
# `bound: upper` (or lower) marks a number the source states as a limit: a reproduction matches when it is on the
# right side of value (plus the tolerance as margin), not when it is close to it. An axis limit read off a source's
# figure (id ending in `.axis_max` / `.axis_min`) is such a bound with zero margin: our curve within the source's
# axes.
BOUNDS = ("upper", "lower")
AXIS_BOUNDS = {"axis_max": "upper", "axis_min": "lower"}
_KEYS = {
    "result": (("id", "value", "unit", "seed", "where", "kind", "tolerance", "note"), ("bound",)),
    "input": (("id", "value", "unit", "seed", "where", "kind", "tolerance", "note"), ()),
    "claim": (("id", "seed", "where", "kind", "says", "form", "note"), ()),
    "requirement": (("id", "value", "unit", "seed", "where", "kind", "bound", "note"), ("tolerance",)),
}
# A note in these words says the row is no evidence of agreement: it cannot be `reproduced` or `calibrated`.
COINCIDENCE_WORDS = re.compile(r"coinciden|no evidence|not evidence", re.IGNORECASE)
# A note in these words says the input is not used: it cannot be `used`.
NOT_USED_WORDS = re.compile(r"\bnot used\b|\bunused\b", re.IGNORECASE)


class PaperFileError(ValueError):
    """A `data/paper/*.yaml` file is missing, malformed, or has an invalid entry."""


@dataclass(frozen=True)
class Tolerance:
    """Tolerance of a comparison: exactly one of a relative or an absolute bound.

    Attributes
    ----------
    rel : float or None
        Relative bound, |value - reference| <= rel |reference|; finite, >= 0.
    abs : float or None
        Absolute bound, |value - reference| <= abs, in the entry's unit; finite, >= 0.

    Raises
    ------
    ValueError
        If both or neither bound is given, or the bound is negative or not finite.
    """

    rel: float | None = None
    abs: float | None = None

    def __post_init__(self):
        if (self.rel is None) == (self.abs is None):
            raise ValueError("a tolerance has exactly one of 'rel' or 'abs'")
        bound = self.rel if self.rel is not None else self.abs
        if not (isinstance(bound, (int, float)) and math.isfinite(bound) and bound >= 0):
            raise ValueError(f"a tolerance bound must be a finite number >= 0, got {bound!r}")

    def admits(self, value: float, reference: float) -> bool:
        """True when `value` matches `reference` within this tolerance.

        Parameters
        ----------
        value : float
            Our value.
        reference : float
            The source's value.

        Returns
        -------
        bool
            Whether the difference is within the bound.
        """
        error = abs(value - reference)
        if self.rel is not None:
            return error <= self.rel * abs(reference)
        return error <= self.abs

    def as_dict(self) -> dict:
        """The tolerance as written in data/paper and results.json.

        Returns
        -------
        dict
            ``{"rel": r}`` or ``{"abs": a}``.
        """
        return {"rel": self.rel} if self.rel is not None else {"abs": self.abs}

    def __str__(self) -> str:
        return f"{self.rel:.3g} rel" if self.rel is not None else f"{self.abs:.3g} abs"


# -- claims: checkable forms ------------------------------------------------------------------------------------
FORMS = ("ordering", "less_than", "greater_than", "stable", "unstable", "increasing", "decreasing", "holds")
_GRID_RTOL = 1e-9


@dataclass(frozen=True)
class Evaluation:
    """What a claim's form gives on our values: whether it holds, and the evidence in words.

    Attributes
    ----------
    holds : bool
        Whether the claim holds on our values.
    evidence : str
        The values or the check that decided it, in words (shown in the report).
    """

    holds: bool
    evidence: str


@dataclass(frozen=True)
class ClaimForm:
    """The checkable form of a source's claim (data/paper: ``form: {ordering: [a, b, c]}`` and so on).

    * ``ordering: [a, b, c]``: a > b > c strictly (the first is the largest);
    * ``less_than: [a, b]``: a < b; ``greater_than: [a, b]``: a > b;
    * ``stable: {over: [lo, hi], unit: u}`` or ``stable: {at: [x, ...], unit: u}``: every growth rate (largest real
      part of the eigenvalues, or any measure that is negative exactly when the motion decays) is < 0 on a grid of
      the named parameter that covers [lo, hi] (or contains each x); ``unstable``: every one is > 0;
    * ``increasing: {over: [lo, hi], unit: u}`` / ``decreasing``: strictly monotone along such a grid;
    * ``holds: true``: a property computed by a named check, given as a boolean with its evidence.

    Names are words (values passed by the notebook) or dotted ids of results recorded by the same notebook (their
    recorded values are used, and a calibrated one makes the claim calibrated).

    Attributes
    ----------
    kind : str
        One of ``FORMS``.
    names : tuple of str
        The compared names, for ``ordering``, ``less_than`` and ``greater_than``.
    over : tuple of float or None
        The interval [lo, hi] a grid must cover, for the grid forms.
    at : tuple of float
        The points a grid must contain, for ``stable``/``unstable`` given ``at``.
    unit : str
        Unit of the grid parameter.
    """

    kind: str
    names: tuple[str, ...] = ()
    over: tuple[float, float] | None = None
    at: tuple[float, ...] = ()
    unit: str = ""

    def describe(self) -> str:
        """The form in words, as the report shows it (``a > b > c``, ``stable over [0, 10] m/s``, ``holds``).

        Returns
        -------
        str
            The description.
        """
        if self.kind == "ordering":
            return " > ".join(self.names)
        if self.kind == "less_than":
            return f"{self.names[0]} < {self.names[1]}"
        if self.kind == "greater_than":
            return f"{self.names[0]} > {self.names[1]}"
        if self.kind == "holds":
            return "holds"
        where = (f"over [{self.over[0]:g}, {self.over[1]:g}] {self.unit}" if self.over is not None
                 else "at " + ", ".join(f"{x:g}" for x in self.at) + f" {self.unit}")
        return f"{self.kind} {where}"

    # evaluation ----------------------------------------------------------------------------------------------
    def evaluate(self, values=None, grid=None, observed=None) -> Evaluation:
        """Evaluate the form on our values; raises ValueError naming what is missing or malformed.

        Parameters
        ----------
        values : dict or array_like, optional
            For a comparison, ``{name: number}`` naming exactly the form's names; for a grid form, the measure at each
            grid point (growth rate, or the monotone quantity).
        grid : array_like, optional
            The grid of the named parameter, in the form's unit (grid forms only).
        observed : bool, optional
            The outcome of the named check (``holds`` only).

        Returns
        -------
        Evaluation
            Whether the claim holds, and the evidence.

        Raises
        ------
        ValueError
            If the arguments do not fit the form (missing or extra names, a grid that does not cover the interval or the
            points, non-finite values, `observed` given to another form or missing for ``holds``).
        """
        if self.kind == "holds":
            if not isinstance(observed, (bool, np.bool_)):
                raise ValueError(f"a 'holds' claim needs observed=True or False, got {observed!r}")
            if values is not None or grid is not None:
                raise ValueError("a 'holds' claim takes observed=..., not values or grid")
            return Evaluation(bool(observed), "the check " + ("holds" if observed else "fails"))
        if observed is not None:
            raise ValueError(f"a {self.kind!r} claim is evaluated from values, not from observed=")
        if self.kind in ("ordering", "less_than", "greater_than"):
            return self._compare(values, grid)
        return self._along_grid(values, grid)

    def _compare(self, values, grid) -> Evaluation:
        if grid is not None:
            raise ValueError(f"a {self.kind!r} claim takes no grid")
        if not isinstance(values, dict):
            raise ValueError(f"a {self.kind!r} claim needs values={{name: number}} for {list(self.names)}")
        missing = [n for n in self.names if n not in values]
        extra = sorted(set(values) - set(self.names))
        if missing or extra:
            raise ValueError(f"values must name exactly {list(self.names)} (missing {missing}, unknown {extra})")
        numbers = [_finite(values[n], n) for n in self.names]
        if self.kind == "less_than":
            numbers = numbers[::-1]
            names = self.names[::-1]
        else:
            names = self.names
        holds = all(a > b for a, b in zip(numbers, numbers[1:]))
        text = f"{names[0]} {numbers[0]:.4g}"
        for (a, b, name) in zip(numbers, numbers[1:], names[1:]):
            text += (" > " if a > b else " <= ") + f"{name} {b:.4g}"
        return Evaluation(holds, text)

    def _along_grid(self, values, grid) -> Evaluation:
        if grid is None or values is None:
            raise ValueError(f"a {self.kind!r} claim needs values=[...] along grid=[...] ({self.unit})")
        v = np.asarray(values, dtype=float).ravel()
        g = np.asarray(grid, dtype=float).ravel()
        if v.shape != g.shape or v.size == 0 or not (np.all(np.isfinite(v)) and np.all(np.isfinite(g))):
            raise ValueError(f"values and grid must be finite, non-empty and of one length (got {v.size}, {g.size})")
        if self.over is not None:
            lo, hi = self.over
            slack = _GRID_RTOL * max(1.0, abs(lo), abs(hi))
            if g.min() > lo + slack or g.max() < hi - slack:
                raise ValueError(f"the grid [{g.min():g}, {g.max():g}] does not cover the claim's range "
                                 f"[{lo:g}, {hi:g}] {self.unit}")
            inside = (g >= lo - slack) & (g <= hi + slack)
            if inside.sum() < 2:
                raise ValueError(f"at least two grid points are needed in [{lo:g}, {hi:g}] {self.unit}")
        else:
            inside = np.zeros(g.shape, bool)
            for x in self.at:
                hit = np.isclose(g, x, rtol=_GRID_RTOL, atol=_GRID_RTOL)
                if not hit.any():
                    raise ValueError(f"the grid has no point at {x:g} {self.unit}")
                inside |= hit
        order = np.argsort(g[inside], kind="stable")
        gs, vs = g[inside][order], v[inside][order]
        span = (f"[{gs[0]:g}, {gs[-1]:g}] {self.unit}" if gs.size > 1 else f"{gs[0]:g} {self.unit}")
        if self.kind == "stable":
            worst = int(np.argmax(vs))
            return Evaluation(bool(np.all(vs < 0)), f"largest growth rate {vs[worst]:.4g} at {gs[worst]:g} "
                                                    f"{self.unit} ({gs.size} points, {span})")
        if self.kind == "unstable":
            worst = int(np.argmin(vs))
            return Evaluation(bool(np.all(vs > 0)), f"smallest growth rate {vs[worst]:.4g} at {gs[worst]:g} "
                                                    f"{self.unit} ({gs.size} points, {span})")
        steps = np.diff(vs)
        holds = bool(np.all(steps > 0) if self.kind == "increasing" else np.all(steps < 0))
        return Evaluation(holds, f"{vs[0]:.4g} -> {vs[-1]:.4g} over {span}, "
                                 f"{int(np.sum(steps > 0))} rises and {int(np.sum(steps < 0))} falls")


def _finite(value, name) -> float:
    if isinstance(value, (bool, np.bool_)) or not np.isscalar(value) or not math.isfinite(float(value)):
        raise ValueError(f"value {name!r} must be a finite number, got {value!r}")
    return float(value)


def parse_form(raw) -> ClaimForm:
    """A :class:`ClaimForm` from its data/paper mapping; raises ValueError naming the problem.

    Parameters
    ----------
    raw : dict
        The entry's ``form`` mapping, with one key of ``FORMS``.

    Returns
    -------
    ClaimForm
        The parsed form.

    Raises
    ------
    ValueError
        For another key, a wrong number of names, names that are not distinct words or ids, or a grid form without
        a unit and a valid ``over`` (lo < hi) or ``at`` list.
    """
    if not isinstance(raw, dict) or len(raw) != 1:
        raise ValueError(f"form must be a mapping with one of {', '.join(FORMS)}, got {raw!r}")
    (kind, arg), = raw.items()
    if kind not in FORMS:
        raise ValueError(f"form must be one of {', '.join(FORMS)}, got {kind!r}")
    if kind == "holds":
        if arg is not True:
            raise ValueError("form 'holds' takes true (the source states that a property holds)")
        return ClaimForm(kind)
    if kind in ("ordering", "less_than", "greater_than"):
        count_ok = (len(arg) >= 2) if kind == "ordering" and isinstance(arg, list) else (
            isinstance(arg, list) and len(arg) == 2)
        if not count_ok:
            raise ValueError(f"form {kind!r} takes a list of {'two or more' if kind == 'ordering' else 'two'} names")
        if not all(isinstance(n, str) and NAME_PATTERN.match(n) for n in arg) or len(set(arg)) != len(arg):
            raise ValueError(f"form {kind!r}: names must be distinct lowercase words or dotted ids, got {arg!r}")
        return ClaimForm(kind, names=tuple(arg))
    if not isinstance(arg, dict) or not isinstance(arg.get("unit"), str) or not arg["unit"]:
        raise ValueError(f"form {kind!r} takes {{over: [lo, hi], unit: u}}" + (
            "" if kind in ("increasing", "decreasing") else " or {at: [x, ...], unit: u}"))
    keys = set(arg) - {"unit"}
    allowed = ({"over"}, {"at"}) if kind in ("stable", "unstable") else ({"over"},)
    if keys not in [set(a) for a in allowed]:
        raise ValueError(f"form {kind!r}: give exactly {' or '.join(next(iter(a)) for a in allowed)} with unit")
    if "over" in arg:
        over = arg["over"]
        if (not isinstance(over, list) or len(over) != 2 or not all(_is_number(x) for x in over)
                or not over[0] < over[1]):
            raise ValueError(f"form {kind!r}: over must be [lo, hi] with lo < hi, got {over!r}")
        return ClaimForm(kind, over=(float(over[0]), float(over[1])), unit=arg["unit"])
    at = arg["at"]
    if not isinstance(at, list) or not at or not all(_is_number(x) for x in at):
        raise ValueError(f"form {kind!r}: at must be a non-empty list of numbers, got {at!r}")
    return ClaimForm(kind, at=tuple(float(x) for x in at), unit=arg["unit"])


def _is_number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


# -- entries ----------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class SourceValue:
    """One entry of a source: a number it prints (result, input), a claim it makes, or a requirement it states.

    Attributes
    ----------
    id : str
        Dotted id, unique across data/paper (``section.quantity``).
    value : float or None
        The source's number in `unit`; None for a claim.
    unit : str
        Unit of `value` (``"-"`` when dimensionless).
    seed : str
        Key of the source document in ``SOURCES`` (``"talk"`` or ``"thesis"``).
    where : str
        Locator in that source (slide, page, equation, table, figure).
    kind : str
        ``"result"``, ``"input"``, ``"claim"`` or ``"requirement"``.
    tolerance : Tolerance or None
        How close ours must be to count as reproduced (None for a claim).
    note : str
        What the number is and how it was read off the source.
    notebook : str
        The notebook that records it (the file's stem).
    bound : str or None
        ``"upper"`` or ``"lower"`` when the source gives a bound, not a value.
    says : str
        A claim's statement, as the source makes it.
    form : ClaimForm or None
        A claim's checkable form.
    axis : bool
        Whether the entry is an axis limit read off a figure (property).
    """

    id: str
    value: float | None
    unit: str
    seed: str
    where: str
    kind: str
    tolerance: Tolerance | None
    note: str
    notebook: str
    bound: str | None = None
    says: str = ""
    form: ClaimForm | None = None

    @property
    def axis(self) -> bool:
        """True for an axis limit read off a source's figure (a bound with zero margin: our curve within it)."""
        return self.id.rsplit(".", 1)[-1] in AXIS_BOUNDS

    def admits(self, value: float, tolerance: Tolerance | None = None) -> bool:
        """True when `value` reproduces this number: within tolerance, or on the right side of a bound.

        Parameters
        ----------
        value : float
            Our value, in the entry's unit.
        tolerance : Tolerance, optional
            Replaces the entry's tolerance (a notebook's declared one).

        Returns
        -------
        bool
            Whether `value` reproduces the number.

        Raises
        ------
        ValueError
            For an entry without a number (a claim).
        """
        if self.value is None:
            raise ValueError(f"{self.id}: a claim has no number to compare with")
        tol = tolerance or self.tolerance
        if self.bound is None:
            return tol.admits(value, self.value)
        margin = tol.rel * abs(self.value) if tol.rel is not None else tol.abs
        return value <= self.value + margin if self.bound == "upper" else value >= self.value - margin

    @property
    def citation(self) -> str:
        """The bibliographic citation of the source document this entry comes from."""
        return SOURCES[self.seed]


def relative_error(value: float, reference: float) -> float | None:
    """|value - reference| / |reference|, or None when the reference is zero.

    Parameters
    ----------
    value : float
        Our value.
    reference : float
        The source's value.

    Returns
    -------
    float or None
        The relative error; None for a zero reference.
    """
    if reference == 0:
        return None
    return abs(value - reference) / abs(reference)


def _entry_error(path: Path, where: str, problem: str) -> PaperFileError:
    return PaperFileError(f"{path}: {where}: {problem}")


def _parse_tolerance(raw, path: Path, where: str) -> Tolerance:
    if not isinstance(raw, dict) or set(raw) - {"rel", "abs"} or len(raw) != 1:
        raise _entry_error(path, where, f"tolerance must be {{rel: x}} or {{abs: x}}, got {raw!r}")
    try:
        return Tolerance(**raw)
    except (TypeError, ValueError) as exc:
        raise _entry_error(path, where, f"tolerance: {exc}") from None


def _parse_entry(raw, index: int, path: Path, notebook: str) -> SourceValue:
    where = f"entry {index}"
    if not isinstance(raw, dict):
        raise _entry_error(path, where, f"an entry is a mapping, got {type(raw).__name__}")
    if isinstance(raw.get("id"), str):
        where = f"entry {index} ({raw['id']})"
    if raw.get("kind") not in KINDS:
        raise _entry_error(path, where, f"kind must be one of {', '.join(KINDS)}, got {raw.get('kind')!r}")
    kind = raw["kind"]
    required, optional = _KEYS[kind]
    missing = [key for key in required if key not in raw]
    if missing:
        raise _entry_error(path, where, f"missing key(s) {', '.join(missing)} (a {kind} has "
                                        f"{', '.join(required)})")
    unknown = sorted(set(raw) - set(required) - set(optional))
    if unknown:
        raise _entry_error(path, where, f"unknown key(s) {', '.join(unknown)} for a {kind}")
    if not isinstance(raw["id"], str) or not ID_PATTERN.match(raw["id"]):
        raise _entry_error(path, where, f"id must be dotted lowercase words, got {raw['id']!r}")
    text_keys = ("where", "note", "says") if kind == "claim" else ("unit", "where", "note")
    for key in text_keys:
        if not isinstance(raw[key], str):
            raise _entry_error(path, where, f"{key} must be a string, got {raw[key]!r}")
    if not raw["where"] or (kind == "claim" and not raw["says"]) or (kind != "claim" and not raw["unit"]):
        raise _entry_error(path, where, "unit (or says), and where must not be empty")
    if raw["seed"] not in SOURCES:
        raise _entry_error(path, where, f"seed must be one of {', '.join(SOURCES)}, got {raw['seed']!r}")
    if kind == "claim":
        if raw["id"].rsplit(".", 1)[-1] in AXIS_BOUNDS:
            raise _entry_error(path, where, "an axis limit is a result, not a claim")
        try:
            form = parse_form(raw["form"])
        except ValueError as exc:
            raise _entry_error(path, where, str(exc)) from None
        return SourceValue(id=raw["id"], value=None, unit="", seed=raw["seed"], where=raw["where"], kind=kind,
                           tolerance=None, note=raw["note"], notebook=notebook, says=raw["says"], form=form)
    value = raw["value"]
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise _entry_error(path, where, f"value must be a finite number, got {value!r}")
    bound = raw.get("bound")
    if bound not in (None, *BOUNDS):
        raise _entry_error(path, where, f"bound must be one of {', '.join(BOUNDS)}, got {bound!r}")
    tolerance = (_parse_tolerance(raw["tolerance"], path, where) if "tolerance" in raw else Tolerance(abs=0.0))
    suffix = raw["id"].rsplit(".", 1)[-1]
    if suffix in AXIS_BOUNDS:
        if kind != "result":
            raise _entry_error(path, where, f"an axis limit ({suffix}) is a result, not a {kind}")
        if bound not in (None, AXIS_BOUNDS[suffix]):
            raise _entry_error(path, where, f"an {suffix} is a {AXIS_BOUNDS[suffix]} bound, got bound {bound!r}")
        if tolerance != Tolerance(abs=0.0):
            raise _entry_error(path, where, "an axis limit is a bound with zero margin (our curve within the "
                                            f"source's axes): its tolerance must be {{abs: 0}}, got {raw['tolerance']!r}")
        bound = AXIS_BOUNDS[suffix]
    return SourceValue(
        id=raw["id"], value=float(value), unit=raw["unit"], seed=raw["seed"], where=raw["where"],
        kind=kind, tolerance=tolerance, note=raw["note"], notebook=notebook, bound=bound,
    )


@dataclass(frozen=True)
class PaperFile:
    """One validated `data/paper/NN_slug.yaml`: its entries and the section's verdict in plain words.

    Attributes
    ----------
    notebook : str
        The notebook slug the file belongs to (its stem).
    entries : list of SourceValue
        Its entries, validated.
    verdict : str
        One line summing up how the section reproduces (empty when none is written).
    """

    notebook: str
    entries: list[SourceValue] = field(default_factory=list)
    verdict: str = ""


def read_paper_file(path: str | Path) -> PaperFile:
    """Read and validate one `data/paper/NN_slug.yaml` file, with its verdict.

    Parameters
    ----------
    path : str or pathlib.Path
        The YAML file.

    Returns
    -------
    PaperFile
        Its entries and verdict.

    Raises
    ------
    PaperFileError
        If the file is missing or not valid YAML, its top-level keys, notebook name, verdict or entries are
        malformed, its ``sources`` differ from ``SOURCES`` or omit a cited source, or an entry is invalid.
    """
    path = Path(path)
    if not path.is_file():
        raise PaperFileError(f"{path}: no such source-number file")
    try:
        document = yaml.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        raise PaperFileError(f"{path}: not valid YAML: {exc}") from None
    if not isinstance(document, dict) or not {"notebook", "sources", "entries"} <= set(document) or (
            set(document) - {"notebook", "sources", "entries", "verdict"}):
        raise PaperFileError(f"{path}: top level must have exactly the keys 'notebook', 'sources' and 'entries' "
                             "(and optionally 'verdict')")
    notebook = document["notebook"]
    if notebook != path.stem or not NOTEBOOK_PATTERN.match(str(notebook)):
        raise PaperFileError(f"{path}: 'notebook' must equal the file name stem {path.stem!r}, got {notebook!r}")
    verdict = document.get("verdict", "")
    if not isinstance(verdict, str) or "\n" in verdict.strip():
        raise PaperFileError(f"{path}: 'verdict' must be one line of plain text")
    entries = document["entries"] or []
    if not isinstance(entries, list):
        raise PaperFileError(f"{path}: 'entries' must be a list")
    values = [_parse_entry(raw, i, path, notebook) for i, raw in enumerate(entries)]
    cited = document["sources"]
    if not isinstance(cited, dict) or any(SOURCES.get(key) != text for key, text in cited.items()):
        raise PaperFileError(f"{path}: 'sources' must map source keys to their citations exactly as in "
                             f"aselib.pipeline.provenance.SOURCES")
    missing = sorted({v.seed for v in values} - set(cited))
    if missing:
        raise PaperFileError(f"{path}: entries cite {', '.join(missing)} but 'sources' does not give its citation")
    seen: set[str] = set()
    for value in values:
        if value.id in seen:
            raise PaperFileError(f"{path}: id {value.id!r} appears twice")
        seen.add(value.id)
    return PaperFile(notebook, values, verdict.strip())


def load_paper_file(path: str | Path) -> list[SourceValue]:
    """Read and validate one `data/paper/NN_slug.yaml` file: its entries.

    Parameters
    ----------
    path : str or pathlib.Path
        The YAML file.

    Returns
    -------
    list of SourceValue
        Its validated entries (errors as :func:`read_paper_file`).
    """
    return read_paper_file(path).entries


def load_all_paper_values(paper_dir: str | Path) -> dict[str, SourceValue]:
    """All entries of every `NN_slug.yaml` in `paper_dir`, by id (ids are unique across files).

    Parameters
    ----------
    paper_dir : str or pathlib.Path
        The folder data/paper.

    Returns
    -------
    dict of str to SourceValue
        Every entry by id.

    Raises
    ------
    PaperFileError
        If an id appears in two files (or a file is invalid).
    """
    values: dict[str, SourceValue] = {}
    for path in sorted(Path(paper_dir).glob("*.yaml")):
        for value in load_paper_file(path):
            if value.id in values:
                raise PaperFileError(
                    f"{path}: id {value.id!r} is also in data/paper/{values[value.id].notebook}.yaml")
            values[value.id] = value
    return values


def load_verdicts(paper_dir: str | Path) -> dict[str, str]:
    """Each section's verdict (empty when none is written), by notebook.

    Parameters
    ----------
    paper_dir : str or pathlib.Path
        The folder data/paper.

    Returns
    -------
    dict of str to str
        Notebook slug -> its verdict line.
    """
    return {path.stem: read_paper_file(path).verdict for path in sorted(Path(paper_dir).glob("*.yaml"))}


# -- the rules --------------------------------------------------------------------------------------------------
def rule_violations(sv: SourceValue, record: dict, calibrations: dict | None = None) -> list[str]:
    """Every status rule (:data:`STATUS_RULES`) that a recorded row breaks; empty when it keeps them all.

    `record` is the row as saved in results.json (status, value, note, and as they apply tolerance, knob, sweep,
    unknown, from_input, holds); `calibrations` are the notebook's declared knobs, ``{knob: {"fitted_to": ...,
    "affects": [id patterns]}}``. The one implementation of the rules: the notebook's outputs apply it when a row
    is recorded, the report to every committed row.

    Parameters
    ----------
    sv : SourceValue
        The ledger entry the row records.
    record : dict
        The recorded row.
    calibrations : dict, optional
        The notebook's declared calibrations; none by default.

    Returns
    -------
    list of str
        One sentence per broken rule.
    """
    status = record.get("status")
    allowed = STATUSES[sv.kind]
    if status not in allowed or status == "pending":
        return [f"status must be one of {', '.join(s for s in allowed if s != 'pending')} for a source {sv.kind}, "
                f"got {status!r}"]
    note = record.get("note") or ""
    value = record.get("value")
    problems = []
    if status not in ("reproduced", "used", "met", "not-met", "calibrated") and not note.strip():
        problems.append(f"status {status!r} needs a note saying why")
    affecting = sorted(knob for knob, cal in (calibrations or {}).items()
                       if any(fnmatch.fnmatchcase(sv.id, pattern) for pattern in cal.get("affects", ())))
    knob = record.get("knob")
    undeclared = [k for k in (knob or "").split("; ") if k and k not in (calibrations or {})]
    if undeclared:
        problems.append(f"knob(s) {', '.join(undeclared)} not declared as calibrations of this notebook")
    if status == "calibrated" and not knob:
        problems.append("'calibrated' must name the knob that was fitted (calibrated_by=...)")
    if status in ("reproduced", "calibrated") and COINCIDENCE_WORDS.search(note):
        problems.append(f"its note calls it a coincidence or no evidence, so it cannot be {status!r}: "
                        "record it as 'coincident'")
    if status == "reproduced":
        if affecting:
            problems.append(f"it depends on the calibrated knob(s) {', '.join(affecting)}: it is 'calibrated', "
                            "not 'reproduced'")
        if knob:
            problems.append(f"it names the calibrated knob {knob!r}: it is 'calibrated', not 'reproduced'")
        if record.get("from_input"):
            problems.append(f"the match follows from an input ({record['from_input']}): it cannot be 'reproduced'")
    if sv.kind == "claim":
        holds = record.get("holds")
        if status in ("reproduced", "calibrated", "coincident") and holds is not True:
            problems.append(f"the claim's form does not hold on our values, so it cannot be {status!r}")
        if status == "contradicted" and holds is not False:
            problems.append("the claim's form holds on our values, so it cannot be 'contradicted'")
        if status == "not-reproducible" and holds is not None:
            problems.append("a 'not-reproducible' claim has no evaluation of ours")
        return problems
    if value is None:
        if status not in ("not-reproducible", "not-used"):
            problems.append(f"only a 'not-reproducible' result or a 'not-used' input may have no value "
                            f"(status {status!r})")
        return problems
    tolerance = Tolerance(**record["tolerance"]) if record.get("tolerance") else sv.tolerance
    if sv.axis and tolerance != Tolerance(abs=0.0):
        problems.append("an axis limit is a bound with zero margin; no tolerance may be set")
        tolerance = Tolerance(abs=0.0)
    within = sv.admits(float(value), tolerance)
    what = ("our curve is outside the source's axes" if sv.axis
            else "it is on the wrong side of the bound" if sv.bound else "it is outside tolerance")
    if status in ("reproduced", "calibrated", "coincident", "used", "met") and not within:
        problems.append(f"{what} ({float(value):.6g} vs {sv.value:.6g}), so it cannot be {status!r}")
    if status in ("differs", "not-met") and within:
        problems.append(f"it is within {'the axes' if sv.axis else 'the bound' if sv.bound else 'tolerance'} "
                        f"({float(value):.6g} vs {sv.value:.6g}), so it cannot be {status!r}")
    if status == "not-reproducible":
        if sv.axis:
            problems.append("an axis limit beside our curve is a bound, always checked: 'reproduced' (within the "
                            "axes), 'differs' (outside), or 'coincident'/'calibrated' when the extreme is an input")
        elif within:
            problems.append("a value within tolerance beside a 'not-reproducible' source number is a coincidence: "
                            "record it as 'coincident'")
    if status == "bracketed":
        sweep, unknown = record.get("sweep"), record.get("unknown")
        if not unknown:
            problems.append("'bracketed' must name the swept unknown (unknown=...)")
        if not sweep or len(sweep) != 2:
            problems.append("'bracketed' needs the sweep's range of this result (sweep=(lowest, highest))")
        elif not (min(sweep) < sv.value < max(sweep)):
            problems.append(f"the sweep [{min(sweep):.6g}, {max(sweep):.6g}] does not have the source's "
                            f"{sv.value:.6g} strictly inside (an end point does not bracket it)")
        if within:
            problems.append("it is within tolerance: 'bracketed' is for a value that does not match")
    if status == "used" and NOT_USED_WORDS.search(note):
        problems.append("its note says it is not used: record it as 'not-used'")
    return problems
