"""Quadratic programs of the closed-loop MPC, solved by OSQP directly (CONTRIBUTING.md, "Library conventions": closed-loop QPs go to a QP
solver directly with warm start").

The QP is  min_U 0.5 U'PU + q'U  s.t.  l <= A U <= u  (slide 41, "min V(x0, U, Nu, Np) s.t. F U <= c", with the
two-sided rows of F written once). P and A are fixed for a controller, so :class:`OsqpQp` sets the problem up and
factors the KKT matrix once; each closed-loop step only updates q, l and u and warm-starts from the last solution.
:class:`DaqpQp` does the same with DAQP (Arnström, Bemporad & Axehill, IEEE TAC 67(8), 2022), a dual active-set
method that returns an exact KKT point and is warm-started by the previous step's active set.
:func:`solve_qp_cvxpy` solves the same QP with cvxpy (CLARABEL by default) as an independent check.

In the closed loop, :class:`aselib.control.mpc.MpcController` keeps the per-step data (q and the bound rows that move
with u_{k-1}) in buffers updated in place. Its numpy path calls :meth:`DaqpQp.solve_prepared`, which skips the
conversions and checks of :meth:`DaqpQp.solve` (the buffers are valid by construction); its compiled step (the
default) drives a second DAQP workspace of the same QP by direct C calls from one numba kernel
(:meth:`DaqpQp.direct_workspace`, :mod:`aselib.control._mpc_kernels`): the DAQP wrapper's conversions of its
arguments and results took most of the step (on notebook 03's HALE problem some 15 us around a solve of about 1 us).

OSQP on the HALE Dryden case (notebook 03's "MPC with PE (bias)", 20 variables, 40 rows, Dryden seed 0): with OSQP's
own adaptive-rho threshold (``adaptive_rho_tolerance`` = 5) step 853 ends "solved inaccurate" after the 4000
iterations (primal residual 7.2e-7, dual 2.6e-5); seeds 2 and 3 fail the same way (steps 1346, 278), 3 of the 30
Dryden closed loops (10 seeds, 3 MPCs). The cause is not conditioning: P has eigenvalues 100..10760 (condition 108).
The QP's optimum there is a degenerate vertex, 20 active rows for 20 variables (the aileron at its position limit
and the elevator at its rate limit over the whole control horizon) with multipliers up to 96 against moves of 0.17
rad or less; ADMM's linear rate on such a vertex is sensitive to the step size rho. Rho was last updated at step
851, to about 1.2 (OSQP's estimate then), while its estimate at step 853 is 3.4: a factor 2.7, inside the 5x band in
which OSQP does not update rho, so the iterations crawl. The same QP solved alone from step 852's solution converges
in 435 iterations; the run's history (the rho it carries) is what fails. Measured over the recorded QPs of that run:
polishing does not help (still 4000 iterations; it needs a converged active set), a fixed rho fails 11 steps,
``max_iter`` 20000 passes (4175 needed), no Ruiz scaling (``scaling`` = 0) passes with at most 455 iterations and
``adaptive_rho_tolerance`` = 2 with at most 1845. The default here is the last one: it addresses the mechanism, and
on the random 40-state plant of ``benchmarks/03_mpc_qp.py`` it leaves the iteration counts about as they were
(medians 130 / 40 / 55 against 155 / 35 / 60 in its three cases), while ``scaling`` = 0 triples one of them. Over
all 30 HALE Dryden closed loops OSQP then solves every step (at most 2045 iterations) and its inputs stay within
4.4e-5 rad of DAQP's exact solutions (the test pins the failure and the agreement).
"""
from __future__ import annotations

import time
from dataclasses import dataclass

import daqp
import numpy as np
import osqp
import scipy.sparse as sp

#: OSQP settings used unless overridden: tolerances suited to control moves, no polishing (it costs a second
#: factorisation per solve), warm start on. Adaptive rho is kept and updates rho whenever its estimate is more than 2x
#: off (OSQP's own threshold is 5x; see the module docstring, "OSQP on the HALE Dryden case").
DEFAULT_OSQP_SETTINGS = {"eps_abs": 1e-6, "eps_rel": 1e-6, "max_iter": 4000, "polishing": False,
                         "warm_starting": True, "verbose": False, "check_termination": 5,
                         "adaptive_rho_tolerance": 2.0}


class QpError(RuntimeError):
    """A QP was not solved to the requested accuracy (infeasible, maximum iterations, inaccurate, ...)."""


@dataclass(frozen=True)
class QpSolution:
    """One QP solve.

    Attributes
    ----------
    x : numpy.ndarray, shape (n,)
        Minimiser.
    status : str
        Solver status text (``"solved"``, ``"osqp_fallback"``, cvxpy's ``"optimal"``, ...).
    iterations : int
        Iterations (-1 when the solver reports none).
    solve_time : float
        Solve time, s (solver-reported for OSQP and DAQP, wall time otherwise).
    """

    x: np.ndarray
    status: str
    iterations: int
    solve_time: float


def _check_qp(P, A, l, u):
    P = np.asarray(P, dtype=float)
    A = np.asarray(A, dtype=float)
    l, u = np.asarray(l, dtype=float).ravel(), np.asarray(u, dtype=float).ravel()
    n = P.shape[0]
    if P.shape != (n, n) or A.ndim != 2 or A.shape[1] != n or l.shape != (A.shape[0],) or u.shape != l.shape:
        raise ValueError(f"inconsistent QP shapes: P {P.shape}, A {A.shape}, l {l.shape}, u {u.shape}")
    if np.any(l > u):
        i = int(np.flatnonzero(l > u)[0])
        raise ValueError(f"infeasible bounds: lower bound {l[i]:g} > upper bound {u[i]:g} in constraint row {i}")
    return P, A, l, u


class OsqpQp:
    """A QP with fixed P, A set up once in OSQP; :meth:`solve` updates q, l, u and warm-starts.

    Parameters
    ----------
    P : array_like, shape (n, n)
        Hessian (symmetrised before use).
    A : array_like, shape (m, n)
        Constraint matrix.
    l, u : array_like, shape (m,)
        Lower and upper bounds, l <= u (infinite entries allowed).
    settings : dict, optional
        OSQP settings overriding `DEFAULT_OSQP_SETTINGS`.

    Raises
    ------
    ValueError
        For inconsistent shapes or a lower bound above an upper bound.
    """

    def __init__(self, P, A, l, u, *, settings: dict | None = None):
        P, A, l, u = _check_qp(P, A, l, u)
        self.settings = {**DEFAULT_OSQP_SETTINGS, **(settings or {})}
        self._solver = osqp.OSQP()
        # OSQP takes the upper triangle of P; symmetrise first so round-off in P does not bias it.
        self._solver.setup(sp.triu(sp.csc_matrix((P + P.T) / 2), format="csc"), np.zeros(P.shape[0]),
                           sp.csc_matrix(A), l, u, **self.settings)
        self.n_variables, self.n_constraints = P.shape[0], A.shape[0]

    def solve(self, q, l=None, u=None, *, context: str = "") -> QpSolution:
        """Solve with linear term q (and new bounds l, u if given); raise :class:`QpError` unless "solved".

        Parameters
        ----------
        q : array_like, shape (n,)
            Linear term.
        l, u : array_like, shape (m,), optional
            New bounds; the previous ones are kept when None.
        context : str, optional
            Text added to the error message (e.g. the time step).

        Returns
        -------
        QpSolution
            Minimiser, status, iterations and OSQP's solve time.

        Raises
        ------
        QpError
            Unless OSQP reports the problem solved.
        """
        update = {"q": np.asarray(q, dtype=float)}
        if l is not None:
            update["l"] = np.asarray(l, dtype=float)
        if u is not None:
            update["u"] = np.asarray(u, dtype=float)
        self._solver.update(**update)
        result = self._solver.solve(raise_error=False)
        info = result.info
        if info.status_val != osqp.SolverStatus.OSQP_SOLVED:
            where = f" {context}" if context else ""
            raise QpError(f"OSQP did not solve the QP{where}: status {info.status!r} after {info.iter} "
                          f"iterations (primal residual {info.prim_res:.3g}, dual residual {info.dual_res:.3g})")
        return QpSolution(np.array(result.x), str(info.status), int(info.iter), float(info.solve_time))


class DenseActiveSetQp:
    """Dense primal active-set method (Nocedal & Wright, Alg. 16.3) for the same QP, for small dense MPC QPs.

    P^-1, A P^-1 and A P^-1 A' are formed once. Each iteration solves the equality-constrained QP on the working
    set W by the Schur complement (A P^-1 A')_WW, then either steps to the first blocking constraint (added to W)
    or, at the EQP minimiser, drops the constraint with the wrong-signed multiplier; it stops when all
    multipliers have the right sign, so a returned solution satisfies the KKT conditions up to round-off.
    Warm start (the point of MPC): ``x0``, a feasible guess such as the previous solution shifted by one step, and
    ``active``, a guess of the active rows (+1 upper, -1 lower, 0 inactive). If the guess is infeasible, the
    method cycles or ``max_iter`` is reached, the step falls back to an OSQP instance set up once at
    construction (status "osqp_fallback"), or raises :class:`QpError` if ``fallback=False``.

    Parameters
    ----------
    P : array_like, shape (n, n)
        Hessian (symmetrised before use); positive definite (an input or rate weight).
    A : array_like, shape (m, n)
        Constraint matrix.
    l, u : array_like, shape (m,)
        Lower and upper bounds, l <= u (infinite entries allowed).
    max_iter : int, optional
        Iterations per solve; default 4 (n + m).
    tol : float, optional
        Relative tolerance on step directions and multiplier signs. Default 1e-9.
    fallback : bool, optional
        Fall back to OSQP when the active-set method fails. Default True.
    osqp_settings : dict, optional
        Settings of the fallback OSQP instance.

    Raises
    ------
    ValueError
        If P is not positive definite, or for inconsistent shapes or crossed bounds.
    """

    def __init__(self, P, A, l, u, *, max_iter: int | None = None, tol: float = 1e-9, fallback: bool = True,
                 osqp_settings: dict | None = None):
        P, A, l, u = _check_qp(P, A, l, u)
        try:
            chol = np.linalg.cholesky((P + P.T) / 2)
        except np.linalg.LinAlgError as exc:
            raise ValueError("DenseActiveSetQp needs a positive definite Hessian "
                             "(add an input or rate weight)") from exc
        Linv = np.linalg.inv(chol)
        self._Pinv = Linv.T @ Linv
        self._A = A
        self._APinv = A @ self._Pinv
        self._S = self._APinv @ A.T
        self._l, self._u = l.copy(), u.copy()
        self.max_iter = 4 * (P.shape[0] + A.shape[0]) if max_iter is None else int(max_iter)
        self.tol = float(tol)
        self._fallback = OsqpQp(P, A, l, u, settings=osqp_settings) if fallback else None
        self.n_variables, self.n_constraints = P.shape[0], A.shape[0]
        self.fallbacks = 0
        self.last_active = np.zeros(A.shape[0], dtype=int)
        self._Sinv = np.zeros((P.shape[0], P.shape[0]))  # working-set buffers (at most n independent rows)
        self._SW = np.zeros((A.shape[0], P.shape[0]))

    def _iterate(self, q, l, u, x, guess):
        # The iterate lives in constraint space, r = A x; the working set W keeps (A P^-1 A')_WW^-1 updated by
        # bordering (add) and Schur complement (drop) in preallocated buffers, so an iteration is a few
        # mat-vecs; the final multipliers and x are recomputed by a fresh solve and checked (KKT).
        A, S, tol = self._A, self._S, self.tol
        x_unc = -self._Pinv @ q
        r_unc = A @ x_unc
        scale = max(1.0, np.abs(r_unc).max())
        feas = 1e-7 * scale
        if np.all(r_unc <= u + feas) and np.all(r_unc >= l - feas) and not np.any(l == u):
            return x_unc, 1, np.zeros(self.n_constraints, dtype=int)  # unconstrained minimiser is feasible
        r = A @ x
        if np.any(r > u + feas) or np.any(r < l - feas):
            return None, 0, "infeasible start"
        b = np.where(guess > 0, u, l)
        W, sgn = [], []
        for j in np.flatnonzero(((guess != 0) & (np.abs(r - b) <= feas)) | (l == u)):
            if self._add(W, j):  # rows dependent on the ones before are left out
                sgn.append(0 if l[j] == u[j] else int(guess[j]))
        Sinv, SW = self._Sinv, self._SW
        for it in range(1, self.max_iter + 1):
            k = len(W)
            if k:
                sg = np.array(sgn)
                lam = Sinv[:k, :k] @ (r_unc[W] - np.where(sg >= 0, u[W], l[W]))
                d = r_unc - SW[:, :k] @ lam - r  # A (x_eqp - x)
                d[W] = 0.0
            else:
                d = r_unc - r
            with np.errstate(divide="ignore", invalid="ignore"):
                ratio = np.where(d > tol * scale, (u - r) / d, np.where(d < -tol * scale, (l - r) / d, np.inf))
            j = int(np.argmin(ratio))
            if ratio[j] < 1.0:  # blocked: step to the constraint and add it
                r = r + max(ratio[j], 0.0) * d
                if not self._add(W, j):
                    return None, it, "blocking constraint dependent on the working set"
                sgn.append(1 if d[j] > 0 else -1)
                continue
            r = r + d
            if k:
                signed = lam * sg  # >= 0 at the optimum (equality rows: sign 0)
                i = int(np.argmin(signed))
                if signed[i] < -tol * max(1.0, np.abs(lam).max()):
                    self._drop(W, i)
                    del sgn[i]
                    continue
            return self._verify(q, l, u, x_unc, r_unc, W, sgn, feas, it)
        return None, self.max_iter, "maximum iterations"

    def _add(self, W, j):
        """Border the working-set inverse with row j; False if j is (numerically) dependent on W."""
        k, Sinv = len(W), self._Sinv
        if k >= self.n_variables:
            return False
        s = self._S[W, j]
        v = Sinv[:k, :k] @ s
        gamma = self._S[j, j] - s @ v
        if gamma <= 1e-10 * self._S[j, j]:
            return False
        Sinv[:k, :k] += np.outer(v, v) / gamma
        Sinv[:k, k] = Sinv[k, :k] = -v / gamma
        Sinv[k, k] = 1.0 / gamma
        self._SW[:, k] = self._S[:, j]
        W.append(j)
        return True

    def _drop(self, W, i):
        k, Sinv, SW = len(W), self._Sinv, self._SW
        f = Sinv[:k, i].copy()
        Sinv[:k, :k] -= np.outer(f, f) / f[i]
        Sinv[i:k - 1, :k] = Sinv[i + 1:k, :k]
        Sinv[:k - 1, i:k - 1] = Sinv[:k - 1, i + 1:k]
        SW[:, i:k - 1] = SW[:, i + 1:k]
        del W[i]

    def _verify(self, q, l, u, x_unc, r_unc, W, sgn, feas, it):
        active = np.zeros(self.n_constraints, dtype=int)
        if not W:
            x = x_unc
        else:
            sg = np.array(sgn)
            try:
                lam = np.linalg.solve(self._S[np.ix_(W, W)], r_unc[W] - np.where(sg >= 0, u[W], l[W]))
            except np.linalg.LinAlgError:
                return None, it, "singular working set"
            if np.any(lam * sg < -1e-7 * max(1.0, np.abs(lam).max())):
                return None, it, "round-off changed a multiplier sign"
            x = x_unc - self._APinv[W].T @ lam
            active[W] = np.where(sg == 0, 1, sg)
        rx = self._A @ x
        if np.any(rx > u + feas) or np.any(rx < l - feas):
            return None, it, "round-off left the solution infeasible"
        return x, it, active

    def solve(self, q, l=None, u=None, *, x0=None, active=None, context: str = "") -> QpSolution:
        """Solve with linear term q and bounds l, u (the stored ones if None), warm-started (see the class docstring).

        Parameters
        ----------
        q : array_like, shape (n,)
            Linear term.
        l, u : array_like, shape (m,), optional
            New bounds (stored for later solves); the previous ones when None.
        x0 : array_like, shape (n,), optional
            A feasible starting point; without one the solve goes straight to the fallback.
        active : array_like of int, shape (m,), optional
            Guess of the active rows (+1 upper, -1 lower, 0 inactive); default the previous ``last_active``.
        context : str, optional
            Text added to the error message.

        Returns
        -------
        QpSolution
            Status ``"solved"`` from the active-set method, or ``"osqp_fallback"``.

        Raises
        ------
        QpError
            If the active-set method fails and there is no fallback, or the fallback OSQP solve fails.
        """
        start = time.perf_counter()
        q = np.asarray(q, dtype=float)
        if l is not None:
            self._l = np.asarray(l, dtype=float)
        if u is not None:
            self._u = np.asarray(u, dtype=float)
        guess = self.last_active if active is None else np.asarray(active, dtype=int)
        reason, iterations = "no feasible start x0", 0
        if x0 is not None:
            x, iterations, reason = self._iterate(q, self._l, self._u, np.asarray(x0, dtype=float), guess)
            if x is not None:
                self.last_active = reason
                return QpSolution(x, "solved", iterations, time.perf_counter() - start)
        if self._fallback is None:
            where = f" {context}" if context else ""
            raise QpError(f"dense active-set QP failed{where}: {reason} after {iterations} iterations")
        self.fallbacks += 1
        sol = self._fallback.solve(q, self._l, self._u, context=context)
        Ax, gap = self._A @ sol.x, 1e-6 * max(1.0, np.abs(self._A @ sol.x).max())
        self.last_active = np.where(Ax >= self._u - gap, 1, np.where(Ax <= self._l + gap, -1, 0))
        return QpSolution(sol.x, "osqp_fallback", iterations + sol.iterations, time.perf_counter() - start)


#: DAQP exit flags (https://darnstrom.github.io/daqp/parameters): > 0 success.
DAQP_EXITFLAGS = {1: "solved", 2: "solved (soft constraints relaxed)", -1: "primal infeasible",
                  -2: "cycling detected", -3: "unbounded", -4: "iteration limit reached", -5: "nonconvex problem",
                  -6: "initial active set overdetermined"}


class DaqpQp:
    """A QP with fixed P, A set up once in a DAQP workspace (``daqp.Model``).

    :meth:`solve` updates q, l, u and solves from the previous solve's active set (DAQP keeps it when ``update`` is
    called without ``sense``). DAQP is a dual active-set method: the solution satisfies the KKT conditions to
    round-off (no iteration tolerance on optimality, only ``primal_tol`` on feasibility). When the first n rows of A
    are the identity (the MPC box rows u_min <= u <= u_max), they are passed to DAQP as simple bounds, which it
    handles without a general row. Infinite bounds are allowed.

    Parameters
    ----------
    P : array_like, shape (n, n)
        Hessian (symmetrised before use); positive definite (an input or rate weight).
    A : array_like, shape (m, n)
        Constraint matrix.
    l, u : array_like, shape (m,)
        Lower and upper bounds, l <= u (infinite entries allowed).
    settings : dict, optional
        DAQP settings (``daqp.Model.settings``).

    Raises
    ------
    ValueError
        If P is not positive definite, or for inconsistent shapes or crossed bounds.
    QpError
        If the DAQP setup fails.
    """

    def __init__(self, P, A, l, u, *, settings: dict | None = None):
        P, A, l, u = _check_qp(P, A, l, u)
        n = P.shape[0]
        try:
            np.linalg.cholesky((P + P.T) / 2)
        except np.linalg.LinAlgError as exc:
            raise ValueError("DaqpQp needs a positive definite Hessian (add an input or rate weight)") from exc
        self._simple = A.shape[0] >= n and np.array_equal(A[:n], np.eye(n))
        self._A_general = np.ascontiguousarray(A[n:] if self._simple else A)
        self._P = np.ascontiguousarray((P + P.T) / 2)
        self._model = daqp.Model()
        flag, _ = self._model.setup(self._P, np.zeros(n), self._A_general, self._clip(u), self._clip(l),
                                    np.zeros(A.shape[0], dtype=np.int32))
        if flag < 0:
            raise QpError(f"DAQP setup failed: exit flag {flag} ({DAQP_EXITFLAGS.get(flag, 'see DAQP docs')})")
        if settings:
            self._model.settings = dict(settings)
        self._custom_settings = bool(settings)
        self._l, self._u = l.copy(), u.copy()
        self.n_variables, self.n_constraints = n, A.shape[0]
        self.last_multipliers = np.zeros(A.shape[0])

    @property
    def last_multipliers(self) -> np.ndarray:
        """The multipliers of the last solve (of this object's DAQP workspace, or of a direct workspace of
        :meth:`direct_workspace` if that solved last)."""
        if self.__dict__.get("_direct_last"):
            return self._direct_lam.copy()
        return self._last_multipliers

    @last_multipliers.setter
    def last_multipliers(self, value):
        self._last_multipliers, self._direct_last = value, False

    def note_direct_solve(self) -> None:
        """Record that the workspace of :meth:`direct_workspace` solved last (``last_multipliers`` then reads its
        multipliers)."""
        self._direct_last = True

    def direct_workspace(self, f, lower, upper, x, lam, buffer, problem_slot, result_slot):
        """A second DAQP workspace for the same QP, driven by direct C calls on caller-owned buffers.

        Used by the compiled step of :class:`aselib.control.mpc.MpcController`
        (:class:`aselib.control._mpc_kernels.DirectDaqp`; set up like this object's ``daqp.Model``, so the same
        sequence of updates and solves gives the same numbers bit for bit). The new workspace starts from an empty
        active set and is independent of this object's (:meth:`solve` does not use it).

        Parameters
        ----------
        f, lower, upper, x, lam : numpy.ndarray
            Views into `buffer`: linear term (zeros), clipped bounds (all m rows, ordered), solution, multipliers.
        buffer : numpy.ndarray of float64
            The buffer holding them and DAQP's problem and result structures.
        problem_slot, result_slot : int
            Float slots of the two structures in `buffer`.

        Returns
        -------
        aselib.control._mpc_kernels.DirectDaqp or str
            The workspace, or the reason it is unavailable (DAQP settings given, an unchecked DAQP build).
        """
        from aselib.control._mpc_kernels import DirectDaqp, c_entry_points

        if self._custom_settings:
            return "DAQP settings were given (the direct path runs DAQP's defaults only)"
        points = c_entry_points()
        if "reason" in points:
            return points["reason"]
        try:
            direct = DirectDaqp(points, self._P, self._A_general, self.n_variables, f, lower, upper, x, lam, buffer,
                                problem_slot, result_slot)
        except RuntimeError as exc:
            return str(exc)
        self._direct_lam = lam
        return direct

    def __getstate__(self):
        # the DAQP workspace is a C object: a copy (another process of a sweep) sets it up again from P, A, l, u,
        # so it starts from an empty active set (the solution is the same to round-off; only the iterations differ)
        state = {k: v for k, v in self.__dict__.items() if k not in ("_model", "_direct_lam", "_direct_last")}
        state["_last_multipliers"] = self.last_multipliers
        state["_settings"] = dict(self._model.settings)
        return state

    def __setstate__(self, state):
        settings = state.pop("_settings")
        state.setdefault("_custom_settings", False)
        if "last_multipliers" in state:  # pickled before the property
            state["_last_multipliers"] = state.pop("last_multipliers")
        self.__dict__.update(state)
        n = self._P.shape[0]
        A = np.vstack([np.eye(n), self._A_general]) if self._simple else self._A_general
        self._model = daqp.Model()
        flag, _ = self._model.setup(self._P, np.zeros(n), self._A_general, self._clip(self._u), self._clip(self._l),
                                    np.zeros(A.shape[0], dtype=np.int32))
        if flag < 0:
            raise QpError(f"DAQP setup failed on unpickling: exit flag {flag}")
        self._model.settings = settings

    @staticmethod
    def clip_bounds(b) -> np.ndarray:
        """Bounds as DAQP takes them: a new float array with entries beyond +-1e30 (DAQP's "no bound") clipped.

        Parameters
        ----------
        b : array_like
            Bounds, infinite entries allowed.

        Returns
        -------
        numpy.ndarray
            The clipped copy.
        """
        # DAQP treats |b| >= 1e30 as no bound; keep infinities out of its arithmetic.
        return np.maximum(np.minimum(np.asarray(b, dtype=float), 1e30), -1e30)  # (cheaper than np.clip)

    _clip = clip_bounds

    @property
    def settings(self) -> dict:
        """The DAQP workspace's settings (a dict)."""
        return self._model.settings

    def solve(self, q, l=None, u=None, *, context: str = "") -> QpSolution:
        """Solve with linear term q (and new bounds l, u if given), warm-started from the previous active set.

        Parameters
        ----------
        q : array_like, shape (n,)
            Linear term.
        l, u : array_like, shape (m,), optional
            New bounds (stored); the previous ones when None.
        context : str, optional
            Text added to the error message.

        Returns
        -------
        QpSolution
            Minimiser, status, iterations and DAQP's solve time; the multipliers are kept in ``last_multipliers``.

        Raises
        ------
        ValueError
            If new bounds cross (a lower above an upper).
        QpError
            If the DAQP update fails or DAQP does not report success.
        """
        changed = l is not None or u is not None
        if l is not None:
            self._l = np.asarray(l, dtype=float)
        if u is not None:
            self._u = np.asarray(u, dtype=float)
        if changed:
            if (self._l > self._u).any():
                i = int(np.flatnonzero(self._l > self._u)[0])
                raise ValueError(f"infeasible bounds: lower bound {self._l[i]:g} > upper bound {self._u[i]:g} in "
                                 f"constraint row {i}")
            flag = self._model.update(f=np.asarray(q, dtype=float), blower=self._clip(self._l),
                                      bupper=self._clip(self._u))
        else:
            flag = self._model.update(f=np.asarray(q, dtype=float))
        if flag < 0:
            raise QpError(f"DAQP update failed{' ' + context if context else ''}: exit flag {flag}")
        x, _, flag, info = self._model.solve()
        if flag <= 0:
            where = f" {context}" if context else ""
            raise QpError(f"DAQP did not solve the QP{where}: exit flag {flag} "
                          f"({DAQP_EXITFLAGS.get(flag, 'see DAQP docs')}) after {info['iterations']} iterations")
        self.last_multipliers = info["lam"]
        return QpSolution(x, "solved" if flag == 1 else DAQP_EXITFLAGS.get(int(flag), str(flag)),
                          int(info["iterations"]), float(info["solve_time"]))


    def solve_prepared(self, q: np.ndarray, lower: np.ndarray | None = None, upper: np.ndarray | None = None, *,
                       context: str = "") -> QpSolution:
        """:meth:`solve` for a caller that keeps its data ready: the closed-loop step's lean path.

        No conversion, copy or check: `q` and the bounds must be float64 arrays of the right sizes, the bounds
        already clipped by :meth:`clip_bounds` and ordered (lower <= upper), as the caller guarantees by
        construction (:class:`aselib.control.mpc.MpcController` keeps them in buffers updated in place). DAQP
        copies the data into its workspace, so the caller may overwrite its buffers afterwards. The stored bounds
        of :meth:`solve` are not updated.

        Parameters
        ----------
        q : numpy.ndarray, shape (n,)
            Linear term.
        lower, upper : numpy.ndarray, shape (m,), optional
            New clipped bounds, both or neither; the workspace's are kept when None.
        context : str, optional
            Text added to the error message.

        Returns
        -------
        QpSolution
            As :meth:`solve`.

        Raises
        ------
        QpError
            If the DAQP update fails or DAQP does not report success.
        """
        if lower is None:
            flag = self._model.update(f=q)
        else:
            flag = self._model.update(f=q, blower=lower, bupper=upper)
        if flag < 0:
            raise QpError(f"DAQP update failed{' ' + context if context else ''}: exit flag {flag}")
        x, _, flag, info = self._model.solve()
        if flag <= 0:
            where = f" {context}" if context else ""
            raise QpError(f"DAQP did not solve the QP{where}: exit flag {flag} "
                          f"({DAQP_EXITFLAGS.get(flag, 'see DAQP docs')}) after {info['iterations']} iterations")
        self.last_multipliers = info["lam"]
        return QpSolution(x, "solved" if flag == 1 else DAQP_EXITFLAGS.get(int(flag), str(flag)),
                          int(info["iterations"]), float(info["solve_time"]))


def solve_qp_cvxpy(P, q, A, l, u, *, solver: str = "CLARABEL", **solver_options) -> QpSolution:
    """The same QP built and solved by cvxpy (reference solution for tests).

    Parameters
    ----------
    P : array_like, shape (n, n)
        Hessian (symmetrised before use).
    q : array_like, shape (n,)
        Linear term.
    A : array_like, shape (m, n)
        Constraint matrix.
    l, u : array_like, shape (m,)
        Lower and upper bounds, l <= u (infinite entries allowed).
    solver : str, optional
        cvxpy solver. Default ``"CLARABEL"``.
    **solver_options
        Passed to ``problem.solve``.

    Returns
    -------
    QpSolution
        Minimiser, status ``"optimal"``, iterations and wall time.

    Raises
    ------
    ValueError
        For inconsistent shapes or a lower bound above an upper bound.
    QpError
        Unless cvxpy reports the problem optimal.
    """
    import cvxpy as cp

    P, A, l, u = _check_qp(P, A, l, u)
    x = cp.Variable(P.shape[0])
    finite_l, finite_u = np.isfinite(l), np.isfinite(u)
    constraints = []
    if finite_l.any():
        constraints.append(A[finite_l] @ x >= l[finite_l])
    if finite_u.any():
        constraints.append(A[finite_u] @ x <= u[finite_u])
    problem = cp.Problem(cp.Minimize(0.5 * cp.quad_form(x, cp.psd_wrap((P + P.T) / 2)) + q @ x), constraints)
    start = time.perf_counter()
    problem.solve(solver=solver, **solver_options)
    seconds = time.perf_counter() - start
    if problem.status != cp.OPTIMAL:
        raise QpError(f"cvxpy/{solver} did not solve the QP: status {problem.status!r}")
    iterations = problem.solver_stats.num_iters if problem.solver_stats is not None else -1
    return QpSolution(np.array(x.value), str(problem.status), int(iterations or -1), seconds)
