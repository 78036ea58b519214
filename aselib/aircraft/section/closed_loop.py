"""Measures of a typical-section run (talk, slides 93-95): the closed-loop table's metrics, whether an oscillation
persists, and the extremes plotted against the slides' axes.

Each function reads a :class:`aselib.aircraft.section.typical_section.Simulation` (its ``t``, ``beta``,
``escaped`` and ``state(name)``) and computes nothing else from the model.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: |theta| band of the settling time, rad (0.5 deg)
SETTLE_BAND = math.radians(0.5)


@dataclass(frozen=True)
class ClosedLoopMetrics:
    """The closed-loop table's row for one run (talk, slides 93-95).

    Attributes
    ----------
    peak_pitch_deg : float
        max |theta| over the run, deg.
    rms_pitch_deg : float
        RMS of theta over the run, deg.
    rms_plunge_cm : float
        RMS of h over the run, cm.
    settling_time : float
        Time of the last sample with |theta| above the band (0 when it never leaves it), s; the run's end when the
        motion does not settle.
    flap_limit_fraction : float
        Fraction of the samples with the flap at its limit (within 0.1 %).
    escaped : bool
        Whether the run stopped at the model's amplitude limit.
    """

    peak_pitch_deg: float
    rms_pitch_deg: float
    rms_plunge_cm: float
    settling_time: float
    flap_limit_fraction: float
    escaped: bool

    def row(self) -> list:
        """The metrics in table order.

        Returns
        -------
        list
            [peak pitch, RMS pitch, RMS plunge, settling time, flap-limit fraction, escaped].
        """
        return [self.peak_pitch_deg, self.rms_pitch_deg, self.rms_plunge_cm, self.settling_time,
                self.flap_limit_fraction, self.escaped]


def closed_loop_metrics(sim, flap_limit: float, *, band: float = SETTLE_BAND) -> ClosedLoopMetrics:
    """Peak and RMS pitch, RMS plunge, settling time and time at the flap limit of one run.

    Parameters
    ----------
    sim : Simulation
        The run.
    flap_limit : float
        The flap's saturation angle, rad.
    band : float, optional
        |theta| band of the settling time, rad (default 0.5 deg).

    Returns
    -------
    ClosedLoopMetrics
        The table row.

    Raises
    ------
    ValueError
        If `flap_limit` is not positive.
    """
    if flap_limit <= 0:
        raise ValueError(f"flap_limit must be positive, got {flap_limit}")
    theta = sim.state("theta")
    outside = np.nonzero(np.abs(theta) > band)[0]
    settle = sim.t[outside[-1]] if len(outside) else 0.0
    return ClosedLoopMetrics(np.degrees(np.max(np.abs(theta))), np.degrees(np.sqrt(np.mean(theta ** 2))),
                             100 * np.sqrt(np.mean(sim.state("h") ** 2)), settle,
                             np.mean(np.abs(sim.beta) >= 0.999 * flap_limit), bool(sim.escaped))


def final_pitch_amplitude_deg(sim) -> float:
    """Pitch amplitude over the last 30 % of the run.

    Parameters
    ----------
    sim : Simulation
        The run.

    Returns
    -------
    float
        Half the peak-to-peak pitch over the last 30 %, deg; infinite when the run left the model's range.
    """
    return float("inf") if sim.escaped else np.degrees(sim.amplitude("theta"))


def oscillation_persists(sim) -> bool:
    """Whether the pitch oscillation does not decay.

    Parameters
    ----------
    sim : Simulation
        The run.

    Returns
    -------
    bool
        True when the run escaped, or its amplitude over the last 30 % is at least 0.95 of that over the 30 %
        before it (samples 40-70 %).
    """
    theta = sim.state("theta")
    earlier = theta[int(0.4 * len(theta)):int(0.7 * len(theta))]
    return bool(sim.escaped) or sim.amplitude("theta") >= 0.95 * 0.5 * float(np.ptp(earlier))


@dataclass(frozen=True)
class PanelExtremes:
    """The extremes of one plotted quantity over the runs of a figure.

    Attributes
    ----------
    low, high : float
        Smallest and largest value over all runs, in `unit`.
    unit : str
        The plotted unit.
    starts : list of float
        Each run's initial value (an extreme equal to one of them is the assumed disturbance).
    """

    low: float
    high: float
    unit: str
    starts: list

    def at_start(self, value: float) -> bool:
        """Whether `value` is one of the runs' initial values.

        Parameters
        ----------
        value : float
            An extreme.

        Returns
        -------
        bool
            True when it equals an initial value to 1e-12 (relative above 1).
        """
        return any(abs(value - s) <= 1e-12 * max(1.0, abs(s)) for s in self.starts)


def panel_extremes(runs) -> dict:
    """Plunge (m), pitch (rad) and flap (deg) extremes over the runs of one slide-93-95 figure.

    Parameters
    ----------
    runs : sequence of Simulation
        The runs drawn together.

    Returns
    -------
    dict
        ``{"plunge" | "pitch" | "flap": PanelExtremes}``.
    """
    series = {"plunge": (lambda r: r.state("h"), "m"), "pitch": (lambda r: r.state("theta"), "rad"),
              "flap": (lambda r: np.degrees(r.beta), "deg")}
    return {panel: PanelExtremes(min(f(r).min() for r in runs), max(f(r).max() for r in runs), unit,
                                 [f(r)[0] for r in runs])
            for panel, (f, unit) in series.items()}
