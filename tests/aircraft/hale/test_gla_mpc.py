"""Tests of the DAQP backend (aselib.control.qp.DaqpQp, MpcController(solver="daqp")) and of aselib.aircraft.hale.gust_alleviation (gust load
alleviation on the HALE aircraft, slides 40-51)."""
from __future__ import annotations

import numpy as np
import pytest

from aselib.aircraft.hale import gust_alleviation as gla
from aselib.aircraft.hale.model import build_hale_model, make_hale_aircraft
from aselib.control.mpc import MpcController, closed_loop_spectral_radius, mpc_model, simulate_closed_loop
from aselib.control.qp import DaqpQp, QpError, solve_qp_cvxpy
from test_mpc import TIGHT_OSQP, _constrained_controller, random_model, unstable_siso



# --- DAQP backend -----------------------------------------------------------------------------------------------

def test_daqp_matches_clarabel_on_random_qps_with_active_bounds():
    rng = np.random.default_rng(3)
    for trial in range(5):
        n, mg = 8, 6
        M = rng.standard_normal((n, n))
        P = M @ M.T + 0.1 * np.eye(n)
        A = np.vstack([np.eye(n), rng.standard_normal((mg, n))])   # box rows first: DAQP's simple bounds
        l, u = -rng.uniform(0.1, 1.0, n + mg), rng.uniform(0.1, 1.0, n + mg)
        u[n + 1] = np.inf                                        # an unbounded side
        q = 5 * rng.standard_normal(n)
        qp = DaqpQp(P, A, l, u)
        sol = qp.solve(q)
        ref = solve_qp_cvxpy(P, q, A, l, u, solver="CLARABEL")
        Ax = A @ sol.x
        assert np.any(np.isclose(Ax, l, atol=1e-8) | np.isclose(Ax, u, atol=1e-8))   # constraints active
        np.testing.assert_allclose(sol.x, ref.x, atol=1e-6)
        assert np.all(Ax <= u + 1e-9) and np.all(Ax >= l - 1e-9)
        # general rows only (no identity block): same answer
        sol2 = DaqpQp(P, A[::-1], l[::-1], u[::-1]).solve(q)
        np.testing.assert_allclose(sol2.x, sol.x, atol=1e-9)


def test_daqp_exact_kkt_on_a_hand_solved_qp_and_errors():
    P, A = np.diag([2.0, 1.0]), np.vstack([np.eye(2), [[1.0, 1.0]]])
    l, u, q = np.array([-1.0, -1.0, -0.5]), np.array([1.0, 1.0, 0.5]), np.array([-4.0, -1.0])
    sol = DaqpQp(P, A, l, u).solve(q)
    np.testing.assert_allclose(sol.x, [1.0, -0.5], atol=1e-12)   # multipliers 0.5 (x1 <= 1) and 1.5 (sum <= 0.5)
    with pytest.raises(ValueError, match="positive definite"):
        DaqpQp(np.zeros((2, 2)), A, l, u)
    qp = DaqpQp(P, np.array([[1.0, 0.0], [1.0, 0.0]]), np.array([1.0, -np.inf]), np.array([np.inf, 0.0]))
    with pytest.raises(QpError, match="DAQP did not solve the QP at step 7: exit flag -1"):
        qp.solve(q, context="at step 7")                           # x1 >= 1 and x1 <= 0: infeasible


def test_daqp_controller_matches_clarabel_and_osqp_in_closed_loop():
    w = np.zeros((80, 1))
    w[10:30] = 0.5
    x0 = np.array([1.0, -0.5])
    res = {}
    for solver, kw in (("osqp", {"qp_settings": TIGHT_OSQP}), ("daqp", {})):
        ctrl = _constrained_controller(solver=solver, **kw)
        res[solver] = (ctrl, simulate_closed_loop(ctrl.model.sys, ctrl, x0, w, 80))
    daqp_ctrl, r = res["daqp"]
    assert np.abs(r.u).max() == pytest.approx(1.0)               # the lower bound -1 is reached
    np.testing.assert_allclose(r.u, res["osqp"][1].u, atol=1e-7)
    # one QP with active bounds, against CLARABEL
    x, u_prev = np.array([2.0, 1.0]), np.array([0.5])
    daqp_ctrl.reset(u_prev)
    U = daqp_ctrl.step(x).U
    q = daqp_ctrl.linear_term(x, np.zeros(2), np.zeros(daqp_ctrl.Np + 1), np.zeros(daqp_ctrl.Np), u_prev)
    l, u = daqp_ctrl.constraint_bounds(u_prev)
    np.testing.assert_allclose(U, solve_qp_cvxpy(daqp_ctrl.P, q, daqp_ctrl.constraint_matrix, l, u).x, atol=1e-7)


def test_daqp_with_prediction_error_and_multiple_inputs_matches_dense():
    rng = np.random.default_rng(5)
    model = random_model(rng, n=5, m=2, nw=1, p=2)
    kw = dict(S=0.05, u_min=-0.4, u_max=0.4, du_min=-0.1, du_max=0.1, L=np.eye(5))
    w = 0.5 * np.sin(np.arange(60) * 0.3)[:, None]
    runs = [simulate_closed_loop(model.sys, MpcController(model, 15, 5, np.eye(2), 0.01, solver=s, **kw),
                                 np.ones(5), w, 60).u for s in ("daqp", "dense")]
    np.testing.assert_allclose(runs[0], runs[1], atol=1e-9)


# --- HALE gust load alleviation ---------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def hale():
    design = gla.load_gla_design(gla_design_file())
    design = design.replace(Np=15, Nu=5, discrete_duration=2.5)   # shorter, for speed
    setup = gla.build_setup_from_design(design, make_hale_aircraft(n_modes=design.plant_modes),
                                        make_hale_aircraft(n_modes=design.model_modes))
    return design, setup, gla.design_controllers(setup, design)


def gla_design_file():
    from aselib.pipeline.outputs import DATA_DIR
    return DATA_DIR / "03_mpc_gla_design.yaml"


def test_setup_mismatch_and_measurement_map(hale):
    design, setup, _ = hale
    assert setup.info["plant_states"] == 39 and setup.info["model_states"] == 13
    assert setup.info["modal_projection_offdiag"] < 1e-10      # the model's modes are the plant's first four
    pn, mn = setup.plant.state_names, setup.model.state_names
    x = np.random.default_rng(0).standard_normal(len(pn))
    xm = setup.state_map @ x
    for name in ("u", "q", "theta", "xi_1", "eta_4"):
        assert xm[mn.index(name)] == pytest.approx(x[pn.index(name)], abs=1e-12)


def test_constraints_honoured_on_the_hale_closed_loop(hale):
    design, setup, ctrls = hale
    runs = gla.one_minus_cosine_runs(setup, ctrls, design, [0.5])
    umax, dumax = design.u_max, design.rate_max * design.dt
    hit = False
    for name in ("lqr", "mpc", "mpc_pe"):
        u = runs[(name, 0.5)].u
        du = np.diff(u, axis=0, prepend=0.0)
        assert np.all(np.abs(u) <= umax + 1e-9) and np.all(np.abs(du) <= dumax + 1e-9)
        hit |= bool(np.any(np.abs(du) >= dumax - 1e-9) or np.any(np.abs(u) >= umax - 1e-9))
    assert hit                                                 # some limit is active: the check is not vacuous
    # GLA does something: every controller lowers the peak root stress of this gust
    red = gla.stress_reductions(runs, [0.5])
    assert all(v > 5.0 for v in red.values())


def test_lqr_gain_against_python_control_and_terminal_condition(hale):
    import control as ct
    _, setup, ctrls = hale
    lq, mm = ctrls["_lqr_gain"], setup.mpc_model
    K, X, _ = ct.dlqr(mm.A, mm.B, lq.Qx, lq.R, lq.N)
    np.testing.assert_allclose(lq.K, K, rtol=1e-6, atol=1e-9 * np.abs(K).max())
    Acl = mm.A - mm.B @ lq.K
    margin = lq.X - (lq.Qx - lq.N @ lq.K - lq.K.T @ lq.N.T + lq.K.T @ lq.R @ lq.K) - Acl.T @ lq.X @ Acl
    assert np.abs(margin).max() < 1e-8 * np.abs(lq.X).max()    # slide 50 with equality


def test_mid_span_stress_row_reduces_to_the_root_row():
    ac = make_hale_aircraft(n_modes=4)
    y, row = gla.bending_stress_modal(ac, 0.0)
    assert y == 0.0
    np.testing.assert_allclose(row, ac.root_moment_modal / ac.root_section_modulus, rtol=1e-12)
    with pytest.raises(ValueError, match="fraction"):
        gla.bending_stress_modal(ac, 1.0)


def test_crippled_plant_scales_only_the_control_columns(hale):
    _, setup, _ = hale
    c = gla.crippled(setup.plant_d, elevator=0.5, aileron=0.0)
    B0, B1 = np.asarray(setup.plant_d.B), np.asarray(c.B)
    np.testing.assert_allclose(B1[:, 0], 0.5 * B0[:, 0])
    np.testing.assert_allclose(B1[:, 1], 0.0)
    np.testing.assert_allclose(B1[:, 2], B0[:, 2])
    np.testing.assert_allclose(np.asarray(c.D)[:, 0], 0.5 * np.asarray(setup.plant_d.D)[:, 0])
    with pytest.raises(ValueError, match="effectiveness"):
        gla.crippled(setup.plant_d, elevator=1.5)


# --- metrics against a hand computation -------------------------------------------------------------------------

def _fake_run(load, stress_pa, de, da):
    n = len(load)
    y = np.column_stack([load, stress_pa])
    return gla.GlaRun(np.arange(n) * 0.1, np.zeros(n), np.column_stack([de, da]), y, np.zeros((n, 1)),
                      ["load_factor", "root_stress"], ["x"], np.zeros(n), np.zeros(n, dtype=int))


def test_gla_metrics_and_stress_reduction_by_hand():
    run = _fake_run([0.0, 0.3, -0.4, 0.0], [0.0, 2e6, -6e6, 0.0], np.radians([0, 1, 2, -3]), np.radians([1, 1, 1, 1]))
    m = gla.gla_metrics(run)
    assert m.rms["load_factor"] == pytest.approx(np.sqrt((0.09 + 0.16) / 4))          # 0.25
    assert m.peak["load_factor"] == pytest.approx(0.4)
    assert m.rms["root_stress"] == pytest.approx(np.sqrt((4 + 36) / 4))              # MPa
    assert m.peak["root_stress"] == pytest.approx(6.0)
    assert m.rms["elevator"] == pytest.approx(np.sqrt(14 / 4)) and m.peak["elevator"] == pytest.approx(3.0)
    assert m.rms["aileron"] == pytest.approx(1.0) and m.peak["aileron"] == pytest.approx(1.0)
    assert gla.gla_metrics(run, skip=3).peak["root_stress"] == 0.0
    avg = gla.average_metrics([m, gla.gla_metrics(_fake_run([0, 0, 0, 0.8], [0, 0, 0, 2e6], [0] * 4, [0] * 4))])
    assert avg.peak["load_factor"] == pytest.approx(0.6) and avg.peak["root_stress"] == pytest.approx(4.0)
    # slide 44: reduction of the peak incremental stress, 6 MPa -> 3.3 MPa is 45 %
    assert gla.stress_reduction(3.3, 6.0) == pytest.approx(45.0)
    with pytest.raises(ValueError):
        gla.stress_reduction(1.0, 0.0)
    assert gla.spans([1.0, 3.0, 2.0], 2.5) and not gla.spans([1.0, 3.0], 3.5)


# --- slide 51 ---------------------------------------------------------------------------------------------------

def test_nmp_altitude_channel_inversion_is_internally_unstable():
    import control as ct
    model = build_hale_model(80.0, 2000.0, 4, "unified", aircraft=make_hale_aircraft(n_modes=4),
                             aero="quasi_steady", gust_delay=False)
    mm = mpc_model(model.select(["altitude"], ["elevator"]), 1, dt=0.02)
    z = np.asarray(ct.zeros(mm.sys))
    z_nmp = np.max(np.abs(z))
    assert z_nmp > 1.05                                        # the elevator -> altitude zero at s = +4.1 rad/s
    inverse = MpcController(mm, 20, 20, 1.0, 0.0)
    assert closed_loop_spectral_radius(inverse) == pytest.approx(z_nmp, rel=1e-6)   # cancelled, not removed
    assert closed_loop_spectral_radius(MpcController(mm, 20, 20, 1.0, 10.0)) > 1.01   # R alone is not enough
    assert closed_loop_spectral_radius(MpcController(mm, 40, 5, 1.0, 0.0)) > 1.01     # Np > Nu alone neither
    slow = max(abs(np.linalg.eigvals(mm.A)))                   # open loop's slow pole, nearly unobservable
    assert closed_loop_spectral_radius(MpcController(mm, 40, 5, 1.0, 10.0)) <= slow + 1e-9


# --- gust preview, Dryden statistics, stress readings -----------------------------------------------------------

def test_preview_steps_tell_the_controller_exactly_p_samples_ahead():
    """A disturbance that starts at step k0: with p samples of preview the moves equal the no-preview moves up to
    step k0 - p and differ from step k0 - p + 1 on (the first step whose window reaches k0); p = Np + 1 equals the
    whole-horizon preview."""
    rng = np.random.default_rng(7)
    model = random_model(rng, n=4, m=1, nw=1, p=1)
    w = np.zeros((40, 1))
    k0 = 20
    w[k0:] = 1.0
    ctrl = MpcController(model, 10, 3, 1.0, 0.1, u_min=-5, u_max=5, solver="daqp")
    x0 = np.ones(4)
    none = simulate_closed_loop(model.sys, ctrl, x0, w, 40).u
    for p in (1, 3, 6):
        u = simulate_closed_loop(model.sys, ctrl, x0, w, 40, preview_steps=p).u
        np.testing.assert_allclose(u[:k0 - p + 1], none[:k0 - p + 1], atol=1e-12)
        assert abs(u[k0 - p + 1, 0] - none[k0 - p + 1, 0]) > 1e-6
    full = simulate_closed_loop(model.sys, ctrl, x0, w, 40, preview=True).u
    np.testing.assert_allclose(simulate_closed_loop(model.sys, ctrl, x0, w, 40, preview_steps=11).u, full, atol=1e-12)
    np.testing.assert_allclose(simulate_closed_loop(model.sys, ctrl, x0, w, 40, preview_steps=0).u, none, atol=1e-12)
    with pytest.raises(ValueError, match="preview_steps"):
        simulate_closed_loop(model.sys, ctrl, x0, w, 40, preview_steps=12)
    with pytest.raises(ValueError, match="not both"):
        simulate_closed_loop(model.sys, ctrl, x0, w, 40, preview=True, preview_steps=2)


def test_slide_42_correction_differs_from_the_bias_variant_and_preview_helps(hale):
    """mpc_pe uses rho = 0 (G_o = [I; A; A^2 ...]), mpc_pe_bias rho = 1: different laws, same P; and knowing the
    gust a few samples ahead lowers the peak stress of the slide-44 gust for MPC with PE."""
    design, setup, ctrls = hale
    a, b = ctrls["mpc_pe"], ctrls["mpc_pe_bias"]
    np.testing.assert_allclose(a.P, b.P)
    n = setup.mpc_model.n_states
    np.testing.assert_allclose(a.prediction.Gox[:n], np.eye(n))
    np.testing.assert_allclose(a.prediction.Gox[n:2 * n], setup.mpc_model.A, atol=1e-12)   # A, not A + I
    np.testing.assert_allclose(b.prediction.Gox[n:2 * n], setup.mpc_model.A + np.eye(n), atol=1e-12)
    red = gla.preview_sweep(setup, ctrls, design, [0, 4], [0.5], names=("mpc_pe",))
    assert red[1, 0, 0] > red[0, 0, 0] + 5.0
    base = gla.stress_reductions(gla.one_minus_cosine_runs(setup, ctrls, design, [0.5]), [0.5])
    assert red[0, 0, 0] == pytest.approx(base[("mpc_pe", 0.5)], abs=1e-9)    # p = 0 is the ordinary run


def test_crossing_of_a_sweep():
    assert gla.crossing([0, 1, 2], [10.0, 20.0, 40.0], 30.0) == pytest.approx(1.5)
    assert gla.crossing([0, 1], [10.0, 20.0], 10.0) == 0.0
    assert np.isnan(gla.crossing([0, 1], [10.0, 20.0], 25.0))


def test_dryden_statistics_ratios_and_spread_by_hand():
    r = lambda load, stress: _fake_run(load, stress, [0.0] * 4, [0.0] * 4)
    runs = {"no_gla": [r([1, -1, 1, -1], [2e6] * 4), r([2, -2, 2, -2], [4e6] * 4)],
            "mpc_pe": [r([0.5, -0.5, 0.5, -0.5], [1e6] * 4), r([0.5, -0.5, 0.5, -0.5], [3e6] * 4)]}
    st = gla.dryden_statistics(runs)
    i_n, i_s = gla.SIGNALS.index("load_factor"), gla.SIGNALS.index("root_stress")
    np.testing.assert_allclose(st["mpc_pe"].ratio_rms[:, i_n], [0.5, 0.25])
    np.testing.assert_allclose(st["mpc_pe"].ratio_rms[:, i_s], [0.5, 0.75])
    assert st["no_gla"].mean("rms", "load_factor") == pytest.approx(1.5)
    assert st["no_gla"].std("rms", "load_factor") == pytest.approx(np.std([1.0, 2.0], ddof=1))
    assert st["mpc_pe"].n == 2
    with pytest.raises(ValueError, match="reference"):
        gla.dryden_statistics({"mpc_pe": runs["mpc_pe"]})


def test_stress_readings_of_the_printed_table():
    """Slide 46's no-GLA and MPC rows as printed: as MPa two peaks lie below their RMS; read as Pa mantissas every
    peak is at least its RMS and the stress per g is ten times larger."""
    rd = gla.stress_readings([4.7404, 5.0891], [1.0802, 1.0166], [0.4394, 0.5724])
    assert np.all(rd["as_printed"].peak_over_rms < 1)
    np.testing.assert_allclose(rd["pa_mantissa"].peak_mpa, [108.02, 101.66])
    np.testing.assert_allclose(rd["pa_mantissa"].peak_over_rms, [108.02 / 47.404, 101.66 / 50.891])
    np.testing.assert_allclose(rd["pa_mantissa"].mpa_per_g, 10 * rd["as_printed"].mpa_per_g)
    # an ungarbled peak keeps its power of ten
    assert gla.stress_readings([2.5867], [5.1686], [0.4162])["pa_mantissa"].peak_mpa[0] == pytest.approx(51.686)
    with pytest.raises(ValueError, match=r"\[1, 10\)"):
        gla.stress_readings([0.5], [1.0], [1.0])


def test_closed_loop_on_the_nonlinear_plant_agrees_with_the_linear_plant_for_a_small_gust(hale):
    """MPC with PE on the nonlinear unified plant (whose linearisation is the linear plant) for a 0.5 m/s gust: the
    moves and the root stress agree with the linear closed loop to about 1 % of their peaks (integration and
    nonlinearity), and a plant with another state layout is refused."""
    from aselib.aircraft.hale.nonlinear import nonlinear_plant

    design, setup, ctrls = hale
    plant = nonlinear_plant(setup.plant.aircraft, design.speed, design.altitude, aero=design.plant_aero,
                            gust_delay=design.plant_gust_delay)
    w = gla.one_minus_cosine_gust(setup, design.replace(gust_amplitude=0.5), 0.5)
    lin = gla.run_gla(setup, ctrls["mpc_pe"], w)
    nl = gla.run_gla_nonlinear(setup, ctrls["mpc_pe"], w, plant, substeps=4)
    s_lin, s_nl = lin.out("root_stress"), nl.out("root_stress")
    np.testing.assert_allclose(s_nl, s_lin, atol=0.01 * np.abs(s_lin).max())
    np.testing.assert_allclose(nl.u, lin.u, atol=0.02 * np.abs(lin.u).max())
    other = nonlinear_plant(setup.plant.aircraft, design.speed, design.altitude, aero="quasi_steady",
                            gust_delay=False)
    with pytest.raises(ValueError, match="states differ"):
        gla.run_gla_nonlinear(setup, ctrls["mpc_pe"], w, other)


def test_variance_share_below_a_cut_frequency():
    t = np.arange(0.0, 60.0, 0.02)
    slow, fast = np.sin(2 * np.pi * 0.2 * t), 0.5 * np.sin(2 * np.pi * 3.0 * t)
    assert gla.variance_share_below(slow + fast, 0.02, 1.0) == pytest.approx(1.0 / 1.25, abs=0.01)  # 1 : 0.25
    assert gla.variance_share_below(fast, 0.02, 1.0) < 0.01
    with pytest.raises(ValueError, match="positive"):
        gla.variance_share_below(fast, 0.02, 0.0)


def test_sweeps_mapped_over_processes_equal_the_plain_loops(hale):
    """The preview, input-weight and Dryden sweeps through aselib.pipeline.sweep.map_cases (two worker processes,
    the MPCs' DAQP workspaces copied by pickling) give the plain loop's numbers; R x 1 is the design itself."""
    from aselib.pipeline.sweep import map_cases

    design, setup, ctrls = hale
    two = lambda func, cases: map_cases(func, cases, workers=2)  # noqa: E731
    plain = gla.preview_sweep(setup, ctrls, design, [0, 2], [0.5], names=("mpc", "mpc_pe"))
    mapped = gla.preview_sweep(setup, ctrls, design, [0, 2], [0.5], names=("mpc", "mpc_pe"), mapper=two)
    np.testing.assert_allclose(mapped, plain, rtol=1e-9, atol=1e-9)
    assert mapped.shape == (2, 2, 1)
    weights = gla.input_weight_sweep(setup, design, [1.0, 10.0], [0.5], mapper=two)
    base = gla.stress_reductions(gla.one_minus_cosine_runs(setup, ctrls, design, [0.5]), [0.5])
    for j, name in enumerate(gla.CONTROLLERS[1:]):
        assert weights[0, j, 0] == pytest.approx(base[(name, 0.5)], abs=1e-9)
    assert weights[1, 2, 0] != pytest.approx(weights[0, 2, 0], abs=1e-3)     # the weight matters
    short = design.replace(dryden_realisations=2, dryden_duration=3.0)
    serial = gla.dryden_runs(setup, ctrls, short, names=("no_gla", "mpc_pe"))
    parallel = gla.dryden_runs(setup, ctrls, short, names=("no_gla", "mpc_pe"), mapper=two)
    assert list(parallel) == ["no_gla", "mpc_pe"]
    for name in serial:
        for a, b in zip(serial[name], parallel[name]):
            np.testing.assert_allclose(b.y, a.y, rtol=1e-9, atol=1e-9 * np.abs(a.y).max())
            np.testing.assert_array_equal(b.gust, a.gust)
