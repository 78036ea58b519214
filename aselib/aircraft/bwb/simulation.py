"""Nonlinear time simulation of the free-flying flexible aircraft (aselib.aircraft.bwb.flight), gust and LQR in the loop.

Thesis (Chiego) ch. 3: the nonlinear responses to 1-cos and Dryden gusts, open and closed loop, about level-flight
trims. The model is the evaluate of a flexible_flight.FlexibleAircraftBase (the symmetric half model or the
whole aircraft of flexible_flight6dof: strain-based beam + rigid body + strips with Peters inflow), integrated on
a fixed grid by the ROS2 W-method of aselib.dynamics.stiff_integration; its matrix is the closed-loop linearisation about
trim, recomputed at the current state after large motion.
Several cases (speeds, open/closed loop, gusts) run in lockstep as one batch: the model evaluates a batch at little
more than the cost of one state. The model and its Jacobians are evaluated by the compiled kernel of
aselib.aircraft.bwb.compiled (same equations as the model's numpy evaluate, which stays selectable as the
reference with residual="numpy"; the two agree to round-off, tests/aircraft/bwb/test_compiled.py), and with the
compiled residual the steps themselves are taken in a compiled loop (CompiledResidual.run_steps, the same
operations as the Python loop here, which stays for the numpy residual and as its reference).

Controller: the command u_cmd = u_trim - K (x - x_trim), clipped to +-control_limit about trim, drives each control
surface (its travel limited to the same +-control_limit) through a first-order servo,
delta' = (u_cmd - delta) / actuator_time (thrust held at trim). The thesis models no actuator; without one the
LQR loop has a closed-loop eigenvalue near 3e5 rad/s (the gain acting instantly) and a clipped surface makes it a
bang-bang loop that no fixed-step integrator follows reliably. A 20 ms servo leaves the linear closed-loop
stability unchanged (notebook 09 tables it).

Gusts are given per strip on the time grid, frozen along the trim flight path (as in flexible_flight's
discrete_gust_inputs / dryden_gust_inputs).

Divergence: a case whose state becomes non-finite, whose pitch deviation exceeds max_pitch, or whose largest
strain deviation exceeds max_strain stops there; the simulation raises SimulationDiverged naming the case, the time
and the reason (on_divergence="raise"), or returns the response cut at that time with the reason recorded
(on_divergence="stop").
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from aselib.dynamics.divergence import SimulationDiverged
from aselib.aircraft.bwb.compiled import RESIDUALS, CompiledResidual
from aselib.aircraft.bwb.flight import FlexibleAircraftBase, LinearModel, StrainLQR, closed_loop_matrix, servo_loop_matrix
from aselib.dynamics.stiff_integration import ros2_step, step_inverse


@dataclass
class GustCase:
    """One simulation: the linear model about its trim (for W and the trim), an optional LQR, per-strip gusts
    (n_t, ns) and rates on the grid, and an optional initial deviation from trim dx0 (nx,).

    Attributes
    ----------
    lin : aselib.aircraft.bwb.flight.LinearModel
        The linearisation about the case's trim: its trim is the initial state and the reference of the
        controller, its matrices the first iteration matrix of the integrator.
    lqr : aselib.aircraft.bwb.flight.StrainLQR or None
        The state-feedback gain closing the loop; None for the open loop.
    wg : numpy.ndarray or None
        Gust velocity per strip on the time grid, shape (n_t, ns), m/s; None for no gust.
    wgd : numpy.ndarray or None
        Its time derivative, shape (n_t, ns), m/s^2; None for zero.
    dx0 : numpy.ndarray or None
        Initial deviation from trim, shape (nx,), in the model's state units; None for none.
    name : str
        Label used in messages and results.
    """

    lin: LinearModel
    lqr: StrainLQR | None = None
    wg: np.ndarray | None = None
    wgd: np.ndarray | None = None
    dx0: np.ndarray | None = None
    name: str = ""


@dataclass
class NonlinearResponse:
    """Deviations from trim, in the convention of flexible_flight.LinearResponse (y: plunge, pitch, tip
    displacement in B, wing-root flat bending moment; control: deviation of the surfaces, rad).

    Attributes
    ----------
    t : numpy.ndarray, shape (n_t,)
        Times, s (for a stopped run: up to the last step before the divergence was detected).
    x : numpy.ndarray, shape (n_t, nx)
        Full states of the aircraft model (not deviations).
    y : dict of str to numpy.ndarray
        Deviations from trim: "plunge" (m), "pitch" (rad), "tip_displacement" (m, in the body frame B),
        "root_moment" (wing-root flat bending moment, N m).
    control : numpy.ndarray, shape (n_t, n_controls)
        Surface deflections (the servo states) about trim, rad.
    saturated_fraction : float
        Share of the time steps with a control command at its limit.
    max_local_error : float
        Largest ROS2 local error indicator over the run (inf-norm, state units).
    jacobian_refreshes : int
        Times the integrator's matrix was recomputed.
    diverged : str or None
        Why and when the run stopped early (``on_divergence="stop"``); None for a complete run.
    name : str
        The case's name.
    info : dict
        Further counters: ``"evaluations"``, the model evaluations made for this case.
    """

    t: np.ndarray
    x: np.ndarray                # (n_t, nx) full states of the aircraft model (not deviations)
    y: dict
    control: np.ndarray          # (n_t, n_controls) surface deflection (servo state) about trim, rad
    saturated_fraction: float    # share of time steps with a control command at its limit
    max_local_error: float       # largest ROS2 local error indicator over the run (inf-norm, state units)
    jacobian_refreshes: int
    diverged: str | None = None  # reason, when the run stopped early (on_divergence="stop")
    name: str = ""
    info: dict = field(default_factory=dict)


def _outputs(model: FlexibleAircraftBase, X, trim):
    eps = model.full_strains(X[:, model.index["q"]])
    tip = model.beam.kinematics(eps, stations=[model.tip_station]).H[:, 0, 2, 3]
    return {"plunge": model.altitude_of(X) - model.altitude_of(trim.x)[0],
            "pitch": model.pitch(X) - trim.theta,
            "tip_displacement": tip - model.tip_height(trim.eps),
            "root_moment": model.root_EI * (eps[:, model.root_moment_strain] - trim.eps[model.root_moment_strain])}


def simulate(model: FlexibleAircraftBase, cases, t, control_limit: float = np.radians(30.0),
             actuator_time: float = 0.02, max_pitch: float = np.radians(120.0), max_strain: float = 2.0,
             refresh_pitch: float = np.radians(10.0), refresh_strain: float = 0.05,
             refresh_strain_closed_loop: float = 0.05, on_divergence: str = "raise",
             progress=None, residual: str = "compiled", step_loop: str = "compiled") -> list[NonlinearResponse]:
    """Simulate the GustCase list on the uniform grid t (s) in one batch; returns one NonlinearResponse per case.

    Integration: the ROS2 W-method (stiff_integration.ros2_step), two evaluations per step and no iteration, on the
    aircraft states plus one servo state per control surface. Its matrix starts as the closed-loop linearisation
    (flexible_flight.closed_loop_matrix with the servo) and is recomputed (complex-step Jacobian) at the current
    state whenever the pitch has moved more than refresh_pitch (rad) or a strain more than refresh_strain (1/m;
    refresh_strain_closed_loop for a case with an LQR) from where it was taken. ROS2 is second order for any
    matrix only in the non-stiff limit: here a matrix far from the current Jacobian can lose stability without
    warning (seen in post-flutter oscillations with the trim matrix kept throughout) and, with the controller in
    the loop, a stale matrix makes the error first order in h (the root moment 0.6 s into the thesis's gust at
    110 m/s: -274, -136, -69, -38 N m for h = 10, 5, 2.5, 1.25 ms with the trim matrix, against -6.9 and -8.9 N m
    with the matrix recomputed at every step). refresh_strain_closed_loop = 0.005 brings the closed loop within a
    few per cent of the latter (tests) but recomputes the matrix every few steps in turbulence (2266 times in a
    10 s Dryden run); the default 0.05 is the affordable compromise, and notebook 09 measures its error by a
    half-step rerun. A recomputed matrix drops the gain rows of clipped commands.

    Parameters
    ----------
    model : aselib.aircraft.bwb.flight.FlexibleAircraftBase
        The nonlinear aircraft model (half or whole aircraft).
    cases : list of GustCase
        The cases, run in one batch; their linear models must have the model's number of states.
    t : array_like
        Uniform increasing time grid, s (at least two times); the step is its spacing.
    control_limit : float, optional
        Clip of the command and travel of each surface about trim, rad; positive. Default 30 degrees.
    actuator_time : float, optional
        Time constant of the first-order servo, s; positive. Default 0.02.
    max_pitch : float, optional
        Pitch deviation from trim beyond which a case diverges, rad. Default 120 degrees.
    max_strain : float, optional
        Strain deviation from trim beyond which a case diverges, 1/m. Default 2.
    refresh_pitch : float, optional
        Pitch motion since the last matrix after which it is recomputed, rad. Default 10 degrees.
    refresh_strain : float, optional
        Strain change since the last matrix after which it is recomputed (open loop), 1/m. Default 0.05.
    refresh_strain_closed_loop : float, optional
        The same for a case with an LQR, 1/m. Default 0.05.
    on_divergence : {"raise", "stop"}, optional
        Raise on the first diverged case, or return every response with the diverged ones cut. Default
        ``"raise"``.
    progress : callable, optional
        ``progress(k, n_steps)``, called every 10 % of the run.
    residual : {"compiled", "numpy"}, optional
        How the model and its Jacobians are evaluated: by the compiled kernel
        (aselib.aircraft.bwb.compiled.CompiledResidual, the default) or by the model's numpy ``evaluate`` and
        ``jacobians``, the reference (the same equations; the two agree to round-off). Default ``"compiled"``.
    step_loop : {"compiled", "python"}, optional
        With the compiled residual, take the steps in the compiled loop (CompiledResidual.run_steps: the same
        operations as the Python loop, which remains for the numpy residual, for models whose attitude the compiled
        loop does not carry, and as its reference with "python"). Default ``"compiled"``.

    Returns
    -------
    list of NonlinearResponse
        One per case, in the order of `cases`.

    Raises
    ------
    ValueError
        For an unknown `on_divergence`, `residual` or `step_loop`, a non-positive control limit or actuator time, no cases, a
        time grid that is not uniform and increasing with at least two times, a linear model of the wrong size, or
        a gust array of the wrong shape.
    aselib.dynamics.divergence.SimulationDiverged
        With ``on_divergence="raise"``, for the first diverged case (in the order of `cases`), carrying the
        divergence time, the reason and the partial response.
    """
    if on_divergence not in ("raise", "stop"):
        raise ValueError(f"on_divergence must be 'raise' or 'stop', got {on_divergence!r}")
    if residual not in RESIDUALS:
        raise ValueError(f"residual must be one of {RESIDUALS}, got {residual!r}")
    if step_loop not in ("compiled", "python"):
        raise ValueError(f"step_loop must be 'compiled' or 'python', got {step_loop!r}")
    evaluator = CompiledResidual(model) if residual == "compiled" else model
    for nm, v in (("control_limit", control_limit), ("actuator_time", actuator_time)):
        if not (np.isfinite(v) and v > 0):
            raise ValueError(f"{nm} must be positive, got {v}")
    cases = list(cases)
    if not cases:
        raise ValueError("no cases to simulate")
    t = np.asarray(t, float)
    if t.ndim != 1 or len(t) < 2:
        raise ValueError("t must be a grid of at least two times")
    h = t[1] - t[0]
    if h <= 0 or not np.allclose(np.diff(t), h, rtol=1e-9, atol=1e-12):
        raise ValueError("t must be a uniform increasing grid")
    nt, nx, ns, nc = len(t), model.nx, model.ns, model.nc
    na = nx + nc                                         # aircraft states, then the servo deflections about trim
    B = len(cases)
    WG, WGD = np.zeros((B, nt, ns)), np.zeros((B, nt, ns))
    X0, XT, UT, K = np.zeros((B, na)), np.zeros((B, nx)), np.zeros((B, model.nu)), np.zeros((B, nc, nx))
    inverses = np.zeros((B, na, na))
    ref_state = np.zeros((B, na))                        # where each iteration matrix was taken
    for i, c in enumerate(cases):
        label = c.name or f"case {i}"
        if c.lin.A.shape != (nx, nx):
            raise ValueError(f"{label}: linear model has {c.lin.A.shape[0]} states, the aircraft model {nx}")
        for nm, arr, dst in (("wg", c.wg, WG), ("wgd", c.wgd, WGD)):
            if arr is not None:
                arr = np.asarray(arr, float)
                if arr.shape != (nt, ns):
                    raise ValueError(f"{label}: {nm} must have shape {(nt, ns)} (time grid x strips), got {arr.shape}")
                dst[i] = arr
        XT[i], UT[i] = c.lin.trim.x, c.lin.trim.u
        X0[i, :nx] = XT[i] + (0.0 if c.dx0 is None else np.asarray(c.dx0, float))
        if c.lqr is not None:
            K[i] = c.lqr.K
        inverses[i] = step_inverse(closed_loop_matrix(c.lin, c.lqr, actuator_time), h)
        ref_state[i, :nx] = XT[i]
    ix = model.index
    alive = np.ones(B, bool)
    stop_at = np.full(B, nt - 1)
    reasons: list[str | None] = [None] * B
    whys: list[str | None] = [None] * B                  # the short reason alone (it may hold parentheses)
    refreshes, evaluations = np.zeros(B, int), np.zeros(B, int)
    max_err = np.zeros(B)
    sat_steps = np.zeros(B, int)

    def command(Xa, rows):
        du = -(K[rows] @ (Xa[:, :nx] - XT[rows])[..., None])[..., 0]
        return np.clip(du, -control_limit, control_limit), np.abs(du) > control_limit

    def rhs(k, Xa, rows):
        U = UT[rows].copy()
        U[:, :nc] += Xa[:, nx:]
        evaluations[rows] += 1
        xdot = evaluator.evaluate(Xa[:, :nx], U, WG[rows, k], WGD[rows, k])[0]
        cmd, _ = command(Xa, rows)
        return np.concatenate([xdot, (cmd - Xa[:, nx:]) / actuator_time], axis=1)

    def refresh(i, xa):
        U = UT[i].copy()
        U[:nc] += xa[nx:]
        A, Bm, _, _ = evaluator.jacobians(xa[:nx], U, gust=False)
        _, clipped = command(xa[None], [i])
        Ki = np.where(clipped[0][:, None], 0.0, K[i])     # a clipped command does not respond
        inverses[i] = step_inverse(servo_loop_matrix(A, Bm[:, :nc], Ki, actuator_time), h)
        ref_state[i] = xa
        refreshes[i] += 1

    def stop(i, k, why):
        alive[i] = False
        stop_at[i] = k
        whys[i] = why
        reasons[i] = f"{cases[i].name or f'case {i}'}: diverged at t = {t[k + 1]:.3f} s ({why})"

    def _python_loop():
        """simulate's step loop in Python (any model, either residual)."""
        for k in range(nt - 1):
            rows = np.nonzero(alive)[0]
            if len(rows) == 0:
                break
            _, clipped = command(X[rows], rows)
            sat_steps[rows] += np.any(clipped, axis=1)
            pitch_now, pitch_ref = model.pitch(X[rows, :nx]), model.pitch(ref_state[rows, :nx])
            for j, i in enumerate(rows):                     # recompute the matrix where the aircraft has moved far
                limit = refresh_strain_closed_loop if np.any(K[i]) else refresh_strain
                if (abs(pitch_now[j] - pitch_ref[j]) > refresh_pitch
                        or np.max(np.abs(X[i, ix["q"]] - ref_state[i, ix["q"]])) > limit):
                    refresh(i, X[i])
            Xn, err = ros2_step(lambda n, Xb: rhs(n, Xb, rows), k, X[rows], h, inverses[rows])
            # the surface's travel stops: the linearly implicit step can carry a deflection past the limit when the
            # command clips between its stages
            Xn[:, nx:] = np.clip(Xn[:, nx:], -control_limit, control_limit)
            max_err[rows] = np.maximum(max_err[rows], np.max(np.abs(err), axis=1))
            finite = np.all(np.isfinite(Xn), axis=1)
            pitch_dev = model.pitch(np.where(finite[:, None], Xn[:, :nx], XT[rows])) - model.pitch(XT[rows])
            for j, i in enumerate(rows):
                x = Xn[j]
                if not finite[j]:
                    stop(i, k, "state not finite")
                elif abs(pitch_dev[j]) > max_pitch:
                    stop(i, k, f"pitch deviation beyond {np.degrees(max_pitch):.0f} deg")
                elif np.max(np.abs(x[ix["q"]] - XT[i, ix["q"]])) > max_strain:
                    worst = int(np.argmax(np.abs(x[ix["q"]] - XT[i, ix["q"]])))
                    stop(i, k, f"strain deviation beyond {max_strain:g} 1/m (free strain {worst})")
                else:
                    X[i] = x
                    Xs[i, k + 1] = x
            if progress is not None and (k + 1) % report == 0:
                progress(k + 1, nt - 1)

    Xs = np.zeros((B, nt, na))
    Xs[:, 0] = X0
    X = X0.copy()
    report = max(1, (nt - 1) // 10)
    if step_loop == "compiled" and residual == "compiled" and evaluator.has_step_loop:
        # the same loop compiled (CompiledResidual.run_steps), back here for refreshes, divergences and progress
        strain_limit = np.array([refresh_strain_closed_loop if np.any(K[i]) else refresh_strain for i in range(B)])
        stale, failed, worst = np.zeros(B, bool), np.zeros(B, np.int64), np.zeros(B, np.int64)
        k, check = 0, True
        while k < nt - 1:
            rows = np.nonzero(alive)[0]
            if len(rows) == 0:
                break
            k_end = min(nt - 1, (k // report + 1) * report) if progress is not None else nt - 1
            k_new = evaluator.run_steps(k, k_end, check, rows, X, Xs, inverses, ref_state, strain_limit, WG, WGD,
                                        UT, K, XT, h, control_limit, actuator_time, refresh_pitch, max_pitch,
                                        max_strain, sat_steps, max_err, evaluations, stale, failed, worst)
            check = not np.any(stale)
            for i in np.nonzero(stale)[0]:
                refresh(i, X[i])
            stale[:] = False
            for i in np.nonzero(failed)[0]:
                stop(i, k_new - 1, ("state not finite", f"pitch deviation beyond {np.degrees(max_pitch):.0f} deg",
                                    f"strain deviation beyond {max_strain:g} 1/m (free strain {worst[i]})")[
                                        failed[i] - 1])
            failed[:] = 0
            if progress is not None and k_new > k and k_new % report == 0:
                progress(k_new, nt - 1)
            k = k_new
    else:
        _python_loop()
    results = []
    for i, c in enumerate(cases):
        n = stop_at[i] + 1
        Xi = Xs[i, :n, :nx]
        r = NonlinearResponse(t[:n], Xi, _outputs(model, Xi, c.lin.trim), Xs[i, :n, nx:],
                              float(sat_steps[i] / max(1, n - 1)), float(max_err[i]), int(refreshes[i]),
                              reasons[i], c.name, {"evaluations": int(evaluations[i])})
        if reasons[i] and on_divergence == "raise":
            raise SimulationDiverged(reasons[i], float(t[n]), whys[i], r)
        results.append(r)
    return results


@dataclass
class TwinGap:
    """How a nonlinear run and its round-off twin (the same case started a round-off step away) differ.

    Attributes
    ----------
    name : str
        The case's name.
    parting_time : float or None
        First time the root moments differ by 1 % of the run's peak, s; None if they never do.
    largest_gap : float
        Largest |run - twin| over the run, relative to the run's peak, over pitch, root moment and the first
        control surface.
    peak_gaps : dict of str to float
        Output -> |peak(twin) / peak(run) - 1| for "root_moment" and "tip_displacement".
    saturated : tuple of float
        (run, twin) share of the steps with a clipped command.
    twin : NonlinearResponse
        The twin's response.
    """

    name: str
    parting_time: float | None   # s, first time the root moments differ by 1 % of the run's peak (None: never)
    largest_gap: float           # largest |run - twin| over the run, relative to the run's peak, over pitch,
    #                              root moment and the first control surface
    peak_gaps: dict              # output -> |peak(twin) / peak(run) - 1| for root moment and tip displacement
    saturated: tuple             # (run, twin) share of steps with a clipped command
    twin: NonlinearResponse


def twin_case(model, case: GustCase, strain_rate: float = 1e-12) -> GustCase:
    """The round-off twin of a case: the same case with every initial strain rate moved by `strain_rate`
    (1/(m s), far below anything physical), named "<name> twin" (as :func:`round_off_twins` makes it).

    Parameters
    ----------
    model : aselib.aircraft.bwb.flight.FlexibleAircraftBase
        The model (its state layout).
    case : aselib.aircraft.bwb.simulation.GustCase
        The case.
    strain_rate : float, optional
        The nudge, 1/(m s); positive and finite. Default 1e-12.

    Returns
    -------
    aselib.aircraft.bwb.simulation.GustCase
        The twin (the same linear model, gain and gusts).

    Raises
    ------
    ValueError
        For a strain rate not positive and finite.
    """
    if not (np.isfinite(strain_rate) and strain_rate > 0):
        raise ValueError(f"strain_rate must be positive, got {strain_rate}")
    nudge = np.zeros(model.nx)
    nudge[model.index["qd"]] = strain_rate
    return GustCase(case.lin, case.lqr, case.wg, case.wgd, dx0=(0.0 if case.dx0 is None else case.dx0) + nudge,
                    name=f"{case.name} twin")


def twin_gap(model, run, twin) -> TwinGap:
    """How far a run and the run of its round-off twin (:func:`twin_case`) differ: the measure of
    :func:`round_off_twins`, for twins simulated with the runs (e.g. in one
    :func:`aselib.aircraft.bwb.thesis_cases.simulate_parallel`).

    Parameters
    ----------
    model : aselib.aircraft.bwb.flight.FlexibleAircraftBase
        The model of the runs (its number of control surfaces).
    run, twin : aselib.aircraft.bwb.simulation.NonlinearResponse
        The run and its twin's run, with the same options.

    Returns
    -------
    aselib.aircraft.bwb.simulation.TwinGap
        Parting time (root moments 1 % of the run's peak apart), largest gap over pitch, root moment and the first
        surface relative to the run's peak, the peaks' relative differences, the clipped shares; over the shorter
        of run and twin.
    """
    n = min(len(run.t), len(twin.t))

    def rel(a, b):
        return np.abs(a[:n] - b[:n]) / np.max(np.abs(a[:n]))

    moment = rel(run.y["root_moment"], twin.y["root_moment"])
    largest = max(float(np.max(rel(run.y["pitch"], twin.y["pitch"]))), float(np.max(moment)),
                  float(np.max(rel(run.control[:, 0], twin.control[:, 0]))) if model.nc else 0.0)
    over = np.nonzero(moment > 0.01)[0]
    peaks = {k: abs(float(np.max(np.abs(twin.y[k]))) / float(np.max(np.abs(run.y[k]))) - 1)
             for k in ("root_moment", "tip_displacement")}
    return TwinGap(run.name, float(run.t[over[0]]) if len(over) else None, largest, peaks,
                   (run.saturated_fraction, twin.saturated_fraction), twin)


def round_off_twins(model: FlexibleAircraftBase, cases, runs, t, strain_rate: float = 1e-12,
                    **simulate_options) -> list[TwinGap]:
    """Rerun each case with every initial strain rate moved by `strain_rate` (1/(m s), far below anything
    physical) and measure how far the twin strays from its run (`runs`, from `simulate` with the same options):
    where they part, the run past that time is one of a family that round-off picks from.

    Parameters
    ----------
    model : aselib.aircraft.bwb.flight.FlexibleAircraftBase
        The model the runs were made with.
    cases : list of GustCase
        The cases of the runs.
    runs : list of NonlinearResponse
        Their responses from :func:`simulate`, one per case.
    t : array_like
        The time grid of the runs, s.
    strain_rate : float, optional
        The nudge added to every initial strain rate, 1/(m s); positive. Default 1e-12.
    **simulate_options
        Passed to :func:`simulate` (use those of the runs).

    Returns
    -------
    list of TwinGap
        One per case. The comparison covers the shorter of run and twin.

    Raises
    ------
    ValueError
        For different numbers of cases and runs, or a strain rate not positive and finite (and from
        :func:`simulate`).
    """
    cases, runs = list(cases), list(runs)
    if len(cases) != len(runs):
        raise ValueError(f"{len(cases)} cases but {len(runs)} runs")
    if not (np.isfinite(strain_rate) and strain_rate > 0):
        raise ValueError(f"strain_rate must be positive, got {strain_rate}")
    twins = simulate(model, [twin_case(model, c, strain_rate) for c in cases], t, **simulate_options)
    return [twin_gap(model, run, twin) for run, twin in zip(runs, twins)]
