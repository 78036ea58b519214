"""Tests of the compiled DAQP step of aselib.control.mpc.MpcController (aselib.control._mpc_kernels) against the
numpy path (compiled=False), which calls DAQP through its Python wrapper: the same operations in the same order,
so the closed loops must agree bit for bit (np.array_equal, not a tolerance), on random plants with every optional
term (rate weight, correction gain, preview, reference, terminal state weight) on and off."""
from __future__ import annotations

import pickle

import cloudpickle
import control as ct
import numpy as np
import pytest

from aselib.control.mpc import MpcController, QpError, mpc_model, simulate_closed_loop


def random_model(rng, n=5, m=2, nw=1, p=3, dt=0.05):
    A = rng.standard_normal((n, n))
    A *= 0.97 / max(abs(np.linalg.eigvals(A)))
    sys = ct.ss(A, rng.standard_normal((n, m + nw)), rng.standard_normal((p, n)),
                0.1 * rng.standard_normal((p, m + nw)), dt)
    return mpc_model(sys, m)


CASES = {
    "box, rate, rate weight, L": dict(S=0.1, u_min=-1.0, u_max=1.0, du_min=-0.3, du_max=0.3, L=True, pe_decay=0.5),
    "box only, no rate weight, no L": dict(u_min=-0.8, u_max=1.0),
    "rate only, rate weight": dict(S=0.2, du_min=-0.2, du_max=0.25),
    "terminal state, reference": dict(S=0.05, u_min=-1.0, u_max=1.0, du_min=-0.3, du_max=0.3, L=True,
                                      terminal="state", reference=True),
    "preview": dict(S=0.1, u_min=-1.0, u_max=1.0, du_min=-0.3, du_max=0.3, L=True, preview=True),
    "partial preview, reference": dict(u_min=-1.0, u_max=1.0, du_min=-0.3, du_max=0.3, preview_steps=3,
                                       reference=True),
}


def _pair(model, options, seed):
    opts = dict(options)
    run = {k: opts.pop(k) for k in ("reference", "preview", "preview_steps") if k in opts}
    if opts.pop("L", False):
        opts["L"] = np.eye(model.n_states)
    if opts.get("terminal") == "state":
        opts["Qf"] = 2.0 * np.eye(model.n_states)
    build = lambda compiled: MpcController(model, 12, 4, np.eye(model.n_tracked), 0.05 * np.eye(model.n_controls),
                                           solver="daqp", compiled=compiled, **opts)
    if run.pop("reference", False):
        run["reference"] = np.random.default_rng(seed + 1).uniform(-1, 1, (12, model.n_tracked))
    return build(True), build(False), run


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("seed", [0, 1])
def test_compiled_step_equals_the_numpy_path_bitwise(case, seed):
    rng = np.random.default_rng(seed)
    model = random_model(rng, m=2 + seed, nw=1 + seed)
    fast, plain, run = _pair(model, CASES[case], seed)
    assert fast.compiled and fast.compiled_reason is None
    assert not plain.compiled and plain.compiled_reason == "compiled=False"
    w = 3.0 * rng.standard_normal((150, model.n_disturbances))
    x0 = rng.standard_normal(model.n_states)
    for repeat in range(2):  # a second closed loop starts from the active set the first one left (both paths)
        a = simulate_closed_loop(model.sys, fast, x0, w, len(w), **run)
        b = simulate_closed_loop(model.sys, plain, x0, w, len(w), **run)
        for name in ("x", "u", "y", "e", "iterations"):
            assert np.array_equal(getattr(a, name), getattr(b, name)), (name, repeat)
        assert np.array_equal(fast._qp.last_multipliers, plain._qp.last_multipliers)
    bounds = np.r_[fast.u_max, fast.du_max]
    hit = np.abs(a.u).max(axis=0) >= fast.u_max - 1e-9
    if np.isfinite(fast.du_max).all():
        hit = hit | (np.abs(np.diff(a.u, axis=0)).max(axis=0) >= fast.du_max - 1e-9)
    assert hit.any(), f"no bound active: the case does not exercise the constraints ({bounds})"


def test_returned_arrays_are_independent_and_u_prev_is_the_applied_input():
    rng = np.random.default_rng(4)
    model = random_model(rng)
    fast, plain, _ = _pair(model, CASES["box, rate, rate weight, L"], 4)
    steps = []
    x = rng.standard_normal(model.n_states)
    for _ in range(5):
        s, r = fast.step(x), plain.step(x)
        assert np.array_equal(s.U, r.U) and np.array_equal(s.e, r.e) and s.iterations == r.iterations
        assert np.array_equal(fast.u_prev, s.u) and fast.k == plain.k
        steps.append((s, s.U.copy(), s.e.copy()))
        x = model.A @ x + model.B @ s.u
    for s, U, e in steps:
        assert np.array_equal(s.U, U) and np.array_equal(s.e, e) and np.array_equal(s.u, U[:model.n_controls])


def test_a_pickled_compiled_controller_keeps_its_prediction_and_solves_the_same_qps():
    """A copy mid-run sets DAQP up again (an empty active set): the same solutions to round-off, the same
    prediction error (the stored prediction is carried over exactly)."""
    rng = np.random.default_rng(5)
    model = random_model(rng)
    ctrl, _, _ = _pair(model, CASES["box, rate, rate weight, L"], 5)
    x = 3.0 * rng.standard_normal(model.n_states)
    for _ in range(3):
        x = model.A @ x + model.B @ ctrl.step(x).u
    copy = pickle.loads(cloudpickle.dumps(ctrl))  # as the sweeps send controllers to other processes
    assert copy.compiled
    for k in range(20):
        s, c = ctrl.step(x), copy.step(x)
        if k == 0:
            assert np.array_equal(s.e, c.e)  # from the carried-over prediction
        np.testing.assert_allclose(c.e, s.e, rtol=0, atol=1e-12)  # later: from inputs equal to round-off
        np.testing.assert_allclose(c.U, s.U, rtol=0, atol=1e-12)
        x = model.A @ x + model.B @ s.u + 0.5


def test_the_numpy_path_runs_where_the_compiled_step_does_not_apply():
    rng = np.random.default_rng(6)
    model = random_model(rng)
    opts = dict(u_min=-1.0, u_max=1.0)
    reasons = {
        "settings": MpcController(model, 8, 3, 1.0, 0.1, solver="daqp", qp_settings={"primal_tol": 1e-7}, **opts),
        "osqp": MpcController(model, 8, 3, 1.0, 0.1, solver="osqp", **opts),
        "one variable": MpcController(mpc_model(ct.ss(np.diag([0.9, 0.5]), np.ones((2, 1)), np.eye(2),
                                                      np.zeros((2, 1)), 0.1), 1), 5, 1, 1.0, 0.1,
                                      solver="daqp", **opts),
    }
    assert [c.compiled for c in reasons.values()] == [False] * 3
    assert "settings" in reasons["settings"].compiled_reason
    assert "osqp" in reasons["osqp"].compiled_reason
    assert "single state or variable" in reasons["one variable"].compiled_reason


def test_compiled_step_errors_name_the_step_as_the_numpy_path():
    rng = np.random.default_rng(7)
    model = random_model(rng)
    fast, plain, _ = _pair(model, CASES["box, rate, rate weight, L"], 7)
    x = np.zeros(model.n_states)
    for ctrl in (fast, plain):
        ctrl.step(x)
        with pytest.raises(ValueError, match="MPC step 1: measured state is not finite"):
            ctrl.step(np.full(model.n_states, np.nan))
    messages = []
    for ctrl in (fast, plain):  # u_{k-1} = 5 with |u| <= 1 and |du| <= 0.3: the first move is infeasible
        ctrl.reset(u_prev=np.full(model.n_controls, 5.0))
        with pytest.raises(QpError, match=r"DAQP did not solve the QP at MPC step 0: exit flag -1 \(primal infeas"
                                          r"ible\)") as info:
            ctrl.step(x)
        messages.append(str(info.value))
    assert messages[0] == messages[1]
