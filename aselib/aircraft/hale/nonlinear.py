"""The unified nonlinear equations of motion of the flexible HALE aircraft flown in time (talk, slides 33-35).

:func:`nonlinear_plant` assembles the right-hand side x' = f(x, u) that the linear model of
:mod:`aselib.aircraft.hale.model` linearises, in the *same state layout* as that linear plant, so that one is
the other's linearisation about trim (checked by a test) and a controller designed on the linear model can close the
loop on it:

* states [u, w, q, theta, h, xi, eta] absolute, then the aerodynamic lag states and the gust-delay states as in the
  linear model (deviations; zero at trim); inputs [elevator, aileron, gust] absolute;
* generalised forces of :mod:`aselib.aircraft.hale.loads` with their full nonlinear dependence on the state (deformed
  geometry, gravity through the attitude, strip angles of attack by arctan), the mass matrix of slide 37 re-evaluated
  at each xi;
* ``aero="jones"``: R. T. Jones's lag filters of the linear model applied to the nonlinear channel forces' change
  from trim (the circulatory lag of Theodorsen's function acts on whatever quasi-steady load the strips carry);
  ``gust_delay``: the same second-order Pade delay of the gust from the wing to the tail;
* the inertial terms of slides 34-35 in full: with the generalised velocities nu = [V, omega, eta], the momenta
  p = M(xi) nu, and the Boltzmann-Hamel equations of a body-fixed frame

      d/dt p_V + omega x p_V = F,   d/dt p_omega + omega x p_omega + V x p_V = M,   d/dt p_eta - dT/dxi = Q,

  so M nu' = Q - N with N = M'(xi, eta) nu + [omega x p_V; omega x p_omega + V x p_V; -1/2 nu' dM/dxi_k nu].
  N holds the Coriolis, centrifugal (geometric-stiffening) and gyroscopic terms; its first-order part about level
  flight (omega x V_c0 with m, S1 and the first moment) is what the linear model keeps. M(xi) is exactly quadratic in
  xi (J from the deformed rigid-rotation patterns, S2 + X2 and X1 linear), so dM/dxi is assembled exactly.

Longitudinal (symmetric) flight only, like the linear model: V = (u, 0, w), omega = (0, q, 0).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from aselib.aero.unsteady import jones_lag_states
from aselib.aircraft.hale.loads import FlightCondition, load_channels, place_channels
from aselib.aircraft.hale.model import VARIANTS, HaleAircraft, HaleModel, build_hale_model
from aselib.dynamics.atmosphere import G0
from aselib.dynamics.frames import cross
from aselib.dynamics.stiff_integration import ros2_step, step_inverse
from aselib.structures.beams import rigid_body_modes, skew

__all__ = ["InertiaExpansion", "inertia_expansion", "inertial_terms", "NonlinearHale", "nonlinear_plant",
           "NonlinearRun", "simulate_nonlinear", "integrate_held", "first_order_inertial_terms"]


@dataclass(frozen=True)
class InertiaExpansion:
    """M(xi) of slide 37 as an exact polynomial in xi: the rigid-rotation patterns of the deformed wing are
    R_r(xi) = R_r0 + sum_k xi_k D_k (D_k the rotation patterns of mode k's displacement), so X1, S2 + X2 are linear
    and J quadratic in xi.

    Attributes
    ----------
    m : float
        Total mass, kg.
    S1 : numpy.ndarray, shape (3, n)
        int rho Phi dV (slide 34).
    S2 : numpy.ndarray, shape (3, n)
        int rho r~ Phi dV at xi = 0.
    J0 : numpy.ndarray, shape (3, 3)
        Inertia tensor at xi = 0, fuselage group included, kg m^2.
    G : numpy.ndarray, shape (n, 3, 3)
        D_k' M R_r0, the linear term of J.
    H : numpy.ndarray, shape (n, n, 3, 3)
        D_k' M D_l, the quadratic term of J.
    E : numpy.ndarray, shape (n, 3, n)
        D_k' M Phi, the linear term of S2 + X2.
    n : int
        Number of modes (property).
    """

    m: float
    S1: np.ndarray                 # 3 x n
    S2: np.ndarray                 # 3 x n
    J0: np.ndarray                 # 3 x 3 at xi = 0 (fuselage group included)
    G: np.ndarray                  # n x 3 x 3: D_k' M R_r0
    H: np.ndarray                  # n x n x 3 x 3: D_k' M D_l
    E: np.ndarray                  # n x 3 x n: D_k' M Phi

    @property
    def n(self) -> int:
        return self.S1.shape[1]

    def mass_matrix(self, xi) -> np.ndarray:
        """The mass matrix M(xi) of slide 37 for [V, omega, eta].

        Parameters
        ----------
        xi : array_like, shape (n,)
            Modal coordinates.

        Returns
        -------
        numpy.ndarray, shape (6 + n, 6 + n)
            [[m I, X1', S1], [X1, J(xi), S2 + X2(xi)], [S1', (S2 + X2)', I]] (mass-normalised modes).
        """
        xi = np.asarray(xi, float)
        s = self.S1 @ xi
        Gx = np.einsum("k,kij->ij", xi, self.G)
        J = self.J0 + Gx + Gx.T + np.einsum("k,l,klij->ij", xi, xi, self.H)
        S2X2 = self.S2 + np.einsum("k,kij->ij", xi, self.E)
        X1 = skew(s)
        n = self.n
        M = np.zeros((6 + n, 6 + n))           # filled block by block (np.block costs more than the arithmetic)
        M[:3, :3] = self.m * np.eye(3)
        M[:3, 3:6] = X1.T
        M[:3, 6:] = self.S1
        M[3:6, :3] = X1
        M[3:6, 3:6] = J
        M[3:6, 6:] = S2X2
        M[6:, :3] = self.S1.T
        M[6:, 3:6] = S2X2.T
        M[6:, 6:] = np.eye(n)
        return M

    def derivatives(self, xi) -> np.ndarray:
        """dM/dxi_k, shape (n, 6 + n, 6 + n).

        Parameters
        ----------
        xi : array_like, shape (n,)
            Modal coordinates.

        Returns
        -------
        numpy.ndarray, shape (n, 6 + n, 6 + n)
            The exact derivative of :meth:`mass_matrix` with respect to each xi_k.
        """
        xi = np.asarray(xi, float)
        n = self.n
        out = np.zeros((n, 6 + n, 6 + n))
        Hs = self.H + np.swapaxes(self.H, 0, 1)
        for k in range(n):
            dX1 = skew(self.S1[:, k])
            dJ = self.G[k] + self.G[k].T + np.einsum("l,lij->ij", xi, Hs[k])
            out[k, 3:6, 0:3] = dX1
            out[k, 0:3, 3:6] = dX1.T
            out[k, 3:6, 3:6] = dJ
            out[k, 3:6, 6:] = self.E[k]
            out[k, 6:, 3:6] = self.E[k].T
        return out


def inertia_expansion(ac: HaleAircraft) -> InertiaExpansion:
    """The exact xi-polynomial of the mass matrix of ``ac`` (a :class:`aselib.aircraft.hale.model.HaleAircraft`).

    Parameters
    ----------
    ac : aselib.aircraft.hale.structure.HaleAircraft
        The aircraft.

    Returns
    -------
    InertiaExpansion
        The polynomial coefficients.
    """
    base = ac.inertia_integrals()
    Phi, Ms = ac.modes.shapes, ac.M
    R0 = rigid_body_modes(ac.beam.nodes)[:, 3:]
    n = ac.n_modes
    D = np.array([rigid_body_modes(ac.beam.nodes + ac.deformation(np.eye(n)[k])[:, :3])[:, 3:] - R0
                  for k in range(n)])
    MR0, MPhi = Ms @ R0, Ms @ Phi
    G = np.array([Dk.T @ MR0 for Dk in D])
    H = np.array([[Dk.T @ Ms @ Dl for Dl in D] for Dk in D])
    E = np.array([Dk.T @ MPhi for Dk in D])
    return InertiaExpansion(base.m, base.S1, base.S2, base.J, G, H, E)


def inertial_terms(expansion: InertiaExpansion, V, omega, xi, eta, M=None) -> np.ndarray:
    """N(nu, xi) of the Boltzmann-Hamel equations M(xi) nu' + N = Q (module docstring), 6 + n entries ordered
    [force (3), moment (3), modal (n)], for body velocity V, angular velocity omega (body axes) and modal xi, eta.

    Parameters
    ----------
    expansion : InertiaExpansion
        The mass matrix as a polynomial in xi.
    V : array_like, shape (3,)
        Body velocity, m/s.
    omega : array_like, shape (3,)
        Body angular velocity, rad/s.
    xi : array_like, shape (n,)
        Modal coordinates.
    eta : array_like, shape (n,)
        Modal velocities.
    M : numpy.ndarray, shape (6 + n, 6 + n), optional
        ``expansion.mass_matrix(xi)`` when the caller has it already (not recomputed).

    Returns
    -------
    numpy.ndarray, shape (6 + n,)
        N = M-dot nu + the convective terms (N, N m, modal).
    """
    V, omega, xi, eta = (np.asarray(a, float) for a in (V, omega, xi, eta))
    nu = np.concatenate([V, omega, eta])
    if M is None:
        M = expansion.mass_matrix(xi)
    dM = expansion.derivatives(xi)
    p = M @ nu
    Mdot = np.einsum("k,kij->ij", eta, dM)
    convective = np.concatenate([cross(omega, p[:3]), cross(omega, p[3:6]) + cross(V, p[:3]),
                                 -0.5 * np.einsum("i,kij,j->k", nu, dM, nu)])
    return Mdot @ nu + convective


def first_order_inertial_terms(m, S1, xi, V, omega) -> np.ndarray:
    """The part of N that :func:`aselib.aircraft.hale.loads.load_channels` already carries (moved to its left-hand
    side):
    m omega x V, (S1 xi) x (omega x V), S1'(omega x V) -- the terms that survive linearisation about level flight.

    Parameters
    ----------
    m : float
        Mass, kg.
    S1 : numpy.ndarray, shape (3, n)
        int rho Phi dV.
    xi : array_like, shape (n,)
        Modal coordinates.
    V : array_like, shape (3,)
        Body velocity, m/s.
    omega : array_like, shape (3,)
        Body angular velocity, rad/s.

    Returns
    -------
    numpy.ndarray, shape (6 + n,)
        [force, moment, modal] entries.
    """
    wv = cross(omega, V)
    return np.concatenate([m * wv, cross(S1 @ xi, wv), S1.T @ wv])


@dataclass
class NonlinearHale:
    """x' = rhs(x, u) of the unified nonlinear model, in the layout of the linear plant ``linear`` (its
    linearisation about ``x_trim``, ``u_trim``).

    Attributes
    ----------
    rhs : callable
        ``rhs(x, u) -> x'`` with x absolute (the linear plant's state layout) and u the absolute inputs
        [elevator rad, aileron rad, gust m/s].
    outputs : callable
        ``outputs(x, u)``: increments of the linear model's outputs (same names).
    x_trim : numpy.ndarray
        The trim state.
    u_trim : numpy.ndarray, shape (3,)
        The trim inputs.
    linear : aselib.aircraft.hale.model.HaleModel
        Its linearisation about trim.
    info : dict
        Build details.
    state_names, output_names : list of str
        Those of the linear model (properties).
    """

    rhs: object
    outputs: object                # outputs(x, u) -> increments of the linear model's outputs (same names)
    x_trim: np.ndarray
    u_trim: np.ndarray
    linear: HaleModel
    info: dict = field(default_factory=dict)

    @property
    def state_names(self):
        return self.linear.state_names

    @property
    def output_names(self):
        return self.linear.output_names


def nonlinear_plant(ac: HaleAircraft, speed: float = 80.0, altitude: float | None = None, *, variant: str = "unified",
                    aero: str = "jones", gust_delay: bool = True, full_inertia: bool = True) -> NonlinearHale:
    """The nonlinear plant beside its linear model ``build_hale_model(speed, altitude, ac.n_modes, variant,
    aircraft=ac, aero=aero, gust_delay=gust_delay)``. ``full_inertia=False`` keeps only the first-order inertial
    terms (those of the linear model), for comparison.

    Parameters
    ----------
    ac : aselib.aircraft.hale.structure.HaleAircraft
        The aircraft.
    speed : float, optional
        True airspeed, m/s. Default 80.
    altitude : float, optional
        Altitude, m; default the cruise altitude.
    variant : str, optional
        ``"unified"`` (default) or ``"deformed_elastic"``.
    aero : str, optional
        ``"jones"`` (default) or ``"quasi_steady"``.
    gust_delay : bool, optional
        Delay the gust from wing to tail. Default True.
    full_inertia : bool, optional
        Keep every inertial term of M(xi) nu' + N (default); False keeps the first-order ones only.

    Returns
    -------
    NonlinearHale
        The plant and its linear model.

    Raises
    ------
    ValueError
        For the ``rigid_deformed`` variant or an unknown one.
    """
    if variant not in VARIANTS or variant == "rigid_deformed":
        raise ValueError("the nonlinear plant needs an elastic variant ('unified' or 'deformed_elastic'), "
                         f"got {variant!r}")
    lin = build_hale_model(speed, altitude, ac.n_modes, variant, aircraft=ac, aero=aero, gust_delay=gust_delay)
    trim = lin.trim
    cond = FlightCondition(trim.speed, trim.altitude, trim.density)
    n = ac.n_modes
    coupled = variant == "unified"
    frozen = (trim.xi, G0 * np.array([-math.sin(trim.alpha), 0.0, math.cos(trim.alpha)]))
    keep = [0, 2, 4] + list(range(6, 6 + n))
    integ_trim = ac.inertia_integrals(trim.xi)
    expansion = inertia_expansion(ac)
    names = lin.state_names
    n_core = 5 + 2 * n
    x_trim = np.zeros(len(names))
    x_trim[:n_core] = np.r_[trim.u, trim.w, 0.0, trim.alpha, trim.altitude, trim.xi, np.zeros(n)]
    u_trim = np.array([trim.elevator, 0.0, 0.0])
    z_trim = np.r_[trim.u, trim.w, 0.0, trim.alpha, trim.xi, np.zeros(n), trim.elevator, 0.0, 0.0, 0.0, trim.thrust]
    _, wing0, tail0, _ = load_channels(ac, cond, z_trim, integ_trim, coupled, frozen)
    lag = jones_lag_states()
    lags = []
    if aero == "jones":
        for prefix, y0, semichord in (("lag_wing", wing0, ac.wing.semichord), ("lag_tail", tail0, ac.tail.semichord)):
            a, b, c, d = lag.state_space(trim.speed, semichord)
            first = names.index(f"{prefix}_Z_1")
            nch = len(y0)
            lags.append((slice(first, first + nch * lag.n_states), y0, np.kron(np.eye(nch), a),
                         np.kron(np.eye(nch), b), np.kron(np.eye(nch), c), float(d[0, 0])))
    if gust_delay:                              # the linear model's Pade delay of the gust to the tail
        i0 = names.index("gust_delay_1")
        Ad, Bd = np.asarray(lin.sys.A)[i0:, i0:], np.asarray(lin.sys.B)[i0:, 2]
        Cd, Dd = lin.metadata["gust_delay_output"]
    g_trim = np.cos(trim.alpha)                 # load factor along -z_body at trim

    def accelerations(x, u):
        x = np.asarray(x, float)
        uu, ww, q, theta = x[:4]
        xi, eta = x[5:5 + n], x[5 + n:5 + 2 * n]
        integ = integ_trim                       # _channels uses m and S1 only, which do not depend on xi
        if coupled:
            M = expansion.mass_matrix(xi)
        else:
            M = integ.mass_matrix()
            M[:3, 6:] = M[6:, :3] = 0.0
            M[3:6, 6:] = M[6:, 3:6] = 0.0
        wg_tail = float(Cd @ x[i0:] + Dd * u[2]) if gust_delay else u[2]
        z = np.concatenate([(uu, ww, q, theta), xi, eta, (u[0], u[1], u[2], wg_tail, trim.thrust)])
        rest, wing, tail, _ = load_channels(ac, cond, z, integ, coupled, frozen)
        xdot = np.zeros(len(x))
        if aero == "jones":
            outs = []
            for (sl, y0, a, b, c, d), y in zip(lags, (wing, tail)):
                dy = y - y0
                xdot[sl] = a @ x[sl] + b @ dy
                outs.append(y0 + d * dy + c @ x[sl])
            wing, tail = outs
        F = rest + place_channels(wing, tail, n)
        if full_inertia and coupled:
            V, om = np.array([uu, 0.0, ww]), np.array([0.0, q, 0.0])
            corr = first_order_inertial_terms(integ.m, integ.S1, xi, V, om) - inertial_terms(expansion, V, om, xi, eta, M)
            F = F + corr[keep]
        acc = np.linalg.solve(M[np.ix_(keep, keep)], F)
        xdot[:3] = acc[:3]
        xdot[3] = q
        xdot[4] = uu * math.sin(theta) - ww * math.cos(theta)
        xdot[5:5 + n] = eta
        xdot[5 + n:n_core] = acc[3:]
        if gust_delay:
            xdot[i0:] = Ad @ x[i0:] + Bd * u[2]
        return xdot

    def rhs(x, u):
        return accelerations(x, u)

    rows = {o: i for i, o in enumerate(lin.output_names)}

    def outputs(x, u, xdot=None):
        x = np.asarray(x, float)
        xdot = accelerations(x, u) if xdot is None else xdot
        uu, ww, q, theta = x[:4]
        xi = x[5:5 + n]
        V = math.hypot(uu, ww)
        y = np.zeros(len(rows))
        y[rows["load_factor"]] = (-xdot[1] + q * uu + G0 * math.cos(theta)) / G0 - g_trim
        y[rows["pitch"]] = theta - trim.alpha
        y[rows["altitude"]] = x[4] - trim.altitude
        y[rows["pitch_rate"]] = q
        y[rows["airspeed"]] = V - trim.speed
        y[rows["angle_of_attack"]] = math.atan2(ww, uu) - trim.alpha
        dxi = xi - trim.xi
        y[rows["root_bending_moment"]] = ac.root_moment_modal @ dxi
        y[rows["root_stress"]] = ac.root_moment_modal @ dxi / ac.root_section_modulus
        y[rows["tip_deflection"]] = -ac.tip_z_modal @ dxi
        return y

    return NonlinearHale(rhs, outputs, x_trim, u_trim, lin,
                         {"variant": variant, "aero": aero, "gust_delay": gust_delay, "full_inertia": full_inertia})


@dataclass
class NonlinearRun:
    """A time response of the nonlinear plant: time, inputs (increments about trim), states (absolute), output
    increments (the linear model's outputs).

    Attributes
    ----------
    t : numpy.ndarray, shape (N,)
        Time, s.
    u : numpy.ndarray, shape (N, 3)
        Input increments about trim (elevator rad, aileron rad, gust m/s).
    x : numpy.ndarray, shape (N, n_states)
        Absolute states.
    y : numpy.ndarray, shape (N, n_outputs)
        Output increments.
    output_names : list of str
        Names of the columns of `y`.
    """

    t: np.ndarray
    u: np.ndarray
    x: np.ndarray
    y: np.ndarray
    output_names: list

    def out(self, name: str) -> np.ndarray:
        """One output's time history.

        Parameters
        ----------
        name : str
            Output name.

        Returns
        -------
        numpy.ndarray, shape (N,)
            Its increments about trim.
        """
        return self.y[:, self.output_names.index(name)]


def integrate_held(plant: NonlinearHale, dt: float, substeps: int = 1):
    """A function x_next = step(x, u) advancing the nonlinear plant by ``dt`` with the absolute input u held
    (zero-order hold), by ``substeps`` ROS2 steps (:mod:`aselib.dynamics.stiff_integration`) with W = the linear
    plant's A
    (the exact Jacobian at trim, factorised once).

    Parameters
    ----------
    plant : NonlinearHale
        The plant.
    dt : float
        Step, s; positive.
    substeps : int, optional
        ROS2 steps per `dt`. Default 1.

    Returns
    -------
    callable
        ``step(x, u) -> x_next``.

    Raises
    ------
    ValueError
        If `substeps` is not a positive integer or `dt` is not positive.
    """
    if int(substeps) != substeps or substeps < 1:
        raise ValueError(f"substeps must be a positive integer, got {substeps}")
    if not dt > 0:
        raise ValueError(f"dt must be positive, got {dt}")
    h = dt / int(substeps)
    inv = step_inverse(np.asarray(plant.linear.sys.A), h)[None]

    def step(x, u):
        f = lambda _n, X: plant.rhs(X[0], u)[None]
        X = np.asarray(x, float)[None]
        for _ in range(int(substeps)):
            X = ros2_step(f, 0, X, h, inv)[0]
        return X[0]

    return step


def simulate_nonlinear(plant: NonlinearHale, t, du, *, substeps: int = 1, x0=None) -> NonlinearRun:
    """Integrate the nonlinear plant on the uniform grid ``t`` with the input increments ``du`` (len(t) x 3:
    elevator, aileron [rad] about trim, gust [m/s]) held over each interval (zero-order hold), by the Rosenbrock
    W-method ROS2 (:mod:`aselib.dynamics.stiff_integration`) with W = the linear plant's A, ``substeps`` steps per
    interval.
    Starts from trim (or ``x0``, absolute).

    Parameters
    ----------
    plant : NonlinearHale
        The plant.
    t : array_like, shape (N,)
        Uniform increasing time grid, s.
    du : array_like, shape (N, 3)
        Input increments about trim.
    substeps : int, optional
        ROS2 steps per interval. Default 1.
    x0 : array_like, optional
        Initial absolute state; default the trim.

    Returns
    -------
    NonlinearRun
        The response.

    Raises
    ------
    ValueError
        If `du` has the wrong shape or `t` is not uniform and increasing.
    FloatingPointError
        If the state becomes non-finite.
    """
    t = np.asarray(t, float)
    du = np.asarray(du, float)
    if du.shape != (len(t), 3):
        raise ValueError(f"du must have shape ({len(t)}, 3) (elevator, aileron, gust), got {du.shape}")
    dt = t[1] - t[0]
    if not np.allclose(np.diff(t), dt, rtol=1e-9) or dt <= 0:
        raise ValueError("t must be a uniform increasing grid")
    step = integrate_held(plant, dt, substeps)
    x = np.zeros((len(t), len(plant.x_trim)))
    x[0] = plant.x_trim if x0 is None else np.asarray(x0, float)
    y = np.zeros((len(t), len(plant.output_names)))
    for k in range(len(t)):
        uk = plant.u_trim + du[k]
        y[k] = plant.outputs(x[k], uk)
        if k == len(t) - 1:
            break
        x[k + 1] = step(x[k], uk)
        if not np.all(np.isfinite(x[k + 1])):
            raise FloatingPointError(f"the nonlinear simulation diverged at t = {t[k]:.3f} s")
    return NonlinearRun(t, du, x, y, plant.output_names)
