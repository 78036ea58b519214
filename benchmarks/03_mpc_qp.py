"""Benchmark: time of one closed-loop MPC step, DAQP/OSQP set up once and updated in place vs cvxpy with parameters.

Headline case: notebook 03's HALE problem, built as the notebook builds it through aselib (the design data file,
the 39-state Jones-aero plant, the 13-state quasi-steady prediction model, the "MPC with PE" controller: Np = 30,
Nu = 10, 2 surfaces, position and rate bounds, L = I, slide 42's G_o), flying 30 s of Dryden turbulence (seed 0),
the QPs that bind the bounds most. Each step of ``MpcController.step`` is timed whole (linear term, moving bounds,
DAQP update and solve, model prediction) as thread CPU time (less distorted by other processes than wall time; both
are printed): the compiled DAQP step (the default; one numba kernel calling DAQP's and numpy's BLAS C functions), the
numpy path (``compiled=False``: numpy operations and DAQP's Python wrapper; its closed loop must equal the compiled
one bit for bit, asserted) and OSQP. The whole closed loop (``run_gla``: plant update and bookkeeping around the
steps, untimed steps) is timed per step too. The cvxpy formulation (DPP: Parameters x, e, u_{k-1}; the condensed matrices as constants)
solves the *same* QPs recorded from the DAQP run, each timed from setting the parameters to the solution, with
cvxpy's Clarabel and its OSQP (warm-started); its solutions must agree with DAQP's (asserted: max |U - U_daqp|
<= 1e-3 of the largest input bound on the HALE problem, see TOLERANCE). The headline ratio is against the faster cvxpy backend.

Second case (full mode only): a random stable 40-state plant with 3 controls (Nu = 30 and 10), as before.

Run:  .venv/bin/python benchmarks/03_mpc_qp.py [--quick] [--steps N] [--cvxpy-steps M]
"""
from __future__ import annotations

import argparse
import os
import time

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")  # single-threaded BLAS: small dense ops, and comparable runs

from pathlib import Path

import control as ct
import cvxpy as cp
import numpy as np
import scipy.signal as ss

from aselib.control.mpc import MpcController, mpc_model, simulate_closed_loop

ROOT = Path(__file__).resolve().parents[1]
#: asserted agreement of cvxpy's solutions with DAQP's exact KKT points, as a fraction of the largest input bound
#: (HALE: 1.7e-4 rad = 0.01 deg against limits of 10 deg and 1.2 deg per step): Clarabel at its default tolerances
#: (an interior point stopped at a relative gap of 1e-8: measured 4e-5 rad off on the HALE QPs, 5e-4 on the random
#: plant's) and OSQP at eps 1e-6 (ADMM, first-order accuracy: measured 5e-6 rad on the HALE QPs, up to 1.5e-3 on the
#: random plant's, whose linear terms are larger relative to the bounds)
TOLERANCE = {"hale": 1e-3, "random": 5e-3}
CVXPY_OPTIONS = {"CLARABEL": {}, "OSQP": {"warm_start": True, "eps_abs": 1e-6, "eps_rel": 1e-6, "polish": False}}


def random_stable_plant(rng, n=40, m=3, nw=2, p=6, dt=0.02):
    """Real block-diagonal modes with |lambda| in [0.80, 0.995], rotated by a random orthogonal matrix."""
    blocks = []
    for _ in range(n // 2):
        r, th = rng.uniform(0.80, 0.995), rng.uniform(0.02, 1.0)
        blocks.append(r * np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]]))
    T, _ = np.linalg.qr(rng.standard_normal((n, n)))
    A = T @ np.block([[blocks[i] if i == j else np.zeros((2, 2)) for j in range(n // 2)]
                      for i in range(n // 2)]) @ T.T
    B = rng.standard_normal((n, m + nw)) * 0.1
    C = rng.standard_normal((p, n))
    return mpc_model(ct.ss(A, B, C, np.zeros((p, m + nw)), dt), m)


def cvxpy_formulation(ctrl):
    """The same condensed QP in cvxpy with DPP parameters for the measured state, error and previous input."""
    m, n, Nu = ctrl.model.n_controls, ctrl.model.n_states, ctrl.Nu
    U = cp.Variable(Nu * m)
    x, e, up = cp.Parameter(n), cp.Parameter(n), cp.Parameter(m)
    q = ctrl._Kx @ x + ctrl._Ke @ e + ctrl._Kb @ up
    shift = np.vstack([np.eye(m), np.zeros(((Nu - 1) * m, m))])
    rate = (np.eye(Nu * m) - np.eye(Nu * m, k=-m)) @ U
    cons = [U >= np.tile(ctrl.u_min, Nu), U <= np.tile(ctrl.u_max, Nu)]
    if np.isfinite(ctrl.du_max).all():
        cons += [rate >= np.tile(ctrl.du_min, Nu) + shift @ up, rate <= np.tile(ctrl.du_max, Nu) + shift @ up]
    prob = cp.Problem(cp.Minimize(0.5 * cp.quad_form(U, cp.psd_wrap(ctrl.P)) + q @ U), cons)
    assert prob.is_dpp()
    return prob, U, x, e, up


def stats_ms(a):
    a = np.asarray(a) * 1e3
    return np.median(a), np.percentile(a, 95)


def timed_closed_loop(ctrl, run):
    """Run ``run()`` (a closed loop calling ctrl.step) with every step's wall and thread-CPU time and QP data
    (x, e, u_{k-1}, U) recorded; returns (result, wall, cpu, log)."""
    log, inner = [], ctrl.step

    def timed_step(x, **kw):
        up = ctrl.u_prev.copy()
        t0, c0 = time.perf_counter(), time.thread_time()
        s = inner(x, **kw)
        c1, t1 = time.thread_time(), time.perf_counter()
        log.append((t1 - t0, c1 - c0, x.copy(), s.e.copy(), up, s.U.copy()))
        return s

    ctrl.step = timed_step  # instance attribute: wraps this controller only
    try:
        res = run()
    finally:
        del ctrl.step
    return res, np.array([r[0] for r in log]), np.array([r[1] for r in log]), log


def cvxpy_times(ctrl, log, picks):
    """cvxpy DPP solves of the recorded QPs ``picks``: {solver: (wall, cpu, max |U - U_daqp|)}, first solve dropped."""
    prob, U, x, e, upar = cvxpy_formulation(ctrl)
    out = {}
    for solver, opts in CVXPY_OPTIONS.items():
        wall, cpu, diff = [], [], 0.0
        for k in picks:
            _, _, xk, ek, upk, Uk = log[k]
            t0, c0 = time.perf_counter(), time.thread_time()
            x.value, e.value, upar.value = xk, ek, upk
            prob.solve(solver=solver, **opts)
            cpu.append(time.thread_time() - c0)
            wall.append(time.perf_counter() - t0)
            if prob.status != cp.OPTIMAL:
                raise RuntimeError(f"cvxpy/{solver} status {prob.status} at step {k}")
            diff = max(diff, float(np.abs(U.value - Uk).max()))
        out[solver] = (np.array(wall[1:]), np.array(cpu[1:]), diff)  # the first solve compiles the problem
    return out


def numpy_path(ctrl, pe_decay):
    """The same controller on the numpy path (compiled=False)."""
    return MpcController(ctrl.model, ctrl.Np, ctrl.Nu, ctrl.Q, ctrl.R, Qf=ctrl.Qf, terminal=ctrl.terminal, S=ctrl.S,
                         u_min=ctrl.u_min, u_max=ctrl.u_max, du_min=ctrl.du_min, du_max=ctrl.du_max, L=ctrl.L,
                         pe_decay=pe_decay, solver=ctrl.solver, compiled=False)


def loop_time(run, repeats=3):
    """(thread CPU, wall) seconds of the fastest of `repeats` calls of run()."""
    best = (np.inf, np.inf)
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.thread_time()
        run()
        best = min(best, (time.thread_time() - c0, time.perf_counter() - t0))
    return best


def hale_case(steps, cvxpy_steps):
    """Notebook 03's HALE "MPC with PE" in Dryden turbulence; returns the printed lines and the headline ratio."""
    from aselib.aircraft.hale import gust_alleviation as gla
    from aselib.aircraft.hale.model import make_hale_aircraft
    from aselib.dynamics.gusts import dryden_time_series

    design = gla.load_gla_design(ROOT / "data" / "03_mpc_gla_design.yaml")
    setup = gla.build_setup_from_design(design, make_hale_aircraft(n_modes=design.plant_modes),
                                        make_hale_aircraft(n_modes=design.model_modes))
    n = min(steps, int(round(design.dryden_duration / setup.dt)))
    gust = dryden_time_series(design.dryden_duration, setup.dt, design.speed, design.gust_amplitude,
                              design.dryden_scale_length, 0).w[:n]
    runs, names = {}, {"daqp": "daqp compiled", "daqp-numpy": "daqp numpy path", "osqp": "osqp"}
    for solver in names:
        ctrl = gla.design_controllers(setup, design, solver=solver.split("-")[0])["mpc_pe"]
        if solver == "daqp-numpy":
            ctrl = numpy_path(ctrl, design.pe_decay)
        assert ctrl.compiled == (solver == "daqp"), ctrl.compiled_reason
        runs[solver] = (ctrl, *timed_closed_loop(ctrl, lambda c=ctrl: gla.run_gla(setup, c, gust)))
    ctrl, res, _, _, log = runs["daqp"]
    for field in ("u", "y", "x", "iterations"):
        assert np.array_equal(getattr(res, field), getattr(runs["daqp-numpy"][1], field)), field
    bound = np.r_[ctrl.u_max, ctrl.du_max]
    # the recorded QPs with most active bounds first (the hard ones), then evenly spread ones
    active = np.array([np.count_nonzero(np.abs(r[5]).reshape(-1, 2) >= ctrl.u_max - 1e-9) for r in log])
    hard = np.argsort(-active, kind="stable")[:cvxpy_steps // 2]
    picks = np.unique(np.r_[hard, np.linspace(0, n - 1, cvxpy_steps - len(hard)).astype(int)])
    picks = np.r_[picks[:1], picks]  # the first (compiling) solve is dropped
    cv = cvxpy_times(ctrl, log, picks)
    tol = TOLERANCE["hale"] * np.abs(ctrl.u_max).max()
    lines = [f"HALE MPC with PE (notebook 03): {ctrl.Nu * 2} variables, {ctrl.constraint_matrix.shape[0]} constraint "
             f"rows, {n} steps of Dryden turbulence (seed 0); a surface at its position bound somewhere on the horizon "
             f"in {100 * np.mean(active > 0):.0f} % of steps; limits {np.round(bound, 4)} rad",
             "times per closed-loop step in ms as median / p95, thread CPU time [wall time]"]
    base = {}
    for solver, label in names.items():
        c, r, wall, cpu, _ = runs[solver]
        (cm, c95), (wm, w95) = stats_ms(cpu), stats_ms(wall)
        base[solver] = cm
        lines.append(f"  {label:15s} MpcController.step: {cm:8.4f} / {c95:8.4f}  [{wm:8.4f} / {w95:8.4f}]  "
                     f"iterations median {np.median(r.iterations):.0f}, max {r.iterations.max()}")
    lines.append(f"  daqp compiled = numpy path bit for bit over the closed loop (asserted); the compiled step "
                 f"{base['daqp-numpy'] / base['daqp']:.1f}x faster")
    dU = np.abs(runs["osqp"][1].u - res.u).max()
    lines.append(f"  max |u_osqp - u_daqp| over the closed loop: {dU:.1e} rad (daqp: exact KKT)")
    loops = {solver: loop_time(lambda c=runs[solver][0]: gla.run_gla(setup, c, gust)) for solver in names}
    lines.append("  whole closed loop (run_gla, plant update and bookkeeping included) per step, ms, thread CPU "
                 "[wall]: " + ", ".join(f"{names[s]} {1e3 * c / n:.4f} [{1e3 * w / n:.4f}]"
                                        for s, (c, w) in loops.items()))
    for solver, (wall, cpu, diff) in cv.items():
        (cm, c95), (wm, w95) = stats_ms(cpu), stats_ms(wall)
        lines.append(f"  cvxpy {solver:8s} DPP : {cm:8.4f} / {c95:8.4f}  [{wm:8.4f} / {w95:8.4f}]  ({len(cpu)} QPs, "
                     f"max |U - U_daqp| {diff:.1e} rad, asserted <= {tol:.1e}) -> "
                     f"{cm / base['daqp']:.0f}x the compiled daqp step, {cm / base['daqp-numpy']:.0f}x its numpy "
                     f"path, {cm / base['osqp']:.1f}x the osqp step")
        assert diff <= tol, f"cvxpy/{solver} disagrees with DAQP by {diff:.2e} rad"
    fastest = min(np.median(cpu) for _, cpu, _ in cv.values())
    return lines, fastest / np.median(runs["daqp"][3])


def random_case(Nu, rate_bounds, steps, cvxpy_steps, amplitude, rng_seed=0):
    rng = np.random.default_rng(rng_seed)
    model = random_stable_plant(rng)
    b, a = ss.butter(2, 0.05)
    w = ss.lfilter(b, a, rng.standard_normal((steps, 2)) * amplitude, axis=0)
    rate = {"du_min": -0.2, "du_max": 0.2} if rate_bounds else {}
    out = {}
    for solver in ("osqp", "daqp", "daqp-numpy", "dense"):
        ctrl = MpcController(model, 30, Nu, np.eye(6), 0.01 * np.eye(3), S=0.1 * np.eye(3), u_min=-1.0,
                             u_max=1.0, L=np.eye(40), solver=solver.split("-")[0], compiled=solver == "daqp", **rate)
        out[solver] = (ctrl, *timed_closed_loop(
            ctrl, lambda c=ctrl: simulate_closed_loop(model.sys, c, np.zeros(model.n_states), w, len(w))))
    ctrl, res, _, _, log = out["daqp"]  # exact solutions: the reference for the accuracy columns
    assert ctrl.compiled and np.array_equal(res.u, out["daqp-numpy"][1].u)  # compiled = numpy path, bit for bit
    picks = np.linspace(0, steps - 1, cvxpy_steps).astype(int)
    cv = cvxpy_times(ctrl, log, np.r_[picks[:1], picks])
    n_active = np.array([np.count_nonzero(np.abs(r[5]) > 1 - 1e-7) for r in log])
    tol = TOLERANCE["random"] * np.abs(ctrl.u_max).max()
    print(f"\nrandom plant, Nu = {Nu}, {'input and rate' if rate_bounds else 'input (box) only'} bounds: {Nu * 3} "
          f"variables, {ctrl.constraint_matrix.shape[0]} constraint rows, {steps} steps; input bound active "
          f"somewhere on the horizon in {100 * np.mean(n_active > 0):.0f} % of steps")
    base = {}
    for solver in ("osqp", "daqp", "daqp-numpy", "dense"):
        c, r, wall, cpu, _ = out[solver]
        (cm, c95), (wm, w95) = stats_ms(cpu), stats_ms(wall)
        base[solver] = cm
        extra = f", OSQP fallbacks {c._qp.fallbacks}" if solver == "dense" else ""
        print(f"  {solver:10s} step : {cm:7.3f} / {c95:7.3f}  [{wm:7.3f} / {w95:7.3f}]  iterations median "
              f"{np.median(r.iterations):.0f}, max {r.iterations.max()}{extra}")
    for solver, (wall, cpu, diff) in cv.items():
        (cm, c95), (wm, w95) = stats_ms(cpu), stats_ms(wall)
        print(f"  cvxpy {solver:8s} DPP: {cm:7.3f} / {c95:7.3f}  [{wm:7.3f} / {w95:7.3f}]  (max |U - U_daqp| "
              f"{diff:.1e}, asserted <= {tol:.1e}) -> {cm / base['daqp']:.0f}x daqp, "
              f"{cm / base['daqp-numpy']:.0f}x daqp-numpy, "
              f"{cm / base['osqp']:.1f}x osqp, {cm / base['dense']:.1f}x dense")
        assert diff <= tol, f"cvxpy/{solver} disagrees with DAQP by {diff:.2e}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="HALE case only, 600 steps, 40 cvxpy QPs (< 30 s)")
    parser.add_argument("--steps", type=int, default=1500, help="closed-loop steps (HALE: at most 1500)")
    parser.add_argument("--cvxpy-steps", type=int, default=120)
    parser.add_argument("--amplitude", type=float, default=3.0, help="random plant's disturbance scale")
    args = parser.parse_args()
    steps, cvxpy_steps = (600, 40) if args.quick else (args.steps, args.cvxpy_steps)
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    lines, ratio = hale_case(steps, cvxpy_steps)
    print("\n".join(lines))
    print(f"load average {os.getloadavg()[0]:.1f} after the HALE case")
    if not args.quick:
        for Nu, rate_bounds in ((30, True), (30, False), (10, True)):
            random_case(Nu, rate_bounds, min(args.steps, 1000), min(args.cvxpy_steps, 60), args.amplitude)
    print(f"HALE MPC step: {ratio:.0f}x faster than cvxpy DPP (median thread CPU time, faster cvxpy backend)")


if __name__ == "__main__":
    main()
