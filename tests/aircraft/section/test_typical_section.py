"""Tests of aselib.aircraft.section.typical_section and aselib.aero.onera (notebook 07): structure, flutter, ONERA linearisation."""
from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from aselib.aircraft.section import typical_section as ts
from aselib.aero.onera import OneraCoefficients, StaticStallCurve
from aselib.aero.unsteady import jones_lag_states, theodorsen
from aselib.datafile import DATA_DIR

DATA = DATA_DIR / "07_flutter_onera_lpv_section.yaml"

# Hodges & Pierce, "Introduction to Structural Dynamics and Aeroelasticity" (2nd ed., Cambridge 2011), problem 5.5
# typical section: a = -1/5, e = -1/10 (x_theta = 0.1), mu = 20, r^2 = 6/25, omega_h / omega_theta = 2/5.
HP = dict(a=-0.2, x_theta=0.1, r2=6 / 25, mu=20.0, omega_ratio=0.4)
# Its flutter point as published for two finite-state approximations of Theodorsen's function. The book itself could
# not be read here, so both values are second-hand quotations, each of which names its aerodynamic model:
# * Peters finite-state inflow, 6 states, p method: U_F / (b omega_theta) = 2.165, omega_F / omega_theta = 0.6545,
#   "the values computed by Hodges & Pierce" in the open AeroBeams.jl code (luizpancini/AeroBeams.jl,
#   test/examples/eigenAeroelastic/typicalSectionFlutterAndDivergence.jl, commit dad8cc07; its own reference
#   data, test/referenceData/typicalSectionFlutterAndDivergence at commit 3af12060, cross zero at 54.147 m/s =
#   2.1659 b omega_theta with b omega_theta = 25 m/s). Byuflowlab's Aeroelasticity.jl docs confirm that Hodges &
#   Pierce used Peters' model with six states for this section.
# * the answer printed with problem 5.5, quoted in a public k-method MATLAB script (S. Jaeger, 2024; repository not
#   resolvable here): U_F = 2.170 b omega_theta, omega_F = 0.6443 omega_theta. It matches R. T. Jones's two-lag
#   approximation (our "unsteady" model) to every printed digit; the exact Theodorsen function gives 2.184 / 0.649.
HP_PETERS6 = (2.165, 0.6545)
HP_PROBLEM_5_5 = (2.170, 0.6443)


@pytest.fixture(scope="module")
def data():
    return ts.load_section(DATA)


def _structural_frequencies(section):
    mass, _, stiffness = section.structural_matrices()
    # det(K - w^2 M) = 0 for the 2-DOF section, a quadratic in w^2 (closed form, independent of the state space)
    a = np.linalg.det(mass)
    b = -(stiffness[0, 0] * mass[1, 1] + stiffness[1, 1] * mass[0, 0])
    c = stiffness[0, 0] * stiffness[1, 1]
    roots = np.roots([a, b, c])
    return np.sort(np.sqrt(roots.real))


def test_structure_alone_eigenvalues_match_closed_form(data):
    # nearly no air and no damping: the state-space eigenvalues are the in-vacuo frequencies, undamped
    section = replace(data.section, density=1e-12, c_h=0.0, c_theta=0.0)
    model = ts.SectionDynamics(section, "quasi_steady").linearize(10.0)
    eig = np.linalg.eigvals(model.A)
    assert np.max(np.abs(eig.real)) < 1e-6
    np.testing.assert_allclose(np.sort(eig.imag[eig.imag > 0]), _structural_frequencies(section), rtol=1e-8)


def test_structure_alone_conserves_energy(data):
    section = replace(data.section, density=1e-12, c_h=0.0, c_theta=0.0)
    dyn = ts.SectionDynamics(section, "quasi_steady")
    run = dyn.simulate(3.0, [0.01, 0.05, 0.0, 0.0], 10.0, rtol=1e-10, atol=1e-12)
    mass, _, stiffness = section.structural_matrices()
    q, qd = run.x[:, :2], run.x[:, 2:4]
    energy = 0.5 * np.einsum("ti,ij,tj->t", qd, mass, qd) + 0.5 * np.einsum("ti,ij,tj->t", q, stiffness, q)
    energy += 0.25 * section.k_theta_cubic * q[:, 1] ** 4          # the hardening pitch spring
    assert section.k_theta_cubic > 0
    assert np.ptp(energy) / energy[0] < 1e-6


def test_finite_state_lift_deficiency_within_band_of_theodorsen():
    # R. T. Jones's two lags against the exact C(k) = H1/(H1 + i H0): |error| below 0.016 for 0.01 <= k <= 10
    # (largest, about 0.0145, near k = 0.4), and exact at k -> 0 (C = 1).
    k = np.geomspace(0.01, 10.0, 300)
    error = np.abs(jones_lag_states().transfer(k) - theodorsen(k))
    assert error.max() < 0.016
    assert abs(jones_lag_states().transfer(1e-6) - 1.0) < 1e-4


def test_flutter_matches_the_published_finite_state_results_and_exact_theodorsen():
    from aselib.aero.strip import peters_inflow

    result = ts.flutter_speed(**HP, semichord=1.0, density=1.0, omega_theta=1.0)
    exact_speed, exact_ratio = ts.flutter_theodorsen_exact(**HP)
    assert result.kind == "flutter"
    # the public function (R. T. Jones's lags, eigenvalue sweep) against problem 5.5's printed answer, to the
    # rounding of its last printed digit
    assert abs(result.reduced_speed - HP_PROBLEM_5_5[0]) < 0.0005 + 1e-12
    assert abs(result.frequency_ratio - HP_PROBLEM_5_5[1]) < 0.00005 + 1e-12
    # Peters' 6-state inflow (aselib.aero.strip, the BWB's aerodynamics) through the k method: Hodges & Pierce's
    # Peters result, to the rounding of the printed digits
    peters = peters_inflow(6)
    speed, ratio = ts.flutter_theodorsen_exact(**HP, lift_deficiency=lambda k: peters.lift_deficiency([k])[0])
    assert abs(speed - HP_PETERS6[0]) < 0.0005 and abs(ratio - HP_PETERS6[1]) < 0.00005
    # both finite-state models against exact Theodorsen (independent k method): within the 1 % their fits allow
    for s, r in ((result.reduced_speed, result.frequency_ratio), (speed, ratio)):
        assert abs(s / exact_speed - 1) < 0.01 and abs(r / exact_ratio - 1) < 0.01


def test_flutter_is_dimensionally_consistent():
    # U_F / (b omega_theta) does not depend on b, rho, omega_theta at fixed mu
    base = ts.flutter_speed(**HP, semichord=1.0, density=1.0, omega_theta=1.0)
    other = ts.flutter_speed(**HP, semichord=0.135, density=1.225, omega_theta=20.0)
    assert abs(other.reduced_speed / base.reduced_speed - 1) < 1e-7
    assert abs(other.speed - base.reduced_speed * 0.135 * 20.0) < 1e-6


@pytest.mark.parametrize("model, deficiency", [("unsteady", jones_lag_states().transfer),
                                               ("quasi_steady", lambda k: 1.0)])
def test_eigenvalue_sweep_agrees_with_k_method_at_flutter(model, deficiency):
    # at the flutter point the motion is harmonic, so the state-space model and the k method with the same C(k)
    # must agree to solver precision (the quasi-steady case is the C(k) = 1 limit)
    result = ts.flutter_speed(**HP, semichord=1.0, density=1.0, omega_theta=1.0, model=model)
    speed, ratio = ts.flutter_theodorsen_exact(**HP, lift_deficiency=deficiency)
    assert abs(result.reduced_speed / speed - 1) < 1e-6
    assert abs(result.frequency_ratio / ratio - 1) < 1e-6


def test_quasi_steady_limit_of_unsteady_model():
    # with the lag amplitudes set to zero, C(p) = 1: the unsteady model collapses onto the quasi-steady one
    section = ts.SectionParameters.from_nondimensional(**HP, semichord=1.0, density=1.0, omega_theta=1.0)
    no_lag = ts.SectionDynamics(section, "unsteady", lag=replace(jones_lag_states(), amplitudes=(0.0, 0.0)))
    quasi = ts.SectionDynamics(section, "quasi_steady")
    a = ts.find_flutter(no_lag, 10.0, n_grid=200)
    b = ts.find_flutter(quasi, 10.0, n_grid=200)
    assert abs(a.speed / b.speed - 1) < 1e-8


def test_static_stall_curve_derivatives_and_shape():
    curve = StaticStallCurve(6.28, math.radians(9), math.radians(1), 0.0, 0.3)
    alpha = np.linspace(-0.4, 0.4, 81)
    h = 1e-6
    np.testing.assert_allclose(curve.deficit_slope(alpha), (curve.deficit(alpha + h) - curve.deficit(alpha - h)) / (2 * h),
                               atol=1e-6)
    np.testing.assert_allclose(curve.deficit_curvature(alpha),
                               (curve.deficit_slope(alpha + h) - curve.deficit_slope(alpha - h)) / (2 * h), atol=1e-3)
    # linear below stall, up to the tails of the smooth fit (they lower the slope at 0 by under 0.1 %)
    assert abs(curve.deficit(math.radians(3))) < 2e-3
    assert curve.deficit_slope(0.0) < 1e-3 * curve.cl_alpha
    np.testing.assert_allclose(curve.deficit(-alpha), -curve.deficit(alpha), atol=1e-14)   # odd
    value, slope = curve.deficit_and_slope(0.2)
    assert abs(value - curve.deficit(0.2)) < 1e-12 and abs(slope - curve.deficit_slope(0.2)) < 1e-12


def _stalled_onera(data):
    # a mean angle past stall couples the stall states, so the test exercises every term of the Jacobian
    section = replace(data.section, mean_angle=math.radians(9.5), stall_cp_shift=0.05)
    return ts.SectionDynamics(section, "onera", stall=data.stall, onera=data.onera)


def test_linearised_onera_matches_finite_difference_jacobian(data):
    dyn = _stalled_onera(data)
    speed, eps = 8.0, 0.8
    model = dyn.linearize(speed, eps)
    x0 = model.x0
    assert np.max(np.abs(dyn.rhs(x0, speed, 0.0, eps))) < 1e-8
    assert abs(x0[4 + dyn.n_lag]) > 0.05                        # the stall correction is active
    n = dyn.n_states
    step = 1e-6
    fd = np.zeros((n, n))
    for j in range(n):
        dx = np.zeros(n)
        dx[j] = step
        fd[:, j] = (dyn.rhs(x0 + dx, speed, 0.0, eps) - dyn.rhs(x0 - dx, speed, 0.0, eps)) / (2 * step)
    np.testing.assert_allclose(model.A, fd, rtol=1e-5, atol=1e-5 * np.abs(fd).max())
    fd_b = (dyn.rhs(x0, speed, 1e-6, eps) - dyn.rhs(x0, speed, -1e-6, eps)) / 2e-6
    np.testing.assert_allclose(model.B[:, 0], fd_b, rtol=1e-6, atol=1e-8)


def test_fast_rhs_equals_mass_matrix_form(data):
    dyn = _stalled_onera(data)
    rng = np.random.default_rng(7)
    for _ in range(5):
        x = rng.normal(scale=[0.01, 0.2, 0.1, 1.0, 0.1, 0.05, 0.3, 0.1])
        mass, g = dyn.system(x, 11.0, 0.05, 0.7)
        np.testing.assert_allclose(dyn.rhs(x, 11.0, 0.05, 0.7), np.linalg.solve(mass, g), rtol=1e-12, atol=1e-12)


def test_onera_steady_state_returns_to_static_curve(data):
    dyn = _stalled_onera(data)
    x0 = dyn.equilibrium(8.0)
    alpha = (x0[2] + 8.0 * (x0[1] + dyn.section.mean_angle) + dyn._arm * x0[3]) / 8.0
    assert abs(x0[4 + dyn.n_lag] + data.stall.deficit(alpha)) < 1e-9   # C_L2 = -dCL


def test_onera_below_stall_linearises_to_the_unsteady_model(data):
    onera = ts.SectionDynamics(data.section, "onera", stall=data.stall, onera=data.onera).linearize(10.0)
    unsteady = ts.SectionDynamics(data.section, "unsteady").linearize(10.0)
    np.testing.assert_allclose(onera.A[:6, :6], unsteady.A, rtol=1e-6, atol=1e-6)


def test_data_file_reproduces_the_calibrated_flutter_speed(data):
    result = ts.find_flutter(ts.SectionDynamics(data.section, "unsteady"), 40.0, speed_min=1.0, n_grid=80)
    assert result.kind == "flutter" and abs(result.speed - 11.0) < 0.01


# -- bad input ------------------------------------------------------------------------------------------
def test_bad_speed_effectiveness_and_model_raise(data):
    dyn = ts.SectionDynamics(data.section, "unsteady")
    for speed in (0.0, -3.0, float("nan")):
        with pytest.raises(ValueError, match="speed"):
            dyn.linearize(speed)
    for eps in (0.0, 1.2, -0.5):
        with pytest.raises(ValueError, match="effectiveness"):
            dyn.linearize(10.0, eps)
    with pytest.raises(ValueError, match="unknown aerodynamic model"):
        ts.SectionDynamics(data.section, "theodorsen")
    with pytest.raises(ValueError, match="static stall curve"):
        ts.SectionDynamics(data.section, "onera")
    with pytest.raises(ValueError, match="speed"):
        dyn.simulate(1.0, np.zeros(6), -1.0)
    with pytest.raises(ValueError, match="effectiveness"):
        dyn.simulate(1.0, np.zeros(6), 10.0, eps=0.0)


def test_invalid_parameters_and_files_raise(tmp_path, data):
    with pytest.raises(ValueError, match="k_h"):
        replace(data.section, k_h=-1.0)
    with pytest.raises(ValueError, match="elastic axis"):
        replace(data.section, a=1.5)
    with pytest.raises(ts.SectionDataError, match="no such"):
        ts.load_section(tmp_path / "missing.yaml")
    text = DATA.read_text(encoding="utf-8").replace(
        'k_h:           {value: 2844.4, unit: "N/m", source: "Ko, Kurdila & Strganac JGCD 1997"}',
        'k_h:           {value: 2844.4, unit: "N/m"}')
    bad = tmp_path / "bad.yaml"
    bad.write_text(text, encoding="utf-8")
    with pytest.raises(ts.SectionDataError, match="source"):
        ts.load_section(bad)
    with pytest.raises(ValueError, match="positive"):
        OneraCoefficients(a0=-0.1)


@pytest.mark.parametrize("change, message", [
    (dict(r2=0.1, x_theta=0.5), "not positive definite"),
    (dict(mu=-20.0), "mu must be positive"),
    (dict(omega_ratio=-0.5), "omega_ratio must be positive"),
    (dict(a=1.4), "elastic axis a must lie on the chord"),
])
def test_exact_theodorsen_flutter_refuses_what_flutter_speed_refuses(change, message):
    with pytest.raises(ValueError, match=message):
        ts.flutter_theodorsen_exact(**(HP | change))
    with pytest.raises(ValueError, match=message):
        ts.flutter_speed(**(HP | change), semichord=1.0, density=1.0, omega_theta=1.0)
# -- the ONERA stall-lag equation inside the section, against closed forms (Peters, J. AHS 30(3), 1985) ----------
PETERS = OneraCoefficients(0.3, 0.2, 0.2, 0.2, -2.86)


def _small_section(**changes):
    base = dict(semichord=0.135, span=0.6, a=-0.4, x_theta=0.05, mass_plunge=12.0, mass_coupling=12.0, inertia=0.06,
                k_h=2800.0, k_theta=15.0, c_h=27.0, c_theta=0.036, density=1.225, cl_alpha=6.28, c1=0.5, c2=-0.2)
    base.update(changes)
    return ts.SectionParameters(**base)


def test_stall_lag_poles_below_stall_are_the_closed_form():
    # below stall (alpha0 = 0: dCL = 0 and, with a sharp stall, d dCL / d alpha = 0 to round-off) nothing drives
    # C_L2, so the linearised section carries the lag equation's own poles (U/b)(-a0/2 +- i sqrt(r0^2 - a0^2/4))
    stall = StaticStallCurve(6.28, math.radians(9.0), math.radians(0.25), 0.0, 0.3)
    dyn = ts.SectionDynamics(_small_section(), "onera", stall=stall, onera=PETERS)
    for speed in (6.0, 11.0):
        eig = np.linalg.eigvals(dyn.linearize(speed).A)
        expected = speed / 0.135 * complex(-0.3 / 2, math.sqrt(0.2 ** 2 - 0.3 ** 2 / 4))
        assert np.min(np.abs(eig - expected)) < 1e-9 * abs(expected)


def test_stall_lag_step_response_matches_the_closed_form():
    # a section held at a stalled angle (very heavy and stiff: it hardly moves) with C_L2 starting from rest: with a
    # constant deficit D the lag equation C'' + a C' + r C = -r D (reduced time s = U t / b) has frozen coefficients
    # a = a0 + a2 D^2, sqrt(r) = r0 + r2 D^2 and the closed-form step response below
    alpha0 = math.radians(13.0)
    stall = StaticStallCurve(6.28, math.radians(9.0), math.radians(1.0), 0.0, 0.3)
    heavy = _small_section(mass_plunge=1e9, mass_coupling=1e9, inertia=1e9, k_h=1e9, k_theta=1e9, mean_angle=alpha0)
    dyn = ts.SectionDynamics(heavy, "onera", stall=stall, onera=PETERS)
    speed, b = 10.0, 0.135
    deficit = float(stall.deficit(alpha0))
    assert 0.3 < deficit < 1.0
    run = dyn.simulate(3.0, np.zeros(dyn.n_states), speed, rtol=1e-9, atol=1e-12, max_step=0.01)
    damping = 0.3 + 0.2 * deficit ** 2
    omega = 0.2 + 0.2 * deficit ** 2
    zeta = damping / (2 * omega)
    omega_d = omega * math.sqrt(1 - zeta ** 2)
    s = speed * run.t / b
    closed = -deficit * (1 - np.exp(-zeta * omega * s) * (np.cos(omega_d * s)
                                                           + zeta * omega / omega_d * np.sin(omega_d * s)))
    assert np.max(np.abs(run.state("theta"))) < 1e-6
    np.testing.assert_allclose(run.state("cl2"), closed, atol=2e-5 * deficit)


def test_divergence_speed_and_its_ratios():
    """Elastic axis at 0.6 b aft of mid-chord, centre of mass ahead of it: the section diverges (no flutter) at the
    speed where the aerodynamic pitch stiffness cancels the spring, rho U^2 b^2 cl_alpha (a + 1/2) = k_theta. Its
    frequency ratio is 0 when omega_theta is given and, like the reduced speed, nan when it is not."""
    section = ts.SectionParameters.from_nondimensional(a=0.6, x_theta=-0.2, r2=0.25, mu=20.0, omega_ratio=0.5,
                                                       semichord=1.0, density=1.0, omega_theta=1.0)
    dynamics = ts.SectionDynamics(section, "unsteady")
    analytic = math.sqrt(section.k_theta / (section.density * section.semichord ** 2 * section.cl_alpha * 1.1))
    known = ts.find_flutter(dynamics, 10.0, speed_min=0.2, omega_theta=1.0)
    unknown = ts.find_flutter(dynamics, 10.0, speed_min=0.2)
    assert known.kind == unknown.kind == "divergence"
    assert known.speed == pytest.approx(analytic, rel=1e-8)
    assert known.omega == 0.0 and known.frequency_ratio == 0.0 and known.reduced_speed == pytest.approx(analytic)
    assert math.isnan(unknown.reduced_speed) and math.isnan(unknown.frequency_ratio)
