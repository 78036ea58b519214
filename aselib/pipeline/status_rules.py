"""Status rules that several notebooks apply to a source number before recording it (README, "Status words").

Each function reads one ledger entry (:class:`aselib.pipeline.provenance.SourceValue`) and our value and returns the
status word (and, where the rule adds one, the sentence that explains it); the notebook passes them on to
:meth:`aselib.pipeline.outputs.NotebookOutputs.result`, whose own checks (``rule_violations``) still apply.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def sweep_status(source, value: float, swept, *, calibrated: bool = False) -> str:
    """The status of a prediction whose named unknowns were swept (README, "Status words": bracketed).

    Parameters
    ----------
    source : SourceValue
        The ledger entry of the source's number (its ``admits`` applies the entry's tolerance).
    value : float
        Our value at the nominal knobs.
    swept : array_like
        Our value over the shown sweep of the unknowns (NaN where a case has no answer, ignored).
    calibrated : bool
        Whether the design uses a knob fitted to the same source (then an agreement is ``calibrated``).

    Returns
    -------
    str
        ``"calibrated"`` or ``"reproduced"`` within tolerance; otherwise ``"bracketed"`` when the finite swept
        values lie strictly on both sides of the source's number, else ``"differs"``.
    """
    if source.admits(value):
        return "calibrated" if calibrated else "reproduced"
    swept = np.asarray(swept, float)
    finite = swept[np.isfinite(swept)]
    spans = len(finite) and finite.min() < source.value < finite.max()
    return "bracketed" if spans else "differs"


@dataclass(frozen=True)
class AxisVerdict:
    """What to record for our plotted extreme against a figure-read axis limit.

    Attributes
    ----------
    status : str or None
        ``"coincident"``, ``"differs"``, or None (the outputs' default for a value within the source's bound).
    note : str
        The caller's note with the rule's sentence appended.
    from_input : str or None
        The input the extreme merely repeats (for a ``coincident`` row), else None.
    """

    status: str | None
    note: str
    from_input: str | None = None


def axis_limit_verdict(source, value: float, note: str, *, at_start: bool = False,
                       start_input: str = "the initial disturbance") -> AxisVerdict:
    """An axis limit read off a source figure is a bound (README, "Status words") on our plotted extreme.

    Parameters
    ----------
    source : SourceValue
        The ledger entry of the axis limit (a bound: ``admits`` says whether our extreme lies within the axes).
    value : float
        Our plotted extreme.
    note : str
        The caller's note (what was plotted, what the source omits).
    at_start : bool
        Whether the extreme is the run's initial value, an assumed input: within the axes it is then no evidence.
    start_input : str
        Names that input in the record.

    Returns
    -------
    AxisVerdict
        Within the axes and at the start: ``coincident``; within: no status (the outputs decide); outside:
        ``differs``.
    """
    inside = source.admits(value)
    if inside and at_start:
        return AxisVerdict("coincident", note + f" Within the slide's axes, but the extreme is our assumed "
                                                f"{start_input.removeprefix('the ')} itself: no evidence.",
                           from_input=start_input)
    if inside:
        return AxisVerdict(None, note + " Within the slide's axes.")
    return AxisVerdict("differs", note + " Outside the slide's axes.")


def claim_status(form, *, values=None, grid=None, observed=None) -> str | None:
    """The status of a source claim evaluated on our values: the outputs' default when its form holds, else
    ``"contradicted"`` (README, "Status words"; the reason belongs in the record's note).

    Parameters
    ----------
    form : ClaimForm
        The claim's checkable form (``data/paper``, ``form:``).
    values, grid, observed
        Our values, as :meth:`aselib.pipeline.provenance.ClaimForm.evaluate` takes them.

    Returns
    -------
    str or None
        None (the outputs record ``reproduced`` or ``calibrated``) or ``"contradicted"``.
    """
    return None if form.evaluate(values, grid, observed).holds else "contradicted"
