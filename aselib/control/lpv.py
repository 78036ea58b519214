"""LPV H2 gain-scheduled state feedback on a grid of scheduling parameters (talk slide 91).

Plant x' = A(U) x + B(eps) u + B1 d, performance z = C x + D u, B1 = I, C = [I; 0], D = [0; w_u], on the physical
(SI) states as slide 91 writes it, so that the input weight w_u is the only free weight of gamma. A
:class:`ScaledPlant` is a change of variables for the solver's conditioning only: B1 = I and C = I keep meaning the
physical states (B1 and C are transformed with A and B), so gamma and the physical gain do not depend on it. With a parameter-dependent
Lyapunov matrix written in its dual form Y(U, eps) = X(U, eps)^-1 and W(U, eps) = K(U, eps) Y(U, eps), the H2
conditions of slide 91 become, at every grid point and for both signs of the speed rate |U'| <= nu,

    He(A Y + B W) -+ nu dY/dU + B1 B1' < 0,      [[Z, C Y + D W], [(C Y + D W)', Y]] > 0,      trace(Z) < gamma^2,

so gamma bounds the H2 norm (the square root of the trace, as on slide 91, "Trace(W) < gamma^2"). Y and W are
affine in the normalised speed and in eps; eps is taken as frozen (its rate is not bounded on slide 92, so no
dY/deps term can be carried: assumption). K(U, eps) = W Y^-1 is evaluated anywhere in the box, between grid points
too. The controller uses the full state, the aerodynamic lag states included (they are not measurable: an observer
would be needed in practice).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import control
import cvxpy as cp
import numpy as np

from aselib.control.lmi import LmiSolution, solve_lmi, sym


@dataclass(frozen=True)
class ScaledPlant:
    """State scaling x = T x_s and input scaling u = u_scale u_s, a change of variables for conditioning only.

    In scaled variables the disturbance input is B1_s = T^-1 B1 = T^-1 and the performance output C_s = C T = T, the
    input weight w_u u = (w_u u_scale) u_s: the H2 problem, gamma and the physical gain are those of the SI states.

    Attributes
    ----------
    state_scale : numpy.ndarray, shape (n,)
        Diagonal of T.
    input_scale : float
        u_scale.
    """

    state_scale: np.ndarray
    input_scale: float

    @classmethod
    def identity(cls, n_states: int) -> "ScaledPlant":
        """No scaling: the LMIs on the physical (SI) states, as slide 91 writes them (B1 = I, C = I).

        Parameters
        ----------
        n_states : int
            Number of states n.

        Returns
        -------
        ScaledPlant
            T = I (n x n) and u_scale = 1.
        """
        return cls(np.ones(int(n_states)), 1.0)

    def scale(self, a, b):
        """The scaled model matrices: A_s = T^-1 A T, B_s = T^-1 B u_scale.

        Parameters
        ----------
        a : numpy.ndarray, shape (n, n)
            Physical state matrix.
        b : numpy.ndarray, shape (n, 1)
            Physical input matrix.

        Returns
        -------
        a_s : numpy.ndarray, shape (n, n)
            Scaled state matrix.
        b_s : numpy.ndarray, shape (n, 1)
            Scaled input matrix.
        """
        t = np.diag(self.state_scale)
        t_inv = np.diag(1.0 / self.state_scale)
        return t_inv @ a @ t, t_inv @ b * self.input_scale

    def disturbance_input(self) -> np.ndarray:
        """B1 = I of the physical states, in scaled variables: T^-1.

        Returns
        -------
        numpy.ndarray, shape (n, n)
            The diagonal matrix T^-1.
        """
        return np.diag(1.0 / np.asarray(self.state_scale, dtype=float))

    def performance_output(self) -> np.ndarray:
        """C = I of the physical states, in scaled variables: T.

        Returns
        -------
        numpy.ndarray, shape (n, n)
            The diagonal matrix T.
        """
        return np.diag(np.asarray(self.state_scale, dtype=float))

    def gain_to_physical(self, k_scaled):
        """Physical gain K = u_scale K_s T^-1 of a gain of the scaled plant.

        Parameters
        ----------
        k_scaled : array_like, shape (1, n)
            Gain u_s = K_s x_s.

        Returns
        -------
        numpy.ndarray, shape (1, n)
            Gain u = K x.
        """
        return self.input_scale * np.asarray(k_scaled) / self.state_scale[None, :]

    def gain_to_scaled(self, k_physical):
        """Gain of the scaled plant K_s = K T / u_scale of a physical gain.

        Parameters
        ----------
        k_physical : array_like, shape (1, n)
            Gain u = K x.

        Returns
        -------
        numpy.ndarray, shape (1, n)
            Gain u_s = K_s x_s.
        """
        return np.asarray(k_physical) * self.state_scale[None, :] / self.input_scale


@dataclass
class LpvDesign:
    """An LPV H2 state-feedback design; :meth:`gain` gives the physical gain anywhere in the box.

    Attributes
    ----------
    gamma : float
        The H2 bound sqrt(trace Z) minimised by the LMIs.
    speeds : numpy.ndarray
        Design grid of speeds, m/s.
    effectiveness : numpy.ndarray
        Design grid of flap effectiveness.
    rate_bound : float
        Bound nu on |U'|, m/s^2.
    input_weight : float
        w_u, the weight on the scaled input in z.
    scaling : ScaledPlant
        The state and input scaling.
    y_blocks : tuple of numpy.ndarray
        (Y0, Y1, Y2) of Y = Y0 + Y1 dU + Y2 eps (dU the speed normalised to [-1, 1] over the grid).
    w_blocks : tuple of numpy.ndarray
        (W0, W1, W2) of W, likewise.
    solution : aselib.control.lmi.LmiSolution
        Solver status and timing.
    plant : callable
        ``plant(U, eps) -> (A, B)``, the physical frozen model.
    n_lmis : int
        Number of LMI constraints imposed.
    """

    gamma: float
    speeds: np.ndarray
    effectiveness: np.ndarray
    rate_bound: float
    input_weight: float
    scaling: ScaledPlant
    y_blocks: tuple[np.ndarray, np.ndarray, np.ndarray]
    w_blocks: tuple[np.ndarray, np.ndarray, np.ndarray]
    solution: LmiSolution
    plant: Callable
    n_lmis: int

    def __post_init__(self):
        # gains already computed, by (speed, eps): a constant-speed simulation asks for the same one at every step
        self._gains: dict[tuple[float, float], np.ndarray] = {}

    def _basis(self, speed, eps):
        centre = 0.5 * (self.speeds.min() + self.speeds.max())
        half = 0.5 * (self.speeds.max() - self.speeds.min())
        return (1.0, (speed - centre) / half, eps)

    def lyapunov_matrix(self, speed: float, eps: float) -> np.ndarray:
        """Y(U, eps) = X(U, eps)^-1, the dual Lyapunov matrix of the design (scaled states), affine in U and eps.

        Y = Y0 + Y1 dU + Y2 eps, dU the speed normalised to [-1, 1] over the design grid (no range check).

        Parameters
        ----------
        speed : float
            Flow speed U, m/s.
        eps : float
            Flap effectiveness.

        Returns
        -------
        numpy.ndarray, shape (n, n)
            The symmetric matrix Y at (U, eps), in scaled states.
        """
        f = self._basis(speed, eps)
        return sum(fi * yi for fi, yi in zip(f, self.y_blocks))

    def scaled_gain(self, speed: float, eps: float) -> np.ndarray:
        """K_s(U, eps) = W Y^-1 of the scaled plant (no range check).

        Parameters
        ----------
        speed : float
            Flow speed U, m/s; positive.
        eps : float
            Flap effectiveness, in (0, 1].

        Returns
        -------
        numpy.ndarray, shape (1, n)
            The scaled gain.
        """
        f = self._basis(speed, eps)
        y = self.lyapunov_matrix(speed, eps)
        w = sum(fi * wi for fi, wi in zip(f, self.w_blocks))
        return np.linalg.solve(y.T, w.T).T   # K = W Y^-1

    def gain(self, speed: float, eps: float) -> np.ndarray:
        """K(U, eps) in physical units: beta (rad) = K x (1 x n).

        The gain of a (speed, eps) asked for before is reused (the same numbers: a constant-speed closed loop asks
        at every right-hand-side evaluation); each call returns its own copy.

        Parameters
        ----------
        speed : float
            Flow speed U, m/s; positive.
        eps : float
            Flap effectiveness, in (0, 1].

        Returns
        -------
        numpy.ndarray, shape (1, n)
            The physical gain.

        Raises
        ------
        ValueError
            If speed or eps is outside its range.
        """
        key = (float(speed), float(eps))
        known = self._gains.get(key)
        if known is None:
            _check_box(speed, eps)
            if len(self._gains) >= _GAIN_MEMO:
                self._gains.clear()
            known = self._gains[key] = self.scaling.gain_to_physical(self.scaled_gain(speed, eps))
        return known.copy()

    def closed_loop(self, speed: float, eps: float, gain_scaled: np.ndarray | None = None) -> control.StateSpace:
        """The frozen closed loop (in scaled variables) from d to z = [x; w_u u] of the physical states.

        Parameters
        ----------
        speed : float
            Flow speed U, m/s; positive.
        eps : float
            Flap effectiveness, in (0, 1].
        gain_scaled : numpy.ndarray, shape (1, n), optional
            A scaled gain to use instead of the scheduled one.

        Returns
        -------
        control.StateSpace
            The closed loop in scaled states, with B1_s = T^-1 and C_s = [T; w_u u_scale K_s] (the physical x and
            w_u u as outputs).
        """
        a, b = self.scaling.scale(*self.plant(speed, eps))
        k = self.scaled_gain(speed, eps) if gain_scaled is None else gain_scaled
        n = a.shape[0]
        c = np.vstack([self.scaling.performance_output(), self.input_weight * self.scaling.input_scale * k])
        return control.ss(a + b @ k, self.scaling.disturbance_input(), c, np.zeros((n + 1, n)))


_GAIN_MEMO = 4096    # gains kept per design (a speed ramp asks at every step: the memo is emptied when full)


def _check_box(speed, eps):
    if not (math.isfinite(speed) and speed > 0):
        raise ValueError(f"flow speed must be positive and finite, got {speed!r}")
    if not (math.isfinite(eps) and 0 < eps <= 1):
        raise ValueError(f"flap effectiveness eps must lie in (0, 1], got {eps!r}")


def synthesize_lpv_h2(plant: Callable, speeds, effectiveness, *, rate_bound: float,
                      scaling: ScaledPlant | None = None, input_weight: float = 1.0, solver: str = "CLARABEL",
                      margin: float = 1e-6, **solver_options) -> LpvDesign:
    """Solve the grid LMIs of slide 91 and return the design (gamma = sqrt(trace Z) minimised).

    Parameters
    ----------
    plant : callable
        ``plant(U, eps) -> (A, B)``, the physical matrices of the frozen model (single input).
    speeds : array_like
        Design grid of speeds, m/s (at least two distinct, all positive).
    effectiveness : array_like
        Design grid of flap effectiveness, each in (0, 1].
    rate_bound : float
        nu, the bound on |U'|, m/s^2; >= 0.
    scaling : ScaledPlant, optional
        State and input scaling applied before the LMIs (conditioning only). Default: none
        (:meth:`ScaledPlant.identity`).
    input_weight : float, optional
        w_u; positive. Default 1.
    solver : str, optional
        cvxpy solver. Default ``"CLARABEL"``.
    margin : float, optional
        Strict LMIs imposed with this margin. Default 1e-6.
    **solver_options
        Passed to :func:`aselib.control.lmi.solve_lmi`.

    Returns
    -------
    LpvDesign
        gamma, the Y and W blocks and the grid.

    Raises
    ------
    ValueError
        For a grid point outside the box, a negative rate bound, a non-positive input weight, or fewer than two
        distinct speeds.
    aselib.control.lmi.LmiInfeasible
        If the LMIs are infeasible.
    aselib.control.lmi.LmiSolverFailure
        On a failed or inaccurate solve.
    """
    lmis = _LpvLmis(plant, speeds, effectiveness, rate_bound, scaling, [input_weight], margin, parametric=False)
    return lmis.solve(input_weight, solver, **solver_options)


def synthesize_lpv_h2_weights(plant: Callable, speeds, effectiveness, *, rate_bound: float, input_weights,
                              scaling: ScaledPlant | None = None, solver: str = "CLARABEL", margin: float = 1e-6,
                              **solver_options) -> list[LpvDesign]:
    """:func:`synthesize_lpv_h2` for several input weights w_u: one cvxpy problem with w_u a parameter, compiled
    once and re-solved for each weight (the compilation costs more than the solve on the grid LMIs of slide 91).

    The solver sees the same LMIs as :func:`synthesize_lpv_h2` for each weight (its matrices equal to rounding:
    cvxpy forms the weight's coefficients from the parameter, tested to agree with the one-weight designs).

    Parameters
    ----------
    plant : callable
        As for :func:`synthesize_lpv_h2`.
    speeds, effectiveness : array_like
        The design grid, as for :func:`synthesize_lpv_h2`.
    rate_bound : float
        nu, m/s^2; >= 0.
    input_weights : sequence of float
        The weights w_u, each positive.
    scaling : ScaledPlant, optional
        As for :func:`synthesize_lpv_h2`.
    solver : str, optional
        cvxpy solver. Default ``"CLARABEL"``.
    margin : float, optional
        Strict LMIs imposed with this margin. Default 1e-6.
    **solver_options
        Passed to :func:`aselib.control.lmi.solve_lmi`.

    Returns
    -------
    list of LpvDesign
        One design per weight, in order.

    Raises
    ------
    ValueError
        As :func:`synthesize_lpv_h2`, and for an empty list of weights.
    aselib.control.lmi.LmiInfeasible
        If the LMIs are infeasible for a weight.
    aselib.control.lmi.LmiSolverFailure
        On a failed or inaccurate solve.
    """
    weights = [float(w) for w in input_weights]
    if not weights:
        raise ValueError("input_weights is empty")
    lmis = _LpvLmis(plant, speeds, effectiveness, rate_bound, scaling, weights, margin, parametric=True)
    return [lmis.solve(w, solver, **solver_options) for w in weights]


class _LpvLmis:
    """The grid LMIs of slide 91 as one cvxpy problem; with ``parametric`` the input weight is a cvxpy Parameter
    (one compilation for several weights), else a constant (the one-weight problem)."""

    def __init__(self, plant, speeds, effectiveness, rate_bound, scaling, input_weights, margin, parametric):
        speeds = np.asarray(speeds, dtype=float)
        effectiveness = np.asarray(effectiveness, dtype=float)
        if scaling is None:
            scaling = ScaledPlant.identity(np.asarray(plant(float(speeds[0]), float(effectiveness[0]))[0]).shape[0])
        for u in speeds:
            for e in effectiveness:
                _check_box(u, e)
        if not (math.isfinite(rate_bound) and rate_bound >= 0):
            raise ValueError(f"rate bound must be >= 0, got {rate_bound!r}")
        for input_weight in input_weights:
            if not input_weight > 0:
                raise ValueError(f"input weight must be positive, got {input_weight!r}")
        centre = 0.5 * (speeds.min() + speeds.max())
        half = 0.5 * (speeds.max() - speeds.min())
        if half <= 0:
            raise ValueError("the speed grid needs at least two distinct speeds")
        a0, _ = scaling.scale(*plant(float(speeds[0]), float(effectiveness[0])))
        n = a0.shape[0]
        y = [cp.Variable((n, n), symmetric=True) for _ in range(3)]
        w = [cp.Variable((1, n)) for _ in range(3)]
        z = cp.Variable((n + 1, n + 1), symmetric=True)
        b1 = scaling.disturbance_input()
        c_perf = np.vstack([scaling.performance_output(), np.zeros((1, n))])
        if parametric:
            self.weight = cp.Parameter(nonneg=True, value=input_weights[0] * scaling.input_scale)
            d_perf = cp.vstack([np.zeros((n, 1)), cp.reshape(self.weight, (1, 1), order="F")])
        else:
            self.weight = None
            d_perf = np.vstack([np.zeros((n, 1)), [[input_weights[0] * scaling.input_scale]]])
        constraints = []
        for u in speeds:
            for e in effectiveness:
                a, b = scaling.scale(*plant(float(u), float(e)))
                f = (1.0, (u - centre) / half, e)
                yy = f[0] * y[0] + f[1] * y[1] + f[2] * y[2]
                ww = f[0] * w[0] + f[1] * w[1] + f[2] * w[2]
                core = a @ yy + b @ ww
                core = core + core.T + b1 @ b1.T
                rate = (rate_bound / half) * y[1]
                for sign in (1.0, -1.0):
                    constraints.append(sym(core + sign * rate) << -margin * np.eye(n))
                block = cp.bmat([[z, c_perf @ yy + d_perf @ ww], [(c_perf @ yy + d_perf @ ww).T, yy]])
                constraints.append(sym(block) >> margin * np.eye(2 * n + 1))
        self.problem = cp.Problem(cp.Minimize(cp.trace(z)), constraints)
        self.y, self.w, self.z = y, w, z
        self.grid = (speeds, effectiveness, float(rate_bound), scaling, plant, len(constraints))

    def solve(self, input_weight, solver, **solver_options) -> LpvDesign:
        speeds, effectiveness, rate_bound, scaling, plant, n_lmis = self.grid
        if self.weight is not None:
            self.weight.value = input_weight * scaling.input_scale
        solution = solve_lmi(self.problem, solver, **solver_options)
        gamma = math.sqrt(max(float(np.trace(self.z.value)), 0.0))
        return LpvDesign(gamma, speeds, effectiveness, rate_bound, float(input_weight), scaling,
                         tuple(v.value.copy() for v in self.y), tuple(v.value.copy() for v in self.w), solution,
                         plant, n_lmis)


@dataclass
class Verification:
    """Frozen-point check on a grid: closed-loop spectral abscissa and H2 norm against gamma.

    Attributes
    ----------
    speeds : numpy.ndarray
        Speeds checked, m/s.
    effectiveness : numpy.ndarray
        Flap effectiveness values checked.
    max_real : numpy.ndarray, shape (n_speed, n_eps)
        Largest real part of the closed-loop eigenvalues, 1/s.
    h2 : numpy.ndarray, shape (n_speed, n_eps)
        Frozen H2 norm (sqrt of the trace, as gamma); inf where unstable.
    gamma : float
        The design's bound.
    """

    speeds: np.ndarray
    effectiveness: np.ndarray
    max_real: np.ndarray       # n_speed x n_eps
    h2: np.ndarray             # n_speed x n_eps (sqrt of the trace, as gamma)
    gamma: float

    @property
    def all_stable(self) -> bool:
        """Whether every frozen closed loop is stable."""
        return bool(np.all(self.max_real < 0))

    @property
    def worst_h2(self) -> float:
        """Largest frozen H2 norm over the grid."""
        return float(np.max(self.h2))


def verify_design(design: LpvDesign, speeds, effectiveness, fixed_gain: np.ndarray | None = None) -> Verification:
    """Each frozen point of a (denser) grid: stability of A + B K and its H2 norm by control.norm(sys, p=2).

    Parameters
    ----------
    design : LpvDesign
        The design.
    speeds : array_like
        Speeds, m/s.
    effectiveness : array_like
        Flap effectiveness values.
    fixed_gain : numpy.ndarray, shape (1, n), optional
        A physical gain replacing the scheduled one (e.g. an LQR, for comparison).

    Returns
    -------
    Verification
        Spectral abscissa and H2 norm at every point.
    """
    scaled = None if fixed_gain is None else design.scaling.gain_to_scaled(fixed_gain)
    speeds = np.asarray(speeds, dtype=float)
    effectiveness = np.asarray(effectiveness, dtype=float)
    max_real = np.zeros((len(speeds), len(effectiveness)))
    h2 = np.zeros_like(max_real)
    for i, u in enumerate(speeds):
        for j, e in enumerate(effectiveness):
            sys = design.closed_loop(float(u), float(e), scaled)
            max_real[i, j] = np.max(np.linalg.eigvals(sys.A).real)
            h2[i, j] = control.norm(sys, p=2) if max_real[i, j] < 0 else np.inf
    return Verification(speeds, effectiveness, max_real, h2, design.gamma)


def lqr_gain(plant: Callable, speed: float, eps: float, scaling: ScaledPlant | None, input_weight: float) -> np.ndarray:
    """An LQR gain at one operating point with the same weights as the LPV design (Q = I, R = w_u^2 on the physical
    states and input), physical.

    Parameters
    ----------
    plant : callable
        ``plant(U, eps) -> (A, B)``.
    speed : float
        Flow speed U, m/s; positive.
    eps : float
        Flap effectiveness, in (0, 1].
    scaling : ScaledPlant or None
        A conditioning change of variables (the weights stay those of the physical states), or None.
    input_weight : float
        w_u.

    Returns
    -------
    numpy.ndarray, shape (1, n)
        The physical gain, u = K x.

    Raises
    ------
    ValueError
        If speed or eps is outside its range.
    """
    _check_box(speed, eps)
    if scaling is None:
        scaling = ScaledPlant.identity(np.asarray(plant(speed, eps)[0]).shape[0])
    a, b = scaling.scale(*plant(speed, eps))
    t = scaling.performance_output()
    k, _, _ = control.lqr(a, b, t.T @ t, np.array([[(input_weight * scaling.input_scale) ** 2]]))
    return scaling.gain_to_physical(-np.asarray(k))
