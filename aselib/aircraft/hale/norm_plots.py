"""The response figures of notebook 04 (layout of the talk's slides 59-64), longer than a notebook's drawing helpers
may be (CONTRIBUTING.md, "Notebooks"): they draw the responses they are given and return the arrays they plot."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class ResponseCurve:
    """One controller's response in a case figure.

    Attributes
    ----------
    name : str
        Legend name.
    tag : str
        Prefix of its saved arrays.
    color : str
        Matplotlib colour.
    response : dict
        ``hd.simulate_cases`` response (``t``, ``load_factor``, ``altitude``, ``root_bending_moment``, ``xi_i``).
    stable : bool
        Whether the loop is stable at this speed (an unstable one is dashed and cut).
    cut : int
        Samples drawn (``speed_range.cut_index``; all of them for a stable loop).
    """

    name: str
    tag: str
    color: str
    response: dict
    stable: bool
    cut: int


def case_figure(curves, span, trim_xi, half_span: float, n_modes: int, speed: float, title: str):
    """Load factor, altitude change, root-moment increment against time and the spanwise maximum stress of one case.

    Parameters
    ----------
    curves : sequence of ResponseCurve
        The controllers' responses.
    span : SpanwiseStress
        The spanwise stress rows (``hd.spanwise_stress_modal``).
    trim_xi : numpy.ndarray
        Modal coordinates of the 1-g trim at this speed (the trim stress is added).
    half_span : float
        Semispan, m (the stress abscissa is y/(b/2)).
    n_modes : int
        Modes of the simulation model.
    speed : float
        The case's airspeed, m/s (named in the legend of an unstable loop).
    title : str
        The figure's title.

    Returns
    -------
    tuple
        ``(figure, arrays)``.
    """
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(7, 7.2))
    arrays = {}
    for c in curves:
        r, k = c.response, c.cut
        style = "-" if c.stable else "--"
        label = c.name if c.stable else (f"{c.name}: unstable at {speed:g} m/s" +
                                         (f", cut at t = {r['t'][k - 1]:.3g} s (x)" if k < len(r["t"]) else ""))
        t = r["t"][:k]
        series = {"load_factor": 1 + r["load_factor"][:k], "altitude": r["altitude"][:k],
                  "root_moment_increment": r["root_bending_moment"][:k]}
        for ax, q in ((axes[0, 0], "load_factor"), (axes[1, 0], "altitude"), (axes[0, 1], "root_moment_increment")):
            ax.plot(t, series[q], color=c.color, ls=style, label=label if q == "load_factor" else None)
            if k < len(r["t"]):
                ax.plot(t[-1], series[q][-1], "x", color=c.color, ms=7)
        xi = np.vstack([r[f"xi_{i + 1}"][:k] for i in range(n_modes)])
        max_stress = np.abs(span.stress(trim_xi)[:, None] + span.stress(xi)).max(axis=1) / 1e6
        axes[1, 1].plot(span.y / half_span, max_stress, color=c.color, ls=style, marker=".", ms=3)
        arrays.update({f"{c.tag}_t": t, f"{c.tag}_load_factor": series["load_factor"],
                       f"{c.tag}_altitude": series["altitude"],
                       f"{c.tag}_root_moment_increment": series["root_moment_increment"],
                       f"{c.tag}_max_stress_mpa": max_stress})
    arrays.update(span_fraction=span.y / half_span)
    axes[0, 0].set_ylabel("Load factor (g)")
    axes[1, 0].set_ylabel("Altitude change (m)")
    axes[0, 1].set_ylabel("Root bending moment increment (N m)")
    axes[1, 1].set_ylabel("Max. stress (MPa)" + (" (unstable: up to the cut)" if any(not c.stable for c in curves)
                                                 else ""))
    for ax in (axes[0, 0], axes[1, 0], axes[0, 1]):
        ax.set_xlabel("Time (s)")
    axes[1, 1].set_xlabel("Span position y/(b/2)")
    axes[1, 1].set_ylim(bottom=0)
    fig.suptitle(title)
    fig.legend(loc="lower center", ncol=2, fontsize=7.5, frameon=False)   # below the axes: no curve is covered
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    return fig, arrays
