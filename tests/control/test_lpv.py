"""Tests of aselib.control.lpv: the LPV H2 grid synthesis re-checked with a second solver and with control.norm."""
from __future__ import annotations

from pathlib import Path

import control
import numpy as np
import pytest
from scipy import linalg

from aselib.control import lpv
from aselib.aircraft.section import typical_section as ts
from aselib.datafile import DATA_DIR

DATA = DATA_DIR / "07_flutter_onera_lpv_section.yaml"
SCALING = lpv.ScaledPlant(np.array([0.01, 0.1, 0.1, 1.0, 0.1, 0.1]), 0.1)


@pytest.fixture(scope="module")
def plant():
    dyn = ts.SectionDynamics(ts.load_section(DATA).section, "unsteady")

    def frozen(speed, eps):
        model = dyn.linearize(speed)
        return model.A, model.B * eps

    return frozen


@pytest.fixture(scope="module")
def design(plant):
    return lpv.synthesize_lpv_h2(plant, [10.0, 12.5, 15.0], [1.0, 0.5], rate_bound=1.0, scaling=SCALING,
                                 input_weight=1.0)


def test_plant_is_open_loop_unstable_above_flutter(plant):
    # the design is not trivial: the open loop flutters inside the scheduling box
    assert np.max(np.linalg.eigvals(plant(12.0, 1.0)[0]).real) > 0
    assert np.max(np.linalg.eigvals(plant(10.0, 1.0)[0]).real) < 0


def test_frozen_points_stable_and_h2_below_gamma(design):
    check = lpv.verify_design(design, np.linspace(10.0, 15.0, 11), [1.0, 0.75, 0.5])
    assert check.all_stable
    assert check.worst_h2 <= design.gamma * (1 + 1e-6)
    # at the design points the bound is nearly active (gamma is minimised over them)
    assert check.worst_h2 > 0.8 * design.gamma


def test_h2_norm_agrees_with_gramian(design):
    # control.norm(p=2) against sqrt(trace(C Wc C')) from scipy's Lyapunov solver (independent)
    sys = design.closed_loop(13.3, 0.7)
    gramian = linalg.solve_continuous_lyapunov(np.asarray(sys.A), -np.asarray(sys.B) @ np.asarray(sys.B).T)
    h2 = np.sqrt(np.trace(np.asarray(sys.C) @ gramian @ np.asarray(sys.C).T))
    assert abs(control.norm(sys, p=2) / h2 - 1) < 1e-8


def test_second_solver_gives_the_same_gamma(plant, design):
    scs = lpv.synthesize_lpv_h2(plant, [10.0, 12.5, 15.0], [1.0, 0.5], rate_bound=1.0, scaling=SCALING,
                                input_weight=1.0, solver="SCS", eps=1e-6, max_iters=50000)
    assert abs(scs.gamma / design.gamma - 1) < 2e-2
    # SCS's gain, verified by control.norm, also meets its own bound (to the solver's accuracy)
    check = lpv.verify_design(scs, [10.0, 12.5, 15.0], [1.0, 0.5])
    assert check.all_stable and check.worst_h2 <= scs.gamma * 1.02


def test_rate_bound_costs_performance(plant, design):
    # a slow bound (0.25 m/s^2) rather than exactly 0: on one machine type Clarabel reports the rate-0 problem
    # "optimal_inaccurate" (2026-12-17), which solve_lmi rightly refuses to trust
    frozen = lpv.synthesize_lpv_h2(plant, [10.0, 12.5, 15.0], [1.0, 0.5], rate_bound=0.25, scaling=SCALING,
                                   input_weight=1.0)
    fast = lpv.synthesize_lpv_h2(plant, [10.0, 12.5, 15.0], [1.0, 0.5], rate_bound=20.0, scaling=SCALING,
                                 input_weight=1.0)
    assert frozen.gamma <= design.gamma * (1 + 1e-6) <= fast.gamma * (1 + 2e-6)


def test_lqr_gain_matches_riccati_and_stabilises(plant):
    # Q = I, R = w_u^2 on the physical states, whatever the scaling used to solve: scipy's Riccati on SI states
    k = lpv.lqr_gain(plant, 11.0, 1.0, SCALING, 2.0)
    a_phys, b_phys = plant(11.0, 1.0)
    p = linalg.solve_continuous_are(a_phys, b_phys, np.eye(6), 4.0 * np.eye(1))
    np.testing.assert_allclose(k, -(b_phys.T @ p) / 4.0, rtol=1e-6, atol=1e-9 * np.max(np.abs(k)))
    assert np.max(np.linalg.eigvals(a_phys + b_phys @ k).real) < 0


def _certified_rate(design, plant, speed, eps, step=1e-3):
    """The largest |U'| for which the design's Lyapunov function x' Y(U)^-1 x still decreases at one grid point,
    computed from the returned Y(U) and K alone (not from the LMI's rate term): with N = -(A_cl Y + Y A_cl' + B1 B1')
    and D = dY/dU by central differences, N -+ nu D > 0 iff nu < 1 / max|eig(L^-1 D L^-T)|, N = L L'."""
    a, b = design.scaling.scale(*plant(speed, eps))
    y = design.lyapunov_matrix(speed, eps)
    a_cl = a + b @ design.scaled_gain(speed, eps)
    b1 = design.scaling.disturbance_input()
    n = -(a_cl @ y + y @ a_cl.T + b1 @ b1.T)
    d = (design.lyapunov_matrix(speed + step, eps) - design.lyapunov_matrix(speed - step, eps)) / (2 * step)
    l_inv = np.linalg.inv(np.linalg.cholesky(n))
    return 1.0 / np.max(np.abs(np.linalg.eigvalsh(l_inv @ d @ l_inv.T)))


@pytest.mark.parametrize("nu", [0.5, 2.0])
def test_rate_bound_is_the_rate_the_lyapunov_function_certifies(plant, nu):
    # the rate term of the LMIs must certify exactly |U'| <= nu: at least nu (the design is valid), and no more than
    # nu at the worst grid point (the bound is active at the optimum, as gamma grows with nu)
    design = lpv.synthesize_lpv_h2(plant, [10.0, 12.5, 15.0], [1.0, 0.5], rate_bound=nu, scaling=SCALING,
                                   input_weight=1.0)
    rates = [_certified_rate(design, plant, u, e) for u in design.speeds for e in design.effectiveness]
    assert min(rates) >= nu * (1 - 1e-3)
    assert min(rates) <= nu * (1 + 1e-2)


def test_scaling_is_only_a_change_of_variables(plant, design):
    # B1 = I, C = I mean the physical states whatever the scaling: gamma and the physical gain are the SI problem's
    si = lpv.synthesize_lpv_h2(plant, [10.0, 12.5, 15.0], [1.0, 0.5], rate_bound=1.0, input_weight=1.0)
    assert abs(si.gamma / design.gamma - 1) < 1e-4
    check_si = lpv.verify_design(si, [11.3], [0.7])
    check = lpv.verify_design(design, [11.3], [0.7])
    assert abs(check_si.h2[0, 0] / check.h2[0, 0] - 1) < 1e-3
    # the frozen H2 norm of a gain does not depend on the variables it is computed in
    k = design.gain(11.3, 0.7)
    a, b = plant(11.3, 0.7)
    physical = control.ss(a + b @ k, np.eye(6), np.vstack([np.eye(6), k]), np.zeros((7, 6)))
    assert abs(control.norm(physical, p=2) / check.h2[0, 0] - 1) < 1e-8


def test_gain_is_continuous_between_grid_points(design):
    k1 = design.gain(12.0, 0.8)
    k2 = design.gain(12.0 + 1e-6, 0.8)
    assert np.max(np.abs(k1 - k2)) < 1e-3 * np.max(np.abs(k1))


def test_bad_scheduling_parameters_raise(design, plant):
    with pytest.raises(ValueError, match="speed"):
        design.gain(0.0, 1.0)
    with pytest.raises(ValueError, match="effectiveness"):
        design.gain(12.0, 1.5)
    with pytest.raises(ValueError, match="effectiveness"):
        design.gain(12.0, 0.0)
    with pytest.raises(ValueError, match="effectiveness"):
        lpv.synthesize_lpv_h2(plant, [10.0, 12.0], [1.0, 0.0], rate_bound=1.0, scaling=SCALING)
    with pytest.raises(ValueError, match="rate bound"):
        lpv.synthesize_lpv_h2(plant, [10.0, 12.0], [1.0], rate_bound=-1.0, scaling=SCALING)


def test_a_gain_asked_for_again_is_the_same_and_its_own_copy(design):
    fresh = design.scaling.gain_to_physical(design.scaled_gain(12.3, 0.7))
    first = design.gain(12.3, 0.7)
    again = design.gain(np.float64(12.3), 0.7)
    assert np.array_equal(first, fresh) and np.array_equal(again, fresh)
    first[:] = 0.0                                   # a caller's change reaches no later call
    assert np.array_equal(design.gain(12.3, 0.7), fresh)
    assert not np.array_equal(design.gain(12.4, 0.7), fresh)
    with pytest.raises(ValueError, match="speed"):
        design.gain(float("nan"), 0.7)
    for k in range(lpv._GAIN_MEMO + 5):             # a long ramp empties the memo instead of growing it
        design.gain(10.0 + 1e-4 * k, 0.7)
    assert len(design._gains) <= lpv._GAIN_MEMO
    assert np.array_equal(design.gain(12.3, 0.7), fresh)


def test_weight_sweep_reuses_one_problem_and_equals_the_one_weight_designs(plant, design):
    # the parametrised problem re-solved per weight against a fresh one-weight problem each: gamma and the
    # gains agree to the solver's tolerance (cvxpy forms the weight's coefficients from the parameter, equal
    # to rounding, so the interior-point path and its last digits may differ: measured 2e-9 relative on gamma here,
    # 3.6e-8 on notebook 07's grid)
    weights = [0.3, 1.0, 3.0]
    swept = lpv.synthesize_lpv_h2_weights(plant, [10.0, 12.5, 15.0], [1.0, 0.5], rate_bound=1.0, scaling=SCALING,
                                          input_weights=weights)
    assert [d.input_weight for d in swept] == weights
    for w, d in zip(weights, swept):
        single = design if w == 1.0 else lpv.synthesize_lpv_h2(plant, [10.0, 12.5, 15.0], [1.0, 0.5], rate_bound=1.0,
                                                               scaling=SCALING, input_weight=w)
        assert d.gamma == pytest.approx(single.gamma, rel=1e-7)
        # the gain itself is flat at the optimum (it moves by ~1e-4 with round-off): checked for what it must do
        check = lpv.verify_design(d, np.linspace(10.0, 15.0, 6), [1.0, 0.5])
        assert check.all_stable and check.worst_h2 <= d.gamma * (1 + 1e-6)
    assert swept[0].gamma < swept[1].gamma < swept[2].gamma      # a heavier input weight costs more
    with pytest.raises(ValueError, match="input weight"):
        lpv.synthesize_lpv_h2_weights(plant, [10.0, 12.5, 15.0], [1.0], rate_bound=1.0, input_weights=[1.0, -1.0])
