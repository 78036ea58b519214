"""The compiled residual (aselib.aircraft.bwb.compiled) against its numpy reference FlexibleAircraftBase.evaluate:
random states (real and complex), both residual branches (with and without strain rates), the half and the whole
aircraft, the complex-step Jacobians, and a short closed-loop Dryden simulation run both ways."""
import copy

import numpy as np
import pytest

from aselib.aircraft.bwb import flight as ff
from aselib.aircraft.bwb._flight_kernels import flight_residual, ros2_run
from aselib.aircraft.bwb.compiled import CompiledResidual, compile_kernels
from aselib.aircraft.bwb.simulation import GustCase, simulate
from aselib.aircraft.bwb.whole_aircraft import FlexibleAircraft6DOF
from aselib.datafile import DATA_DIR

MODEL = DATA_DIR / "09_bwb_lqr_model.yaml"


@pytest.fixture(scope="module")
def bwb():
    return ff.SymmetricFlexibleAircraft.from_yaml(MODEL, 6096.0, n_inflow=3, flat_bending_factor=3.0,
                                                  stiffness_damping=1e-4)


@pytest.fixture(scope="module")
def trim(bwb):
    return bwb.trim(110.0)


def random_inputs(model, x0, u0, rng, B, rates=True):
    X = x0 + 0.02 * rng.normal(size=(B, model.nx))
    if not rates:
        X[:, model.index["qd"]] = 0.0
    U = u0 + 0.02 * rng.normal(size=(B, model.nu))
    return X, U, 2.0 * rng.normal(size=(B, model.ns)), 20.0 * rng.normal(size=(B, model.ns))


def assert_round_off(a, b, rtol=1e-10):
    """Agreement to round-off: every entry within rtol of the largest entry of its column (state or force)."""
    scale = np.max(np.abs(b), axis=0) + 1e-300
    assert np.all(np.abs(a - b) <= rtol * scale), np.max(np.abs(a - b) / scale)


@pytest.mark.parametrize("jdot", ["central", "analytic"])
@pytest.mark.parametrize("rates", [True, False])
def test_compiled_residual_matches_numpy_on_random_states(bwb, trim, rates, jdot):
    rng = np.random.default_rng(3)
    X, U, wg, wgd = random_inputs(bwb, trim.x, trim.u, rng, 6, rates)
    res = CompiledResidual(bwb, jdot=jdot)
    xdot, Q = res.evaluate(X, U, wg, wgd)
    xdot_ref, Q_ref = bwb.evaluate(X, U, wg, wgd)
    # with strain rates and jdot="central" both take the strain-rate derivative of the Jacobians by the same
    # central difference (step h |eps_dot| = 1e-6), the reference of J, the kernel of J zeta: its round-off, about
    # 1e-16 / 1e-6 of the convective terms, is the agreement to expect (with the exact derivative, "analytic", the
    # reference's own error is that round-off); without rates the two agree to plain round-off, that of
    # the mass matrix (assembled in another order: down the member tree) amplified by its condition number
    # (about 1e7 here) in the accelerations and inflow rates
    rtol = 1e-8 if rates else 1e-10
    assert_round_off(Q, Q_ref, rtol)
    assert_round_off(xdot, xdot_ref, rtol)
    # one state at a time gives the batch's rows (no coupling between batch members)
    one = res.evaluate(X[2], U[2], wg[2], wgd[2])[0]
    assert_round_off(one, xdot[2:3], 1e-13)


@pytest.mark.parametrize("kind", ["real", "complex"])
def test_the_exact_strain_rate_term_against_the_central_difference(bwb, trim, kind):
    """The kernel's exact J_dot zeta (aselib.structures._strain_kernels.twist_rate_bias, tested there against a
    complex-step derivative of the twists) against the central difference in the same kernel: their gap is the
    difference's error, round-off (1e-16 / step of the twists, whose base-frame part is 110 m/s) at the
    reference's step, least (6e-10 of Q here) near 1e-5, and its truncation error beyond, which falls with the
    square of the step (a gap of another origin would not)."""
    rng = np.random.default_rng(9)
    X, U, wg, wgd = random_inputs(bwb, trim.x, trim.u, rng, 4)
    X[:, bwb.index["qd"]] *= 20.0                   # strain rates large enough for the term to matter
    if kind == "complex":
        X = X + 1e-3j * rng.normal(size=X.shape)
    exact = CompiledResidual(bwb).evaluate(X, U, wg, wgd)
    gaps = {}
    for step in (1e-5, 1e-4, 1e-3):
        central = CompiledResidual(bwb, jdot="central")
        central._args["fd_step"] = step
        got = central.evaluate(X, U, wg, wgd)
        gaps[step] = max(np.max(np.abs(part(a) - part(b)) / (np.max(np.abs(part(b)), axis=0) + 1e-300))
                         for a, b in zip(exact, got) for part in ((np.real, np.imag) if kind == "complex" else (np.real,)))
    assert gaps[1e-5] < 3e-9
    assert 50 < gaps[1e-3] / gaps[1e-4] < 200, gaps
    with pytest.raises(ValueError, match="jdot"):
        CompiledResidual(bwb, jdot="forward")


def test_compiled_residual_matches_numpy_for_complex_states(bwb, trim):
    rng = np.random.default_rng(4)
    X, U, wg, wgd = random_inputs(bwb, trim.x, trim.u, rng, 4)
    X = X + 1e-3j * rng.normal(size=X.shape)
    xdot = CompiledResidual(bwb).evaluate(X, U, wg, wgd)[0]
    xdot_ref = bwb.evaluate(X, U, wg, wgd)[0]
    assert_round_off(xdot.real, xdot_ref.real, 1e-8)
    assert_round_off(xdot.imag, xdot_ref.imag, 1e-8)


def test_compiled_jacobians_match_the_numpy_linearisation(bwb, trim):
    rng = np.random.default_rng(5)
    x = trim.x + 0.01 * rng.normal(size=bwb.nx)
    got = CompiledResidual(bwb).jacobians(x, trim.u)
    ref = bwb.jacobians(x, trim.u)
    for a, b in zip(got, ref):
        assert_round_off(a, b, 1e-9)
    A, B, Bw, Bwd = CompiledResidual(bwb).jacobians(x, trim.u, gust=False)
    assert Bw is None and Bwd is None
    assert np.array_equal(A, got[0]) and np.array_equal(B, got[1])


@pytest.fixture(scope="module")
def whole_aircraft():
    """The whole aircraft (six degrees of freedom) and its trim, shared by the tests of it (the trim takes 1.7 s)."""
    whole = FlexibleAircraft6DOF.from_yaml(MODEL, 6096.0, n_inflow=2, stiffness_damping=1e-4)
    return whole, whole.trim(100.0)


def test_compiled_residual_of_the_whole_aircraft(whole_aircraft):
    whole, tr = whole_aircraft
    rng = np.random.default_rng(6)
    X, U, wg, wgd = random_inputs(whole, tr.x, tr.u, rng, 3)
    xdot, Q = CompiledResidual(whole).evaluate(X, U, wg, wgd)
    xdot_ref, Q_ref = whole.evaluate(X, U, wg, wgd)
    assert_round_off(Q, Q_ref, 1e-8)            # the central difference's round-off, as for the half model
    assert_round_off(xdot, xdot_ref, 1e-8)


def test_a_closed_loop_dryden_simulation_agrees_with_the_numpy_residual(bwb, trim):
    lin = bwb.linearize(trim)
    lqr = ff.strain_lqr(lin, 0.01, 0.1, np.radians(10.0))
    t = np.arange(0.0, 0.3 + 1e-9, 0.0025)
    wg, wgd = ff.dryden_gust_inputs(bwb, trim, t, 6.0, 533.4, 9, smoothing_time=0.549 / 110.0)
    cases = [GustCase(lin, lqr, wg, wgd, name="dryden cl"), GustCase(lin, None, 2 * wg, 2 * wgd, name="ol")]
    # a few matrix refreshes on the way in both cases (5 each; the reference's refreshes linearise the numpy
    # residual, about 0.1 s each: at 0.002 the closed loop refreshed at 102 of its 120 steps, for 14 s in all)
    kw = dict(refresh_strain_closed_loop=0.02, refresh_strain=0.2)
    fast = simulate(bwb, cases, t, **kw)
    ref = simulate(bwb, cases, t, residual="numpy", **kw)
    assert fast[0].jacobian_refreshes > 1 and fast[1].jacobian_refreshes > 1
    # the residuals' round-off (1e-10 of the convective terms, above) carried through 120 steps
    for a, b in zip(fast, ref):
        assert a.jacobian_refreshes == b.jacobian_refreshes
        assert_round_off(a.x, b.x, 1e-7)
        for key in a.y:
            assert np.max(np.abs(a.y[key] - b.y[key])) <= 1e-7 * np.max(np.abs(b.y[key]))
    with pytest.raises(ValueError, match="residual"):
        simulate(bwb, cases, t, residual="fortran")


@pytest.fixture(scope="module")
def flow_normal():
    """The BWB with AeroBeams.jl's streamwise section (FlowNormalStrips: pitch about the flow-normal axis and the
    streamwise section's coefficients), as notebook 09 builds it, and its trim."""
    from aselib.aircraft.bwb.peers import GAP_CASES
    from aselib.aircraft.bwb.variants import ModelSettings

    model = GAP_CASES["flow_normal"].build(ModelSettings(0.0, n_inflow=3), ff.load_model_data(MODEL))
    return model, model.trim(120.0)


@pytest.mark.parametrize("kind", ["real", "complex"])
def test_compiled_residual_of_flow_normal_strips(flow_normal, kind):
    model, tr = flow_normal
    assert np.max(np.abs(model.aero.pitch_axis_slope)) > 0.5            # swept strips: t = tan(sweep) matters
    rng = np.random.default_rng(7)
    X, U, wg, wgd = random_inputs(model, tr.x, tr.u, rng, 5)
    if kind == "complex":
        X = X + 1e-3j * rng.normal(size=X.shape)
    res = CompiledResidual(model)
    xdot, Q = res.evaluate(X, U, wg, wgd)
    xdot_ref, Q_ref = model.evaluate(X, U, wg, wgd)
    for part in (np.real, np.imag) if kind == "complex" else (np.real,):
        assert_round_off(part(Q), part(Q_ref), 1e-8)
        assert_round_off(part(xdot), part(xdot_ref), 1e-8)
    # the comparison sees the flow-normal pitch: without the slope the kernel is far from the reference
    res._args["pitch_slope"] = np.zeros(model.ns)
    dropped = res.evaluate(X, U, wg, wgd)[0]
    scale = np.max(np.abs(xdot_ref), axis=0) + 1e-300
    assert np.max(np.abs(dropped - xdot_ref) / scale) > 1e-4


def test_compiled_jacobians_of_flow_normal_strips(flow_normal):
    model, tr = flow_normal
    got = CompiledResidual(model).jacobians(tr.x, tr.u)
    ref = model.jacobians(tr.x, tr.u)
    for a, b in zip(got, ref):
        assert_round_off(a, b, 1e-9)


def test_compiled_residual_refuses_strips_it_does_not_implement(flow_normal):
    from aselib.aircraft.bwb.peers import FlowNormalStrips

    class OtherStrips(FlowNormalStrips):
        def inflow_forcing(self, u, w, accel_z, accel_wx):
            return 2.0 * super().inflow_forcing(u, w, accel_z, accel_wx)

    model, _ = flow_normal
    other = ff.SymmetricFlexibleAircraft(model.beam, model.aero, model.altitude)
    other.aero = copy.copy(model.aero)
    other.aero.__class__ = OtherStrips
    with pytest.raises(NotImplementedError, match="OtherStrips"):
        CompiledResidual(other)


def test_the_compiled_step_loop_takes_the_python_loops_steps(bwb, trim):
    """simulate's compiled step loop against its Python loop, both with the compiled residual: the same refreshes,
    evaluations and saturation, the states to round-off; a diverging case stops at the same step for the same
    reason."""
    lin = bwb.linearize(trim)
    lqr = ff.strain_lqr(lin, 0.01, 0.1, np.radians(10.0))
    t = np.arange(0.0, 0.2 + 1e-9, 0.0025)
    wg, wgd = ff.dryden_gust_inputs(bwb, trim, t, 6.0, 533.4, 9, smoothing_time=0.549 / 110.0)
    cases = [GustCase(lin, lqr, wg, wgd, name="cl"), GustCase(lin, None, wg, wgd, name="ol"),
             GustCase(lin, None, 20 * wg, 20 * wgd, name="strong")]
    # limits at which both loops refresh every few steps (a refresh test that differs shows in the counts)
    kw = dict(refresh_strain_closed_loop=0.002, refresh_strain=0.01, max_strain=0.2, on_divergence="stop")
    calls = []
    fast = simulate(bwb, cases, t, progress=lambda k, n: calls.append(k), **kw)
    ref = simulate(bwb, cases, t, step_loop="python", **kw)
    assert fast[0].jacobian_refreshes > 1 and fast[1].jacobian_refreshes > 1
    assert fast[0].diverged is None and fast[2].diverged and "strain deviation" in fast[2].diverged
    assert calls == [8 * (j + 1) for j in range(10)]
    for a, b in zip(fast, ref):
        assert (a.jacobian_refreshes, a.info, a.diverged, len(a.t)) == (b.jacobian_refreshes, b.info, b.diverged,
                                                                       len(b.t))
        assert a.saturated_fraction == b.saturated_fraction
        assert_round_off(a.x, b.x, 1e-8)
        assert a.max_local_error == pytest.approx(b.max_local_error, rel=1e-6)
    with pytest.raises(ValueError, match="step_loop"):
        simulate(bwb, cases, t, step_loop="fortran")


def test_the_compiled_step_loop_of_the_whole_aircraft(whole_aircraft):
    """The quaternion attitude of the compiled loop: the whole aircraft's open-loop gust response, compiled loop
    against the Python loop (both with the compiled residual)."""
    whole, tr = whole_aircraft
    res = CompiledResidual(whole)
    assert res.has_step_loop
    lin = ff.LinearModel(*res.jacobians(tr.x, tr.u), tr, dict(whole.index))
    t = np.arange(0.0, 0.05 + 1e-9, 0.0025)
    rng = np.random.default_rng(8)
    wg = 3.0 * rng.normal(size=(len(t), whole.ns))
    dx0 = np.zeros(whole.nx)
    dx0[whole.index["beta"]] = [0.0, 0.0, 0.5, 0.05, 0.02, 0.03]            # a roll, pitch and yaw disturbance
    case = [GustCase(lin, None, wg, None, dx0=dx0, name="whole")]
    fast = simulate(whole, case, t, refresh_strain=0.002)[0]
    ref = simulate(whole, case, t, refresh_strain=0.002, step_loop="python")[0]
    assert fast.jacobian_refreshes == ref.jacobian_refreshes > 0
    # round-off of the attitude products (kernel sums against numpy's matrix products): about 1e-12 absolute in
    # the strain rates, 1e-8 of the peak of the smallest of them (1e-4 where the others reach 0.3)
    assert_round_off(fast.x, ref.x, 1e-7)
    for key in ref.y:
        assert np.max(np.abs(fast.y[key] - ref.y[key])) <= 1e-9 * np.max(np.abs(ref.y[key]))


def test_compiled_residual_needs_an_aircraft_model():
    with pytest.raises(TypeError, match="FlexibleAircraftBase"):
        CompiledResidual(object())


def test_set_up_compiles_the_real_and_the_complex_flight_kernel(bwb, trim):
    compile_kernels()
    types = {str(signature[0].dtype) for signature in flight_residual.signatures}
    assert {"float64", "complex128"} <= types
    # what a simulation and its Jacobians call afterwards (here, with read-only and broadcast inputs, and in the
    # tests above) is one of those two specialisations: no process compiles a third (the arrays reach the kernel
    # writable: numba would compile another one for a read-only array, which the set-up step does not cache)
    res = CompiledResidual(bwb)
    res.evaluate(trim.x, trim.u)
    res.evaluate(np.broadcast_to(trim.x, (2, bwb.nx)), np.broadcast_to(trim.u, (1, bwb.nu)), np.ones(bwb.ns),
                 np.ones(bwb.ns))
    res.jacobians(trim.x, trim.u, gust=False)
    res.jacobians(trim.x, trim.u)
    res.evaluate(trim.x, trim.u, np.ones(bwb.ns), np.ones(bwb.ns))           # one state: broadcast (read-only) rows
    assert sorted(str(signature[0].dtype) for signature in flight_residual.signatures) == ["complex128", "float64"]
    # and the step loop's one specialisation
    assert len(ros2_run.signatures) == 1
    t = np.arange(0.0, 0.01, 0.0025)
    simulate(bwb, [GustCase(bwb.linearize(trim), None)], t)
    assert len(ros2_run.signatures) == 1
    assert len(flight_residual.signatures) == 2
