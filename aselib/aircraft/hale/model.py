"""Unified rigid-body and structural dynamics of the flexible HALE aircraft (talk, slides 33-39 and 65).

The plant of notebooks 02-05. What it is, in the talk's terms:

* Body frame F_B attached to the rigid fuselage group, origin O at the centre of mass of the *undeformed* aircraft,
  x forward, y right, z down. The wing is a 3-D beam finite-element model (:mod:`aselib.structures.beams`, a thick aluminium
  tube spar at 45 % chord sized to a stated ultimate load) clamped to the fuselage at its root; its displacement is
  d = Phi_r xi with the clamped (fixed-interface) vibration modes of the wing as shape functions (slide 33).
  The fuselage, tails, payload and engines form one rigid body (assumption, stated in the data file).
* Inertia integrals of slide 34 from the finite-element mass matrix M_s: with R_t, R_r the nodal patterns of rigid
  translation and rotation about O, S1 = R_t' M_s Phi (int rho Phi), S2 = R_r' M_s Phi (int rho r~ Phi),
  X1 = (S1 xi)~ (int rho (Phi xi)~), S2 + X2 = R_r(r + d)' M_s Phi, J = R_r(r + d)' M_s R_r(r + d) + fuselage group,
  Mee = Phi' M_s Phi = I. The linearised mass matrix of slide 37 is
  [[m I, X1', S1], [X1, J0, S2 + X2], [S1', (S2 + X2)', Mee]], which equals T' M T with T = [R_t, R_r(r + d0), Phi].
* Aerodynamics: strips on the wing (one per beam element) and the horizontal tail, each strip's section lift
  from a Weissinger vortex-lattice influence matrix (spanwise lift distribution of the finite wing), quasi-steady
  local angle of attack at the three-quarter chord including rigid-body velocity, pitch rate, elastic torsion,
  bending slope, elastic velocity, control-surface deflection and vertical gust; section pitching moment; aircraft
  parabolic drag. The circulatory loads are lagged with R. T. Jones's approximation of Theodorsen's function
  (:mod:`aselib.aero.unsteady`), one pair of lag states per generalised force of each lifting surface, with that
  surface's mean semichord (aero="jones"), or left quasi-steady (aero="quasi_steady").
* Trim (slide 73): straight and level flight, unknowns angle of attack, elevator, thrust and the static elastic
  deflection xi0, from  F_aero + F_prop + m C_bi g = 0,  M_aero + X1 C_bi g = 0,  -Kee xi + S1' C_bi g + f_e = 0.
* Linear model (slide 37), longitudinal/symmetric: states u, w (body velocity of O), q, theta, h, the symmetric
  wing modes' xi and eta = xi', aerodynamic lag states and the states of a Pade gust-penetration delay to the tail.
  Inputs: elevator, symmetric ailerons, vertical gust (up positive, at the wing). Linearised by central finite
  differences of the nonlinear generalised forces about trim, so the aero, gravity and geometric terms need no
  hand-derived Jacobians.
* About straight and level trim the angular velocity is zero, so slide 34's geometric-stiffening term
  int rho Phi' omega~^2 Phi and the gyroscopic (omega-dependent) terms drop out of the linear model; what remains of
  slide 37 is the coupled mass matrix, the omega x V_c0 terms (with m, X1 and S1) and the gravity matrix G (m, X1,
  S1 and the dependence of the first moment on xi). The root bending moment is recovered by the mode-displacement
  method (end forces of the root element).
* Variants (slide 38): "rigid_deformed" (rigid aircraft with the trimmed deformed shape frozen), "deformed_elastic"
  (plus the elastic modes, aerodynamically coupled but with the inertial coupling blocks S1, S2 + X2 and the
  S1-gravity and S1-velocity terms removed), "unified" (everything).

Longitudinal only: the later notebooks use elevator, symmetric ailerons and a vertical gust.

The model is split by concept; this module assembles it (trim, linear model, variants; the nonlinear plant flown
in time is :mod:`aselib.aircraft.hale.nonlinear`) and is the public entry point, re-exporting the names of the
others:

* :mod:`aselib.aircraft.hale.data`: the data file (:class:`HaleData`, :func:`load_aircraft_data`, ``REQUIRED``);
* :mod:`aselib.aero.vortex_lattice`: the lifting surfaces' strips and Weissinger influence matrices;
* :mod:`aselib.aircraft.hale.structure`: spar sizing, clamped wing modes, inertia integrals and the mass matrix of slide 37
  (:class:`HaleAircraft`, :func:`make_hale_aircraft`), and the in-vacuo checks;
* :mod:`aselib.aircraft.hale.loads`: the nonlinear generalised forces (aerodynamics, gravity, inertia-velocity, structure).
"""
from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field

import control as ct
import numpy as np
from scipy import optimize

from aselib.dynamics.atmosphere import G0, isa
from aselib.dynamics.frames import cross
from aselib.aero.unsteady import jones_lag_states
# the parts of the model, re-exported so that `from aselib.aircraft.hale.model import X` keeps working
from aselib.aircraft.hale.data import DEFAULT_DATA_FILE, REQUIRED, HaleData, HaleDataError, load_aircraft_data
from aselib.aero.vortex_lattice import (Surface, flap_effectiveness, segment_induced_velocity, tapered_chord,
                                        tapered_surface, vortex_lattice_influence)
from aselib.aircraft.hale.structure import (HaleAircraft, InertiaIntegrals, mirrored_modes, free_free_model, in_vacuo_frequencies,
                             make_hale_aircraft, mode_labels)
from aselib.aircraft.hale.loads import (FlightCondition, aircraft_loads, load_channels, place_channels, strip_kinematics,
                                       strip_loads)

__all__ = ["HaleDataError", "load_aircraft_data", "HaleData", "HaleAircraft", "make_hale_aircraft",
           "longitudinal_mass_matrix", "force_jacobians", "ForceJacobians",
           "InertiaIntegrals", "HaleTrim", "HaleModel", "build_hale_model", "build_hale_variants", "trim_aircraft",
           "vortex_lattice_influence", "free_free_model", "in_vacuo_frequencies", "mode_labels", "VARIANTS",
           "OUTPUTS", "INPUTS", "DEFAULT_DATA_FILE"]

VARIANTS = ("unified", "deformed_elastic", "rigid_deformed")
AERO_MODELS = ("jones", "quasi_steady")
INPUTS = ("elevator", "aileron", "gust")
OUTPUTS = ("load_factor", "pitch", "altitude", "pitch_rate", "airspeed", "angle_of_attack",
           "root_bending_moment", "root_stress", "tip_deflection")
ELASTIC_OUTPUTS = ("root_bending_moment", "root_stress", "tip_deflection")


# ---------------------------------------------------------------------------------------------------------------
# Trim
# ---------------------------------------------------------------------------------------------------------------
@dataclass
class HaleTrim:
    """Straight and level trim (slide 73).

    Attributes
    ----------
    speed : float
        True airspeed, m/s.
    altitude : float
        Altitude, m.
    density : float
        Air density there, kg/m^3.
    alpha : float
        Body angle of attack, rad (theta = alpha in level flight).
    elevator : float
        Elevator deflection, rad, trailing edge down positive.
    thrust : float
        Thrust, N.
    xi : numpy.ndarray, shape (n_modes,)
        Static modal deflection xi0.
    CL : float
        Aircraft lift coefficient (wing and tail, on the wing area).
    CL_wing : float
        Wing lift coefficient.
    residual : numpy.ndarray
        [X, Z, M, f_e] force balance at the solution (N, N m), nearly zero.
    tip_deflection : float
        Static tip deflection, m, up positive.
    root_bending_moment : float
        Right-wing root bending moment, N m, tip-up positive.
    root_stress : float
        Bending stress at the outer fibre of the root tube, Pa.
    wing_lift_distribution : numpy.ndarray
        Lift per unit span at each wing strip, N/m.
    strip_y : numpy.ndarray
        Spanwise coordinate of each strip centre, m.
    u : float
        Body-axis speed component V cos(alpha), m/s (property).
    w : float
        Body-axis speed component V sin(alpha), m/s (property).
    """

    speed: float
    altitude: float
    density: float
    alpha: float                  # body angle of attack (rad); theta = alpha in level flight
    elevator: float               # rad, trailing edge down positive
    thrust: float                 # N
    xi: np.ndarray                # static modal deflection
    CL: float
    CL_wing: float
    residual: np.ndarray          # [X, Z, M, f_e] force balance at the solution
    tip_deflection: float         # m, up positive
    root_bending_moment: float    # N m, right wing, tip-up positive
    root_stress: float            # Pa, bending stress at the outer fibre of the root tube
    wing_lift_distribution: np.ndarray   # lift per unit span at each strip (N/m)
    strip_y: np.ndarray

    @property
    def u(self) -> float:
        return self.speed * math.cos(self.alpha)

    @property
    def w(self) -> float:
        return self.speed * math.sin(self.alpha)


def _check_condition(ac, speed, altitude):
    d = ac.data
    if not (isinstance(speed, (int, float, np.floating)) and math.isfinite(speed)):
        raise ValueError(f"speed must be a finite number, got {speed!r}")
    lo, hi = d["flight.speed_min"], d["flight.speed_max"]
    if not (lo <= speed <= hi):
        raise ValueError(f"speed {speed} m/s is outside the model's range [{lo:g}, {hi:g}] m/s")
    lo, hi = d["flight.altitude_min"], d["flight.altitude_max"]
    if not (isinstance(altitude, (int, float, np.floating)) and lo <= altitude <= hi):
        raise ValueError(f"altitude {altitude!r} m is outside the model's range [{lo:g}, {hi:g}] m")
    return FlightCondition(float(speed), float(altitude), isa(float(altitude)).density)


def trim_aircraft(ac: HaleAircraft, speed: float, altitude: float, *, tol: float = 1e-10) -> HaleTrim:
    """Solve straight and level flight: alpha, elevator, thrust and the static deflection xi0 (slide 73).

    Parameters
    ----------
    ac : aselib.aircraft.hale.structure.HaleAircraft
        The aircraft.
    speed : float
        True airspeed, m/s, within the data file's range.
    altitude : float
        Altitude, m, within the data file's range.
    tol : float, optional
        Tolerance of the root finder. Default 1e-10.

    Returns
    -------
    HaleTrim
        The trim and its loads.

    Raises
    ------
    ValueError
        For a speed or altitude outside the model's range, or a speed below the stall speed (C_L needed above the
        airfoil's maximum).
    RuntimeError
        If the root finder does not converge to a residual of 1e-8 (of the weight).
    """
    cond = _check_condition(ac, speed, altitude)
    n = ac.n_modes
    integ = ac.inertia_integrals()
    W = ac.mass * G0
    qS = 0.5 * cond.density * speed**2 * ac.data["geometry.wing_area"]
    cl_max = ac.data["airfoil.max_lift_coefficient"]
    if W / qS > cl_max:
        raise ValueError(f"speed {speed} m/s at {altitude} m needs C_L = {W / qS:.2f} > the maximum lift "
                         f"coefficient {cl_max}: below the stall speed")

    def residual(p):
        alpha, de, thrust = p[:3]
        xi = p[3:]
        z = np.r_[speed * math.cos(alpha), speed * math.sin(alpha), 0.0, alpha, xi, np.zeros(n), de, 0.0, 0.0,
                  0.0, thrust]
        rest, wing, tail, _ = load_channels(ac, cond, z, integ, True)
        total = rest + place_channels(wing, tail, n)
        return total / np.r_[W, W, W * ac.mean_chord, np.full(n, W)]

    cla = 5.0
    alpha_guess = W / qS / cla - ac.data["geometry.wing_incidence"] + ac.data["airfoil.zero_lift_angle"]
    p0 = np.r_[alpha_guess, 0.0, W / 30.0, np.zeros(n)]
    sol = optimize.root(residual, p0, method="hybr", tol=tol)
    res = residual(sol.x)
    if not sol.success or np.max(np.abs(res)) > 1e-8:
        raise RuntimeError(f"trim did not converge at {speed} m/s, {altitude} m: {sol.message} "
                           f"(residual {np.max(np.abs(res)):.2e})")
    alpha, de, thrust = sol.x[:3]
    xi = sol.x[3:]
    z = np.r_[speed * math.cos(alpha), speed * math.sin(alpha), 0.0, alpha, xi, np.zeros(n), de, 0.0, 0.0, 0.0,
              thrust]
    rest, wing, tail, L = load_channels(ac, cond, z, integ, True)
    total = rest + place_channels(wing, tail, n)
    lift = -L["strip_force"][:, 2] / ac.wing.width
    mbend = float(ac.root_moment_modal @ xi)
    return HaleTrim(speed, altitude, cond.density, alpha, de, thrust, xi, L["CL"], L["CLw"], total,
                float(-ac.tip_z_modal @ xi), mbend, mbend / ac.root_section_modulus, lift,
                0.5 * (ac.wing.y_edges[:-1] + ac.wing.y_edges[1:]))


# ---------------------------------------------------------------------------------------------------------------
# Linear model
# ---------------------------------------------------------------------------------------------------------------
@dataclass
class HaleModel:
    """The linear aircraft model about trim, with everything needed to use it.

    `sys` is a python-control StateSpace with named states, inputs (elevator, aileron, gust) and outputs.

    Attributes
    ----------
    sys : control.StateSpace
        The linear model, named states, inputs and outputs.
    trim : HaleTrim
        The trim it is linearised about.
    aircraft : aselib.aircraft.hale.structure.HaleAircraft
        The aircraft.
    variant : str
        ``"unified"``, ``"deformed_elastic"`` or ``"rigid_deformed"`` (slide 38).
    aero : str
        ``"jones"`` (Wagner lag states) or ``"quasi_steady"``.
    integrals : aselib.aircraft.hale.structure.InertiaIntegrals
        Inertia integrals at the trim deflection.
    mass_matrix : numpy.ndarray
        The longitudinal mass matrix used ([u, w, q, eta]).
    metadata : dict
        Build details (e.g. ``gust_delay_poles``).
    state_names, input_names, output_names : list of str
        The labels of the StateSpace (properties).
    """

    sys: ct.StateSpace
    trim: HaleTrim
    aircraft: HaleAircraft
    variant: str
    aero: str
    integrals: InertiaIntegrals
    mass_matrix: np.ndarray       # the longitudinal mass matrix used ([u, w, q, eta])
    metadata: dict = field(default_factory=dict)

    @property
    def state_names(self) -> list[str]:
        return list(self.sys.state_labels)

    @property
    def input_names(self) -> list[str]:
        return list(self.sys.input_labels)

    @property
    def output_names(self) -> list[str]:
        return list(self.sys.output_labels)

    def output_index(self, name: str) -> int:
        """Index of an output of :attr:`sys` by name.

        Parameters
        ----------
        name : str
            The output's name.

        Returns
        -------
        int
            Its row in C and D.

        Raises
        ------
        KeyError
            For an unknown output (the message lists them).
        """
        if name not in self.output_names:
            raise KeyError(f"unknown output {name!r} of the {self.variant} model; outputs are {self.output_names}")
        return self.output_names.index(name)

    def input_index(self, name: str) -> int:
        """Index of an input of :attr:`sys` by name.

        Parameters
        ----------
        name : str
            The input's name.

        Returns
        -------
        int
            Its column in B and D.

        Raises
        ------
        KeyError
            For an unknown input (the message lists them).
        """
        if name not in self.input_names:
            raise KeyError(f"unknown input {name!r}; inputs are {self.input_names}")
        return self.input_names.index(name)

    def select(self, outputs=None, inputs=None) -> ct.StateSpace:
        """The StateSpace restricted to some outputs and inputs (names), all states kept.

        Parameters
        ----------
        outputs : list of str, optional
            Output names; default all.
        inputs : list of str, optional
            Input names; default all.

        Returns
        -------
        control.StateSpace
            The restricted model, in the order given.
        """
        outputs = self.output_names if outputs is None else list(outputs)
        inputs = self.input_names if inputs is None else list(inputs)
        oi = [self.output_index(o) for o in outputs]
        ii = [self.input_index(i) for i in inputs]
        s = self.sys
        return ct.ss(s.A, s.B[:, ii], s.C[oi, :], s.D[np.ix_(oi, ii)], states=self.state_names, inputs=inputs,
                     outputs=outputs)

    def frequency_response(self, output: str, input: str, omega) -> np.ndarray:
        """Complex frequency response of one channel at angular frequencies omega (rad/s).

        Parameters
        ----------
        output : str
            Output name.
        input : str
            Input name.
        omega : array_like
            Angular frequencies, rad/s.

        Returns
        -------
        numpy.ndarray of complex
            The response at each frequency.
        """
        s = self.select([output], [input])
        return np.asarray(s(1j * np.asarray(omega, float))).reshape(-1)

    def flight_modes(self, threshold: float = 0.5) -> np.ndarray:
        """Oscillatory eigenvalues of A whose eigenvectors carry mostly rigid-body kinetic energy: the short period
        and the phugoid (the gust-delay poles excluded).

        Kinetic-energy shares of an eigenvector: m (u^2 + w^2) + J_yy q^2 for the rigid body, sum eta_k^2 for the
        mass-normalised modes; aerodynamic lag and gust-delay states are not counted. Sorted by |lambda|
        (descending), each conjugate pair with its positive-imaginary member first (an explicit order: LAPACK's
        order of a pair differs between machines).

        Parameters
        ----------
        threshold : float, optional
            Smallest rigid-body share of the kinetic energy. Default 0.5.

        Returns
        -------
        numpy.ndarray of complex
            The eigenvalues, in that order.
        """
        values, vectors = np.linalg.eig(self.sys.A)
        names = self.state_names
        m, Jyy = self.integrals.m, self.integrals.J[1, 1]
        rigid = m * (abs(vectors[names.index("u")]) ** 2 + abs(vectors[names.index("w")]) ** 2) \
            + Jyy * abs(vectors[names.index("q")]) ** 2
        elastic = sum(abs(vectors[names.index(k)]) ** 2 for k in names if k.startswith("eta_"))
        share = rigid / np.maximum(rigid + elastic, 1e-300)
        delay = self.metadata.get("gust_delay_poles", np.zeros(0))
        not_delay = np.array([np.all(np.abs(v - delay) > 1e-6 * max(abs(v), 1.0)) for v in values], bool)
        chosen = values[(share > threshold) & (np.abs(values.imag) > 1e-2 * np.abs(values)) & not_delay]
        return chosen[np.lexsort((-chosen.imag, -np.round(np.abs(chosen), 9)))]


    def modal_summary(self) -> list[dict]:
        """The oscillatory eigenvalues (upper half plane) with frequency (Hz), damping ratio and kind ("flight" for
        rigid-body dominated, "elastic" otherwise; lag and gust-delay poles excluded), sorted by frequency.

        Returns
        -------
        list of dict
            Per mode: ``eigenvalue``, ``frequency_hz``, ``damping``, ``kind``, ``rigid_energy_share``.
        """
        values, vectors = np.linalg.eig(self.sys.A)
        names = self.state_names
        m, Jyy = self.integrals.m, self.integrals.J[1, 1]
        rigid = m * (abs(vectors[names.index("u")]) ** 2 + abs(vectors[names.index("w")]) ** 2) \
            + Jyy * abs(vectors[names.index("q")]) ** 2
        elastic = sum((abs(vectors[names.index(k)]) ** 2 for k in names if k.startswith("eta_")),
                      np.zeros(len(values)))
        delay = self.metadata.get("gust_delay_poles", np.zeros(0))
        rows = []
        for k, lam in enumerate(values):
            if lam.imag <= 1e-2 * abs(lam) or np.any(np.abs(lam - delay) < 1e-6 * max(abs(lam), 1.0)):
                continue
            share = rigid[k] / max(rigid[k] + elastic[k], 1e-300)
            if share <= 0.5 and elastic[k] == 0:
                continue
            rows.append({"eigenvalue": lam, "frequency_hz": abs(lam) / (2 * np.pi), "damping": -lam.real / abs(lam),
                         "kind": "flight" if share > 0.5 else "elastic", "rigid_energy_share": share})
        return sorted(rows, key=lambda r: r["frequency_hz"])


def _jacobian(fun, z0, steps):
    cols = []
    for k, h in enumerate(steps):
        zp, zm = z0.copy(), z0.copy()
        zp[k] += h
        zm[k] -= h
        fp, fm = fun(zp), fun(zm)
        cols.append([(a - b) / (2 * h) for a, b in zip(fp, fm)])
    return [np.column_stack([c[i] for c in cols]) for i in range(len(cols[0]))]


def build_hale_model(speed: float = 80.0, altitude: float | None = None, n_modes: int = 6,
                     variant: str = "unified", *, aero: str = "jones", gust_delay: bool = True,
                     aircraft: HaleAircraft | None = None, data: HaleData | None = None,
                     stiffness_scale: float = 1.0, fd_scale: float = 1.0, **unknown) -> HaleModel:
    """The linear longitudinal model of the flexible HALE aircraft about straight and level trim.

    speed (m/s) and altitude (m, default: the data file's cruise altitude) within the data file's ranges;
    n_modes symmetric clamped wing modes; variant one of "unified", "deformed_elastic", "rigid_deformed"
    (slide 38); aero "jones" (Wagner lag states) or "quasi_steady"; gust_delay: a second-order Pade delay of the
    gust from the wing to the tail. Pass a prebuilt `aircraft` (make_hale_aircraft) to reuse the structure and
    modes across speeds.

    Parameters
    ----------
    speed : float, optional
        True airspeed, m/s. Default 80.
    altitude : float, optional
        Altitude, m; default the data file's cruise altitude.
    n_modes : int, optional
        Symmetric clamped wing modes. Default 6.
    variant : str, optional
        ``"unified"`` (default), ``"deformed_elastic"`` or ``"rigid_deformed"``.
    aero : str, optional
        ``"jones"`` (default) or ``"quasi_steady"``.
    gust_delay : bool, optional
        Delay the gust from wing to tail (second-order Pade). Default True.
    aircraft : aselib.aircraft.hale.structure.HaleAircraft, optional
        A prebuilt aircraft with `n_modes` modes.
    data : aselib.aircraft.hale.data.HaleData, optional
        Aircraft data to build from (not with `aircraft`).
    stiffness_scale : float, optional
        Factor on E and G after sizing (not with `aircraft`). Default 1.
    fd_scale : float, optional
        Factor on the finite-difference steps of the force Jacobians (to check their convergence). Default 1.
    **unknown
        Refused: any other keyword is a TypeError.

    Returns
    -------
    HaleModel
        The linear model about trim.

    Raises
    ------
    TypeError
        On an unknown keyword argument.
    ValueError
        For an unknown variant or aero model, `aircraft` given with `data` or `stiffness_scale`, or an aircraft whose
        number of modes differs from `n_modes` (and, from the trim, a flight condition out of range).
    """
    if unknown:
        raise TypeError(f"build_hale_model got unknown keyword arguments {sorted(unknown)}")
    if variant not in VARIANTS:
        raise ValueError(f"variant must be one of {VARIANTS}, got {variant!r}")
    if aero not in AERO_MODELS:
        raise ValueError(f"aero must be one of {AERO_MODELS}, got {aero!r}")
    if aircraft is None:
        aircraft = make_hale_aircraft(data, n_modes=n_modes, stiffness_scale=stiffness_scale)
    elif data is not None or stiffness_scale != 1.0:
        raise ValueError("give either a prebuilt `aircraft` or `data`/`stiffness_scale` to build one, not both")
    elif aircraft.n_modes != n_modes:
        raise ValueError(f"the aircraft given has {aircraft.n_modes} modes, n_modes is {n_modes}")
    ac = aircraft
    altitude = ac.data["flight.altitude"] if altitude is None else altitude
    trim = trim_aircraft(ac, speed, altitude)
    integ = ac.inertia_integrals(trim.xi)
    Ml = longitudinal_mass_matrix(integ, ac.n_modes, variant)
    jac = force_jacobians(ac, trim, integ, variant, fd_scale)
    return _assemble_model(ac, trim, integ, Ml, jac, variant, aero, gust_delay)


def longitudinal_mass_matrix(integ: InertiaIntegrals, n_modes: int, variant: str = "unified") -> np.ndarray:
    """The mass matrix of the longitudinal generalised velocities [u, w, q, eta] (slide 37, rows and columns of
    the symmetric motion).

    Parameters
    ----------
    integ : InertiaIntegrals
        The inertia integrals at the trimmed deformation.
    n_modes : int
        Elastic modes in the model.
    variant : str
        ``unified`` keeps the rigid-elastic inertial coupling, ``deformed_elastic`` drops it, ``rigid_deformed``
        keeps the rigid block only (slide 38).

    Returns
    -------
    numpy.ndarray
        (3 + n_modes) x (3 + n_modes), or 3 x 3 for the rigid variant.
    """
    Mfull = integ.mass_matrix()
    keep = [0, 2, 4] + list(range(6, 6 + n_modes))
    Ml = Mfull[np.ix_(keep, keep)]
    if variant != "unified":
        Ml[:3, 3:] = 0.0
        Ml[3:, :3] = 0.0
    if variant == "rigid_deformed":
        Ml = Ml[:3, :3]
    return Ml


@dataclass(frozen=True)
class ForceJacobians:
    """Jacobians of the generalised forces about trim, by channel (finite differences of :func:`load_channels`).

    Attributes
    ----------
    rest : numpy.ndarray
        Gravity, thrust and the non-aerodynamic part [X, Z, M, f_e] against z = [u, w, q, theta, xi, eta, de, da,
        wg_wing, wg_tail].
    wing, tail : numpy.ndarray
        The circulatory aerodynamic channels of the wing [Z, M, f_e] and of the tail [Z, M] (they pass through
        the lag states).
    n_elastic : int
        Elastic modes kept (0 for the rigid variant, whose columns are reduced accordingly).
    """

    rest: np.ndarray
    wing: np.ndarray
    tail: np.ndarray
    n_elastic: int


def force_jacobians(ac: HaleAircraft, trim: HaleTrim, integ: InertiaIntegrals, variant: str = "unified",
                    fd_scale: float = 1.0) -> ForceJacobians:
    """Finite-difference Jacobians of the generalised forces about trim (thrust held at its trim value).

    Parameters
    ----------
    ac : HaleAircraft
        The aircraft.
    trim : HaleTrim
        Straight and level trim.
    integ : InertiaIntegrals
        Inertia integrals at the trimmed deformation.
    variant : str
        As in :func:`build_hale_model`.
    fd_scale : float
        Multiplies every finite-difference step (a convergence check).

    Returns
    -------
    ForceJacobians
    """
    n = ac.n_modes
    cond = FlightCondition(trim.speed, trim.altitude, trim.density)
    frozen = (trim.xi, G0 * np.array([-math.sin(trim.alpha), 0.0, math.cos(trim.alpha)]))
    z0 = np.r_[trim.u, trim.w, 0.0, trim.alpha, trim.xi, np.zeros(n), trim.elevator, 0.0, 0.0, 0.0, trim.thrust]
    xi_scale = np.maximum(np.abs(trim.xi), 1.0) * 1e-4
    steps = fd_scale * np.r_[1e-3, 1e-3, 1e-4, 1e-5, xi_scale, xi_scale, 1e-5, 1e-5, 1e-3, 1e-3]
    nz = len(steps)
    coupled = variant == "unified"
    Jr, Jw, Jt = _jacobian(lambda z: load_channels(ac, cond, z, integ, coupled, frozen)[:3], z0,
                           np.r_[steps, 0.0][:nz])
    if variant == "rigid_deformed":
        cols = [0, 1, 2, 3, 4 + 2 * n, 5 + 2 * n, 6 + 2 * n, 7 + 2 * n]
        return ForceJacobians(Jr[np.ix_([0, 1, 2], cols)], Jw[np.ix_([0, 1], cols)], Jt[:, cols], 0)
    return ForceJacobians(Jr, Jw, Jt, n)


def _assemble_model(ac: HaleAircraft, trim: HaleTrim, integ, Ml, jac: ForceJacobians, variant: str, aero: str,
                    gust_delay: bool) -> HaleModel:
    """State layout, aerodynamic lag and gust-delay states, the state equations and the outputs."""
    n = ac.n_modes
    elastic = variant != "rigid_deformed"
    Jr, Jw, Jt, n_el = jac.rest, jac.wing, jac.tail, jac.n_elastic
    n_gen = 3 + n_el                                   # generalised velocities [u, w, q, eta]

    # state layout
    names = ["u", "w", "q", "theta", "h"] + [f"xi_{k + 1}" for k in range(n_el)] + \
            [f"eta_{k + 1}" for k in range(n_el)]
    n_core = len(names)
    wing_ch = ["Z", "M"] + [f"f{k + 1}" for k in range(n_el)]
    tail_ch = ["Z", "M"]
    lag = jones_lag_states()
    lag_names = []
    if aero == "jones":
        lag_names += [f"lag_wing_{c}_{i + 1}" for c in wing_ch for i in range(lag.n_states)]
        lag_names += [f"lag_tail_{c}_{i + 1}" for c in tail_ch for i in range(lag.n_states)]
    delay_names = []
    if gust_delay:
        tau = (ac.wing.x_quarter.mean() - ac.tail.x_quarter.mean()) / trim.speed
        num, den = ct.pade(tau, 2)
        pade = ct.ss(ct.tf(num, den))
        delay_names = [f"gust_delay_{i + 1}" for i in range(pade.nstates)]
    nx = n_core + len(lag_names) + len(delay_names)
    nu = 3

    # map from (x, u) to z-columns used: [u, w, q, theta, xi, eta, de, da, wg_w, wg_t]
    nzc = Jr.shape[1]
    Zx = np.zeros((nzc, nx))
    Zu = np.zeros((nzc, nu))
    for k in range(4):
        Zx[k, k] = 1.0
    for k in range(n_el):
        Zx[4 + k, 5 + k] = 1.0
        Zx[4 + n_el + k, 5 + n_el + k] = 1.0
    c0 = 4 + 2 * n_el
    Zu[c0, 0] = 1.0
    Zu[c0 + 1, 1] = 1.0
    Zu[c0 + 2, 2] = 1.0
    if gust_delay:
        i0 = n_core + len(lag_names)
        Zx[c0 + 3, i0:i0 + pade.nstates] = np.asarray(pade.C).ravel()
        Zu[c0 + 3, 2] = float(np.asarray(pade.D).ravel()[0])
    else:
        Zu[c0 + 3, 2] = 1.0

    A = np.zeros((nx, nx))
    B = np.zeros((nx, nu))
    # generalised force: F = Jr z + P_w y_w + P_t y_t
    Fx = Jr @ Zx
    Fu = Jr @ Zu
    Pw = np.zeros((n_gen, len(wing_ch)))
    Pw[1:, :] = np.eye(len(wing_ch))
    Pt = np.zeros((n_gen, 2))
    Pt[1, 0] = Pt[2, 1] = 1.0
    for J, P, prefix, semichord in ((Jw, Pw, "lag_wing", ac.wing.semichord), (Jt, Pt, "lag_tail",
                                                                               ac.tail.semichord)):
        yx, yu = J @ Zx, J @ Zu
        if aero == "jones":
            a_l, b_l, c_l, d_l = lag.state_space(trim.speed, semichord)
            nch = J.shape[0]
            first = n_core + lag_names.index(f"{prefix}_Z_1")
            sl = slice(first, first + nch * lag.n_states)
            A[sl, sl] += np.kron(np.eye(nch), a_l)
            A[sl, :] += np.kron(np.eye(nch), b_l) @ yx
            B[sl, :] += np.kron(np.eye(nch), b_l) @ yu
            Cz = np.kron(np.eye(nch), c_l)
            Fx = Fx + P @ (float(d_l[0, 0]) * yx)
            Fx[:, sl] += P @ Cz
            Fu = Fu + P @ (float(d_l[0, 0]) * yu)
        else:
            Fx = Fx + P @ yx
            Fu = Fu + P @ yu
    Minv = np.linalg.inv(Ml)
    gen_rows = [0, 1, 2] + list(range(5 + n_el, 5 + 2 * n_el))    # u, w, q, eta
    A[gen_rows, :] += Minv @ Fx
    B[gen_rows, :] += Minv @ Fu
    A[3, 2] = 1.0                                                   # theta' = q
    th0 = trim.alpha
    A[4, 0] = math.sin(th0)                                         # h' = u sin th - w cos th
    A[4, 1] = -math.cos(th0)
    A[4, 3] = trim.u * math.cos(th0) + trim.w * math.sin(th0)
    for k in range(n_el):
        A[5 + k, 5 + n_el + k] = 1.0                                # xi' = eta
    if gust_delay:
        i0 = n_core + len(lag_names)
        sl = slice(i0, i0 + pade.nstates)
        A[sl, sl] = pade.A
        B[sl, 2:3] = pade.B

    # outputs
    out_names = [o for o in OUTPUTS if elastic or o not in ELASTIC_OUTPUTS]
    C = np.zeros((len(out_names), nx))
    D = np.zeros((len(out_names), nu))
    row = {o: i for i, o in enumerate(out_names)}
    V = trim.speed
    C[row["load_factor"]] = (-A[1] + trim.u * np.eye(nx)[2] - G0 * math.sin(th0) * np.eye(nx)[3]) / G0
    D[row["load_factor"]] = -B[1] / G0
    C[row["pitch"], 3] = 1.0
    C[row["altitude"], 4] = 1.0
    C[row["pitch_rate"], 2] = 1.0
    C[row["airspeed"], 0] = trim.u / V
    C[row["airspeed"], 1] = trim.w / V
    C[row["angle_of_attack"], 0] = -trim.w / V**2
    C[row["angle_of_attack"], 1] = trim.u / V**2
    if elastic:
        C[row["root_bending_moment"], 5:5 + n] = ac.root_moment_modal
        C[row["root_stress"], 5:5 + n] = ac.root_moment_modal / ac.root_section_modulus
        C[row["tip_deflection"], 5:5 + n] = -ac.tip_z_modal
    sys = ct.ss(A, B, C, D, states=names + lag_names + delay_names, inputs=list(INPUTS), outputs=out_names,
                name=f"hale_{variant}")
    meta = {"gust_delay_poles": np.linalg.eigvals(pade.A) if gust_delay else np.zeros(0),
            # the tail's gust = C x_delay + D w_g (the delay's output row, for the nonlinear plant)
            "gust_delay_output": (np.asarray(pade.C, float).ravel(), float(np.asarray(pade.D).ravel()[0]))
            if gust_delay else None, "speed": trim.speed,
            "altitude": trim.altitude, "n_modes": n_el, "variant": variant, "aero": aero,
            "gust_delay": gust_delay, "units": {"load_factor": "g (increment)", "pitch": "rad", "altitude": "m",
                                                "pitch_rate": "rad/s", "airspeed": "m/s", "angle_of_attack": "rad",
                                                "root_bending_moment": "N m", "root_stress": "Pa",
                                                "tip_deflection": "m", "elevator": "rad", "aileron": "rad",
                                                "gust": "m/s"}}
    return HaleModel(sys, trim, ac, variant, aero, integ, Ml, meta)


class HaleModelBuilds:
    """:func:`build_hale_model` memoised per speed, for one aircraft and fixed build options.

    A speed sweep that revisits speeds (a stability grid, then the response cases at some of its speeds) builds
    each distinct speed once. The builds cannot share state: the aircraft is copied once when the builder is made
    (a later change to the caller's aircraft does not reach the builds), and each call returns an independent deep
    copy of the memoised model (its own `aircraft`, arrays and StateSpace), so changing one returned model changes
    no other and not the memo. Each call's model equals what :func:`build_hale_model` builds at that speed on the
    aircraft as it was when the builder was made.

    Parameters
    ----------
    aircraft : aselib.aircraft.hale.structure.HaleAircraft
        The aircraft (make_hale_aircraft); its number of modes is the models'.
    altitude : float, optional
        Altitude, m; default the data file's cruise altitude.
    variant : str, optional
        ``"unified"`` (default), ``"deformed_elastic"`` or ``"rigid_deformed"``.
    aero : str, optional
        ``"jones"`` (default) or ``"quasi_steady"``.
    gust_delay : bool, optional
        Delay the gust from wing to tail. Default True.
    fd_scale : float, optional
        Factor on the finite-difference steps of the force Jacobians. Default 1.

    Attributes
    ----------
    builds : int
        How many models have been built (distinct speeds asked for so far).

    Raises
    ------
    TypeError
        If `aircraft` is not a HaleAircraft.
    ValueError
        For an unknown variant or aero model.
    """

    def __init__(self, aircraft: HaleAircraft, altitude: float | None = None, variant: str = "unified", *,
                 aero: str = "jones", gust_delay: bool = True, fd_scale: float = 1.0):
        if not isinstance(aircraft, HaleAircraft):
            raise TypeError(f"HaleModelBuilds needs a HaleAircraft, got {type(aircraft).__name__}")
        if variant not in VARIANTS:
            raise ValueError(f"variant must be one of {VARIANTS}, got {variant!r}")
        if aero not in AERO_MODELS:
            raise ValueError(f"aero must be one of {AERO_MODELS}, got {aero!r}")
        self._aircraft = copy.deepcopy(aircraft)
        self._options = dict(altitude=altitude, n_modes=self._aircraft.n_modes, variant=variant, aero=aero,
                             gust_delay=gust_delay, fd_scale=fd_scale)
        self._models: dict[float, HaleModel] = {}
        self.builds = 0

    def __call__(self, speed: float) -> HaleModel:
        """The model at `speed`, built on first request, a fresh copy every time.

        Parameters
        ----------
        speed : float
            True airspeed, m/s.

        Returns
        -------
        HaleModel
            An independent copy of the memoised model at `speed`.
        """
        key = float(speed)
        if key not in self._models:
            self._models[key] = build_hale_model(key, aircraft=self._aircraft, **self._options)
            self.builds += 1
        return copy.deepcopy(self._models[key])


def build_hale_variants(speed: float = 80.0, altitude: float | None = None, n_modes: int = 6, *,
                        aircraft: HaleAircraft | None = None, **kwargs) -> dict[str, HaleModel]:
    """The three models of slide 38 at one flight condition, sharing one aircraft build.

    Parameters
    ----------
    speed : float, optional
        True airspeed, m/s. Default 80.
    altitude : float, optional
        Altitude, m; default the cruise altitude.
    n_modes : int, optional
        Symmetric clamped wing modes. Default 6.
    aircraft : aselib.aircraft.hale.structure.HaleAircraft, optional
        A prebuilt aircraft; built from ``data`` and ``stiffness_scale`` in `kwargs` otherwise.
    **kwargs
        Passed to :func:`build_hale_model` (``aero``, ``gust_delay``, ``fd_scale``; ``data`` and
        ``stiffness_scale`` are used to build the aircraft).

    Returns
    -------
    dict of str to HaleModel
        Variant name -> model.
    """
    aircraft = make_hale_aircraft(kwargs.pop("data", None), n_modes=n_modes,
                                  stiffness_scale=kwargs.pop("stiffness_scale", 1.0)) if aircraft is None \
        else aircraft
    return {v: build_hale_model(speed, altitude, n_modes, v, aircraft=aircraft, **kwargs) for v in VARIANTS}
