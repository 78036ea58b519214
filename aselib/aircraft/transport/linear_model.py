"""Small-perturbation linear model of a rigid aircraft from nondimensional stability derivatives.

The model is the one of talk slide 81: state x = [u w q theta v p r phi] (u, w, v in m/s, angles in rad, rates in
rad/s), input [de df da dr] (elevator, throttle, aileron, rudder; surfaces in rad, throttle `df` as the change of
thrust in units of the trim thrust, see :data:`INPUTS`). Longitudinal and lateral equations are Etkin & Reid,
*Dynamics of Flight*, 3rd ed., eqs. (4.9,18)-(4.9,19) in stability axes, written as E x' = F x + G u so that the
w-dot and product-of-inertia couplings are solved exactly (A = E^-1 F, B = E^-1 G). Dimensional derivatives follow
the forms of slide 80 (e.g. Y_v = 1/2 rho u0 S Cy_beta, L_p = 1/4 rho u0 b^2 S Cl_p) and Roskam Part I, ch. 5 for
the longitudinal speed derivatives.

The damaged family of slides 80-81 is A - mu dA, B - mu dB with mu in [0, 1]: every coefficient C becomes
C - mu dC_max, and since the model is linear in the lateral coefficients, dA and dB are the exact differences
between the healthy model and the model at mu = 1 (:func:`damaged_family`).

Imperial data are converted to SI when loaded (:func:`load_aircraft`); nothing downstream sees feet or slugs.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from aselib.datafile import FT, LBF, SLUG, DataFileError, parse_parameters, read_yaml  # noqa: F401 (FT is used by notebook 06)

STATES = ("u", "w", "q", "theta", "v", "p", "r", "phi")
STATE_UNITS = ("m/s", "m/s", "rad/s", "rad", "m/s", "rad/s", "rad/s", "rad")
INPUTS = ("de", "df", "da", "dr")
#: meaning of each input: df is the throttle (slide 81 names it only 'df'; slide 84 gives no df derivative; the
#: assumption is recorded in data/06_b747_tail_loss_aircraft.yaml)
INPUT_MEANING = {"de": "elevator [rad]", "df": "throttle, thrust change / trim thrust [-]",
                 "da": "aileron [rad]", "dr": "rudder [rad]"}
G0 = 9.80665            # m/s^2, standard gravity (weight -> mass)

LONGITUDINAL_COEFFICIENTS = ("CL", "CD", "CTx", "CTxu", "Cmu", "Cm_alpha", "Cm_alphadot", "Cmq", "CLu", "CL_alpha",
                             "CL_alphadot", "CLq", "CD_alpha", "CDu", "CL_de", "CD_de", "Cm_de")
LATERAL_COEFFICIENTS = ("Cy_beta", "Cy_p", "Cy_r", "Cy_da", "Cy_dr", "Cl_beta", "Cl_p", "Cl_r", "Cl_da", "Cl_dr",
                        "Cn_beta", "Cn_p", "Cn_r", "Cn_da", "Cn_dr")
#: conversion of the imperial field names of the data file to SI: field -> (SI name, factor)
# Data-file field names (which carry the unit printed in the source) -> the SI names of DerivativeData; the values
# themselves are converted by their `unit` in aselib.datafile.
_FIELD_NAMES = {
    "altitude_ft": "altitude", "density_slug_ft3": "rho", "speed_ft_s": "u0",
    "thrust_per_engine_lb": "thrust_per_engine", "wing_area_ft2": "S", "span_ft": "b", "chord_ft": "c",
    "weight_lb": "weight", "Ixx_slug_ft2": "Ixx", "Iyy_slug_ft2": "Iyy", "Izz_slug_ft2": "Izz",
    "Ixz_slug_ft2": "Ixz",
}


class DerivativeDataError(ValueError):
    """Aircraft data are missing, non-finite or malformed; the message names the field."""


@dataclass(frozen=True)
class DerivativeData:
    """One aircraft at one flight condition, SI units, derivatives per radian (stability axes).

    `coefficients` holds the nondimensional derivatives named in :data:`LONGITUDINAL_COEFFICIENTS` and
    :data:`LATERAL_COEFFICIENTS`; `damage` the increments dC_max at mu = 1 keyed by the coefficient name with a
    leading 'd' (e.g. 'dCn_beta'); `thrust` is the total trim thrust [N] that scales the throttle input.

    Attributes
    ----------
    name : str
        Aircraft name (for messages).
    rho : float
        Air density at the flight condition, kg/m^3.
    u0 : float
        Trim airspeed, m/s.
    S : float
        Wing reference area, m^2.
    b : float
        Wing span, m.
    c : float
        Mean aerodynamic chord, m.
    mass : float
        Mass, kg (weight / g0).
    Ixx, Iyy, Izz : float
        Moments of inertia in stability axes, kg m^2.
    Ixz : float
        Product of inertia in stability axes, kg m^2 (Ixx Izz - Ixz^2 > 0).
    thrust : float
        Total trim thrust, N (scales the throttle input).
    coefficients : dict of str to float
        Nondimensional derivatives, per rad (slide 84's table for the B747).
    damage : dict of str to float
        Increments dC_max at mu = 1, keyed ``"d" + coefficient`` (slide 84).
    theta0 : float
        Trim pitch attitude, rad (0 in stability axes at level flight).
    x_df_per_thrust : float
        X_df as a multiple of the trim thrust (1: the throttle input is the thrust change over the trim thrust).
    dynamic_pressure : float
        1/2 rho u0^2, Pa (property).

    Raises
    ------
    DerivativeDataError
        If a field is not a finite number, a size or inertia is not positive, Ixx Izz - Ixz^2 <= 0, a coefficient
        is missing or a damage increment names no coefficient.
    """

    name: str
    rho: float
    u0: float
    S: float
    b: float
    c: float
    mass: float
    Ixx: float
    Iyy: float
    Izz: float
    Ixz: float
    thrust: float
    coefficients: dict
    damage: dict = field(default_factory=dict)
    theta0: float = 0.0
    x_df_per_thrust: float = 1.0

    def __post_init__(self):
        for key in ("rho", "u0", "S", "b", "c", "mass", "Ixx", "Iyy", "Izz", "Ixz", "thrust", "theta0",
                    "x_df_per_thrust"):
            _finite(getattr(self, key), key)
        for key in ("rho", "u0", "S", "b", "c", "mass", "Ixx", "Iyy", "Izz"):
            if getattr(self, key) <= 0:
                raise DerivativeDataError(f"aircraft {self.name!r}: {key} must be positive, got {getattr(self, key)}")
        if self.Ixx * self.Izz - self.Ixz**2 <= 0:
            raise DerivativeDataError(f"aircraft {self.name!r}: Ixx Izz - Ixz^2 must be positive")
        missing = [k for k in LONGITUDINAL_COEFFICIENTS + LATERAL_COEFFICIENTS if k not in self.coefficients]
        if missing:
            raise DerivativeDataError(f"aircraft {self.name!r}: missing coefficient(s) {missing}")
        for key, value in {**self.coefficients, **self.damage}.items():
            _finite(value, key)
        unknown = [k for k in self.damage if k[1:] not in LATERAL_COEFFICIENTS + LONGITUDINAL_COEFFICIENTS
                   or not k.startswith("d")]
        if unknown:
            raise DerivativeDataError(f"aircraft {self.name!r}: unknown damage increment(s) {unknown}")

    @property
    def dynamic_pressure(self) -> float:
        return 0.5 * self.rho * self.u0**2

    def with_coefficients(self, coefficients: dict) -> "DerivativeData":
        """A copy with other coefficient values (same mass, geometry and flight condition).

        Parameters
        ----------
        coefficients : dict of str to float
            The new nondimensional derivatives (all of them).

        Returns
        -------
        DerivativeData
            The copy (validated again).
        """
        from dataclasses import replace
        return replace(self, coefficients=dict(coefficients))


def _finite(value, key):
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
        raise DerivativeDataError(f"{key}: expected a number, got {value!r}")
    if not math.isfinite(float(value)):
        raise DerivativeDataError(f"{key}: value must be finite, got {value!r}")


def aircraft_from_dict(data: dict, where: str = "aircraft data") -> DerivativeData:
    """Build :class:`DerivativeData` from a parsed data file: each entry value/unit/source (aselib.datafile), SI here.

    Parameters
    ----------
    data : dict
        The parsed YAML: sections ``flight_condition``, ``geometry``, ``mass``, ``longitudinal``, ``lateral`` and
        optionally ``damage`` and ``throttle``.
    where : str, optional
        Where the data come from, for messages.

    Returns
    -------
    DerivativeData
        The aircraft in SI (mass = weight / g0, thrust = per-engine thrust x engines).

    Raises
    ------
    DerivativeDataError
        If `data` is not a mapping, a section or a required field is missing, or an entry is malformed.
    """
    if not isinstance(data, dict):
        raise DerivativeDataError(f"aircraft data must be a mapping, got {type(data).__name__}")
    for section in ("flight_condition", "geometry", "mass", "longitudinal", "lateral"):
        if not isinstance(data.get(section), dict):
            raise DerivativeDataError(f"{where}: section {section!r} missing or not a mapping")
    try:
        params = parse_parameters(data, where)
    except DataFileError as exc:
        raise DerivativeDataError(str(exc)) from None
    si = {}
    for name, parameter in params.items.items():
        section, key = name.split(".", 1)
        if section in ("flight_condition", "geometry", "mass"):
            si[_FIELD_NAMES.get(key, key)] = parameter.value
    required = ("rho", "u0", "S", "b", "c", "weight", "Ixx", "Iyy", "Izz", "Ixz", "thrust_per_engine", "engines")
    missing = [k for k in required if k not in si]
    if missing:
        raise DerivativeDataError(f"{where}: missing field(s) {missing} (SI names after conversion)")

    def group(section):
        return {name.split(".", 1)[1]: p.value for name, p in params.items.items() if name.startswith(section + ".")}

    coefficients = {**group("longitudinal"), **group("lateral")}
    damage = group("damage")
    x_df = params.si("throttle.X_df_per_thrust") if "throttle.X_df_per_thrust" in params else 1.0
    return DerivativeData(name=str(data.get("name", "aircraft")), rho=si["rho"], u0=si["u0"], S=si["S"], b=si["b"],
                        c=si["c"], mass=si["weight"] / G0, Ixx=si["Ixx"], Iyy=si["Iyy"], Izz=si["Izz"],
                        Ixz=si["Ixz"], thrust=si["thrust_per_engine"] * si["engines"], coefficients=coefficients,
                        damage=damage, theta0=si.get("theta0_rad", 0.0), x_df_per_thrust=x_df)


def load_aircraft(path) -> DerivativeData:
    """Read an aircraft data file (YAML, each field value/unit/source) and convert it to SI.

    Parameters
    ----------
    path : str or pathlib.Path
        The YAML file (e.g. data/06_b747_tail_loss_aircraft.yaml).

    Returns
    -------
    DerivativeData
        The aircraft in SI.

    Raises
    ------
    DerivativeDataError
        If the file cannot be read or its data are malformed.
    """
    try:
        return aircraft_from_dict(_read_yaml(path), where=str(path))
    except DataFileError as exc:
        raise DerivativeDataError(str(exc)) from None


def _read_yaml(path):
    try:
        return read_yaml(path)
    except DataFileError as exc:
        raise DerivativeDataError(str(exc)) from None


def dimensional_derivatives(ac: DerivativeData, coefficients: dict | None = None) -> dict[str, float]:
    """Dimensional stability and control derivatives (SI, stability axes), forms of slide 80 / Etkin Table 4.4.

    Forces per m/s (X_u, Z_w, Y_v ...), per rad/s (Z_q, Y_p ...), per m/s^2 (Z_wdot, M_wdot), per rad of surface
    (X_de ...), per unit throttle (X_df = T0). The speed derivatives include the 2 C_x0 / 2 C_L0 terms
    (Roskam Part I, eqs. 5.25-5.31 forms).

    Parameters
    ----------
    ac : DerivativeData
        The aircraft and flight condition.
    coefficients : dict of str to float, optional
        Nondimensional derivatives replacing ``ac.coefficients`` (e.g. the damaged ones).

    Returns
    -------
    dict of str to float
        Derivative name (``"Xu"``, ``"Zwdot"``, ``"Lp"``, ``"N_dr"``, ...) -> value, SI.
    """
    C = ac.coefficients if coefficients is None else coefficients
    rho, u0, S, b, c = ac.rho, ac.u0, ac.S, ac.b, ac.c
    h1 = 0.5 * rho * u0 * S          # 1/2 rho u0 S
    h2 = 0.5 * rho * u0**2 * S       # q S
    d = {
        "Xu": h1 * (2 * (C["CTx"] - C["CD"]) + C["CTxu"] - C["CDu"]),
        "Xw": h1 * (C["CL"] - C["CD_alpha"]),
        "Zu": -h1 * (2 * C["CL"] + C["CLu"]),
        "Zw": -h1 * (C["CL_alpha"] + C["CD"]),
        "Zwdot": -0.25 * rho * S * c * C["CL_alphadot"],
        "Zq": -0.25 * rho * u0 * S * c * C["CLq"],
        "Mu": h1 * c * C["Cmu"],
        "Mw": h1 * c * C["Cm_alpha"],
        "Mwdot": 0.25 * rho * S * c**2 * C["Cm_alphadot"],
        "Mq": 0.25 * rho * u0 * S * c**2 * C["Cmq"],
        "X_de": -h2 * C["CD_de"],
        "Z_de": -h2 * C["CL_de"],
        "M_de": h2 * c * C["Cm_de"],
        "X_df": ac.thrust * ac.x_df_per_thrust,
        "Yv": h1 * C["Cy_beta"],
        "Yp": 0.5 * h1 * b * C["Cy_p"],
        "Yr": 0.5 * h1 * b * C["Cy_r"],
        "Lv": h1 * b * C["Cl_beta"],
        "Lp": 0.5 * h1 * b**2 * C["Cl_p"],
        "Lr": 0.5 * h1 * b**2 * C["Cl_r"],
        "Nv": h1 * b * C["Cn_beta"],
        "Np": 0.5 * h1 * b**2 * C["Cn_p"],
        "Nr": 0.5 * h1 * b**2 * C["Cn_r"],
    }
    for surface in ("da", "dr"):
        d[f"Y_{surface}"] = h2 * C[f"Cy_{surface}"]
        d[f"L_{surface}"] = h2 * b * C[f"Cl_{surface}"]
        d[f"N_{surface}"] = h2 * b * C[f"Cn_{surface}"]
    return d


@dataclass(frozen=True)
class LinearModel:
    """x' = A x + B u with x in :data:`STATES` order, u in :data:`INPUTS` order (SI).

    Attributes
    ----------
    A : numpy.ndarray, shape (8, 8)
        State matrix.
    B : numpy.ndarray, shape (8, 4)
        Input matrix.
    derivatives : dict of str to float
        The dimensional derivatives it was built from (:func:`dimensional_derivatives`).
    """

    A: np.ndarray
    B: np.ndarray
    derivatives: dict

    def ss(self):
        """As a python-control StateSpace (outputs = states).

        Returns
        -------
        control.StateSpace
            8 states, 4 inputs, the 8 states as outputs, named.
        """
        import control
        return control.ss(self.A, self.B, np.eye(8), np.zeros((8, 4)), states=list(STATES),
                          inputs=list(INPUTS), outputs=list(STATES))


def linear_model(ac: DerivativeData, coefficients: dict | None = None) -> LinearModel:
    """Etkin & Reid eqs. (4.9,18)-(4.9,19) as E x' = F x + G u, returned as A = E^-1 F, B = E^-1 G.

    Parameters
    ----------
    ac : DerivativeData
        The aircraft and flight condition.
    coefficients : dict of str to float, optional
        Nondimensional derivatives replacing ``ac.coefficients``.

    Returns
    -------
    LinearModel
        A, B and the dimensional derivatives (slide 81's model at mu = 0 for the healthy coefficients).
    """
    d = dimensional_derivatives(ac, coefficients)
    m, u0, g, th = ac.mass, ac.u0, G0, ac.theta0
    E = np.eye(8)
    F = np.zeros((8, 8))
    G = np.zeros((8, 4))
    # longitudinal: u w q theta (indices 0-3)
    E[0, 0] = m
    F[0] = [d["Xu"], d["Xw"], 0.0, -m * g * math.cos(th), 0, 0, 0, 0]
    G[0, :2] = [d["X_de"], d["X_df"]]
    E[1, 1] = m - d["Zwdot"]
    F[1] = [d["Zu"], d["Zw"], d["Zq"] + m * u0, -m * g * math.sin(th), 0, 0, 0, 0]
    G[1, 0] = d["Z_de"]
    E[2, 2] = ac.Iyy
    E[2, 1] = -d["Mwdot"]
    F[2] = [d["Mu"], d["Mw"], d["Mq"], 0.0, 0, 0, 0, 0]
    G[2, 0] = d["M_de"]
    F[3, 2] = 1.0
    # lateral: v p r phi (indices 4-7)
    E[4, 4] = m
    F[4, 4:] = [d["Yv"], d["Yp"], d["Yr"] - m * u0, m * g * math.cos(th)]
    G[4, 2:] = [d["Y_da"], d["Y_dr"]]
    E[5, 5], E[5, 6] = ac.Ixx, -ac.Ixz
    E[6, 6], E[6, 5] = ac.Izz, -ac.Ixz
    F[5, 4:7] = [d["Lv"], d["Lp"], d["Lr"]]
    F[6, 4:7] = [d["Nv"], d["Np"], d["Nr"]]
    G[5, 2:] = [d["L_da"], d["L_dr"]]
    G[6, 2:] = [d["N_da"], d["N_dr"]]
    F[7, 5], F[7, 6] = 1.0, math.tan(th)
    A = np.linalg.solve(E, F)
    B = np.linalg.solve(E, G)
    return LinearModel(A, B, d)


def check_mu(mu) -> float:
    """The damage degree as a float in [0, 1], or a ValueError naming the bad value (slide 81).

    Parameters
    ----------
    mu : float
        Damage degree (0 healthy, 1 the full tail loss of slide 84).

    Returns
    -------
    float
        `mu` as a float.

    Raises
    ------
    ValueError
        If `mu` is not a number or not in [0, 1].
    """
    try:
        value = float(mu)
    except (TypeError, ValueError):
        raise ValueError(f"damage degree mu must be a number in [0, 1], got {mu!r}") from None
    if not math.isfinite(value) or not 0.0 <= value <= 1.0:
        raise ValueError(f"damage degree mu must be in [0, 1], got {mu!r}")
    return value


@dataclass(frozen=True)
class DamagedFamily:
    """The parameter-dependent model of slide 81: x' = (A - mu dA) x + (B - mu dB) u, mu in [0, 1].

    Attributes
    ----------
    A : numpy.ndarray, shape (8, 8)
        Healthy state matrix.
    B : numpy.ndarray, shape (8, 4)
        Healthy input matrix.
    dA : numpy.ndarray, shape (8, 8)
        State-matrix decrement at mu = 1.
    dB : numpy.ndarray, shape (8, 4)
        Input-matrix decrement at mu = 1.
    """

    A: np.ndarray
    B: np.ndarray
    dA: np.ndarray
    dB: np.ndarray

    def at(self, mu) -> tuple[np.ndarray, np.ndarray]:
        """(A - mu dA, B - mu dB); mu outside [0, 1] raises.

        Parameters
        ----------
        mu : float
            Damage degree in [0, 1].

        Returns
        -------
        A : numpy.ndarray, shape (8, 8)
            State matrix at `mu`.
        B : numpy.ndarray, shape (8, 4)
            Input matrix at `mu`.
        """
        mu = check_mu(mu)
        return self.A - mu * self.dA, self.B - mu * self.dB

    def ss(self, mu):
        """The plant at damage degree `mu` as a python-control StateSpace (outputs = states).

        Parameters
        ----------
        mu : float
            Damage degree in [0, 1].

        Returns
        -------
        control.StateSpace
            8 states, 4 inputs, 8 outputs, named.
        """
        import control
        A, B = self.at(mu)
        return control.ss(A, B, np.eye(8), np.zeros((8, 4)), states=list(STATES), inputs=list(INPUTS),
                          outputs=list(STATES))

    def scaled(self, scaling: "StateScaling") -> "DamagedFamily":
        """The same family in scaled states x_s = T x (inputs unscaled).

        Parameters
        ----------
        scaling : StateScaling
            The state scaling T.

        Returns
        -------
        DamagedFamily
            T A T^-1, T B, T dA T^-1, T dB.
        """
        T, Ti = scaling.T, scaling.T_inv
        return DamagedFamily(T @ self.A @ Ti, T @ self.B, T @ self.dA @ Ti, T @ self.dB)

    def open_loop_stability_limit(self, n: int = 2001) -> float:
        """Smallest mu on an n-point grid at which the open-loop plant has an eigenvalue with Re >= 0 (nan: none).

        Parameters
        ----------
        n : int, optional
            Number of grid points on [0, 1]. Default 2001.

        Returns
        -------
        float
            The first unstable mu of the grid, or nan when the plant is stable on all of it.
        """
        for mu in np.linspace(0.0, 1.0, n):
            if np.max(np.linalg.eigvals(self.A - mu * self.dA).real) >= 0:
                return float(mu)
        return float("nan")


def damaged_family(ac: DerivativeData) -> DamagedFamily:
    """Healthy model and damage increments of slides 80-81: coefficient C -> C - mu dC_max.

    dA = A(C) - A(C - dC_max) is exact because A and B are linear in the lateral coefficients (slide 80's
    dY_v = 1/2 rho u0 S dCy_beta etc., mapped through the same inertia coupling).

    Parameters
    ----------
    ac : DerivativeData
        The aircraft, with its damage increments.

    Returns
    -------
    DamagedFamily
        The healthy model and its decrements.

    Raises
    ------
    DerivativeDataError
        If the aircraft has no damage increments.
    """
    if not ac.damage:
        raise DerivativeDataError(f"aircraft {ac.name!r} has no damage increments")
    healthy = linear_model(ac)
    damaged_coeffs = dict(ac.coefficients)
    for key, value in ac.damage.items():
        damaged_coeffs[key[1:]] = ac.coefficients[key[1:]] - value
    full = linear_model(ac, damaged_coeffs)
    return DamagedFamily(healthy.A, healthy.B, healthy.A - full.A, healthy.B - full.B)


@dataclass(frozen=True)
class StateScaling:
    """x_s = T x with T diagonal: u, w, v divided by u0 (so they read as u/u0, ~alpha, ~beta); reversible.

    A gain designed on scaled states, u = K_s x_s, is K = K_s T on physical states (:meth:`gain_to_physical`).

    Attributes
    ----------
    T : numpy.ndarray, shape (8, 8)
        The diagonal scaling matrix.
    T_inv : numpy.ndarray, shape (8, 8)
        Its inverse (property).
    """

    T: np.ndarray

    @classmethod
    def by_speed(cls, u0: float) -> "StateScaling":
        """The scaling that divides u, w and v by the trim speed.

        Parameters
        ----------
        u0 : float
            Trim airspeed, m/s; positive.

        Returns
        -------
        StateScaling
            T = diag(1/u0, 1/u0, 1, 1, 1/u0, 1, 1, 1).

        Raises
        ------
        ValueError
            If `u0` is not positive and finite.
        """
        if not (math.isfinite(u0) and u0 > 0):
            raise ValueError(f"scaling speed must be positive, got {u0}")
        return cls(np.diag([1 / u0, 1 / u0, 1, 1, 1 / u0, 1, 1, 1]))

    @property
    def T_inv(self) -> np.ndarray:
        return np.diag(1.0 / np.diag(self.T))

    def to_scaled(self, x):
        """The scaled state x_s = T x.

        Parameters
        ----------
        x : array_like, shape (8,)
            Physical state, :data:`STATES` order.

        Returns
        -------
        numpy.ndarray, shape (8,)
            Scaled state.
        """
        return self.T @ np.asarray(x, float)

    def to_physical(self, xs):
        """The physical state x = T^-1 x_s.

        Parameters
        ----------
        xs : array_like, shape (8,)
            Scaled state.

        Returns
        -------
        numpy.ndarray, shape (8,)
            Physical state.
        """
        return self.T_inv @ np.asarray(xs, float)

    def gain_to_physical(self, Ks):
        """The gain on physical states, K = K_s T, of a gain designed on scaled states.

        Parameters
        ----------
        Ks : array_like, shape (m, 8)
            Gain on scaled states.

        Returns
        -------
        numpy.ndarray, shape (m, 8)
            Gain on physical states.
        """
        return np.asarray(Ks) @ self.T

    def gain_to_scaled(self, K):
        """The gain on scaled states, K_s = K T^-1, of a gain on physical states.

        Parameters
        ----------
        K : array_like, shape (m, 8)
            Gain on physical states.

        Returns
        -------
        numpy.ndarray, shape (m, 8)
            Gain on scaled states.
        """
        return np.asarray(K) @ self.T_inv


@dataclass(frozen=True)
class Mode:
    """One rigid-body mode of the linear model (:func:`modes`).

    Attributes
    ----------
    name : str
        ``"short period"``, ``"phugoid"``, ``"Dutch roll"``, ``"roll"`` or ``"spiral"``.
    eigenvalue : complex
        Its eigenvalue (upper half-plane for a pair), 1/s.
    natural_frequency : float
        |eigenvalue|, rad/s.
    damping : float
        Damping ratio -Re / |eigenvalue| (nan for a zero eigenvalue).
    time_constant : float
        -1 / Re, s (inf for Re = 0; negative for an unstable mode).
    """
    name: str
    eigenvalue: complex
    natural_frequency: float   # rad/s
    damping: float             # -
    time_constant: float       # s, -1/Re (inf for Re = 0)


def modes(A: np.ndarray) -> list[Mode]:
    """Short period, phugoid (longitudinal block), Dutch roll, roll, spiral (lateral block) of an 8-state model.

    Classification: the longitudinal pair of larger natural frequency is the short period; in the lateral block
    the complex pair is the Dutch roll, the faster real root the roll mode, the slower the spiral. Raises if the
    eigenstructure does not have that shape (e.g. a heavily damaged plant).

    Parameters
    ----------
    A : array_like, shape (8, 8)
        State matrix with decoupled longitudinal and lateral blocks.

    Returns
    -------
    list of Mode
        Short period, phugoid, Dutch roll, roll, spiral, in that order.

    Raises
    ------
    ValueError
        If `A` is not 8 x 8, its blocks are coupled, or the eigenvalues do not have the shape above.
    """
    A = np.asarray(A, float)
    if A.shape != (8, 8):
        raise ValueError(f"modes expects the 8-state model, got shape {A.shape}")
    if np.any(np.abs(A[:4, 4:]) > 0) or np.any(np.abs(A[4:, :4]) > 0):
        raise ValueError("modes expects decoupled longitudinal and lateral blocks")

    def mode(name, lam):
        lam = complex(lam)
        wn = abs(lam)
        return Mode(name, lam, wn, -lam.real / wn if wn > 0 else float("nan"),
                    -1 / lam.real if lam.real != 0 else float("inf"))

    lon = np.linalg.eigvals(A[:4, :4])
    lat = np.linalg.eigvals(A[4:, 4:])
    lon_pairs = sorted([v for v in lon if v.imag > 1e-9], key=abs)
    if len(lon_pairs) != 2:
        raise ValueError(f"longitudinal block has no two oscillatory modes: {lon}")
    lat_pair = [v for v in lat if v.imag > 1e-9]
    lat_real = sorted([v.real for v in lat if abs(v.imag) <= 1e-9], key=abs)
    if len(lat_pair) != 1 or len(lat_real) != 2:
        raise ValueError(f"lateral block is not Dutch roll + two real modes: {lat}")
    return [mode("short period", lon_pairs[1]), mode("phugoid", lon_pairs[0]), mode("Dutch roll", lat_pair[0]),
            mode("roll", lat_real[1]), mode("spiral", lat_real[0])]


@dataclass(frozen=True)
class SourceInput:
    """One data-file entry that is a number printed by the source (it carries `paper_id`).

    Attributes
    ----------
    paper_id : str
        The id of the number in data/paper.
    field : str
        The data-file field (``section.name``).
    value : float
        The value as used, in the file's unit.
    printed : float
        The value as the source prints it (differs when a typo was corrected).
    note : str
        The entry's note (why corrected, where read).
    """

    paper_id: str
    field: str
    value: float       # as used (in the file's unit)
    printed: float     # as printed by the source (differs when a typo was corrected)
    note: str


def source_inputs(path) -> list[SourceInput]:
    """The entries of an aircraft data file that carry a `paper_id`, in file order (for out.result(..., 'used')).

    Parameters
    ----------
    path : str or pathlib.Path
        The aircraft data file.

    Returns
    -------
    list of SourceInput
        The entries that carry a ``paper_id``.

    Raises
    ------
    DerivativeDataError
        If the file cannot be read or its entries are malformed.
    """
    try:
        params = parse_parameters(_read_yaml(path), str(path))
    except DataFileError as exc:
        raise DerivativeDataError(str(exc)) from None
    return [SourceInput(p.paper_id, name, p.given_value, p.printed if p.printed is not None else p.given_value,
                        p.note) for name, p in params.items.items() if p.paper_id]
