"""Aerostructural MDO of the HALE wing (aselib.aircraft.hale.mdo, slides 65-77): OpenAeroStruct against hand checks, the optimum
against its constraints, and clear errors for bad designs."""
import dataclasses

import numpy as np
import pytest

from aselib.aircraft.hale import mdo


@pytest.fixture(scope="module")
def cfg():
    return mdo.MDOConfig.from_file()


@pytest.fixture(scope="module")
def small_optima():
    """A reduced problem (3 beam elements per half wing, 2 + 2 control points), OFF and ON."""
    out = {}
    for r in (0.0, 0.4):
        c = mdo.MDOConfig.from_file(num_y=7, n_twist_cp=2, n_thickness_cp=2, load_alleviation_reduction=r)
        out[r] = (c, mdo.optimise(c))
    return out


def test_rigid_lift_slope_matches_helmbold(cfg):
    # vortex lattice of the slide-65 wing (AR 17.5, taper 0.48) vs Helmbold's formula with a0 = 2 pi
    a_vlm = mdo.wing_lift_slope(cfg)
    a_hand = mdo.helmbold_lift_slope(cfg.span0 ** 2 / cfg.area0)
    assert a_vlm == pytest.approx(a_hand, rel=0.02)
    assert 5.0 < a_hand < 2 * np.pi


def test_spar_tip_deflection_matches_beam_theory(cfg):
    chk = mdo.spar_tip_deflection(cfg, tip_load=2.0e4, wall=0.03)
    assert chk.length == pytest.approx(cfg.span0 / 2)
    assert chk.deflection_oas == pytest.approx(chk.deflection_theory, rel=1e-8)
    assert chk.rotation_oas == pytest.approx(chk.rotation_theory, rel=1e-8)


def test_pratt_gust_formula_limits():
    # K_g -> 0.88 for a heavy aircraft (mu -> inf): Delta n -> 0.88 rho0 U V_e a / (2 W/S)
    dn = mdo.pratt_gust_load_factor(1e7, 1.0, 5.0, mdo.RHO0, 100.0, 15.24)
    assert dn == pytest.approx(0.88 * mdo.RHO0 * 15.24 * 100.0 * 5.0 / (2e7), rel=1e-4)
    # linear in the gust velocity, lower for a higher wing loading
    args = (2800.0, 3.4, 5.5, 1.0066, 80.0)
    assert mdo.pratt_gust_load_factor(*args, 30.48) == pytest.approx(2 * mdo.pratt_gust_load_factor(*args, 15.24))
    assert mdo.pratt_gust_load_factor(3500.0, *args[1:], 15.24) < mdo.pratt_gust_load_factor(*args, 15.24)
    assert mdo.alleviated_load_factor(2.5, 0.4) == pytest.approx(1.9)


def test_baseline_trim_converges_with_lift_equal_weight(cfg):
    st = mdo.analyse(cfg)
    for p in st.points.values():
        assert abs(p.lift_equals_weight) < 1e-9
        assert p.coupled_residual < 1e-6
    assert st.point("maneuver").load_factor == pytest.approx(1 + (1 - cfg.maneuver_reduction) * 1.5)
    # lift = n W in newtons: C_L q S = W at cruise
    q = 0.5 * cfg.atmosphere.density * cfg.speed ** 2
    assert st.CL * q * st.S_ref == pytest.approx(st.total_mass * mdo.G0, rel=1e-8)
    assert 0.0 < st.point("cruise").tip_deflection < st.point("maneuver").tip_deflection


def test_simultaneous_trim_follows_each_point_s_own_secant_sequence():
    """The points' secant iterations run together (one model run for all); the reference trims one point at a time
    (each with its own model runs), as the implementation did before: the same angles to solver tolerance."""
    c = mdo.MDOConfig.from_file(num_y=7, n_twist_cp=2, n_thickness_cp=2)
    design = mdo.WingDesign(c.span0 * 0.95, 1.1, np.array([-2.0, 0.0]), np.array([0.02, 0.04]))
    wp = mdo.build_problem(c, driver=False)
    wp.set_design(design)
    together = mdo.trim_alphas(wp)
    ref = mdo.build_problem(c, driver=False)
    ref.set_design(design)
    p = ref.prob
    alone = []
    for name in mdo.POINTS:                          # the sequential secant, point by point
        a0 = float(p.get_val(f"alpha_{name}", units="deg")[0])
        p.run_model()
        r0, a1 = float(p.get_val(f"AS_{name}.L_equals_W")[0]), a0 + 1.0
        for _ in range(30):
            p.set_val(f"alpha_{name}", a1, units="deg")
            p.run_model()
            r1 = float(p.get_val(f"AS_{name}.L_equals_W")[0])
            if abs(r1) < 1e-10:
                break
            a0, a1, r0 = a1, a1 - r1 * (a1 - a0) / (r1 - r0), r1
        alone.append(a1)
    np.testing.assert_allclose(together, alone, rtol=0, atol=1e-8)
    for name in mdo.POINTS:
        assert abs(float(wp.prob.get_val(f"AS_{name}.L_equals_W")[0])) < 1e-10


def test_optimum_satisfies_constraints_and_kkt(small_optima):
    for r, (c, res) in small_optima.items():
        st = res.state
        assert res.success
        assert res.max_violation < 1e-5
        for p in st.points.values():
            assert abs(p.lift_equals_weight) < 1e-5
        assert st.point("maneuver").failure < 1e-5 and st.point("gust").failure < 1e-5
        assert np.all(st.thickness <= st.radius + 1e-9)
        assert st.CL <= c.cl_max + 1e-6
        assert res.kkt_residual < 1e-3
        assert st.power < res.start.power                      # better than the baseline wing
        # the stress constraint is what sizes the spar: active, with a positive multiplier
        assert any("failure" in name for name in res.active)
        assert all(v >= -1e-6 for k, v in res.multipliers.items() if "(upper)" in k or "bound" in k)


def test_load_alleviation_gives_a_lighter_wing_and_less_power(small_optima):
    off, on = small_optima[0.0][1].state, small_optima[0.4][1].state
    assert on.spar_mass < off.spar_mass
    assert on.power < off.power
    assert on.point("maneuver").load_factor == pytest.approx(1.9)


def test_design_outside_bounds_is_refused(cfg):
    d = mdo.baseline_design(cfg)
    d.span = 90.0
    with pytest.raises(mdo.MDOError, match="'span' = 90 m .* outside its bounds"):
        mdo.optimise(cfg, d)
    d = mdo.baseline_design(cfg)
    d.thickness_cp = np.array([0.05, 0.05, 0.2, 0.05])
    with pytest.raises(mdo.MDOError, match="'thickness_cp' = 0.2 m \\(entry 2\\)"):
        mdo.check_design(cfg, d)
    with pytest.raises(mdo.MDOError, match="control points"):
        mdo.check_design(cfg, mdo.WingDesign(58.6, 1.0, np.zeros(2), np.full(4, 0.05)))


def test_bad_settings_are_refused():
    with pytest.raises(mdo.MDOError, match="unknown setting"):
        mdo.MDOConfig.from_file(span_mni=3.0)
    with pytest.raises(mdo.MDOError, match="load_alleviation_reduction"):
        mdo.MDOConfig.from_file(load_alleviation_reduction=1.2)
    with pytest.raises(mdo.MDOError, match="objective"):
        mdo.MDOConfig.from_file(objective="range")


def test_unanalysable_start_raises_a_clear_error():
    # a 3 mm spar wall everywhere (the lower bound): the manoeuvre point's aeroelastic solve does not converge (too
    # flexible); a 4 mm wall became analysable when the three points began to trim together
    c = mdo.MDOConfig.from_file(num_y=7, n_twist_cp=2, n_thickness_cp=2)
    with pytest.raises(mdo.MDOError, match="too flexible"):
        mdo.optimise(c, mdo.WingDesign(58.6, 1.0, np.zeros(2), np.full(2, 0.003)))


def test_infeasible_problem_raises_infeasible_error():
    # a cruise C_L cap of 0.4 with the area limited to ~200 m^2: lift = weight needs C_L ~ 0.85, no design exists
    c = mdo.MDOConfig.from_file(num_y=7, n_twist_cp=2, n_thickness_cp=2, cl_max=0.4, chord_scale_max=1.0,
                                span_max=60.0, optimizer_maxiter=25)
    with pytest.raises(mdo.MDOInfeasibleError, match="infeasible design: constraint"):
        mdo.optimise(c)


def test_endurance_factor_objective_drives_cl_to_its_cap_and_rewards_weight(small_optima):
    # maximising C_L^1.5/C_D at a fixed speed rewards a heavier aircraft (higher C_L): the C_L cap binds and the wing
    # is heavier than the minimum-power wing; this is why the notebook minimises power instead
    c = mdo.MDOConfig.from_file(num_y=7, n_twist_cp=2, n_thickness_cp=2, objective="endurance_factor")
    res = mdo.optimise(c)
    assert res.state.CL == pytest.approx(c.cl_max, abs=1e-6)
    assert any("CL" in name for name in res.active)
    power_opt = small_optima[0.0][1].state
    assert res.state.endurance_factor > power_opt.endurance_factor
    assert res.state.wing_mass > power_opt.wing_mass


def test_start_trims_and_optimise_case_give_the_fresh_optimum_bit_for_bit(small_optima):
    """A start trimmed once under the same model (here analysed with settings that differ only in what the
    optimiser reads) is restored, not trimmed again, and the optimisation from it is the fresh one bit for bit.
    The optimisation goes through optimise_case (a sweep's case: its settings, every one of them other than the
    data file's, and the start): that it is `optimise` of those settings is the same bit-for-bit equality."""
    c, ref = small_optima[0.0]
    trims = mdo.StartTrims()
    analysed = mdo.analyse(dataclasses.replace(c, objective="endurance_factor", free_planform=False,
                                               optimizer_tol=1e-3), trims=trims)
    res = mdo.optimise_case((dict(num_y=7, n_twist_cp=2, n_thickness_cp=2, load_alleviation_reduction=0.0), None),
                            trims=trims)
    assert (trims.trims, trims.hits) == (1, 1)
    for key in ("objective", "max_violation", "power"):
        np.testing.assert_array_equal(res.history[key], ref.history[key])
    assert (res.iterations, res.kkt_residual, res.max_violation) == (ref.iterations, ref.kkt_residual,
                                                                     ref.max_violation)
    np.testing.assert_array_equal(res.state.thickness, ref.state.thickness)
    assert res.state.power == ref.state.power
    assert res.start.power == ref.start.power == analysed.power
    # the memo hands out copies
    res.start.points["cruise"].vonmises[:] = 0.0
    again = mdo.analyse(c, trims=trims)
    np.testing.assert_array_equal(again.point("cruise").vonmises, analysed.point("cruise").vonmises)
    # another model (a manoeuvre reduction) is trimmed anew
    other = mdo.analyse(dataclasses.replace(c, maneuver_alleviation_reduction=0.3), trims=trims)
    assert (trims.trims, trims.hits) == (2, 2)
    assert other.point("maneuver").load_factor < analysed.point("maneuver").load_factor


def test_corotational_check_linear_beam_matches_openaerostruct_and_stiffens(small_optima):
    """The planar beam linearised reproduces OpenAeroStruct's deflection under its own converged loads (two
    implementations of one linear beam); the co-rotational solution under the same dead loads deflects less
    (shortened moment arms) and moves the tip inboard by about the arc-length deficit int w'^2 / 2."""
    c, res = small_optima[0.0]
    chk = mdo.corotational_check(c, res.state.design, "maneuver")
    np.testing.assert_allclose(chk.deflection_linear, chk.deflection_oas, rtol=0.02, atol=1e-3 * chk.y[-1])
    assert chk.deflection_nonlinear[-1] < chk.deflection_linear[-1]
    assert chk.tip_change < 0
    slope = np.diff(chk.deflection_nonlinear) / np.diff(chk.y)
    deficit = 0.5 * np.sum(slope ** 2 * np.diff(chk.y))
    assert chk.inboard_shift[-1] == pytest.approx(deficit, rel=0.15)
    with pytest.raises(mdo.MDOError, match="point"):
        mdo.corotational_check(c, res.state.design, "landing")
