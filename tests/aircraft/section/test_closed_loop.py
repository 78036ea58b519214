"""Measures of typical-section runs on histories whose answers are known in closed form."""
import math

import numpy as np
import pytest

from aselib.aircraft.section.closed_loop import (SETTLE_BAND, closed_loop_metrics, final_pitch_amplitude_deg,
                                                 oscillation_persists, panel_extremes)
from aselib.aircraft.section.typical_section import Simulation

T = np.linspace(0.0, 20.0, 20001)


def history(theta, h=None, beta=None, escaped=False):
    h = np.zeros_like(T) if h is None else h
    beta = np.zeros_like(T) if beta is None else beta
    return Simulation(T, np.column_stack([h, theta]), beta, np.full_like(T, 10.0), ("h", "theta"), 0, escaped)


def test_metrics_of_a_sinusoid_and_of_a_decay():
    amp = 0.05
    sim = history(amp * np.sin(2 * np.pi * T), h=0.01 * np.cos(2 * np.pi * T))
    m = closed_loop_metrics(sim, math.radians(15.0))
    assert m.peak_pitch_deg == pytest.approx(math.degrees(amp), rel=1e-6)
    assert m.rms_pitch_deg == pytest.approx(math.degrees(amp) / math.sqrt(2), rel=1e-3)
    assert m.rms_plunge_cm == pytest.approx(1.0 / math.sqrt(2), rel=1e-3)
    assert m.settling_time == pytest.approx(20.0, abs=0.5)         # never settles: last excursion near the end
    decay = history(0.02 * np.exp(-T))
    expected = math.log(0.02 / SETTLE_BAND)                         # |theta| = band
    assert closed_loop_metrics(decay, 0.2).settling_time == pytest.approx(expected, abs=2e-3)
    assert closed_loop_metrics(history(np.zeros_like(T)), 0.2).settling_time == 0.0


def test_time_at_the_flap_limit_and_the_row_order():
    limit = math.radians(15.0)
    beta = np.where(T < 5.0, limit, 0.3 * limit)                    # a quarter of the run saturated
    m = closed_loop_metrics(history(np.zeros_like(T), beta=beta, escaped=True), limit)
    assert m.flap_limit_fraction == pytest.approx(0.25, abs=1e-3)
    assert m.row() == [m.peak_pitch_deg, m.rms_pitch_deg, m.rms_plunge_cm, m.settling_time, m.flap_limit_fraction,
                       True]
    with pytest.raises(ValueError, match="flap_limit"):
        closed_loop_metrics(history(np.zeros_like(T)), 0.0)


def test_a_limit_cycle_persists_a_decay_does_not():
    lco = history(0.1 * np.sin(2 * np.pi * T))
    assert oscillation_persists(lco)
    assert final_pitch_amplitude_deg(lco) == pytest.approx(math.degrees(0.1), rel=1e-4)
    decaying = history(0.1 * np.exp(-0.2 * T) * np.sin(2 * np.pi * T))
    assert not oscillation_persists(decaying)
    gone = history(0.1 * np.sin(2 * np.pi * T), escaped=True)
    assert oscillation_persists(gone) and final_pitch_amplitude_deg(gone) == math.inf


def test_panel_extremes_over_runs_and_their_starts():
    a = history(0.2 * np.cos(T), h=0.01 * np.sin(T), beta=np.full_like(T, -0.1))
    b = history(-0.3 * np.cos(T), h=-0.02 * np.sin(T))
    ext = panel_extremes([a, b])
    assert (ext["pitch"].low, ext["pitch"].high, ext["pitch"].unit) == (pytest.approx(-0.3), pytest.approx(0.3), "rad")
    assert ext["plunge"].low == pytest.approx(-0.02, rel=1e-6) and ext["plunge"].unit == "m"
    assert ext["flap"].low == pytest.approx(math.degrees(-0.1)) and ext["flap"].high == 0.0
    assert ext["pitch"].at_start(0.2) and ext["pitch"].at_start(-0.3) and not ext["pitch"].at_start(0.25)
