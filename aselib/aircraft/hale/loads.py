"""Generalised forces on the flexible HALE aircraft for a given state (talk, slides 34-35, 37 and 73).

The nonlinear right-hand side that :mod:`aselib.aircraft.hale.model` trims (slide 73) and linearises by central
finite differences (slide 37):

* ``aircraft_loads``: quasi-steady strip aerodynamics on the deformed wing and the rigid horizontal tail (strips and
  influence matrices of :mod:`aselib.aero.vortex_lattice`): local angle of attack at the three-quarter chord including
  rigid-body velocity, pitch rate, elastic torsion, bending slope, elastic velocity, control-surface deflection and
  vertical gust; section pitching moment; wing downwash at the tail; aircraft parabolic drag and thrust. Wing strip
  loads go half to each end node and are projected on the modes (f_e = Phi' f).
* ``load_channels``: the generalised forces [X, Z, M, f_e] split into the channels the aerodynamic lag states act on
  (rest; wing [Z, M, f_e]; tail [Z, M]). "rest" holds gravity with the inertia integrals (m, X1 = (S1 xi)~, S1' g),
  the omega x V_c0 terms, the modal stiffness and damping, drag, thrust and the X aero force. With ``coupled``
  false (the "deformed_elastic" variant of slide 38) the first moment and the modal gravity load are frozen at trim
  and the S1-velocity terms dropped.
* ``place_channels``: adds the wing and tail channels back into the [X, Z, M, f_e] layout.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from aselib.dynamics.atmosphere import G0
from aselib.dynamics.frames import cross
from aselib.aircraft.hale.structure import HaleAircraft


# ---------------------------------------------------------------------------------------------------------------
# Loads
# ---------------------------------------------------------------------------------------------------------------
@dataclass
class FlightCondition:
    """The flight condition a model is built at.

    Attributes
    ----------
    speed : float
        Flight speed, m/s.
    altitude : float
        Altitude, m.
    density : float
        Air density at that altitude, kg/m^3.
    """

    speed: float
    altitude: float
    density: float


def strip_kinematics(surface, ref_pos, rot, vel_trans, vel_rot, V, omega, wind):
    """Per strip: quarter-chord position, frames, air velocity at the 3/4 chord (body axes).

    Parameters
    ----------
    surface : aselib.aero.vortex_lattice.Surface
        The strips (chords, quarter-chord and reference-line stations).
    ref_pos : numpy.ndarray, shape (n, 3)
        Position of each strip's reference-line point relative to O, m (deformed for the wing).
    rot : numpy.ndarray, shape (n, 3)
        Rotation vector of each strip's frame from body axes, rad (elastic rotation; zero for a rigid surface).
    vel_trans : numpy.ndarray, shape (n, 3)
        Elastic velocity of the reference point, m/s.
    vel_rot : numpy.ndarray, shape (n, 3)
        Elastic angular velocity of the strip, rad/s.
    V : numpy.ndarray, shape (3,)
        Velocity of O in body axes, m/s.
    omega : numpy.ndarray, shape (3,)
        Angular velocity of the body, rad/s.
    wind : numpy.ndarray, shape (3,)
        Gust velocity in body axes, m/s (the same at every strip).

    Returns
    -------
    r_q : numpy.ndarray, shape (n, 3)
        Quarter-chord positions relative to O, m.
    e_fwd, e_span, e_up : numpy.ndarray, shape (n, 3)
        Unit vectors of each strip: forward along the chord, spanwise, and up (body z is down).
    u_air : numpy.ndarray, shape (n, 3)
        Velocity of the air relative to the strip at its three-quarter chord, m/s.
    """
    if np.any(rot):
        R = Rotation.from_rotvec(rot).as_matrix()                  # (n, 3, 3)
    else:                      # a rigid surface (the tail): what from_rotvec gives for zero, without its cost
        R = np.tile(np.eye(3), (len(rot), 1, 1))
    c = surface.chord
    off_q = np.zeros((len(c), 3))             # chordwise offsets (np.column_stack cost more than the arithmetic)
    off_q[:, 0] = surface.x_quarter - surface.x_ref
    off_3q = np.zeros((len(c), 3))
    off_3q[:, 0] = surface.x_quarter - 0.5 * c - surface.x_ref
    rq_off = np.einsum("nij,nj->ni", R, off_q)
    r3_off = np.einsum("nij,nj->ni", R, off_3q)
    r_q = ref_pos + rq_off
    r_3 = ref_pos + r3_off
    v_3 = V + cross(omega, r_3) + vel_trans + cross(vel_rot, r3_off)
    u_air = wind - v_3
    e_fwd = R[:, :, 0]
    e_span = R[:, :, 1]
    e_up = -R[:, :, 2]
    return r_q, e_fwd, e_span, e_up, u_air


def strip_loads(surface, rho, r_q, e_fwd, e_span, e_up, u_air, extra_alpha):
    """Quasi-steady strip lift and section moments from the flow normal to each strip's span axis.

    c_l = Q alpha_eff with alpha_eff = (flow angle at the 3/4 chord) + incidence + `extra_alpha` - alpha0; the lift
    acts normal to the in-plane flow, the section moment q c^2 width c_m about the span axis.

    Parameters
    ----------
    surface : aselib.aero.vortex_lattice.Surface
        The strips (chord, width, influence matrix Q, incidence, alpha0, cm).
    rho : float
        Air density, kg/m^3.
    r_q : numpy.ndarray, shape (n, 3)
        Quarter-chord positions, m; unused here (the caller takes the moments of the strip forces about them).
    e_fwd, e_span, e_up : numpy.ndarray, shape (n, 3)
        Unit vectors of each strip (:func:`strip_kinematics`).
    u_air : numpy.ndarray, shape (n, 3)
        Air velocity relative to each strip at its three-quarter chord, m/s.
    extra_alpha : float or numpy.ndarray, shape (n,)
        Angle added to each strip's angle of attack (control deflection times effectiveness, downwash), rad.

    Returns
    -------
    F : numpy.ndarray, shape (n, 3)
        Strip lift forces in body axes, N.
    Msec : numpy.ndarray, shape (n, 3)
        Section pitching moments, N m.
    cl : numpy.ndarray, shape (n,)
        Strip lift coefficients.
    """
    u_perp = u_air - np.sum(u_air * e_span, axis=1)[:, None] * e_span
    alpha_f = np.arctan2(np.sum(u_perp * e_up, axis=1), -np.sum(u_perp * e_fwd, axis=1))
    alpha_eff = alpha_f + surface.incidence + extra_alpha - surface.alpha0
    cl = surface.Q @ alpha_eff
    qdyn = 0.5 * rho * np.sum(u_perp**2, axis=1)
    lift_dir = cross(u_perp, e_span)
    lift_dir /= np.linalg.norm(lift_dir, axis=1)[:, None]
    F = (qdyn * surface.chord * surface.width * cl)[:, None] * lift_dir
    Msec = (qdyn * surface.chord**2 * surface.width * surface.cm)[:, None] * e_span
    return F, Msec, cl


def aircraft_loads(ac: HaleAircraft, cond: FlightCondition, u, w, q, theta, xi, eta, de, da, wg_wing, wg_tail, thrust):
    """Aerodynamic and propulsive loads (body axes, about O) and wing generalised forces.

    Parameters
    ----------
    ac : HaleAircraft
        The aircraft (data, beam, modes, surfaces).
    cond : FlightCondition
        The flight condition (its density is used).
    u, w : float
        Body-axis velocity components of O, m/s.
    q : float
        Pitch rate, rad/s.
    theta : float
        Pitch angle, rad.
    xi : numpy.ndarray, shape (n_modes,)
        Modal coordinates of the wing.
    eta : numpy.ndarray, shape (n_modes,)
        Modal velocities, 1/s per unit xi.
    de : float
        Elevator deflection, rad.
    da : float
        Wing control-surface (aileron) deflection, rad.
    wg_wing, wg_tail : float
        Vertical gust velocity (positive up) at the wing and at the tail, m/s.
    thrust : float
        Thrust along body x, N.

    Returns
    -------
    dict
        ``F_wing``, ``M_wing`` (wing force, N, and moment about O, N m, body axes), ``fe`` (wing generalised
        forces Phi' f), ``F_tail``, ``M_tail``, ``F_drag`` (parabolic drag along the free stream plus thrust, N),
        ``CL``, ``CLw`` (aircraft and wing lift coefficients), ``cl_wing`` (wing strip c_l), ``strip_force``,
        ``strip_pos`` (wing strip forces, N, and quarter-chord positions, m) and ``nodal_loads`` (wing nodal
        loads, n_nodes x 6, N and N m).
    """
    d = ac.data
    V = np.array([u, 0.0, w])
    omega = np.array([0.0, q, 0.0])
    ct_, st_ = math.cos(theta), math.sin(theta)

    def wind(wg):
        return np.array([wg * st_, 0.0, -wg * ct_])             # vertical gust (up) in body axes

    # wing, from the modal deformation
    disp = ac.deformation(xi)
    vel = ac.deformation(eta)
    nodes = ac.beam.nodes + disp[:, :3]
    mid = lambda arr: 0.5 * (arr[:-1] + arr[1:])
    r_q, e_fwd, e_span, e_up, u_air = strip_kinematics(ac.wing, mid(nodes), mid(disp[:, 3:]), mid(vel[:, :3]),
                                                        mid(vel[:, 3:]), V, omega, wind(wg_wing))
    Fw, Mw_sec, clw = strip_loads(ac.wing, cond.density, r_q, e_fwd, e_span, e_up, u_air, ac.wing.control * da)
    # nodal loads: half of each strip's load to each end node, moments about the deformed node
    f_nodes = np.zeros((ac.beam.n_nodes, 6))
    for shift in (0, 1):
        idx = np.arange(len(Fw)) + shift
        f_nodes[idx, :3] += 0.5 * Fw
        f_nodes[idx, 3:] += 0.5 * (cross(r_q - nodes[idx], Fw) + Mw_sec)
    fe = ac.modes.shapes.T @ f_nodes.ravel()
    F_wing = Fw.sum(axis=0)
    M_wing = np.sum(cross(r_q, Fw), axis=0) + Mw_sec.sum(axis=0)

    # reference: free-stream direction and wing lift coefficient, for downwash and drag
    u_air0 = wind(wg_wing) - V
    speed0 = np.linalg.norm(u_air0)
    qinf = 0.5 * cond.density * speed0**2
    lift_dir0 = cross(u_air0, [0.0, 1.0, 0.0]) / speed0
    S = d["geometry.wing_area"]
    CLw = F_wing @ lift_dir0 / (qinf * S)
    ar = d["geometry.wing_span"] ** 2 / S
    e_osw = d["aerodynamics.oswald_efficiency"]
    eps = d["aerodynamics.downwash_factor"] * 2 * CLw / (np.pi * e_osw * ar)

    # tail, rigid
    n_t = len(ac.tail.chord)
    ref_t = np.zeros((n_t, 3))
    ref_t[:, 0] = ac.tail.x_ref
    ref_t[:, 1] = 0.5 * (ac.tail.y_edges[:-1] + ac.tail.y_edges[1:])
    zeros = np.zeros((n_t, 3))
    r_qt, f_t, s_t, up_t, ua_t = strip_kinematics(ac.tail, ref_t, zeros, zeros, zeros, V, omega, wind(wg_tail))
    Ft, Mt_sec, _ = strip_loads(ac.tail, cond.density, r_qt, f_t, s_t, up_t, ua_t, ac.tail.control * de - eps)
    F_tail = Ft.sum(axis=0)
    M_tail = np.sum(cross(r_qt, Ft), axis=0) + Mt_sec.sum(axis=0)

    CL = (F_wing + F_tail) @ lift_dir0 / (qinf * S)
    CD = d["aerodynamics.zero_lift_drag_coefficient"] + CL**2 / (np.pi * e_osw * ar)
    F_drag = qinf * S * CD * u_air0 / speed0 + np.array([thrust, 0.0, 0.0])
    return dict(F_wing=F_wing, M_wing=M_wing, fe=fe, F_tail=F_tail, M_tail=M_tail, F_drag=F_drag, CL=CL, CLw=CLw,
                cl_wing=clw, strip_force=Fw, strip_pos=r_q, nodal_loads=f_nodes)


def load_channels(ac, cond, z, integrals, coupled: bool, frozen=None):
    """Generalised forces split into (rest, wing, tail) channels for the variables z.

    z = [u, w, q, theta, xi (n), eta (n), de, da, wg_wing, wg_tail, thrust].
    rest: [X, Z, M, f_e] of gravity, inertia-velocity, structure, drag, thrust and the X aero force;
    wing: [Z, M, f_e] aero of the wing; tail: [Z, M] aero of the tail.

    Parameters
    ----------
    ac : HaleAircraft
        The aircraft.
    cond : FlightCondition
        The flight condition.
    z : array_like
        [u, w, q, theta, xi (n), eta (n), de, da, wg_wing, wg_tail, thrust], SI units (m/s, rad/s, rad, N).
    integrals : aselib.aircraft.hale.structure.InertiaIntegrals
        Inertia integrals (the mass m and the first moment S1 are used).
    coupled : bool
        Keep the inertial coupling (the first moment S1 xi and modal gravity at the current xi); False freezes
        them at trim (the "deformed_elastic" variant of slide 38).
    frozen : tuple, optional
        (xi0, g_b0): the trim modal coordinates and the trim gravity vector in body axes, m/s^2; needed when
        `coupled` is False.

    Returns
    -------
    rest : numpy.ndarray, shape (3 + n,)
        [X, Z, M, f_e] of gravity, inertia-velocity, structure, drag, thrust and the X aero force.
    wing : numpy.ndarray, shape (2 + n,)
        [Z, M, f_e] of the wing aerodynamics.
    tail : numpy.ndarray, shape (2,)
        [Z, M] of the tail aerodynamics.
    loads : dict
        The result of :func:`aircraft_loads`.
    """
    n = ac.n_modes
    u, w, q, theta = z[:4]
    xi, eta = z[4:4 + n], z[4 + n:4 + 2 * n]
    de, da, wgw, wgt, thrust = z[4 + 2 * n:]
    L = aircraft_loads(ac, cond, u, w, q, theta, xi, eta, de, da, wgw, wgt, thrust)
    V = np.array([u, 0.0, w])
    omega = np.array([0.0, q, 0.0])
    g_b = G0 * np.array([-math.sin(theta), 0.0, math.cos(theta)])
    S1 = integrals.S1
    m = integrals.m
    wv = cross(omega, V)
    if coupled:
        s = S1 @ xi
        fe_inert = -S1.T @ wv + S1.T @ g_b
    else:                      # no inertial coupling: the first moment and the modal gravity load frozen at trim
        xi0, gb0 = frozen
        s = S1 @ xi0
        fe_inert = S1.T @ gb0
    F_rest = -m * wv + m * g_b + L["F_drag"]
    M_rest = cross(s, g_b) - cross(s, wv)
    omega_n = ac.modes.omega
    zeta = ac.data["structure.modal_damping_ratio"]
    fe_rest = fe_inert - omega_n**2 * xi - 2 * zeta * omega_n * eta
    rest = np.concatenate([(F_rest[0] + L["F_wing"][0] + L["F_tail"][0], F_rest[2], M_rest[1]), fe_rest])
    wing = np.concatenate([(L["F_wing"][2], L["M_wing"][1]), L["fe"]])
    tail = np.array([L["F_tail"][2], L["M_tail"][1]])
    return rest, wing, tail, L


def place_channels(wing, tail, n):
    """Add wing [Z, M, f_e] and tail [Z, M] channels into the [X, Z, M, f_e] layout.

    Parameters
    ----------
    wing : numpy.ndarray, shape (2 + n,)
        The wing channel [Z, M, f_e].
    tail : numpy.ndarray, shape (2,)
        The tail channel [Z, M].
    n : int
        Number of modes.

    Returns
    -------
    numpy.ndarray, shape (3 + n,)
        [0, Z_w + Z_t, M_w + M_t, f_e].
    """
    out = np.zeros(3 + n)
    out[1:] += wing
    out[1:3] += tail
    return out
