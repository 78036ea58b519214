"""Robust state-feedback synthesis by LMIs for polytopic systems, and the critical-damage bisection of slide 83.

Convention: u = K x (so the closed loop is A + B K), K = Y X^-1 with X > 0 the inverse Lyapunov matrix (the "Q" of
talk slide 82; called X here to keep Q for the LQR state weight).

Families (all cvxpy, solved through :func:`aselib.control.lmi.solve_lmi`):

* quadratic stabilisation (Boyd et al. 1994, sec. 7.2; slide 82):
  A_i X + X A_i' + B_i Y + Y' B_i' < 0 at every vertex, with the initial-state LMI X >= x0 x0' (slide 82, eq. 45)
  and the actuator LMI [[X, Y'], [Y, rho^2 I]] >= 0 (eq. 46), which together keep ||u(t)||_2 <= rho for
  every t >= 0 from x(0) = x0 (the ellipsoid x' X^-1 x <= 1 is invariant and contains x0);
* guaranteed-cost control (Petersen & McFarlane 1994; Boyd et al. 1994, sec. 7.2.2): with weights Qw, Rw,
  [[A_i X + X A_i' + B_i Y + Y' B_i', X Qw^1/2, Y' Rw^1/2], [., -I, 0], [., 0, -I]] < 0 at every vertex gives
  J = int x'Qw x + u'Rw u dt <= x0' X^-1 x0 for every plant in the polytope;
* guaranteed cost with robust pole placement: the closed-loop eigenvalues of every vertex in an LMI region
  (Chilali & Gahinet, IEEE TAC 41(3), 1996): :class:`HalfPlane`, :class:`Disk`, :class:`Sector`, with the same X;
* LQR on one plant (:func:`lqr`, python-control's Riccati solver).

A strict LMI F < 0 is imposed as F <= -margin I. Every gain accepted by :func:`critical_damage` is verified
afterwards (:func:`verify_gain`): closed-loop eigenvalues on a dense grid of the damage degree and, when an actuator
limit is given, the input bound in a simulation from x0 at both vertices.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import cvxpy as cp
import numpy as np
import scipy.linalg

from aselib.dynamics.divergence import SimulationDiverged
from aselib.control.lmi import DEFAULT_SOLVER, Bisection, LmiInfeasible, LmiSolution, LmiSolverFailure, bisect_max, \
    solve_lmi, sym

METHODS = ("lqr", "qs", "gcc", "gcc_pp")
#: explicit solver tolerances used when the caller gives none (Clarabel's defaults stalled at 'AlmostSolved' on
#: the guaranteed-cost LMIs; SCS's default 1e-4 accepted gains on the wrong side of the boundary; one thread so
#: that results do not depend on the machine)
SOLVER_SETTINGS = {"CLARABEL": {"tol_gap_abs": 1e-6, "tol_gap_rel": 1e-6, "tol_feas": 1e-7, "max_threads": 1},
                   "SCS": {"eps_abs": 1e-6, "eps_rel": 1e-6, "max_iters": 20000}}
LQR_CRITERIA = ("lyapunov", "eigenvalue")


# -- LMI regions (Chilali & Gahinet 1996) ----------------------------------------------------------------------
@dataclass(frozen=True)
class HalfPlane:
    """Re(s) < -alpha (decay rate at least alpha).

    Attributes
    ----------
    alpha : float
        Minimum decay rate, 1/s.
    """

    alpha: float

    def contains(self, s) -> bool:
        """Whether every point s lies in the region.

        Parameters
        ----------
        s : complex or array_like
            Eigenvalue(s).

        Returns
        -------
        bool
            True if every point lies strictly inside.
        """
        return bool(np.all(np.real(s) < -self.alpha))

    def lmi(self, X, M):
        """L (x) X + M (x) (A X + B Y) + M' (x) (.)' with L = 2 alpha, M = 1.

        Parameters
        ----------
        X : cvxpy.Variable, shape (n, n)
            The inverse Lyapunov matrix.
        M : cvxpy.Expression, shape (n, n)
            A X + B Y.

        Returns
        -------
        cvxpy.Expression
            The region's matrix, imposed negative definite by the caller.
        """
        return sym(M + M.T) + 2 * self.alpha * X


@dataclass(frozen=True)
class Disk:
    """|s - center| < radius (center real).

    Attributes
    ----------
    center : float
        Real centre, 1/s.
    radius : float
        Radius, 1/s; positive.

    Raises
    ------
    ValueError
        On construction, for a non-positive radius.
    """

    center: float
    radius: float

    def __post_init__(self):
        if not self.radius > 0:
            raise ValueError(f"disk radius must be positive, got {self.radius}")

    def contains(self, s) -> bool:
        """Whether every point s lies in the disk.

        Parameters
        ----------
        s : complex or array_like
            Eigenvalue(s).

        Returns
        -------
        bool
            True if every point lies strictly inside.
        """
        return bool(np.all(np.abs(np.asarray(s) - self.center) < self.radius))

    def lmi(self, X, M):
        """[[-r X, -c X + M], [-c X + M', -r X]] (L = [[-r, -c], [-c, -r]], M = [[0, 1], [0, 0]]).

        Parameters
        ----------
        X : cvxpy.Variable, shape (n, n)
            The inverse Lyapunov matrix.
        M : cvxpy.Expression, shape (n, n)
            A X + B Y.

        Returns
        -------
        cvxpy.Expression
            The region's matrix, imposed negative definite by the caller.
        """
        c, r = self.center, self.radius
        return cp.bmat([[-r * X, M - c * X], [M.T - c * X, -r * X]])


@dataclass(frozen=True)
class Sector:
    """|Im s| < -Re(s) tan(theta): a cone about the negative real axis, damping ratio > cos(theta).

    Attributes
    ----------
    theta : float
        Half-angle, rad, in (0, pi/2).

    Raises
    ------
    ValueError
        On construction, for theta outside (0, pi/2).
    """

    theta: float

    def __post_init__(self):
        if not 0 < self.theta < math.pi / 2:
            raise ValueError(f"sector half-angle must be in (0, pi/2), got {self.theta}")

    @classmethod
    def min_damping(cls, zeta: float) -> "Sector":
        """The sector of damping ratio greater than `zeta` (theta = acos(zeta)).

        Parameters
        ----------
        zeta : float
            Minimum damping ratio, in (0, 1).

        Returns
        -------
        Sector
            The region.

        Raises
        ------
        ValueError
            If zeta is outside (0, 1).
        """
        if not 0 < zeta < 1:
            raise ValueError(f"minimum damping ratio must be in (0, 1), got {zeta}")
        return cls(math.acos(zeta))

    def contains(self, s) -> bool:
        """Whether every point s lies in the sector.

        Parameters
        ----------
        s : complex or array_like
            Eigenvalue(s).

        Returns
        -------
        bool
            True if every point lies strictly inside.
        """
        s = np.asarray(s)
        return bool(np.all(np.abs(s.imag) < -s.real * math.tan(self.theta)))

    def lmi(self, X, M):
        """[[sin t (M + M'), cos t (M - M')], [cos t (M' - M), sin t (M + M')]].

        Parameters
        ----------
        X : cvxpy.Variable, shape (n, n)
            The inverse Lyapunov matrix.
        M : cvxpy.Expression, shape (n, n)
            A X + B Y.

        Returns
        -------
        cvxpy.Expression
            The region's matrix, imposed negative definite by the caller.
        """
        st, ct = math.sin(self.theta), math.cos(self.theta)
        return cp.bmat([[st * (M + M.T), ct * (M - M.T)], [ct * (M.T - M), st * (M + M.T)]])


# -- results ------------------------------------------------------------------------------------------------
@dataclass
class StateFeedbackDesign:
    """A state-feedback gain u = K x and the LMI certificate that produced it.

    Attributes
    ----------
    method : str
        ``"lqr"``, ``"qs"``, ``"gcc"``, ``"gcc_pp"`` or ``"pole_placement"``.
    K : numpy.ndarray, shape (m, n)
        The gain, u = K x.
    X : numpy.ndarray or None
        Inverse Lyapunov matrix (physical units).
    Y : numpy.ndarray or None
        Y = K X.
    cost_bound : float or None
        Guaranteed-cost bound on J (gamma when minimised, 1 when fixed); None for quadratic stabilisation.
    solution : aselib.control.lmi.LmiSolution or None
        Solver status and timing.
    P : numpy.ndarray or None
        LQR: the Riccati solution.
    """

    method: str
    K: np.ndarray
    X: np.ndarray | None = None
    Y: np.ndarray | None = None
    cost_bound: float | None = None
    solution: LmiSolution | None = None
    P: np.ndarray | None = None        # LQR: Riccati solution


@dataclass
class Verification:
    """Outcome of :func:`verify_gain`.

    Attributes
    ----------
    ok : bool
        Whether the gain passed.
    max_real_eigenvalue : float
        Largest closed-loop real part over the grid, 1/s.
    worst_mu : float
        Damage degree where it occurs.
    max_input_norm : float or None
        max_t ||K x(t)||_2 in the simulations (when an actuator limit was checked).
    reason : str
        ``"verified"`` or why the gain was rejected.
    """

    ok: bool
    max_real_eigenvalue: float
    worst_mu: float
    max_input_norm: float | None
    reason: str


@dataclass
class CriticalDamage:
    """Largest damage degree a method tolerates (slide 83), with the verified design found there.

    Attributes
    ----------
    method : str
        The method.
    mu : float
        The critical damage degree found.
    upper : float
        Upper end of the final bisection bracket.
    design : StateFeedbackDesign or None
        The design accepted at `mu`.
    verification : Verification or None
        Its verification.
    bisection : aselib.control.lmi.Bisection
        Every trial with its reason.
    criterion : str
        The acceptance criterion (the method, or ``"lqr/<criterion>"``).
    """

    method: str
    mu: float
    upper: float
    design: StateFeedbackDesign | None
    verification: Verification | None
    bisection: Bisection
    criterion: str


# -- building blocks --------------------------------------------------------------------------------------------
def _as_vertices(vertices):
    out = []
    for index, vertex in enumerate(vertices):
        if len(vertex) != 2:
            raise ValueError(f"vertex {index} must be a pair (A, B)")
        A, B = (np.asarray(v, float) if not isinstance(v, cp.Expression) else v for v in vertex)
        out.append((A, B))
    if not out:
        raise ValueError("at least one vertex (A, B) is needed")
    n, m = out[0][1].shape
    for index, (A, B) in enumerate(out):
        if A.shape != (n, n) or B.shape != (n, m):
            raise ValueError(f"vertex {index}: A must be {n}x{n} and B {n}x{m}, got {A.shape} and {B.shape}")
        for name, M in (("A", A), ("B", B)):
            if isinstance(M, np.ndarray) and not np.all(np.isfinite(M)):
                raise ValueError(f"vertex {index}: {name} has non-finite entries")
    return out, n, m


def _check_weights(Qw, Rw, n, m):
    Qw, Rw = np.asarray(Qw, float), np.asarray(Rw, float)
    if Qw.shape != (n, n) or Rw.shape != (m, m):
        raise ValueError(f"weights must be {n}x{n} and {m}x{m}, got {Qw.shape} and {Rw.shape}")
    if not (np.all(np.isfinite(Qw)) and np.all(np.isfinite(Rw))):
        raise ValueError("weights have non-finite entries")
    if np.min(np.linalg.eigvalsh(sym(Qw))) < -1e-12 or np.min(np.linalg.eigvalsh(sym(Rw))) <= 0:
        raise ValueError("weights must be Qw >= 0 and Rw > 0")
    return Qw, Rw


def _check_x0_rho(x0, rho, n):
    if x0 is not None:
        x0 = np.asarray(x0, float).reshape(-1)
        if x0.shape != (n,) or not np.all(np.isfinite(x0)) or not np.any(x0):
            raise ValueError(f"x0 must be a finite non-zero vector of length {n}")
    if rho is not None:
        if x0 is None:
            raise ValueError("an actuator limit rho needs the initial state x0 (slide 82, eqs. 45-46)")
        if not (np.isscalar(rho) and math.isfinite(rho) and rho > 0):
            raise ValueError(f"actuator limit rho must be a positive finite number, got {rho!r}")
        rho = float(rho)
    return x0, rho


class _LmiProblem:
    """The cvxpy problem of one method on a list of vertices (constants or expressions in a cvxpy Parameter).

    x0 is normalised to unit length inside (X, Y and rho scale with |x0|^2 and |x0|, the weights with |x0|^2, so
    that X is O(1) whatever the units); K = Y X^-1 is unaffected. With an actuator limit, Y = (rho/|x0|) Z so
    that Z is O(1) too.

    Feasibility problems are solved in the strictly feasible form of LMI-Lab's feasp: maximise t subject to
    F_i(X, Y) <= -t I for the strict LMIs, with X <= x_max I; feasible iff t* >= margin. The problem itself is
    then always feasible, and an infeasible trial is an 'optimal' solve with t* < margin: Clarabel stalled with a
    NumericalError on the plain form near the boundary.
    """

    def __init__(self, vertices, n, m, *, method, x0=None, rho=None, Qw=None, Rw=None, regions=(),
                 margin=1e-6, minimize_cost=False, x_max=1e3):
        if not (math.isfinite(margin) and margin > 0):
            raise ValueError(f"LMI margin must be positive, got {margin!r}")
        self.n, self.m, self.method, self.margin = n, m, method, margin
        self.scale = float(np.linalg.norm(x0)) if x0 is not None else 1.0
        if minimize_cost and method != "qs":
            # cost minimisation: scale so that the normalised weights are O(1) (with |x0| the bound was 0.3 %
            # high on the B747 at status 'optimal'; tests/control/test_robust_lmi.py checks it against the Riccati cost)
            self.scale = 1.0 / math.sqrt(max(np.max(np.linalg.eigvalsh(Qw)), np.max(np.linalg.eigvalsh(Rw))))
        X = cp.Variable((n, n), symmetric=True)
        self.y_scale = rho / self.scale if rho is not None else 1.0
        Z = cp.Variable((m, n))
        Y = self.y_scale * Z
        I_n = np.eye(n)
        self.t = None if minimize_cost else cp.Variable()
        strict = margin if minimize_cost else self.t
        cons = [X >> margin * I_n]
        if not minimize_cost:
            cons.append(X << x_max * I_n)      # bounds t* in the max-margin form
        if self.t is not None:
            cons.append(self.t <= 1.0)
        for A, B in vertices:
            M = A @ X + B @ Y
            if method == "qs":
                cons.append(sym(M + M.T) << -strict * I_n)
            else:
                s2 = self.scale**2
                Qh = scipy.linalg.sqrtm(s2 * Qw).real
                Rh = scipy.linalg.sqrtm(s2 * Rw).real
                big = cp.bmat([[M + M.T, X @ Qh, Y.T @ Rh],
                               [Qh @ X, -np.eye(n), np.zeros((n, m))],
                               [Rh @ Y, np.zeros((m, n)), -np.eye(m)]])
                # the strictness margin must stay small against the (normalised) weights, or it biases the bound
                w_scale = min(1.0, float(np.max(np.linalg.eigvalsh(s2 * Qw))), float(np.min(np.linalg.eigvalsh(s2 * Rw))))
                cons.append(sym(big) << -(strict * w_scale if minimize_cost else strict) * np.eye(2 * n + m))
            for region in regions:
                F = region.lmi(X, M)
                cons.append(sym(F) << -strict * np.eye(F.shape[0]))
        self.gamma = None
        if x0 is not None:
            xh = (x0 / self.scale).reshape(n, 1)
            if minimize_cost and method != "qs":
                self.gamma = cp.Variable()
                cons.append(cp.bmat([[cp.reshape(self.gamma, (1, 1), order="C"), xh.T], [xh, X]]) >> 0)
            else:
                cons.append(X - xh @ xh.T >> 0)                                   # slide 82, eq. (45)
        if rho is not None:
            # slide 82, eq. (46) [[X, Y'], [Y, rho^2 I]] >= 0, divided through by the scale of Y
            cons.append(sym(cp.bmat([[X, Z.T], [Z, np.eye(m)]])) >> 0)
        if self.gamma is not None:
            objective = cp.Minimize(self.gamma)
        elif self.t is not None:
            objective = cp.Maximize(self.t)
        else:
            objective = cp.Minimize(0)
        self.problem = cp.Problem(objective, cons)
        self.X, self.Z = X, Z

    def solve(self, solver, accept_inaccurate, **options) -> StateFeedbackDesign:
        solution = solve_lmi(self.problem, solver, accept_inaccurate=accept_inaccurate, **options)
        if self.t is not None and solution.feasible and not float(self.t.value) >= self.margin:
            raise LmiInfeasible(f"{solver}: LMIs infeasible: largest margin t* = {float(self.t.value):.3g} "
                                f"< {self.margin:g}")
        return self.extract(solution)

    def inaccurate_candidate(self, solver) -> StateFeedbackDesign | None:
        """After an 'optimal_inaccurate' status: the returned (X, Y) as a candidate to verify, else None."""
        if self.problem.status != cp.OPTIMAL_INACCURATE:
            return None
        if self.t is not None and not (self.t.value is not None and float(self.t.value) >= self.margin):
            return None
        solution = LmiSolution(self.problem.status, None, solver, float("nan"))
        try:
            return self.extract(solution)
        except (LmiSolverFailure, np.linalg.LinAlgError):
            return None

    def extract(self, solution) -> StateFeedbackDesign:
        solver = solution.solver
        X, Y = self.X.value, self.Z.value
        Y = None if Y is None else self.y_scale * Y
        if X is None or Y is None or not (np.all(np.isfinite(X)) and np.all(np.isfinite(Y))):
            raise LmiSolverFailure(f"{solver}: status {solution.status} but no finite X, Y returned")
        X = 0.5 * (X + X.T)
        K = np.linalg.solve(X.T, Y.T).T                                           # K = Y X^-1
        s2 = self.scale**2
        cost = None
        if self.method != "qs":
            cost = float(self.gamma.value) * 1.0 if self.gamma is not None else 1.0
        return StateFeedbackDesign(self.method, K, X * s2, Y * s2, cost, solution)


# -- public synthesis functions -------------------------------------------------------------------------------
def quadratic_stabilization(vertices, *, x0=None, rho=None, margin: float = 1e-6, solver: str = DEFAULT_SOLVER,
                            accept_inaccurate: bool = False, **solver_options) -> StateFeedbackDesign:
    """One gain K = Y X^-1 that quadratically stabilises every vertex (slide 82, Boyd et al. 1994 sec. 7.2).

    With `x0` (and `rho`), the LMIs (45) X >= x0 x0' (and (46) [[X, Y'], [Y, rho^2 I]] >= 0) are added, so that
    ||K x(t)||_2 <= rho from x(0) = x0 for every plant of the polytope.

    Parameters
    ----------
    vertices : sequence of (A, B)
        Polytope vertices, A n x n and B n x m (finite; cvxpy expressions allowed).
    x0 : array_like, shape (n,), optional
        Initial state (non-zero).
    rho : float, optional
        Actuator limit on ||u||_2; needs x0.
    margin : float, optional
        Required strictness margin t* of the LMIs. Default 1e-6.
    solver : str, optional
        cvxpy solver. Default `DEFAULT_SOLVER`.
    accept_inaccurate : bool, optional
        Accept an inaccurate solve (the caller verifies the gain). Default False.
    **solver_options
        Passed to the solver.

    Returns
    -------
    StateFeedbackDesign
        K, X, Y.

    Raises
    ------
    ValueError
        For malformed vertices, a bad x0, or rho without x0 or not positive.
    aselib.control.lmi.LmiInfeasible
        If the LMIs are infeasible.
    aselib.control.lmi.LmiSolverFailure
        On a solver failure or an inaccurate status (unless accepted).
    """
    verts, n, m = _as_vertices(vertices)
    x0, rho = _check_x0_rho(x0, rho, n)
    problem = _LmiProblem(verts, n, m, method="qs", x0=x0, rho=rho, margin=margin)
    return problem.solve(solver, accept_inaccurate, **solver_options)


def guaranteed_cost(vertices, Qw, Rw, *, x0, rho=None, regions=(), minimize: bool = True, margin: float = 1e-6,
                    solver: str = DEFAULT_SOLVER, accept_inaccurate: bool = False,
                    **solver_options) -> StateFeedbackDesign:
    """Guaranteed-cost state feedback for a polytope: J <= x0' X^-1 x0 for every vertex and every convex mix.

    `minimize=True`: the bound gamma >= x0' X^-1 x0 is minimised (`cost_bound` = gamma); `minimize=False`: the
    bound is fixed at 1 (X >= x0 x0'), the form used with the actuator LMI in the bisection. `regions` adds robust
    pole placement (Chilali & Gahinet 1996) with the same X.

    Parameters
    ----------
    vertices : sequence of (A, B)
        Polytope vertices, A n x n and B n x m (finite; cvxpy expressions allowed).
    Qw : array_like, shape (n, n)
        State weight, >= 0.
    Rw : array_like, shape (m, m)
        Input weight, > 0.
    x0 : array_like, shape (n,)
        Initial state (non-zero); required.
    rho : float, optional
        Actuator limit on ||u||_2 (only with ``minimize=False``).
    regions : sequence of HalfPlane, Disk or Sector, optional
        Pole regions for every vertex.
    minimize : bool, optional
        Minimise the cost bound. Default True.
    margin : float, optional
        Strictness margin. Default 1e-6.
    solver : str, optional
        cvxpy solver. Default `DEFAULT_SOLVER`.
    accept_inaccurate : bool, optional
        Accept an inaccurate solve. Default False.
    **solver_options
        Passed to the solver.

    Returns
    -------
    StateFeedbackDesign
        K, X, Y and the cost bound.

    Raises
    ------
    ValueError
        For malformed vertices or weights, a missing or bad x0, a bad rho, or ``minimize=True`` with rho.
    aselib.control.lmi.LmiInfeasible
        If the LMIs are infeasible.
    aselib.control.lmi.LmiSolverFailure
        On a solver failure or an inaccurate status (unless accepted).
    """
    verts, n, m = _as_vertices(vertices)
    x0, rho = _check_x0_rho(x0, rho, n)
    if x0 is None:
        raise ValueError("guaranteed-cost control needs the initial state x0 (the cost bound is x0' X^-1 x0)")
    Qw, Rw = _check_weights(Qw, Rw, n, m)
    if minimize and rho is not None:
        raise ValueError("minimize=True with an actuator limit is not supported: the limit needs X >= x0 x0'")
    method = "gcc_pp" if regions else "gcc"
    problem = _LmiProblem(verts, n, m, method=method, x0=x0, rho=rho, Qw=Qw, Rw=Rw, regions=tuple(regions),
                          margin=margin, minimize_cost=minimize)
    design = problem.solve(solver, accept_inaccurate, **solver_options)
    return design


def pole_placement(vertices, regions, *, margin: float = 1e-6, solver: str = DEFAULT_SOLVER,
                   **solver_options) -> StateFeedbackDesign:
    """A gain placing the closed-loop eigenvalues of every vertex in the intersection of LMI regions (C&G 1996).

    Parameters
    ----------
    vertices : sequence of (A, B)
        Polytope vertices, A n x n and B n x m (finite; cvxpy expressions allowed).
    regions : sequence of HalfPlane, Disk or Sector
        At least one region.
    margin : float, optional
        Strictness margin of the region LMIs. Default 1e-6.
    solver : str, optional
        cvxpy solver. Default `DEFAULT_SOLVER`.
    **solver_options
        Passed to :func:`aselib.control.lmi.solve_lmi`.

    Returns
    -------
    StateFeedbackDesign
        K, X, Y (method ``"pole_placement"``).

    Raises
    ------
    ValueError
        For malformed vertices or no region.
    aselib.control.lmi.LmiInfeasible
        If the LMIs are infeasible.
    aselib.control.lmi.LmiSolverFailure
        On a solver failure or an inaccurate status (unless accepted).
    """
    verts, n, m = _as_vertices(vertices)
    if not regions:
        raise ValueError("pole_placement needs at least one region")
    X = cp.Variable((n, n), symmetric=True)
    Y = cp.Variable((m, n))
    cons = [X >> np.eye(n)]                     # normalisation: the LMIs are homogeneous in (X, Y)
    for A, B in verts:
        M = A @ X + B @ Y
        for region in regions:
            F = region.lmi(X, M)
            cons.append(sym(F) << -margin * np.eye(F.shape[0]))
    problem = cp.Problem(cp.Minimize(cp.trace(X)), cons)
    solution = solve_lmi(problem, solver, **solver_options)
    K = np.linalg.solve(X.value.T, Y.value.T).T
    return StateFeedbackDesign("pole_placement", K, X.value, Y.value, None, solution)


def lqr(A, B, Qw, Rw) -> StateFeedbackDesign:
    """LQR state feedback u = K x, K = -R^-1 B' P (python-control / SLICOT Riccati solver).

    Parameters
    ----------
    A : array_like, shape (n, n)
        State matrix.
    B : array_like, shape (n, m)
        Input matrix.
    Qw : array_like, shape (n, n)
        State weight, >= 0.
    Rw : array_like, shape (m, m)
        Input weight, > 0.

    Returns
    -------
    StateFeedbackDesign
        K and the Riccati solution P (method ``"lqr"``).

    Raises
    ------
    ValueError
        For weights of the wrong shape, non-finite, or not Qw >= 0 and Rw > 0.
    """
    import control

    A, B = np.asarray(A, float), np.asarray(B, float)
    n, m = B.shape
    Qw, Rw = _check_weights(Qw, Rw, n, m)
    K, P, _ = control.lqr(A, B, Qw, Rw)
    return StateFeedbackDesign("lqr", -np.asarray(K), P=np.asarray(P))


# -- verification and simulation -----------------------------------------------------------------------------------
def _family_at(family, mu):
    return family.A - mu * family.dA, family.B - mu * family.dB


def closed_loop_growth_rates(family, K, mus) -> np.ndarray:
    """The growth rate of the closed loop at each damage degree: the largest real part of eig(A(mu) + B(mu) K).

    Parameters
    ----------
    family : object
        The damaged family x' = (A - mu dA) x + (B - mu dB) u: any object with arrays ``A``, ``B``, ``dA``, ``dB``
        (e.g. :class:`aselib.aircraft.transport.linear_model.DamagedFamily`).
    K : numpy.ndarray, shape (m, n)
        Gain, u = K x.
    mus : float or array_like
        Damage degrees.

    Returns
    -------
    numpy.ndarray
        One growth rate per damage degree, 1/s (negative: every mode decays).
    """
    # all damage degrees in one stacked call: numpy applies the same LAPACK/BLAS routine to each matrix of the
    # stack, so the rates equal the one-mu-at-a-time loop's bit for bit (tested), without its per-call overhead
    m = np.atleast_1d(np.asarray(mus, dtype=float))[:, None, None]
    A_cl = (family.A - m * family.dA) + (family.B - m * family.dB) @ K
    return np.linalg.eigvals(A_cl).real.max(axis=1)


def closed_loop_max_real(family, K, mus) -> tuple[float, float]:
    """max over mu in `mus` of the largest real part of eig(A(mu) + B(mu) K), and the mu where it occurs.

    Parameters
    ----------
    family : object
        The damaged family x' = (A - mu dA) x + (B - mu dB) u: any object with arrays ``A``, ``B``, ``dA``, ``dB``
        (e.g. :class:`aselib.aircraft.transport.linear_model.DamagedFamily`).
    K : numpy.ndarray, shape (m, n)
        Gain, u = K x.
    mus : float or array_like
        Damage degrees.

    Returns
    -------
    worst : float
        The largest real part, 1/s.
    mu : float
        Where it occurs.
    """
    mus = np.atleast_1d(mus)
    if mus.size == 0:
        return -np.inf, float("nan")
    rates = closed_loop_growth_rates(family, K, mus)
    worst = int(np.argmax(rates))     # the first of equal maxima, as the scan that kept the larger value gave
    return float(rates[worst]), float(mus[worst])


def linear_response(A_cl, x0, t_end: float, n_steps: int = 2000):
    """x(t) of x' = A_cl x on a uniform grid by the exact discretisation exp(A_cl dt).

    Parameters
    ----------
    A_cl : numpy.ndarray, shape (n, n)
        Closed-loop state matrix.
    x0 : array_like, shape (n,)
        Initial state.
    t_end : float
        Final time, s.
    n_steps : int, optional
        Number of steps. Default 2000.

    Returns
    -------
    t : numpy.ndarray, shape (n_steps + 1,)
        Times, s.
    x : numpy.ndarray, shape (n_steps + 1, n)
        States.
    """
    dt = t_end / n_steps
    Phi = scipy.linalg.expm(A_cl * dt)
    x = np.empty((n_steps + 1, len(x0)))
    x[0] = x0
    for k in range(n_steps):
        x[k + 1] = Phi @ x[k]
    return np.linspace(0.0, t_end, n_steps + 1), x


def verify_gain(family, K, mu: float, *, x0=None, rho=None, n_grid: int = 101, stability_tol: float = 1e-9,
                input_tol: float = 1e-3, t_end: float | None = None) -> Verification:
    """Check a gain on the family A - m dA, B - m dB for m in [0, mu].

    Eigenvalues on `n_grid` points (both vertices included) must have Re < -stability_tol; with `rho`,
    max_t ||K x(t)||_2 <= rho (1 + input_tol) in the linear closed loop from x0 at both vertices (what LMIs 45-46
    guarantee).

    Parameters
    ----------
    family : object
        The damaged family x' = (A - mu dA) x + (B - mu dB) u: any object with arrays ``A``, ``B``, ``dA``, ``dB``
        (e.g. :class:`aselib.aircraft.transport.linear_model.DamagedFamily`).
    K : numpy.ndarray, shape (m, n)
        Gain, u = K x.
    mu : float
        Largest damage degree checked.
    x0 : array_like, optional
        Initial state; needed with `rho`.
    rho : float, optional
        Actuator limit to check.
    n_grid : int, optional
        Points of the mu grid. Default 101.
    stability_tol : float, optional
        Required stability margin, 1/s. Default 1e-9.
    input_tol : float, optional
        Relative tolerance on the input bound. Default 1e-3.
    t_end : float, optional
        Simulation horizon, s; default min(2000, 10 / decay rate).

    Returns
    -------
    Verification
        Whether the gain passed, and why not.

    Raises
    ------
    ValueError
        If `rho` is given without `x0`.
    """
    mus = np.linspace(0.0, mu, n_grid) if mu > 0 else np.array([0.0])
    worst, where = closed_loop_max_real(family, K, mus)
    if not worst < -stability_tol:
        return Verification(False, worst, where, None, f"closed loop unstable at mu={where:.4g} (Re {worst:.3g})")
    max_u = None
    if rho is not None:
        if x0 is None:
            raise ValueError("verifying the actuator bound needs x0")
        horizon = t_end if t_end is not None else min(2000.0, 10.0 / max(-worst, 1e-3))
        max_u = 0.0
        for m_ in (0.0, mu):
            A, B = _family_at(family, m_)
            _, x = linear_response(A + B @ K, np.asarray(x0, float), horizon, 4000)
            max_u = max(max_u, float(np.max(np.linalg.norm(x @ K.T, axis=1))))
        if max_u > rho * (1 + input_tol):
            return Verification(False, worst, where, max_u,
                                f"input norm {max_u:.4g} exceeds rho = {rho:.4g} in simulation from x0")
    return Verification(True, worst, where, max_u, "verified")


@dataclass
class SimulationResult:
    """A state-feedback simulation of :func:`simulate_state_feedback`.

    Attributes
    ----------
    t : numpy.ndarray, shape (N,)
        Times, s.
    x : numpy.ndarray, shape (N, n)
        States (NaN after a divergence).
    u : numpy.ndarray, shape (N, m)
        Inputs (saturated if a limit was given).
    diverged : bool
        Whether |x| exceeded the divergence bound.
    """
    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    diverged: bool


def simulate_state_feedback(A, B, K, x0, t, *, u_limit=None, divergence_bound: float = 1e30,
                            allow_divergence: bool = False) -> SimulationResult:
    """x' = A x + B sat(K x) from x0 on the time grid t (scipy solve_ivp, RK45, rtol 1e-8).

    If |x| exceeds `divergence_bound` the run stops there.

    Parameters
    ----------
    A : array_like, shape (n, n)
        State matrix.
    B : array_like, shape (n, m)
        Input matrix.
    K : array_like, shape (m, n)
        Gain, u = K x.
    x0 : array_like, shape (n,)
        Initial state.
    t : array_like
        Output time grid, s.
    u_limit : float or array_like, optional
        Per-input saturation (scalar or vector); None = linear.
    divergence_bound : float, optional
        Norm of x at which the run stops. Default 1e30.
    allow_divergence : bool, optional
        Return a diverged run (``diverged`` True, the rest of the trajectory NaN) instead of raising. Default False.

    Returns
    -------
    SimulationResult
        States, inputs and whether the run diverged.

    Raises
    ------
    aselib.dynamics.divergence.SimulationDiverged
        If the run diverges and `allow_divergence` is False.
    """
    from scipy.integrate import solve_ivp

    A, B, K = (np.asarray(M, float) for M in (A, B, K))
    t = np.asarray(t, float)
    lim = None if u_limit is None else np.broadcast_to(np.asarray(u_limit, float), (B.shape[1],))

    def control(x):
        u = K @ x
        return u if lim is None else np.clip(u, -lim, lim)

    def rhs(_, x):
        return A @ x + B @ control(x)

    def blow_up(_, x):
        return np.linalg.norm(x) - divergence_bound
    blow_up.terminal = True

    sol = solve_ivp(rhs, (t[0], t[-1]), np.asarray(x0, float), t_eval=t, rtol=1e-8, atol=1e-10,
                    events=blow_up, method="RK45")
    x = np.full((len(t), len(x0)), np.nan)
    x[: sol.y.shape[1]] = sol.y.T
    diverged = sol.status == 1
    if diverged and not allow_divergence:
        raise SimulationDiverged(f"closed loop diverged (|x| > {divergence_bound:g}) at t = {sol.t[-1]:.3g} s")
    u = np.array([control(xi) if np.all(np.isfinite(xi)) else np.full(B.shape[1], np.nan) for xi in x])
    return SimulationResult(t, x, u, diverged)


# -- the critical damage degree (slide 83) -------------------------------------------------------------------------
class DamageFamilyLmi:
    """The LMIs of one method on the two-vertex polytope {(A, B), (A - mu dA, B - mu dB)}, mu a cvxpy Parameter.

    Built once, re-solved for each trial mu of the bisection (slides 82-83).

    Parameters
    ----------
    family : object
        The damaged family x' = (A - mu dA) x + (B - mu dB) u: any object with arrays ``A``, ``B``, ``dA``, ``dB``
        (e.g. :class:`aselib.aircraft.transport.linear_model.DamagedFamily`).
    method : {"qs", "gcc", "gcc_pp"}
        Quadratic stabilisation, guaranteed cost, or guaranteed cost with pole placement.
    x0 : array_like, optional
        Initial state; required for "gcc" and "gcc_pp".
    rho : float, optional
        Actuator limit; needs x0.
    Qw, Rw : array_like, optional
        Weights; required for "gcc" and "gcc_pp".
    regions : sequence, optional
        Pole regions; required for (and only for) "gcc_pp".
    margin : float, optional
        Strictness margin. Default 1e-6.

    Raises
    ------
    ValueError
        For an unknown method, missing x0 or weights, regions given or missing against the method, or bad input.
    """

    def __init__(self, family, method, *, x0=None, rho=None, Qw=None, Rw=None, regions=(), margin=1e-6):
        if method not in ("qs", "gcc", "gcc_pp"):
            raise ValueError(f"unknown LMI method {method!r}; expected one of qs, gcc, gcc_pp")
        n, m = family.B.shape
        x0, rho = _check_x0_rho(x0, rho, n)
        if method != "qs":
            if x0 is None:
                raise ValueError(f"method {method!r} needs x0")
            Qw, Rw = _check_weights(Qw, Rw, n, m)
        if method == "gcc_pp" and not regions:
            raise ValueError("method 'gcc_pp' needs at least one pole region")
        if method != "gcc_pp" and regions:
            raise ValueError(f"method {method!r} takes no pole regions (use 'gcc_pp')")
        self.family, self.x0, self.rho = family, x0, rho
        self.mu = cp.Parameter(nonneg=True, value=0.0)
        vertices = [(family.A, family.B), (family.A - self.mu * family.dA, family.B - self.mu * family.dB)]
        self._problem = _LmiProblem(vertices, n, m, method=method, x0=x0, rho=rho, Qw=Qw, Rw=Rw,
                                    regions=tuple(regions), margin=margin)

    def solve(self, mu, solver=DEFAULT_SOLVER, accept_inaccurate=False, **options) -> StateFeedbackDesign:
        """Solve the LMIs at damage degree `mu`.

        Parameters
        ----------
        mu : float
            Damage degree, in [0, 1].
        solver : str, optional
            cvxpy solver. Default `DEFAULT_SOLVER`.
        accept_inaccurate : bool, optional
            Accept an inaccurate solve. Default False.
        **options
            Solver settings.

        Returns
        -------
        StateFeedbackDesign
            The gain and certificate.

        Raises
        ------
        ValueError
            If mu is outside [0, 1].
        aselib.control.lmi.LmiInfeasible
            If the LMIs are infeasible.
        aselib.control.lmi.LmiSolverFailure
            On a solver failure or an inaccurate status (unless accepted).
        """
        if not (np.isscalar(mu) and math.isfinite(mu) and 0 <= mu <= 1):
            raise ValueError(f"damage degree mu must be in [0, 1], got {mu!r}")
        self.mu.value = float(mu)
        return self._problem.solve(solver, accept_inaccurate, **options)

    def inaccurate_candidate(self, solver) -> StateFeedbackDesign | None:
        """After an 'optimal_inaccurate' status: the returned (X, Y) as a candidate to verify, else None.

        Parameters
        ----------
        solver : str
            The solver that was used (recorded in the design).

        Returns
        -------
        StateFeedbackDesign or None
            The candidate design, or None if the last status was not optimal_inaccurate or its values are unusable.
        """
        return self._problem.inaccurate_candidate(solver)


def lqr_tolerance_check(family, design: StateFeedbackDesign, mu: float, criterion: str = "lyapunov",
                        n_grid: int = 101) -> tuple[bool, str]:
    """Whether the healthy-plant LQR gain still 'works' at damage mu.

    criterion 'lyapunov': the healthy Riccati function x'Px still decreases on the damaged plant,
    (A(mu) + B(mu)K)'P + P(A(mu) + B(mu)K) < 0 (affine in mu, so the vertex decides);
    criterion 'eigenvalue': A(m) + B(m) K Hurwitz for every m of an n_grid-point grid on [0, mu].

    Parameters
    ----------
    family : object
        The damaged family x' = (A - mu dA) x + (B - mu dB) u: any object with arrays ``A``, ``B``, ``dA``, ``dB``
        (e.g. :class:`aselib.aircraft.transport.linear_model.DamagedFamily`).
    design : StateFeedbackDesign
        The LQR design (K and P).
    mu : float
        Damage degree.
    criterion : {"lyapunov", "eigenvalue"}, optional
        Default ``"lyapunov"``.
    n_grid : int, optional
        Grid points for the eigenvalue criterion. Default 101.

    Returns
    -------
    ok : bool
        Whether the gain works at mu.
    reason : str
        The number the decision rests on.

    Raises
    ------
    ValueError
        For an unknown criterion.
    """
    if criterion not in LQR_CRITERIA:
        raise ValueError(f"unknown LQR criterion {criterion!r}; expected one of {', '.join(LQR_CRITERIA)}")
    K, P = design.K, design.P
    if criterion == "lyapunov":
        A, B = _family_at(family, mu)
        Acl = A + B @ K
        worst = float(np.max(np.linalg.eigvalsh(sym(Acl.T @ P + P @ Acl))))
        return worst < 0, f"max eig of Lyapunov derivative {worst:.3g}"
    worst, where = closed_loop_max_real(family, K, np.linspace(0.0, mu, n_grid))
    return worst < 0, f"max Re eig {worst:.3g} at mu={where:.4g}"


def lqr_lyapunov_limit(family, design: StateFeedbackDesign) -> float:
    """Closed form of the 'lyapunov' criterion: the largest mu with N - mu L1 > 0.

    N = -(Acl0'P + P Acl0), L1 = -(D'P + P D), D = dA + dB K: mu* = 1 / lambda_max(N^-1/2 L1 N^-1/2) (inf if that is
    <= 0).

    Parameters
    ----------
    family : object
        The damaged family x' = (A - mu dA) x + (B - mu dB) u: any object with arrays ``A``, ``B``, ``dA``, ``dB``
        (e.g. :class:`aselib.aircraft.transport.linear_model.DamagedFamily`).
    design : StateFeedbackDesign
        The LQR design (K and P).

    Returns
    -------
    float
        mu*, possibly inf.
    """
    K, P = design.K, design.P
    Acl0 = family.A + family.B @ K
    D = family.dA + family.dB @ K
    N = -sym(Acl0.T @ P + P @ Acl0)
    L1 = -sym(D.T @ P + P @ D)
    Ni = np.linalg.inv(scipy.linalg.sqrtm(N).real)
    lam = float(np.max(np.linalg.eigvalsh(sym(Ni @ L1 @ Ni))))
    return 1.0 / lam if lam > 0 else float("inf")


def critical_damage(family, method: str, *, x0=None, rho=None, Qw=None, Rw=None, regions=(),
                    lqr_criterion: str = "lyapunov", tol: float = 1e-3, solver: str = DEFAULT_SOLVER,
                    margin: float = 1e-6, n_grid: int = 101, upper: float = 1.0, **solver_options) -> CriticalDamage:
    """The largest damage degree mu in [0, upper] a method tolerates, by bisection (slide 83, :func:`bisect_max`).

    'qs', 'gcc', 'gcc_pp': a trial mu is accepted only when the LMIs are solved (status optimal, or inaccurate
    and then only if the gain passes :func:`verify_gain`) and the gain passes verification (eigenvalues on a
    dense mu grid, the actuator bound in simulation from x0, the pole regions at both vertices); an infeasible,
    errored or unverified solve is a rejection with its reason recorded in `bisection.trials`. 'lqr': one LQR design
    on the healthy plant (Qw, Rw), tested by `lqr_criterion` (:func:`lqr_tolerance_check`).

    Parameters
    ----------
    family : object
        The damaged family x' = (A - mu dA) x + (B - mu dB) u: any object with arrays ``A``, ``B``, ``dA``, ``dB``
        (e.g. :class:`aselib.aircraft.transport.linear_model.DamagedFamily`).
    method : {"lqr", "qs", "gcc", "gcc_pp"}
        The method.
    x0 : array_like, optional
        Initial state (required for "gcc", "gcc_pp"; with `rho`).
    rho : float, optional
        Actuator limit on ||u||_2.
    Qw, Rw : array_like, optional
        Weights (required for "lqr", "gcc", "gcc_pp").
    regions : sequence, optional
        Pole regions ("gcc_pp").
    lqr_criterion : {"lyapunov", "eigenvalue"}, optional
        Criterion of the "lqr" method. Default ``"lyapunov"``.
    tol : float, optional
        Bisection tolerance on mu. Default 1e-3.
    solver : str, optional
        cvxpy solver. Default `DEFAULT_SOLVER`.
    margin : float, optional
        Strictness margin. Default 1e-6.
    n_grid : int, optional
        Points of the verification grid. Default 101.
    upper : float, optional
        Upper end of the search, in (0, 1]. Default 1.
    **solver_options
        Solver settings; default `SOLVER_SETTINGS` for the solver.

    Returns
    -------
    CriticalDamage
        mu, the design and verification there, and the bisection trials.

    Raises
    ------
    ValueError
        For an unknown method or criterion, an upper end outside (0, 1], non-finite family matrices, or bad input.
    aselib.control.lmi.LmiInfeasible
        If mu = 0 itself fails.
    """
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r}; expected one of {', '.join(METHODS)}")
    if not (math.isfinite(upper) and 0 < upper <= 1):
        raise ValueError(f"upper end of the damage search must be in (0, 1], got {upper!r}")
    for name, M in (("A", family.A), ("B", family.B), ("dA", family.dA), ("dB", family.dB)):
        if not np.all(np.isfinite(M)):
            raise ValueError(f"family matrix {name} has non-finite entries")
    if method == "lqr":
        if lqr_criterion not in LQR_CRITERIA:
            raise ValueError(f"unknown LQR criterion {lqr_criterion!r}; expected one of {', '.join(LQR_CRITERIA)}")
        design = lqr(family.A, family.B, Qw, Rw)
        result = bisect_max(lambda mu: lqr_tolerance_check(family, design, mu, lqr_criterion, n_grid),
                            0.0, upper, tol)
        mus = np.linspace(0.0, result.value, n_grid)
        worst, where = closed_loop_max_real(family, design.K, mus)
        ver = Verification(worst < 0, worst, where, None, "closed loop eigenvalues on [0, mu]")
        return CriticalDamage(method, result.value, result.upper, design, ver, result, f"lqr/{lqr_criterion}")

    solver_options = solver_options or dict(SOLVER_SETTINGS.get(solver, {}))
    lmis = DamageFamilyLmi(family, method, x0=x0, rho=rho, Qw=Qw, Rw=Rw, regions=regions, margin=margin)
    accepted: dict[float, tuple[StateFeedbackDesign, Verification]] = {}

    def feasible(mu):
        try:
            design = lmis.solve(mu, solver, **solver_options)
            how = "optimal"
        except LmiInfeasible as exc:
            return False, f"infeasible: {exc}"
        except LmiSolverFailure as exc:
            design = lmis.inaccurate_candidate(solver)     # no re-solve: verify what the solver returned
            if design is None:
                return False, f"solver failure, not feasible: {exc}"
            how = "optimal_inaccurate"
        ver = verify_gain(family, design.K, mu, x0=x0, rho=rho, n_grid=n_grid)
        if not ver.ok:
            return False, f"{how}, gain rejected: {ver.reason}"
        for region in regions:
            for m_ in (0.0, mu):
                A, B = _family_at(family, m_)
                if not region.contains(np.linalg.eigvals(A + B @ design.K)):
                    return False, f"{how}, gain rejected: eigenvalues outside {region} at mu={m_:.4g}"
        accepted[mu] = (design, ver)
        return True, f"{how}, verified"

    result = bisect_max(feasible, 0.0, upper, tol)
    design, ver = accepted[result.value]
    return CriticalDamage(method, result.value, result.upper, design, ver, result, method)


# -- knob sweeps and calibration (for the unknowns the source omits) ---------------------------------------------
@dataclass
class KnobSweep:
    """Critical damage of one method against one design knob the source does not give.

    Attributes
    ----------
    method : str
        The method.
    knob : str
        Name of the knob.
    values : numpy.ndarray
        Knob values.
    mu : numpy.ndarray
        Critical damage at each value (NaN where the mu = 0 design is infeasible).
    reasons : list of str
        ``"ok"`` or the infeasibility message, per value.
    """

    method: str
    knob: str
    values: np.ndarray
    mu: np.ndarray
    reasons: list = field(default_factory=list)


def sweep_critical_damage(family, method: str, knob: str, values, make_kwargs, *, mapper=None,
                          **common) -> KnobSweep:
    """critical_damage(family, method, **make_kwargs(v), **common) for each knob value v.

    A value whose mu = 0 design is itself infeasible gives NaN (reason kept); any other error propagates.

    Parameters
    ----------
    family : object
        The damaged family (A, B, dA, dB).
    method : str
        The method.
    knob : str
        Name of the knob (for the record).
    values : array_like
        Non-empty finite 1-D knob values.
    make_kwargs : callable
        ``make_kwargs(value) -> dict`` of keyword arguments of :func:`critical_damage`.
    mapper : callable, optional
        ``mapper(func, cases) -> list`` that maps the one-value computation over the values in order (e.g.
        ``aselib.pipeline.sweep.map_cases`` to run them in parallel); default: a plain loop in this process. The
        values are independent, so the result does not depend on the mapper.
    **common
        Further keyword arguments of :func:`critical_damage`.

    Returns
    -------
    KnobSweep
        mu against the knob.

    Raises
    ------
    ValueError
        If `values` is empty, not 1-D or not finite.
    """
    values = np.asarray(values, float)
    if values.ndim != 1 or values.size == 0 or not np.all(np.isfinite(values)):
        raise ValueError(f"knob {knob!r}: values must be a non-empty finite 1-D sequence")
    one = functools.partial(_knob_case, family, method, make_kwargs, common)
    outcomes = [one(v) for v in values.tolist()] if mapper is None else list(mapper(one, values.tolist()))
    mus = [mu for mu, _ in outcomes]
    reasons = [reason for _, reason in outcomes]
    return KnobSweep(method, knob, values, np.array(mus), reasons)


def _knob_case(family, method, make_kwargs, common, value):
    """One value of :func:`sweep_critical_damage`: (mu, "ok") or (NaN, the infeasibility message)."""
    try:
        return critical_damage(family, method, **make_kwargs(float(value)), **common).mu, "ok"
    except LmiInfeasible as exc:
        return float("nan"), str(exc)


@dataclass
class Calibration:
    """A knob fitted so that a method's critical damage matches a target (status 'calibrated').

    Attributes
    ----------
    knob : str
        Name of the knob.
    value : float
        The fitted value.
    target : float
        The target critical damage.
    result : CriticalDamage
        The run at the fitted value.
    history : list of tuple
        ``(knob value, mu)`` of every run of the refinement.
    """

    knob: str
    value: float
    target: float
    result: CriticalDamage
    history: list


def calibrate_knob(family, method: str, knob: str, sweep: KnobSweep, target: float, make_kwargs, *,
                   log: bool = True, refine: int = 2, **common) -> Calibration:
    """Fit a knob to `target` from a monotone stretch of `sweep`.

    Interpolate between the two sweep points that bracket the target (in log(knob) when `log`), then `refine`
    secant steps, each a full critical_damage run (stopping early within 1e-3 of the target).

    Parameters
    ----------
    family : object
        The damaged family (A, B, dA, dB).
    method : str
        The method.
    knob : str
        Name of the knob.
    sweep : KnobSweep
        A sweep of that knob.
    target : float
        Target critical damage.
    make_kwargs : callable
        ``make_kwargs(value) -> dict`` of keyword arguments of :func:`critical_damage`.
    log : bool, optional
        Interpolate in log(knob). Default True.
    refine : int, optional
        Secant steps after the interpolation. Default 2.
    **common
        Further keyword arguments of :func:`critical_damage`.

    Returns
    -------
    Calibration
        The best value found and its run.

    Raises
    ------
    ValueError
        When the sweep does not bracket the target (then the status can only be 'bracketed'/'differs').
    """
    v, mu = sweep.values, sweep.mu
    ok = np.isfinite(mu)
    v, mu = v[ok], mu[ok]
    brackets = [i for i in range(len(v) - 1) if (mu[i] - target) * (mu[i + 1] - target) <= 0]
    if not brackets:
        raise ValueError(f"{method}: the sweep of {knob} ({mu.min() if mu.size else 'nan'} .. "
                         f"{mu.max() if mu.size else 'nan'}) does not bracket the target {target}")
    i = brackets[0]
    f = np.log if log else (lambda x: x)
    finv = np.exp if log else (lambda x: x)
    a, b, fa, fb = f(v[i]), f(v[i + 1]), mu[i] - target, mu[i + 1] - target
    history = []
    best = None
    for _ in range(refine + 1):
        x = a if fb == fa else a - fa * (b - a) / (fb - fa)
        x = min(max(x, min(a, b)), max(a, b))
        res = critical_damage(family, method, **make_kwargs(float(finv(x))), **common)
        fx = res.mu - target
        history.append((float(finv(x)), res.mu))
        if best is None or abs(fx) < abs(best[1].mu - target):
            best = (float(finv(x)), res)
        if abs(fx) < 1e-3:
            break
        if fa * fx <= 0:
            b, fb = x, fx
        else:
            a, fa = x, fx
    return Calibration(knob, best[0], target, best[1], history)
