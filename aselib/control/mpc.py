"""Linear model-predictive control with prediction-error correction (talk, slides 40-51), for any linear plant.

Conventions (the slides are garbled by text extraction; how they were read is stated here):

* Model: a discrete python-control ``StateSpace`` x+ = A x + B u + Bw w, y = C x + D u + Dw w, whose first
  ``n_controls`` inputs are the controls u and the remaining ones disturbances w (:func:`mpc_model`, ZOH of a
  continuous system if needed). The tracked variable z is either the outputs y or the states x.
* Cost (slide 40): V = sum_{i=1}^{Np-1} (z_{k+i} - r)'Q(z_{k+i} - r) + sum_{i=0}^{Nu-1} u_{k+i}'R u_{k+i}
  + (z_{k+Np} - r)'Qf(z_{k+Np} - r), plus an optional rate term sum_{i=0}^{Nu-1} du_{k+i}' S du_{k+i},
  du_{k+i} = u_{k+i} - u_{k+i-1}. Inputs are held after the control horizon: u_{k+i} = u_{k+Nu-1} for i >= Nu.
  With ``terminal="state"`` the terminal term is x_{k+Np}' Qf x_{k+Np} (regulation to the origin; slide 50).
* Condensed prediction (slides 41-42): Z = H U + G x_k + G_o L e_k (+ G_w W for a disturbance preview W).
* Prediction error (slide 41): e_k = x_k - x^p_k, where x^p_k = A x_{k-1} + B u_{k-1} + Bw w^_{k-1} is the
  *uncorrected* one-step model prediction from the previous measured state and applied input (w^ the previewed
  disturbance, zero without preview); e_0 = 0. L (n x n, default I) is the correction gain. The correction
  L e_k enters the predicted state equation with a profile rho^j at step k+j, rho = ``pe_decay``:
  x_{k+i} gets sum_{j<i} A^{i-1-j} rho^j L e_k. rho = 0 is slide 42's literal G_o = [I; A; A^2; ...] (a one-step
  correction propagated by the model); rho = 1 (default) holds L e_k as a constant bias over the horizon, which
  is what removes steady-state offset (with a rate weight S and R = 0). The uncorrected x^p avoids the
  alternation e_k = d - L e_{k-1} that a corrected x^p gives under a constant disturbance d.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import control as ct
import numpy as np
import scipy.linalg as sla

from aselib.control.qp import DAQP_EXITFLAGS, DaqpQp, DenseActiveSetQp, OsqpQp, QpError, QpSolution

_sum = np.add.reduce  # the ufunc itself, without ndarray.sum's Python wrapper

__all__ = ["MpcModel", "mpc_model", "PredictionMatrices", "prediction_matrices", "TerminalWeight",
           "terminal_weight", "TerminalCheck", "check_terminal_condition", "MpcController", "MpcStep",
           "ClosedLoopResult", "simulate_closed_loop", "QpError", "unconstrained_gain", "closed_loop_spectral_radius",
           "compile_step_kernel"]


@dataclass(frozen=True)
class MpcModel:
    """Discrete prediction model split into control and disturbance inputs, and the tracked variable z.

    Attributes
    ----------
    sys : control.StateSpace
        The discrete model, inputs [u; w].
    n_controls : int
        Number of control inputs (the first inputs of `sys`).
    tracked : str
        ``"outputs"`` (z = y) or ``"states"`` (z = x).
    dt : float
        Sample time, s.
    A, B, Bw : numpy.ndarray
        State matrix, control and disturbance columns of the input matrix.
    Cz, Dz : numpy.ndarray
        Map from state and inputs to the tracked z (identity and zeros when the states are tracked).
    n_states, n_disturbances, n_tracked : int
        Sizes of x, w and z.
    """

    sys: ct.StateSpace
    n_controls: int
    tracked: str  # "outputs" or "states"

    @property
    def dt(self) -> float:
        return float(self.sys.dt)

    @property
    def A(self):
        return np.asarray(self.sys.A, dtype=float)

    @property
    def B(self):
        return np.asarray(self.sys.B, dtype=float)[:, :self.n_controls]

    @property
    def Bw(self):
        return np.asarray(self.sys.B, dtype=float)[:, self.n_controls:]

    @property
    def Cz(self):
        return np.eye(self.sys.nstates) if self.tracked == "states" else np.asarray(self.sys.C, dtype=float)

    @property
    def Dz(self):
        if self.tracked == "states":
            return np.zeros((self.sys.nstates, self.sys.ninputs))
        return np.asarray(self.sys.D, dtype=float)

    n_states = property(lambda self: self.sys.nstates)
    n_disturbances = property(lambda self: self.sys.ninputs - self.n_controls)
    n_tracked = property(lambda self: self.Cz.shape[0])


def mpc_model(sys: ct.StateSpace, n_controls: int, *, dt: float | None = None, tracked: str = "outputs") -> MpcModel:
    """Prediction model from a StateSpace; a continuous one is discretised by zero-order hold with step `dt`.

    Disturbances are held over the step too. The first `n_controls` inputs are controls, the rest disturbances.

    Parameters
    ----------
    sys : control.StateSpace
        Continuous (dt = 0) or discrete (numeric dt) model.
    n_controls : int
        Number of control inputs, 1..number of inputs.
    dt : float, optional
        Sample time, s: required for a continuous system, must match a discrete one.
    tracked : {"outputs", "states"}, optional
        The tracked variable z. Default ``"outputs"``.

    Returns
    -------
    MpcModel
        The discrete prediction model.

    Raises
    ------
    TypeError
        If `sys` is not a StateSpace.
    ValueError
        For an unknown `tracked`, an out-of-range `n_controls`, a continuous system without a positive dt, a
        discrete system without a numeric sample time, or a dt that differs from it.
    """
    if not isinstance(sys, ct.StateSpace):
        raise TypeError(f"mpc_model takes a control.StateSpace, got {type(sys).__name__}")
    if tracked not in ("outputs", "states"):
        raise ValueError(f"tracked must be 'outputs' or 'states', got {tracked!r}")
    if not 1 <= n_controls <= sys.ninputs:
        raise ValueError(f"n_controls = {n_controls} must be between 1 and the {sys.ninputs} inputs of the system")
    if sys.isctime(strict=True):
        if dt is None or not dt > 0:
            raise ValueError("a continuous system needs a positive sample time dt for the ZOH discretisation")
        sys = ct.sample_system(sys, dt, method="zoh")
    elif not sys.isdtime(strict=True) or sys.dt is True:
        raise ValueError("the system must be continuous (dt=0) or discrete with a numeric sample time")
    elif dt is not None and not np.isclose(dt, sys.dt):
        raise ValueError(f"dt = {dt} differs from the discrete system's sample time {sys.dt}")
    return MpcModel(sys, int(n_controls), tracked)


@dataclass(frozen=True)
class PredictionMatrices:
    """Condensed predictions (slide 42) over i = 1..Np, stacked by step.

    Tracked Z = H U + G x + Go (L e) + Gw W and states X = Hx U + Gx x + Gox (L e) + Gwx W, with
    U = [u_k..u_{k+Nu-1}], W = [w_k..w_{k+Np}] (Np+1 blocks).

    Attributes
    ----------
    H, G, Go, Gw : numpy.ndarray
        Maps of U, x, L e and W to the tracked predictions.
    Hx, Gx, Gox, Gwx : numpy.ndarray
        The same for the state predictions.
    hold : numpy.ndarray
        Maps U to the full input sequence u_k..u_{k+Np} (inputs held after Nu).
    Np, Nu : int
        Prediction and control horizons.
    """

    H: np.ndarray
    G: np.ndarray
    Go: np.ndarray
    Gw: np.ndarray
    Hx: np.ndarray
    Gx: np.ndarray
    Gox: np.ndarray
    Gwx: np.ndarray
    hold: np.ndarray  # maps U to the full input sequence u_k..u_{k+Np} (inputs held after Nu)
    Np: int
    Nu: int


def _check_horizons(Np, Nu):
    if int(Np) != Np or int(Nu) != Nu or Np < 1 or Nu < 1:
        raise ValueError(f"horizons must be positive integers, got Np = {Np}, Nu = {Nu}")
    if Nu > Np:
        raise ValueError(f"control horizon Nu = {Nu} exceeds prediction horizon Np = {Np} (need Nu <= Np)")
    return int(Np), int(Nu)


def prediction_matrices(model: MpcModel, Np: int, Nu: int, *, pe_decay: float = 1.0) -> PredictionMatrices:
    """H, G, G_o of slide 42 (generalised to feedthrough D and to the correction profile rho = `pe_decay`).

    Parameters
    ----------
    model : MpcModel
        The prediction model.
    Np : int
        Prediction horizon, >= 1.
    Nu : int
        Control horizon, 1..Np.
    pe_decay : float, optional
        rho in [0, 1], the profile of the prediction-error correction (module docstring). Default 1.

    Returns
    -------
    PredictionMatrices
        The condensed prediction matrices.

    Raises
    ------
    ValueError
        For horizons that are not positive integers with Nu <= Np, or pe_decay outside [0, 1].
    """
    Np, Nu = _check_horizons(Np, Nu)
    if not 0.0 <= pe_decay <= 1.0:
        raise ValueError(f"pe_decay must lie in [0, 1], got {pe_decay}")
    A, B, Bw, Cz, Dz = model.A, model.B, model.Bw, model.Cz, model.Dz
    n, m, nw = A.shape[0], B.shape[1], Bw.shape[1]
    hold = np.zeros(((Np + 1) * m, Nu * m))
    for j in range(Np + 1):
        hold[j * m:(j + 1) * m, min(j, Nu - 1) * m:(min(j, Nu - 1) + 1) * m] = np.eye(m)
    powers = [np.eye(n)]
    for _ in range(Np):
        powers.append(A @ powers[-1])
    Su = np.zeros((Np * n, Np * m))  # x_{k+i} from u_{k+j}, j < i
    Sw = np.zeros((Np * n, (Np + 1) * nw))
    Gox = np.zeros((Np * n, n))
    acc = np.zeros((n, n))
    for i in range(1, Np + 1):
        rows = slice((i - 1) * n, i * n)
        for j in range(i):
            Su[rows, j * m:(j + 1) * m] = powers[i - 1 - j] @ B
            Sw[rows, j * nw:(j + 1) * nw] = powers[i - 1 - j] @ Bw
        acc = A @ acc + pe_decay ** (i - 1) * np.eye(n)  # sum_{j<i} rho^j A^{i-1-j}
        Gox[rows] = acc
    Gx = np.vstack(powers[1:])
    Hx = Su @ hold[:Np * m]
    Cbar = np.kron(np.eye(Np), Cz)
    Du, Dw = Dz[:, :m], Dz[:, m:]
    H = Cbar @ Hx + np.kron(np.eye(Np), Du) @ hold[m:]
    Gw = Cbar @ Sw + np.hstack([np.zeros((Np * Cz.shape[0], nw)), np.kron(np.eye(Np), Dw)])
    return PredictionMatrices(H, Cbar @ Gx, Cbar @ Gox, Gw, Hx, Gx, Gox, Sw, hold, Np, Nu)


def _unstable_uncontrollable_modes(A, B, tol=1e-9):
    """Eigenvalues |lambda| >= 1 failing the PBH rank test rank [A - lambda I, B] = n (not stabilisable)."""
    n = A.shape[0]
    bad = []
    for lam in np.linalg.eigvals(A):
        if abs(lam) >= 1 - 1e-12:
            s = np.linalg.svd(np.hstack([A - lam * np.eye(n), B]), compute_uv=False)
            if s[-1] <= tol * max(1.0, s[0]):
                bad.append(lam)
    return bad


@dataclass(frozen=True)
class TerminalWeight:
    """DARE terminal weight Qf and matching LQR gain K (u = -K x), for which slide 50 holds with equality.

    Attributes
    ----------
    Qf : numpy.ndarray, shape (n, n)
        Terminal weight (symmetrised).
    K : numpy.ndarray, shape (m, n)
        LQR gain.
    """

    Qf: np.ndarray
    K: np.ndarray


def terminal_weight(A, B, Q, R) -> TerminalWeight:
    """Qf = solution of the discrete algebraic Riccati equation, K = (R + B'QfB)^-1 B'QfA (slide 50).

    Parameters
    ----------
    A : array_like, shape (n, n)
        Discrete state matrix.
    B : array_like, shape (n, m)
        Control input matrix.
    Q : array_like, shape (n, n)
        State weight.
    R : array_like, shape (m, m)
        Input weight.

    Returns
    -------
    TerminalWeight
        Qf and K.

    Raises
    ------
    ValueError
        If (A, B) is not stabilisable or the Riccati solver fails.
    """
    A, B, Q, R = (np.atleast_2d(np.asarray(M, dtype=float)) for M in (A, B, Q, R))
    bad = _unstable_uncontrollable_modes(A, B)
    if bad:
        raise ValueError(f"(A, B) is not stabilisable: unstable modes {np.round(bad, 6)} are uncontrollable, "
                         "so no terminal weight Qf can satisfy slide 50's condition")
    try:
        Qf = sla.solve_discrete_are(A, B, Q, R)
    except (np.linalg.LinAlgError, ValueError) as exc:
        raise ValueError(f"discrete Riccati equation failed ({exc}); check (A, Q^1/2) detectability and R > 0") from exc
    K = np.linalg.solve(R + B.T @ Qf @ B, B.T @ Qf @ A)
    return TerminalWeight((Qf + Qf.T) / 2, K)


@dataclass(frozen=True)
class TerminalCheck:
    """Slide 50: margin M = Qf - Q - K'RK - (A-BK)'Qf(A-BK) must be positive semidefinite.

    Attributes
    ----------
    margin : numpy.ndarray, shape (n, n)
        M (symmetrised).
    min_eigenvalue : float
        Smallest eigenvalue of M.
    holds : bool
        M >= 0 within the tolerance.
    equality : bool
        M = 0 within the tolerance (the DARE terminal weight).
    """

    margin: np.ndarray
    min_eigenvalue: float
    holds: bool
    equality: bool


def check_terminal_condition(A, B, Q, R, Qf, K, *, tol: float = 1e-8) -> TerminalCheck:
    """Check Qf >= Q + K'RK + (A - BK)'Qf(A - BK) (slide 50), tolerance relative to ||Qf||.

    Parameters
    ----------
    A, B : array_like
        Discrete model matrices.
    Q, R : array_like
        Stage weights.
    Qf : array_like
        Terminal weight.
    K : array_like
        Terminal gain (u = -K x).
    tol : float, optional
        Tolerance relative to max(1, ||Qf||, ||Q||). Default 1e-8.

    Returns
    -------
    TerminalCheck
        The margin and whether the condition holds (with equality).
    """
    A, B, Q, R, Qf, K = (np.atleast_2d(np.asarray(M, dtype=float)) for M in (A, B, Q, R, Qf, K))
    Acl = A - B @ K
    margin = Qf - Q - K.T @ R @ K - Acl.T @ Qf @ Acl
    margin = (margin + margin.T) / 2
    scale = max(1.0, np.linalg.norm(Qf, 2), np.linalg.norm(Q, 2))
    lam = np.linalg.eigvalsh(margin)
    return TerminalCheck(margin, float(lam[0]), bool(lam[0] >= -tol * scale),
                         bool(np.max(np.abs(lam)) <= tol * scale))


def _weight(W, size, name):
    W = np.atleast_2d(np.asarray(W, dtype=float))
    if W.shape == (1, 1) and size > 1:
        W = W[0, 0] * np.eye(size)
    if W.shape != (size, size):
        raise ValueError(f"weight {name} must be {size}x{size} (or a scalar), got shape {W.shape}")
    if not np.allclose(W, W.T) or np.linalg.eigvalsh((W + W.T) / 2)[0] < -1e-12 * max(1, np.abs(W).max()):
        raise ValueError(f"weight {name} must be symmetric positive semidefinite")
    return (W + W.T) / 2


def _bound(value, m, default, name):
    v = np.full(m, default) if value is None else np.broadcast_to(np.asarray(value, dtype=float), (m,)).copy()
    if np.any(np.isnan(v)):
        raise ValueError(f"bound {name} contains NaN")
    return v


@dataclass(frozen=True)
class MpcStep:
    """One controller step.

    Attributes
    ----------
    u : numpy.ndarray, shape (m,)
        Applied input u_k.
    U : numpy.ndarray, shape (Nu m,)
        Full optimal input sequence.
    e : numpy.ndarray, shape (n,)
        Prediction error used (zero at the first step).
    solve_time : float
        QP solve time, s.
    iterations : int
        QP iterations.
    """

    u: np.ndarray
    U: np.ndarray
    e: np.ndarray
    solve_time: float
    iterations: int


class MpcController:
    """Condensed linear MPC (slides 40-42) with optional prediction-error correction, QP built once.

    The QP (scaled by 1/2) is min 0.5 U'PU + q'U, P = H'QH + R + M'SM, q = H'Q(G x + G_o L e + G_w W - Z_ref)
    - M'S b, with the stacked weights over the horizon, M the difference matrix and b = [u_{k-1}; 0; ...] of
    slide 42. Constraints (F U <= c of slide 42, two-sided): u_min <= u_{k+i} <= u_max and du_min <= du_{k+i}
    <= du_max for i < Nu.

    Parameters
    ----------
    model : MpcModel
        The prediction model.
    Np, Nu : int
        Prediction and control horizons, 1 <= Nu <= Np.
    Q : array_like
        Weight on the tracked z (a scalar is k I).
    R : array_like
        Input weight.
    Qf : array_like, optional
        Terminal weight (on z, or on x with ``terminal="state"``); default Q.
    terminal : {"tracked", "state"}, optional
        Terminal term on z - r, or x_{k+Np}' Qf x_{k+Np} (regulation to the origin; slide 50). Default
        ``"tracked"``.
    S : array_like, optional
        Rate weight on du; default zero.
    u_min, u_max : array_like, optional
        Input bounds (scalars broadcast); default none.
    du_min, du_max : array_like, optional
        Rate bounds per step; default none.
    L : array_like, shape (n, n), optional
        Prediction-error correction gain; default no correction.
    pe_decay : float, optional
        rho of the correction profile. Default 1.
    solver : {"auto", "osqp", "daqp", "dense", "closed_form"}, optional
        "auto" (closed form, slide 51, when there are no constraints, else OSQP), "osqp", "daqp"
        (:class:`aselib.control.qp.DaqpQp`, compiled dual active-set solver, exact, warm-started by the previous
        active set; needs R or S > 0), "dense" (:class:`aselib.control.qp.DenseActiveSetQp`, exact active-set solve
        in numpy with OSQP fallback; needs R or S > 0) or "closed_form". Default "auto".
    osqp_settings : dict, optional
        The older name of `qp_settings`, for OSQP and the dense path's fallback only.
    qp_settings : dict, optional
        Solver settings for OSQP or DAQP.
    compiled : bool, optional
        With solver "daqp": run each :meth:`step` as one compiled kernel that calls DAQP's and numpy's BLAS C
        functions directly (:mod:`aselib.control._mpc_kernels`; the same operations in the same order as the numpy
        path, so the same numbers bit for bit) when it is available (DAQP's default settings, an n >= 2 state and
        Nu m >= 2 variables, a checked DAQP build); ``compiled`` and ``compiled_reason`` tell which path runs.
        False: the numpy path. Default True.

    Raises
    ------
    TypeError
        If `model` is not an MpcModel.
    ValueError
        For an unknown terminal or solver, both settings given, invalid horizons or weights, an L of the wrong
        shape, crossed bounds, "closed_form" with bounds, or a singular Hessian for the closed form.
    """

    def __init__(self, model: MpcModel, Np: int, Nu: int, Q, R, *, Qf=None, terminal: str = "tracked", S=None,
                 u_min=None, u_max=None, du_min=None, du_max=None, L=None, pe_decay: float = 1.0,
                 solver: str = "auto", osqp_settings: dict | None = None, qp_settings: dict | None = None,
                 compiled: bool = True):
        if not isinstance(model, MpcModel):
            raise TypeError("MpcController needs an MpcModel (see mpc_model)")
        if terminal not in ("tracked", "state"):
            raise ValueError(f"terminal must be 'tracked' or 'state', got {terminal!r}")
        if solver not in ("auto", "osqp", "daqp", "dense", "closed_form"):
            raise ValueError(f"solver must be 'auto', 'osqp', 'daqp', 'dense' or 'closed_form', got {solver!r}")
        if osqp_settings is not None and qp_settings is not None:
            raise ValueError("give either qp_settings or osqp_settings, not both")
        self.model, self.Np, self.Nu = model, *_check_horizons(Np, Nu)
        n, m, nz = model.n_states, model.n_controls, model.n_tracked
        pm = prediction_matrices(model, self.Np, self.Nu, pe_decay=pe_decay)
        self.prediction = pm
        Q = _weight(Q, nz, "Q")
        R = _weight(R, m, "R")
        S = np.zeros((m, m)) if S is None else _weight(S, m, "S")
        nt = n if terminal == "state" else nz
        Qf = Q.copy() if Qf is None else _weight(Qf, nt, "Qf")
        self.terminal, self.Q, self.R, self.S, self.Qf = terminal, Q, R, S, Qf
        self.L = None if L is None else np.atleast_2d(np.asarray(L, dtype=float))
        if self.L is not None and self.L.shape != (n, n):
            raise ValueError(f"correction gain L must be {n}x{n}, got {self.L.shape}")
        # Cost rows: z_{k+1..k+Np-1}, then the terminal block (z or x at k+Np).
        cut = (self.Np - 1) * nz
        term = slice((self.Np - 1) * n, self.Np * n)
        pick = (lambda Mz, Mx: Mz) if terminal == "tracked" else (lambda Mz, Mx: np.vstack([Mz[:cut], Mx[term]]))
        Hc, Gc, Goc, Gwc = pick(pm.H, pm.Hx), pick(pm.G, pm.Gx), pick(pm.Go, pm.Gox), pick(pm.Gw, pm.Gwx)
        Qbar = sla.block_diag(*([Q] * (self.Np - 1)), Qf)
        Rbar, Sbar = np.kron(np.eye(self.Nu), R), np.kron(np.eye(self.Nu), S)
        Mdiff = np.eye(self.Nu * m) - np.eye(self.Nu * m, k=-m)
        self.P = Hc.T @ Qbar @ Hc + Rbar + Mdiff.T @ Sbar @ Mdiff
        self.P = (self.P + self.P.T) / 2
        HQ = Hc.T @ Qbar
        # q = Kx x + Ke e + Kw W + Kr Zref + Kb u_prev (precomputed so a step is a few mat-vecs).
        self._Kx, self._Kw, self._Kr = HQ @ Gc, HQ @ Gwc, -HQ
        self._Ke = HQ @ Goc @ self.L if self.L is not None else np.zeros((self.Nu * m, n))
        self._Kb = -(Mdiff.T @ Sbar)[:, :m]
        self._rate_weighted = bool(np.any(self._Kb))
        self._cut = cut
        self.u_min, self.u_max = _bound(u_min, m, -np.inf, "u_min"), _bound(u_max, m, np.inf, "u_max")
        self.du_min, self.du_max = _bound(du_min, m, -np.inf, "du_min"), _bound(du_max, m, np.inf, "du_max")
        for lo, hi, name in ((self.u_min, self.u_max, "u"), (self.du_min, self.du_max, "du")):
            if np.any(lo > hi):
                i = int(np.flatnonzero(lo > hi)[0])
                raise ValueError(f"infeasible bounds: {name}_min[{i}] = {lo[i]:g} > {name}_max[{i}] = {hi[i]:g}")
        constrained = bool(np.isfinite(np.r_[self.u_min, self.u_max, self.du_min, self.du_max]).any())
        if solver == "closed_form" and constrained:
            raise ValueError("solver='closed_form' is the unconstrained law of slide 51; remove the bounds or use OSQP")
        self.solver = ("osqp" if constrained else "closed_form") if solver == "auto" else solver
        if self.solver == "closed_form":
            if np.linalg.eigvalsh(self.P)[0] <= 1e-12 * max(1.0, np.abs(self.P).max()):
                raise ValueError("the QP Hessian H'QH + R + M'SM is singular: the unconstrained MPC law is undefined")
            self._chol = sla.cho_factor(self.P)
            self.constraint_matrix, self._families = np.zeros((0, self.Nu * m)), []
        else:
            # Rows of F U <= c (slide 42), two-sided: box rows u_{k+i}, then rate rows du_{k+i} = (M U)_i - b_i;
            # a family without any finite bound is left out (both kept, unbounded, if there are none at all).
            box = np.isfinite(np.r_[self.u_min, self.u_max]).any() or not constrained
            rate = np.isfinite(np.r_[self.du_min, self.du_max]).any()
            self._families = [f for f, on in (("box", box), ("rate", rate)) if on]
            self.constraint_matrix = np.vstack([np.eye(self.Nu * m) if f == "box" else Mdiff
                                                for f in self._families])
            l, u = self._tile_bounds(np.zeros(m))
            first = self._families.index("rate") * self.Nu * m if "rate" in self._families else None
            self._static_bounds = (l, u, first)
            settings = qp_settings if qp_settings is not None else osqp_settings
            # Per-step QP data lives in these buffers, updated in place: only the first rate rows' bounds move
            # (by u_{k-1}); DAQP gets its bounds pre-clipped to its +-1e30 "no bound" (the same numbers DaqpQp.solve
            # would pass), the other solvers the bounds as given.
            clip = DaqpQp.clip_bounds if self.solver == "daqp" else np.array
            self._bounds_static = np.vstack([l, u])           # rows: lower, upper bounds
            self._bounds = clip(self._bounds_static)           # the buffer passed to the solver
            self._moving_rows = None if first is None else slice(first, first + m)
            self._bind_views()
            if self.solver == "dense":
                self._qp = DenseActiveSetQp(self.P, self.constraint_matrix, l, u, osqp_settings=settings)
            elif self.solver == "daqp":
                self._qp = DaqpQp(self.P, self.constraint_matrix, l, u, settings=qp_settings)
            else:
                self._qp = OsqpQp(self.P, self.constraint_matrix, l, u, settings=settings)
        self._compiled_wanted = bool(compiled)
        self._setup_compiled()
        self.reset()

    def _setup_compiled(self):
        """The compiled DAQP step's buffers and DAQP workspace (:mod:`aselib.control._mpc_kernels`), or the reason
        the numpy path runs instead (``compiled_reason``)."""
        self._F = self._I = self._direct = None
        self.compiled, self.compiled_reason = False, None
        n, m = self.model.n_states, self.model.n_controls
        nU = self.Nu * m
        if self.solver != "daqp":
            self.compiled_reason = f"solver {self.solver!r} (the compiled step drives DAQP)"
        elif not self._compiled_wanted:
            self.compiled_reason = "compiled=False"
        elif n < 2 or nU < 2:
            self.compiled_reason = "a single state or variable (numpy's matmul then does not call cblas_dgemv)"
        if self.compiled_reason is not None:
            return
        from aselib.control._mpc_kernels import (NOT_FINITE, SLOTS, UPDATE_D, UPDATE_FAILED, UPDATE_V, c_entry_points,
                                                 daqp_mpc_step, step_layout)

        nw, mc = self.model.n_disturbances, self.constraint_matrix.shape[0]
        blocks = {"Kx": self._Kx, "Kb": self._Kb, "Ke": self._Ke, "Kw": self._Kw, "Kr": self._Kr,
                  "A": self.model.A, "B": self.model.B, "Bw": self.model.Bw}
        sizes = {name: M.size for name, M in blocks.items()}
        sizes.update(q=nU, tmp=nU, static_lower=mc, static_upper=mc, lower=mc, upper=mc, x_pred=n, x_tmp=n, x=nU,
                     lam=mc)
        F, I, views, offsets = step_layout(sizes)
        for name, M in blocks.items():
            views[name][:] = np.ascontiguousarray(M).ravel()    # row-major copies (gemv with lda = columns)
        views["static_lower"][:], views["static_upper"][:] = self._bounds_static
        views["lower"][:], views["upper"][:] = self._bounds            # the clipped bounds the numpy path passes
        direct = self._qp.direct_workspace(views["q"], views["lower"], views["upper"], views["x"], views["lam"], F,
                                           offsets["problem"], offsets["result"])
        if isinstance(direct, str):
            self.compiled_reason = direct
            return
        points = c_entry_points()
        first = -1 if self._moving_rows is None else self._moving_rows.start
        for key, value in dict(n=n, m=m, nw=nw, nU=nU, mc=mc, rate=self._rate_weighted, pe=self.L is not None,
                               first=first, have_pred=0,
                               mask=UPDATE_V | (UPDATE_D if first >= 0 else 0),
                               gemv=points["gemv"], update=points["update"], solve=points["solve"],
                               work=direct.work_address).items():
            I[SLOTS[key]] = int(value)
        self._F, self._I, self._direct, self._x_pred_view = F, I, direct, views["x_pred"]
        self._kernel, self._no_wz = daqp_mpc_step, np.zeros(0)
        self._kernel_codes = (NOT_FINITE, UPDATE_FAILED)
        self._have_pred_slot = SLOTS["have_pred"]
        self.compiled = True

    def _bind_views(self):
        """Views into the bound buffer: its two rows (the solver's l and u) and the moving rows of the static bounds
        and of the buffer, both bounds at once (one addition per step)."""
        if getattr(self, "_bounds", None) is None:
            return
        self._bound_buffers = (self._bounds[0], self._bounds[1])
        rows = self._moving_rows
        self._moving_bounds = None if rows is None else (self._bounds_static[:, rows], self._bounds[:, rows])

    def __getstate__(self):
        # a copy (pickling, e.g. to another process of a sweep) would turn the views into separate arrays that no
        # longer share the buffer: leave them out and bind them again on unpickling; the compiled step's DAQP
        # workspace is a C object: set up again (an empty active set, as DaqpQp's copy), keeping the prediction
        state = {k: v for k, v in self.__dict__.items()
                 if k not in ("_bound_buffers", "_moving_bounds", "_F", "_I", "_direct", "_x_pred_view",
                              "_kernel", "_no_wz")}
        if self.__dict__.get("_I") is not None:
            state["_compiled_prediction"] = (int(self._I[self._have_pred_slot]), self._x_pred_view.copy())
        return state

    def __setstate__(self, state):
        prediction = state.pop("_compiled_prediction", None)
        state.setdefault("_compiled_wanted", False)
        self.__dict__.update(state)
        self._bind_views()
        self._setup_compiled()
        if prediction is not None and self.compiled:
            self._I[self._have_pred_slot] = prediction[0]
            self._x_pred_view[:] = prediction[1]

    def reset(self, u_prev=None) -> None:
        """Forget the previous step: u_{k-1} = u_prev (zero by default), no prediction error at the next step.

        Parameters
        ----------
        u_prev : array_like, shape (m,), optional
            The input taken as applied before the first step; default zero.
        """
        m = self.model.n_controls
        self.u_prev = np.zeros(m) if u_prev is None else np.array(u_prev, dtype=float).reshape(m)  # own, contiguous
        self._x_pred = None
        if getattr(self, "_I", None) is not None:
            self._I[self._have_pred_slot] = 0  # the compiled step's "no prediction yet"
        self._U_last = None
        self.k = 0
        # Buffers of one step (the linear term and a scratch product), and the model matrices as arrays.
        self._q, self._tmp = np.empty(self.Nu * m), np.empty(self.Nu * m)
        self._A, self._B, self._Bw = self.model.A, self.model.B, self.model.Bw
        self._sizes = (self.model.n_states, m, self.model.n_disturbances)

    def _warm_start(self):
        """Dense path: the previous sequence shifted one step (last move repeated), made exactly feasible by
        clipping each move into the box intersected with the rate interval around the move before it; the
        previous active set shifted the same way."""
        m, Nu = self.model.n_controls, self.Nu
        if self._U_last is None:
            return np.tile(self.u_prev, Nu), np.zeros(self.constraint_matrix.shape[0], dtype=int)
        moves = np.vstack([self._U_last.reshape(Nu, m)[1:], self._U_last[-m:]])
        before = self.u_prev
        for i in range(Nu):
            lo = np.maximum(self.u_min, before + self.du_min)
            hi = np.minimum(self.u_max, before + self.du_max)
            moves[i] = np.clip(moves[i], lo, np.maximum(lo, hi))
            before = moves[i]
        nf = len(self._families)
        act = self._qp.last_active.reshape(nf, Nu, m)
        guess = np.concatenate([act[:, 1:], np.zeros((nf, 1, m), dtype=int)], axis=1)
        return moves.ravel(), guess.ravel()

    def constraint_bounds(self, u_prev):
        """Bounds l, u of the rows of ``constraint_matrix`` given u_{k-1}.

        The first rate row is u_k - u_{k-1}, so its bounds shift by u_{k-1} (vector b of slide 42).

        Parameters
        ----------
        u_prev : array_like, shape (m,)
            The previous input u_{k-1}.

        Returns
        -------
        l : numpy.ndarray
            Lower bounds of the constraint rows.
        u : numpy.ndarray
            Upper bounds of the constraint rows.
        """
        static = getattr(self, "_static_bounds", None)
        if static is not None:  # the fixed part tiled once at construction; only the first rate row moves
            l0, u0, first = static
            l, u = l0.copy(), u0.copy()
            if first is not None:
                m = self.model.n_controls
                shift = np.asarray(u_prev, dtype=float).reshape(m)
                l[first:first + m] += shift
                u[first:first + m] += shift
            return l, u
        return self._tile_bounds(u_prev)

    def _tile_bounds(self, u_prev):
        Nu, m = self.Nu, self.model.n_controls
        lo, hi = [], []
        for family in self._families:
            if family == "box":
                lo.append(np.tile(self.u_min, Nu))
                hi.append(np.tile(self.u_max, Nu))
            else:
                shift = np.r_[np.asarray(u_prev, dtype=float).reshape(m), np.zeros((Nu - 1) * m)]
                lo.append(np.tile(self.du_min, Nu) + shift)
                hi.append(np.tile(self.du_max, Nu) + shift)
        return np.concatenate(lo), np.concatenate(hi)

    def _stack(self, value, size, count, name):
        if value is None:
            return np.zeros(size * count)
        v = np.asarray(value, dtype=float)
        if v.shape == (size,):
            return np.tile(v, count)
        if v.shape == (count, size):
            return v.ravel()
        raise ValueError(f"{name} must have shape ({size},) or ({count}, {size}), got {v.shape}")

    def linear_term(self, x, e, W, Zref, u_prev):
        """q of the QP (slide 41's linear term, halved): H'Q(G x + G_o L e + G_w W - Z_ref) - M'S b.

        Parameters
        ----------
        x : numpy.ndarray, shape (n,)
            Measured model state.
        e : numpy.ndarray, shape (n,)
            Prediction error.
        W : numpy.ndarray, shape ((Np+1) nw,)
            Stacked disturbance preview.
        Zref : numpy.ndarray, shape (Np nz,)
            Stacked reference (terminal block the origin if terminal="state").
        u_prev : numpy.ndarray, shape (m,)
            Previous input.

        Returns
        -------
        numpy.ndarray, shape (Nu m,)
            q.
        """
        return self._Kx @ x + self._Ke @ e + self._Kw @ W + self._Kr @ Zref + self._Kb @ u_prev

    def step(self, x, *, reference=None, w_preview=None) -> MpcStep:
        """Optimal input for measured model state x (slide 41).

        Parameters
        ----------
        x : array_like, shape (n,)
            Measured model state; finite.
        reference : array_like, optional
            z_ref, shape (nz,) or (Np, nz); with terminal="state" the terminal reference is the origin. Default zero.
        w_preview : array_like, optional
            Disturbance preview, (nw,) held or (Np+1, nw). Default none.

        Returns
        -------
        MpcStep
            The applied input, the sequence, the prediction error and solver statistics.

        Raises
        ------
        ValueError
            If x is not finite or a reference or preview has the wrong shape.
        aselib.control.qp.QpError
            If the QP solver fails (the message names the step).
        """
        if self.compiled:
            return self._compiled_step(x, reference, w_preview)
        model = self.model
        n, m, nw = self._sizes
        x = np.asarray(x, dtype=float).reshape(n)
        if not math.isfinite(_sum(x)):  # NaN and inf propagate into the sum (cheaper than isfinite(x).all())
            raise ValueError(f"MPC step {self.k}: measured state is not finite")
        e = np.zeros(n) if self._x_pred is None else x - self._x_pred  # used only if L is given
        # q = linear_term(x, e, W, Zref, u_prev) in the preallocated buffer, skipping the products with absent
        # (zero) preview and reference; the same products and sums as linear_term, so the same numbers.
        q, tmp = self._q, self._tmp
        np.matmul(self._Kx, x, out=q)
        if self._rate_weighted:  # Kb = 0 without a rate weight
            np.matmul(self._Kb, self.u_prev, out=tmp)
            q += tmp
        if self.L is not None:
            np.matmul(self._Ke, e, out=tmp)
            q += tmp
        W = None
        if w_preview is not None:
            W = self._stack(w_preview, nw, self.Np + 1, "w_preview")
            q += self._Kw @ W
        if reference is not None:
            Zref = self._stack(reference, model.n_tracked, self.Np, "reference")
            if self.terminal == "state":
                Zref = np.r_[Zref[:self._cut], np.zeros(n)]
            q += self._Kr @ Zref
        start = time.perf_counter()
        if self.solver == "closed_form":
            U = -sla.cho_solve(self._chol, q)
            sol = QpSolution(U, "closed_form", 0, time.perf_counter() - start)
        else:
            l, u = self._bound_buffers
            moving = self._moving_bounds
            if moving is not None:  # the first rate rows: du_min + u_{k-1} <= u_k <= du_max + u_{k-1}
                np.add(moving[0], self.u_prev, out=moving[1])
            if self.solver == "daqp":
                # bounds kept ordered: the same shift is added to both sides of l0 <= u0 (rounding is monotone)
                sol = (self._qp.solve_prepared(q, l, u, context=f"at MPC step {self.k}") if moving is not None else
                       self._qp.solve_prepared(q, context=f"at MPC step {self.k}"))
            elif self.solver == "dense":
                x0, guess = self._warm_start()
                sol = self._qp.solve(q, l.copy(), u.copy(), x0=x0, active=guess, context=f"at MPC step {self.k}")
                self._U_last = sol.x
            else:
                sol = self._qp.solve(q, l, u, context=f"at MPC step {self.k}")
        u_k = sol.x[:m].copy()
        x_pred = self._A @ x
        x_pred += self._B @ u_k  # uncorrected x^p_{k+1}
        if W is not None and nw:
            x_pred += self._Bw @ W[:nw]
        self._x_pred = x_pred
        self.u_prev = u_k
        self.k += 1
        return MpcStep(u_k, sol.x, e, sol.solve_time, sol.iterations)

    def _compiled_step(self, x, reference, w_preview):
        """:meth:`step` by the compiled kernel (aselib.control._mpc_kernels.daqp_mpc_step): the same operations."""
        n, m, nw = self._sizes
        x = np.ascontiguousarray(x, dtype=float).reshape(n)
        wz, n_w, n_r = self._no_wz, 0, 0
        if w_preview is not None or reference is not None:
            parts = []
            if w_preview is not None:
                parts.append(self._stack(w_preview, nw, self.Np + 1, "w_preview"))
                n_w = parts[-1].size
            if reference is not None:
                Zref = self._stack(reference, self.model.n_tracked, self.Np, "reference")
                if self.terminal == "state":
                    Zref = np.r_[Zref[:self._cut], np.zeros(n)]
                parts.append(Zref)
                n_r = Zref.size
            wz = np.concatenate(parts)
        nU = self.Nu * m
        out = np.empty(nU + n)
        flag, iterations, solve_time = self._kernel(x, self.u_prev, wz, n_w, n_r, self._F, self._I, out)
        if flag <= 0:
            not_finite, update_failed = self._kernel_codes
            if flag == not_finite:
                raise ValueError(f"MPC step {self.k}: measured state is not finite")
            if flag <= update_failed:
                raise QpError(f"DAQP update failed at MPC step {self.k}: exit flag {flag - update_failed}")
            raise QpError(f"DAQP did not solve the QP at MPC step {self.k}: exit flag {flag} "
                          f"({DAQP_EXITFLAGS.get(flag, 'see DAQP docs')}) after {iterations} iterations")
        self._qp.note_direct_solve()
        u_k = out[:m].copy()  # its own array, as on the numpy path (U and e are views of this step's buffer)
        self.u_prev = u_k
        self.k += 1
        return MpcStep(u_k, out[:nU], out[nU:], solve_time, iterations)


@dataclass(frozen=True)
class ClosedLoopResult:
    """Closed-loop run of :func:`simulate_closed_loop`.

    Attributes
    ----------
    t : numpy.ndarray, shape (N + 1,)
        Times, s.
    x : numpy.ndarray, shape (N + 1, n_plant)
        Plant states x_0..x_N.
    u : numpy.ndarray, shape (N, m)
        Inputs applied.
    y : numpy.ndarray, shape (N, p)
        Plant outputs y_k.
    e : numpy.ndarray, shape (N, n)
        Prediction errors.
    solve_time : numpy.ndarray, shape (N,)
        QP solve times, s.
    iterations : numpy.ndarray, shape (N,)
        QP iterations.
    info : dict
        Solver name and horizons.
    """

    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    y: np.ndarray
    e: np.ndarray
    solve_time: np.ndarray
    iterations: np.ndarray
    info: dict = field(default_factory=dict)


def simulate_closed_loop(plant: ct.StateSpace, controller: MpcController, x0, disturbance=None, n_steps: int = 100,
                         *, state_map=None, reference=None, preview: bool = False, preview_steps: int | None = None,
                         u_prev=None) -> ClosedLoopResult:
    """Run `controller` on a discrete `plant` (inputs [u; w], may differ from the prediction model).

    The controller measures x_model = state_map @ x_plant (identity by default). With ``preview=True`` the
    controller is told w_k..w_{k+Np} (exact preview), else nothing; ``preview_steps = p`` tells it the next p
    samples w_k..w_{k+p-1} (0: none; p = Np + 1 equals ``preview=True``), the later ones taken as zero (unknown).

    Parameters
    ----------
    plant : control.StateSpace
        Discrete plant with the controller's sample time and m + nw inputs.
    controller : MpcController
        The controller (reset at the start).
    x0 : array_like, shape (n_plant,)
        Initial plant state.
    disturbance : array_like, shape (n_steps, nw), optional
        Disturbance sequence; default zero.
    n_steps : int, optional
        Number of steps. Default 100.
    state_map : array_like, shape (n, n_plant), optional
        Map from plant to model state; default identity.
    reference : array_like, optional
        Passed to every step.
    preview : bool, optional
        Give the controller the exact disturbance preview. Default False.
    preview_steps : int, optional
        Give it the next p samples only (a partial preview); exclusive with `preview`.
    u_prev : array_like, optional
        Input taken as applied before the first step.

    Returns
    -------
    ClosedLoopResult
        States, inputs, outputs, prediction errors and QP statistics.

    Raises
    ------
    TypeError
        If the plant is not a discrete StateSpace.
    ValueError
        For a different sample time or input count, a wrong state_map or disturbance shape, or a bad n_steps.
    aselib.control.qp.QpError
        If a QP fails (naming the step).
    FloatingPointError
        If the closed loop diverges to a non-finite state.
    """
    model = controller.model
    if not isinstance(plant, ct.StateSpace) or not plant.isdtime(strict=True):
        raise TypeError("plant must be a discrete control.StateSpace (discretise it with mpc_model(...).sys)")
    if not np.isclose(plant.dt, model.dt):
        raise ValueError(f"plant sample time {plant.dt} differs from the controller's {model.dt}")
    m, nw = model.n_controls, model.n_disturbances
    if plant.ninputs != m + nw:
        raise ValueError(f"plant has {plant.ninputs} inputs; expected {m} controls + {nw} disturbances")
    Ap, Bp, Cp, Dp = (np.asarray(M, dtype=float) for M in (plant.A, plant.B, plant.C, plant.D))
    Mx = np.eye(plant.nstates) if state_map is None else np.asarray(state_map, dtype=float)
    if Mx.shape != (model.n_states, plant.nstates):
        raise ValueError(f"state_map must be {model.n_states}x{plant.nstates}, got {Mx.shape}")
    if int(n_steps) != n_steps or n_steps < 1:
        raise ValueError(f"n_steps must be a positive integer, got {n_steps}")
    w = np.zeros((n_steps, nw)) if disturbance is None else np.asarray(disturbance, dtype=float)
    if w.ndim == 1 and nw == 1:
        w = w[:, None]
    if w.shape != (n_steps, nw):
        raise ValueError(f"disturbance must have shape ({n_steps}, {nw}) (n_steps, disturbance inputs), got {w.shape}")
    if preview_steps is not None:
        if preview:
            raise ValueError("give either preview=True or preview_steps, not both")
        if int(preview_steps) != preview_steps or not 0 <= preview_steps <= controller.Np + 1:
            raise ValueError(f"preview_steps must be an integer in [0, Np + 1 = {controller.Np + 1}], "
                             f"got {preview_steps}")
        preview_steps = int(preview_steps)
    elif preview:
        preview_steps = controller.Np + 1
    else:
        preview_steps = 0
    x = np.zeros((n_steps + 1, plant.nstates))
    x[0] = np.asarray(x0, dtype=float).reshape(plant.nstates)
    u, y = np.zeros((n_steps, m)), np.zeros((n_steps, plant.noutputs))
    e, times, iters = np.zeros((n_steps, model.n_states)), np.zeros(n_steps), np.zeros(n_steps, dtype=int)
    controller.reset(u_prev)
    uw = np.zeros(m + nw)                           # [u_k; w_k], filled in place
    horizon = np.arange(controller.Np + 1)
    step = controller.step
    for k in range(n_steps):
        preview_k = None
        if preview_steps and nw:
            idx = np.minimum(horizon + k, n_steps - 1)
            preview_k = w[idx]
            preview_k[preview_steps:] = 0.0         # beyond the preview the disturbance is unknown: zero
        s = step(Mx @ x[k], reference=reference, w_preview=preview_k)
        uw[:m], uw[m:] = s.u, w[k]
        u[k], e[k], times[k], iters[k] = s.u, s.e, s.solve_time, s.iterations
        y[k] = Cp @ x[k] + Dp @ uw
        x[k + 1] = Ap @ x[k] + Bp @ uw
        if not np.isfinite(x[k + 1]).all():
            raise FloatingPointError(f"closed-loop simulation diverged (non-finite state) at step {k}")
    return ClosedLoopResult(np.arange(n_steps + 1) * model.dt, x, u, y, e, times, iters,
                            {"solver": controller.solver, "Np": controller.Np, "Nu": controller.Nu})


def unconstrained_gain(controller: MpcController) -> np.ndarray:
    """The linear law u_k = -K x_k of an MPC without constraints, reference, preview or correction.

    Slide 51: U = -(H'QH + R)^-1 H'QG x_k, first move, with u_{k-1} = 0 in the rate term.

    Parameters
    ----------
    controller : MpcController
        The controller.

    Returns
    -------
    numpy.ndarray, shape (m, n)
        K.
    """
    m = controller.model.n_controls
    return np.linalg.solve(controller.P, controller._Kx)[:m]


def closed_loop_spectral_radius(controller: MpcController, plant_A=None, plant_B=None) -> float:
    """max |eig(A - B K)| of the unconstrained MPC law on the prediction model (or on a plant with the same states).

    < 1 means the closed loop is internally stable (slide 51). Valid without a rate weight S.

    Parameters
    ----------
    controller : MpcController
        The controller.
    plant_A, plant_B : array_like, optional
        A plant's matrices; default the prediction model's.

    Returns
    -------
    float
        The spectral radius.

    Raises
    ------
    ValueError
        If the controller has a rate weight (the law then also feeds back u_{k-1}).
    """
    if np.any(controller.S):
        raise ValueError("with a rate weight the law also feeds back u_{k-1}: the state is (x, u_prev)")
    A = controller.model.A if plant_A is None else np.asarray(plant_A, float)
    B = controller.model.B if plant_B is None else np.asarray(plant_B, float)
    return float(max(abs(np.linalg.eigvals(A - B @ unconstrained_gain(controller)))))


def compile_step_kernel() -> float:
    """Compile the compiled DAQP step (or load it from numba's cache) by a short closed loop with preview and reference.

    ``./ase.sh setup`` runs this (``python -m aselib.control.mpc``) so that no notebook or test pays for the
    compilation.

    Returns
    -------
    float
        Seconds taken (compilation on the first run, a cache load afterwards).

    Raises
    ------
    RuntimeError
        If the compiled step is unavailable in this environment (the reason is in the message).
    """
    start = time.perf_counter()
    model = mpc_model(ct.ss(np.diag([0.9, 0.8]), np.eye(2), np.eye(2), np.zeros((2, 2)), 0.1), 1)
    ctrl = MpcController(model, 4, 2, np.eye(2), 0.1, S=0.1, u_min=-1, u_max=1, du_min=-0.2, du_max=0.2,
                         L=np.eye(2), solver="daqp")
    if not ctrl.compiled:
        raise RuntimeError(f"the compiled MPC step is unavailable: {ctrl.compiled_reason}")
    simulate_closed_loop(model.sys, ctrl, np.ones(2), np.ones(5), 5, preview=True, reference=np.ones(2))
    return time.perf_counter() - start


if __name__ == "__main__":
    import sys

    print(f"MPC step kernel ready ({compile_step_kernel():.1f} s)", file=sys.stderr)
