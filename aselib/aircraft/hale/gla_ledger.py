"""The Dryden comparison of notebook 03 (talk, slides 46 and 49): which of our turbulence statistics face which
source number, with which status rule and which explanation.

The functions read the statistics of :func:`aselib.aircraft.hale.gust_alleviation.dryden_statistics` and the
source's ledger (``data/paper``, as :func:`aselib.pipeline.provenance.load_all_paper_values` returns it) and return
:class:`LedgerRow` s: the table cells and the entry to record. The notebook records each entry with
``NotebookOutputs.result`` (whose own rules then apply) and completes the row with the recorded status.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from aselib.aircraft.hale.gust_alleviation import SIGNALS

#: the two signals of the scale-free comparison
RATIO_SIGNALS = ("load_factor", "root_stress")


@dataclass(frozen=True)
class LedgerEntry:
    """One number to record.

    Attributes
    ----------
    id : str
        Result id (the ledger's id when the source prints it).
    value : float
        Our value.
    unit : str
        Its unit.
    status : str or None
        The status word, or None for the outputs' default (README, "Status words").
    note : str
        Why, in words.
    """

    id: str
    value: float
    unit: str
    status: str | None
    note: str


@dataclass(frozen=True)
class LedgerRow:
    """A table row: its cells, the entry it records (None: nothing recorded) and, when the row's status is not the
    recorded one, that fixed text (``"(not printed)"``, ``"(variant)"``).

    Attributes
    ----------
    cells : list
        The cells before the status column.
    entry : LedgerEntry or None
        What to record.
    fixed_status : str or None
        The status cell when it is not the recorded status.
    """

    cells: list
    entry: LedgerEntry | None = None
    fixed_status: str | None = None


def coincidence_entry(source, value: float, unit: str, note: str) -> LedgerEntry:
    """An absolute level of slides 46/49: within tolerance only by coincidence (the other entries of the same table
    differ by large factors), else ``differs``.

    Parameters
    ----------
    source : SourceValue
        The ledger entry.
    value : float
        Our value.
    unit : str
        The source's unit.
    note : str
        The reason the levels are not comparable.

    Returns
    -------
    LedgerEntry
        ``coincident`` within tolerance, else ``differs``.
    """
    if source.admits(value):
        return LedgerEntry(source.id, value, unit, "coincident",
                           "within tolerance by coincidence: the other entries of the table differ by large factors "
                           "(different aircraft and design), so this is no evidence of agreement; " + note)
    return LedgerEntry(source.id, value, unit, "differs", note)


def dryden_rows(stats: dict, names, prefix: str, paper: dict, labels: dict) -> list[LedgerRow]:
    """Slide 46's (or 49's) table of average RMS and peak values against ours.

    Parameters
    ----------
    stats : dict
        ``{controller: DrydenStatistics}``.
    names : sequence of str
        Controllers, in table order.
    prefix : str
        Id prefix (``"mpc.dryden"`` or ``"mpc.crippled"``).
    paper : dict
        ``{id: SourceValue}``.
    labels : dict
        Display name of each controller.

    Returns
    -------
    list of LedgerRow
        Cells [kind, controller, signal, source, ours (mean), std over the realisations].
    """
    rows = []
    for kind in ("rms", "peak"):
        for n in names:
            for s in SIGNALS:
                rid = f"{prefix}.{n}.{s}.{kind}"
                value, spread = stats[n].mean(kind, s), stats[n].std(kind, s)
                if rid not in paper:
                    rows.append(LedgerRow([kind, labels[n], s, None, value, spread], fixed_status="(not printed)"))
                    continue
                sv = paper[rid]
                why = ("absolute levels: the stress column's units are in question (section 5) and our aircraft "
                       "and design differ; the scale-free ratios to no GLA are the comparison")
                if n == "no_gla" and s == "elevator":
                    why = ("our 'no GLA' holds the surfaces at trim; the source's row moves the elevator, so its "
                           "baseline has an undescribed pitch loop")
                if "garbled" in sv.note or "printed '" in sv.note:
                    why += "; the source value is garbled by extraction (see data/paper note)"
                entry = coincidence_entry(sv, value, sv.unit,
                                          why + f"; mean of {stats[n].n} realisations, std {spread:.3g}")
                rows.append(LedgerRow([kind, labels[n], s, sv.value, value, spread], entry))
    return rows


def ratio_reason(name: str, signal: str, ours: float, src: float, label: str, prefix: str = "mpc.dryden") -> str:
    """Why our RMS ratio differs from the source's (slides 46 and 49).

    Parameters
    ----------
    name : str
        Controller.
    signal : str
        ``"load_factor"`` or ``"root_stress"``.
    ours, src : float
        Our ratio and the source's.
    label : str
        The controller's display name.
    prefix : str
        ``"mpc.dryden"`` (healthy) or ``"mpc.crippled"``.

    Returns
    -------
    str
        The explanation.
    """
    more = "above" if ours > src else "below"
    if prefix == "mpc.crippled" and src > 1.5:
        return (f"ours {more} the source's: the source's crippled {label} is {src:.2f} times the healthy "
                "no-GLA RMS, so its (undescribed) damage changes the aircraft itself or destabilises its loop; "
                "a loss of control effectiveness (ours) cannot do that with surfaces limited to 10 deg")
    if name in ("lqr", "mpc") and src > 1:
        return (f"ours {more} the source's; the source's plain MPC and LQR raise the RMS "
                f"{'load factor' if signal == 'load_factor' else 'stress'} above no GLA, ours "
                f"{'do' if ours > 1 else 'do not'}: its weights, model and sample time are unknown")
    return f"ours {more} the source's: its weights, model, preview and sample time are unknown"


def rms_ratio(stats: dict, name: str, signal: str) -> float:
    """The ratio of the averages: mean RMS of `name` over the mean RMS without GLA (scale-free, slide 46)."""
    return stats[name].mean("rms", signal) / stats["no_gla"].mean("rms", signal)


def ratio_rows(stats: dict, names, prefix: str, paper: dict, labels: dict) -> list[LedgerRow]:
    """Each controller's RMS relative to no GLA against the source's ratio of its two printed entries.

    Parameters
    ----------
    stats : dict
        ``{controller: DrydenStatistics}`` (with ``"no_gla"``).
    names : sequence of str
        Controllers.
    prefix : str
        ``"mpc.dryden"`` or ``"mpc.crippled"``.
    paper : dict
        ``{id: SourceValue}``.
    labels : dict
        Display names.

    Returns
    -------
    list of LedgerRow
        Cells [controller, signal, source ratio, ours, std of the per-realisation ratio]; within tolerance the
        outputs' default status (``coincident`` for the crippled aircraft, a different physical case), else
        ``differs`` with :func:`ratio_reason`; a variant (not in the source) is recorded with the source's MPC with
        PE beside it.
    """
    rows = []
    for n in names:
        for s in RATIO_SIGNALS:
            i = SIGNALS.index(s)
            ours = rms_ratio(stats, n, s)
            per = stats[n].ratio_rms[:, i]
            spread = float(np.std(per, ddof=1))
            n_real = stats[n].n
            rid = f"{prefix}.{n}.{s}.rms_ratio_to_no_gla"
            note = (f"ratio of the averages over {n_real} realisations; per-realisation ratios "
                    f"{per.min():.3f}..{per.max():.3f} (std {spread:.3f}, "
                    f"standard error of the mean {spread / np.sqrt(n_real):.3f})")
            if rid in paper and prefix == "mpc.crippled" and paper[rid].admits(ours, paper[rid].tolerance):
                entry = LedgerEntry(rid, ours, "-", "coincident",
                                    note + "; within tolerance by coincidence, under a different physical case: "
                                           "our damage leaves the turbulence response near the healthy one, the "
                                           "source's does not (its crippled LQR: 1.88 times the healthy no-GLA "
                                           "stress)")
                rows.append(LedgerRow([labels[n], s, paper[rid].value, ours, spread], entry))
            elif rid in paper:
                entry = LedgerEntry(rid, ours, "-", None, note) if paper[rid].admits(ours, paper[rid].tolerance) \
                    else LedgerEntry(rid, ours, "-", "differs",
                                     note + "; " + ratio_reason(n, s, ours, paper[rid].value, labels[n], prefix))
                rows.append(LedgerRow([labels[n], s, paper[rid].value, ours, spread], entry))
            else:
                src = paper.get(rid.replace("mpc_pe_bias", "mpc_pe"))
                entry = LedgerEntry(rid, ours, "-", None, "variant; " + note + (
                    f"; the source's MPC with PE: {src.value:.3f}" if src else ""))
                rows.append(LedgerRow([labels[n], s, src.value if src else None, ours, spread], entry,
                                      fixed_status="(variant)"))
    return rows


def ratio_arrays(stats: dict, names, prefix: str, paper: dict) -> dict:
    """The arrays of the ratio figure per signal: ours (ratio of the averages), the standard deviation of the
    per-realisation ratio and the source's ratio (NaN where not printed).

    Parameters
    ----------
    stats : dict
        ``{controller: DrydenStatistics}`` (with ``"no_gla"``).
    names : sequence of str
        Controllers (bars).
    prefix : str
        Id prefix.
    paper : dict
        ``{id: SourceValue}``.

    Returns
    -------
    dict
        ``{"<signal>_ours" | "<signal>_std" | "<signal>_source": numpy.ndarray}`` for load factor and root stress.
    """
    arrays = {}
    for s in RATIO_SIGNALS:
        i = SIGNALS.index(s)
        arrays[f"{s}_ours"] = np.array([rms_ratio(stats, n, s) for n in names])
        arrays[f"{s}_std"] = np.array([np.std(stats[n].ratio_rms[:, i], ddof=1) for n in names])
        arrays[f"{s}_source"] = np.array([paper[f"{prefix}.{n}.{s}.rms_ratio_to_no_gla"].value
                                          if f"{prefix}.{n}.{s}.rms_ratio_to_no_gla" in paper else np.nan
                                          for n in names])
    return arrays
