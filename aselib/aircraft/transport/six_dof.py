"""Nonlinear six-degree-of-freedom jet transport on :class:`aselib.dynamics.rigid_body.RigidBody6DOF` (notebook 08, talk slide
96: 'full nonlinear flight dynamics ... linearization ... nonlinear simulation').

State (16): the rigid body's 12 (``x_N, y_E, z_D, phi, theta, psi, u, v, w, p, q, r``; the equations are
RigidBody6DOF's) followed by 4 effector states: engine power fraction ``n`` (thrust / maximum climb thrust) and the
elevator, aileron and rudder positions [rad]. Inputs (4): commanded elevator, aileron, rudder [rad] and throttle.

Effectors: each surface is a first-order actuator with position and rate limits,
``d' = clip((clip(d_c, lo, hi) - d) / tau, -rate, rate)``; the engine a first-order lag
``n' = (clip(n_c, n_idle, 1) - n) / tau_e``. Thrust T = n T_max(h, M) along x_B, its line ``thrust_z`` above the centre
of mass (a nose-down moment with thrust); T_max is the maximum-climb lapse of Mattingly et al. eq. 2.45a,
T_max = N T_SL k_climb delta_0 (1 - 0.49 sqrt(M)) (theta_0 <= 1), delta_0 = delta (1 + 0.2 M^2)^3.5.

Aerodynamics (coefficients from :mod:`aselib.aircraft.transport.derivatives` at the reference Mach M_ref):
CL = k_M (CL0 + CL_a alpha + CL_q q^ + CL_ad alpha-dot^ + CL_de de), CD = polar.CD(M, CL),
CY, Cl, Cm, Cn linear in beta, the rates and the surfaces, with the lift-type terms scaled by the Prandtl-Glauert
ratio k_M = beta(M_ref) / beta(M) as the Mach number changes. Forces act in wind axes (drag along -x_W, lift along
-z_W, side force along y_W) and are rotated into body axes with C_BW (frames); moments about the centre of mass in
body axes. The model is valid (stall-free, attached flow) for alpha_min <= alpha <= alpha_max, |beta| <= beta_max and
M <= mach_max from the data file; outside it :class:`EnvelopeError` stops the simulation.

alpha-dot terms: RigidBody6DOF's forces_moments(t, state) cannot see w', so alpha-dot is taken from the body force
equations (rigid_body.body_force_equations) with the loads computed without the alpha-dot terms: exact to first order
in the small CL_alphadot (its own contribution to w' is neglected).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from aselib.aircraft.transport import geometry as geo
from aselib.dynamics import frames
from aselib.dynamics.atmosphere import G0, isa
from aselib.aircraft.transport.derivatives import Derivatives, DragPolar, prandtl_glauert_beta
from aselib.dynamics.rigid_body import RigidBody6DOF, body_force_equations, inertia_tensor

RIGID_STATES = ("x_N", "y_E", "z_D", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r")
EFFECTOR_STATES = ("n", "de", "da", "dr")
STATES = RIGID_STATES + EFFECTOR_STATES
INPUTS = ("de_c", "da_c", "dr_c", "n_c")
#: outputs of :meth:`AircraftModel.outputs` (and of the linear model)
OUTPUTS = ("V", "alpha", "beta", "h", "hdot", "phi", "theta", "psi", "p", "q", "r")
IX = {name: i for i, name in enumerate(STATES)}


class EnvelopeError(ValueError):
    """A flight state or command outside the model's valid envelope (alpha, beta, Mach, altitude, thrust)."""


class TrimError(RuntimeError):
    """No trim: the solver did not converge, or the trim needs more than the available thrust or alpha."""


@dataclass(frozen=True)
class SixDofTrim:
    """A trimmed steady flight condition: state x0 (16), inputs u0 (4) and the largest |x'| component left.

    Attributes
    ----------
    altitude : float
        Altitude, m.
    mach : float
        Mach number.
    V : float
        True airspeed, m/s.
    gamma : float
        Flight-path angle, rad.
    alpha : float
        Angle of attack, rad.
    elevator : float
        Elevator deflection, rad.
    throttle : float
        Engine power fraction n (thrust / maximum climb thrust).
    thrust : float
        Thrust, N.
    x0 : numpy.ndarray, shape (16,)
        Trim state (order `STATES`).
    u0 : numpy.ndarray, shape (4,)
        Trim inputs (order `INPUTS`).
    residual : float
        Largest |x'| component left, excluding the position rates.
    """

    altitude: float
    mach: float
    V: float
    gamma: float
    alpha: float
    elevator: float
    throttle: float
    thrust: float
    x0: np.ndarray
    u0: np.ndarray
    residual: float


@dataclass(frozen=True)
class Linearization:
    """x' = A dx + B du, y = C dx about a trim; StateSpace with named states/inputs/outputs in `ss`.

    Attributes
    ----------
    trim : SixDofTrim
        The trim linearised about.
    A : numpy.ndarray, shape (16, 16)
        df/dx.
    B : numpy.ndarray, shape (16, 4)
        df/du.
    C : numpy.ndarray, shape (11, 16)
        dy/dx of the outputs `OUTPUTS`.
    ss : control.StateSpace
        (A, B, C, 0) with named states, inputs and outputs.
    """

    trim: SixDofTrim
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    ss: object

    def rigid_body_8(self) -> np.ndarray:
        """The 8-state [u w q theta v p r phi] matrix with controls fixed (for aselib.aircraft.transport.linear_model.modes).

        Returns
        -------
        numpy.ndarray, shape (8, 8)
            Block-diagonal longitudinal and lateral matrix.

        Raises
        ------
        ValueError
            If the longitudinal/lateral coupling exceeds 1e-6 of the largest entry (not a symmetric condition).
        """
        idx = [IX[k] for k in ("u", "w", "q", "theta", "v", "p", "r", "phi")]
        A8 = self.A[np.ix_(idx, idx)].copy()
        cross = max(np.abs(A8[:4, 4:]).max(), np.abs(A8[4:, :4]).max())
        if cross > 1e-6 * np.abs(A8).max():
            raise ValueError(f"longitudinal/lateral coupling {cross:.3g} at this trim: not a symmetric condition")
        A8[:4, 4:] = 0.0
        A8[4:, :4] = 0.0
        return A8


class AircraftModel:
    """A rigid jet transport: aerodynamics + engines + actuators as forces_moments of a RigidBody6DOF.

    >>> model = AircraftModel(data, vlm.derivatives, vlm.polar, mass=20000.0)   # doctest: +SKIP
    >>> trim = model.trim(altitude=10058.4, mach=0.74)
    >>> xdot = model.derivative(0.0, trim.x0, trim.u0)                           # ~0

    Parameters
    ----------
    data : aselib.aircraft.transport.geometry.TransportData
        The aircraft data (geometry, mass, propulsion, controls, envelope).
    derivatives : aselib.aircraft.transport.derivatives.Derivatives
        Stability and control derivatives at the reference Mach number.
    polar : aselib.aircraft.transport.derivatives.DragPolar
        The drag polar.
    mass : float
        Mass, kg, within [OEW, MTOW] of the data.

    Raises
    ------
    EnvelopeError
        If the mass is outside [OEW, MTOW].
    """

    def __init__(self, data: geo.TransportData, derivatives: Derivatives, polar: DragPolar, *, mass: float):
        if not (math.isfinite(mass) and data.mass.oew <= mass <= data.mass.mtow):
            raise EnvelopeError(f"mass {mass!r} kg outside [OEW {data.mass.oew:.0f}, MTOW {data.mass.mtow:.0f}] kg")
        self.data, self.d, self.polar, self.mass = data, derivatives, polar, float(mass)
        Ixx, Iyy, Izz = geo.inertia_from_gyration(data, mass)
        self.inertia = inertia_tensor(Ixx, Iyy, Izz, Ixz=data.mass.Ixz)
        self.rigid = RigidBody6DOF(self.mass, self.inertia, self._forces_moments)
        g = data.geometry
        self.S, self.b, self.c = g.wing_area, g.wing_span, geo.wing(data).mac
        self._beta_ref = prandtl_glauert_beta(derivatives.mach)
        self._effectors = np.zeros(4)   # effector states of the evaluation in progress (set by derivative)
        self.check_envelope = True
        self.estimate = None            # set by build_model
        c, p = data.controls, data.propulsion
        self._lo = np.array([c.elevator_min, -c.aileron_max, -c.rudder_max])
        self._hi = np.array([c.elevator_max, c.aileron_max, c.rudder_max])
        self._rate = np.array([c.elevator_rate, c.aileron_rate, c.rudder_rate])
        self._thrust_sl = p.n_engines * p.static_thrust_sl * p.climb_rating

    # -- engine -------------------------------------------------------------------------------------------------
    def thrust_max(self, altitude: float, mach: float) -> float:
        """Maximum climb thrust of all engines [N] (module docstring; Mattingly eq. 2.45a).

        Above theta_0 = 1 the lapse also loses 3 (theta_0 - 1) / (1.5 + M); it is floored at zero.

        Parameters
        ----------
        altitude : float
            ISA altitude, m.
        mach : float
            Mach number.

        Returns
        -------
        float
            Thrust, N.
        """
        atm = isa(altitude)
        delta0 = atm.pressure / 101325.0 * (1 + 0.2 * mach**2) ** 3.5
        theta0 = atm.temperature / 288.15 * (1 + 0.2 * mach**2)
        lapse = 1 - self.data.propulsion.lapse_coefficient * math.sqrt(max(mach, 0.0))
        if theta0 > 1:
            lapse -= 3 * (theta0 - 1) / (1.5 + mach)
        return self._thrust_sl * delta0 * max(lapse, 0.0)

    # -- aerodynamics -------------------------------------------------------------------------------------------
    def check_in_envelope(self, alpha, beta, mach, t):
        """Refuse a flight condition outside the aerodynamic model's range (stall-free alpha, sideslip, Mach).

        Parameters
        ----------
        alpha : float
            Angle of attack, rad.
        beta : float
            Sideslip angle, rad.
        mach : float
            Mach number.
        t : float
            Time of the condition, s (for the message).

        Raises
        ------
        EnvelopeError
            When alpha is outside [alpha_min, alpha_max], |beta| exceeds beta_max or the Mach number exceeds
            mach_max of the aircraft's aerodynamic data.
        """
        a = self.data.aerodynamics
        if not (a.alpha_min <= alpha <= a.alpha_max):
            raise EnvelopeError(f"alpha = {math.degrees(alpha):.2f} deg at t = {t:.2f} s is outside the aerodynamic "
                                f"model's stall-free range [{math.degrees(a.alpha_min):.0f}, "
                                f"{math.degrees(a.alpha_max):.0f}] deg")
        if abs(beta) > a.beta_max:
            raise EnvelopeError(f"|beta| = {math.degrees(abs(beta)):.2f} deg at t = {t:.2f} s exceeds the model's "
                                f"{math.degrees(a.beta_max):.0f} deg")
        if mach > a.mach_max:
            raise EnvelopeError(f"Mach {mach:.3f} at t = {t:.2f} s exceeds the model's limit {a.mach_max:.2f}")

    def _loads(self, V, alpha, beta, rates, altitude, effectors, alpha_dot):
        d = self.d
        atm = isa(altitude)
        mach = V / atm.speed_of_sound
        qbar = 0.5 * atm.density * V * V
        p, q, r = rates
        n, de, da, dr = effectors
        ph, qh, rh = p * self.b / (2 * V), q * self.c / (2 * V), r * self.b / (2 * V)
        adh = alpha_dot * self.c / (2 * V)
        kM = self._beta_ref / prandtl_glauert_beta(min(mach, 0.95))
        CL = kM * (d.CL0 + d.CL_alpha * alpha + d.CL_q * qh + d.CL_alphadot * adh + d.CL_de * de)
        CD = self.polar.CD(mach, CL)
        CY = kM * (d.CY_beta * beta + d.CY_p * ph + d.CY_r * rh + d.CY_dr * dr)
        Cl = kM * (d.Cl_beta * beta + d.Cl_p * ph + d.Cl_r * rh + d.Cl_da * da + d.Cl_dr * dr)
        Cm = kM * (d.Cm0 + d.Cm_alpha * alpha + d.Cm_q * qh + d.Cm_alphadot * adh + d.Cm_de * de)
        Cn = kM * (d.Cn_beta * beta + d.Cn_p * ph + d.Cn_r * rh + d.Cn_da * da + d.Cn_dr * dr)
        qS = qbar * self.S
        F = frames.C_BW(alpha, beta) @ np.array([-qS * CD, qS * CY, -qS * CL])
        T = n * self.thrust_max(altitude, mach)
        F[0] += T
        M = np.array([qS * self.b * Cl, qS * self.c * Cm - self.data.propulsion.thrust_z * T, qS * self.b * Cn])
        return F, M, mach

    def _forces_moments(self, t, s):
        aero = s.aero
        altitude = -s.position[2]
        F0, M0, mach = self._loads(aero.V, aero.alpha, aero.beta, s.rates, altitude, self._effectors, 0.0)
        if self.check_envelope:
            self.check_in_envelope(aero.alpha, aero.beta, mach, t)
        if self.d.CL_alphadot == 0 and self.d.Cm_alphadot == 0:
            return F0, M0
        vdot = body_force_equations(s.velocity, s.rates, F0 + self.mass * self.rigid.g * s.C_BE[:, 2], self.mass)
        u, _, w = s.velocity
        alpha_dot = (u * vdot[2] - w * vdot[0]) / (u * u + w * w)
        F, M, _ = self._loads(aero.V, aero.alpha, aero.beta, s.rates, altitude, self._effectors, alpha_dot)
        return F, M

    # -- dynamics ------------------------------------------------------------------------------------------------
    def effector_rates(self, effectors, u) -> np.ndarray:
        """[n', de', da', dr'] of the engine lag and the rate- and position-limited actuators (module docstring).

        Parameters
        ----------
        effectors : array_like, shape (4,)
            [n, de, da, dr] (power fraction, rad).
        u : array_like, shape (4,)
            Commands [de_c, da_c, dr_c, n_c].

        Returns
        -------
        numpy.ndarray, shape (4,)
            The effector rates (1/s, rad/s).
        """
        c, p = self.data.controls, self.data.propulsion
        n_c = min(max(u[3], p.throttle_min), 1.0)
        n_dot = (n_c - effectors[0]) / p.time_constant
        target = np.minimum(np.maximum(np.asarray(u[:3], dtype=float), self._lo), self._hi)
        surf = np.clip((target - effectors[1:]) / c.actuator_time_constant, -self._rate, self._rate)
        return np.concatenate([[n_dot], surf])

    def derivative(self, t, x, u) -> np.ndarray:
        """x' (16) for state x (16) and inputs u = [de_c, da_c, dr_c, n_c].

        Parameters
        ----------
        t : float
            Time, s.
        x : array_like, shape (16,)
            State (order `STATES`).
        u : array_like, shape (4,)
            Inputs (order `INPUTS`).

        Returns
        -------
        numpy.ndarray, shape (16,)
            The state derivative.

        Raises
        ------
        EnvelopeError
            When the state leaves the aerodynamic model's envelope (alpha, beta, Mach).
        aselib.dynamics.rigid_body.SimulationError
            For a non-finite state or the Euler-angle singularity.
        """
        x = np.asarray(x, dtype=float)
        self._effectors = x[12:16]
        return np.concatenate([self.rigid.derivative(t, x[:12]), self.effector_rates(x[12:16], u)])

    def outputs(self, x, xdot=None) -> np.ndarray:
        """[V, alpha, beta, h, hdot, phi, theta, psi, p, q, r] of a state (hdot from the earth-axis velocity).

        Parameters
        ----------
        x : array_like, shape (16,)
            State.
        xdot : array_like, optional
            Not used: every output is computed from the state.

        Returns
        -------
        numpy.ndarray, shape (11,)
            The outputs `OUTPUTS` (m/s, rad, m, m/s, rad/s).
        """
        x = np.asarray(x, dtype=float)
        a = frames.aero_angles(x[6:9])
        v_E = frames.C_EB(*x[3:6]) @ x[6:9]
        return np.array([a.V, a.alpha, a.beta, -x[2], -v_E[2], x[3], x[4], x[5], x[9], x[10], x[11]])

    # -- trim ----------------------------------------------------------------------------------------------------
    def trim(self, *, altitude: float, mach: float, gamma: float = 0.0, heading: float = 0.0) -> SixDofTrim:
        """Wings-level steady flight at `altitude` [m], `mach` and flight-path angle `gamma` [rad].

        Unknowns alpha, elevator, throttle (theta = alpha + gamma); residuals u', w', q' (Levenberg-Marquardt).

        Parameters
        ----------
        altitude : float
            ISA altitude, m.
        mach : float
            Mach number, in (0, mach_max].
        gamma : float, optional
            Flight-path angle, rad. Default 0.
        heading : float, optional
            Heading psi, rad. Default 0.

        Returns
        -------
        SixDofTrim
            The trim state and inputs.

        Raises
        ------
        EnvelopeError
            For a Mach number outside (0, mach_max] or an altitude outside the ISA range.
        TrimError
            When the solution needs more than maximum climb thrust, more elevator than available, or alpha outside
            the model, or does not converge.
        """
        if not (math.isfinite(altitude) and math.isfinite(mach) and 0 < mach <= self.data.aerodynamics.mach_max):
            raise EnvelopeError(f"trim: Mach {mach!r} outside (0, {self.data.aerodynamics.mach_max}]")
        try:
            atm = isa(altitude)
        except ValueError as exc:
            raise EnvelopeError(f"trim: {exc}") from None
        V = mach * atm.speed_of_sound

        def state(z):
            alpha, de, n = z
            x = np.zeros(16)
            x[IX["z_D"]] = -altitude
            x[IX["theta"]] = alpha + gamma
            x[IX["psi"]] = heading
            x[IX["u"]], x[IX["w"]] = V * math.cos(alpha), V * math.sin(alpha)
            x[12:16] = [n, de, 0.0, 0.0]
            return x, np.array([de, 0.0, 0.0, n])

        def residual(z):
            x, u = state(z)
            f = self.derivative(0.0, x, u)
            return np.array([f[IX["u"]], f[IX["w"]], f[IX["q"]]])

        self.check_envelope = False
        try:
            sol = least_squares(residual, x0=[math.radians(2.0), 0.0, 0.5], xtol=1e-14, ftol=1e-14, gtol=1e-14,
                                method="lm")
            x0, u0 = state(sol.x)
            f = self.derivative(0.0, x0, u0)
        finally:
            self.check_envelope = True
        res = float(np.max(np.abs(np.delete(f, [0, 1, 2]))))
        alpha, de, n = sol.x
        c, a = self.data.controls, self.data.aerodynamics
        if n > 1.0:  # (checked first: the engine lag then cannot settle, so the residual is not zero either)
            raise TrimError(f"trim at h = {altitude:.0f} m ({altitude / geo.FT:.0f} ft), M {mach:.3f}, gamma "
                            f"{math.degrees(gamma):.2f} deg needs {n:.2f} x maximum climb thrust: beyond the "
                            "thrust-limited ceiling")
        if not sol.success or res > 1e-8:
            raise TrimError(f"trim at h = {altitude:.0f} m, M {mach:.3f} did not converge (residual {res:.3g})")
        if not (c.elevator_min <= de <= c.elevator_max):
            raise TrimError(f"trim needs elevator {math.degrees(de):.1f} deg, beyond its travel")
        if not (a.alpha_min <= alpha <= a.alpha_max):
            raise TrimError(f"trim needs alpha {math.degrees(alpha):.1f} deg, outside the model's range")
        return SixDofTrim(altitude, mach, V, gamma, float(alpha), float(de), float(n),
                    float(n * self.thrust_max(altitude, mach)), x0, u0, res)

    # -- linearisation -------------------------------------------------------------------------------------------
    def linearize(self, trim: SixDofTrim, *, rel_step: float = 1e-6) -> Linearization:
        """Central-difference Jacobians A = df/dx, B = df/du, C = dy/dx at the trim (python-control StateSpace).

        Parameters
        ----------
        trim : SixDofTrim
            The trim.
        rel_step : float, optional
            Relative step; the state steps are 100 rel_step times a per-state scale, the input steps 1e-5. Default 1e-6.

        Returns
        -------
        Linearization
            A, B, C and the named StateSpace.
        """
        import control as ct

        x0, u0 = trim.x0, trim.u0
        scale = np.array([100, 100, 100, 0.1, 0.1, 0.1, 10, 10, 10, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1])
        hx = rel_step * scale * 1e2
        hu = np.full(4, 1e-5)

        def jac(fun, z0, h):
            cols = []
            for i in range(len(z0)):
                zp, zm = z0.copy(), z0.copy()
                zp[i] += h[i]
                zm[i] -= h[i]
                cols.append((fun(zp) - fun(zm)) / (2 * h[i]))
            return np.array(cols).T

        A = jac(lambda x: self.derivative(0.0, x, u0), x0, hx)
        B = jac(lambda u: self.derivative(0.0, x0, u), u0, hu)
        C = jac(self.outputs, x0, hx)
        ss = ct.ss(A, B, C, np.zeros((C.shape[0], 4)), states=list(STATES), inputs=list(INPUTS),
                   outputs=list(OUTPUTS))
        return Linearization(trim, A, B, C, ss)


def build_model(data: geo.TransportData, *, mass: float, mach: float, altitude: float,
                resolution: tuple[int, int] = (8, 4)) -> AircraftModel:
    """Estimate the derivatives (VLM + corrections) at the flight condition and return the model.

    The estimate with its pieces is kept as ``model.estimate`` (an
    :class:`aselib.aircraft.transport.derivatives.VLMEstimate`).

    Parameters
    ----------
    data : aselib.aircraft.transport.geometry.TransportData
        The aircraft data.
    mass : float
        Mass, kg.
    mach : float
        Mach number of the derivatives.
    altitude : float
        ISA altitude, m (for the trim lift coefficient).
    resolution : tuple of int, optional
        VLM panels (spanwise, chordwise). Default (8, 4).

    Returns
    -------
    AircraftModel
        The model, with ``estimate`` set.

    Raises
    ------
    ValueError
        If the cruise lift coefficient is outside (0, 1.5) or the Mach number outside [0, 1).
    EnvelopeError
        If the mass is outside [OEW, MTOW].
    """
    from aselib.aircraft.transport.derivatives import cruise_lift_coefficient, vlm_derivatives

    CL = cruise_lift_coefficient(data, mass, altitude, mach)
    est = vlm_derivatives(data, mach, CL_trim=CL, resolution=resolution)
    model = AircraftModel(data, est.derivatives, est.polar, mass=mass)
    model.estimate = est
    return model


def check_altitude_command(model: AircraftModel, altitude: float, mach: float) -> SixDofTrim:
    """Validate a commanded altitude [m]: within [0, service ceiling] and level flight trimmable there.

    Parameters
    ----------
    model : AircraftModel
        The model.
    altitude : float
        Commanded altitude, m.
    mach : float
        Mach number.

    Returns
    -------
    SixDofTrim
        The trim at the commanded altitude.

    Raises
    ------
    EnvelopeError
        Naming the limit: a negative or non-finite altitude, one above the service ceiling, or one where level
        flight cannot be trimmed.
    """
    ceiling = model.data.flight_condition.service_ceiling
    if not math.isfinite(altitude) or altitude < 0:
        raise EnvelopeError(f"commanded altitude {altitude!r} m is not a valid altitude")
    if altitude > ceiling:
        raise EnvelopeError(f"commanded altitude {altitude / geo.FT:.0f} ft is above the service ceiling "
                            f"{ceiling / geo.FT:.0f} ft")
    try:
        return model.trim(altitude=altitude, mach=mach)
    except TrimError as exc:
        raise EnvelopeError(f"commanded altitude {altitude / geo.FT:.0f} ft cannot be held at M {mach:.2f}: {exc}") \
            from None


def free_response(model: AircraftModel, trim: SixDofTrim, dx0, t_eval) -> np.ndarray:
    """Nonlinear response from trim + dx0 with the inputs held at trim.

    LSODA, rtol 1e-9: tight, for comparison with the linear model.

    Parameters
    ----------
    model : AircraftModel
        The model.
    trim : SixDofTrim
        The trim.
    dx0 : array_like, shape (16,)
        Initial perturbation of the state.
    t_eval : array_like
        Output times, s (the run spans the first to the last).

    Returns
    -------
    numpy.ndarray, shape (len(t_eval), 16)
        The states.

    Raises
    ------
    RuntimeError
        If the integration fails.
    EnvelopeError
        If the response leaves the model's envelope.
    """
    from scipy.integrate import solve_ivp

    t_eval = np.asarray(t_eval, dtype=float)
    sol = solve_ivp(lambda t, x: model.derivative(t, x, trim.u0), (t_eval[0], t_eval[-1]), trim.x0 + dx0,
                    method="LSODA", t_eval=t_eval, rtol=1e-9, atol=1e-9)
    if not sol.success:
        raise RuntimeError(f"free response failed: {sol.message}")
    return sol.y.T


def linear_free_response(lin: Linearization, dx0, t_eval) -> np.ndarray:
    """Linear response x0 + exp(A t) dx0 (same shape as free_response).

    Parameters
    ----------
    lin : Linearization
        The linear model.
    dx0 : array_like, shape (16,)
        Initial perturbation.
    t_eval : array_like
        Output times, s (t measured from the first).

    Returns
    -------
    numpy.ndarray, shape (len(t_eval), 16)
        The states.
    """
    from scipy.linalg import expm

    t_eval = np.asarray(t_eval, dtype=float)
    return np.array([lin.trim.x0 + expm(lin.A * (t - t_eval[0])) @ dx0 for t in t_eval])


def oscillation_frequency(t, y) -> float:
    """Damped frequency [rad/s] of a decaying oscillation from its mean-removed zero crossings (interpolated).

    Parameters
    ----------
    t : array_like
        Times, s.
    y : array_like
        The signal.

    Returns
    -------
    float
        pi over the mean interval between zero crossings, rad/s.

    Raises
    ------
    ValueError
        With fewer than three zero crossings.
    """
    t, y = np.asarray(t, float), np.asarray(y, float)
    y = y - np.mean(y)
    idx = np.nonzero(np.sign(y[:-1]) * np.sign(y[1:]) < 0)[0]
    if len(idx) < 3:
        raise ValueError("fewer than three zero crossings: no oscillation to measure")
    tz = t[idx] - y[idx] * (t[idx + 1] - t[idx]) / (y[idx + 1] - y[idx])
    return float(np.pi / np.mean(np.diff(tz)))
