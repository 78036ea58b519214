"""Tests of aselib.aircraft.hale.nonlinear: the unified nonlinear equations of motion (talk, slides 33-35) flown in
time."""
from __future__ import annotations

import numpy as np
import pytest

from aselib.aircraft.hale import nonlinear as hn
from aselib.aircraft.hale.model import make_hale_aircraft


@pytest.fixture(scope="module")
def ac():
    return make_hale_aircraft(n_modes=4)


def _jacobian(f, x0, steps):
    return np.column_stack([(f(x0 + h * e) - f(x0 - h * e)) / (2 * h) for h, e in zip(steps, np.eye(len(x0)))])


def test_mass_matrix_expansion_is_exact_and_its_derivative_too(ac):
    ex = hn.inertia_expansion(ac)
    rng = np.random.default_rng(1)
    xi = 0.7 * rng.standard_normal(ac.n_modes)
    M = ac.inertia_integrals(xi).mass_matrix()
    np.testing.assert_allclose(ex.mass_matrix(xi), M, atol=1e-12 * np.abs(M).max())
    fd = _jacobian(lambda z: ex.mass_matrix(z).ravel(), xi, np.full(ac.n_modes, 0.3))   # quadratic: exact
    np.testing.assert_allclose(ex.derivatives(xi).reshape(ac.n_modes, -1).T, fd, atol=1e-9 * np.abs(M).max())


def test_inertial_terms_do_no_work_beyond_the_mass_matrix_change_and_reduce_to_the_linear_ones(ac):
    """nu' N = 1/2 nu' M' nu for any state (the power identity of the Boltzmann-Hamel equations: the Coriolis and
    gyroscopic terms do no work), and about level flight N's first-order part is what the linear model keeps."""
    ex = hn.inertia_expansion(ac)
    rng = np.random.default_rng(2)
    for _ in range(3):
        V, om = 50 * rng.standard_normal(3), rng.standard_normal(3)
        xi, eta = rng.standard_normal(4), rng.standard_normal(4)
        N = hn.inertial_terms(ex, V, om, xi, eta)
        Mdot = np.einsum("k,kij->ij", eta, ex.derivatives(xi))
        nu = np.r_[V, om, eta]
        assert nu @ N == pytest.approx(0.5 * nu @ Mdot @ nu, rel=1e-9)
        # the mass matrix handed in by a caller that has it (the nonlinear right-hand side) changes nothing
        np.testing.assert_array_equal(hn.inertial_terms(ex, V, om, xi, eta, ex.mass_matrix(xi)), N)
    V, xi = np.array([80.0, 0.0, 3.0]), 0.5 * rng.standard_normal(4)
    S1 = ac.inertia_integrals().S1
    for eps in (1e-3, 1e-4):
        om, eta = np.array([0.0, eps, 0.0]), eps * rng.standard_normal(4)
        rest = hn.inertial_terms(ex, V, om, xi, eta) - hn.first_order_inertial_terms(ac.mass, S1, xi, V, om)
        assert np.abs(rest).max() < 50 * eps ** 2 * np.abs(ex.mass_matrix(xi)).max()   # second order only


@pytest.mark.parametrize("aero, delay", [("quasi_steady", False), ("jones", True)])
def test_the_linear_plant_is_the_linearisation_of_the_nonlinear_one(ac, aero, delay):
    """Independent assemblies: finite differences of the nonlinear right-hand side about trim equal the linear
    model's A and B (mass matrix inverse, lag filters, gust delay, kinematics), and trim is an equilibrium."""
    p = hn.nonlinear_plant(ac, 80.0, 2000.0, aero=aero, gust_delay=delay)
    assert np.abs(p.rhs(p.x_trim, p.u_trim)).max() < 1e-8
    A, B = np.asarray(p.linear.sys.A), np.asarray(p.linear.sys.B)
    steps = np.maximum(np.abs(p.x_trim), 1.0) * 1e-6
    J = _jacobian(lambda x: p.rhs(x, p.u_trim), p.x_trim, steps)
    Ju = _jacobian(lambda u: p.rhs(p.x_trim, u), p.u_trim, np.full(3, 1e-6))
    np.testing.assert_allclose(J, A, atol=1e-7 * np.abs(A).max())
    np.testing.assert_allclose(Ju, B, atol=1e-7 * np.abs(B).max())
    # the outputs' linearisation is the linear model's C and D
    C, D = np.asarray(p.linear.sys.C), np.asarray(p.linear.sys.D)
    Jy = _jacobian(lambda x: p.outputs(x, p.u_trim), p.x_trim, steps)
    Jyu = _jacobian(lambda u: p.outputs(p.x_trim, u), p.u_trim, np.full(3, 1e-6))
    for i in range(C.shape[0]):
        np.testing.assert_allclose(Jy[i], C[i], atol=1e-6 * max(np.abs(C[i]).max(), 1e-12), err_msg=p.output_names[i])
        np.testing.assert_allclose(Jyu[i], D[i], atol=1e-6 * max(np.abs(D[i]).max(), 1e-9), err_msg=p.output_names[i])
    np.testing.assert_allclose(p.outputs(p.x_trim, p.u_trim), 0.0, atol=1e-9)


def test_small_gust_matches_the_linear_model_and_the_integration_is_second_order(ac):
    import control as ct
    from aselib.dynamics.gusts import one_minus_cosine_gust_by_duration

    p = hn.nonlinear_plant(ac, 80.0, 2000.0)
    t = np.arange(0.0, 2.0, 0.02)
    du = np.zeros((len(t), 3))
    du[:, 2] = one_minus_cosine_gust_by_duration(t, 0.05, 0.5, 0.2)
    runs = {s: hn.simulate_nonlinear(p, t, du, substeps=s) for s in (2, 4, 8)}
    i = p.output_names.index("root_stress")
    e2 = np.abs(runs[2].y[:, i] - runs[8].y[:, i]).max()
    e4 = np.abs(runs[4].y[:, i] - runs[8].y[:, i]).max()
    assert 4.0 < e2 / e4 < 6.0          # against h/4: (16 - 1) / (4 - 1) = 5 when the error falls as h^2
    lin = ct.forced_response(ct.c2d(p.linear.sys, 0.02, "zoh"), T=t, U=du.T).outputs
    for name in ("load_factor", "root_stress", "pitch"):
        k = p.output_names.index(name)
        scale = np.abs(lin[k]).max()
        np.testing.assert_allclose(runs[8].y[:, k], lin[k], atol=0.005 * scale, err_msg=name)


def test_errors(ac):
    with pytest.raises(ValueError, match="elastic variant"):
        hn.nonlinear_plant(ac, variant="rigid_deformed")
    p = hn.nonlinear_plant(ac, 80.0, 2000.0, aero="quasi_steady", gust_delay=False)
    with pytest.raises(ValueError, match="shape"):
        hn.simulate_nonlinear(p, np.arange(3) * 0.1, np.zeros((3, 2)))
    with pytest.raises(ValueError, match="substeps"):
        hn.integrate_held(p, 0.02, 0)
