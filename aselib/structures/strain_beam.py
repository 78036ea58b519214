"""Strain-based geometrically nonlinear beam: constant-strain elements chained by SE(3) exponentials.

The formulation is the one the thesis builds on (Chiego, sec. 2.1.2-2.1.3, eq. 2.4-2.6, after Su & Cesnik,
Int. J. Solids Struct. 48 (2011) 2349-2360 and Brown's strain-based beam): every element carries four constant
strains eps_e = {eps_x, k_x, k_y, k_z} (extension, twist, bending about the local w_y axis ("flat", out of plane)
and about the local w_z axis ("edge", in plane)), eq. 2.4; the model's strain vector stacks them (eq. 2.5).

Kinematics. Along an element the frame H(s) = [[R, p], [0, 1]] of the reference line obeys
H' = H xi^ with the constant twist xi = (1 + eps_x, 0, 0, k_x, k_y, k_z) (translation first, then rotation, all in
the local frame w: w_x along the reference line, w_y towards the leading edge, w_z normal to the surface), hence
H(s) = H(0) exp(s xi^) in closed form (Rodrigues on SO(3), the left Jacobian of SO(3) for the translation). The
Jacobians of frames with respect to strains use the closed-form tangent (left Jacobian) of SE(3),
d exp(X) exp(-X) = (J_l(X) dX)^, with J_l(X) = I + c1 ad_X + c2 ad_X^2 + c3 ad_X^3 + c4 ad_X^4.

Equations of motion (eq. 2.6 restricted to a clamped base, beta = 0): by virtual work with the body twists
eta = J(eps) eps_dot of the cross-sections,

    M(eps) eps_ddot + h(eps, eps_dot) + C eps_dot + K (eps - eps0) = Q(eps, eps_dot, ...),

M = sum over Gauss points and lumped masses of J^T M_b J (consistent mass), h = sum J^T (M_b Jdot eps_dot -
ad_eta^T M_b eta) the convective/gyroscopic terms (Jdot eps_dot by a complex-step directional derivative of the
closed-form kinematics, exact to round-off), K = blockdiag(L_e D_e), D_e = diag(EA, GJ, EI_flat, EI_edge).

Everything here is complex-step safe (no abs, no norm of complex numbers), so the tangent stiffness of the static
problem and the velocity terms are exact derivatives, not finite differences.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np
from scipy import integrate, linalg

from aselib.datafile import read_yaml, value_in_si
from aselib.structures._strain_kernels import station_kinematics

COMPLEX_STEP = 1e-30
_SERIES_TERMS = 10
_SERIES_LIMIT = 1.0          # theta^2 below this: Taylor series (closed forms lose digits to cancellation)


# ---------------------------------------------------------------------------------------------------------------
# Lie-group kernels (batched over leading axes, complex-safe)
# ---------------------------------------------------------------------------------------------------------------
def _fact(n):
    return float(math.factorial(n))


_A_SER = np.array([(-1) ** j / _fact(2 * j + 1) for j in range(_SERIES_TERMS)])                 # sin t / t
_B_SER = np.array([(-1) ** (j + 1) / _fact(2 * j) for j in range(1, _SERIES_TERMS + 1)])         # (1-cos t)/t^2
_C_SER = np.array([(-1) ** (j + 1) / _fact(2 * j + 1) for j in range(1, _SERIES_TERMS + 1)])     # (t-sin t)/t^3
_C1_SER = np.array([0.5 * (-1) ** m * (1 / _fact(2 * m - 1) - 4 / _fact(2 * m)) for m in range(1, _SERIES_TERMS + 1)])
_C2_SER = np.array([0.5 * (-1) ** j * (1 / _fact(2 * j) - 5 / _fact(2 * j + 1)) for j in range(1, _SERIES_TERMS + 1)])
_C3_SER = np.array([0.5 * (-1) ** m * (1 / _fact(2 * m - 1) - 2 / _fact(2 * m)) for m in range(2, _SERIES_TERMS + 2)])
_D_SER = np.array([(-1) ** j / _fact(2 * j) for j in range(2, _SERIES_TERMS + 2)])                 # (t^2/2+cos t-1)/t^4
_C4_SER = np.array([0.5 * (-1) ** j * (1 / _fact(2 * j) - 3 / _fact(2 * j + 1)) for j in range(2, _SERIES_TERMS + 2)])
_SERIES_MATRIX = np.column_stack([_A_SER, _B_SER, _C_SER, _C1_SER, _C2_SER, _C3_SER, _C4_SER, _D_SER])


_NAMES = ("a", "b", "c", "c1", "c2", "c3", "c4", "d")
_KERNEL_SERIES = np.ascontiguousarray(_SERIES_MATRIX[:, [0, 1, 2, 7, 6]])      # a, b, c, d, c4 for strain_kernels
# Exported on purpose for compiled kernels of other packages that evaluate the kinematics themselves
# (aselib.aircraft.bwb.compiled): the series table and the theta^2 below which it is used.
KERNEL_SERIES = _KERNEL_SERIES
SERIES_LIMIT = _SERIES_LIMIT


def _coefficients(x):
    """The scalar functions of theta^2 = x used by exp and J_l on SO(3)/SE(3); series for small x."""
    x = np.asarray(x)
    small = np.real(x) < _SERIES_LIMIT
    out = {}
    if np.any(small):
        powers = x[..., None] ** np.arange(_SERIES_TERMS)
        ser = powers @ _SERIES_MATRIX                                   # (..., 8), one product for all
        out = {k: ser[..., i] for i, k in enumerate(_NAMES)}
        if np.all(small):
            return out
    xs = np.where(small, 1.0 + 0 * x, x)
    t = np.sqrt(xs)
    s, c = np.sin(t), np.cos(t)
    closed = dict(
        a=s / t, b=(1 - c) / xs, c=(t - s) / (xs * t),
        c1=(4 - t * s - 4 * c) / (2 * xs), c2=(4 * t - 5 * s + t * c) / (2 * xs * t),
        c3=(2 - t * s - 2 * c) / (2 * xs * xs), c4=(2 * t - 3 * s + t * c) / (2 * xs * xs * t),
        d=(xs / 2 + c - 1) / (xs * xs))
    if not out:
        return closed
    return {k: np.where(small, out[k], closed[k]) for k in _NAMES}


def hat(v):
    """Skew matrices of vectors: hat(a) b = a x b.

    Parameters
    ----------
    v : array_like, shape (..., 3)
        Vectors (complex allowed).

    Returns
    -------
    numpy.ndarray, shape (..., 3, 3)
        Their skew-symmetric matrices.
    """
    v = np.asarray(v)
    out = np.zeros(v.shape + (3,), dtype=np.result_type(v, float))
    out[..., 0, 1], out[..., 0, 2] = -v[..., 2], v[..., 1]
    out[..., 1, 0], out[..., 1, 2] = v[..., 2], -v[..., 0]
    out[..., 2, 0], out[..., 2, 1] = -v[..., 1], v[..., 0]
    return out


def se3_exp(xi):
    """exp of twists xi = (v, w) -> homogeneous transforms, closed form.

    Rodrigues' formula on SO(3) and the left Jacobian of SO(3) for the translation; Taylor series for small
    rotations (complex-step safe).

    Parameters
    ----------
    xi : array_like, shape (..., 6)
        Twists, translation part v first, then rotation w.

    Returns
    -------
    numpy.ndarray, shape (..., 4, 4)
        H = exp(xi^) = [[R, V v], [0, 1]].
    """
    xi = np.asarray(xi)
    v, w = xi[..., :3], xi[..., 3:]
    co = _coefficients(np.sum(w * w, axis=-1))
    W = hat(w)
    W2 = W @ W
    eye = np.eye(3)
    R = eye + co["a"][..., None, None] * W + co["b"][..., None, None] * W2
    V = eye + co["b"][..., None, None] * W + co["c"][..., None, None] * W2
    H = np.zeros(xi.shape[:-1] + (4, 4), dtype=np.result_type(xi, float))
    H[..., :3, :3] = R
    H[..., :3, 3] = np.einsum("...ij,...j->...i", V, v)
    H[..., 3, 3] = 1.0
    return H


def ad_matrix(xi):
    """Adjoint of the Lie algebra se(3) for twists (v, w): [[w^, v^], [0, w^]].

    Parameters
    ----------
    xi : array_like, shape (..., 6)
        Twists (v, w).

    Returns
    -------
    numpy.ndarray, shape (..., 6, 6)
        ad_xi.
    """
    xi = np.asarray(xi)
    W, Vh = hat(xi[..., 3:]), hat(xi[..., :3])
    out = np.zeros(xi.shape[:-1] + (6, 6), dtype=np.result_type(xi, float))
    out[..., :3, :3] = W
    out[..., :3, 3:] = Vh
    out[..., 3:, 3:] = W
    return out


def se3_left_jacobian(xi):
    """Tangent operator J_l(xi) = sum ad^n/(n+1)! of SE(3) in closed form: d exp(X) exp(-X) = (J_l dX)^.

    J_l = [[J, Q], [0, J]] with J = I + B W + C W^2 the left Jacobian of SO(3) and
    Q = V/2 + C (WV + VW + WVW) + D (W^2 V + V W^2 - 3 WVW) + E (WVW^2 + W^2 VW), W = w^, V = v^,
    B = (1 - cos t)/t^2, C = (t - sin t)/t^3, D = (t^2/2 + cos t - 1)/t^4, E = (2t - 3 sin t + t cos t)/(2 t^5),
    t = |w| (Barfoot, State Estimation for Robotics, 2017, sec. 7.1.5). Equivalently the power series of ad_xi
    reduced by ad (ad^2 + t^2)^2 = 0 (see :func:`se3_left_jacobian_series_form`).

    Parameters
    ----------
    xi : array_like, shape (..., 6)
        Twists (v, w).

    Returns
    -------
    numpy.ndarray, shape (..., 6, 6)
        J_l(xi).
    """
    xi = np.asarray(xi)
    co = _coefficients(np.sum(xi[..., 3:] * xi[..., 3:], axis=-1))
    W, V = hat(xi[..., 3:]), hat(xi[..., :3])
    W2 = W @ W
    WV, VW = W @ V, V @ W
    WVW = WV @ W
    B, C, D, E = (co[k][..., None, None] for k in ("b", "c", "d", "c4"))
    Q = 0.5 * V + C * (WV + VW + WVW) + D * (W2 @ V + VW @ W - 3 * WVW) + E * (WVW @ W + W2 @ VW)
    Jr = np.eye(3) + B * W + C * W2
    out = np.zeros(xi.shape[:-1] + (6, 6), dtype=np.result_type(xi, float))
    out[..., :3, :3] = Jr
    out[..., 3:, 3:] = Jr
    out[..., :3, 3:] = Q
    return out


def se3_left_jacobian_series_form(xi):
    """J_l = I + c1 ad + c2 ad^2 + c3 ad^3 + c4 ad^4, a second closed form of the SE(3) left Jacobian.

    c1 = (4 - t sin t - 4 cos t)/(2 t^2), c2 = (4t - 5 sin t + t cos t)/(2 t^3), c3 = (2 - t sin t - 2 cos t)/(2 t^4),
    c4 = (2t - 3 sin t + t cos t)/(2 t^5); used to cross-check :func:`se3_left_jacobian`.

    Parameters
    ----------
    xi : array_like, shape (..., 6)
        Twists (v, w).

    Returns
    -------
    numpy.ndarray, shape (..., 6, 6)
        J_l(xi).
    """
    xi = np.asarray(xi)
    co = _coefficients(np.sum(xi[..., 3:] * xi[..., 3:], axis=-1))
    A = ad_matrix(xi)
    A2 = A @ A
    A3 = A2 @ A
    A4 = A2 @ A2
    return (np.eye(6) + co["c1"][..., None, None] * A + co["c2"][..., None, None] * A2
            + co["c3"][..., None, None] * A3 + co["c4"][..., None, None] * A4)


def adjoint(H):
    """Ad_H of transforms H for twists (v, w): [[R, p^ R], [0, R]].

    Parameters
    ----------
    H : numpy.ndarray, shape (..., 4, 4)
        Homogeneous transforms [[R, p], [0, 1]].

    Returns
    -------
    numpy.ndarray, shape (..., 6, 6)
        Ad_H.
    """
    R, p = H[..., :3, :3], H[..., :3, 3]
    out = np.zeros(H.shape[:-2] + (6, 6), dtype=H.dtype)
    out[..., :3, :3] = R
    out[..., :3, 3:] = hat(p) @ R
    out[..., 3:, 3:] = R
    return out


def adjoint_inverse(H):
    """Ad_{H^-1} = [[R^T, -R^T p^], [0, R^T]], without inverting H.

    Parameters
    ----------
    H : numpy.ndarray, shape (..., 4, 4)
        Homogeneous transforms [[R, p], [0, 1]].

    Returns
    -------
    numpy.ndarray, shape (..., 6, 6)
        Ad_{H^-1}.
    """
    R, p = H[..., :3, :3], H[..., :3, 3]
    Rt = np.swapaxes(R, -1, -2)
    out = np.zeros(H.shape[:-2] + (6, 6), dtype=H.dtype)
    out[..., :3, :3] = Rt
    out[..., :3, 3:] = -Rt @ hat(p)
    out[..., 3:, 3:] = Rt
    return out


# strain (eps_x, k_x, k_y, k_z) -> twist rows
_SELECT = np.zeros((6, 4))
_SELECT[0, 0] = _SELECT[3, 1] = _SELECT[4, 2] = _SELECT[5, 3] = 1.0


def strains_to_twists(eps_elements):
    """Element strains to twists per unit length (1 + eps_x, 0, 0, k_x, k_y, k_z) (thesis eq. 2.4).

    Parameters
    ----------
    eps_elements : numpy.ndarray, shape (..., n_el, 4)
        (eps_x, k_x, k_y, k_z) per element (-, 1/m).

    Returns
    -------
    numpy.ndarray, shape (..., n_el, 6)
        Twists per unit length.
    """
    xi = eps_elements @ _SELECT.T
    xi[..., 0] = xi[..., 0] + 1.0
    return xi


# ---------------------------------------------------------------------------------------------------------------
# Model description
# ---------------------------------------------------------------------------------------------------------------
SECTION_REQUIRED = ("EA", "GJ", "EI_flat", "EI_edge", "mass_per_length")
SECTION_OPTIONAL = ("i_xx", "i_yy", "i_zz", "cg", "inertia_axis", "source", "note")
#: where a section's i_xx, i_yy, i_zz are taken about (the ``inertia_axis`` key; default the mass centre)
INERTIA_AXES = ("mass_centre", "reference_axis")
MEMBER_KEYS = ("name", "section", "n_elements", "start", "end", "length", "direction", "leading_edge",
               "twist_deg", "parent", "parent_node", "initial_strain", "note", "source")
MASS_KEYS = ("member", "node", "mass", "offset", "inertia", "name", "note", "source")
MODEL_KEYS = ("sections", "members", "lumped_masses", "n_gauss", "stiffness_damping", "name", "note", "source",
              "units", "aero", "strip_section")   # the strips, read by aselib.aero.strip.model_from_dict


@dataclass(frozen=True)
class Section:
    """Cross-section properties (SI): stiffnesses, mass per length, mass moments of inertia per length.

    The inertias ``i_xx`` (torsion), ``i_yy`` (flatwise rotation), ``i_zz`` (edgewise rotation) are about the
    section's **mass centre**, which sits at ``cg = (y, z)`` from the reference axis in the local frame;
    :meth:`inertia6` moves them to the reference axis by the parallel-axis theorem. Data published about the
    reference (elastic) axis, as many wing tables give the torsional inertia, are entered in a model file with
    ``inertia_axis: reference_axis`` and converted on load by :func:`inertia_about_mass_centre`.

    Attributes
    ----------
    name : str
        Section name in the model file.
    EA : float
        Extensional stiffness, N.
    GJ : float
        Torsional stiffness, N m^2.
    EI_flat : float
        Flatwise (out-of-plane, about local w_y) bending stiffness, N m^2.
    EI_edge : float
        Edgewise (in-plane, about local w_z) bending stiffness, N m^2.
    mass_per_length : float
        Mass per unit length, kg/m.
    i_xx, i_yy, i_zz : float
        Mass moments of inertia per length about the mass centre, kg m (i_yy, i_zz default 0).
    cg : tuple of float
        Offset (y, z) of the mass centre from the reference axis in the local frame, m. Default (0, 0).
    """

    name: str
    EA: float
    GJ: float
    EI_flat: float
    EI_edge: float
    mass_per_length: float
    i_xx: float
    i_yy: float = 0.0
    i_zz: float = 0.0
    cg: tuple[float, float] = (0.0, 0.0)

    def stiffness(self) -> np.ndarray:
        """The section's 4x4 stiffness matrix D_e = diag(EA, GJ, EI_flat, EI_edge) for strains (eps_x, k_x, k_y, k_z).

        Returns
        -------
        numpy.ndarray, shape (4, 4)
            D_e (N, N m^2).
        """
        return np.diag([self.EA, self.GJ, self.EI_flat, self.EI_edge])

    def inertia6(self) -> np.ndarray:
        """Body-frame 6x6 inertia per unit length at the reference axis (twist order v, w).

        Returns
        -------
        numpy.ndarray, shape (6, 6)
            :func:`rigid_inertia6` of the mass per length at `cg` with the mass-centre inertias (kg/m, kg, kg m).
        """
        c = np.array([0.0, self.cg[0], self.cg[1]])
        I_cg = np.diag([self.i_xx, self.i_yy, self.i_zz])
        return rigid_inertia6(self.mass_per_length, c, I_cg)


def inertia_about_mass_centre(mass_per_length: float, cg, i_xx: float, i_yy: float, i_zz: float):
    """Section inertias about the reference axis moved to the mass centre (parallel-axis theorem).

    Parameters
    ----------
    mass_per_length : float
        Section mass per unit length (kg/m).
    cg : (float, float)
        Offset (y, z) of the mass centre from the reference axis in the local frame (m).
    i_xx, i_yy, i_zz : float
        Mass moments of inertia per length about the local x, y, z axes through the reference axis (kg m).

    Returns
    -------
    tuple of float
        ``(i_xx, i_yy, i_zz)`` about parallel axes through the mass centre:
        ``i_xx - m (y^2 + z^2)``, ``i_yy - m z^2``, ``i_zz - m y^2``.

    Raises
    ------
    ValueError
        When an inertia about the reference axis is smaller than the mass centre's offset allows.
    """
    y, z = (float(c) for c in cg)
    m = float(mass_per_length)
    out = (i_xx - m * (y * y + z * z), i_yy - m * z * z, i_zz - m * y * y)
    for name, value, given in zip(("i_xx", "i_yy", "i_zz"), out, (i_xx, i_yy, i_zz)):
        if value < -1e-12 * max(1.0, abs(given)):
            raise ValueError(f"{name} = {given} about the reference axis is less than the parallel-axis term of the "
                             f"mass centre's offset {cg} (it would be {value:.6g} about the mass centre)")
    return tuple(max(v, 0.0) for v in out)


def rigid_inertia6(mass: float, offset, inertia_cg) -> np.ndarray:
    """6x6 body inertia of a rigid body of `mass` at `offset` from the frame origin, inertia_cg about its centre.

    [[m I, -m c^], [m c^, I_cg - m c^ c^]] for twists (v, w), c = offset.

    Parameters
    ----------
    mass : float
        Mass, kg (or kg/m for a section).
    offset : array_like, shape (3,)
        Position of its centre in the frame, m.
    inertia_cg : array_like, shape (3, 3)
        Inertia tensor about its centre, kg m^2 (or kg m per length).

    Returns
    -------
    numpy.ndarray, shape (6, 6)
        The spatial inertia about the frame origin.
    """
    c = hat(np.asarray(offset, dtype=float))
    out = np.zeros((6, 6))
    out[:3, :3] = mass * np.eye(3)
    out[:3, 3:] = -mass * c
    out[3:, :3] = mass * c
    out[3:, 3:] = np.asarray(inertia_cg, dtype=float) - mass * c @ c
    return out


@dataclass(frozen=True)
class PointLoad:
    """A force and moment at a node: dead (base-frame components) or follower (node-frame components).

    Attributes
    ----------
    member : str
        Member name.
    node : int
        Node index on the member (0 = member start).
    force : tuple of float
        Force, N. Default zero.
    moment : tuple of float
        Moment, N m. Default zero.
    follower : bool
        True: components in the node's frame (turning with it); False: base-frame components. Default False.
    """

    member: str
    node: int
    force: tuple = (0.0, 0.0, 0.0)
    moment: tuple = (0.0, 0.0, 0.0)
    follower: bool = False


@dataclass(frozen=True)
class Loads:
    """External structural loads: point loads and a gravity vector.

    Attributes
    ----------
    point_loads : tuple of PointLoad
        Point loads. Default none.
    gravity : tuple of float
        Gravitational acceleration in the base frame, m/s^2. Default zero.
    """

    point_loads: tuple[PointLoad, ...] = ()
    gravity: tuple = (0.0, 0.0, 0.0)


@dataclass
class Kinematics:
    """Frames and body-twist Jacobians at the model's stations (Gauss points, nodes, element midpoints).

    With a batch of strain vectors both carry a leading batch axis.

    Attributes
    ----------
    H : numpy.ndarray, shape (..., n_stations, 4, 4)
        H[k] is the 4x4 frame of station k in the base frame.
    J : numpy.ndarray, shape (..., n_stations, 6, n_columns)
        J[k] maps strain rates (and base twist components, if asked) to the station's body twist (v_b, w_b)
        (velocity of the reference point and angular velocity, both in the station frame).
    """

    H: np.ndarray
    J: np.ndarray

    @property
    def R(self):
        """Rotation matrices of the station frames, H[..., :3, :3]."""
        return self.H[..., :3, :3]

    @property
    def p(self):
        """Positions of the stations in the base frame (m), H[..., :3, 3]."""
        return self.H[..., :3, 3]


@dataclass
class StaticSolution:
    """A converged static solution of :meth:`StrainBeam.static_solution`.

    Attributes
    ----------
    eps : numpy.ndarray, shape (n_strains,)
        Equilibrium strains.
    iterations : int
        Total Newton iterations over all load steps.
    residual_norm : float
        Norm of the final residual.
    load_steps : int
        Number of load steps used.
    """
    eps: np.ndarray
    iterations: int
    residual_norm: float
    load_steps: int


@dataclass
class Modes:
    """Modes about a (possibly deformed) state.

    Attributes
    ----------
    frequencies : numpy.ndarray, shape (n_modes,)
        Angular frequencies, rad/s, ascending (negative for an unstable, negative-stiffness mode: sign(w^2) sqrt|w^2|).
    shapes : numpy.ndarray, shape (n_strains, n_modes)
        Strain shapes (columns).
    node_displacements : numpy.ndarray, shape (n_modes, n_nodes, 6)
        Nodal translation and rotation of each shape, base frame.
    """

    frequencies: np.ndarray
    shapes: np.ndarray
    node_displacements: np.ndarray      # (n_modes, n_nodes, 6): translation (base frame) and rotation (base frame)


@dataclass
class Simulation:
    """A nonlinear time history of :meth:`StrainBeam.simulate`.

    Attributes
    ----------
    t : numpy.ndarray, shape (n_t,)
        Times, s.
    eps : numpy.ndarray, shape (n_t, n_strains)
        Strains.
    eps_dot : numpy.ndarray, shape (n_t, n_strains)
        Strain rates, 1/s.
    n_rhs : int
        Number of right-hand-side evaluations.
    """
    t: np.ndarray
    eps: np.ndarray          # (n_t, n)
    eps_dot: np.ndarray      # (n_t, n)
    n_rhs: int


class StrainBeam:
    """A structure of members (chains of constant-strain elements), built from a data dict (see :meth:`from_dict`).

    Strain vector: element-major, (eps_x, k_x, k_y, k_z) per element, members in the order given. The base frame
    is the clamp (a clamped wing) or, in later stages, the body frame B.

    Parameters
    ----------
    sections : dict of str to Section
        Cross-sections by name.
    members : list of dict
        Member descriptions (keys `MEMBER_KEYS`; see :meth:`from_dict`), parents before children.
    lumped_masses : list of dict, optional
        Lumped masses ``{member, node, mass, [offset, inertia, name]}`` (SI).
    n_gauss : int, optional
        Gauss points per element for the distributed mass, 1..8. Default 3.
    stiffness_damping : float, optional
        Stiffness-proportional damping coefficient, s (C = stiffness_damping K); >= 0. Default 0.
    name : str, optional
        Model name. Default ``"beam"``.

    Raises
    ------
    ValueError
        For n_gauss outside 1..8, negative damping, or an invalid member or lumped mass (unknown key, unknown
        section or parent, zero length, leading edge along the axis, a start off the parent's node, ...).
    """

    def __init__(self, sections: dict[str, Section], members: list[dict], lumped_masses: list[dict] | None = None,
                 n_gauss: int = 3, stiffness_damping: float = 0.0, name: str = "beam"):
        if n_gauss < 1 or n_gauss > 8:
            raise ValueError(f"n_gauss must be in 1..8, got {n_gauss}")
        if stiffness_damping < 0:
            raise ValueError(f"stiffness_damping must be >= 0, got {stiffness_damping}")
        self.name = name
        self.sections = dict(sections)
        self.n_gauss = int(n_gauss)
        self.stiffness_damping = float(stiffness_damping)
        self._build_members(members)
        self._build_stations()
        self._build_masses(lumped_masses or [])
        self._K = linalg.block_diag(*[self.elem_length[e] * self.elem_D[e] for e in range(self.n_elements)])
        self._column_cache: dict = {}           # Jacobian column maps of `kinematics`, by (free, base_components)

    # -- construction -----------------------------------------------------------------------------------------
    @classmethod
    def from_dict(cls, data: dict) -> "StrainBeam":
        """Build a beam from a model dictionary (values may be numbers, in SI, or {value, unit, source} dicts).

        The dictionary: {sections: {name: {EA, GJ, EI_flat, EI_edge, mass_per_length, [i_xx, i_yy, i_zz, cg,
        inertia_axis]}}, members: [{name, section, n_elements, start, end | length+direction, [leading_edge, twist_deg,
        parent, parent_node, initial_strain]}], lumped_masses: [{member, node, mass, [offset, inertia]}], [n_gauss,
        stiffness_damping, name]}. ``i_xx`` defaults to i_yy + i_zz; with ``inertia_axis: reference_axis`` the inertias
        are converted to the mass centre (:func:`inertia_about_mass_centre`). A ``{value, unit}`` entry is converted
        to SI by :func:`aselib.datafile.value_in_si`.

        Parameters
        ----------
        data : dict
            The model description.

        Returns
        -------
        StrainBeam
            The model.

        Raises
        ------
        TypeError
            If `data` is not a dict.
        ValueError
            For unknown keys, missing sections or members, a missing or non-positive section property, negative
            inertias, a bad ``cg`` or ``inertia_axis``, or anything :class:`StrainBeam` refuses.
        aselib.datafile.DataFileError
            For an entry with an unknown unit.
        """
        if not isinstance(data, dict):
            raise TypeError(f"model data must be a dict, got {type(data).__name__}")
        unknown = set(data) - set(MODEL_KEYS)
        if unknown:
            raise ValueError(f"unknown model key(s) {sorted(unknown)}; allowed: {MODEL_KEYS}")
        for key in ("sections", "members"):
            if key not in data or not data[key]:
                raise ValueError(f"model data has no {key!r}")
        sections = {}
        for sname, sdata in data["sections"].items():
            if not isinstance(sdata, dict):
                raise ValueError(f"section {sname!r} must be a mapping of properties")
            unknown = set(sdata) - set(SECTION_REQUIRED) - set(SECTION_OPTIONAL)
            if unknown:
                raise ValueError(f"section {sname!r}: unknown propert(y/ies) {sorted(unknown)}")
            missing = [k for k in SECTION_REQUIRED if k not in sdata]
            if missing:
                raise ValueError(f"section {sname!r} is missing propert(y/ies) {missing}")
            vals = {k: float(value_in_si(sdata[k])) for k in SECTION_REQUIRED}
            for k, v in vals.items():
                if not np.isfinite(v) or v < 0 or (k != "mass_per_length" and v == 0):
                    raise ValueError(f"section {sname!r}: {k} must be finite and positive, got {v}")
            i_yy = float(value_in_si(sdata.get("i_yy", 0.0)))
            i_zz = float(value_in_si(sdata.get("i_zz", 0.0)))
            i_xx = float(value_in_si(sdata.get("i_xx", i_yy + i_zz)))
            cg = tuple(float(c) for c in value_in_si(sdata.get("cg", (0.0, 0.0))))
            if len(cg) != 2:
                raise ValueError(f"section {sname!r}: cg must be (y, z), got {cg}")
            if min(i_xx, i_yy, i_zz) < 0:
                raise ValueError(f"section {sname!r}: inertias must be >= 0")
            axis = value_in_si(sdata.get("inertia_axis", "mass_centre"))
            if axis not in INERTIA_AXES:
                raise ValueError(f"section {sname!r}: inertia_axis must be one of {INERTIA_AXES}, got {axis!r}")
            if axis == "reference_axis":
                try:
                    i_xx, i_yy, i_zz = inertia_about_mass_centre(vals["mass_per_length"], cg, i_xx, i_yy, i_zz)
                except ValueError as exc:
                    raise ValueError(f"section {sname!r}: {exc}") from None
            sections[sname] = Section(sname, i_xx=i_xx, i_yy=i_yy, i_zz=i_zz, cg=cg, **vals)
        return cls(sections, list(data["members"]), list(data.get("lumped_masses") or []),
                   n_gauss=int(value_in_si(data.get("n_gauss", 3))),
                   stiffness_damping=float(value_in_si(data.get("stiffness_damping", 0.0))),
                   name=str(data.get("name", "beam")))

    @classmethod
    def from_yaml(cls, path) -> "StrainBeam":
        """Build a beam from a YAML model file (see :meth:`from_dict` for its content).

        Parameters
        ----------
        path : str or pathlib.Path
            The model file.

        Returns
        -------
        StrainBeam
            The model.

        Raises
        ------
        aselib.datafile.DataFileError
            If the file is missing, not valid YAML or not a mapping (:func:`aselib.datafile.read_yaml`).
        ValueError
            If :meth:`from_dict` refuses it.
        """
        return cls.from_dict(read_yaml(path))

    def _build_members(self, members):
        self.members: list[str] = []
        self.member_elements: dict[str, np.ndarray] = {}
        elem_length, elem_D, elem_section, elem_parent, elem_G, elem_eps0 = [], [], [], [], [], []
        frames_end_node = {}        # member -> list of undeformed node frames
        for index, m in enumerate(members):
            if not isinstance(m, dict):
                raise ValueError(f"member #{index} must be a mapping")
            name = m.get("name", f"member{index}")
            unknown = set(m) - set(MEMBER_KEYS)
            if unknown:
                raise ValueError(f"member {name!r}: unknown key(s) {sorted(unknown)}")
            if name in self.member_elements:
                raise ValueError(f"member {name!r} is defined twice")
            if "section" not in m:
                raise ValueError(f"member {name!r} has no section")
            sec = self.sections.get(m["section"])
            if sec is None:
                raise ValueError(f"member {name!r}: unknown section {m['section']!r} "
                                 f"(known: {sorted(self.sections)})")
            n_el = int(value_in_si(m.get("n_elements", 0)))
            if n_el < 1:
                raise ValueError(f"member {name!r}: n_elements must be >= 1, got {n_el}")
            parent = m.get("parent")
            if parent is not None:
                if parent not in self.member_elements:
                    raise ValueError(f"member {name!r}: parent {parent!r} is not defined before it "
                                     "(list parents first)")
                pn = int(value_in_si(m.get("parent_node", len(self.member_elements[parent]))))
                if not 0 <= pn <= len(self.member_elements[parent]):
                    raise ValueError(f"member {name!r}: parent_node {pn} outside 0..{len(self.member_elements[parent])}"
                                     f" of member {parent!r}")
                H_attach = frames_end_node[parent][pn]
                default_start = H_attach[:3, 3]
            else:
                pn = None
                H_attach = np.eye(4)
                default_start = np.zeros(3)
            start = np.asarray(value_in_si(m.get("start", default_start)), dtype=float)
            if start.shape != (3,):
                raise ValueError(f"member {name!r}: start must have 3 components")
            if parent is not None and np.linalg.norm(start - default_start) > 1e-9 * (1 + np.linalg.norm(start)):
                raise ValueError(f"member {name!r}: start {start.tolist()} is not at node {pn} of its parent "
                                 f"{parent!r} ({default_start.tolist()}): inconsistent members")
            if "end" in m:
                if "length" in m or "direction" in m:
                    raise ValueError(f"member {name!r}: give either end or length+direction, not both")
                axis = np.asarray(value_in_si(m["end"]), dtype=float) - start
                length = float(np.linalg.norm(axis))
            elif "length" in m:
                length = float(value_in_si(m["length"]))
                axis = np.asarray(value_in_si(m.get("direction", (1.0, 0.0, 0.0))), dtype=float)
            else:
                raise ValueError(f"member {name!r}: needs end or length")
            if not np.isfinite(length) or length <= 0 or np.linalg.norm(axis) == 0:
                raise ValueError(f"member {name!r} has zero length (zero-length elements)")
            x = axis / np.linalg.norm(axis)
            hint = np.asarray(value_in_si(m.get("leading_edge", (0.0, 1.0, 0.0))), dtype=float)
            y = hint - (hint @ x) * x
            if np.linalg.norm(y) < 1e-8:
                raise ValueError(f"member {name!r}: leading_edge direction is parallel to the member axis")
            y /= np.linalg.norm(y)
            z = np.cross(x, y)
            R0 = np.column_stack([x, y, z])
            twist = math.radians(float(value_in_si(m.get("twist_deg", 0.0))))
            ct, st = math.cos(twist), math.sin(twist)
            R0 = R0 @ np.array([[1, 0, 0], [0, ct, -st], [0, st, ct]])
            H0 = np.eye(4)
            H0[:3, :3] = R0
            H0[:3, 3] = start
            G_first = np.linalg.inv(H_attach) @ H0
            eps0 = np.asarray(value_in_si(m.get("initial_strain", (0.0, 0.0, 0.0, 0.0))), dtype=float)
            if eps0.shape != (4,):
                raise ValueError(f"member {name!r}: initial_strain must be (eps_x, k_x, k_y, k_z)")
            le = length / n_el
            first = len(elem_length)
            parent_elem = -1
            if parent is not None:
                pe = self.member_elements[parent]
                parent_elem = (int(pe[pn - 1]), 1.0) if pn > 0 else (int(pe[0]), 0.0)
            node_frames = [H0]
            step = se3_exp(le * strains_to_twists(eps0[None, :])[0])
            for k in range(n_el):
                elem_length.append(le)
                elem_D.append(sec.stiffness())
                elem_section.append(sec)
                elem_eps0.append(eps0)
                if k == 0:
                    elem_parent.append(parent_elem)
                    elem_G.append(G_first)
                else:
                    elem_parent.append((first + k - 1, 1.0))
                    elem_G.append(np.eye(4))
                node_frames.append(node_frames[-1] @ step)
            frames_end_node[name] = node_frames
            self.member_elements[name] = np.arange(first, first + n_el)
            self.members.append(name)
        self.n_elements = len(elem_length)
        self.n_strains = 4 * self.n_elements
        self.elem_length = np.array(elem_length)
        self.elem_D = np.array(elem_D)
        self.elem_section = elem_section
        self.elem_parent = elem_parent
        self.elem_G = np.array(elem_G)
        self.eps0 = np.concatenate(elem_eps0)
        # ancestors (strains that move an element's start frame)
        anc = np.zeros((self.n_elements, self.n_elements), dtype=bool)
        for e in range(self.n_elements):
            par = self.elem_parent[e]
            if par != -1:
                pe, frac = par
                anc[e] = anc[pe]
                if frac == 1.0:
                    anc[e, pe] = True
                else:           # attached at the start of pe: pe's own strains do not move it
                    pass
        self._anc = anc
        self._anc_cols = np.repeat(anc, 4, axis=1)
        # the member tree as arrays for the compiled kernel: parent element (-1: base) and where it attaches
        self._parent = np.array([-1 if par == -1 else par[0] for par in self.elem_parent], dtype=np.int64)
        self._parent_at_end = np.array([par != -1 and par[1] == 1.0 for par in self.elem_parent])

    def _build_stations(self):
        xg, wg = np.polynomial.legendre.leggauss(self.n_gauss)
        st_elem, st_s, st_w = [], [], []
        for e in range(self.n_elements):
            L = self.elem_length[e]
            for x, w in zip(xg, wg):
                st_elem.append(e)
                st_s.append(0.5 * L * (1 + x))
                st_w.append(0.5 * L * w)
        self.gauss = slice(0, len(st_elem))
        # nodes: per member, node 0 at the start of its first element, node k at the end of element k-1
        self.node_index: dict[tuple[str, int], int] = {}
        start = len(st_elem)
        for name in self.members:
            els = self.member_elements[name]
            self.node_index[(name, 0)] = len(st_elem)
            st_elem.append(int(els[0]))
            st_s.append(0.0)
            st_w.append(0.0)
            for k, e in enumerate(els):
                self.node_index[(name, k + 1)] = len(st_elem)
                st_elem.append(int(e))
                st_s.append(float(self.elem_length[e]))
                st_w.append(0.0)
        self.nodes = slice(start, len(st_elem))
        start = len(st_elem)
        for e in range(self.n_elements):
            st_elem.append(e)
            st_s.append(0.5 * self.elem_length[e])
            st_w.append(float(self.elem_length[e]))
        self.midpoints = slice(start, len(st_elem))
        self.st_elem = np.array(st_elem)
        self.st_s = np.array(st_s)
        self.st_w = np.array(st_w)
        self.n_stations = len(st_elem)
        # own-element strain columns per station
        self._own_cols = 4 * self.st_elem[:, None] + np.arange(4)[None, :]
        self._st_anc_cols = self._anc_cols[self.st_elem]

    def _build_masses(self, lumped):
        Mb = np.zeros((self.n_stations, 6, 6))
        for k in range(self.gauss.start, self.gauss.stop):
            Mb[k] = self.st_w[k] * self.elem_section[self.st_elem[k]].inertia6()
        self.lumped = []
        for index, lm in enumerate(lumped):
            if not isinstance(lm, dict):
                raise ValueError(f"lumped mass #{index} must be a mapping")
            label = lm.get("name", f"lumped mass #{index}")
            unknown = set(lm) - set(MASS_KEYS)
            if unknown:
                raise ValueError(f"{label}: unknown key(s) {sorted(unknown)}")
            for key in ("member", "node", "mass"):
                if key not in lm:
                    raise ValueError(f"{label}: missing {key!r}")
            key = (lm["member"], int(value_in_si(lm["node"])))
            if key not in self.node_index:
                raise ValueError(f"{label}: no node {key[1]} on member {key[0]!r}")
            mass = float(value_in_si(lm["mass"]))
            if not np.isfinite(mass) or mass < 0:
                raise ValueError(f"{label}: mass must be >= 0, got {mass}")
            offset = np.asarray(value_in_si(lm.get("offset", (0.0, 0.0, 0.0))), dtype=float)
            inertia = np.asarray(value_in_si(lm.get("inertia", np.zeros(3))), dtype=float)
            if inertia.shape == (3,):
                inertia = np.diag(inertia)
            if offset.shape != (3,) or inertia.shape != (3, 3):
                raise ValueError(f"{label}: offset must have 3 components and inertia 3 or 3x3")
            Mb[self.node_index[key]] += rigid_inertia6(mass, offset, inertia)
            self.lumped.append((key, mass))
        self._Mb = Mb
        self._mass_stations = np.nonzero(np.abs(Mb).sum(axis=(1, 2)) > 0)[0]

    # -- properties ---------------------------------------------------------------------------------------------
    @property
    def mass_stations(self) -> np.ndarray:
        """Indices of the stations that carry mass (Gauss points of sections with mass, nodes with lumped masses):
        the stations the mass matrix and the gravity loads are summed over. Integer array, ascending."""
        return self._mass_stations

    @property
    def member_tree(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The member tree as arrays, for compiled kernels outside this module (e.g. a whole-model residual).

        Returns
        -------
        parent : numpy.ndarray of int64, shape (n_elements,)
            Each element's parent element, -1 at the base.
        parent_at_end : numpy.ndarray of bool, shape (n_elements,)
            Whether the element attaches at its parent's end (else at its start, where the parent's own strains
            do not move it).
        ancestors : numpy.ndarray of bool, shape (n_elements, n_elements)
            ``ancestors[e, a]``: element a's strains move element e.
        """
        return self._parent, self._parent_at_end, self._anc

    def jacobian_columns(self, free, base_components) -> tuple[np.ndarray, np.ndarray]:
        """Where each strain and base twist goes in the Jacobians of :meth:`kinematics` (checked and memoised).

        Parameters
        ----------
        free : array_like of int or None
            The strains kept as coordinates, in column order; None keeps all.
        base_components : array_like of int
            The base-frame twist components (0..5) appended after the strains.

        Returns
        -------
        columns : numpy.ndarray of int64, shape (n_strains,)
            Output column of every strain, -1 if left out.
        base : numpy.ndarray of int64
            The base-frame twist components.

        Raises
        ------
        ValueError
            If the free strains are not distinct integer indices of this beam, or a base component is outside 0..5.
        """
        return self._jacobian_columns(free, base_components)

    @property
    def station_inertias(self) -> np.ndarray:
        """Spatial inertia of every station, shape (n_stations, 6, 6), twist order (v, w): the section's inertia
        times its Gauss weight at a Gauss point, plus the lumped masses at a node (:func:`rigid_inertia6`, about the
        station's reference point in its local axes); zero at a station without mass. kg, kg m, kg m^2."""
        return self._Mb

    @property
    def stiffness_matrix(self) -> np.ndarray:
        """K = blockdiag(L_e diag(EA, GJ, EI_flat, EI_edge)) (strain energy 1/2 (eps-eps0)^T K (eps-eps0))."""
        return self._K

    @property
    def damping_matrix(self) -> np.ndarray:
        """Structural damping matrix C = stiffness_damping * K."""
        return self.stiffness_damping * self._K

    def total_mass(self) -> float:
        """Total mass of the structure and its lumped masses.

        Returns
        -------
        float
            Mass, kg.
        """
        return float(self._Mb[:, 0, 0].sum())

    def node(self, member: str, node: int) -> int:
        """Station index of a member's node (0 = member start).

        Parameters
        ----------
        member : str
            Member name.
        node : int
            Node index on the member, 0..n_elements.

        Returns
        -------
        int
            Index into the station arrays (e.g. of :class:`Kinematics`).

        Raises
        ------
        KeyError
            If the member has no such node.
        """
        try:
            return self.node_index[(member, int(node))]
        except KeyError:
            raise KeyError(f"no node {node} on member {member!r}") from None

    def strain_index(self, member: str, element: int, component: str | int) -> int:
        """Index in the strain vector of one strain component of one element.

        Parameters
        ----------
        member : str
            Member name.
        element : int
            Element index within the member.
        component : {"eps_x", "k_x", "k_y", "k_z"} or int
            Strain component, by name or index 0..3.

        Returns
        -------
        int
            Index into the strain vector.

        Raises
        ------
        KeyError
            For an unknown member or component name.
        """
        comps = {"eps_x": 0, "k_x": 1, "k_y": 2, "k_z": 3}
        c = comps[component] if isinstance(component, str) else int(component)
        return 4 * int(self.member_elements[member][element]) + c

    def _check_eps(self, eps):
        eps = np.asarray(eps)
        if eps.shape != (self.n_strains,):
            raise ValueError(f"strain vector must have {self.n_strains} entries, got shape {eps.shape}")
        return eps

    # -- kinematics ---------------------------------------------------------------------------------------------
    def _check_batch(self, eps):
        eps = np.asarray(eps)
        if eps.shape[-1:] != (self.n_strains,) or eps.ndim > 2:
            raise ValueError(f"strain vector must have {self.n_strains} entries, got shape {eps.shape}")
        return eps

    def element_frames(self, eps):
        """Twists, start frames and the spatial strain Jacobian of whole elements.

        Parameters
        ----------
        eps : array_like, shape (n_strains,) or (B, n_strains)
            Strains; may carry one leading batch axis (complex allowed).

        Returns
        -------
        xi : numpy.ndarray, shape (..., n_el, 6)
            Twists per unit length.
        H_start : numpy.ndarray, shape (..., n_el, 4, 4)
            Frame at the start of each element.
        Zall : numpy.ndarray, shape (..., 6, n_strains)
            Spatial strain Jacobian of the elements (each element's block Ad_{H_start} J_l L_e).

        Raises
        ------
        ValueError
            If the strain vector has the wrong length.
        """
        eps = self._check_batch(eps)
        batch = eps.shape[:-1]
        xi = strains_to_twists(eps.reshape(batch + (self.n_elements, 4)))
        Lxi = self.elem_length[:, None] * xi
        E = se3_exp(Lxi)
        Jl = se3_left_jacobian(Lxi)
        H_start = np.empty(batch + (self.n_elements, 4, 4), dtype=E.dtype)
        H_end = np.empty_like(H_start)
        eye = np.broadcast_to(np.eye(4), batch + (4, 4))
        for e in range(self.n_elements):
            par = self.elem_parent[e]
            if par == -1:
                base = eye
            else:
                base = H_end[..., par[0], :, :] if par[1] == 1.0 else H_start[..., par[0], :, :]
            H_start[..., e, :, :] = base @ self.elem_G[e]
            H_end[..., e, :, :] = H_start[..., e, :, :] @ E[..., e, :, :]
        Z = adjoint(H_start) @ Jl @ (self.elem_length[:, None, None] * _SELECT)      # (..., n_el, 6, 4)
        Zall = np.swapaxes(Z, -3, -2).reshape(batch + (6, self.n_strains))
        return xi, H_start, Zall

    def kinematics(self, eps, stations=None, free=None, base_components=()) -> Kinematics:
        """Frames and body-twist Jacobians at the stations (all by default; or an index array / slice).

        Complex eps is allowed (complex-step derivatives); eps may carry one leading batch axis, then H and J do.
        J's columns are the strain rates `free` (all strains by default), then, for a beam whose base frame moves, the
        components `base_components` of the base frame's body twist: a station's body twist is
        J (eps_dot[free], beta[base_components]), the base part being Ad_{H^-1} beta. Computed by the compiled kernel
        aselib.structures._strain_kernels.station_kinematics (the same closed forms as :meth:`kinematics_reference`,
        tested against it).

        Parameters
        ----------
        eps : array_like, shape (n_strains,) or (B, n_strains)
            Strains (complex allowed).
        stations : array_like of int or slice, optional
            Stations to evaluate; default all.
        free : array_like of int, optional
            Distinct strain indices giving J's columns, in this order; default all strains.
        base_components : sequence of int, optional
            Indices into (v_x, v_y, v_z, w_x, w_y, w_z) of the base twist appended as columns. Default none.

        Returns
        -------
        Kinematics
            H and J at the chosen stations.

        Raises
        ------
        ValueError
            For a strain vector of the wrong length, invalid `free` indices or base components outside 0..5.
        """
        eps = self._check_batch(eps)
        idx = np.arange(self.n_stations)[stations] if stations is not None else np.arange(self.n_stations)
        columns, base = self._jacobian_columns(free, base_components)
        dtype = np.result_type(eps, float)
        flat = np.ascontiguousarray(eps.reshape(-1, self.n_strains), dtype=dtype)
        n_cols = int(np.sum(columns >= 0)) + len(base)
        H = np.empty((flat.shape[0], len(idx), 4, 4), dtype=dtype)
        J = np.zeros((flat.shape[0], len(idx), 6, n_cols), dtype=dtype)
        station_kinematics(flat, self.elem_length, self._parent, self._parent_at_end,
                           self.elem_G.astype(dtype, copy=False), self._anc, self.st_elem[idx], self.st_s[idx],
                           _KERNEL_SERIES, _SERIES_LIMIT, columns, base, H, J)
        shape = eps.shape[:-1]
        return Kinematics(H.reshape(shape + H.shape[1:]), J.reshape(shape + J.shape[1:]))

    def _jacobian_columns(self, free, base_components):
        """(output column of every strain, -1 if left out; base-frame twist components) for `kinematics`
        (memoised: the checks cost more than the compiled kinematics of a small model)."""
        key = (None if free is None else np.asarray(free).tobytes(), tuple(np.asarray(base_components).ravel()))
        if key not in self._column_cache:
            self._column_cache[key] = self._check_jacobian_columns(free, base_components)
        return self._column_cache[key]

    def _check_jacobian_columns(self, free, base_components):
        columns = np.full(self.n_strains, -1, dtype=np.int64)
        chosen = np.arange(self.n_strains) if free is None else np.asarray(free)
        if chosen.ndim != 1 or (chosen.size and not np.issubdtype(chosen.dtype, np.integer)) or \
                np.any((chosen < 0) | (chosen >= self.n_strains)) or len(np.unique(chosen)) != len(chosen):
            raise ValueError(f"free strains must be distinct integer indices below {self.n_strains}, got {free!r}")
        columns[chosen.astype(np.int64)] = np.arange(len(chosen))
        base = np.asarray(base_components).reshape(-1)
        if (base.size and not np.issubdtype(base.dtype, np.integer)) or np.any((base < 0) | (base > 5)):
            raise ValueError(f"base-frame twist components must be in 0..5, got {base_components!r}")
        return columns, base.astype(np.int64)

    def kinematics_reference(self, eps, stations=None, free=None, base_components=()) -> Kinematics:
        """:meth:`kinematics` by vectorised numpy: the reference the compiled kernel is tested against.

        The readable statement of the closed forms; several times slower on small models, where the time goes to
        array-call overhead.

        Parameters
        ----------
        eps : array_like, shape (n_strains,) or (B, n_strains)
            Strains (complex allowed).
        stations : array_like of int or slice, optional
            Stations to evaluate; default all.
        free : array_like of int, optional
            Strain indices giving J's columns; default all.
        base_components : sequence of int, optional
            Base twist components appended as columns. Default none.

        Returns
        -------
        Kinematics
            H and J at the chosen stations.

        Raises
        ------
        ValueError
            As :meth:`kinematics`.
        """
        xi, H_start, Zall = self.element_frames(eps)
        idx = np.arange(self.n_stations)[stations] if stations is not None else np.arange(self.n_stations)
        e = self.st_elem[idx]
        s = self.st_s[idx]
        sxi = s[:, None] * xi[..., e, :]
        Hs = H_start[..., e, :, :]
        H = Hs @ se3_exp(sxi)
        own = adjoint(Hs) @ se3_left_jacobian(sxi) @ (s[:, None, None] * _SELECT)
        Js = Zall[..., None, :, :] * self._st_anc_cols[idx][:, None, :]
        cols = self._own_cols[idx]
        rows = np.arange(len(idx))[:, None]
        if Js.ndim == 3:
            Js[rows, :, cols] = np.swapaxes(own, -1, -2)
        else:
            # advanced indices split by a slice: the indexed view has shape (n_st, 4, batch, 6)
            Js[:, rows, :, cols] = np.swapaxes(own, -1, -2).transpose(1, 2, 0, 3)
        J = adjoint_inverse(H) @ Js
        columns, base = self._jacobian_columns(free, base_components)
        J = np.concatenate([J[..., np.argsort(columns)[np.sum(columns < 0):]], adjoint_inverse(H)[..., base]],
                           axis=-1)
        return Kinematics(H, J)

    def node_frames(self, eps) -> np.ndarray:
        """Frames of all nodes (members in order, node 0 first).

        Parameters
        ----------
        eps : array_like, shape (n_strains,)
            Strains.

        Returns
        -------
        numpy.ndarray, shape (n_nodes, 4, 4)
            Node frames in the base frame.
        """
        return self.kinematics(eps).H[self.nodes]

    def node_positions(self, eps) -> np.ndarray:
        """Positions of all nodes in the base frame.

        Parameters
        ----------
        eps : array_like, shape (n_strains,)
            Strains.

        Returns
        -------
        numpy.ndarray, shape (n_nodes, 3)
            Positions, m.
        """
        return self.kinematics(eps).H[self.nodes, :3, 3]

    # -- inertia ------------------------------------------------------------------------------------------------
    def mass_matrix(self, eps, kin: Kinematics | None = None) -> np.ndarray:
        """Generalised (consistent) mass matrix M(eps) = sum_k J_k^T M_b,k J_k over Gauss points and lumped masses.

        Parameters
        ----------
        eps : array_like, shape (n_strains,)
            Strains.
        kin : Kinematics, optional
            Precomputed :meth:`kinematics` at `eps` (all stations).

        Returns
        -------
        numpy.ndarray, shape (n_strains, n_strains)
            M(eps).
        """
        kin = kin or self.kinematics(eps)
        s = self._mass_stations
        J = kin.J[s]
        MJ = self._Mb[s] @ J
        return np.tensordot(J, MJ, axes=([0, 1], [0, 1]))

    def velocity_kinematics(self, eps, eps_dot):
        """Kinematics, body twists and the velocity-product accelerations by one complex-step evaluation.

        Parameters
        ----------
        eps : array_like, shape (n_strains,)
            Strains.
        eps_dot : array_like, shape (n_strains,)
            Strain rates, 1/s.

        Returns
        -------
        kin : Kinematics
            Frames and Jacobians at `eps` (real).
        eta : numpy.ndarray, shape (n_stations, 6)
            Body twists J eps_dot.
        bias : numpy.ndarray, shape (n_stations, 6)
            Jdot eps_dot (complex-step directional derivative, exact to round-off).

        Raises
        ------
        ValueError
            If the strain vector has the wrong length.
        """
        eps = self._check_eps(np.asarray(eps, dtype=float))
        eps_dot = np.asarray(eps_dot, dtype=float)
        kin_c = self.kinematics(eps + 1j * COMPLEX_STEP * eps_dot)
        kin = Kinematics(kin_c.H.real.copy(), kin_c.J.real.copy())
        eta = kin.J @ eps_dot
        bias = (kin_c.J.imag / COMPLEX_STEP) @ eps_dot
        return kin, eta, bias

    def inertial_terms(self, eps, eps_dot):
        """Mass matrix and the convective/gyroscopic generalised force h (M eps_ddot + h = ...).

        h = sum J^T (M_b Jdot eps_dot - ad_eta^T M_b eta) (module docstring).

        Parameters
        ----------
        eps : array_like, shape (n_strains,)
            Strains.
        eps_dot : array_like, shape (n_strains,)
            Strain rates, 1/s.

        Returns
        -------
        M : numpy.ndarray, shape (n_strains, n_strains)
            Mass matrix.
        h : numpy.ndarray, shape (n_strains,)
            Convective/gyroscopic generalised force.
        kin, eta, bias
            As returned by :meth:`velocity_kinematics`.
        """
        kin, eta, bias = self.velocity_kinematics(eps, eps_dot)
        s = self._mass_stations
        Mb = self._Mb[s]
        Meta = np.einsum("kab,kb->ka", Mb, eta[s])
        wrench = np.einsum("kab,kb->ka", Mb, bias[s]) - np.einsum("kba,kb->ka", ad_matrix(eta[s]), Meta)
        h = np.einsum("kai,ka->i", kin.J[s], wrench)
        M = np.tensordot(kin.J[s], Mb @ kin.J[s], axes=([0, 1], [0, 1]))
        return M, h, kin, eta, bias

    def energy(self, eps, eps_dot) -> tuple[float, float]:
        """Kinetic and strain energy.

        Parameters
        ----------
        eps : array_like, shape (n_strains,)
            Strains.
        eps_dot : array_like, shape (n_strains,)
            Strain rates, 1/s.

        Returns
        -------
        kinetic : float
            1/2 eps_dot^T M eps_dot, J.
        strain : float
            1/2 (eps - eps0)^T K (eps - eps0), J.
        """
        M = self.mass_matrix(eps)
        d = np.asarray(eps) - self.eps0
        return 0.5 * float(eps_dot @ M @ eps_dot), 0.5 * float(d @ self._K @ d)

    # -- loads --------------------------------------------------------------------------------------------------
    def generalized_force(self, eps, loads: Loads, kin: Kinematics | None = None) -> np.ndarray:
        """Generalised force of point loads (dead or follower) and gravity: Q = sum J^T (f_b, m_b).

        Parameters
        ----------
        eps : array_like, shape (n_strains,) or (B, n_strains)
            Strains; may carry a leading batch axis (then Q does). Complex allowed.
        loads : Loads
            Point loads and gravity.
        kin : Kinematics, optional
            Precomputed kinematics at all stations; by default only the loaded stations are computed.

        Returns
        -------
        numpy.ndarray, shape (..., n_strains)
            Q.

        Raises
        ------
        KeyError
            If a point load names a node that does not exist.
        """
        g = np.asarray(loads.gravity, dtype=float)
        has_g = bool(np.any(g != 0))
        load_nodes = [self.node(pl.member, pl.node) for pl in loads.point_loads]
        if kin is None:         # only the stations that carry loads
            need = np.unique(np.concatenate([self._mass_stations if has_g else np.zeros(0, int),
                                             np.array(load_nodes, dtype=int)])).astype(int)
            where = {int(k): i for i, k in enumerate(need)}
            kin = self.kinematics(eps, stations=need) if len(need) else None
        else:
            where = {k: k for k in range(self.n_stations)}
        batch = np.asarray(eps).shape[:-1]
        if kin is None:
            return np.zeros(batch + (self.n_strains,))
        J, R = kin.J, kin.R
        Q = np.zeros(J.shape[:-3] + (self.n_strains,), dtype=J.dtype)
        if has_g:
            s = np.array([where[int(k)] for k in self._mass_stations])
            gb = np.einsum("...kji,j->...ki", R[..., s, :, :], g)                  # R^T g
            w = np.einsum("kab,...kb->...ka", self._Mb[self._mass_stations][:, :, :3], gb)
            Q = Q + np.einsum("...kai,...ka->...i", J[..., s, :, :], w)
        for pl, node in zip(loads.point_loads, load_nodes):
            k = where[node]
            f = np.asarray(pl.force, dtype=float)
            m = np.asarray(pl.moment, dtype=float)
            Rk = R[..., k, :, :]
            if pl.follower:
                fb, mb = f, m
            else:
                fb = np.einsum("...ji,j->...i", Rk, f)
                mb = np.einsum("...ji,j->...i", Rk, m)
            Q = Q + np.einsum("...ai,...a->...i", J[..., k, :3, :], fb) \
                + np.einsum("...ai,...a->...i", J[..., k, 3:, :], mb)
        return Q

    # -- statics ------------------------------------------------------------------------------------------------
    def static_solution(self, loads: Loads | None = None, extra_force: Callable | None = None, eps_start=None,
                        load_steps: int = 1, tol: float = 1e-10, max_iter: int = 50, free=None) -> StaticSolution:
        """Newton solution of K (eps - eps0) = Q(eps), with load stepping and an exact (complex-step) tangent.

        Q covers follower and dead loads, gravity and an optional `extra_force` (e.g. steady aerodynamics); the Newton
        step is backtracked on the residual norm.

        Parameters
        ----------
        loads : Loads, optional
            Structural loads. Default none.
        extra_force : callable, optional
            ``extra_force(eps) -> Q``, a generalised force; must be complex-safe and accept a batch (B, n_strains).
        eps_start : array_like, shape (n_strains,), optional
            Starting strains (and the values held for strains not in `free`). Default eps0.
        load_steps : int, optional
            Number of equal load steps. Default 1.
        tol : float, optional
            Relative tolerance on the Newton increment. Default 1e-10.
        max_iter : int, optional
            Newton iterations allowed per load step. Default 50.
        free : array_like of int, optional
            Indices of the strains solved for, the others held at `eps_start` (e.g. rigid extension). Default all.

        Returns
        -------
        StaticSolution
            Equilibrium strains, iteration count, final residual norm.

        Raises
        ------
        RuntimeError
            Naming the load step when Newton does not converge (use more load_steps).
        ValueError
            If `eps_start` has the wrong length.
        """
        loads = loads or Loads()
        eps = self.eps0.copy() if eps_start is None else np.array(eps_start, dtype=float)
        self._check_eps(eps)
        free = np.arange(self.n_strains) if free is None else np.asarray(free, dtype=int)
        total_iter = 0

        def residual(e, lam):
            Q = self.generalized_force(e, loads)
            if extra_force is not None:
                Q = Q + extra_force(e)
            return ((e - self.eps0) @ self._K.T - lam * Q)[..., free]

        res_norm = float(np.linalg.norm(residual(eps, 1.0).real))
        if res_norm == 0.0:             # already in equilibrium (e.g. unloaded): no tangent needed
            return StaticSolution(eps, 0, 0.0, load_steps)
        for step in range(1, load_steps + 1):
            lam = step / load_steps
            for it in range(max_iter):
                r = residual(eps, lam).real
                T = self.tangent(lambda e: residual(e, lam), eps, columns=free)
                delta = np.zeros(self.n_strains)
                delta[free] = np.linalg.solve(T, -r)
                # backtracking on the residual norm
                alpha, r0 = 1.0, np.linalg.norm(r)
                while alpha > 1e-3:
                    trial = eps + alpha * delta
                    if np.linalg.norm(residual(trial, lam).real) <= (1 - 1e-4 * alpha) * r0 or r0 == 0:
                        break
                    alpha *= 0.5
                eps = trial
                total_iter += 1
                res_norm = float(np.linalg.norm(residual(eps, lam).real))
                scale = np.linalg.norm(self._K @ (eps - self.eps0)) + 1.0
                if alpha * np.linalg.norm(delta) < tol * (1 + np.linalg.norm(eps)) and res_norm < 1e-6 * scale:
                    break
            else:
                raise RuntimeError(f"static Newton did not converge in load step {step}/{load_steps} "
                                   f"(residual {res_norm:.3g}); use more load_steps")
        return StaticSolution(eps, total_iter, res_norm, load_steps)

    def tangent(self, residual: Callable, eps, chunk: int = 32, columns=None) -> np.ndarray:
        """d residual / d eps[columns] by complex step, exact to round-off.

        Parameters
        ----------
        residual : callable
            Complex-safe; accepts a batch (B, n_strains) of strain vectors and returns (B, m).
        eps : array_like, shape (n_strains,)
            The point of linearisation.
        chunk : int, optional
            Strain columns perturbed per call of `residual`. Default 32.
        columns : array_like of int, optional
            Strain indices to differentiate with respect to; default all.

        Returns
        -------
        numpy.ndarray, shape (m, len(columns))
            The Jacobian.
        """
        columns = np.arange(self.n_strains) if columns is None else np.asarray(columns, dtype=int)
        n = len(columns)
        eps = np.asarray(eps, dtype=float)
        cols = []
        for j0 in range(0, n, chunk):
            j1 = min(n, j0 + chunk)
            E = np.repeat(eps[None, :].astype(complex), j1 - j0, axis=0)
            E[np.arange(j1 - j0), columns[j0:j1]] += 1j * COMPLEX_STEP
            cols.append(np.asarray(residual(E)).imag / COMPLEX_STEP)
        return np.concatenate(cols, axis=0).T

    # -- modes --------------------------------------------------------------------------------------------------
    def modes(self, eps=None, loads: Loads | None = None, n_modes: int = 10) -> Modes:
        """Small vibrations about `eps`: M(eps) x'' + K_T x = 0, K_T = K - dQ/deps (load stiffness of the given loads).

        Parameters
        ----------
        eps : array_like, shape (n_strains,), optional
            The state; default eps0.
        loads : Loads, optional
            Loads whose stiffness enters K_T. Default none.
        n_modes : int, optional
            Number of modes returned (at most n_strains). Default 10.

        Returns
        -------
        Modes
            Frequencies sorted ascending (rad/s), strain shapes and nodal displacements.

        Raises
        ------
        ValueError
            If the strain vector has the wrong length.
        """
        eps = self.eps0.copy() if eps is None else self._check_eps(np.asarray(eps, dtype=float))
        loads = loads or Loads()
        M = self.mass_matrix(eps)
        if loads.point_loads or np.any(np.asarray(loads.gravity) != 0):
            KT = self.tangent(lambda e: (e - self.eps0) @ self._K.T - self.generalized_force(e, loads), eps)
        else:
            KT = self._K
        sym = np.allclose(KT, KT.T, rtol=1e-9, atol=1e-9 * np.abs(KT).max())
        if sym:
            w2, X = linalg.eigh(0.5 * (KT + KT.T), M)
        else:
            w2, X = linalg.eig(KT, M)
            order = np.argsort(w2.real)
            w2, X = w2[order].real, X[:, order].real
        n_modes = min(n_modes, len(w2))
        w2, X = w2[:n_modes], X[:, :n_modes]
        freq = np.sign(w2) * np.sqrt(np.abs(w2))
        kin = self.kinematics(eps)
        Jn = kin.J[self.nodes]
        Rn = kin.R[self.nodes]
        disp = np.concatenate([np.einsum("kij,kjm->mki", Rn, Jn[:, :3] @ X),
                               np.einsum("kij,kjm->mki", Rn, Jn[:, 3:] @ X)], axis=2)
        return Modes(freq, X, disp)

    # -- dynamics -----------------------------------------------------------------------------------------------
    def accelerations(self, eps, eps_dot, loads: Loads | None = None, extra_force=None):
        """eps_ddot from M eps_ddot = Q - h - C eps_dot - K (eps - eps0) (clamped base).

        Parameters
        ----------
        eps : array_like, shape (n_strains,)
            Strains.
        eps_dot : array_like, shape (n_strains,)
            Strain rates, 1/s.
        loads : Loads, optional
            Structural loads.
        extra_force : callable, optional
            ``extra_force(eps, eps_dot) -> Q``, an additional generalised force (e.g. aerodynamics).

        Returns
        -------
        numpy.ndarray, shape (n_strains,)
            Strain accelerations, 1/s^2.
        """
        M, h, kin, eta, bias = self.inertial_terms(eps, eps_dot)
        Q = -h - self.damping_matrix @ eps_dot - self._K @ (eps - self.eps0)
        if loads is not None:
            Q = Q + self.generalized_force(eps, loads, kin).real
        if extra_force is not None:
            Q = Q + extra_force(eps, eps_dot)
        return linalg.solve(M, Q, assume_a="pos")

    def simulate(self, t_end: float, eps_initial=None, eps_dot_initial=None, loads: Loads | None = None,
                 method: str = "Radau", rtol: float = 1e-8, atol: float = 1e-10, t_eval=None) -> Simulation:
        """Free or loaded nonlinear dynamics of the clamped structure by scipy's solve_ivp.

        Explicit method choice; Radau by default because extension strains are stiff.

        Parameters
        ----------
        t_end : float
            Final time, s (the run starts at 0).
        eps_initial : array_like, shape (n_strains,), optional
            Initial strains; default eps0.
        eps_dot_initial : array_like, shape (n_strains,), optional
            Initial strain rates; default zero.
        loads : Loads, optional
            Constant structural loads.
        method : str, optional
            solve_ivp method. Default ``"Radau"``.
        rtol, atol : float, optional
            Solver tolerances. Default 1e-8 and 1e-10.
        t_eval : array_like, optional
            Output times, s.

        Returns
        -------
        Simulation
            Times, strains, strain rates and the number of right-hand-side calls.

        Raises
        ------
        RuntimeError
            On solver failure.
        """
        n = self.n_strains
        x0 = np.concatenate([self.eps0 if eps_initial is None else np.asarray(eps_initial, float),
                             np.zeros(n) if eps_dot_initial is None else np.asarray(eps_dot_initial, float)])
        count = [0]

        def rhs(t, x):
            count[0] += 1
            return np.concatenate([x[n:], self.accelerations(x[:n], x[n:], loads)])

        sol = integrate.solve_ivp(rhs, (0.0, t_end), x0, method=method, rtol=rtol, atol=atol, t_eval=t_eval)
        if not sol.success:
            raise RuntimeError(f"beam simulation failed at t = {sol.t[-1]:.4g} s: {sol.message}")
        return Simulation(sol.t, sol.y[:n].T, sol.y[n:].T, count[0])


def cantilever(length: float, n_elements: int, section: dict, n_gauss: int = 3, name: str = "beam",
               leading_edge=(0.0, 1.0, 0.0), direction=(1.0, 0.0, 0.0), lumped_masses=None) -> StrainBeam:
    """A single straight clamped member (convenience for tests and benchmarks).

    Parameters
    ----------
    length : float
        Member length, m.
    n_elements : int
        Number of elements.
    section : dict
        Section properties as in a model file (see :meth:`StrainBeam.from_dict`).
    n_gauss : int, optional
        Gauss points per element. Default 3.
    name : str, optional
        Member name. Default ``"beam"``.
    leading_edge : array_like, shape (3,), optional
        Direction of local w_y. Default (0, 1, 0).
    direction : array_like, shape (3,), optional
        Direction of the member axis. Default (1, 0, 0).
    lumped_masses : list of dict, optional
        Lumped masses as in a model file.

    Returns
    -------
    StrainBeam
        The model.

    Raises
    ------
    ValueError
        As :meth:`StrainBeam.from_dict`.
    """
    data = {"sections": {"s": dict(section)},
            "members": [{"name": name, "section": "s", "n_elements": n_elements, "length": length,
                         "direction": list(direction), "leading_edge": list(leading_edge)}],
            "n_gauss": n_gauss}
    if lumped_masses:
        data["lumped_masses"] = lumped_masses
    return StrainBeam.from_dict(data)
