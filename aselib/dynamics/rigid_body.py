"""Rigid-body flight equations: trajectory-frame point mass, body-frame 6-DOF, steady turns (talk, slides 27-30).

Assumptions (the slides' own): flat, non-rotating earth with F_E inertial; still air, so the air-relative velocity
is the inertial velocity; constant mass and inertia; uniform gravity g along z_E (down).

Products of inertia (slide 29, eq. 43; slide 30). This module uses the *positive-integral* convention:
``Ixy = int(x y dm)``, ``Ixz = int(x z dm)``, ``Iyz = int(y z dm)``, and the inertia tensor is

    I = [[ Ixx, -Ixy, -Ixz],
         [-Ixy,  Iyy, -Iyz],
         [-Ixz, -Iyz,  Izz]]          (build it with `inertia_tensor`).

Slide 30's scalar moment equations are written in terms of the tensor *entries* of eq. 43 (no minus signs); they
equal ``I w' + w x (I w)`` when their "Ixy" is read as the entry I[0, 1] = -int(x y dm). `moments_slide30`
implements that form literally so it can be checked against the vector form.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np
from scipy.integrate import solve_ivp

from aselib.dynamics import frames
from aselib.dynamics._checks import angle as _angle, vector as _vec

__all__ = [
    "G0", "SimulationError", "inertia_tensor", "TrajectoryRates", "trajectory_force_equations",
    "body_force_equations", "body_moment_equations", "moments_slide30", "StateView", "SimulationResult",
    "RigidBody6DOF", "SteadyTurn", "steady_turn", "flight_path_rates", "TrajectoryAgreement",
    "trajectory_agreement",
]

G0 = 9.80665  # standard gravity [m/s^2]


class SimulationError(RuntimeError):
    """The 6-DOF integration failed, diverged (non-finite state) or hit the Euler-angle singularity."""


def _positive(value, name: str) -> float:
    x = float(value)
    if not (math.isfinite(x) and x > 0):
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    return x


def inertia_tensor(Ixx, Iyy, Izz, Ixy=0.0, Ixz=0.0, Iyz=0.0) -> np.ndarray:
    """Inertia tensor [kg m^2] from moments and positive-integral products (Ixy = int(x y dm), module docstring).

    Parameters
    ----------
    Ixx, Iyy, Izz : float
        Moments of inertia about the body axes, kg m^2.
    Ixy, Ixz, Iyz : float, optional
        Products of inertia in the positive-integral convention, kg m^2 (they enter the tensor negated). Default 0.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        The inertia tensor.

    Raises
    ------
    ValueError
        If the tensor is not finite, positive definite, or violates the triangle inequality I1 + I2 >= I3.
    """
    return _check_inertia(np.array([[Ixx, -Ixy, -Ixz], [-Ixy, Iyy, -Iyz], [-Ixz, -Iyz, Izz]], dtype=float))


def _check_inertia(I) -> np.ndarray:
    I = np.asarray(I, dtype=float)
    if I.shape != (3, 3) or not np.all(np.isfinite(I)):
        raise ValueError(f"inertia must be a finite 3x3 matrix, got shape {I.shape}")
    if not np.allclose(I, I.T, rtol=1e-12, atol=1e-12 * np.abs(I).max()):
        raise ValueError("inertia tensor must be symmetric")
    principal = np.linalg.eigvalsh(I)
    if principal[0] <= 0:
        raise ValueError(f"inertia tensor must be positive definite, principal moments {principal}")
    # A real mass distribution obeys the triangle inequality on its principal moments.
    if principal[0] + principal[1] < principal[2] * (1 - 1e-12):
        raise ValueError(f"principal moments {principal} violate I1 + I2 >= I3: not a physical body")
    return I


# ---------------------------------------------------------------------------------------------------------------
# Trajectory frame (slide 27)
# ---------------------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class TrajectoryRates:
    """Rates of the trajectory variables (slide 27, eq. 32-34).

    Attributes
    ----------
    V_dot : float
        Rate of airspeed, m/s^2.
    gamma_dot : float
        Rate of flight-path angle, rad/s.
    chi_dot : float
        Rate of heading, rad/s.
    """

    V_dot: float
    gamma_dot: float
    chi_dot: float


def trajectory_force_equations(*, V, gamma, mu, mass, thrust, lift, drag, side_force=0.0, alpha=0.0, beta=0.0,
                               g=G0) -> TrajectoryRates:
    """Point-mass force equations in the wind frame (slide 27, eq. 31-34), solved for V', gamma', chi'.

    Forces [N]: drag along -x_W, lift along -z_W, side force along +y_W, weight m g along z_E, thrust along x_B
    (eq. 31); alpha and beta place x_B relative to x_W (eq. 30). With alpha = beta = side_force = 0 this is exactly

        m V' = T - D - W sin(gamma);  m V gamma' = L cos(mu) - W cos(gamma);  m V cos(gamma) chi' = L sin(mu).

    Otherwise thrust contributes T cos(a)cos(b), -T cos(a)sin(b) and -T sin(a) along x_W, y_W, z_W, which the slide
    omits. Derived from m (V' x_W + omega_W x V x_W) = F with omega_W = S_W [mu', gamma', chi'] (eq. 23).

    Parameters
    ----------
    V : float
        Airspeed, m/s; positive.
    gamma : float
        Flight-path angle, rad.
    mu : float
        Wind-axis bank angle, rad.
    mass : float
        Mass, kg; positive.
    thrust, lift, drag : float
        Thrust (along x_B), lift and drag, N.
    side_force : float, optional
        Side force along +y_W, N. Default 0.
    alpha, beta : float, optional
        Angle of attack and sideslip placing the thrust line, rad. Default 0.
    g : float, optional
        Gravitational acceleration, m/s^2. Default `G0`.

    Returns
    -------
    TrajectoryRates
        V', gamma', chi'.

    Raises
    ------
    ValueError
        If V or mass is not positive or a force is not finite.
    aselib.dynamics.frames.GimbalLockError
        For a vertical flight path (chi' undefined).
    """
    V = _positive(V, "V")
    m = _positive(mass, "mass")
    gamma, mu = _angle(gamma, "gamma"), _angle(mu, "mu")
    thrust, lift, drag, side_force = (float(f) for f in _vec([thrust, lift, drag, side_force], 4,
                                                             "[thrust, lift, drag, side_force]"))
    cg, sg = math.cos(gamma), math.sin(gamma)
    if abs(cg) < frames.SINGULAR_TOL:
        raise frames.GimbalLockError("chi' is undefined for a vertical flight path (gamma = +-90 deg)")
    cm, sm = math.cos(mu), math.sin(mu)
    tx, ty, tz = thrust * (frames.C_WB(alpha, beta) @ np.array([1.0, 0.0, 0.0]))
    W = m * g
    Fx = tx - drag - W * sg
    Fy = ty + side_force + W * sm * cg
    Fz = tz - lift + W * cm * cg
    # Wind-axis rates from m V r_W = Fy, -m V q_W = Fz, then invert the lower 2x2 block of S_W.
    q_w, r_w = -Fz / (m * V), Fy / (m * V)
    return TrajectoryRates(V_dot=float(Fx / m), gamma_dot=float(cm * q_w - sm * r_w),
                           chi_dot=float((sm * q_w + cm * r_w) / cg))


# ---------------------------------------------------------------------------------------------------------------
# Body frame (slides 28-30)
# ---------------------------------------------------------------------------------------------------------------
def body_force_equations(v_B, omega_B, F_B, mass) -> np.ndarray:
    """[u', v', w'] from F_B = m (v_B' + omega_B x v_B) (slides 28-29, eq. 38-41).

    Parameters
    ----------
    v_B : array_like, shape (3,)
        Body velocity [u, v, w], m/s.
    omega_B : array_like, shape (3,)
        Body rates [p, q, r], rad/s.
    F_B : array_like, shape (3,)
        Total force in body axes, weight included, N.
    mass : float
        Mass, kg; positive.

    Returns
    -------
    numpy.ndarray, shape (3,)
        [u', v', w'], m/s^2.

    Raises
    ------
    ValueError
        For a wrong shape, a non-finite entry or a non-positive mass.
    """
    v, w, F = _vec(v_B, 3, "v_B"), _vec(omega_B, 3, "omega_B"), _vec(F_B, 3, "F_B")
    return F / _positive(mass, "mass") - frames.cross(w, v)


def body_moment_equations(omega_B, M_B, inertia) -> np.ndarray:
    """[p', q', r'] from M_B = I omega' + omega x (I omega) (slide 29, eq. 44) with the full tensor I.

    Parameters
    ----------
    omega_B : array_like, shape (3,)
        Body rates [p, q, r], rad/s.
    M_B : array_like, shape (3,)
        Moment about the centre of mass in body axes, N m.
    inertia : array_like, shape (3, 3)
        Inertia tensor, kg m^2 (see :func:`inertia_tensor`).

    Returns
    -------
    numpy.ndarray, shape (3,)
        [p', q', r'], rad/s^2.

    Raises
    ------
    ValueError
        For a wrong shape or non-finite vector, or if inertia is not a finite, symmetric, positive-definite 3 x 3 tensor obeying I1 + I2 >= I3.
    """
    w, M = _vec(omega_B, 3, "omega_B"), _vec(M_B, 3, "M_B")
    I = _check_inertia(inertia)
    return np.linalg.solve(I, M - frames.cross(w, I @ w))


def moments_slide30(omega_B, omega_dot_B, J) -> np.ndarray:
    """[L, M, N] by slide 30's scalar equations, with J the tensor of eq. 43 (entries used as printed).

    E.g. L = Jxx p' + Jxy (q' - p r) + Jxz (r' + p q) + Jyz (q^2 - r^2) - (Jyy - Jzz) q r. With positive-integral
    products, pass J = inertia_tensor(...), whose off-diagonal entries are the negated integrals.

    Parameters
    ----------
    omega_B : array_like, shape (3,)
        Body rates [p, q, r], rad/s.
    omega_dot_B : array_like, shape (3,)
        Body angular accelerations [p', q', r'], rad/s^2.
    J : array_like, shape (3, 3)
        Inertia tensor (entries of eq. 43), kg m^2.

    Returns
    -------
    numpy.ndarray, shape (3,)
        Moments [L, M, N], N m.

    Raises
    ------
    ValueError
        For a wrong shape or non-finite vector, or if J is not a finite, symmetric, positive-definite 3 x 3 tensor obeying I1 + I2 >= I3.
    """
    p, q, r = _vec(omega_B, 3, "omega_B")
    pd, qd, rd = _vec(omega_dot_B, 3, "omega_dot_B")
    J = _check_inertia(J)
    xx, yy, zz, xy, xz, yz = J[0, 0], J[1, 1], J[2, 2], J[0, 1], J[0, 2], J[1, 2]
    return np.array([
        xx * pd + xy * (qd - p * r) + xz * (rd + p * q) + yz * (q * q - r * r) - (yy - zz) * q * r,
        yy * qd + yz * (rd - p * q) + xy * (pd + q * r) + xz * (r * r - p * p) - (zz - xx) * p * r,
        zz * rd + xz * (pd - q * r) + yz * (qd + p * r) + xy * (p * p - q * q) - (xx - yy) * p * q,
    ])


# ---------------------------------------------------------------------------------------------------------------
# 6-DOF model
# ---------------------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class StateView:
    """Named view of one 6-DOF state, passed to the user's forces_moments(t, state).

    Attributes
    ----------
    position : numpy.ndarray, shape (3,)
        [x_N, y_E, z_D] in F_E, m (z down, altitude = -z_D).
    euler : numpy.ndarray, shape (3,)
        [phi, theta, psi], rad.
    quaternion : numpy.ndarray or None
        [q0..q3], normalised; None in Euler mode.
    velocity : numpy.ndarray, shape (3,)
        [u, v, w] in F_B, m/s.
    rates : numpy.ndarray, shape (3,)
        [p, q, r], rad/s.
    C_BE : numpy.ndarray, shape (3, 3)
        Attitude matrix (eq. 2).
    """

    position: np.ndarray
    euler: np.ndarray
    quaternion: np.ndarray | None
    velocity: np.ndarray
    rates: np.ndarray
    C_BE: np.ndarray

    @property
    def aero(self) -> frames.AeroAngles:
        """V, alpha, beta of the body velocity (eq. 24-25), still air."""
        return frames.aero_angles(self.velocity)


@dataclass(frozen=True)
class SimulationResult:
    """Time histories of a 6-DOF run; arrays have time along axis 0 (vectors are (N, 3)).

    Attributes
    ----------
    t : numpy.ndarray, shape (N,)
        Sample times, s.
    states : numpy.ndarray, shape (N, n_states)
        Raw state vectors (order of :attr:`RigidBody6DOF.state_names`).
    attitude : str
        ``"euler"`` or ``"quaternion"``.
    position : numpy.ndarray, shape (N, 3)
        [x_N, y_E, z_D], m.
    euler : numpy.ndarray, shape (N, 3)
        [phi, theta, psi], rad; always present (integrated in Euler mode, so psi may exceed pi; converted, in
        (-pi, pi], in quaternion mode).
    quaternion : numpy.ndarray or None
        (N, 4) normalised quaternions; None in Euler mode.
    velocity : numpy.ndarray, shape (N, 3)
        Body velocity, m/s.
    rates : numpy.ndarray, shape (N, 3)
        Body rates, rad/s.
    V, alpha, beta : numpy.ndarray, shape (N,)
        Airspeed (m/s), angle of attack and sideslip (rad) from eq. 24-25; NaN angles at zero airspeed.
    gamma, chi : numpy.ndarray, shape (N,)
        Flight-path angle and heading of the F_E velocity, rad (still air).
    mu : numpy.ndarray, shape (N,)
        Wind-axis bank (C_WE = C_WB C_BE, eq. 6 and 30), rad.
    nfev : int
        Number of right-hand-side evaluations.
    t_singular : float or None
        Time at which an Euler-mode run stopped at the singularity (only with
        ``simulate(..., stop_at_singularity=True)``), else None.
    """

    t: np.ndarray
    states: np.ndarray
    attitude: str
    position: np.ndarray
    euler: np.ndarray
    quaternion: np.ndarray | None
    velocity: np.ndarray
    rates: np.ndarray
    V: np.ndarray
    alpha: np.ndarray
    beta: np.ndarray
    gamma: np.ndarray
    chi: np.ndarray
    mu: np.ndarray
    nfev: int
    t_singular: float | None = None


ForcesMoments = Callable[[float, StateView], "tuple[np.ndarray, np.ndarray]"]


class RigidBody6DOF:
    """Rigid aircraft over a flat earth: 12 states (Euler) or 13 (quaternion), slides 16-30.

    State order: position [x_N, y_E, z_D], attitude ([phi, theta, psi] or [q0, q1, q2, q3]), body velocity
    [u, v, w], body rates [p, q, r]. Equations: position' = C_EB v_B; Euler rates by S_B^-1 (eq. 15) or
    q' = 0.5 Omega(omega) q; eq. 38-41 for v_B'; eq. 44 with the full inertia tensor for omega'.

    In Euler mode the run stops with a SimulationError when |cos(theta)| reaches `gimbal_tol` (eq. 15 is singular
    at theta = +-90 deg); the quaternion mode has no such limit.

    Parameters
    ----------
    mass : float
        Mass, kg; positive.
    inertia : array_like, shape (3, 3)
        Inertia tensor about the centre of mass, kg m^2 (see :func:`inertia_tensor`).
    forces_moments : callable
        ``forces_moments(t, state: StateView) -> (F_B, M_B)`` returns the aerodynamic + propulsive force [N] and
        moment about the centre of mass [N m] in body axes. The model adds the weight m g z_E itself; do not include
        it.
    attitude : {"euler", "quaternion"}, optional
        Attitude parametrisation. Default ``"euler"``.
    g : float, optional
        Gravitational acceleration, m/s^2. Default `G0`.
    gimbal_tol : float, optional
        In (0, 1): Euler mode stops when |cos(theta)| falls to this value. Default 1e-6.

    Raises
    ------
    ValueError
        For an unknown attitude mode, a non-positive mass, an unphysical inertia, a non-finite g or a gimbal_tol
        outside (0, 1).
    TypeError
        If `forces_moments` is not callable.
    """

    ATTITUDES = ("euler", "quaternion")

    def __init__(self, mass, inertia, forces_moments: ForcesMoments, *, attitude: str = "euler", g: float = G0,
                 gimbal_tol: float = 1e-6):
        if attitude not in self.ATTITUDES:
            raise ValueError(f"unknown attitude mode {attitude!r}; expected one of {self.ATTITUDES}")
        if not callable(forces_moments):
            raise TypeError("forces_moments must be callable as forces_moments(t, state) -> (F_B, M_B)")
        self.mass = _positive(mass, "mass")
        self.inertia = _check_inertia(inertia)
        # Checked and inverted once: derivative() is the inner loop of every simulation.
        self._inertia_inverse = np.linalg.inv(self.inertia)
        self.g = float(g)
        if not math.isfinite(self.g):
            raise ValueError(f"g must be finite, got {g!r}")
        if not 0 < gimbal_tol < 1:
            raise ValueError(f"gimbal_tol must lie in (0, 1), got {gimbal_tol!r}")
        self.gimbal_tol = float(gimbal_tol)  # Euler mode stops when |cos(theta)| falls to this value
        self.attitude = attitude
        self.forces_moments = forces_moments
        att = ("phi", "theta", "psi") if attitude == "euler" else ("q0", "q1", "q2", "q3")
        self.state_names = ("x_N", "y_E", "z_D") + att + ("u", "v", "w", "p", "q", "r")
        self.n_states = len(self.state_names)
        self._na = len(att)

    # -- state packing ------------------------------------------------------------------------------------------
    def pack_state(self, *, velocity, position=(0.0, 0.0, 0.0), rates=(0.0, 0.0, 0.0), euler=None,
                   quaternion=None) -> np.ndarray:
        """State vector from named parts; give the attitude as exactly one of euler or quaternion (converted).

        Parameters
        ----------
        velocity : array_like, shape (3,)
            Body velocity [u, v, w], m/s.
        position : array_like, shape (3,), optional
            [x_N, y_E, z_D], m. Default the origin.
        rates : array_like, shape (3,), optional
            [p, q, r], rad/s. Default zero.
        euler : array_like, shape (3,), optional
            [phi, theta, psi], rad.
        quaternion : array_like, shape (4,), optional
            [q0, q1, q2, q3] (normalised here in quaternion mode).

        Returns
        -------
        numpy.ndarray, shape (n_states,)
            The state vector in the model's attitude mode.

        Raises
        ------
        ValueError
            If both or neither of `euler` and `quaternion` are given, or a part has a wrong shape or is not finite.
        """
        if (euler is None) == (quaternion is None):
            raise ValueError("give exactly one of euler=[phi, theta, psi] or quaternion=[q0, q1, q2, q3]")
        if self.attitude == "euler":
            att = _vec(euler, 3, "euler") if euler is not None else frames.quat_to_euler(quaternion).as_array()
        else:
            att = frames.quat_normalize(quaternion) if quaternion is not None else frames.quat_from_euler(*euler)
        return np.concatenate([_vec(position, 3, "position"), att, _vec(velocity, 3, "velocity"),
                               _vec(rates, 3, "rates")])

    def unpack_state(self, x) -> StateView:
        """Named view of a state vector (the quaternion is normalised for C_BE and the Euler angles).

        Parameters
        ----------
        x : array_like, shape (n_states,)
            State vector.

        Returns
        -------
        StateView
            Position, attitude, velocity, rates and C_BE.

        Raises
        ------
        ValueError
            If `x` has the wrong length for the attitude mode.
        """
        x = np.asarray(x, dtype=float)
        if x.shape != (self.n_states,):
            raise ValueError(f"state must have shape ({self.n_states},) for attitude={self.attitude!r}, "
                             f"got {x.shape}; order {self.state_names}")
        k = 3 + self._na
        if self.attitude == "euler":
            euler, quat = x[3:6].copy(), None
            C = frames.C_BE(*euler)
        else:
            quat = frames.quat_normalize(x[3:7])
            C = frames.quat_to_C_BE(quat)
            euler = frames.euler_from_C(C).as_array()
        return StateView(x[0:3].copy(), euler, quat, x[k:k + 3].copy(), x[k + 3:k + 6].copy(), C)

    # -- dynamics ------------------------------------------------------------------------------------------------
    def derivative(self, t, x) -> np.ndarray:
        """dx/dt of the state at time t (see the class docstring for the equations).

        Parameters
        ----------
        t : float
            Time, s (passed to `forces_moments`).
        x : array_like, shape (n_states,)
            State vector.

        Returns
        -------
        numpy.ndarray, shape (n_states,)
            The state derivative.

        Raises
        ------
        SimulationError
            If the state or the loads are non-finite, or (Euler mode) the Euler-rate map is singular.
        ValueError
            If `forces_moments` does not return two 3-vectors.
        """
        x = np.asarray(x, dtype=float)
        if x.shape == (self.n_states,) and not np.all(np.isfinite(x)):
            raise SimulationError(f"state became non-finite at t = {t:.6g} s: the simulation diverged")
        s = self.unpack_state(x)
        F, M = self._loads(t, s)
        F_total = F + self.mass * self.g * s.C_BE[:, 2]  # weight m g z_E in body axes
        if self.attitude == "euler":
            try:
                att_dot = frames.S_B_inv(s.euler[0], s.euler[1]) @ s.rates
            except frames.GimbalLockError as exc:
                raise SimulationError(f"at t = {t:.6g} s: {exc}") from exc
        else:
            att_dot = frames.quat_derivative(x[3:7], s.rates)
        return np.concatenate([s.C_BE.T @ s.velocity, att_dot,
                               body_force_equations(s.velocity, s.rates, F_total, self.mass),
                               self._inertia_inverse @ (M - frames.cross(s.rates, self.inertia @ s.rates))])

    def _loads(self, t, s: StateView):
        out = self.forces_moments(t, s)
        try:
            F, M = out
            F = np.asarray(F, dtype=float).reshape(3)
            M = np.asarray(M, dtype=float).reshape(3)
        except (TypeError, ValueError):
            raise ValueError(f"forces_moments must return (F_B, M_B), two 3-vectors; got {out!r} at t = {t}") from None
        if not (np.all(np.isfinite(F)) and np.all(np.isfinite(M))):
            raise SimulationError(f"forces_moments returned non-finite loads at t = {t:.6g} s: F={F}, M={M}")
        return F, M

    def simulate(self, t_span, x0, *, t_eval=None, rtol: float = 1e-9, atol: float = 1e-9,
                 method: str = "DOP853", max_step: float = np.inf,
                 stop_at_singularity: bool = False) -> SimulationResult:
        """Integrate with scipy's solve_ivp; raises SimulationError naming the time on failure or divergence.

        In Euler mode the run ends where |cos(theta)| reaches `gimbal_tol`: by default that raises SimulationError;
        with ``stop_at_singularity=True`` the history up to that instant is returned (the event state appended as
        the last sample) and its time is ``result.t_singular``.

        Parameters
        ----------
        t_span : tuple of float
            (t0, t_final), s.
        x0 : array_like, shape (n_states,)
            Initial state (see :meth:`pack_state`).
        t_eval : array_like, optional
            Times at which to store the solution, s; default the solver's steps.
        rtol, atol : float, optional
            Relative and absolute tolerances of solve_ivp. Default 1e-9.
        method : str, optional
            solve_ivp method. Default ``"DOP853"``.
        max_step : float, optional
            Largest step, s. Default unbounded.
        stop_at_singularity : bool, optional
            Return (rather than raise) when an Euler-mode run reaches the singularity. Default False.

        Returns
        -------
        SimulationResult
            The time histories with derived angles.

        Raises
        ------
        ValueError
            If x0 has a wrong shape, is not finite, or (Euler mode) starts at the singularity.
        SimulationError
            If the integration fails, the state becomes non-finite, or the singularity is reached without
            ``stop_at_singularity``.
        """
        x0 = np.asarray(x0, dtype=float)
        if x0.shape != (self.n_states,):
            raise ValueError(f"x0 must have shape ({self.n_states},), got {x0.shape}; use pack_state")
        if not np.all(np.isfinite(x0)):
            raise ValueError(f"x0 must be finite, got {x0}")
        events = None
        if self.attitude == "euler":
            if abs(math.cos(x0[4])) <= self.gimbal_tol:
                raise ValueError(f"x0 has theta = {math.degrees(x0[4]):.6f} deg, at the Euler-angle singularity")

            # An adaptive step may jump over theta = 90 deg (where S_B^-1 blows up), so watch the signed cos(theta).
            side = math.copysign(1.0, math.cos(x0[4]))

            def gimbal(t, x):
                return side * math.cos(x[4]) - self.gimbal_tol
            gimbal.terminal = True
            events = [gimbal]
        sol = solve_ivp(self.derivative, t_span, x0, method=method, t_eval=t_eval, rtol=rtol, atol=atol,
                        max_step=max_step, events=events)
        if not sol.success:
            raise SimulationError(f"integration failed at t = {sol.t[-1]:.6g} s: {sol.message}")
        t_singular = None
        if sol.status == 1 and stop_at_singularity:
            t_singular = float(sol.t_events[0][0])
            if sol.t.size == 0 or sol.t[-1] < t_singular:
                sol.t = np.append(sol.t, t_singular)
                sol.y = np.column_stack([sol.y, sol.y_events[0][0]])
        elif sol.status == 1:
            t_hit = sol.t_events[0][0]
            theta = math.degrees(sol.y_events[0][0][4])
            raise SimulationError(f"Euler angles reached the singularity at t = {t_hit:.6g} s: theta = {theta:.4f} "
                                  f"deg (|cos theta| <= {self.gimbal_tol:g}); use attitude='quaternion'")
        Y = sol.y.T
        bad = ~np.all(np.isfinite(Y), axis=1)
        if bad.any():
            raise SimulationError(f"state became non-finite at t = {sol.t[np.argmax(bad)]:.6g} s")
        return self._result(sol.t, Y, sol.nfev, t_singular)

    def _result(self, t, Y, nfev, t_singular=None) -> SimulationResult:
        views = [self.unpack_state(y) for y in Y]
        vel = np.array([v.velocity for v in views])
        C = np.array([v.C_BE for v in views])
        # Samples at zero airspeed (e.g. a drop from rest) have no wind axes: their angles are NaN.
        moving = np.linalg.norm(vel, axis=1) > 0
        safe = np.where(moving[:, None], vel, [1.0, 0.0, 0.0])
        aero = frames.aero_angles(safe.T)
        path = frames.flight_path_angles(np.einsum("nji,nj->in", C, safe))  # C_EB v_B
        # Wind-axis bank from C_WE = C_WB C_BE (eq. 6): mu = atan2(C_WE[1, 2], C_WE[2, 2]).
        C_WE = np.array([frames.C_WB(a, b) @ c for a, b, c in zip(aero.alpha, aero.beta, C)])
        nan = np.where(moving, 1.0, np.nan)
        mu = np.arctan2(C_WE[:, 1, 2], C_WE[:, 2, 2]) * nan
        quat = np.array([v.quaternion for v in views]) if self.attitude == "quaternion" else None
        return SimulationResult(t=t, states=Y, attitude=self.attitude, position=Y[:, 0:3],
                                euler=np.array([v.euler for v in views]), quaternion=quat, velocity=vel,
                                rates=np.array([v.rates for v in views]), V=np.linalg.norm(vel, axis=1),
                                alpha=aero.alpha * nan, beta=aero.beta * nan, gamma=path.gamma * nan,
                                chi=path.chi * nan, mu=mu, nfev=nfev, t_singular=t_singular)


# ---------------------------------------------------------------------------------------------------------------
# Steady coordinated turn / helix
# ---------------------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class SteadyTurn:
    """A steady coordinated climbing (or level) turn: constant V, gamma, mu and turn rate chi' = g tan(mu) / V.

    The body spins at chi' about z_E, so omega_B = chi' C_BE z_E, and phi, theta stay constant while psi grows.
    F_B (aero + thrust, weight excluded) and M_B (= omega x I omega, the gyroscopic moment) are constant in body
    axes; :meth:`forces_moments` returns them, and :meth:`initial_state` starts a RigidBody6DOF on the helix.

    Attributes
    ----------
    V : float
        Airspeed, m/s.
    mu : float
        Wind-axis bank angle, rad.
    gamma : float
        Flight-path angle, rad.
    alpha, beta : float
        Angle of attack and sideslip, rad.
    chi_dot : float
        Turn rate, rad/s.
    radius : float
        Horizontal turn radius, m (inf for straight flight).
    climb_rate : float
        V sin(gamma), m/s.
    load_factor : float
        Lift over weight, cos(gamma)/cos(mu).
    lift : float
        The -z_W component of the non-gravitational force, N.
    thrust_minus_drag : float
        The x_W component of the non-gravitational force, N.
    euler : aselib.dynamics.frames.EulerAngles
        Body attitude at heading `chi0`.
    omega_B : numpy.ndarray, shape (3,)
        Body rates, rad/s.
    v_B : numpy.ndarray, shape (3,)
        Body velocity, m/s.
    F_B : numpy.ndarray, shape (3,)
        Aerodynamic + thrust force in body axes (weight excluded), N.
    M_B : numpy.ndarray, shape (3,)
        Moment about the centre of mass in body axes, N m.
    """

    V: float
    mu: float
    gamma: float
    alpha: float
    beta: float
    chi_dot: float
    radius: float
    climb_rate: float
    load_factor: float
    lift: float
    thrust_minus_drag: float
    euler: frames.EulerAngles
    omega_B: np.ndarray
    v_B: np.ndarray
    F_B: np.ndarray
    M_B: np.ndarray

    @property
    def period(self) -> float:
        """Time of one full turn [s]."""
        return 2 * math.pi / abs(self.chi_dot)

    def forces_moments(self, t, state):
        """Constant body-axis loads holding the helix; usable directly as RigidBody6DOF's forces_moments.

        Parameters
        ----------
        t : float
            Time, s (unused: the loads are constant).
        state : StateView
            The state (unused).

        Returns
        -------
        F_B : numpy.ndarray, shape (3,)
            Force, N.
        M_B : numpy.ndarray, shape (3,)
            Moment, N m.
        """
        return self.F_B, self.M_B

    def initial_state(self, model: RigidBody6DOF, position=(0.0, 0.0, 0.0)) -> np.ndarray:
        """A state vector of `model` on the helix.

        Parameters
        ----------
        model : RigidBody6DOF
            The model to start (its attitude mode decides the state layout).
        position : array_like, shape (3,), optional
            Initial position [x_N, y_E, z_D], m. Default the origin.

        Returns
        -------
        numpy.ndarray, shape (model.n_states,)
            The initial state.
        """
        return model.pack_state(position=position, euler=self.euler.as_array(), velocity=self.v_B,
                                rates=self.omega_B)


def steady_turn(*, V, mu, mass, inertia, gamma=0.0, alpha=0.0, beta=0.0, chi0=0.0, g=G0) -> SteadyTurn:
    """Loads, rates and attitude of a steady coordinated helix (slide 27, eq. 32-34 with V' = gamma' = 0).

    From eq. 33-34 with zero side force: L = m g cos(gamma) / cos(mu) (load factor cos(gamma)/cos(mu)),
    chi' = g tan(mu) / V, and from eq. 32: T - D = m g sin(gamma). The horizontal radius is V cos(gamma) / chi', the
    climb rate V sin(gamma). `lift` and `thrust_minus_drag` are the -z_W and x_W components of F (thrust taken
    along the velocity, as eq. 32-34 do). mu is the wind-axis bank; alpha, beta place the body relative to the
    velocity (C_BE = C_BW C_WE, eq. 30), so phi = mu and theta = gamma only when alpha = beta = 0.

    Parameters
    ----------
    V : float
        Airspeed, m/s; positive.
    mu : float
        Wind-axis bank angle, rad, strictly within +-pi/2.
    mass : float
        Mass, kg; positive.
    inertia : array_like, shape (3, 3)
        Inertia tensor, kg m^2.
    gamma : float, optional
        Flight-path angle, rad, strictly within +-pi/2. Default 0.
    alpha, beta : float, optional
        Angle of attack and sideslip, rad. Default 0.
    chi0 : float, optional
        Initial heading, rad. Default 0.
    g : float, optional
        Gravitational acceleration, m/s^2. Default `G0`.

    Returns
    -------
    SteadyTurn
        The helix's loads, rates and attitude.

    Raises
    ------
    ValueError
        If V or mass is not positive, mu or gamma is not strictly within +-90 deg, or inertia is not a finite, symmetric, positive-definite 3 x 3 tensor obeying I1 + I2 >= I3.
    """
    V, m = _positive(V, "V"), _positive(mass, "mass")
    I = _check_inertia(inertia)
    for name, val in (("mu", mu), ("gamma", gamma)):
        if not abs(val) < math.pi / 2:
            raise ValueError(f"{name} must lie strictly between -90 and 90 deg for a steady turn, got {val!r}")
    chi_dot = g * math.tan(mu) / V
    C_WE = frames.C_WE(mu, gamma, chi0)
    C_BW = frames.C_BW(alpha, beta)
    C_BE = C_BW @ C_WE
    omega_E = np.array([0.0, 0.0, chi_dot])  # the wind frame turns about the vertical only
    omega_W = C_WE @ omega_E
    # Required non-gravitational force: m (omega_W x V x_W) - m g_W (V' = 0).
    F_W = m * frames.cross(omega_W, [V, 0.0, 0.0]) - m * g * C_WE[:, 2]
    omega_B = C_BE @ omega_E
    return SteadyTurn(
        V=V, mu=float(mu), gamma=float(gamma), alpha=float(alpha), beta=float(beta), chi_dot=chi_dot,
        radius=math.inf if chi_dot == 0 else V * math.cos(gamma) / abs(chi_dot), climb_rate=V * math.sin(gamma),
        load_factor=float(-F_W[2] / (m * g)), lift=float(-F_W[2]), thrust_minus_drag=float(F_W[0]),
        euler=frames.euler_from_C(C_BE), omega_B=omega_B, v_B=C_BW @ np.array([V, 0.0, 0.0]), F_B=C_BW @ F_W,
        M_B=frames.cross(omega_B, I @ omega_B))


# ---------------------------------------------------------------------------------------------------------------
# Trajectory-frame view of a 6-DOF run (slide 27 vs slides 28-30)
# ---------------------------------------------------------------------------------------------------------------
def flight_path_rates(v_E, a_E) -> TrajectoryRates:
    """V', gamma', chi' of a north-east-down velocity v_E with acceleration a_E: the kinematic left sides of eq. 32-34.

    V' = v.a / V, gamma' = (V' v_D - V a_D) / (V^2 cos(gamma)), chi' = (v_N a_E - v_E a_N) / (v_N^2 + v_E^2),
    with gamma = asin(-v_D / V), chi = atan2(v_E, v_N) as in frames.flight_path_angles.

    Parameters
    ----------
    v_E : array_like, shape (3,)
        Velocity in F_E, m/s.
    a_E : array_like, shape (3,)
        Acceleration in F_E, m/s^2.

    Returns
    -------
    TrajectoryRates
        V', gamma', chi'.

    Raises
    ------
    aselib.dynamics.frames.GimbalLockError
        For zero speed or a vertical flight path.
    ValueError
        For a wrong shape or a non-finite entry.
    """
    v, a = _vec(v_E, 3, "v_E"), _vec(a_E, 3, "a_E")
    V = float(np.linalg.norm(v))
    horizontal2 = v[0] ** 2 + v[1] ** 2
    if V == 0.0 or horizontal2 <= (frames.SINGULAR_TOL * V) ** 2:
        raise frames.GimbalLockError("gamma' and chi' are undefined for zero speed or a vertical flight path")
    V_dot = float(v @ a) / V
    gamma_dot = (V_dot * v[2] - V * a[2]) / (V * math.sqrt(horizontal2))  # V cos(gamma) = horizontal speed
    return TrajectoryRates(V_dot=V_dot, gamma_dot=float(gamma_dot),
                           chi_dot=float((v[0] * a[1] - v[1] * a[0]) / horizontal2))


@dataclass(frozen=True)
class TrajectoryAgreement:
    """Rates [V', gamma', chi'] of the same flight two ways, arrays of shape (N, 3), units [m/s^2, rad/s, rad/s].

    Attributes
    ----------
    t : numpy.ndarray, shape (N,)
        Sample times, s.
    six_dof : numpy.ndarray, shape (N, 3)
        From the body-frame 6-DOF derivative (eq. 38-41 and position' = C_EB v_B).
    trajectory : numpy.ndarray, shape (N, 3)
        Eq. 31-34 evaluated with the run's loads, thrust taken as the x_B force (eq. 31) and the rest as
        aerodynamic forces.
    """

    t: np.ndarray
    six_dof: np.ndarray
    trajectory: np.ndarray

    @property
    def max_abs_difference(self) -> np.ndarray:
        """Largest |six_dof - trajectory| of V', gamma', chi' over the run."""
        return np.abs(self.six_dof - self.trajectory).max(axis=0)


def trajectory_agreement(model: RigidBody6DOF, result: SimulationResult) -> TrajectoryAgreement:
    """Evaluate a 6-DOF run's V', gamma', chi' by the body-frame model and by the trajectory-frame eq. 31-34.

    At each sample, the loads F_B = forces_moments(t, state) are split as thrust T = F_B[0] along x_B and the
    aerodynamic rest [0, F_B[1], F_B[2]], which C_WB (eq. 30) turns into drag, side force and lift. Still air.

    Parameters
    ----------
    model : RigidBody6DOF
        The model that produced `result`.
    result : SimulationResult
        A run of ``model.simulate``.

    Returns
    -------
    TrajectoryAgreement
        Both sets of rates at every sample.

    Raises
    ------
    ValueError
        If `model` is not a RigidBody6DOF or `result` has another attitude mode.
    """
    if not isinstance(model, RigidBody6DOF) or result.attitude != model.attitude:
        raise ValueError("result must come from model.simulate (same attitude mode)")
    six, traj = [], []
    for t, x, alpha, beta, mu in zip(result.t, result.states, result.alpha, result.beta, result.mu):
        s = model.unpack_state(x)
        v_dot = model.derivative(t, x)[3 + model._na:6 + model._na]
        a_E = s.C_BE.T @ (v_dot + frames.cross(s.rates, s.velocity))
        kin = flight_path_rates(s.C_BE.T @ s.velocity, a_E)
        F_B, _ = model._loads(t, s)
        drag, side, lift = frames.C_WB(alpha, beta) @ np.array([0.0, F_B[1], F_B[2]]) * np.array([-1.0, 1.0, -1.0])
        path = frames.flight_path_angles(s.C_BE.T @ s.velocity)
        dyn = trajectory_force_equations(V=path.V, gamma=path.gamma, mu=mu, mass=model.mass, thrust=F_B[0],
                                         lift=lift, drag=drag, side_force=side, alpha=alpha, beta=beta, g=model.g)
        six.append([kin.V_dot, kin.gamma_dot, kin.chi_dot])
        traj.append([dyn.V_dot, dyn.gamma_dot, dyn.chi_dot])
    return TrajectoryAgreement(np.asarray(result.t, dtype=float), np.array(six), np.array(traj))
