"""A typical wing section (plunge h, pitch theta, trailing-edge flap beta) with three aerodynamic models.

Structure (talk slide 90): [[m_T, m_w b x_th], [m_w b x_th, I_p]] [h'', th''] + C [h', th'] + [[k_h, 0], [0, k_th]]
[h, th] = [-L, M], h positive down, theta nose up, moments about the elastic axis at a semichords aft of mid-chord,
x_th = e - a the centre of mass aft of the elastic axis (semichords). The slide writes one mass m; the parameters
keep the plunging mass m_T and the coupling (wing) mass m_w apart so the choice is explicit.

Aerodynamic models, one interface (:class:`SectionDynamics`, model names in :data:`AERO_MODELS`):

* ``quasi_steady``: Theodorsen's loads with C(k) = 1 (apparent mass and the 3/4-chord downwash kept);
* ``unsteady``: Theodorsen's loads with C(k) from R. T. Jones's two-lag finite-state approximation
  (:mod:`aselib.aero.unsteady`; Bisplinghoff, Ashley & Halfman 1955, eqs. 5-308/5-309 for the loads);
* ``onera``: the unsteady model plus the ONERA stall correction of the lift (:mod:`aselib.aero.onera`), driven by
  the 3/4-chord angle of attack, with the mean angle of attack of the section.

Flap loads (slide 90): L_beta = 2 pi rho b c1 U^2 eps beta, M_beta = (1/2 + a) b L_beta + 2 pi rho b^2 c2 U^2 eps beta,
quasi-steady, eps the flap effectiveness (1 healthy). All loads are per unit span times the span s.

The ONERA stall row contains accelerations (the rate of the angle of attack); the equations are therefore written
as M(x) x' = g(x, beta) and solved for x' (and, for the linearisation, A = M(x0)^-1 dg/dx at an equilibrium):
the structural accelerations are substituted into the stall row instead of being dropped.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from pathlib import Path

import control
import numpy as np
from scipy import integrate, optimize

from aselib.dynamics.divergence import SimulationDiverged
from aselib.datafile import DataFileError, load_parameters
from aselib.aero.onera import OneraCoefficients, StaticStallCurve
from aselib.aero.unsteady import LagStates, jones_lag_states, theodorsen

AERO_MODELS = ("quasi_steady", "unsteady", "onera")


class SectionDataError(ValueError):
    """A section parameter file is missing, malformed, or lacks a source or an assumption for a value."""


def _check_model(model: str) -> str:
    if model not in AERO_MODELS:
        raise ValueError(f"unknown aerodynamic model {model!r}; choose one of {', '.join(AERO_MODELS)}")
    return model


def _check_speed(speed) -> float:
    speed = float(speed)
    if not (math.isfinite(speed) and speed > 0):
        raise ValueError(f"flow speed must be positive and finite, got {speed!r}")
    return speed


def _check_eps(eps) -> float:
    eps = float(eps)
    if not (math.isfinite(eps) and 0 < eps <= 1):
        raise ValueError(f"flap effectiveness eps must lie in (0, 1], got {eps!r}")
    return eps


@dataclass(frozen=True)
class SectionParameters:
    """Physical parameters of the section, SI units (per the whole span s for masses and stiffnesses).

    Attributes
    ----------
    semichord : float
        b, m; positive.
    span : float
        s, m; positive. The aerodynamic loads are per unit span times s.
    a : float
        Elastic axis aft of mid-chord, semichords; in (-1, 1).
    x_theta : float
        Centre of mass aft of the elastic axis, semichords.
    mass_plunge : float
        m_T, the plunging mass (wing plus mount), kg; positive.
    mass_coupling : float
        m_w, the mass in the m_w b x_theta coupling term of the mass matrix, kg; positive.
    inertia : float
        I_p, pitch moment of inertia about the elastic axis, kg m^2; positive.
    k_h : float
        Plunge stiffness, N/m; positive.
    k_theta : float
        Pitch stiffness, N m/rad; positive.
    c_h : float
        Plunge damping, kg/s; >= 0.
    c_theta : float
        Pitch damping, kg m^2/s; >= 0.
    density : float
        rho, air density, kg/m^3; positive.
    cl_alpha : float
        Lift-curve slope, 1/rad; positive.
    c1 : float
        Flap lift coefficient of slide 90: L_beta = 2 pi rho b c1 U^2 eps beta (dimensionless).
    c2 : float
        Flap moment coefficient of slide 90: 2 pi rho b^2 c2 U^2 eps beta (dimensionless).
    mean_angle : float, optional
        alpha_0, mean angle of attack, rad (used by the ONERA model only). Default 0.
    stall_cp_shift : float, optional
        The separated-lift deficit acts this fraction of the chord aft of the quarter chord. Default 0.
    k_theta_cubic : float, optional
        k_theta3, N m/rad^3, >= 0: hardening pitch spring M = -(k_theta theta + k_theta3 theta^3) (nonlinear
        runs). Default 0.

    Raises
    ------
    ValueError
        On construction, for a value that is not a finite number, a non-positive length, mass, inertia, stiffness,
        density or lift slope, a negative damping or cubic stiffness, an elastic axis off the chord, or a
        structural mass matrix that is not positive definite.
    """

    semichord: float          # b, m
    span: float               # s, m (aerodynamic loads are per unit span times s)
    a: float                  # elastic axis aft of mid-chord, semichords
    x_theta: float            # centre of mass aft of the elastic axis, semichords
    mass_plunge: float        # m_T, kg, plunging mass (wing plus mount)
    mass_coupling: float      # m_w, kg, the mass in the m b x_th coupling term
    inertia: float            # I_p, kg m^2, about the elastic axis
    k_h: float                # N/m
    k_theta: float            # N m/rad
    c_h: float                # kg/s
    c_theta: float            # kg m^2/s
    density: float            # rho, kg/m^3
    cl_alpha: float           # lift-curve slope, 1/rad
    c1: float                 # flap lift: L_beta = 2 pi rho b c1 U^2 beta
    c2: float                 # flap moment: 2 pi rho b^2 c2 U^2 beta
    mean_angle: float = 0.0   # alpha_0, rad, mean angle of attack (used by the ONERA model)
    stall_cp_shift: float = 0.0  # separated-lift deficit acts this fraction of chord aft of the quarter chord
    k_theta_cubic: float = 0.0   # N m/rad^3, hardening pitch spring M = -(k_th th + k_th3 th^3) (nonlinear runs)

    def __post_init__(self):
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise ValueError(f"section parameter {f.name} must be a finite number, got {value!r}")
        for name in ("semichord", "span", "mass_plunge", "mass_coupling", "inertia", "k_h", "k_theta",
                     "density", "cl_alpha"):
            if getattr(self, name) <= 0:
                raise ValueError(f"section parameter {name} must be positive, got {getattr(self, name)!r}")
        for name in ("c_h", "c_theta", "k_theta_cubic"):
            if getattr(self, name) < 0:
                raise ValueError(f"section parameter {name} must be >= 0, got {getattr(self, name)!r}")
        if not -1 < self.a < 1:
            raise ValueError(f"elastic axis a must lie on the chord (-1 < a < 1), got {self.a}")
        mass = np.array([[self.mass_plunge, self.mass_coupling * self.semichord * self.x_theta],
                         [self.mass_coupling * self.semichord * self.x_theta, self.inertia]])
        if np.linalg.eigvalsh(mass).min() <= 0:
            raise ValueError("the structural mass matrix is not positive definite (check x_theta, inertia, masses)")

    @classmethod
    def from_nondimensional(cls, a: float, x_theta: float, r2: float, mu: float, omega_ratio: float, *,
                            semichord: float, density: float, omega_theta: float,
                            cl_alpha: float = 2 * math.pi) -> "SectionParameters":
        """The classical typical section per unit span from its nondimensional data.

        One mass m = mu pi rho b^2 (plunging and coupling alike), I_p = m r2 b^2, k_h = m omega_h^2,
        k_theta = I_p omega_theta^2; span 1 m, no structural damping, no flap.

        Parameters
        ----------
        a : float
            Elastic axis aft of mid-chord, semichords.
        x_theta : float
            Centre of mass aft of the elastic axis, semichords.
        r2 : float
            Squared radius of gyration r^2 = I_p / (m b^2); positive.
        mu : float
            Mass ratio m / (pi rho b^2); positive.
        omega_ratio : float
            omega_h / omega_theta, uncoupled plunge over pitch frequency; positive.
        semichord : float
            b, m; positive.
        density : float
            rho, kg/m^3; positive.
        omega_theta : float
            Uncoupled pitch frequency, rad/s; positive.
        cl_alpha : float, optional
            Lift-curve slope, 1/rad. Default 2 pi.

        Returns
        -------
        SectionParameters
            The dimensional section (per unit span).

        Raises
        ------
        ValueError
            If r2, mu, omega_ratio, semichord, density or omega_theta is not positive and finite (and, on
            construction, for an elastic axis off the chord or a mass matrix that is not positive definite,
            i.e. r2 <= x_theta^2).
        """
        for name, value in (("r2", r2), ("mu", mu), ("omega_ratio", omega_ratio), ("semichord", semichord),
                            ("density", density), ("omega_theta", omega_theta)):
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"{name} must be positive and finite, got {value!r}")
        mass = mu * math.pi * density * semichord ** 2
        inertia = mass * r2 * semichord ** 2
        return cls(semichord=semichord, span=1.0, a=a, x_theta=x_theta, mass_plunge=mass, mass_coupling=mass,
                   inertia=inertia, k_h=mass * (omega_ratio * omega_theta) ** 2, k_theta=inertia * omega_theta ** 2,
                   c_h=0.0, c_theta=0.0, density=density, cl_alpha=cl_alpha, c1=0.0, c2=0.0)

    def structural_matrices(self):
        """(M, C, K) of the structure alone, coordinates (h, theta).

        Returns
        -------
        mass : numpy.ndarray, shape (2, 2)
            [[m_T, m_w b x_theta], [m_w b x_theta, I_p]], kg and kg m (off-diagonal) and kg m^2.
        damping : numpy.ndarray, shape (2, 2)
            diag(c_h, c_theta), kg/s and kg m^2/s.
        stiffness : numpy.ndarray, shape (2, 2)
            diag(k_h, k_theta), N/m and N m/rad (the cubic pitch term not included).
        """
        b = self.semichord
        coupling = self.mass_coupling * b * self.x_theta
        mass = np.array([[self.mass_plunge, coupling], [coupling, self.inertia]])
        damping = np.diag([self.c_h, self.c_theta])
        stiffness = np.diag([self.k_h, self.k_theta])
        return mass, damping, stiffness


@dataclass(frozen=True)
class SectionData:
    """Everything a data file defines: the section, its static stall curve and ONERA coefficients.

    Attributes
    ----------
    section : SectionParameters
        The structure and flow.
    stall : aselib.aero.onera.StaticStallCurve
        The static stall curve, with the section's cl_alpha.
    onera : aselib.aero.onera.OneraCoefficients
        The stall-lag coefficients.
    raw : dict
        The parsed data file itself (sources and assumptions included).
    """

    section: SectionParameters
    stall: StaticStallCurve
    onera: OneraCoefficients
    raw: dict = field(repr=False, default_factory=dict)


_SECTION_KEYS = {f.name for f in fields(SectionParameters)}
_STALL_KEYS = {f.name for f in fields(StaticStallCurve)} - {"cl_alpha"}
_ONERA_KEYS = {f.name for f in fields(OneraCoefficients)}


def load_section(path: str | Path) -> SectionData:
    """Read a section data file (e.g. data/07_flutter_onera_lpv_section.yaml).

    The file has the groups `section` (the fields of :class:`SectionParameters`), `stall` (those of
    :class:`~aselib.aero.onera.StaticStallCurve` but cl_alpha, which is the section's) and `onera` (those of
    :class:`~aselib.aero.onera.OneraCoefficients`); each value with its unit (angles may be given in 'deg') and a
    source or an assumption (:mod:`aselib.datafile`). mean_angle, stall_cp_shift, k_theta_cubic and deficit_cap
    are optional.

    Parameters
    ----------
    path : str or pathlib.Path
        The YAML data file.

    Returns
    -------
    SectionData
        The section, stall curve and ONERA coefficients in SI units, and the parsed file.

    Raises
    ------
    SectionDataError
        When the file cannot be read as a parameter file (missing, malformed, a value without source or
        assumption), or a group is missing, has unknown keys or lacks a required key.
    ValueError
        From the constructors, for a value outside its range.
    """
    try:
        params = load_parameters(path)
    except DataFileError as exc:
        raise SectionDataError(str(exc)) from None
    values = {}
    for group, keys in (("section", _SECTION_KEYS), ("stall", _STALL_KEYS), ("onera", _ONERA_KEYS)):
        present = {name.split(".", 1)[1] for name in params.items if name.startswith(group + ".")}
        if not present:
            raise SectionDataError(f"{path}: missing group {group!r}")
        unknown = sorted(present - keys)
        if unknown:
            raise SectionDataError(f"{path}: unknown key(s) in {group}: {', '.join(unknown)}")
        optional = {"mean_angle", "stall_cp_shift", "k_theta_cubic"} if group == "section" else {"deficit_cap"}
        missing = sorted(keys - present - optional)
        if missing:
            raise SectionDataError(f"{path}: missing key(s) in {group}: {', '.join(missing)}")
        values[group] = {key: params.si(f"{group}.{key}") for key in present}
    section = SectionParameters(**values["section"])
    stall = StaticStallCurve(cl_alpha=section.cl_alpha, **values["stall"])
    return SectionData(section, stall, OneraCoefficients(**values["onera"]), params.document)


@dataclass
class LinearSection:
    """A linear model x' = A x + B beta about the equilibrium x0 (python-control StateSpace, C = I).

    The states are deviations from x0 in SI units (m, rad, m/s, rad/s, the lag states, C_L2 and its reduced-time
    rate); beta is the flap angle, rad.

    Attributes
    ----------
    ss : control.StateSpace
        (A, B, I, 0): every state is an output.
    x0 : numpy.ndarray
        The equilibrium state linearised about.
    state_names : tuple of str
        Names of the states, in order.
    speed : float
        Flow speed U, m/s.
    eps : float
        Flap effectiveness, in (0, 1].
    model : str
        The aerodynamic model (one of :data:`AERO_MODELS`).
    """

    ss: control.StateSpace
    x0: np.ndarray
    state_names: tuple[str, ...]
    speed: float
    eps: float
    model: str

    @property
    def A(self) -> np.ndarray:
        """The state matrix A, 1/s (n x n)."""
        return np.asarray(self.ss.A)

    @property
    def B(self) -> np.ndarray:
        """The input matrix B of the flap angle (n x 1)."""
        return np.asarray(self.ss.B)


class SectionDynamics:
    """The section with one of the aerodynamic models of :data:`AERO_MODELS`; states in :attr:`state_names`.

    States: h, theta, h', theta', then the lag states z_i of the attached-flow circulation (``unsteady``,
    ``onera``; z_i' = -(b_i U / b) z_i + w), then C_L2 and dC_L2/dtau (``onera``).

    Parameters
    ----------
    section : SectionParameters
        The structure and flow.
    model : {"quasi_steady", "unsteady", "onera"}, optional
        The aerodynamic model. Default ``"unsteady"``.
    stall : aselib.aero.onera.StaticStallCurve or aselib.aero.onera.TabulatedStaticCurve, optional
        The static stall curve; required for ``onera``, ignored otherwise.
    onera : aselib.aero.onera.OneraCoefficients, optional
        The stall-lag coefficients of ``onera`` (default: :class:`~aselib.aero.onera.OneraCoefficients` ()).
    lag : aselib.aero.unsteady.LagStates, optional
        The finite-state lift deficiency of ``unsteady`` and ``onera`` (default: R. T. Jones's two lags,
        :func:`aselib.aero.unsteady.jones_lag_states`).

    Attributes
    ----------
    section : SectionParameters
        The section.
    model : str
        The aerodynamic model.
    lag : aselib.aero.unsteady.LagStates
        The lag approximation (unused by ``quasi_steady``).
    n_lag : int
        Number of lag states (0 for ``quasi_steady``).
    stall, onera : object or None
        The stall curve and ONERA coefficients (None unless ``onera``).
    n_states : int
        Number of states.
    state_names : tuple of str
        "h", "theta", "h_dot", "theta_dot", "lag1", ..., then "cl2", "cl2_rate" for ``onera``.

    Raises
    ------
    ValueError
        For an unknown model, or the ONERA model without a static stall curve.
    """

    def __init__(self, section: SectionParameters, model: str = "unsteady", *, stall: StaticStallCurve | None = None,
                 onera: OneraCoefficients | None = None, lag: LagStates | None = None):
        self.section = section
        self.model = _check_model(model)
        self.lag = lag if lag is not None else jones_lag_states()
        if model == "quasi_steady":
            self.n_lag = 0
        else:
            self.n_lag = self.lag.n_states
        if model == "onera":
            if stall is None:
                raise ValueError("the ONERA model needs a static stall curve (stall=...)")
            self.stall = stall
            self.onera = onera if onera is not None else OneraCoefficients()
        else:
            self.stall = None
            self.onera = None
        self.n_states = 4 + self.n_lag + (2 if model == "onera" else 0)
        names = ["h", "theta", "h_dot", "theta_dot"] + [f"lag{i + 1}" for i in range(self.n_lag)]
        if model == "onera":
            names += ["cl2", "cl2_rate"]
        self.state_names = tuple(names)
        s = section
        b = s.semichord
        m_struct, self._c_struct, self._k_struct = s.structural_matrices()
        apparent = s.span * math.pi * s.density * b ** 2 * np.array([[1.0, -b * s.a],
                                                                        [-b * s.a, b ** 2 * (0.125 + s.a ** 2)]])
        self._m_total = m_struct + apparent
        self._m_total_inv = np.linalg.inv(self._m_total)
        self._arm = b * (0.5 - s.a)              # elastic axis to 3/4 chord
        self._lift_arm = b * (0.5 + s.a)         # quarter chord to elastic axis
        if self.n_lag:
            self._lag_amp = np.array(self.lag.amplitudes)
            self._lag_pole = np.array(self.lag.poles)
            self._lag_amp_sum = float(self._lag_amp.sum())
        else:
            self._lag_amp = np.zeros(0)
            self._lag_pole = np.zeros(0)

    # -- equations -------------------------------------------------------------------------------------
    def _parts(self, x, speed):
        """Downwash w at 3/4 chord (with the mean angle, onera only), effective downwash and their gradients."""
        s = self.section
        n = self.n_states
        alpha0 = s.mean_angle if self.model == "onera" else 0.0
        w = x[2] + speed * (x[1] + alpha0) + self._arm * x[3]
        dw = np.zeros(n)
        dw[1], dw[2], dw[3] = speed, 1.0, self._arm
        rates = self._lag_pole * speed / s.semichord
        if self.n_lag:
            z = x[4:4 + self.n_lag]
            w_eff = (1.0 - self._lag_amp.sum()) * w + float(np.dot(self._lag_amp * rates, z))
            dw_eff = (1.0 - self._lag_amp.sum()) * dw
            dw_eff[4:4 + self.n_lag] += self._lag_amp * rates
        else:
            w_eff, dw_eff = w, dw.copy()
        return w, dw, w_eff, dw_eff, rates

    def _flap(self, speed, eps):
        s = self.section
        lift = s.span * 2 * math.pi * s.density * s.semichord * s.c1 * speed ** 2 * eps
        moment = self._lift_arm * lift + s.span * 2 * math.pi * s.density * s.semichord ** 2 * s.c2 * speed ** 2 * eps
        return lift, moment  # per rad of beta

    def _stall_terms(self, x, speed, w, dw):
        """Values and gradients needed by the ONERA rows; None unless model == 'onera'."""
        alpha = w / speed
        d_alpha = dw / speed
        deficit = float(self.stall.deficit(alpha))
        slope = float(self.stall.deficit_slope(alpha))
        curvature = float(self.stall.deficit_curvature(alpha))
        a, r, e, da, dr, de = self.onera.evaluate(deficit)
        return alpha, d_alpha, deficit, slope, curvature, a, r, e, da, dr, de

    def system(self, x, speed, beta=0.0, eps=1.0, *, gradients=False):
        """M(x) and g(x, beta) of M(x) x' = g(x, beta); with ``gradients``, also dg/dx and dg/dbeta.

        M(x) holds the structural mass plus the apparent mass in the acceleration rows and, for ``onera``, the
        acceleration part of the angle-of-attack rate in the C_L2-rate row (which depends on x).

        Parameters
        ----------
        x : numpy.ndarray, shape (n_states,)
            State, SI units (order of :attr:`state_names`).
        speed : float
            Flow speed U, m/s; positive (not checked here).
        beta : float, optional
            Flap angle, rad. Default 0.
        eps : float, optional
            Flap effectiveness, in (0, 1]. Default 1.
        gradients : bool, optional
            Also return the Jacobians (of g at fixed M). Default False.

        Returns
        -------
        mass : numpy.ndarray, shape (n_states, n_states)
            M(x).
        g : numpy.ndarray, shape (n_states,)
            g(x, beta).
        jacobian : numpy.ndarray, shape (n_states, n_states)
            dg/dx; only with ``gradients``.
        g_beta : numpy.ndarray, shape (n_states,)
            dg/dbeta, per rad; only with ``gradients``.
        """
        s = self.section
        n = self.n_states
        b = s.semichord
        rho, span = s.density, s.span
        mass = np.eye(n)
        mass[2:4, 2:4] = self._m_total
        g = np.zeros(n)
        jac = np.zeros((n, n)) if gradients else None
        w, dw, w_eff, dw_eff, rates = self._parts(x, speed)
        lift_beta, moment_beta = self._flap(speed, eps)
        # circulatory lift (upward) and its moment about the elastic axis, without acceleration terms
        lift = span * (math.pi * rho * b ** 2 * speed * x[3] + rho * speed * b * s.cl_alpha * w_eff)
        moment = span * (-math.pi * rho * b ** 3 * speed * (0.5 - s.a) * x[3]
                         + self._lift_arm * rho * speed * b * s.cl_alpha * w_eff)
        d_lift = span * rho * speed * b * s.cl_alpha * dw_eff
        d_moment = self._lift_arm * d_lift
        d_lift = d_lift.copy()
        d_lift[3] += span * math.pi * rho * b ** 2 * speed
        d_moment = d_moment.copy()
        d_moment[3] += -span * math.pi * rho * b ** 3 * speed * (0.5 - s.a)
        if self.model == "onera":
            i_cl, i_rate = 4 + self.n_lag, 5 + self.n_lag
            alpha, d_alpha, deficit, slope, curvature, a, r, e, da, dr, de = self._stall_terms(x, speed, w, dw)
            q = rho * speed ** 2 * b * span
            stall_arm = self._lift_arm - 2 * b * s.stall_cp_shift
            lift += q * x[i_cl]
            moment += q * stall_arm * x[i_cl]
            d_lift[i_cl] += q
            d_moment[i_cl] += q * stall_arm
            tau = speed / b
            # C_L2'' + a C_L2' + r C_L2 = -(r dCL + e dCL'),  dCL' = slope * alpha' (reduced time)
            # alpha' (physical) = theta' + (h'' + arm theta'') / U: the acceleration part goes into M(x)
            mass[i_rate, 2] = e * slope / speed
            mass[i_rate, 3] = e * slope * self._arm / speed
            g[i_cl] = tau * x[i_rate]
            g[i_rate] = tau * (-a * x[i_rate] - r * (x[i_cl] + deficit)) - e * slope * x[3]
            if gradients:
                jac[i_cl, i_rate] = tau
                d_deficit = slope * d_alpha
                d_slope = curvature * d_alpha
                row = tau * (-da * x[i_rate] - dr * (x[i_cl] + deficit)) * d_deficit - tau * r * d_deficit
                row += -(de * slope * d_deficit + e * d_slope) * x[3]
                row[i_rate] += -tau * a
                row[i_cl] += -tau * r
                row[3] += -e * slope
                jac[i_rate] = row
        forces = np.array([-lift - lift_beta * beta, moment + moment_beta * beta])
        g[0:2] = x[2:4]
        g[2:4] = forces - self._c_struct @ x[2:4] - self._k_struct @ x[0:2]
        g[3] -= s.k_theta_cubic * x[1] ** 3
        if self.n_lag:
            g[4:4 + self.n_lag] = -rates * x[4:4 + self.n_lag] + w
        if not gradients:
            return mass, g
        jac[0, 2] = jac[1, 3] = 1.0
        jac[2] = -d_lift
        jac[3] = d_moment
        jac[2:4, 2:4] -= self._c_struct
        jac[2:4, 0:2] -= self._k_struct
        jac[3, 1] -= 3.0 * s.k_theta_cubic * x[1] ** 2
        for i in range(self.n_lag):
            jac[4 + i] = dw
            jac[4 + i, 4 + i] -= rates[i]
        g_beta = np.zeros(n)
        g_beta[2:4] = [-lift_beta, moment_beta]
        return mass, g, jac, g_beta

    def rhs(self, x, speed, beta=0.0, eps=1.0) -> np.ndarray:
        """x' of the full (for ``onera`` nonlinear) equations: M(x)^-1 g(x, beta), in scalar arithmetic.

        The same equations as :meth:`system` (tested against it), written without small-array overhead because
        the time simulations call it tens of thousands of times.

        Parameters
        ----------
        x : array_like, shape (n_states,)
            State, SI units (order of :attr:`state_names`).
        speed : float
            Flow speed U, m/s; positive (not checked here).
        beta : float, optional
            Flap angle, rad. Default 0.
        eps : float, optional
            Flap effectiveness, in (0, 1]. Default 1.

        Returns
        -------
        numpy.ndarray, shape (n_states,)
            The state derivative x', SI units per second.
        """
        s = self.section
        b, rho, span = s.semichord, s.density, s.span
        h, th, hd, thd = float(x[0]), float(x[1]), float(x[2]), float(x[3])
        alpha0 = s.mean_angle if self.model == "onera" else 0.0
        w = hd + speed * (th + alpha0) + self._arm * thd
        xdot = np.empty(self.n_states)
        w_eff = w
        if self.n_lag:
            w_eff = (1.0 - self._lag_amp_sum) * w
            for i in range(self.n_lag):
                rate = self._lag_pole[i] * speed / b
                z = float(x[4 + i])
                w_eff += self._lag_amp[i] * rate * z
                xdot[4 + i] = -rate * z + w
        circ = rho * speed * b * s.cl_alpha * w_eff
        lift = span * (math.pi * rho * b * b * speed * thd + circ)
        moment = span * (-math.pi * rho * b ** 3 * speed * (0.5 - s.a) * thd + self._lift_arm * circ)
        if self.model == "onera":
            i_cl = 4 + self.n_lag
            cl2, cl2_rate = float(x[i_cl]), float(x[i_cl + 1])
            q = rho * speed * speed * b * span
            lift += q * cl2
            moment += q * (self._lift_arm - 2 * b * s.stall_cp_shift) * cl2
        lift_beta, moment_beta = self._flap(speed, eps)
        f_h = -lift - lift_beta * beta - s.c_h * hd - s.k_h * h
        f_th = moment + moment_beta * beta - s.c_theta * thd - s.k_theta * th - s.k_theta_cubic * th ** 3
        m = self._m_total_inv
        acc_h = m[0, 0] * f_h + m[0, 1] * f_th
        acc_th = m[1, 0] * f_h + m[1, 1] * f_th
        xdot[0], xdot[1], xdot[2], xdot[3] = hd, thd, acc_h, acc_th
        if self.model == "onera":
            deficit, slope = self.stall.deficit_and_slope(w / speed)
            a, r, e, _, _, _ = self.onera.evaluate(deficit)
            tau = speed / b
            xdot[i_cl] = tau * cl2_rate
            xdot[i_cl + 1] = (tau * (-a * cl2_rate - r * (cl2 + deficit)) - e * slope * thd
                              - e * slope / speed * (acc_h + self._arm * acc_th))
        return xdot

    def equilibrium(self, speed, eps=1.0, beta=0.0) -> np.ndarray:
        """The steady state x0 with x0' = 0 (nonzero with a mean angle of attack or a flap deflection).

        Solved by Powell's hybrid method from x = 0 with the analytic Jacobian.

        Parameters
        ----------
        speed : float
            Flow speed U, m/s; positive.
        eps : float, optional
            Flap effectiveness, in (0, 1]. Default 1.
        beta : float, optional
            Constant flap angle, rad. Default 0.

        Returns
        -------
        numpy.ndarray, shape (n_states,)
            The equilibrium state (zero when x = 0 already is one).

        Raises
        ------
        ValueError
            For a speed not positive and finite or an eps outside (0, 1].
        aselib.dynamics.divergence.SimulationDiverged
            When no equilibrium is found to a residual of 1e-8 (e.g. past static divergence).
        """
        speed = _check_speed(speed)
        eps = _check_eps(eps)
        x0 = np.zeros(self.n_states)

        def residual(x):
            return self.system(x, speed, beta, eps)[1]

        def jacobian(x):
            return self.system(x, speed, beta, eps, gradients=True)[2]

        if np.allclose(residual(x0), 0.0, atol=1e-12):
            return x0
        solution = optimize.root(residual, x0, jac=jacobian, method="hybr", tol=1e-12)
        if not solution.success or np.max(np.abs(residual(solution.x))) > 1e-8:
            raise SimulationDiverged(f"no static equilibrium found at U = {speed} m/s ({solution.message}); "
                                     "the section may be past static divergence")
        return solution.x

    def linearize(self, speed, eps=1.0) -> LinearSection:
        """A, B about the equilibrium at `speed` (exact for the linear models; Jacobian of the ONERA model).

        At an equilibrium x0' = 0, so d(M(x)^-1 g)/dx = M(x0)^-1 dg/dx: the accelerations in the ONERA row are
        substituted through M(x0), not dropped.

        Parameters
        ----------
        speed : float
            Flow speed U, m/s; positive.
        eps : float, optional
            Flap effectiveness, in (0, 1]. Default 1.

        Returns
        -------
        LinearSection
            x' = A x + B beta about the equilibrium at `speed` with beta = 0.
        """
        speed = _check_speed(speed)
        eps = _check_eps(eps)
        x0 = self.equilibrium(speed, eps)
        mass, _, jac, g_beta = self.system(x0, speed, 0.0, eps, gradients=True)
        a_matrix = np.linalg.solve(mass, jac)
        b_matrix = np.linalg.solve(mass, g_beta)[:, None]
        ss = control.ss(a_matrix, b_matrix, np.eye(self.n_states), np.zeros((self.n_states, 1)))
        return LinearSection(ss, x0, self.state_names, speed, eps, self.model)

    # -- time simulation -------------------------------------------------------------------------------
    def simulate(self, t_final: float, x_init, speed, *, eps: float = 1.0, controller=None,
                 flap_limit: float = math.radians(15.0), dt_output: float = 0.01, rtol: float = 1e-6,
                 atol: float = 1e-9, max_step: float = 0.02, amplitude_limit: float = 10.0,
                 on_escape: str = "raise") -> "Simulation":
        """Integrate the equations from `x_init` for `t_final` seconds.

        The full (for ``onera`` nonlinear) equations of :meth:`rhs`, by scipy's RK45. A plunge or pitch beyond
        `amplitude_limit` (|h| in m or |theta| in rad) stops the run and raises :class:`SimulationDiverged`
        (``on_escape="raise"``) or returns the history up to that time with ``escaped`` set (``on_escape="stop"``).

        Parameters
        ----------
        t_final : float
            Duration, s; positive.
        x_init : array_like, shape (n_states,)
            Initial state, SI units (order of :attr:`state_names`).
        speed : float or callable
            Flow speed U, m/s, or a function U(t) (a speed ramp) that stays positive.
        eps : float, optional
            Flap effectiveness, in (0, 1]. Default 1.
        controller : callable, optional
            ``controller(t, x, U, eps)`` returns the commanded flap angle, rad; None (default) keeps beta = 0.
        flap_limit : float, optional
            Saturation of the commanded flap angle, rad. Default 15 degrees.
        dt_output : float, optional
            Interval of the returned samples, s. Default 0.01.
        rtol, atol : float, optional
            Integrator tolerances. Defaults 1e-6, 1e-9.
        max_step : float, optional
            Largest integrator step, s. Default 0.02.
        amplitude_limit : float, optional
            Escape bound on |h| (m) and |theta| (rad). Default 10.
        on_escape : {"raise", "stop"}, optional
            What an escape does (see above). Default ``"raise"``.

        Returns
        -------
        Simulation
            The sampled history, the flap angle actually applied, and the speed.

        Raises
        ------
        ValueError
            For an unknown `on_escape`, a non-positive `t_final`, a speed (or U(0)) not positive, an eps outside
            (0, 1], an `x_init` of the wrong size, or a speed profile that turns non-positive during the run.
        aselib.dynamics.divergence.SimulationDiverged
            On an escape with ``on_escape="raise"``, or a failed integration.
        """
        if on_escape not in ("raise", "stop"):
            raise ValueError(f"on_escape must be 'raise' or 'stop', got {on_escape!r}")
        if not (math.isfinite(t_final) and t_final > 0):
            raise ValueError(f"t_final must be positive, got {t_final!r}")
        eps = _check_eps(eps)
        speed_of = speed if callable(speed) else (lambda t, _u=_check_speed(speed): _u)
        _check_speed(speed_of(0.0))
        x_init = np.asarray(x_init, dtype=float)
        if x_init.shape != (self.n_states,):
            raise ValueError(f"x_init must have {self.n_states} entries ({', '.join(self.state_names)})")

        def command(t, x, u):
            if controller is None:
                return 0.0
            # min/max: np.clip on one number costs ~1 us a call, 13 % of notebook 07 (the same value)
            return float(min(max(controller(t, x, u, eps), -flap_limit), flap_limit))

        def f(t, x):
            u = speed_of(t)
            if not u > 0:
                raise ValueError(f"speed profile gave U = {u} at t = {t}")
            return self.rhs(x, u, command(t, x, u), eps)

        def escaped(t, x):
            return amplitude_limit - max(abs(x[0]), abs(x[1]))

        escaped.terminal = True
        t_eval = np.arange(0.0, t_final + 0.5 * dt_output, dt_output)
        t_eval = t_eval[t_eval <= t_final]
        sol = integrate.solve_ivp(f, (0.0, t_final), x_init, method="RK45", t_eval=t_eval, rtol=rtol, atol=atol,
                                  max_step=max_step, events=escaped)
        if sol.status == 1 and on_escape == "raise":
            raise SimulationDiverged(f"the motion exceeded {amplitude_limit} (m or rad) at t = {sol.t_events[0][0]:.3g} s")
        if not sol.success:
            raise SimulationDiverged(f"the integration failed: {sol.message}")
        speeds = np.array([speed_of(t) for t in sol.t])
        beta = np.array([command(t, x, u) for t, x, u in zip(sol.t, sol.y.T, speeds)])
        return Simulation(sol.t, sol.y.T, beta, speeds, self.state_names, sol.nfev, sol.status == 1)


@dataclass
class Simulation:
    """A time history of :meth:`SectionDynamics.simulate`.

    Attributes
    ----------
    t : numpy.ndarray, shape (n_t,)
        Sample times, s.
    x : numpy.ndarray, shape (n_t, n)
        States at the samples, SI units.
    beta : numpy.ndarray, shape (n_t,)
        Flap angle applied (after saturation), rad.
    speed : numpy.ndarray, shape (n_t,)
        Flow speed U, m/s.
    state_names : tuple of str
        Names of the columns of `x`.
    n_evaluations : int
        Right-hand-side evaluations the integrator made.
    escaped : bool
        True when the run stopped at the amplitude limit (``on_escape="stop"``).
    """

    t: np.ndarray
    x: np.ndarray
    beta: np.ndarray
    speed: np.ndarray
    state_names: tuple[str, ...]
    n_evaluations: int
    escaped: bool = False

    def state(self, name: str) -> np.ndarray:
        """The history of one state.

        Parameters
        ----------
        name : str
            A name of `state_names`, e.g. ``"theta"``.

        Returns
        -------
        numpy.ndarray, shape (n_t,)
            The state at the sample times, SI units.

        Raises
        ------
        KeyError
            For a name that is not a state.
        """
        if name not in self.state_names:
            raise KeyError(f"no state {name!r}; states are {', '.join(self.state_names)}")
        return self.x[:, self.state_names.index(name)]

    def amplitude(self, name: str, last_fraction: float = 0.3) -> float:
        """Half the peak-to-peak value of a state over the last `last_fraction` of the run (the LCO amplitude).

        Parameters
        ----------
        name : str
            A name of `state_names`.
        last_fraction : float, optional
            Fraction of the samples, from the end, that is used. Default 0.3.

        Returns
        -------
        float
            (max - min) / 2 over the tail, in the state's unit (m or rad for h, theta).
        """
        values = self.state(name)
        tail = values[int(len(values) * (1 - last_fraction)):]
        return 0.5 * float(tail.max() - tail.min())


# -- flutter ---------------------------------------------------------------------------------------------
@dataclass
class FlutterSweep:
    """Eigenvalues of A(U) on a speed grid; the aeroelastic (oscillatory) modes sorted by frequency.

    Attributes
    ----------
    speeds : numpy.ndarray, shape (n_speed,)
        The speeds, m/s.
    eigenvalues : numpy.ndarray, shape (n_speed, n_states)
        All eigenvalues of A at each speed, 1/s.
    mode_eigenvalues : numpy.ndarray, shape (n_speed, 2)
        The two structural modes (positive imaginary part), sorted by frequency at the first speed and then
        followed to the nearest eigenvalue at each next speed; nan where fewer than two are oscillatory.
    """

    speeds: np.ndarray
    eigenvalues: np.ndarray        # all eigenvalues, n_speed x n_states
    mode_eigenvalues: np.ndarray   # the two structural modes (positive imaginary part), n_speed x 2

    @property
    def damping_ratio(self) -> np.ndarray:
        """Damping ratio -Re(lambda) / |lambda| of each tracked mode, shape (n_speed, 2)."""
        lam = self.mode_eigenvalues
        return -lam.real / np.abs(lam)

    @property
    def frequency_hz(self) -> np.ndarray:
        """Damped frequency Im(lambda) / (2 pi) of each tracked mode, Hz, shape (n_speed, 2)."""
        return self.mode_eigenvalues.imag / (2 * math.pi)


@dataclass(frozen=True)
class FlutterResult:
    """The lowest speed at which an eigenvalue crosses into the right half-plane.

    Attributes
    ----------
    speed : float
        Critical speed, m/s.
    omega : float
        Frequency of the critical eigenvalue at the crossing, rad/s (0 for divergence).
    kind : str
        ``"flutter"`` (an oscillatory eigenvalue) or ``"divergence"`` (a real one).
    reduced_speed : float
        U / (b omega_theta) when omega_theta is known, nan otherwise.
    frequency_ratio : float
        omega / omega_theta (0 for divergence) when omega_theta is known, nan otherwise.
    """

    speed: float               # m/s
    omega: float               # rad/s at the crossing (0 for divergence)
    kind: str                  # "flutter" or "divergence"
    reduced_speed: float       # U / (b omega_theta), when omega_theta is known (nan otherwise)
    frequency_ratio: float     # omega / omega_theta (nan otherwise)

    @property
    def frequency_hz(self) -> float:
        """The crossing frequency omega / (2 pi), Hz."""
        return self.omega / (2 * math.pi)


def _structural_modes(eigenvalues, count=2):
    upper = eigenvalues[eigenvalues.imag > 1e-9 * np.maximum(1.0, np.abs(eigenvalues))]
    upper = upper[np.argsort(upper.imag)]
    if len(upper) < count:
        upper = np.concatenate([upper, np.full(count - len(upper), np.nan + 0j)])
    return upper[:count]


def flutter_sweep(dynamics: SectionDynamics, speeds, eps: float = 1.0) -> FlutterSweep:
    """Eigenvalues of the linear model on `speeds` (for the damping and frequency against U figure).

    Parameters
    ----------
    dynamics : SectionDynamics
        The section and aerodynamic model.
    speeds : array_like
        Flow speeds, m/s; positive. The modes are followed from one speed to the next in the given order.
    eps : float, optional
        Flap effectiveness, in (0, 1]. Default 1.

    Returns
    -------
    FlutterSweep
        All eigenvalues and the two tracked structural modes at each speed.
    """
    speeds = np.asarray(speeds, dtype=float)
    eig = np.array([np.linalg.eigvals(dynamics.linearize(u, eps).A) for u in speeds])
    modes = [_structural_modes(eig[0])]
    for row in eig[1:]:
        # follow each mode to the nearest eigenvalue of the next speed (frequencies may cross)
        candidates = row[row.imag > 0]
        previous = modes[-1]
        if len(candidates) >= 2 and np.all(np.isfinite(previous)):
            direct = abs(candidates[:, None] - previous[None, :])
            first = int(np.argmin(direct[:, 0]))
            rest = [i for i in range(len(candidates)) if i != first]
            second = rest[int(np.argmin(direct[rest, 1]))]
            modes.append(np.array([candidates[first], candidates[second]]))
        else:
            modes.append(_structural_modes(row))
    return FlutterSweep(speeds, eig, np.array(modes))


def find_flutter(dynamics: SectionDynamics, speed_max: float, *, speed_min: float | None = None, n_grid: int = 200,
                 eps: float = 1.0, omega_theta: float | None = None) -> FlutterResult:
    """First crossing of max Re(lambda) through zero on a speed grid, refined by Brent's method (xtol 1e-10 U).

    Parameters
    ----------
    dynamics : SectionDynamics
        The section and aerodynamic model (linearised at each speed).
    speed_max : float
        Upper end of the grid, m/s; positive.
    speed_min : float, optional
        Lower end of the grid, m/s; below `speed_max`. Default ``speed_max / n_grid``.
    n_grid : int, optional
        Number of grid speeds. Default 200.
    eps : float, optional
        Flap effectiveness, in (0, 1]. Default 1.
    omega_theta : float, optional
        Pitch frequency, rad/s, for the reduced speed and frequency ratio (both nan without it, for flutter and
        divergence alike).

    Returns
    -------
    FlutterResult
        The critical speed, its frequency and kind (flutter or divergence).

    Raises
    ------
    ValueError
        For `speed_min` not below `speed_max`, a section already unstable at `speed_min`, or no instability up to
        `speed_max` (and, from the speed check, a non-positive speed).
    """
    speed_max = _check_speed(speed_max)
    speed_min = _check_speed(speed_min) if speed_min is not None else speed_max / n_grid
    if speed_min >= speed_max:
        raise ValueError("speed_min must be below speed_max")

    def growth(u):
        return float(np.max(np.linalg.eigvals(dynamics.linearize(u, eps).A).real))

    grid = np.linspace(speed_min, speed_max, n_grid)
    values = np.array([growth(u) for u in grid])
    if values[0] >= 0:
        raise ValueError(f"the section is already unstable at the lowest speed {speed_min} m/s")
    above = np.nonzero(values >= 0)[0]
    if len(above) == 0:
        raise ValueError(f"no instability below {speed_max} m/s")
    i = above[0]
    speed = optimize.brentq(growth, grid[i - 1], grid[i], xtol=1e-10 * grid[i], rtol=1e-14)
    eig = np.linalg.eigvals(dynamics.linearize(speed, eps).A)
    critical = eig[np.argmax(eig.real)]
    omega = abs(critical.imag)
    kind = "flutter" if omega > 1e-6 * max(1.0, abs(critical)) else "divergence"
    omega = float(omega) if kind == "flutter" else 0.0
    b = dynamics.section.semichord
    if omega_theta:
        reduced, ratio = speed / (b * omega_theta), omega / omega_theta
    else:
        reduced, ratio = float("nan"), float("nan")
    return FlutterResult(float(speed), omega, kind, reduced, ratio)


def flutter_speed(a: float, x_theta: float, r2: float, mu: float, omega_ratio: float, *, semichord: float,
                  density: float, omega_theta: float, model: str = "unsteady",
                  reduced_speed_max: float = 10.0) -> FlutterResult:
    """Flutter speed and frequency of the classical typical section (per unit span, no structural damping).

    Nondimensional data: a (elastic axis aft of mid-chord, semichords), x_theta (centre of mass aft of the elastic
    axis, semichords), r2 = I_theta / (m b^2), mu = m / (pi rho b^2), omega_ratio = omega_h / omega_theta; with the
    semichord b (m), the density rho (kg/m^3) and omega_theta (rad/s) the answer is dimensional. `model` is
    ``unsteady`` (Theodorsen through R. T. Jones's finite states) or ``quasi_steady`` (C(k) = 1). The linear model
    is swept in U up to `reduced_speed_max` b omega_theta and the first root of max Re(lambda) is refined
    (:func:`find_flutter`, 400 speeds).

    Parameters
    ----------
    a : float
        Elastic axis aft of mid-chord, semichords.
    x_theta : float
        Centre of mass aft of the elastic axis, semichords.
    r2 : float
        I_theta / (m b^2); positive, above x_theta^2.
    mu : float
        m / (pi rho b^2); positive.
    omega_ratio : float
        omega_h / omega_theta; positive.
    semichord : float
        b, m; positive.
    density : float
        rho, kg/m^3; positive.
    omega_theta : float
        Uncoupled pitch frequency, rad/s; positive.
    model : {"unsteady", "quasi_steady"}, optional
        The linear aerodynamic model. Default ``"unsteady"``.
    reduced_speed_max : float, optional
        Upper end of the sweep, in units of b omega_theta. Default 10.

    Returns
    -------
    FlutterResult
        Flutter (or divergence) speed in m/s, frequency in rad/s, and their ratios to b omega_theta and
        omega_theta.

    Raises
    ------
    ValueError
        For the ``onera`` model (and, from the helpers, an unknown model, invalid section data, or no
        instability up to `reduced_speed_max`).
    """
    if model == "onera":
        raise ValueError("flutter_speed is for the linear models 'unsteady' and 'quasi_steady'")
    section = SectionParameters.from_nondimensional(a, x_theta, r2, mu, omega_ratio, semichord=semichord,
                                                    density=density, omega_theta=omega_theta)
    dynamics = SectionDynamics(section, _check_model(model))
    return find_flutter(dynamics, reduced_speed_max * semichord * omega_theta, omega_theta=omega_theta, n_grid=400)


def flutter_theodorsen_exact(a: float, x_theta: float, r2: float, mu: float, omega_ratio: float,
                             k_min: float = 0.02, k_max: float = 2.0, n_k: int = 400,
                             lift_deficiency=theodorsen) -> tuple[float, float]:
    """(U_F / (b omega_theta), omega_F / omega_theta) with the exact C(k), by the V-g (k) method.

    An independent check of :func:`flutter_speed`: the flutter determinant of the typical section in harmonic
    motion (Bisplinghoff, Ashley & Halfman 1955, sec. 9-6; Hodges & Pierce 2011, sec. 5.5) with artificial
    structural damping g; flutter where g = 0. Returns the lowest-speed crossing. `lift_deficiency(k)` is C(k)
    (exact Theodorsen by default; ``lambda k: 1.0`` gives the quasi-steady limit, ``jones_lag_states().transfer``
    the finite-state approximation, for which the k method and the eigenvalue sweep must agree exactly).

    Parameters
    ----------
    a : float
        Elastic axis aft of mid-chord, semichords.
    x_theta : float
        Centre of mass aft of the elastic axis, semichords.
    r2 : float
        I_theta / (m b^2); positive, above x_theta^2.
    mu : float
        m / (pi rho b^2); positive.
    omega_ratio : float
        omega_h / omega_theta; positive.
    k_min, k_max : float, optional
        Range of reduced frequency k = omega b / U searched; 0 < k_min < k_max. Defaults 0.02, 2.
    n_k : int, optional
        Number of reduced frequencies (geometric spacing) on which sign changes of g are sought; >= 2.
        Default 400.
    lift_deficiency : callable, optional
        ``lift_deficiency(k) -> complex``, the lift deficiency function C(k). Default: Theodorsen's exact C(k),
        :func:`aselib.aero.unsteady.theodorsen`.

    Returns
    -------
    reduced_speed : float
        U_F / (b omega_theta) at the lowest-speed crossing g = 0.
    frequency_ratio : float
        omega_F / omega_theta there.

    Raises
    ------
    ValueError
        For an invalid k range or `n_k` < 2, no crossing in the k range (and, from
        :meth:`SectionParameters.from_nondimensional`, invalid nondimensional data).
    """
    # the same checks as flutter_speed: positive r2, mu, omega_ratio; elastic axis on the chord; a positive-definite
    # mass matrix (r2 > x_theta^2). Any positive dimensional scale serves, the answer is nondimensional.
    SectionParameters.from_nondimensional(a, x_theta, r2, mu, omega_ratio, semichord=1.0, density=1.0,
                                          omega_theta=1.0)
    if not (0 < k_min < k_max and math.isfinite(k_max)) or int(n_k) < 2:
        raise ValueError(f"need 0 < k_min < k_max and n_k >= 2, got k_min={k_min!r}, k_max={k_max!r}, n_k={n_k!r}")
    ks = np.geomspace(k_max, k_min, int(n_k))
    mass = np.array([[1.0, x_theta], [x_theta, r2]])
    stiffness = np.diag([omega_ratio ** 2, r2])

    def eig(k):
        c = complex(np.asarray(lift_deficiency(k)))
        lift = [-1 + 2j * c / k, a + 1j / k + 2 * c / k ** 2 + 2j * c * (0.5 - a) / k]
        moment = [-a + 2j * (a + 0.5) * c / k,
                  -1j * (0.5 - a) / k + (0.125 + a * a) + 2 * (a + 0.5) * c * (1 / k ** 2 + 1j * (0.5 - a) / k)]
        # sigma^2 Z h = (h + x th) - L/mu ;  r^2 Z th = (x h + r^2 th) + M/mu  (L, M over pi rho b^3 omega^2)
        aero = mass + np.array([[-lift[0], -lift[1]], [moment[0], moment[1]]]) / mu
        z = np.linalg.eigvals(np.linalg.solve(stiffness, aero))
        return z[np.argsort(z.real)]

    def damping(k, branch):
        z = eig(k)[branch]
        return z.imag / z.real

    crossings = []
    for branch in (0, 1):
        g = np.array([damping(k, branch) for k in ks])
        for i in np.nonzero(np.sign(g[1:]) != np.sign(g[:-1]))[0]:
            k_f = optimize.brentq(lambda k: damping(k, branch), ks[i + 1], ks[i], xtol=1e-12)
            z = eig(k_f)[branch]
            ratio = 1.0 / math.sqrt(z.real)
            crossings.append((ratio / k_f, ratio))
    if not crossings:
        raise ValueError("no flutter crossing found in the reduced-frequency range")
    return min(crossings)


# -- limit cycles ----------------------------------------------------------------------------------------
@dataclass
class LcoSweep:
    """LCO amplitudes (half peak-to-peak over the last part of each run) along a speed sweep by continuation.

    Attributes
    ----------
    speeds : numpy.ndarray
        Speeds, m/s, sorted increasing (whatever the sweep direction).
    pitch_amplitude : numpy.ndarray
        Pitch amplitude over the last 30 % of each run, rad; nan where the run raised
        :class:`~aselib.dynamics.divergence.SimulationDiverged` (the motion left the model range).
    plunge_amplitude : numpy.ndarray
        Plunge amplitude likewise, m.
    escaped : numpy.ndarray of bool
        Where the run raised SimulationDiverged: the motion exceeded the amplitude limit (or the integration
        failed).
    direction : str
        ``"up"`` or ``"down"``, the order in which the speeds were run.
    amplitude_ratio : numpy.ndarray
        Pitch amplitude of the last 30 % over that of the 30 % before it (< 1: decaying); nan where escaped.
    """

    speeds: np.ndarray
    pitch_amplitude: np.ndarray    # rad (nan where the motion left the model range)
    plunge_amplitude: np.ndarray   # m
    escaped: np.ndarray            # bool: the motion exceeded the amplitude limit
    direction: str
    amplitude_ratio: np.ndarray    # pitch amplitude of the last 30 % over that of the 30 % before (< 1: decaying)

    def sustained(self, threshold: float, min_ratio: float = 0.95) -> np.ndarray:
        """Runs ending on a limit cycle: pitch amplitude above `threshold` rad and not decaying (or escaped).

        Parameters
        ----------
        threshold : float
            Smallest pitch amplitude that counts, rad.
        min_ratio : float, optional
            Smallest `amplitude_ratio` that counts as not decaying. Default 0.95.

        Returns
        -------
        numpy.ndarray of bool
            Per speed (in the order of `speeds`).
        """
        ratio = np.nan_to_num(self.amplitude_ratio, nan=0.0)
        return self.escaped | ((np.nan_to_num(self.pitch_amplitude) > threshold) & (ratio >= min_ratio))

    def onset_speed(self, threshold: float, min_ratio: float = 0.95) -> float:
        """Lowest speed of the sweep with a sustained pitch oscillation above `threshold` rad (or an escape).

        Parameters
        ----------
        threshold : float
            Smallest pitch amplitude that counts, rad.
        min_ratio : float, optional
            Smallest `amplitude_ratio` that counts as not decaying. Default 0.95.

        Returns
        -------
        float
            The speed, m/s; nan when no run is sustained (see :meth:`sustained`).
        """
        active = self.sustained(threshold, min_ratio)
        if not np.any(active):
            return float("nan")
        return float(self.speeds[active].min())


def lco_sweep(dynamics: SectionDynamics, speeds, *, direction: str, t_final: float, perturbation,
              amplitude_limit: float = 1.5, rtol: float = 1e-5, atol: float = 1e-7) -> LcoSweep:
    """Amplitude against U by continuation: each run starts from the end state of the previous speed.

    ``direction="up"`` sorts the speeds increasingly and starts from the equilibrium plus `perturbation` (a small
    disturbance); ``"down"`` sorts them decreasingly and starts from the equilibrium plus `perturbation` (a large
    one) at the highest speed, so that a subcritical branch below the Hopf speed is followed down to its fold.
    Each run starts from the end state of the previous one, except: after an escape, the next run starts from its
    own equilibrium plus `perturbation` ("up") or from the escaped speed's equilibrium plus `perturbation`
    ("down"); after a decayed run (pitch amplitude at most 1e-4 rad), from the decayed speed's equilibrium plus
    `perturbation` ("up") or plus 0.01 `perturbation` ("down").

    Parameters
    ----------
    dynamics : SectionDynamics
        The section and aerodynamic model (nonlinear for ``onera``).
    speeds : array_like
        Flow speeds, m/s; positive.
    direction : {"up", "down"}
        Sweep direction.
    t_final : float
        Duration of each run, s.
    perturbation : array_like, shape (n_states,)
        Initial disturbance added to the equilibrium, SI units.
    amplitude_limit : float, optional
        Escape bound on |h| (m) and |theta| (rad) of each run. Default 1.5.
    rtol, atol : float, optional
        Integrator tolerances. Defaults 1e-5, 1e-7.

    Returns
    -------
    LcoSweep
        Amplitudes, escapes and decay ratios, sorted by speed.

    Raises
    ------
    ValueError
        For an unknown direction (and, from the simulation, invalid speeds or a perturbation of the wrong size).
    aselib.dynamics.divergence.SimulationDiverged
        When no static equilibrium is found at a speed.
    """
    if direction not in ("up", "down"):
        raise ValueError(f"direction must be 'up' or 'down', got {direction!r}")
    order = np.sort(np.asarray(speeds, dtype=float))
    if direction == "down":
        order = order[::-1]
    perturbation = np.asarray(perturbation, dtype=float)
    pitch, plunge, escaped, ratio = [], [], [], []
    state = None
    for u in order:
        x0 = dynamics.equilibrium(u)
        start = x0 + perturbation if state is None else state
        try:
            run = dynamics.simulate(t_final, start, u, amplitude_limit=amplitude_limit, rtol=rtol, atol=atol,
                                    max_step=0.05, dt_output=0.01)
        except SimulationDiverged:
            pitch.append(np.nan)
            plunge.append(np.nan)
            escaped.append(True)
            ratio.append(np.nan)
            state = None if direction == "up" else x0 + perturbation
            continue
        pitch.append(run.amplitude("theta"))
        plunge.append(run.amplitude("h"))
        escaped.append(False)
        theta = run.state("theta")
        n = len(theta)
        earlier = theta[int(0.4 * n):int(0.7 * n)]
        ratio.append(pitch[-1] / max(0.5 * float(earlier.max() - earlier.min()), 1e-300))
        # a decayed run restarts the next speed from a small disturbance, not from rest
        state = run.x[-1] if pitch[-1] > 1e-4 else x0 + (perturbation if direction == "up" else 0.01 * perturbation)
    index = np.argsort(order)
    return LcoSweep(order[index], np.array(pitch)[index], np.array(plunge)[index], np.array(escaped)[index],
                    direction, np.array(ratio)[index])


def calibrate_k_theta(section: SectionParameters, target_speed: float, bracket: tuple[float, float], *,
                      speed_max: float = 40.0) -> float:
    """The pitch stiffness k_theta in `bracket` whose linear (``unsteady``) flutter speed is `target_speed`.

    A calibration: the stiffness is fitted by Brent's method (xtol 1e-6 N m/rad) so that :func:`find_flutter`
    (80 speeds from 1 m/s to `speed_max`) gives `target_speed`.

    Parameters
    ----------
    section : SectionParameters
        The section; every field but k_theta is kept.
    target_speed : float
        The flutter speed to match, m/s.
    bracket : tuple of float
        (k_low, k_high), N m/rad, whose flutter speeds lie on either side of `target_speed`.
    speed_max : float, optional
        Upper end of the flutter search, m/s. Default 40.

    Returns
    -------
    float
        The calibrated k_theta, N m/rad.
    """
    from dataclasses import replace

    def miss(k):
        dyn = SectionDynamics(replace(section, k_theta=k), "unsteady")
        return find_flutter(dyn, speed_max, speed_min=1.0, n_grid=80).speed - target_speed

    return float(optimize.brentq(miss, *bracket, xtol=1e-6))
