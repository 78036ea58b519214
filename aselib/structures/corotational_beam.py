"""Co-rotational 2-D Euler-Bernoulli beam element and a Newton solver for large-rotation statics.

The talk's nonlinear structural model (slides 69-72) is a co-rotational beam: a local frame E translates and rotates
with each element (its first axis along the chord from node 1 to node 2), the local nodal variables p_l = [u_l,
theta_l1, theta_l2] are the straining deformations in that frame, and all geometric nonlinearity comes from the
frame's rigid-body motion through the transformation delta p_l = F delta p (slide 72: q_i = F^T q_il, tangent
K_t = F^T K_l F + sum_j q_il(j) d f_j). This module is the planar (2-D) version of that element, as derived by
Crisfield (CMAME 81, 1990; Non-linear Finite Element Analysis of Solids and Structures vol. 1, 1991, sec. 7.3) and
Battini & Pacoste (CMAME 191, 2002), with the local elongation of slide 71, u_l = (l_n^2 - l_o^2)/(l_n + l_o):

    B (= F) rows:  r^T,  e_3^T - z^T / l_n,  e_6^T - z^T / l_n,
        r = [-c, -s, 0, c, s, 0],  z = [s, -c, 0, -s, c, 0]   (c, s: cosine and sine of the current chord angle)

    f = B^T [N, M_1, M_2]
    K_t = B^T K_l B + z z^T N / l_n + (r z^T + z r^T) (M_1 + M_2) / l_n^2

with K_l = diag(EA/l_o, EI/l_o [[4, 2], [2, 4]]). Local rotations come from atan2 of the nodal and chord directions,
so the element has no limit on the total rotation (a beam rolled into a full circle), only on the local strain.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


class CorotationalError(ValueError):
    """Invalid beam data, or a Newton solve that did not converge."""


@dataclass
class CorotationalBeam:
    """A planar beam of straight elements between consecutive nodes; 3 DOF per node (u_x, u_y, theta).

    Attributes
    ----------
    nodes : numpy.ndarray, shape (n, 2)
        Node positions, m; n >= 2, consecutive nodes distinct.
    EA : numpy.ndarray, shape (n - 1,)
        Axial stiffness per element, N (a scalar is broadcast); positive.
    EI : numpy.ndarray, shape (n - 1,)
        Bending stiffness per element, N m^2 (a scalar is broadcast); positive.

    Raises
    ------
    CorotationalError
        On construction, for a malformed node array, non-positive stiffness or coincident nodes.
    """

    nodes: np.ndarray
    EA: np.ndarray
    EI: np.ndarray

    def __post_init__(self):
        self.nodes = np.asarray(self.nodes, float)
        if self.nodes.ndim != 2 or self.nodes.shape[1] != 2 or len(self.nodes) < 2:
            raise CorotationalError(f"nodes must be an (n >= 2, 2) array, got shape {self.nodes.shape}")
        n_el = len(self.nodes) - 1
        self.EA = np.broadcast_to(np.asarray(self.EA, float), (n_el,)).copy()
        self.EI = np.broadcast_to(np.asarray(self.EI, float), (n_el,)).copy()
        if np.any(self.EA <= 0) or np.any(self.EI <= 0):
            raise CorotationalError("EA and EI must be positive")
        d = np.diff(self.nodes, axis=0)
        self.L0 = np.hypot(d[:, 0], d[:, 1])
        if np.any(self.L0 <= 0):
            raise CorotationalError("two consecutive nodes coincide")
        self.beta0 = np.arctan2(d[:, 1], d[:, 0])

    @property
    def n_dof(self) -> int:
        """Number of degrees of freedom, three per node."""
        return 3 * len(self.nodes)


def cantilever(length: float, n_elements: int, EA: float, EI: float, angle: float = 0.0) -> CorotationalBeam:
    """A straight beam of `n_elements` equal elements from the origin at `angle` [rad] to the x axis.

    Parameters
    ----------
    length : float
        Beam length, m; positive.
    n_elements : int
        Number of elements, >= 1.
    EA : float
        Axial stiffness, N.
    EI : float
        Bending stiffness, N m^2.
    angle : float, optional
        Inclination to the x axis, rad. Default 0.

    Returns
    -------
    CorotationalBeam
        The beam, node 0 at the origin.

    Raises
    ------
    CorotationalError
        If the length is not positive, there is no element, or the stiffnesses are not positive.
    """
    if n_elements < 1 or not length > 0:
        raise CorotationalError("need length > 0 and at least one element")
    s = np.linspace(0.0, length, n_elements + 1)
    return CorotationalBeam(np.column_stack([s * np.cos(angle), s * np.sin(angle)]), EA, EI)


def element_response(beam: CorotationalBeam, e: int, ue: np.ndarray):
    """Global internal force (6,) and tangent stiffness (6, 6) of element `e` at element displacements `ue`.

    The co-rotational formulas of the module docstring (slides 71-72; Crisfield 1991, sec. 7.3).

    Parameters
    ----------
    beam : CorotationalBeam
        The beam.
    e : int
        Element index.
    ue : numpy.ndarray, shape (6,)
        Displacements of its two nodes [u_x1, u_y1, theta_1, u_x2, u_y2, theta_2] (m, rad).

    Returns
    -------
    f : numpy.ndarray, shape (6,)
        Internal force in global axes (N, N m).
    K : numpy.ndarray, shape (6, 6)
        Consistent tangent stiffness.
    """
    X1, X2 = beam.nodes[e], beam.nodes[e + 1]
    x1 = X1 + ue[0:2]
    x2 = X2 + ue[3:5]
    dx, dy = x2 - x1
    ln = np.hypot(dx, dy)
    c, s = dx / ln, dy / ln
    L0 = beam.L0[e]
    # local rotations: angle from the current chord to each rotated nodal tangent (no wrap-around)
    b0 = beam.beta0[e]
    t1, t2 = ue[2] + b0, ue[5] + b0
    th1 = np.arctan2(c * np.sin(t1) - s * np.cos(t1), c * np.cos(t1) + s * np.sin(t1))
    th2 = np.arctan2(c * np.sin(t2) - s * np.cos(t2), c * np.cos(t2) + s * np.sin(t2))
    ul = (ln ** 2 - L0 ** 2) / (ln + L0)               # slide 71
    k_ax = beam.EA[e] / L0
    k_b = beam.EI[e] / L0 * np.array([[4.0, 2.0], [2.0, 4.0]])
    N = k_ax * ul
    M = k_b @ np.array([th1, th2])
    r = np.array([-c, -s, 0.0, c, s, 0.0])
    z = np.array([s, -c, 0.0, -s, c, 0.0])
    B = np.vstack([r, np.array([0, 0, 1.0, 0, 0, 0]) - z / ln, np.array([0, 0, 0, 0, 0, 1.0]) - z / ln])
    Kl = np.zeros((3, 3))
    Kl[0, 0] = k_ax
    Kl[1:, 1:] = k_b
    f = B.T @ np.array([N, M[0], M[1]])
    K = B.T @ Kl @ B + np.outer(z, z) * N / ln + (np.outer(r, z) + np.outer(z, r)) * (M[0] + M[1]) / ln ** 2
    return f, K


def assemble(beam: CorotationalBeam, u: np.ndarray):
    """Global internal force vector and tangent stiffness at displacements `u` (3 per node).

    Parameters
    ----------
    beam : CorotationalBeam
        The beam.
    u : numpy.ndarray, shape (n_dof,)
        Global displacements (m, rad).

    Returns
    -------
    f : numpy.ndarray, shape (n_dof,)
        Internal force.
    K : numpy.ndarray, shape (n_dof, n_dof)
        Tangent stiffness.
    """
    f = np.zeros(beam.n_dof)
    K = np.zeros((beam.n_dof, beam.n_dof))
    for e in range(len(beam.L0)):
        idx = np.arange(3 * e, 3 * e + 6)
        fe, Ke = element_response(beam, e, u[idx])
        f[idx] += fe
        K[np.ix_(idx, idx)] += Ke
    return f, K


@dataclass
class StaticSolution:
    """Load-stepped Newton solution: displacements at each load level, and the Newton residual history.

    Attributes
    ----------
    load_factors : numpy.ndarray, shape (n_steps + 1,)
        Load factors lambda, from 0 to 1.
    displacements : numpy.ndarray, shape (n_steps + 1, n_dof)
        Displacements at each load factor, first row zero.
    residual_norms : list of list of float
        Per load step, the relative residual norms of its Newton iterations.
    iterations : numpy.ndarray
        Per load step, the index of the last Newton iteration.
    """

    load_factors: np.ndarray
    displacements: np.ndarray          # (n_steps + 1, n_dof), first row zero
    residual_norms: list = field(default_factory=list)   # per step, the list of relative residual norms
    iterations: np.ndarray = None

    @property
    def final(self) -> np.ndarray:
        """Displacements at the final load factor (lambda = 1)."""
        return self.displacements[-1]

    def tip(self, beam: CorotationalBeam) -> np.ndarray:
        """Deformed tip position (x, y) and rotation at the final load.

        Parameters
        ----------
        beam : CorotationalBeam
            The beam that was solved (for the undeformed tip position).

        Returns
        -------
        numpy.ndarray, shape (3,)
            [x, y] of the last node (m) and its rotation (rad).
        """
        u = self.final[-3:]
        return np.array([beam.nodes[-1, 0] + u[0], beam.nodes[-1, 1] + u[1], u[2]])


def solve_static(beam: CorotationalBeam, loads: np.ndarray, fixed_dofs, *, n_steps: int = 10, tol: float = 1e-10,
                 max_iter: int = 30) -> StaticSolution:
    """Equilibrium f_int(u) = lambda loads for lambda = 1/n_steps .. 1 (dead loads, fixed global directions).

    Full Newton with the consistent tangent; converged when |residual| <= tol * max(|loads|, 1) (or at the
    round-off floor, increment < 1e-13 |u| with residual < 1000 tol).

    Parameters
    ----------
    beam : CorotationalBeam
        The beam.
    loads : numpy.ndarray, shape (n_dof,)
        Dead nodal loads (N, N m), 3 per node.
    fixed_dofs : iterable of int
        DOFs held at zero; at least one (no rigid-body motion).
    n_steps : int, optional
        Number of equal load steps, >= 1. Default 10.
    tol : float, optional
        Relative residual tolerance. Default 1e-10.
    max_iter : int, optional
        Newton iterations allowed per step. Default 30.

    Returns
    -------
    StaticSolution
        Displacements at every load level and the residual history.

    Raises
    ------
    CorotationalError
        For loads of the wrong size, no or non-existent fixed DOFs, n_steps < 1, or a step that does not converge
        within `max_iter` iterations (take more load steps).
    """
    loads = np.asarray(loads, float)
    if loads.shape != (beam.n_dof,):
        raise CorotationalError(f"loads must have {beam.n_dof} entries (3 per node), got {loads.shape}")
    fixed = np.asarray(sorted(set(int(i) for i in fixed_dofs)), int)
    if len(fixed) == 0 or fixed.min() < 0 or fixed.max() >= beam.n_dof:
        raise CorotationalError("fixed_dofs must name existing DOFs and at least one (no rigid-body motion)")
    if n_steps < 1:
        raise CorotationalError("n_steps must be >= 1")
    free = np.setdiff1d(np.arange(beam.n_dof), fixed)
    scale = max(np.linalg.norm(loads), 1.0)
    u = np.zeros(beam.n_dof)
    lams = np.linspace(0.0, 1.0, n_steps + 1)
    history = [u.copy()]
    residuals, iterations = [], []
    for lam in lams[1:]:
        norms = []
        for it in range(max_iter):
            f, K = assemble(beam, u)
            res = lam * loads[free] - f[free]
            norms.append(np.linalg.norm(res) / scale)
            if norms[-1] <= tol:
                break
            du = np.linalg.solve(K[np.ix_(free, free)], res)
            u[free] += du
            if np.linalg.norm(du) <= 1e-13 * (1.0 + np.linalg.norm(u)) and norms[-1] <= 1e3 * tol:
                break                         # round-off floor of a stiff axial term: no further progress possible
        else:
            raise CorotationalError(f"Newton did not converge at load factor {lam:.3g} in {max_iter} iterations "
                                    f"(residual {norms[-1]:.2e}); use more load steps")
        residuals.append(norms)
        iterations.append(it)
        history.append(u.copy())
    return StaticSolution(lams, np.array(history), residuals, np.array(iterations))


def elastica_tip_load(load_parameter: float, n: int = 2001):
    """Reference solution of the inextensible elastica: cantilever, dead transverse tip load P, k = P L^2 / EI.

    Solves theta'' = -k cos(theta) on s in [0, 1] with theta(0) = 0, theta'(1) = 0 (scipy solve_bvp, tight
    tolerance) and integrates the position. Mattiasson (IJNME 17, 1981) tabulates the same numbers (k = 1: 0.05643,
    0.30172, 0.46135 rad).

    Parameters
    ----------
    load_parameter : float
        k = P L^2 / EI.
    n : int, optional
        Number of grid points in s. Default 2001.

    Returns
    -------
    shortening : float
        Horizontal tip shortening / L.
    deflection : float
        Tip deflection / L.
    angle : float
        Tip angle, rad.

    Raises
    ------
    CorotationalError
        If the boundary-value solver does not converge.
    """
    from scipy.integrate import cumulative_trapezoid, solve_bvp

    k = float(load_parameter)
    s = np.linspace(0.0, 1.0, n)
    guess = np.vstack([k * (s - s ** 2 / 2), k * (1 - s)])

    def rhs(_, y):
        return np.vstack([y[1], -k * np.cos(y[0])])

    def bc(ya, yb):
        return np.array([ya[0], yb[1]])

    sol = solve_bvp(rhs, bc, s, guess, tol=1e-10, max_nodes=200000)
    if not sol.success:
        raise CorotationalError(f"elastica reference did not converge: {sol.message}")
    th = sol.sol(s)[0]
    x = cumulative_trapezoid(np.cos(th), s, initial=0.0)
    y = cumulative_trapezoid(np.sin(th), s, initial=0.0)
    return 1.0 - x[-1], y[-1], th[-1]
