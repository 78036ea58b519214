"""Tests of the QP backends on notebook 03's HALE problem (aselib.control.qp, aselib.control.mpc): OSQP's failure on
the Dryden case with OSQP's own adaptive-rho threshold, its agreement with DAQP with this project's defaults, the
in-place closed-loop step against the plain formulation, and the compiled DAQP step against the numpy path."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from aselib.aircraft.hale import gust_alleviation as gla
from aselib.aircraft.hale.model import make_hale_aircraft
from aselib.control.mpc import MpcController
from aselib.control.qp import DEFAULT_OSQP_SETTINGS, DaqpQp, QpError
from aselib.dynamics.gusts import dryden_time_series

DESIGN = Path(__file__).resolve().parents[3] / "data" / "03_mpc_gla_design.yaml"


@pytest.fixture(scope="module")
def hale_dryden():
    design = gla.load_gla_design(DESIGN)
    setup = gla.build_setup_from_design(design, make_hale_aircraft(n_modes=design.plant_modes),
                                        make_hale_aircraft(n_modes=design.model_modes))
    n = int(round(design.dryden_duration / setup.dt))
    gust = dryden_time_series(design.dryden_duration, setup.dt, design.speed, design.gust_amplitude,
                              design.dryden_scale_length, 0).w[:n]
    return design, setup, gust


def _bias_mpc(setup, design, solver, settings=None):
    """Notebook 03's "MPC with PE (bias)" (as gust_alleviation.make_controllers builds it) with QP settings."""
    ref = gla.design_controllers(setup, design)["mpc_pe_bias"]
    return MpcController(ref.model, ref.Np, ref.Nu, ref.Q, ref.R, Qf=ref.Qf, terminal="state", u_min=ref.u_min,
                         u_max=ref.u_max, du_min=ref.du_min, du_max=ref.du_max, L=ref.L, pe_decay=1.0,
                         solver=solver, qp_settings=settings)


def test_osqp_fails_the_hale_dryden_run_with_its_own_rho_threshold(hale_dryden):
    design, setup, gust = hale_dryden
    ctrl = _bias_mpc(setup, design, "osqp", {"adaptive_rho_tolerance": 5.0})   # OSQP's own default
    with pytest.raises(QpError, match=r"step 853: status 'solved inaccurate' after 4000 iterations"):
        gla.run_gla(setup, ctrl, gust)


def test_osqp_with_the_default_settings_agrees_with_daqp_over_the_whole_run(hale_dryden):
    design, setup, gust = hale_dryden
    assert DEFAULT_OSQP_SETTINGS["adaptive_rho_tolerance"] == 2.0
    exact = gla.run_gla(setup, _bias_mpc(setup, design, "daqp"), gust)
    admm = gla.run_gla(setup, _bias_mpc(setup, design, "osqp"), gust)
    assert admm.iterations.max() < DEFAULT_OSQP_SETTINGS["max_iter"]
    assert np.abs(exact.u).max() > 0.99 * design.u_max.min()          # the run reaches the position limits
    assert np.abs(admm.u - exact.u).max() < 2e-4                       # rad (measured 4.4e-5 over 30 runs)


def test_in_place_step_equals_the_plain_formulation_and_returns_independent_arrays(hale_dryden):
    """Each step's solution equals a fresh DAQP solve of linear_term / constraint_bounds (the plain formulation);
    earlier steps' returned arrays are not overwritten by the buffers of later steps."""
    design, setup, gust = hale_dryden
    ctrl = gla.design_controllers(setup, design)["mpc_pe"]
    run = gla.run_gla(setup, ctrl, gust)
    ctrl.reset()
    steps, x_prev, u_prev, checked_active = [], None, np.zeros(2), 0
    for k in range(len(gust)):
        x = setup.state_map @ run.x[k]
        e = np.zeros(13) if x_prev is None else x - (ctrl.model.A @ x_prev + ctrl.model.B @ u_prev)
        q = ctrl.linear_term(x, e, np.zeros(ctrl._Kw.shape[1]), np.zeros(ctrl._Kr.shape[1]), u_prev)
        l, u = ctrl.constraint_bounds(u_prev)
        plain = DaqpQp(ctrl.P, ctrl.constraint_matrix, l, u).solve(q)
        s = ctrl.step(x)
        np.testing.assert_allclose(s.U, plain.x, rtol=0, atol=1e-12)
        np.testing.assert_allclose(s.e, e, rtol=0, atol=1e-15)
        checked_active += bool(np.any(ctrl._qp.last_multipliers != 0))
        steps.append((s, s.U.copy(), s.u.copy(), s.e.copy()))
        x_prev, u_prev = x, s.u
    assert checked_active > 50                                          # bounds active in many checked steps
    for s, U, u, e in steps:
        assert np.array_equal(s.U, U) and np.array_equal(s.u, u) and np.array_equal(s.e, e)
    np.testing.assert_array_equal(np.array([s.u for s, *_ in steps]), run.u)


def test_a_pickled_controller_flies_the_same_closed_loop(hale_dryden):
    """A copy sent to another process (cloudpickle, as the sweeps do) keeps its bound buffer and the views the step
    updates in place bound together: the same inputs over a Dryden run that reaches the bounds (DAQP: the OSQP
    workspace cannot be pickled)."""
    import pickle

    import cloudpickle

    design, setup, gust = hale_dryden
    ctrl = gla.design_controllers(setup, design)["mpc_pe"]
    copy = pickle.loads(cloudpickle.dumps(ctrl))
    a, b = gla.run_gla(setup, ctrl, gust), gla.run_gla(setup, copy, gust)
    assert np.abs(a.u).max() > 0.99 * design.u_max.min()
    np.testing.assert_allclose(b.u, a.u, rtol=0, atol=1e-12)


@pytest.mark.parametrize("preview", [0, 5])
def test_compiled_step_flies_notebook_03s_closed_loops_bitwise_as_the_numpy_path(hale_dryden, preview):
    """The three MPCs of notebook 03 (as design_controllers builds them) with the compiled DAQP step and with the numpy
    path (compiled=False: DAQP through its Python wrapper) in the Dryden run, without and with a gust preview: the
    same inputs, outputs, states and DAQP iterations, bit for bit."""
    design, setup, gust = hale_dryden
    fast = gla.design_controllers(setup, design)
    for name in ("mpc", "mpc_pe", "mpc_pe_bias"):
        c = fast[name]
        plain = MpcController(c.model, c.Np, c.Nu, c.Q, c.R, Qf=c.Qf, terminal=c.terminal, S=c.S, u_min=c.u_min,
                              u_max=c.u_max, du_min=c.du_min, du_max=c.du_max, L=c.L,
                              pe_decay=design.pe_decay if name == "mpc_pe" else 1.0, solver="daqp", compiled=False)
        assert c.compiled and not plain.compiled and np.array_equal(plain.P, c.P)
        assert np.array_equal(plain.prediction.Go, c.prediction.Go)
        a = gla.run_gla(setup, c, gust, preview_steps=preview)
        b = gla.run_gla(setup, plain, gust, preview_steps=preview)
        assert np.abs(a.u).max() > 0.99 * design.u_max.min()           # the run reaches the position limits
        for field in ("u", "y", "x", "iterations"):
            assert np.array_equal(getattr(a, field), getattr(b, field)), (name, field)
