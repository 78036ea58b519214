"""Free-flying symmetric flexible aircraft (aselib.aircraft.bwb.flight): rigid-body modes, trim, linearisation, errors."""
import copy
from pathlib import Path

import numpy as np
import pytest

from aselib.datafile import DATA_DIR
from aselib.aircraft.bwb.flight import (ModelFileError, SymmetricFlexibleAircraft, TrimError, calibrate_flat_bending,
                                    closed_loop_matrix, count_periods, strain_lqr)

MODEL = DATA_DIR / "09_bwb_lqr_model.yaml"


@pytest.fixture(scope="module")
def bwb():
    return SymmetricFlexibleAircraft.from_yaml(MODEL, 6096.0, n_inflow=3, stiffness_damping=1e-4)


@pytest.fixture(scope="module")
def trim110(bwb):
    return bwb.trim(110.0)


def test_free_free_half_model_has_three_symmetric_rigid_body_modes(bwb):
    modes = bwb.free_free_modes(n_modes=6)
    assert modes.n_rigid == 3
    assert np.all(np.abs(modes.frequencies[:3]) < 1e-3) and modes.frequencies[3] > 1.0
    # whole-aircraft mass: twice the hand sum of the half model's line and point masses (Su & Cesnik 2010 data)
    body = np.hypot(0.889, 0.128524)
    wing = np.hypot(3.248152 - 0.889, -1.233678 - 0.128524)
    assert bwb.total_mass() == pytest.approx(2 * (50.0 * body + 6.2 * wing + 40.0 + 18.0), rel=1e-12)


def test_symmetric_frequencies_match_the_um_nast_reference_of_the_same_bwb(bwb):
    """The transcription check of notebook 09: UM/NAST (2024) eigenvalues of Su & Cesnik's BWB, as published in
    AeroBeams.jl's test/referenceData/BWB/freqs.txt (Hz, full aircraft, 30 m/s at sea level, so with aerodynamics):
    3.256, 7.893, 14.779, 40.136 Hz are the symmetric ones (4.995, 13.840, 17.894 Hz have no counterpart in a
    symmetric model). A wrong stiffness, mass or point-mass placement moves these by far more than 3 %."""
    hz = bwb.free_free_modes(n_modes=7).frequencies[3:7] / (2 * np.pi)
    assert hz == pytest.approx([3.256, 7.893, 14.779, 40.136], rel=0.03)


def test_trim_balances_every_generalised_force_and_lift_carries_the_weight(bwb, trim110):
    assert trim110.residual_norm < 1e-6
    xdot = bwb.rhs(trim110.x, trim110.u)
    np.testing.assert_allclose(xdot[bwb.index["beta"]], 0.0, atol=1e-9)
    np.testing.assert_allclose(xdot[bwb.index["qd"]], 0.0, atol=1e-6)
    assert abs(xdot[bwb.index["h"]]) < 1e-9              # level flight
    # lift ~ weight: C_L = W / (q S) from the strips must be of the order of the trim angle times 2 pi
    assert 0 < np.degrees(trim110.theta) < 10 and trim110.thrust > 0
    # a lower speed needs a larger body angle (more lift coefficient for the same weight)
    slow = bwb.trim(90.0, start=trim110)
    assert slow.theta > trim110.theta and slow.residual_norm < 1e-6


def test_linearisation_matches_central_finite_differences(bwb, trim110):
    lin = bwb.linearize(trim110)
    x0, u0 = trim110.x, trim110.u
    ns = bwb.ns
    rng = np.random.default_rng(1)
    cols = rng.choice(bwb.nx, 25, replace=False)
    scale = np.abs(lin.A).max(axis=0) + 1.0
    for j in np.r_[cols, bwb.index["qd"].start + 2, bwb.index["beta"].start, bwb.index["theta"]]:
        h = 1e-6 * max(1.0, abs(x0[j]))
        xp, xm = x0.copy(), x0.copy()
        xp[j] += h
        xm[j] -= h
        fd = (bwb.rhs(xp, u0) - bwb.rhs(xm, u0)) / (2 * h)
        np.testing.assert_allclose(lin.A[:, j], fd, atol=1e-5 * scale[j], rtol=1e-4)
    for k in range(bwb.nu):
        du = np.zeros(bwb.nu)
        du[k] = 1e-6
        fd = (bwb.rhs(x0, u0 + du) - bwb.rhs(x0, u0 - du)) / 2e-6
        np.testing.assert_allclose(lin.B[:, k], fd, atol=1e-5 * (np.abs(fd).max() + 1), rtol=1e-4)
    w = np.zeros(ns)
    w[3] = 1e-5
    fd = (bwb.rhs(x0, u0, wg=w) - bwb.rhs(x0, u0, wg=-w)) / 2e-5
    np.testing.assert_allclose(lin.Bw[:, 3], fd, atol=1e-5 * (np.abs(fd).max() + 1), rtol=1e-4)
    fd = (bwb.rhs(x0, u0, wgd=w) - bwb.rhs(x0, u0, wgd=-w)) / 2e-5
    np.testing.assert_allclose(lin.Bwd[:, 3], fd, atol=1e-5 * (np.abs(fd).max() + 1), rtol=1e-4)
    # the altitude is a pure integrator at constant density: one zero eigenvalue, exactly
    ev = lin.eigenvalues()
    assert np.min(np.abs(ev)) < 1e-9


def test_lqr_weights_strains_only_and_stabilises_the_linear_model(bwb, trim110):
    lin = bwb.linearize(trim110)
    lqr = strain_lqr(lin, 0.01, 0.1, np.radians(10))
    nf = bwb.nf
    assert np.all(np.diag(lqr.Q)[2 * nf:] == 0) and np.all(np.diag(lqr.Q)[:2 * nf] > 0)
    ev = np.linalg.eigvals(closed_loop_matrix(lin, lqr))
    assert np.max(ev.real[np.abs(ev) > 1e-8]) < 0
    with pytest.raises(ValueError, match="max_strain"):
        strain_lqr(lin, -1.0, 0.1, 0.1)


def test_lqr_riccati_solution_is_accurate_and_its_gain_well_conditioned(bwb, trim110):
    """The BWB's Riccati equation spans strain modes from 0.1 to 1.5e4 rad/s: the gain must satisfy it to
    round-off and must not amplify round-off in A (python-control's unbalanced lqr gave 2e-4 and 1e-5 here)."""
    lin = bwb.linearize(trim110)
    lqr = strain_lqr(lin, 0.01, 0.1, np.radians(10))
    assert lqr.riccati_residual < 1e-9
    rng = np.random.default_rng(4)
    nudged = copy.copy(lin)
    nudged.A = lin.A * (1 + 1e-14 * rng.standard_normal(lin.A.shape))
    K2 = strain_lqr(nudged, 0.01, 0.1, np.radians(10)).K
    assert np.abs(K2 - lqr.K).max() < 1e-9 * np.abs(lqr.K).max()
    # the strains-only gain solves its own (structural) Riccati equation as accurately
    assert strain_lqr(lin, 0.01, 0.1, np.radians(10), feedback="strains").riccati_residual < 1e-9


def test_period_count_counts_sine_periods():
    t = np.linspace(0, 4, 4001)
    assert count_periods(t, np.sin(2 * np.pi * 1.75 * t), 4.0) == 7


def test_bad_inputs_raise_clear_errors(tmp_path, bwb):
    with pytest.raises(ModelFileError, match="no such data file"):
        SymmetricFlexibleAircraft.from_yaml(tmp_path / "missing.yaml", 6096.0)
    bad = tmp_path / "bad.yaml"
    bad.write_text("sections: [1, 2\n")
    with pytest.raises(ModelFileError, match="not valid YAML"):
        SymmetricFlexibleAircraft.from_yaml(bad, 6096.0)
    bad.write_text("- just a list\n")
    with pytest.raises(ModelFileError, match="top level must be a mapping"):
        SymmetricFlexibleAircraft.from_yaml(bad, 6096.0)
    bad.write_text("sections: {wing: {EA: 1.0}}\nmembers: []\naero: []\n")
    with pytest.raises(ModelFileError, match="malformed"):
        SymmetricFlexibleAircraft.from_yaml(bad, 6096.0)
    with pytest.raises(ValueError, match="flat_bending_factor"):
        SymmetricFlexibleAircraft.from_yaml(MODEL, 6096.0, flat_bending_factor=0.0)
    with pytest.raises(TrimError, match="no level-flight trim at 20 m/s"):
        bwb.trim(20.0)
    # at 40 m/s (elevon about -27 deg) a 20 deg limit is all that is in the way: the error names the argument to raise
    with pytest.raises(TrimError, match=r"elevon -?\d+\.\d deg beyond \+-20 deg \(the limit is the argument "
                                        r"control_limit_deg"):
        bwb.trim(40.0, control_limit_deg=20.0)
    assert abs(np.degrees(bwb.trim(40.0, control_limit_deg=45.0).controls[0])) > 20.0
    with pytest.raises(ValueError, match="speed must be positive"):
        bwb.trim(-5.0)


def test_free_flight_without_air_or_gravity_conserves_energy_and_inertial_momentum():
    # Kane's equations with body twists: the convective, gyroscopic and Jdot terms must give exact conservation of
    # kinetic + strain energy and of the inertial linear momentum of the free flying flexible body
    from scipy import integrate

    sec = dict(EA=1e6, GJ=40.0, EI_flat=60.0, EI_edge=300.0, mass_per_length=2.0, i_yy=0.01, i_zz=0.05,
               cg=(0.02, 0.0))
    data = {"sections": {"s": sec},
            "members": [{"name": "body", "section": "s", "n_elements": 2, "start": [0, 0, 0], "end": [0.5, 0.1, 0]},
                        {"name": "wing", "section": "s", "n_elements": 3, "parent": "body", "end": [2.0, -0.5, 0.1]}],
            "lumped_masses": [{"member": "body", "node": 0, "mass": 5.0, "offset": [0.0, 0.4, 0.0]}],
            "aero": [{"member": "wing", "chord": 0.3, "ref_axis": 0.4, "flap": {"name": "e", "cl_delta": 1.0}}]}
    m = SymmetricFlexibleAircraft.from_dict(data, 1000.0, n_inflow=1, factor_sections=(), gravity=0.0)
    m.rho, m.Ma = 0.0, np.zeros_like(m.Ma)            # no air
    ix = m.index
    x0 = np.zeros(m.nx)
    x0[ix["beta"]] = [20.0, 1.0, 0.5]
    x0[ix["qd"]] = 0.3 * np.random.default_rng(0).normal(size=m.nf)

    def invariants(x):
        eps = m.full_strains(x[ix["q"]])
        M = m.structural_mass_matrix(eps)
        zeta = np.r_[x[ix["qd"]], x[ix["beta"]]]
        p = M @ zeta
        d = (eps - m.beam.eps0)[m.free]
        th = x[ix["theta"]]
        pI = [np.cos(th) * p[m.nf] - np.sin(th) * p[m.nf + 1], np.sin(th) * p[m.nf] + np.cos(th) * p[m.nf + 1]]
        return 0.5 * zeta @ p + 0.5 * d @ m._K @ d, np.array(pI)

    sol = integrate.solve_ivp(lambda t, x: m.rhs(x, np.zeros(m.nu)), (0, 0.2), x0, method="DOP853", rtol=1e-10,
                              atol=1e-12)
    E0, p0 = invariants(x0)
    E1, p1 = invariants(sol.y[:, -1])
    assert abs(E1 / E0 - 1) < 1e-8
    np.testing.assert_allclose(p1, p0, rtol=0, atol=1e-8 * np.abs(p0).max())
    assert abs(sol.y[ix["theta"], -1]) > 0.05            # it did rotate (a non-trivial check)


def test_calibration_takes_its_speeds_from_the_mapper_and_interpolates_the_target():
    """The factors go to the mapper in order (as floats, with one function for all); a target between two
    factors' speeds is met by linear interpolation, one out of reach gives the nearest factor, not bracketed."""
    seen = []

    def mapper(func, factors):
        seen.append((func, list(factors)))
        return [(140.0 - 10.0 * f, 30.0 + f) for f in factors]      # speeds 130, 120, 110 m/s

    cal = calibrate_flat_bending(None, [1, 2, 3], 112.0, [100.0, 150.0], mapper=mapper)
    assert seen[0][1] == [1.0, 2.0, 3.0] and all(type(f) is float for f in seen[0][1])
    assert cal.bracketed and cal.factor == pytest.approx(2.8)
    np.testing.assert_array_equal(cal.speeds, [130.0, 120.0, 110.0])
    np.testing.assert_array_equal(cal.frequencies, [31.0, 32.0, 33.0])
    far = calibrate_flat_bending(None, [1, 2, 3], 90.0, [100.0, 150.0], mapper=mapper)
    assert not far.bracketed and far.factor == 3.0


def _reference_search(model, speeds, xtol, min_frequency=1.0):
    """instability_speed_search as written before it reused points: every point a new trim and the full
    linearisation (gust columns included), and the returned root evaluated once more."""
    from scipy import optimize

    def growth(U, start):
        t = model.trim(U, start=start)
        r = model.linearize(t).eigenvalues()
        osc = np.abs(r.imag) > min_frequency
        i = int(np.argmax(np.where(osc, r.real, -np.inf)))
        return float(r.real[i]), float(abs(r.imag[i])), t

    prev = None
    for U in speeds:
        g, w, t = growth(U, prev[2] if prev else None)
        if g > 0:
            lo, t_lo = prev[0], prev[2]
            Uc = optimize.brentq(lambda s: growth(s, t_lo)[0], lo, U, xtol=xtol)
            return float(Uc), growth(Uc, t_lo)[1]
        prev = (U, g, t)
    return float("nan"), float("nan")


def test_open_loop_roots_are_the_linearisations_eigenvalues_to_the_last_bit(bwb, trim110):
    """The eigenvalues without the gust columns: the same A (the same complex-step rows), so the same bits."""
    from aselib.aircraft.bwb.flight import open_loop_roots

    for trim in (trim110, bwb.trim(150.0, start=trim110)):
        np.testing.assert_array_equal(open_loop_roots(bwb, trim), bwb.linearize(trim).eigenvalues())


def test_instability_search_reuses_brents_root_and_equals_the_plain_search():
    """The search looks up the points it has (the bracket's upper end, trimmed from the same start on the grid,
    and the root Brent's method returns) instead of trimming there again: the same speed and frequency to the last
    bit as the plain search, with two trims fewer (counted)."""
    from aselib.aircraft.bwb.flight import instability_speed_search

    model = SymmetricFlexibleAircraft.from_yaml(MODEL, 0.0, n_inflow=2, stiffness_damping=1e-4)
    calls = []
    trim = model.trim
    model.trim = lambda U, start=None, **kw: calls.append(U) or trim(U, start=start, **kw)
    found = instability_speed_search(model, [100.0, 125.0, 150.0], xtol=0.5)
    n_new = len(calls)
    calls.clear()
    plain = _reference_search(model, [100.0, 125.0, 150.0], xtol=0.5)
    assert np.isfinite(found[0]) and found == plain
    assert n_new == len(calls) - 2


@pytest.mark.parametrize("which", ["half", "whole"])
def test_jacobians_grouped_by_column_kind_equal_the_plain_order_to_the_last_bit(bwb, trim110, which):
    """jacobians evaluates strain, strain-rate and other columns in separate batches (cheaper); each row of the
    batched residual is its own state's, so A, B, Bw, Bwd equal those of the columns in plain order (the
    reference, grouped=False: batches of consecutive columns, as before the grouping) bit for bit,
    at a trim and at a state with strain rates and body rates (the simulation's refreshes), half and whole
    aircraft."""
    from aselib.aircraft.bwb.whole_aircraft import FlexibleAircraft6DOF

    if which == "half":
        model, x, u = bwb, trim110.x, trim110.u
    else:
        model = FlexibleAircraft6DOF.from_yaml(MODEL, 6096.0, n_inflow=2, stiffness_damping=1e-4)
        x = model.state(model.beam.eps0[model.free], 0.05, 100.0)
        u = np.r_[np.full(model.nc, 0.02), 50.0]
    moved = x + 1e-3 * np.random.default_rng(1).standard_normal(model.nx)
    for state in (x, moved):
        grouped = model.jacobians(state, u)
        for got, want in zip(grouped, model.jacobians(state, u, grouped=False)):
            np.testing.assert_array_equal(got, want)
        A, B, Bw, Bwd = model.jacobians(state, u, chunk=16, gust=False)
        assert Bw is None and Bwd is None
        np.testing.assert_array_equal(A, grouped[0])
        np.testing.assert_array_equal(B, grouped[1])


class _Recording:
    """An evaluator that forwards to another and counts the calls: shows which evaluator a sweep used."""

    def __init__(self, inner):
        self.inner, self.evaluations, self.jacobian_calls = inner, 0, 0

    def evaluate(self, x, u, wg=None, wgd=None):
        self.evaluations += 1
        return self.inner.evaluate(x, u, wg, wgd)

    def jacobians(self, x, u, gust=True):
        self.jacobian_calls += 1
        return self.inner.jacobians(x, u, gust=gust)


@pytest.fixture(scope="module")
def sea_level_small():
    """A small sea-level BWB (two inflow states) and its plain numpy search on a coarse grid."""
    from aselib.aircraft.bwb.flight import instability_speed_search

    model = SymmetricFlexibleAircraft.from_yaml(MODEL, 0.0, n_inflow=2, stiffness_damping=1e-4)
    return model, instability_speed_search(model, [100.0, 125.0, 150.0], xtol=0.5)


def test_the_stability_sweeps_take_every_trim_and_eigenvalue_from_the_evaluator_given(sea_level_small):
    """With make_evaluator the search and the root locus evaluate every trim residual and every A through the
    evaluator made (one per sweep); forwarded to the model's own numpy methods, the results are the default ones to
    the last bit."""
    from aselib.aircraft.bwb.flight import instability_speed_search, root_locus

    model, plain = sea_level_small
    made = []

    def make(m):
        made.append(_Recording(m))
        return made[-1]

    found = instability_speed_search(model, [100.0, 125.0, 150.0], xtol=0.5, make_evaluator=make)
    assert np.isfinite(plain[0]) and found == plain
    assert len(made) == 1 and made[0].inner is model
    assert made[0].evaluations > 0 and made[0].jacobian_calls >= 4       # two grid points and Brent's iterates
    locus = root_locus(model, [100.0, 110.0], make_evaluator=make)
    assert len(made) == 2 and made[1].jacobian_calls == 2 and made[1].evaluations >= 2
    plain_locus = root_locus(model, [100.0, 110.0])
    for a, b in zip(locus.roots, plain_locus.roots):
        np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(locus.growth, plain_locus.growth)


def test_the_compiled_residual_finds_the_numpy_searchs_instability_to_round_off(sea_level_small):
    """The search by the compiled kernel (aselib.aircraft.bwb.compiled.CompiledResidual, as notebook 09's
    stability sweeps run it) and by the numpy reference: the same instability speed and frequency far inside the
    search's tolerance (round-off of the residual, 1e-11, moves Brent's iterates by about as much), and the
    calibration passes the evaluator on to each factor's search."""
    from aselib.aircraft.bwb.compiled import CompiledResidual
    from aselib.aircraft.bwb.flight import instability_speed_search

    model, plain = sea_level_small
    compiled = instability_speed_search(model, [100.0, 125.0, 150.0], xtol=0.5, make_evaluator=CompiledResidual)
    assert compiled[0] == pytest.approx(plain[0], abs=1e-6)
    assert compiled[1] == pytest.approx(plain[1], abs=1e-6)
    made = []

    def make(m):
        made.append(_Recording(CompiledResidual(m)))
        return made[-1]

    cal = calibrate_flat_bending(lambda f: model, [1.0], 112.0, [100.0, 125.0, 150.0], xtol=0.5, make_evaluator=make)
    assert len(made) == 1 and made[0].jacobian_calls > 0
    assert (cal.speeds[0], cal.frequencies[0]) == compiled
