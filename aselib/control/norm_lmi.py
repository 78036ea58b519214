"""Generalised plants and the H2, generalised-H2 and H-infinity norms by LMIs: analysis and synthesis.

Talk slides 52-58 (2-DOF mixed-norm control of the flexible HALE wing). A generalised plant

    x' = A x + B_w w + B_u u,    z_i = C_z[i] x + D_zw[i] w + D_zu[i] u  (one z_i per performance channel i),
    y  = C_y x + D_yw w,

is closed with u = K x (state feedback) or u = K y (static output feedback; slide 57). Norms, for a stable
T(s) = C (sI - A)^-1 B + D with controllability Gramian P (A P + P A' + B B' = 0):

* ``"h2"``: ||T||_2 = sqrt(trace(C P C')), finite only for D = 0;
* ``"hg"``, the generalised H2 or energy-to-peak norm (Wilson 1989; Rotea, Automatica 29(2), 1993): the induced
  norm L2 -> L_inf, sup ||z||_inf / ||w||_2 with ||z||_inf = sup_t |z(t)|_2 (Euclidean norm at each time),
  = sqrt(lambda_max(C P C')) for D = 0 (infinite otherwise);
* ``"hinf"``: ||T||_inf = sup_w sigma_max(T(jw)), the induced L2 -> L2 norm.

LMIs (Scherer, Gahinet & Chilali, IEEE TAC 42(7), 1997; Boyd et al. 1994, sec. 6.3.2 and 10.1; slides 55-56), with
X > 0 the (inverse) Lyapunov matrix shared by every channel, A_c X = A X + B_u W and C_c X = C X + D_zu W where
W = K X (state feedback) or W = N C_y (output feedback):

* H2:   [[A_c X + X A_c', B_w], [B_w', -I]] < 0,  [[X, (C_c X)'], [C_c X, Q]] > 0,  trace(Q) < alpha;
* Hg:   the same first LMI,                        [[X, (C_c X)'], [C_c X, alpha I]] > 0;
* Hinf: [[A_c X + X A_c', B_w, (C_c X)'], [B_w', -gamma I, D_zw'], [C_c X, D_zw, -gamma I]] < 0.

So alpha bounds the *squared* H2 or generalised-H2 norm and gamma bounds the H-infinity norm itself: the mixed
objective of slides 54 and 57, min gamma + sum_i rho_i alpha_i, is written here as sum_i rho_i t_i with t_i = gamma_i
or alpha_i, and every result reports the bound on the norm itself (sqrt(alpha) or gamma) next to the norm achieved
by the closed loop, recomputed without the LMIs. A strict LMI F < 0 is imposed as F <= -margin I.

One Lyapunov matrix for all channels (and all polytope vertices) makes the mixed and robust designs conservative:
each bound holds, but the bounds are not the best achievable for each channel alone.

Companions: :mod:`aselib.control.generalized_plant` (the plant type, re-exported here), :mod:`aselib.control.two_dof_plant` (the weighted
2-DOF plant of slide 52), :mod:`aselib.control.speed_lft` (slide 58: speed fit, LFT, covering polytope) and
:mod:`aselib.control.norm_checks` (Riccati and slycot optima used to check the LMIs).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import control
import cvxpy as cp
import numpy as np
import scipy.linalg

from aselib.control.generalized_plant import GeneralizedPlant, as_matrix
from aselib.control.lmi import DEFAULT_SOLVER, LmiError, LmiInfeasible, LmiSolution, LmiSolverFailure, solve_lmi, sym

NORMS = ("h2", "hg", "hinf")
#: explicit solver tolerances used when the caller gives none (SCS's defaults are looser than the 1e-4 agreement
#: asked of the norm checks; Clarabel at 1e-8 stalled at "optimal_inaccurate" on a 20-state mixed problem); one
#: Clarabel thread, so that a flat optimum does not move with the machine's core count (as in robust_lmi)
SOLVER_SETTINGS = {"CLARABEL": {"tol_gap_abs": 1e-7, "tol_gap_rel": 1e-7, "tol_feas": 1e-7, "max_threads": 1},
                   "SCS": {"eps_abs": 1e-7, "eps_rel": 1e-7, "max_iters": 200000}}


# -- norms without LMIs -----------------------------------------------------------------------------------------
def _abcd(sys):
    if isinstance(sys, (control.StateSpace, control.TransferFunction)):
        s = control.ss(sys)
        if not s.isctime():
            raise ValueError("only continuous-time systems are handled")
        return (np.asarray(s.A, float), np.asarray(s.B, float), np.asarray(s.C, float), np.asarray(s.D, float))
    A, B, C, D = (np.atleast_2d(np.asarray(m, float)) for m in sys)
    return A, B, C, D


def _require_stable(A, what: str):
    if A.size and np.max(np.linalg.eigvals(A).real) >= 0:
        raise ValueError(f"{what}: the system is not asymptotically stable "
                         f"(max Re(eig A) = {np.max(np.linalg.eigvals(A).real):.3g})")


def controllability_gramian(sys) -> np.ndarray:
    """P with A P + P A' + B B' = 0 (stable A).

    Parameters
    ----------
    sys : control.StateSpace, control.TransferFunction or tuple
        A continuous-time system, or its matrices (A, B, C, D).

    Returns
    -------
    numpy.ndarray, shape (n, n)
        The symmetric controllability Gramian.

    Raises
    ------
    ValueError
        If the system is discrete-time or not asymptotically stable.
    """
    A, B, _, _ = _abcd(sys)
    _require_stable(A, "controllability Gramian")
    P = scipy.linalg.solve_continuous_lyapunov(A, -B @ B.T)
    return 0.5 * (P + P.T)


def _no_feedthrough(D, norm):
    if np.any(np.abs(D) > 0):
        raise ValueError(f"the {norm} norm is infinite for a nonzero feedthrough D (|D| = {np.abs(D).max():.3g})")


def h2_norm(sys) -> float:
    """||T||_2 = sqrt(trace(C P C')) from the controllability Gramian P.

    Parameters
    ----------
    sys : control.StateSpace, control.TransferFunction or tuple
        A continuous-time system, or its matrices (A, B, C, D).

    Returns
    -------
    float
        The H2 norm.

    Raises
    ------
    ValueError
        For a nonzero feedthrough D (infinite norm), a discrete-time or an unstable system.
    """
    A, B, C, D = _abcd(sys)
    _no_feedthrough(D, "H2")
    return math.sqrt(max(float(np.trace(C @ controllability_gramian((A, B, C, D)) @ C.T)), 0.0))


def hg_norm(sys) -> float:
    """Generalised H2 (energy-to-peak, L2 -> L_inf with the Euclidean norm at each time): sqrt(lambda_max(C P C')).

    Parameters
    ----------
    sys : control.StateSpace, control.TransferFunction or tuple
        A continuous-time system, or its matrices (A, B, C, D).

    Returns
    -------
    float
        The generalised H2 norm.

    Raises
    ------
    ValueError
        For a nonzero feedthrough D (infinite norm), a discrete-time or an unstable system.
    """
    A, B, C, D = _abcd(sys)
    _no_feedthrough(D, "generalised H2")
    M = C @ controllability_gramian((A, B, C, D)) @ C.T
    return math.sqrt(max(float(np.linalg.eigvalsh(0.5 * (M + M.T))[-1]), 0.0))


def hinf_norm(sys, tol: float = 1e-9) -> float:
    """||T||_inf by python-control (slycot ab13dd, Hamiltonian-based level-set iteration).

    Parameters
    ----------
    sys : control.StateSpace, control.TransferFunction or tuple
        A continuous-time system, or its matrices (A, B, C, D).
    tol : float, optional
        Relative tolerance of the iteration. Default 1e-9.

    Returns
    -------
    float
        The H-infinity norm.

    Raises
    ------
    ValueError
        For a discrete-time or an unstable system.
    """
    A, B, C, D = _abcd(sys)
    _require_stable(A, "H-infinity norm")
    return float(control.norm(control.ss(A, B, C, D), "inf", tol=tol))


def achieved_norm(sys, norm: str) -> float:
    """The norm `norm` (one of NORMS) of a stable system, without LMIs.

    Parameters
    ----------
    sys : control.StateSpace, control.TransferFunction or tuple
        A continuous-time system, or its matrices (A, B, C, D).
    norm : {"h2", "hg", "hinf"}
        Which norm.

    Returns
    -------
    float
        The norm.

    Raises
    ------
    ValueError
        For an unknown norm, or as :func:`h2_norm`, :func:`hg_norm`, :func:`hinf_norm`.
    """
    if norm not in NORMS:
        raise ValueError(f"norm must be one of {NORMS}, got {norm!r}")
    return {"h2": h2_norm, "hg": hg_norm, "hinf": hinf_norm}[norm](sys)


# -- analysis LMIs ----------------------------------------------------------------------------------------------
@dataclass
class NormAnalysis:
    """LMI optimum of one norm of a fixed system.

    Attributes
    ----------
    norm : str
        ``"h2"``, ``"hg"`` or ``"hinf"``.
    bound : float
        The bound on the norm itself (sqrt(alpha) or gamma).
    lmi_value : float
        The LMI objective: trace(Q) or alpha (the squared bound), or gamma.
    certificate : numpy.ndarray, shape (n, n)
        The Lyapunov matrix (P for "hinf", X for "h2"/"hg").
    solution : aselib.control.lmi.LmiSolution
        Solver status and timing.
    """

    norm: str
    bound: float
    lmi_value: float
    certificate: np.ndarray
    solution: LmiSolution


def _settings(solver, options):
    return dict(options) if options else dict(SOLVER_SETTINGS.get(solver, {}))


def norm_lmi(sys, norm: str, *, margin: float = 1e-9, solver: str = DEFAULT_SOLVER, **solver_options) -> NormAnalysis:
    """Smallest LMI bound of ||T|| for a fixed stable system (Boyd et al. 1994, sec. 6.3.2 and 10.1).

    "hinf": bounded-real lemma, min gamma s.t. P > 0, [[A'P + PA, PB, C'], [B'P, -gamma I, D'], [C, D, -gamma I]] < 0;
    "h2": min trace(Q) s.t. A X + X A' + B B' < 0, [[X, X C'], [C X, Q]] > 0 (bound sqrt(trace Q));
    "hg": min alpha s.t. A X + X A' + B B' < 0, [[X, X C'], [C X, alpha I]] > 0 (bound sqrt(alpha)).

    Parameters
    ----------
    sys : control.StateSpace, control.TransferFunction or tuple
        A continuous-time system, or its matrices (A, B, C, D).
    norm : {"h2", "hg", "hinf"}
        Which norm.
    margin : float, optional
        Strict inequalities F < 0 imposed as F <= -margin I. Default 1e-9.
    solver : str, optional
        cvxpy solver. Default `DEFAULT_SOLVER`.
    **solver_options
        Solver settings; default `SOLVER_SETTINGS` for the solver.

    Returns
    -------
    NormAnalysis
        The bound, the LMI value and the certificate.

    Raises
    ------
    ValueError
        For an unknown norm, a discrete-time system, or a nonzero D for "h2"/"hg".
    aselib.control.lmi.LmiInfeasible
        If the LMIs are infeasible (an unstable system).
    aselib.control.lmi.LmiSolverFailure
        On a solver failure or an inaccurate status.
    """
    if norm not in NORMS:
        raise ValueError(f"norm must be one of {NORMS}, got {norm!r}")
    A, B, C, D = _abcd(sys)
    n, m, p = A.shape[0], B.shape[1], C.shape[0]
    X = cp.Variable((n, n), symmetric=True)
    cons = [X >> margin * np.eye(n)]
    if norm == "hinf":
        gamma = cp.Variable()
        big = cp.bmat([[A.T @ X + X @ A, X @ B, C.T], [B.T @ X, -gamma * np.eye(m), D.T],
                       [C, D, -gamma * np.eye(p)]])
        cons.append(sym(big) << -margin * np.eye(n + m + p))
        t = gamma
    else:
        _no_feedthrough(D, norm)
        cons.append(sym(A @ X + X @ A.T + B @ B.T) << -margin * np.eye(n))
        if norm == "h2":
            Q = cp.Variable((p, p), symmetric=True)
            t = cp.trace(Q)
        else:
            t = cp.Variable()
            Q = t * np.eye(p)
        cons.append(sym(cp.bmat([[X, X @ C.T], [C @ X, Q]])) >> margin * np.eye(n + p))
    problem = cp.Problem(cp.Minimize(t), cons)
    try:
        solution = solve_lmi(problem, solver, **_settings(solver, solver_options))
    except LmiInfeasible as exc:
        raise LmiInfeasible(f"{norm} analysis LMI infeasible (is the system stable?): {exc}") from exc
    value = float(t.value)
    bound = value if norm == "hinf" else math.sqrt(max(value, 0.0))
    return NormAnalysis(norm, bound, value, 0.5 * (X.value + X.value.T), solution)


# -- synthesis ----------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class ChannelSpec:
    """One term of the mixed objective (slide 57), with an optional hard bound.

    Attributes
    ----------
    channel : str
        Performance channel of the plant.
    norm : {"h2", "hg", "hinf"}
        Which norm.
    weight : float
        rho_i >= 0 on t_i (gamma for "hinf", alpha = bound^2 for "h2", "hg"). Default 1.
    bound : float or None
        Optional hard bound on the norm itself (||T_i|| <= bound); positive.
    vertices : tuple of int or None
        Indices of the plants (polytope vertices) at which this term's LMIs are imposed, all of them by default;
        e.g. the uncertainty channel of slide 54, which is defined about the nominal plant only.
    scaling_blocks : tuple of int or None
        H-infinity only: the channel is an uncertainty channel u_delta -> y_delta closed by
        Delta = blkdiag(d_1 I_r1, ...) and the LMI bounds the *scaled* norm ||D^1/2 T D^-1/2||_inf over block
        scalings D that commute with Delta (:mod:`aselib.control.dscaling`); linear only for a fixed level, so
        `bound` is required and `weight` must be 0. bound < 1 certifies robust stability for every |d_k| <= 1, and
        any bound for |d_k| < 1/bound.

    Raises
    ------
    ValueError
        On construction, for an unknown norm, a negative or non-finite weight, a non-positive bound, weight 0
        without a bound, repeated or negative vertices, or scaling blocks without norm "hinf", a bound and weight 0.
    """

    channel: str
    norm: str
    weight: float = 1.0
    bound: float | None = None
    vertices: tuple[int, ...] | None = None
    scaling_blocks: tuple[int, ...] | None = None

    def __post_init__(self):
        if self.norm not in NORMS:
            raise ValueError(f"channel {self.channel!r}: norm must be one of {NORMS}, got {self.norm!r}")
        if not (math.isfinite(self.weight) and self.weight >= 0):
            raise ValueError(f"channel {self.channel!r}: weight rho must be finite and >= 0, got {self.weight!r}")
        if self.bound is not None and not (math.isfinite(self.bound) and self.bound > 0):
            raise ValueError(f"channel {self.channel!r}: bound must be positive and finite, got {self.bound!r}")
        if self.weight == 0 and self.bound is None:
            raise ValueError(f"channel {self.channel!r}: weight 0 and no bound leave the channel unconstrained")
        if self.vertices is not None:
            v = tuple(int(i) for i in self.vertices)
            if not v or len(set(v)) != len(v) or min(v) < 0:
                raise ValueError(f"channel {self.channel!r}: vertices must be distinct non-negative indices, "
                                 f"got {self.vertices!r}")
            object.__setattr__(self, "vertices", v)
        if self.scaling_blocks is not None:
            b = tuple(int(i) for i in self.scaling_blocks)
            if not b or min(b) < 1:
                raise ValueError(f"channel {self.channel!r}: scaling_blocks must be positive sizes, got "
                                 f"{self.scaling_blocks!r}")
            if self.norm != "hinf" or self.bound is None or self.weight != 0:
                raise ValueError(f"channel {self.channel!r}: scaling_blocks need norm 'hinf', a fixed bound and "
                                 f"weight 0 (the scaled LMI is linear only for a fixed level)")
            object.__setattr__(self, "scaling_blocks", b)

    def at(self, k: int) -> bool:
        """Whether this term's LMIs are imposed at vertex k.

        Parameters
        ----------
        k : int
            Vertex index.

        Returns
        -------
        bool
            True if `vertices` is None or contains k.
        """
        return self.vertices is None or k in self.vertices

    @property
    def label(self) -> str:
        """A readable name of the term, for messages: ``"<norm> LMI of channel '<channel>'"``."""
        return f"{self.norm} LMI of channel {self.channel!r}"


@dataclass
class ChannelResult:
    """LMI bound on the norm of one channel and the norm the closed loop achieves (worst vertex).

    Attributes
    ----------
    channel : str
        Channel name.
    norm : str
        ``"h2"``, ``"hg"`` or ``"hinf"``.
    weight : float
        rho_i of the objective.
    lmi_value : float
        t_i of the objective: gamma, or alpha = bound^2.
    bound : float
        Bound on the norm itself.
    achieved : float
        Recomputed from the closed loop, max over the vertices.
    achieved_per_vertex : tuple of float
        The achieved norm at each vertex where the term is imposed.
    """

    channel: str
    norm: str
    weight: float
    lmi_value: float               # t_i of the objective: gamma, or alpha = bound^2
    bound: float                   # bound on the norm itself
    achieved: float                # recomputed from the closed loop, max over the vertices
    achieved_per_vertex: tuple[float, ...]

    @property
    def gap(self) -> float:
        """bound / achieved - 1 (>= 0 up to solver accuracy)."""
        return self.bound / self.achieved - 1.0 if self.achieved > 0 else math.inf


@dataclass
class NormSynthesis:
    """A static gain from the mixed-norm LMIs, with each channel's LMI bound and achieved norm.

    Attributes
    ----------
    K : numpy.ndarray
        The gain, u = K x or u = K y.
    feedback : str
        ``"state"`` (u = K x) or ``"output"`` (u = K y).
    method : str
        ``"state"``, ``"joint"`` (X, N, M together) or ``"fixed_x"``.
    X : numpy.ndarray, shape (n, n)
        The common Lyapunov matrix.
    channels : dict of str to ChannelResult
        Per spec, keyed ``"<channel>:<norm>"``.
    objective : float
        Optimal value of sum rho_i t_i.
    max_real_pole : float
        Max over vertices of max Re(eig(A_cl)), 1/s.
    solution : aselib.control.lmi.LmiSolution
        Solver status and timing.
    N, M : numpy.ndarray or None
        The output-feedback variables of slide 56 (method "joint"), K = N M^-1.
    y_groups : dict
        Measurement groups of the plant (for :meth:`gain_blocks`).
    solver_seconds : float or None
        The solver's own time, s (solution.seconds adds cvxpy's compilation).
    objective_history : tuple of float
        Objective of each successful solve of :func:`synthesize_conditioned` (empty otherwise).
    conditioned : bool or None
        :func:`synthesize_conditioned` only: False if it stopped on a failed re-solve.
    """

    K: np.ndarray
    feedback: str                  # "state" (u = K x) or "output" (u = K y)
    method: str                    # "state", "joint" (X, N, M together) or "fixed_x"
    X: np.ndarray
    channels: dict[str, ChannelResult]
    objective: float
    max_real_pole: float           # max over vertices of max Re(eig(A_cl))
    solution: LmiSolution
    N: np.ndarray | None = None
    M: np.ndarray | None = None
    y_groups: dict = field(default_factory=dict)
    solver_seconds: float | None = None   # the solver's own time (solution.seconds adds cvxpy's compilation)
    objective_history: tuple[float, ...] = ()   # objective of each solve of :func:`synthesize_conditioned`
    conditioned: bool | None = None  # synthesize_conditioned: False if it stopped on a failed re-solve

    def gain_blocks(self) -> dict[str, np.ndarray]:
        """The columns of K by measurement group, e.g. {"feedback": K_fb, "feedforward": K_ff} (slide 53).

        Returns
        -------
        dict of str to numpy.ndarray
            Columns of K for each group of ``y_groups``.

        Raises
        ------
        ValueError
            For a state-feedback gain.
        """
        if self.feedback != "output":
            raise ValueError("gain blocks by measurement group exist for output feedback only")
        return {g: self.K[:, list(idx)] for g, idx in self.y_groups.items()}


def _as_plants(plant) -> list[GeneralizedPlant]:
    plants = [plant] if isinstance(plant, GeneralizedPlant) else list(plant)
    if not plants or not all(isinstance(p, GeneralizedPlant) for p in plants):
        raise TypeError("plant must be a GeneralizedPlant or a non-empty list of them (polytope vertices)")
    ref = plants[0]
    for k, p in enumerate(plants[1:], start=1):
        for name in ("A", "B_w", "B_u", "C_y"):
            if getattr(p, name).shape != getattr(ref, name).shape:
                raise ValueError(f"vertex {k}: {name} is {getattr(p, name).shape}, vertex 0 has "
                                 f"{getattr(ref, name).shape}")
        if p.channels != ref.channels or any(p.C_z[c].shape != ref.C_z[c].shape for c in ref.channels):
            raise ValueError(f"vertex {k}: performance channels differ from vertex 0")
    return plants


def _check_specs(specs, plant: GeneralizedPlant, n_vertices: int = 1) -> list[ChannelSpec]:
    specs = list(specs)
    if not specs or not all(isinstance(s, ChannelSpec) for s in specs):
        raise TypeError("specs must be a non-empty list of ChannelSpec")
    seen = set()
    for s in specs:
        if s.channel not in plant.C_z:
            raise ValueError(f"spec names channel {s.channel!r}; the plant has {list(plant.C_z)}")
        if s.scaling_blocks is not None:
            B, C, D, _ = plant.channel(s.channel)
            if B.shape[1] != C.shape[0] or sum(s.scaling_blocks) != B.shape[1]:
                raise ValueError(f"{s.label}: the channel is {C.shape[0]}x{B.shape[1]}; scaling_blocks "
                                 f"{s.scaling_blocks} need a square channel of size {sum(s.scaling_blocks)}")
            if np.any(D != 0):
                raise ValueError(f"{s.label}: scaling_blocks need no feedthrough from the channel's inputs")
        if s.vertices is not None and max(s.vertices) >= n_vertices:
            raise ValueError(f"{s.label}: vertex index {max(s.vertices)} but only {n_vertices} plant(s) given")
        if (s.channel, s.norm) in seen:
            raise ValueError(f"channel {s.channel!r} has two {s.norm} specs")
        seen.add((s.channel, s.norm))
    return specs


class _Design:
    """The cvxpy problem: the LMIs of every spec at every vertex with one X and one gain variable.

    Some of these LMIs are implied by others and are kept on purpose: X > 0 (a principal submatrix of every
    [[X, (C_c X)'], [C_c X, Q]] > 0), and the Lyapunov LMI of an H2/Hg channel whose inputs another H2/Hg channel at
    the same vertex also sees (a principal submatrix of that channel's). Without them the problem is the same, but
    Clarabel's path is not, and on notebook 04's problems it was not reliably cheaper: dropping the implied Lyapunov
    LMIs made the polytope's infeasibility certificate cheaper but sent the robust mixed design's re-solves in
    Lyapunov coordinates into numerical failures (more solves in all); without X > 0 each iteration of the
    polytope problem cost more; the Schur-complement form of [[F, B], [B', -I]] < 0 (F + B B' < 0, smaller cones)
    turned that certificate into an inaccurate one. Clarabel's time on these problems is its KKT factorisation.
    """

    def __init__(self, plants, specs, method, margin, X_fixed=None, drop_bounds=(), x_max=None):
        P0 = plants[0]
        n, nu = P0.n_states, P0.B_u.shape[1]
        self.method = method
        I_n = np.eye(n)
        cons = []
        if method == "fixed_x":
            X = X_fixed
            self.K = cp.Variable((nu, P0.C_y.shape[0]))
            W = self.K @ P0.C_y @ X
        else:
            X = cp.Variable((n, n), symmetric=True)
            cons.append(X >> margin * I_n)
            if x_max is not None:
                cons.append(X << x_max * I_n)
            if method == "state":
                W = cp.Variable((nu, n))                                     # W = K X
            else:                                                            # slide 56: N, M with M C_y = C_y X
                self.N = cp.Variable((nu, P0.C_y.shape[0]))
                self.M = cp.Variable((P0.C_y.shape[0], P0.C_y.shape[0]))
                cons.append(self.M @ P0.C_y == P0.C_y @ X)
                W = self.N @ P0.C_y
        self.X, self.W = X, W
        self.t, self.labels, self.scalings, objective = {}, [], {}, 0
        for s in specs:
            if s.scaling_blocks is not None:       # fixed level: no objective term, a scaling per vertex
                for k, P in enumerate(plants):
                    if s.at(k):
                        self.scalings[(s.channel, k)] = self._scaled_lmi(P, s, X, W, margin, cons)
                continue
            t = cp.Variable(name=f"t_{s.norm}_{s.channel}")
            self.t[(s.channel, s.norm)] = t
            objective = objective + s.weight * t
            if s.bound is not None and (s.channel, s.norm) not in drop_bounds:
                cons.append(t <= (s.bound if s.norm == "hinf" else s.bound**2))
            for k, P in enumerate(plants):
                if not s.at(k):
                    continue
                B, C, D, Du = P.channel(s.channel)
                AX = P.A @ X + P.B_u @ W
                CX = C @ X + Du @ W
                m, p = B.shape[1], C.shape[0]
                if s.norm == "hinf":
                    big = cp.bmat([[AX + AX.T, B, CX.T], [B.T, -t * np.eye(m), D.T], [CX, D, -t * np.eye(p)]])
                    cons.append(sym(big) << -margin * np.eye(n + m + p))
                    continue
                cons.append(sym(cp.bmat([[AX + AX.T, B], [B.T, -np.eye(m)]])) << -margin * np.eye(n + m))
                if s.norm == "h2":
                    Q = cp.Variable((p, p), symmetric=True)
                    cons.append(cp.trace(Q) <= t)
                else:
                    Q = t * np.eye(p)
                cons.append(sym(cp.bmat([[X, CX.T], [CX, Q]])) >> margin * np.eye(n + p))
        self.problem = cp.Problem(cp.Minimize(objective), cons)

    @staticmethod
    def _scaled_lmi(P, s, X, W, margin, cons):
        """[[A_c X + X A_c' + B S B', (C_c X)'], [C_c X, -bound^2 S]] < 0, S = blkdiag(S_k) > 0 (dscaling)."""
        B, C, _, Du = P.channel(s.channel)
        blocks = s.scaling_blocks
        parts = [cp.Variable((b, b), symmetric=True) for b in blocks]
        S = cp.bmat([[parts[i] if i == j else np.zeros((blocks[i], blocks[j])) for j in range(len(blocks))]
                     for i in range(len(blocks))])
        cons.extend(Sk >> margin * np.eye(Sk.shape[0]) for Sk in parts)
        AX, CX = P.A @ X + P.B_u @ W, C @ X + Du @ W
        n, r = P.n_states, sum(blocks)
        cons.append(sym(cp.bmat([[AX + AX.T + B @ S @ B.T, CX.T], [CX, -s.bound**2 * S]])) << -margin * np.eye(n + r))
        return S

    def gain(self, solver):
        if self.method == "fixed_x":
            return np.asarray(self.K.value), self.X, None, None
        X = 0.5 * (self.X.value + self.X.value.T)
        if self.method == "state":
            return np.linalg.solve(X, self.W.value.T).T, X, None, None   # K = W X^-1
        N, M = self.N.value, self.M.value
        if np.linalg.cond(M) > 1e12:
            raise LmiSolverFailure(f"{solver}: M of M C_y = C_y X is singular (cond {np.linalg.cond(M):.3g})")
        return np.linalg.solve(M.T, N.T).T, X, N, M                        # K = N M^-1 (slide 57)


def _verify_plant(plant, specs, feedback):
    for s in specs:
        B, C, D, Du = plant.channel(s.channel)
        if s.norm in ("h2", "hg") and np.any(D != 0):
            raise ValueError(f"{s.label}: D_zw must be zero on this channel (the {s.norm} norm is infinite "
                             f"with feedthrough)")
        if feedback == "output":
            Dy = plant.D_yw[:, list(plant.channel_inputs[s.channel])]
            if np.any(Dy != 0):
                raise ValueError(f"{s.label}: D_yw must be zero for the static output-feedback LMIs of slide 56 "
                                 f"(K D_yw = N M^-1 D_yw is not linear); make the measured weights strictly proper")


def synthesize(plant, specs, *, feedback: str = "state", method: str | None = None, X_fixed=None,
               margin: float = 1e-8, x_max: float | None = None, solver: str = DEFAULT_SOLVER,
               verify_rtol: float = 1e-3, accept_inaccurate: bool = False, **solver_options) -> NormSynthesis:
    """Mixed H2 / generalised-H2 / H-infinity static-gain synthesis by LMIs (slides 54-57).

    Minimises sum rho_i t_i (t_i = gamma or alpha, see the module docstring).

    feedback="state": u = K x, K = W X^-1 (exact for a single H2 or H-infinity channel on one plant).
    feedback="output": u = K y with the source's change of variables, method "joint" (default): X, N, M together
    under M C_y = C_y X, K = N M^-1 (slides 56-57; Crusius & Trofino, IEEE TAC 44(5), 1999). The equality forces
    range(C_y') to be X-invariant, a strong restriction of X: sufficient only, often far from the best static
    gain, and infeasible when C_y has rank < n and no such X stabilises. method "fixed_x": X given (`X_fixed`,
    e.g. from a state-feedback design) and the LMIs linear in K (B_u K C_y X); as conservative, differently.

    Every bound is checked afterwards against the norm recomputed from the closed loop at each vertex.

    Parameters
    ----------
    plant : GeneralizedPlant or list of GeneralizedPlant
        One plant, or polytope vertices: the LMIs hold at every vertex with one X and one gain, so the bounds hold
        over the whole polytope.
    specs : list of ChannelSpec
        The terms of the objective (at most one per channel and norm).
    feedback : {"state", "output"}, optional
        Default ``"state"``.
    method : {None, "state", "joint", "fixed_x"}, optional
        None picks "state" or "joint" by `feedback`.
    X_fixed : array_like, optional
        Symmetric positive-definite X for method "fixed_x" only.
    margin : float, optional
        Strict LMIs F < 0 imposed as F <= -margin I; positive. Default 1e-8.
    x_max : float, optional
        Upper bound X <= x_max I (keeps X bounded).
    solver : str, optional
        cvxpy solver. Default `DEFAULT_SOLVER`.
    verify_rtol : float, optional
        Relative excess of the achieved norm over the bound that is refused. Default 1e-3.
    accept_inaccurate : bool, optional
        Accept an "optimal_inaccurate" solve if the verification passes (the status stays in the result's
        `solution`); the bounds are then only as good as the verification. Default False.
    **solver_options
        Solver settings; default `SOLVER_SETTINGS` for the solver.

    Returns
    -------
    NormSynthesis
        The gain, X, each channel's bound and achieved norm.

    Raises
    ------
    TypeError
        If `plant` or `specs` are not of the types above.
    ValueError
        For inconsistent vertices, specs naming unknown channels or vertices, duplicate specs, an unknown feedback
        or method, a missing or invalid X_fixed (or one given without method "fixed_x"), a non-positive margin,
        D_zw != 0 on an H2/generalised-H2 channel, or D_yw != 0 with output feedback.
    aselib.control.lmi.LmiInfeasible
        Naming the bounded channel(s) responsible when the bounds are the cause, else the structure.
    aselib.control.lmi.LmiSolverFailure
        On a solver failure (with a hint when a hard bound is near its limit), a singular M, a gain that does not
        stabilise every vertex, or a bound below the achieved norm by more than `verify_rtol`.
    """
    plants = _as_plants(plant)
    specs = _check_specs(specs, plants[0], len(plants))
    if feedback not in ("state", "output"):
        raise ValueError(f"feedback must be 'state' or 'output', got {feedback!r}")
    if feedback == "state":
        if method not in (None, "state"):
            raise ValueError(f"state feedback has no method {method!r}")
        method = "state"
    else:
        method = method or "joint"
        if method not in ("joint", "fixed_x"):
            raise ValueError(f"output feedback method must be 'joint' or 'fixed_x', got {method!r}")
    if method == "fixed_x":
        if X_fixed is None:
            raise ValueError("method 'fixed_x' needs X_fixed (e.g. the X of a state-feedback design)")
        X_fixed = as_matrix(X_fixed, "X_fixed")
        if X_fixed.shape != plants[0].A.shape or np.min(np.linalg.eigvalsh(0.5 * (X_fixed + X_fixed.T))) <= 0:
            raise ValueError("X_fixed must be symmetric positive definite with the size of A")
    elif X_fixed is not None:
        raise ValueError("X_fixed is used only with feedback='output', method='fixed_x'")
    if not (math.isfinite(margin) and margin > 0):
        raise ValueError(f"LMI margin must be positive, got {margin!r}")
    for P in plants:
        _verify_plant(P, specs, feedback)
    options = _settings(solver, solver_options)
    design = _Design(plants, specs, method, margin, X_fixed, x_max=x_max)
    try:
        solution = solve_lmi(design.problem, solver, accept_inaccurate=accept_inaccurate, **options)
    except LmiInfeasible as exc:
        raise _diagnose(plants, specs, method, margin, X_fixed, x_max, solver, options, exc) from exc
    except LmiSolverFailure as exc:
        hint = _unbounded_hint(plants, specs, method, margin, X_fixed, x_max, solver, options)
        raise LmiSolverFailure(f"{_STRUCTURE[method]} LMIs ({', '.join(s.label for s in specs)}): {exc}{hint}") \
            from exc
    if design.problem.value is None or not np.isfinite(design.problem.value):
        raise LmiSolverFailure(f"{solver}: status {solution.status} but no finite solution returned")
    K, X, N, M = design.gain(solver)
    results, worst_pole = {}, -math.inf
    for P in plants:
        worst_pole = max(worst_pole, float(np.max(np.linalg.eigvals(
            P.closed_loop(K, P.channels[0], feedback).A).real)))
    if worst_pole >= 0:
        raise LmiSolverFailure(f"{solver}: the LMI gain does not stabilise every vertex (max Re = {worst_pole:.3g})")
    for s in specs:
        if s.scaling_blocks is not None:
            t = bound = s.bound
            per_vertex = tuple(_scaled_hinf(P.closed_loop(K, s.channel, feedback), design.scalings[(s.channel, k)])
                               for k, P in enumerate(plants) if s.at(k))
        else:
            t = float(design.t[(s.channel, s.norm)].value)
            bound = t if s.norm == "hinf" else math.sqrt(max(t, 0.0))
            per_vertex = tuple(achieved_norm(P.closed_loop(K, s.channel, feedback), s.norm)
                               for k, P in enumerate(plants) if s.at(k))
        res = ChannelResult(s.channel, s.norm, s.weight, t, bound, max(per_vertex), per_vertex)
        if res.achieved > bound * (1 + verify_rtol) + 1e-12:
            raise LmiSolverFailure(f"{solver}: {s.label}: achieved norm {res.achieved:.6g} exceeds the LMI bound "
                                   f"{bound:.6g}; the solve is not trusted")
        results[f"{s.channel}:{s.norm}"] = res
    return NormSynthesis(K, feedback, method, X, results, float(design.problem.value), worst_pole, solution, N, M,
                         dict(plants[0].y_groups), _solver_time(design.problem))


def _scaled_hinf(sys, S) -> float:
    """||S^-1/2 T S^1/2||_inf (= ||D^1/2 T D^-1/2||_inf with D = S^-1) of a channel closed loop."""
    S = 0.5 * (S.value + S.value.T)
    w, V = np.linalg.eigh(S)
    half, inv_half = (V * np.sqrt(w)) @ V.T, (V / np.sqrt(w)) @ V.T
    A, B, C, D = _abcd(sys)
    return hinf_norm((A, B @ half, inv_half @ C, inv_half @ D @ half))


def _solver_time(problem) -> float | None:
    stats = problem.solver_stats
    return None if stats is None or stats.solve_time is None else float(stats.solve_time)


def _unbounded_hint(plants, specs, method, margin, X_fixed, x_max, solver, options) -> str:
    """After a solver failure with hard bounds: the LMI values reached without them (a bound near its limit?)."""
    bounded = [s for s in specs if s.bound is not None and s.scaling_blocks is None]
    if not bounded:
        return ""
    d = _Design(plants, specs, method, margin, X_fixed, x_max=x_max,
                drop_bounds=tuple((s.channel, s.norm) for s in bounded))
    try:
        solve_lmi(d.problem, solver, **options)
    except Exception:                       # the hint is best effort; the original failure is what is raised
        return ""
    parts = []
    for s in bounded:
        t = float(d.t[(s.channel, s.norm)].value)
        parts.append(f"{s.label}: bound {s.bound:g}, {t if s.norm == 'hinf' else math.sqrt(max(t, 0)):.4g} "
                     f"without the bounds")
    return "; solvable without the hard bounds, so a bound may be at or beyond its limit (" + "; ".join(parts) + ")"


_STRUCTURE = {"state": "state-feedback", "joint": "output-feedback (M C_y = C_y X)",
              "fixed_x": "fixed-X output-feedback"}


def _diagnose(plants, specs, method, margin, X_fixed, x_max, solver, options, exc) -> LmiInfeasible:
    """Name the LMIs behind an infeasibility: the bounds (tried one at a time) or the stabilisation itself."""
    bounded = [s for s in specs if s.bound is not None and s.scaling_blocks is None]
    structure = _STRUCTURE[method]

    def feasible(drop):
        d = _Design(plants, specs, method, margin, X_fixed, drop_bounds=drop, x_max=x_max)
        return solve_lmi(d.problem, solver, raise_infeasible=False, accept_inaccurate=True, **options).feasible

    keys = tuple((s.channel, s.norm) for s in bounded)
    if not bounded or not feasible(keys):
        what = "no gain K satisfies them with the given X" if method == "fixed_x" else \
            "no X > 0 and gain satisfy them"
        return LmiInfeasible(f"{structure} LMIs ({', '.join(s.label for s in specs)}) infeasible without any "
                             f"bound: {what} ({exc})")
    culprits = [s for s in bounded if not feasible(tuple(k for k in keys if k != (s.channel, s.norm)))]
    if culprits:
        names = "; ".join(f"{s.label} with ||T|| <= {s.bound:g}" for s in culprits)
        return LmiInfeasible(f"{structure} LMIs infeasible: the bound(s) cannot be met: {names} ({exc})")
    return LmiInfeasible(f"{structure} LMIs infeasible: each bound alone is feasible but not all together: "
                         f"{'; '.join(s.label + f' <= {s.bound:g}' for s in bounded)} ({exc})")


def synthesize_conditioned(plant, specs, *, max_solves: int = 4, condition_target: float = 10.0,
                           **options) -> NormSynthesis:
    """:func:`synthesize`, re-solved in the coordinates of its own Lyapunov matrix until that matrix is near I.

    An interior-point solver stops early on an LMI whose optimal X spans many decades (e.g. a closed-loop mode
    left nearly neutral makes X huge along it): the objective it returns is then above the optimum and moves with
    round-off. After each solve the plants are put in the coordinates x = T x_s with X_s = R R', T <- T R (a
    similarity: every norm and every gain unchanged), so that the next solve's X is near I, until
    cond(X_s) <= `condition_target`. If a re-solve fails, it is tried once with half the step (R = X_s^(1/4)); if
    that fails too, the last verified solve is returned with ``conditioned`` False.

    Parameters
    ----------
    plant : GeneralizedPlant or list of GeneralizedPlant
        As for :func:`synthesize`.
    specs : list of ChannelSpec
        As for :func:`synthesize`.
    max_solves : int
        At most this many solves (the first included).
    condition_target : float
        Stop when the Lyapunov matrix of the last solve, in its coordinates, has a condition number at most this.
    **options
        Keyword arguments of :func:`synthesize`.

    Returns
    -------
    NormSynthesis
        Gain and X in the caller's coordinates; ``objective_history`` lists the objective of every successful
        solve, ``conditioned`` says whether the last re-solve succeeded.

    Raises
    ------
    ValueError
        For `max_solves` below 1 (and whatever :func:`synthesize` raises for bad input).
    LmiSolverFailure
        When the first solve fails or a solve returns an X that is not positive definite.

    Notes
    -----
    The similarity leaves the norms of a given gain unchanged, and the state-feedback LMIs are invariant under it
    (up to `margin` and `x_max`, which act on the identity). The output-feedback LMIs are not: the "joint"
    structure M C_y = C_y X restricts X differently in other coordinates. The full step (T T' = X of the last
    solve) keeps the last solution feasible (with X_s = I and M_s = I), so its re-solve cannot end above it (up to
    `margin` and solver accuracy); the half step (R = X_s^(1/4)) does not, and its objective may be higher (it is
    accepted all the same). An `X_fixed` passed in `options` (method "fixed_x") is used unchanged in the
    transformed coordinates, i.e. as a different X.
    """
    if max_solves < 1:
        raise ValueError(f"max_solves must be at least 1, got {max_solves}")
    plants = _as_plants(plant)
    T = np.eye(plants[0].n_states)
    history = []
    design = synthesize(plants, specs, **options)
    history.append(design.objective)
    conditioned = True
    for _ in range(max_solves - 1):
        w, V = np.linalg.eigh(0.5 * (design.X + design.X.T))
        if w[0] <= 0:
            raise LmiSolverFailure(f"synthesize_conditioned: X is not positive definite (min eig {w[0]:.3g})")
        if w[-1] / w[0] <= condition_target:
            break
        for power in (0.5, 0.25):
            T_next = T @ ((V * w ** power) @ V.T)
            try:
                trial = synthesize([P.transform_states(T_next) for P in plants], specs, **options)
            except LmiError:
                continue
            T, design = T_next, trial
            history.append(design.objective)
            break
        else:
            conditioned = False
            break
    if design.feedback == "state":
        K = np.linalg.solve(T.T, design.K.T).T      # u = K_s x_s = K_s T^-1 x
    else:
        K = design.K                                # u = K y: coordinate-free
    return NormSynthesis(K, design.feedback, design.method, T @ design.X @ T.T, design.channels, design.objective,
                         design.max_real_pole, design.solution, design.N, design.M, design.y_groups,
                         design.solver_seconds, tuple(history), conditioned)
