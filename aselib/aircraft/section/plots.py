"""Figures of the typical-section notebook that are longer than a notebook's drawing helpers may be
(CONTRIBUTING.md, "Notebooks"): they draw what they are given and return the arrays they plot."""
from __future__ import annotations

import numpy as np


def closed_loop_figure(runs_labels, title: str, flap_limit_deg: float):
    """Plunge, pitch and flap of one to two runs against time (layout of the talk's slides 93-95).

    Parameters
    ----------
    runs_labels : sequence of (Simulation, str)
        The runs and their legend labels (solid, then dashed).
    title : str
        The figure's title.
    flap_limit_deg : float
        The flap limit drawn as dashed lines, deg.

    Returns
    -------
    tuple
        ``(figure, arrays)``: the matplotlib figure and the plotted arrays (``t_i``, ``h_i``, ``theta_i``,
        ``beta_i`` per run, SI units) to save with it.
    """
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(7, 6.4))
    for (sim, label), style in zip(runs_labels, ("-", "--")):
        axes[0].plot(sim.t, sim.state("h") * 100, ls=style, label=label)
        axes[1].plot(sim.t, np.degrees(sim.state("theta")), ls=style, label=label)
        axes[2].plot(sim.t, np.degrees(sim.beta), ls=style, label=label)
    axes[0].set_ylabel("plunge (cm)")
    axes[1].set_ylabel("pitch (deg)")
    axes[2].set_ylabel("flap (deg)")
    axes[2].set_xlabel("time (s)")
    axes[2].axhline(flap_limit_deg, color="0.6", lw=0.6, ls="--")
    axes[2].axhline(-flap_limit_deg, color="0.6", lw=0.6, ls="--")
    axes[0].legend(fontsize=8, loc="upper right")
    axes[0].set_title(title)
    fig.tight_layout()
    arrays = {}
    for i, (sim, _) in enumerate(runs_labels):
        arrays.update({f"t_{i}": sim.t, f"h_{i}": sim.state("h"), f"theta_{i}": sim.state("theta"),
                       f"beta_{i}": sim.beta})
    return fig, arrays
