"""Autopilot: margins routine against python-control, step metrics against the second-order step, the
requirements met on the nonlinear model at a second weight and speed, and bad commands."""
import math

import numpy as np
import pytest

from aselib.aircraft.transport import six_dof as a6
from aselib.aircraft.transport import autopilot as ap
from aselib.aircraft.transport.geometry import FT, load_aircraft
from aselib.pipeline.outputs import REPO_ROOT

DATA = load_aircraft(REPO_ROOT / "data" / "08_crj200_aircraft.yaml")
H0, H1 = 33000 * FT, 35000 * FT


def test_margins_match_python_control():
    import control as ct

    L = ct.tf([4.0], [1.0, 3.0, 2.0, 0.0])                  # 4 / (s (s+1) (s+2))
    gm, pm, wcg, wcp = ct.margin(L)
    m = ap._margins("test", ct.ss(L))
    assert m.gain_margin_db == pytest.approx(20 * math.log10(gm), abs=0.05)
    assert m.phase_margin_deg == pytest.approx(pm, abs=0.1)
    assert m.crossover == pytest.approx(wcp, rel=1e-3)


def test_step_metrics_second_order():
    zeta, wn = 0.5, 1.0
    t = np.linspace(0, 60, 6001)
    wd = wn * math.sqrt(1 - zeta**2)
    y = 1 - np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta / math.sqrt(1 - zeta**2) * np.sin(wd * t))
    m = ap.step_metrics(t, 10 + 5 * y, 10.0, 15.0, window=10.0)
    assert m.overshoot_pct == pytest.approx(100 * math.exp(-math.pi * zeta / math.sqrt(1 - zeta**2)), rel=1e-3)
    assert m.steady_state_error_pct < 1e-6
    m = ap.step_metrics(t, 10 + 4.5 * (1 - np.exp(-t)), 10.0, 15.0, window=10.0)   # settles 10 % short
    assert m.overshoot_pct == 0 and m.steady_state_error_pct == pytest.approx(10.0, rel=1e-6)
    with pytest.raises(ValueError, match="too short"):
        ap.step_metrics(t[:100], y[:100], 0.0, 1.0, window=10.0)


def test_bad_turn_requests():
    V = 220.0
    with pytest.raises(a6.EnvelopeError, match="short way"):
        ap.heading_command(0.0, math.radians(270), V=V, bank_limit=math.radians(25))
    with pytest.raises(a6.EnvelopeError, match="bank limit"):
        ap.heading_command(0.0, math.radians(90), V=V, bank_limit=math.radians(45))
    with pytest.raises(a6.EnvelopeError, match="needs"):      # standard rate (3 deg/s) at cruise speed
        ap.heading_command(0.0, math.radians(90), V=V, bank_limit=math.radians(25), turn_rate=math.radians(3))
    with pytest.raises(a6.EnvelopeError, match="finite"):
        ap.heading_command(0.0, float("nan"), V=V, bank_limit=math.radians(25))
    assert ap.heading_command(0.1, math.radians(90), V=V, bank_limit=math.radians(25)) == pytest.approx(
        0.1 + math.pi / 2)
    with pytest.raises(a6.EnvelopeError, match="short way"):
        ap.Manoeuvre(altitude=10000.0, heading_change=math.radians(200))


@pytest.fixture(scope="module")
def nominal_design():
    model = a6.build_model(DATA, mass=20000.0, mach=0.74, altitude=H0)
    trim = model.trim(altitude=H0, mach=0.74)
    design = ap.design_autopilot(model.linearize(trim))
    design.model, design.trim = model, trim
    return design


def test_design_margins_and_damping(nominal_design):
    for m in nominal_design.margins:
        assert m.phase_margin_deg >= 45.0, m              # MIL-F-9490D-style 45 deg
        assert m.gain_margin_db >= 6.0, m
    assert np.all(nominal_design.closed_loop_poles.real < 1e-9)


def test_requirements_met_at_second_weight_and_speed(nominal_design):
    """Robustness: gains designed at 20 t, M 0.74 fly both manoeuvres at 17 t, M 0.70 within the requirements."""
    model = a6.build_model(DATA, mass=17000.0, mach=0.70, altitude=H0)
    trim = model.trim(altitude=H0, mach=0.70)
    g = nominal_design.gains
    climb = ap.simulate(model, trim, g, ap.Manoeuvre(altitude=H1), t_final=330.0)
    m = ap.step_metrics(climb.t, climb.h, climb.h0, climb.h_command)
    assert m.overshoot_pct <= 10 and m.steady_state_error_pct <= 5
    assert np.max(climb.hdot) == pytest.approx(g.hdot_max, rel=0.05)     # the steady climb at the set rate
    turn = ap.simulate(model, trim, g, ap.Manoeuvre(altitude=H0, heading_change=math.pi / 2), t_final=200.0)
    m = ap.step_metrics(turn.t, turn.psi, turn.psi0, turn.psi_command)
    assert m.overshoot_pct <= 10 and m.steady_state_error_pct <= 5
    assert np.max(np.abs(turn.phi)) <= g.phi_max * 1.03
    assert np.max(np.abs(turn.beta)) < math.radians(2.0)                 # coordinated
    assert np.max(np.abs(turn.h - H0)) < 15.0                             # altitude held in the turn


def test_altitude_command_outside_the_envelope_is_rejected(nominal_design):
    model, trim = nominal_design.model, nominal_design.trim
    with pytest.raises(a6.EnvelopeError, match="service ceiling"):
        ap.simulate(model, trim, nominal_design.gains, ap.Manoeuvre(altitude=45000 * FT), t_final=60.0)


def test_simulation_reports_leaving_the_envelope(nominal_design):
    """A wildly aggressive climb (pitch authority 20 deg, 20,000 ft/min) drives alpha out of the model's range."""
    from dataclasses import replace

    model, trim = nominal_design.model, nominal_design.trim
    g = replace(nominal_design.gains, hdot_max=100.0, theta_authority=math.radians(25), k_hdot=0.2)
    with pytest.raises(a6.EnvelopeError):
        ap.simulate(model, trim, g, ap.Manoeuvre(altitude=H1), t_final=30.0)


def test_autopilot_diagram_draws_every_loop_into_the_aircraft_box():
    """The block diagram of the control laws: every point inside its 100 x 62 drawing, and the elevator, thrust,
    aileron and rudder lines each ending on the aircraft box's left edge (x = 91 - 11/2 - 0.3)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from aselib.aircraft.transport.autopilot import autopilot_diagram

    fig, ax = plt.subplots()
    try:
        anchors = autopilot_diagram(ax)
    finally:
        plt.close(fig)
    assert anchors.shape[1] == 2 and np.all((anchors >= 0) & (anchors <= [100, 62]))
    edge = 91 - 11 / 2 - 0.3
    inputs = {round(y, 6) for x, y in anchors if abs(x - edge) < 1e-12}
    assert {53.0, 34.0, 21.0, 4.5} <= inputs
