"""Reference frames, Euler angles, aerodynamic angles and attitude quaternions (talk, slides 12-30).

Frames (slides 12-13): F_E earth-surface, x north, y east, z down (treated as inertial, flat earth); F_W wind /
air-trajectory axes, x along the air-relative velocity; F_B body axes, x and z in the plane of symmetry, z down.

Conventions used throughout:

* All matrices are *passive* (frame) rotations, as on the slides: ``v_B = C_BE @ v_E`` gives the components in F_B
  of a vector whose components in F_E are ``v_E`` (slide 17, eq. 1). ``C_EB = C_BE.T``.
* ``C1, C2, C3`` are the elementary frame rotations about the 1st, 2nd, 3rd axis; Euler sequences are 3-2-1:
  ``C_BE = C1(phi) C2(theta) C3(psi)`` (eq. 2) and ``C_WE = C1(mu) C2(gamma) C3(chi)`` (eq. 6).
  In scipy's language, ``C_BE`` is the transpose of ``Rotation.from_euler('ZYX', [psi, theta, phi]).as_matrix()``.
* Quaternions are scalar-first, ``q = [q0, q1, q2, q3]``, and describe the attitude of F_B relative to F_E (the
  same four numbers as scipy's ``as_quat()`` of the active rotation above, reordered ``[x, y, z, w] -> [w, x, y, z]``).
* Angles in radians, everything SI.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from aselib.dynamics._checks import angle as _angle, vector as _vector

__all__ = [
    "GimbalLockError", "C1", "C2", "C3", "C_BE", "C_EB", "C_WE", "C_EW", "C_BW", "C_WB",
    "S_B", "S_B_inv", "S_W", "S_W_inv", "EulerAngles", "AeroAngles", "FlightPathAngles",
    "aero_angles", "body_velocity", "flight_path_angles", "euler_from_C", "quat_from_euler", "quat_to_euler",
    "quat_to_C_BE", "quat_normalize", "quat_Omega", "quat_derivative", "attitude_angle",
    "C_EW_slide19_as_printed",
]

#: Default tolerance on |cos(theta)| below which the Euler-rate maps are declared singular.
SINGULAR_TOL = 1e-9


class GimbalLockError(ValueError):
    """The Euler-rate map is singular: the middle angle (theta or gamma) is at +-90 degrees."""


# ---------------------------------------------------------------------------------------------------------------
# Elementary rotations and direction cosine matrices (slides 17-19, 26)
# ---------------------------------------------------------------------------------------------------------------
def cross(a, b) -> np.ndarray:
    """The cross product a x b over the last axis, broadcasting.

    Parameters
    ----------
    a, b : array_like, shape (..., 3)
        Vectors (or stacks of vectors) in the same frame.

    Returns
    -------
    numpy.ndarray, shape (..., 3)
        a x b. Written out because ``np.cross`` costs several times more on the small arrays of the strip and beam
        models, which call it in every residual evaluation, and into one preallocated array (``np.stack`` of the
        three components cost as much again; the arithmetic is the same). Complex entries are kept (complex-step
        derivatives).
    """
    a = np.asarray(a)
    b = np.asarray(b)
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    first = a1 * b2 - a2 * b1
    out = np.empty(first.shape + (3,), dtype=first.dtype)
    out[..., 0] = first
    out[..., 1] = a2 * b0 - a0 * b2
    out[..., 2] = a0 * b1 - a1 * b0
    return out


def C1(angle) -> np.ndarray:
    """Frame rotation by `angle` about axis 1 (x): components in the rotated frame = C1 @ components in the old.

    Parameters
    ----------
    angle : float
        Rotation angle, rad.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        The frame (passive) rotation matrix.

    Raises
    ------
    TypeError
        If an angle is not a real scalar.
    ValueError
        If an angle is not finite.
    """
    a = _angle(angle, "angle")
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]])


def C2(angle) -> np.ndarray:
    """Frame rotation about axis 2 (y); slide 26 prints C2(alpha) in this form.

    Parameters
    ----------
    angle : float
        Rotation angle, rad.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        The frame (passive) rotation matrix.

    Raises
    ------
    TypeError
        If an angle is not a real scalar.
    ValueError
        If an angle is not finite.
    """
    a = _angle(angle, "angle")
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]])


def C3(angle) -> np.ndarray:
    """Frame rotation about axis 3 (z); slide 26 prints C3(-beta) in this form.

    Parameters
    ----------
    angle : float
        Rotation angle, rad.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        The frame (passive) rotation matrix.

    Raises
    ------
    TypeError
        If an angle is not a real scalar.
    ValueError
        If an angle is not finite.
    """
    a = _angle(angle, "angle")
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])


def C_BE(phi, theta, psi) -> np.ndarray:
    """F_E -> F_B, ``C1(phi) C2(theta) C3(psi)`` (slide 17, eq. 1-2).

    First row [ctheta cpsi, ctheta spsi, -stheta].

    Parameters
    ----------
    phi : float
        Roll (bank) angle, rad.
    theta : float
        Pitch angle, rad.
    psi : float
        Yaw (heading) angle, rad.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        The direction cosine matrix.

    Raises
    ------
    TypeError
        If an angle is not a real scalar.
    ValueError
        If an angle is not finite.
    """
    return C1(_angle(phi, "phi")) @ C2(_angle(theta, "theta")) @ C3(_angle(psi, "psi"))


def C_EB(phi, theta, psi) -> np.ndarray:
    """F_B -> F_E, the transpose of C_BE (slide 17, eq. 3).

    Parameters
    ----------
    phi : float
        Roll (bank) angle, rad.
    theta : float
        Pitch angle, rad.
    psi : float
        Yaw (heading) angle, rad.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        The direction cosine matrix.

    Raises
    ------
    TypeError
        If an angle is not a real scalar.
    ValueError
        If an angle is not finite.
    """
    return C_BE(phi, theta, psi).T


def C_WE(mu, gamma, chi) -> np.ndarray:
    """F_E -> F_W, ``C1(mu) C2(gamma) C3(chi)``: bank, flight-path and heading angles (slides 18-19, eq. 4-6).

    Parameters
    ----------
    mu : float
        Wind-axis bank angle, rad.
    gamma : float
        Flight-path angle, rad.
    chi : float
        Heading (course) angle, rad.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        The direction cosine matrix.

    Raises
    ------
    TypeError
        If an angle is not a real scalar.
    ValueError
        If an angle is not finite.
    """
    return C1(_angle(mu, "mu")) @ C2(_angle(gamma, "gamma")) @ C3(_angle(chi, "chi"))


def C_EW(mu, gamma, chi) -> np.ndarray:
    """F_W -> F_E, the transpose of C_WE (slide 19, eq. 7; the slide prints theta for gamma in rows 2-3).

    Parameters
    ----------
    mu : float
        Wind-axis bank angle, rad.
    gamma : float
        Flight-path angle, rad.
    chi : float
        Heading (course) angle, rad.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        The direction cosine matrix.

    Raises
    ------
    TypeError
        If an angle is not a real scalar.
    ValueError
        If an angle is not finite.
    """
    return C_WE(mu, gamma, chi).T


def C_EW_slide19_as_printed(mu, gamma, chi, theta) -> np.ndarray:
    """Slide 19's eq. 7 *literally*: rows 2-3 carry sin/cos(theta) where gamma is meant (typo evidence only).

    Equals C_EW(mu, gamma, chi) when theta == gamma; for theta != gamma it is not a rotation matrix. Kept so that
    the typo table can recompute its evidence (data/01_flight_dynamics_typos.yaml); never use it for flight.

    Parameters
    ----------
    mu : float
        Wind-axis bank angle, rad.
    gamma : float
        Flight-path angle, rad.
    chi : float
        Heading (course) angle, rad.
    theta : float
        Pitch angle the slide prints in rows 2-3 in place of gamma, rad.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        The direction cosine matrix.

    Raises
    ------
    TypeError
        If an angle is not a real scalar.
    ValueError
        If an angle is not finite.
    """
    mu, gamma, chi, theta = (_angle(a, n) for a, n in ((mu, "mu"), (gamma, "gamma"), (chi, "chi"), (theta, "theta")))
    cg, sg, cm, sm = math.cos(gamma), math.sin(gamma), math.cos(mu), math.sin(mu)
    cx, sx, ct, st = math.cos(chi), math.sin(chi), math.cos(theta), math.sin(theta)
    return np.array([[cg * cx, sm * sg * cx - cm * sx, cm * sg * cx + sm * sx],
                     [cg * sx, sm * st * sx + cm * cx, cm * st * sx - sm * cx],
                     [-st, sm * ct, cm * ct]])


def C_BW(alpha, beta) -> np.ndarray:
    """F_W -> F_B, ``C1(0) C2(alpha) C3(-beta)`` (slides 25-26, eq. 29-30); ``C_BW @ [V, 0, 0]`` gives eq. 26-28.

    Parameters
    ----------
    alpha : float
        Angle of attack, rad.
    beta : float
        Sideslip angle, rad.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        The direction cosine matrix.

    Raises
    ------
    TypeError
        If an angle is not a real scalar.
    ValueError
        If an angle is not finite.
    """
    return C2(_angle(alpha, "alpha")) @ C3(-_angle(beta, "beta"))


def C_WB(alpha, beta) -> np.ndarray:
    """F_B -> F_W, ``C3(beta) C2(-alpha)``, the transpose of C_BW (eq. 30).

    Parameters
    ----------
    alpha : float
        Angle of attack, rad.
    beta : float
        Sideslip angle, rad.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        The direction cosine matrix.

    Raises
    ------
    TypeError
        If an angle is not a real scalar.
    ValueError
        If an angle is not finite.
    """
    return C_BW(alpha, beta).T


# ---------------------------------------------------------------------------------------------------------------
# Euler-rate maps (slides 20-23)
# ---------------------------------------------------------------------------------------------------------------
def _rate_map(bank: float, middle: float) -> np.ndarray:
    # Columns are x3, y2, z1 expressed in the final frame (eq. 10-14 / 18-22).
    cb, sb = math.cos(bank), math.sin(bank)
    cm, sm = math.cos(middle), math.sin(middle)
    return np.array([[1.0, 0.0, -sm], [0.0, cb, sb * cm], [0.0, -sb, cb * cm]])


def _rate_map_inv(bank: float, middle: float, tol: float, names: tuple[str, str]) -> np.ndarray:
    cb, sb = math.cos(bank), math.sin(bank)
    cm, sm = math.cos(middle), math.sin(middle)
    if not tol >= 0:
        raise ValueError(f"tol must be >= 0, got {tol}")
    if abs(cm) <= tol:
        raise GimbalLockError(
            f"Euler-rate map is singular: {names[1]} = {math.degrees(middle):.6f} deg is within tol={tol:g} "
            f"(on cos {names[1]}) of +-90 deg; use quaternions (attitude='quaternion') near this attitude")
    tm = sm / cm
    return np.array([[1.0, sb * tm, cb * tm], [0.0, cb, -sb], [0.0, sb / cm, cb / cm]])


def S_B(phi, theta) -> np.ndarray:
    """``omega_B = [p, q, r] = S_B @ [phi', theta', psi']`` (slide 21, eq. 15).

    Parameters
    ----------
    phi : float
        Roll angle, rad.
    theta : float
        Pitch angle, rad.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        The Euler-rate map.

    Raises
    ------
    TypeError
        If an angle is not a real scalar.
    ValueError
        If an angle is not finite.
    """
    return _rate_map(_angle(phi, "phi"), _angle(theta, "theta"))


def S_B_inv(phi, theta, tol: float = SINGULAR_TOL) -> np.ndarray:
    """``[phi', theta', psi'] = S_B_inv @ omega_B`` (inverse of eq. 15).

    Parameters
    ----------
    phi : float
        Roll angle, rad.
    theta : float
        Pitch angle, rad.
    tol : float, optional
        Singularity threshold on |cos(theta)|; default `SINGULAR_TOL`.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        The inverse Euler-rate map.

    Raises
    ------
    GimbalLockError
        When |cos(theta)| <= tol (theta = +-90 deg, where psi and phi are not separable).
    ValueError
        If `tol` is negative or an angle is not finite.
    TypeError
        If an angle is not a real scalar.
    """
    return _rate_map_inv(_angle(phi, "phi"), _angle(theta, "theta"), tol, ("phi", "theta"))


def S_W(mu, gamma) -> np.ndarray:
    """``omega_W = S_W @ [mu', gamma', chi']``, angular velocity of F_W relative to F_E in F_W (slide 23, eq. 23).

    Parameters
    ----------
    mu : float
        Wind-axis bank angle, rad.
    gamma : float
        Flight-path angle, rad.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        The rate map.

    Raises
    ------
    TypeError
        If an angle is not a real scalar.
    ValueError
        If an angle is not finite.
    """
    return _rate_map(_angle(mu, "mu"), _angle(gamma, "gamma"))


def S_W_inv(mu, gamma, tol: float = SINGULAR_TOL) -> np.ndarray:
    """Inverse of eq. 23 (slide 23): ``[mu', gamma', chi'] = S_W_inv @ omega_W``.

    Parameters
    ----------
    mu : float
        Wind-axis bank angle, rad.
    gamma : float
        Flight-path angle, rad.
    tol : float, optional
        Singularity threshold on |cos(gamma)|; default `SINGULAR_TOL`.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        The inverse rate map.

    Raises
    ------
    GimbalLockError
        At gamma = +-90 deg (vertical flight path), i.e. |cos(gamma)| <= tol.
    ValueError
        If `tol` is negative or an angle is not finite.
    TypeError
        If an angle is not a real scalar.
    """
    return _rate_map_inv(_angle(mu, "mu"), _angle(gamma, "gamma"), tol, ("mu", "gamma"))


# ---------------------------------------------------------------------------------------------------------------
# Angle sets
# ---------------------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class EulerAngles:
    """3-2-1 Euler angles [rad] of a frame relative to F_E (slide 16): roll phi, pitch theta, yaw psi.

    Attributes
    ----------
    phi : float
        Roll angle, rad.
    theta : float
        Pitch angle, rad.
    psi : float
        Yaw angle, rad.
    """

    phi: float
    theta: float
    psi: float

    def as_array(self) -> np.ndarray:
        """The angles as an array.

        Returns
        -------
        numpy.ndarray, shape (3,)
            ``[phi, theta, psi]``, rad.
        """
        return np.array([self.phi, self.theta, self.psi])


@dataclass(frozen=True)
class AeroAngles:
    """Airspeed V [m/s], angle of attack alpha and sideslip beta [rad] (slide 24, eq. 24-25).

    Fields are floats, or arrays when computed from an array of velocities.

    Attributes
    ----------
    V : float or numpy.ndarray
        Airspeed, m/s.
    alpha : float or numpy.ndarray
        Angle of attack, rad.
    beta : float or numpy.ndarray
        Sideslip angle, rad.
    """

    V: float | np.ndarray
    alpha: float | np.ndarray
    beta: float | np.ndarray


@dataclass(frozen=True)
class FlightPathAngles:
    """Speed V [m/s], flight-path angle gamma (positive climbing) and heading chi [rad] of an F_E velocity.

    Attributes
    ----------
    V : float or numpy.ndarray
        Speed, m/s.
    gamma : float or numpy.ndarray
        Flight-path angle, rad, positive climbing.
    chi : float or numpy.ndarray
        Heading, rad, from north towards east.
    """

    V: float | np.ndarray
    gamma: float | np.ndarray
    chi: float | np.ndarray


def aero_angles(v_B) -> AeroAngles:
    """alpha = atan2(w, u), beta = asin(v / V) from body velocity [u, v, w] (slide 24, eq. 24-25).

    The four-quadrant atan2 is used so that alpha covers (-pi, pi] as the slide's range states (tan^-1(w/u) alone
    would only reach +-pi/2).

    Parameters
    ----------
    v_B : array_like, shape (3,) or (3, N)
        Air-relative velocity in body axes, m/s.

    Returns
    -------
    AeroAngles
        Floats for a single velocity, arrays of length N for a stack.

    Raises
    ------
    ValueError
        For a wrong shape, a non-finite entry or a zero airspeed.
    """
    v = np.asarray(v_B, dtype=float)
    if v.ndim == 0 or v.shape[0] != 3:
        raise ValueError(f"v_B must have shape (3,) or (3, N), got {v.shape}")
    if not np.all(np.isfinite(v)):
        raise ValueError("v_B must be finite")
    V = np.sqrt(np.sum(v * v, axis=0))
    if np.any(V == 0.0):
        raise ValueError("aerodynamic angles are undefined at zero airspeed (V = 0)")
    alpha = np.arctan2(v[2], v[0])
    beta = np.arcsin(np.clip(v[1] / V, -1.0, 1.0))  # clip guards rounding just above 1
    if v.ndim == 1:
        return AeroAngles(float(V), float(alpha), float(beta))
    return AeroAngles(V, alpha, beta)


def body_velocity(V, alpha, beta) -> np.ndarray:
    """[u, v, w] = V [cos(beta)cos(alpha), sin(beta), cos(beta)sin(alpha)] (slide 25, eq. 26-28).

    Parameters
    ----------
    V : float
        Airspeed, m/s, finite and >= 0.
    alpha : float
        Angle of attack, rad.
    beta : float
        Sideslip angle, rad.

    Returns
    -------
    numpy.ndarray, shape (3,)
        Body-axis velocity [u, v, w], m/s.

    Raises
    ------
    ValueError
        If V is negative or not finite, or an angle is not finite.
    TypeError
        If an angle is not a real scalar.
    """
    V = float(V)
    if not (math.isfinite(V) and V >= 0):
        raise ValueError(f"airspeed V must be finite and >= 0, got {V}")
    a, b = _angle(alpha, "alpha"), _angle(beta, "beta")
    return V * np.array([math.cos(b) * math.cos(a), math.sin(b), math.cos(b) * math.sin(a)])


def flight_path_angles(v_E) -> FlightPathAngles:
    """V, gamma = asin(-v_down / V), chi = atan2(v_east, v_north) of a north-east-down velocity.

    These are the gamma and chi of C_WE (eq. 6) when the air is at rest: x_W = C_EW[:, 0] is along the velocity.

    Parameters
    ----------
    v_E : array_like, shape (3,) or (3, N)
        Velocity in F_E (north, east, down), m/s.

    Returns
    -------
    FlightPathAngles
        Floats for a single velocity, arrays of length N for a stack.

    Raises
    ------
    ValueError
        For a wrong shape or a zero speed.
    """
    v = np.asarray(v_E, dtype=float)
    if v.ndim == 0 or v.shape[0] != 3:
        raise ValueError(f"v_E must have shape (3,) or (3, N), got {v.shape}")
    V = np.sqrt(np.sum(v * v, axis=0))
    if np.any(V == 0.0):
        raise ValueError("flight-path angles are undefined at zero speed (V = 0)")
    gamma = np.arcsin(np.clip(-v[2] / V, -1.0, 1.0))
    chi = np.arctan2(v[1], v[0])
    if v.ndim == 1:
        return FlightPathAngles(float(V), float(gamma), float(chi))
    return FlightPathAngles(V, gamma, chi)


def euler_from_C(C) -> EulerAngles:
    """3-2-1 Euler angles of a direction cosine matrix C = C1(phi) C2(theta) C3(psi) (inverse of eq. 2).

    theta is taken in [-pi/2, pi/2] (slide 16); at theta = +-90 deg psi and phi are not unique and phi = 0 is chosen.

    Parameters
    ----------
    C : array_like, shape (3, 3)
        Direction cosine matrix F_E -> F_B.

    Returns
    -------
    EulerAngles
        phi, theta, psi in rad.

    Raises
    ------
    ValueError
        If C is not 3 x 3.
    """
    C = np.asarray(C, dtype=float)
    if C.shape != (3, 3):
        raise ValueError(f"C must have shape (3, 3), got {C.shape}")
    theta = math.asin(min(1.0, max(-1.0, -C[0, 2])))
    if math.hypot(C[0, 0], C[0, 1]) < 1e-12:
        # Gimbal lock: only psi -/+ phi is defined; put it all in psi (rows 2-3 of eq. 2 with phi = 0).
        return EulerAngles(0.0, theta, math.atan2(-C[1, 0], C[1, 1]))
    return EulerAngles(math.atan2(C[1, 2], C[2, 2]), theta, math.atan2(C[0, 1], C[0, 0]))


# ---------------------------------------------------------------------------------------------------------------
# Quaternions (not on the slides; the singularity-free alternative to eq. 15)
# ---------------------------------------------------------------------------------------------------------------
def quat_normalize(q) -> np.ndarray:
    """Unit quaternion with a non-negative scalar part (q and -q are the same attitude).

    Parameters
    ----------
    q : array_like, shape (4,)
        Quaternion [q0, q1, q2, q3], scalar first.

    Returns
    -------
    numpy.ndarray, shape (4,)
        The normalised quaternion, q0 >= 0.

    Raises
    ------
    ValueError
        For a wrong shape, a non-finite entry or a (near-)zero quaternion (norm below 1e-12).
    """
    q = _vector(q, 4, "q")
    n = np.linalg.norm(q)
    if n < 1e-12:
        raise ValueError("cannot normalise a zero quaternion")
    q = q / n
    return -q if q[0] < 0 else q


def quat_from_euler(phi, theta, psi) -> np.ndarray:
    """Quaternion [q0, q1, q2, q3] of the attitude C_BE = C1(phi) C2(theta) C3(psi) (eq. 2).

    It is the product of the three half-angle rotations psi about z, then theta about y, then phi about x.

    Parameters
    ----------
    phi : float
        Roll angle, rad.
    theta : float
        Pitch angle, rad.
    psi : float
        Yaw angle, rad.

    Returns
    -------
    numpy.ndarray, shape (4,)
        Unit quaternion, scalar first, q0 >= 0.

    Raises
    ------
    TypeError
        If an angle is not a real scalar.
    ValueError
        If an angle is not finite.
    """
    h = 0.5 * np.array([_angle(phi, "phi"), _angle(theta, "theta"), _angle(psi, "psi")])
    (cf, ct, cp), (sf, st, sp) = np.cos(h), np.sin(h)
    return quat_normalize([cf * ct * cp + sf * st * sp,
                           sf * ct * cp - cf * st * sp,
                           cf * st * cp + sf * ct * sp,
                           cf * ct * sp - sf * st * cp])


def quat_to_C_BE(q) -> np.ndarray:
    """Direction cosine matrix F_E -> F_B of a quaternion (normalised first).

    Parameters
    ----------
    q : array_like, shape (4,)
        Quaternion, scalar first; need not be unit.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        C_BE.

    Raises
    ------
    ValueError
        As :func:`quat_normalize`.
    """
    q0, q1, q2, q3 = quat_normalize(q)
    return np.array([
        [q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, 2 * (q1 * q2 + q0 * q3), 2 * (q1 * q3 - q0 * q2)],
        [2 * (q1 * q2 - q0 * q3), q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3, 2 * (q2 * q3 + q0 * q1)],
        [2 * (q1 * q3 + q0 * q2), 2 * (q2 * q3 - q0 * q1), q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3],
    ])


def quat_to_euler(q) -> EulerAngles:
    """3-2-1 Euler angles of a quaternion (via its C_BE, eq. 2).

    Parameters
    ----------
    q : array_like, shape (4,)
        Quaternion, scalar first.

    Returns
    -------
    EulerAngles
        phi, theta, psi in rad (conventions of :func:`euler_from_C`).

    Raises
    ------
    ValueError
        As :func:`quat_normalize`.
    """
    return euler_from_C(quat_to_C_BE(q))


def quat_Omega(omega_B) -> np.ndarray:
    """The 4x4 matrix Omega(omega) of the kinematics q' = 0.5 Omega(omega_B) q, omega_B = [p, q, r].

    Parameters
    ----------
    omega_B : array_like, shape (3,)
        Body angular rates [p, q, r], rad/s.

    Returns
    -------
    numpy.ndarray, shape (4, 4)
        The skew-symmetric matrix Omega.

    Raises
    ------
    ValueError
        For a wrong shape or a non-finite entry.
    """
    p, q, r = _vector(omega_B, 3, "omega_B")
    return np.array([[0.0, -p, -q, -r], [p, 0.0, r, -q], [q, -r, 0.0, p], [r, q, -p, 0.0]])


def quat_derivative(q, omega_B) -> np.ndarray:
    """q' = 0.5 Omega(omega_B) q: attitude kinematics with body rates, free of the theta = 90 deg singularity.

    Parameters
    ----------
    q : array_like, shape (4,)
        Quaternion, scalar first (used as given, not normalised).
    omega_B : array_like, shape (3,)
        Body angular rates [p, q, r], rad/s.

    Returns
    -------
    numpy.ndarray, shape (4,)
        dq/dt, 1/s.

    Raises
    ------
    ValueError
        For a wrong shape or a non-finite entry.
    """
    return 0.5 * quat_Omega(omega_B) @ _vector(q, 4, "q")


def attitude_angle(C_a, C_b) -> float:
    """Angle [rad] of the rotation between two attitude matrices, ``2 asin(||C_a - C_b||_F / sqrt(8))``.

    Uses ``||I - R||_F = 2 sqrt(2) |sin(angle / 2)|`` for R = C_a C_b^T, which stays accurate for tiny angles (the
    trace formula acos((tr R - 1) / 2) loses half the digits there).

    Parameters
    ----------
    C_a, C_b : array_like, shape (3, 3)
        Two direction cosine matrices (rotations).

    Returns
    -------
    float
        The rotation angle between them, rad, in [0, pi].

    Raises
    ------
    ValueError
        If either matrix is not 3 x 3.
    """
    A, B = np.asarray(C_a, dtype=float), np.asarray(C_b, dtype=float)
    if A.shape != (3, 3) or B.shape != (3, 3):
        raise ValueError(f"attitude matrices must have shape (3, 3), got {A.shape} and {B.shape}")
    return float(2.0 * math.asin(min(1.0, np.linalg.norm(A - B) / math.sqrt(8.0))))
