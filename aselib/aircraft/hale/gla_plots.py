"""Figures of the gust-alleviation notebook (talk, slides 44-49) that are longer than a notebook's drawing helpers may
be (CONTRIBUTING.md, "Notebooks"). Each returns the figure and the arrays it plots, to be saved together; the
quantities are computed by :func:`response_arrays` and :func:`aselib.aircraft.hale.gla_ledger.ratio_arrays`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from aselib.aircraft.hale.gust_alleviation import bending_stress_modal

#: the six panels of slides 44-45: (label, output or derived quantity)
RIGID_BODY_PANELS = (("load factor increment [g]", "load_factor", 1.0), ("pitch [deg]", "pitch", np.degrees),
                     ("pitch rate [deg/s]", "pitch_rate", np.degrees),
                     ("angle of attack [deg]", "angle_of_attack", np.degrees), ("altitude [m]", "altitude", 1.0),
                     ("airspeed [m/s]", "airspeed", 1.0))


@dataclass(frozen=True)
class Styles:
    """Display name, colour and line style of each controller.

    Attributes
    ----------
    label, color, style : dict
        ``{controller: value}``.
    """

    label: dict
    color: dict
    style: dict


def stress_along_span(run, aircraft, fraction: float) -> tuple[float, np.ndarray]:
    """The incremental bending stress at a span station over a run, from its modal coordinates.

    Parameters
    ----------
    run : GlaRun
        The run (states named ``xi_1..xi_n``).
    aircraft : HaleAircraft
        The plant's aircraft (its modes give the stress row).
    fraction : float
        Span station as a fraction of the half span (0: root).

    Returns
    -------
    tuple
        ``(y, stress)``: the station, m, and the stress increment over time, Pa.
    """
    y, row = bending_stress_modal(aircraft, fraction)
    xi = run.x[:, [run.state_names.index(f"xi_{k + 1}") for k in range(aircraft.n_modes)]]
    return y, xi @ row


def _apply(scale, values):
    return scale(values) if callable(scale) else values * scale


def response_figures(runs: dict, names, duration: float, aircraft, u_max, title: str, styles: Styles,
                     mode_labels) -> list:
    """The three response figures of slides 44-45 (and 47-48) for one gust duration.

    Parameters
    ----------
    runs : dict
        ``{(controller, L_g): GlaRun}``.
    names : sequence of str
        Controllers to draw (the first gives the time axis and the gust).
    duration : float
        L_g of the runs drawn, s.
    aircraft : HaleAircraft
        The plant's aircraft (mid-span stress row).
    u_max : array_like
        Surface limits (elevator, aileron), rad, drawn as dotted lines.
    title : str
        Title prefix.
    styles : Styles
        Labels, colours, line styles.
    mode_labels : sequence of str
        Names of the first four modes.

    Returns
    -------
    list of tuple
        ``[(stem, figure, arrays)]`` with stems ``rigid_body``, ``structure``, ``surfaces``.
    """
    import matplotlib.pyplot as plt

    Lg = float(duration)
    first = runs[(names[0], Lg)]
    t = first.t
    figures = []
    fig, axes = plt.subplots(3, 2, figsize=(7, 7), sharex=True)
    arrays = {"t": t, "gust": first.gust}
    for ax, (label, output, scale) in zip(axes.flat, RIGID_BODY_PANELS):
        for name in names:
            y = _apply(scale, runs[(name, Lg)].out(output))
            ax.plot(t, y, color=styles.color[name], ls=styles.style[name], label=styles.label[name])
            arrays[f"{name}_{label.split(' [')[0].replace(' ', '_')}"] = y
        ax.set_ylabel(label, fontsize=8)
    axes[0, 0].legend(fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
        ax.set_xlim(0, 4)
    fig.suptitle(f"{title}: load factor and rigid-body states, $L_g$ = {Lg:g} s", fontsize=10)
    fig.tight_layout()
    figures.append(("rigid_body", fig, arrays))

    fig, axes = plt.subplots(3, 2, figsize=(7, 7), sharex=True)
    arrays = {"t": t}
    for k in range(4):
        ax = axes.flat[k]
        for name in names:
            xi = runs[(name, Lg)].state(f"xi_{k + 1}")
            ax.plot(t, xi, color=styles.color[name], ls=styles.style[name], label=styles.label[name])
            arrays[f"{name}_xi_{k + 1}"] = xi
        ax.set_ylabel(f"$\\xi_{k + 1}$ ({mode_labels[k]})", fontsize=8)
    y_mid = None
    for name in names:
        r = runs[(name, Lg)]
        root = r.out("root_stress") / 1e6
        y_mid, mid = stress_along_span(r, aircraft, 0.5)
        mid = mid / 1e6
        axes[2, 0].plot(t, root, color=styles.color[name], ls=styles.style[name])
        axes[2, 1].plot(t, mid, color=styles.color[name], ls=styles.style[name])
        arrays[f"{name}_root_stress"], arrays[f"{name}_mid_stress"] = root, mid
    axes[2, 0].set_ylabel("root stress increment [MPa]", fontsize=8)
    axes[2, 1].set_ylabel(f"stress at y = {y_mid:.1f} m [MPa]", fontsize=8)
    axes[0, 0].legend(fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
        ax.set_xlim(0, 4)
    fig.suptitle(f"{title}: modal amplitudes, root and mid-span stresses, $L_g$ = {Lg:g} s", fontsize=10)
    fig.tight_layout()
    figures.append(("structure", fig, arrays))

    fig, axes = plt.subplots(2, 1, figsize=(7, 4.6), sharex=True)
    arrays = {"t": t}
    for ax, (k, label) in zip(axes, ((0, "elevator"), (1, "aileron"))):
        for name in names:
            if name == "no_gla":
                continue
            u = np.degrees(runs[(name, Lg)].u[:, k])
            ax.step(t, u, where="post", color=styles.color[name], ls=styles.style[name], label=styles.label[name])
            arrays[f"{name}_{label}"] = u
        for s in (-1, 1):
            ax.axhline(s * np.degrees(u_max[k]), color="k", lw=0.6, ls=":")
        ax.set_ylabel(f"{label} [deg]")
    axes[0].legend(fontsize=7, ncol=3)
    axes[1].set_xlabel("time [s]")
    axes[1].set_xlim(0, 4)
    fig.suptitle(f"{title}: control surfaces (dotted: limits), $L_g$ = {Lg:g} s", fontsize=10)
    fig.tight_layout()
    figures.append(("surfaces", fig, arrays))
    return figures


def ratio_figure(arrays: dict, names, title: str, styles: Styles):
    """Bars of our RMS ratios to no GLA (with their spread) against the source's (slides 46 and 49).

    Parameters
    ----------
    arrays : dict
        :func:`aselib.aircraft.hale.gla_ledger.ratio_arrays` of the same controllers.
    names : sequence of str
        Controllers (bars).
    title : str
        The figure's title.
    styles : Styles
        Labels and colours.

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(7, 3.2), sharey=True)
    for ax, s in zip(axes, ("load_factor", "root_stress")):
        x = np.arange(len(names))
        ax.bar(x, arrays[f"{s}_ours"], yerr=arrays[f"{s}_std"], color=[styles.color[n] for n in names], alpha=0.8,
               capsize=3, label="ours")
        ax.plot(x, arrays[f"{s}_source"], "k_", ms=18, mew=2, label="source")
        ax.axhline(1.0, color="k", lw=0.6)
        ax.set_xticks(x, [styles.label[n].replace(" with ", "\nwith ") for n in names], fontsize=7)
        ax.set_title(s.replace("_", " "), fontsize=9)
    axes[0].set_ylabel("RMS / RMS without GLA")
    axes[0].legend(fontsize=7)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return fig
