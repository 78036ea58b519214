"""Strip aerodynamics with Peters finite-state inflow on a strain-based beam, and the clamped-wing aeroelastic model.

Per strip (one per element, at its midpoint, width = element length) the thin-aerofoil loads of the thesis (Chiego,
sec. 2.1.4, eq. 2.11-2.14, after Peters, Karunamoorthy & Cao, J. Aircraft 32(2) 1995, 313-322, and Su & Cesnik,
J. Aircraft 47(5) 2010) are written in the strip's own frame w (w_y towards the leading edge, w_z normal) with

 * u = (section velocity - air velocity) in w: u_y > 0 in forward flight, u_z the plunge velocity;
 * b the semichord, d the distance of the mid-chord ahead of the reference axis, w_x the pitch rate;
 * the 3/4-chord upwash w34 = -u_z + (b/2 - d) w_x - lambda_0 and the induced inflow lambda_0 = 1/2 sum b_n lambda_n;

lift (per span) L = rho b c_la u_y w34 (circulatory, at the quarter chord) + pi rho b^2 (-a_z + u_y w_x - d a_wx)
(apparent mass), moment about the reference axis from the quarter-chord lift, the apparent-mass terms
-pi rho b^2 (d a_z + (b^2/8 + d^2) a_wx) + pi rho b^2 u_y w_x (d - b/2), cm0 and control-surface increments
(cl_delta, cm_delta, cd_delta per rad) with q = rho V^2 / 2 on the chord 2b; drag cd0 along the relative wind and
the lift normal to it (induced drag through the tilt of the lift by the inflow angle).
The inflow states obey A lambda_dot + (u_y / b) lambda = c (-a_z + u_y w_x + (b/2 - d) a_wx) (eq. 2.14): the
rate of change of the 3/4-chord upwash drives them. The acceleration terms (a_z, a_wx from eps_ddot) go into the
mass matrix (apparent mass) and into the inflow rows of the implicit first-order system, as eq. 2.18 does.

FlowNormalStrips is the other formulation of a swept member's section, that of AeroBeams.jl (L. G. P. dos Santos,
open Julia code) and, by its trim, of UM/NAST: the section pitches about the axis normal to the flight direction and
its coefficients are the streamwise section's; a model file chooses it with ``strip_section: flow_normal``
(:func:`model_from_dict`).

Everything is complex-step safe, so linearisations are exact derivatives except where noted.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np
from scipy import linalg, optimize

from aselib.dynamics.atmosphere import isa
from aselib.datafile import read_yaml, value_in_si
from aselib.structures.strain_beam import COMPLEX_STEP, Kinematics, Loads, StrainBeam

SURFACE_KEYS = ("member", "chord", "chord_direction", "ref_axis", "lift_slope", "cm0", "cd0", "flap", "note",
                "source")
CHORD_DIRECTIONS = ("normal", "streamwise")
#: the section formulations of a model file's ``strip_section``: "beam_normal" (StripAerodynamics: the section
#: normal to the reference line pitches about it) or "flow_normal" (FlowNormalStrips: AeroBeams.jl's and UM/NAST's)
STRIP_SECTIONS = ("beam_normal", "flow_normal")
FORWARD = np.array([0.0, 1.0, 0.0])      # the base frame's forward axis (data-file convention: y forward, flow along -y)
FLAP_KEYS = ("name", "span", "cl_delta", "cm_delta", "cd_delta", "note", "source")


# ---------------------------------------------------------------------------------------------------------------
# Peters finite-state inflow
# ---------------------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class PetersInflow:
    """Peters' N-state inflow (Peters, Karunamoorthy & Cao 1995) in reduced time.

    A lambda' + lambda = c w34', lambda_0 = 1/2 b^T lambda, with A = D + d b^T + c d^T + 1/2 c b^T.

    Attributes
    ----------
    A : numpy.ndarray, shape (N, N)
        Inflow matrix.
    b : numpy.ndarray, shape (N,)
        Weights of lambda_0 = 1/2 b^T lambda.
    c : numpy.ndarray, shape (N,)
        Forcing vector, c_n = 2/n.
    """

    A: np.ndarray
    b: np.ndarray
    c: np.ndarray

    @property
    def n_states(self) -> int:
        """Number of inflow states N."""
        return len(self.b)

    def lift_deficiency(self, k) -> np.ndarray:
        """The approximation of Theodorsen's C(k) it implies: 1 - 1/2 b^T (ik A + I)^-1 c ik.

        Parameters
        ----------
        k : float or array_like
            Reduced frequencies omega b / U.

        Returns
        -------
        numpy.ndarray
            Complex C(k), at least 1-D.
        """
        k = np.atleast_1d(np.asarray(k, dtype=float))
        out = np.empty(k.shape, dtype=complex)
        eye = np.eye(self.n_states)
        for i, kk in enumerate(k):
            lam = np.linalg.solve(1j * kk * self.A + eye, self.c * 1j * kk)
            out[i] = 1.0 - 0.5 * self.b @ lam
        return out


def peters_inflow(n_states: int = 6) -> PetersInflow:
    """Peters' matrices for N states.

    b_n = (-1)^(n-1) (N+n-1)!/(N-n-1)! / (n!)^2 (n < N), b_N = (-1)^(N+1), c_n = 2/n, d_1 = 1/2,
    D_{n,n-1} = 1/(2n), D_{n,n+1} = -1/(2n).

    Parameters
    ----------
    n_states : int, optional
        N, 1..10 (beyond ~10 states these truncated-series b_n lose accuracy; Peters et al. 1995 switch to least
        squares). Default 6.

    Returns
    -------
    PetersInflow
        A, b, c.

    Raises
    ------
    ValueError
        If n_states is outside 1..10.
    """
    N = int(n_states)
    if N < 1 or N > 10:
        # beyond ~10 states these truncated-series b_n lose accuracy (Peters et al. 1995 switch to least squares)
        raise ValueError(f"number of inflow states must be 1..10, got {n_states}")
    n = np.arange(1, N + 1)
    b = np.array([(-1.0) ** (i - 1) * float(math.factorial(N + i - 1) // math.factorial(N - i - 1))
                  / float(math.factorial(i)) ** 2 if i < N else (-1.0) ** (N + 1) for i in n], dtype=float)
    c = 2.0 / n
    d = np.zeros(N)
    d[0] = 0.5
    D = np.zeros((N, N))
    for i in range(N):
        if i > 0:
            D[i, i - 1] = 1.0 / (2 * (i + 1))
        if i < N - 1:
            D[i, i + 1] = -1.0 / (2 * (i + 1))
    A = D + np.outer(d, b) + np.outer(c, d) + 0.5 * np.outer(c, b)
    return PetersInflow(A, b, c)


# ---------------------------------------------------------------------------------------------------------------
# Strips
# ---------------------------------------------------------------------------------------------------------------
def _linear(value, fraction, what):
    v = np.asarray(value.get("value") if isinstance(value, dict) else value, dtype=float)
    if v.shape == ():
        return np.full_like(fraction, float(v))
    if v.shape == (2,):
        return v[0] + (v[1] - v[0]) * fraction
    raise ValueError(f"{what} must be a number or [root, tip], got {v.tolist()}")


class StripAerodynamics:
    """Strip theory + Peters inflow on the members of a StrainBeam that carry an aerodynamic surface.

    One strip per element of each such member, at its midpoint, of the element's width (module docstring for the
    loads).

    Every strip is the section normal to its element's reference line (frame w: w_x along the line, w_y towards
    the leading edge), with the velocity components in that frame (Chiego's thesis, sec. 2.1.1 and 2.1.4, after
    Su & Cesnik). chord_direction says how the tabulated chord was measured: "normal" (default), along w_y, used
    as it is; or "streamwise", along the flight direction (the base frame's y axis, FORWARD), so the section's
    chord is c cos(Lambda), Lambda the sweep of the element's undeformed reference line (the angle between the
    line and the plane normal to the flight direction). With the velocity normal to the line, U cos(Lambda), this
    is the independence (simple-sweep) principle: the lift per unit length of the line is
    1/2 rho U^2 c cos^2(Lambda) 2 pi alpha, and the reduced time U cos(Lambda) / (c cos(Lambda) / 2) that of the
    streamwise section, as in AeroBeams.jl's strip loads with a streamwise chord (L. G. P. dos Santos, AeroBeams.jl,
    open Julia code, src/Aerodynamics.jl, aero_loads_resultants!, 2024 versions: f = 1/2 rho U_i^2 c cos^2(Lambda)
    [c_t, c_n, c c_m]). The reference-axis fraction is taken the same in both (exact for a member whose leading and
    trailing edges are parallel to its reference line). cos_sweep keeps cos(Lambda) per strip (1 for "normal").

    Parameters
    ----------
    beam : aselib.structures.strain_beam.StrainBeam
        The structure.
    surfaces : sequence of dict
        One per member: {member, chord (m, or [root, tip]), chord_direction ("normal" or "streamwise"), ref_axis
        (reference line position from the leading edge as a chord fraction, or [root, tip]), lift_slope (1/rad,
        default 2 pi), cm0, cd0, flap: {name, span: [from, to] as fractions of the member length, cl_delta,
        cm_delta, cd_delta (per rad)}}.
    n_inflow : int, optional
        Peters inflow states per strip. Default 6.

    Raises
    ------
    ValueError
        For a surface that is not a mapping, unknown keys, an unknown member or one with two surfaces, a missing
        chord or ref_axis, a non-positive chord, a ref_axis outside [0, 1], no surfaces at all, or an invalid
        n_inflow.
    """

    def __init__(self, beam: StrainBeam, surfaces: Sequence[dict], n_inflow: int = 6):
        self.beam = beam
        self.inflow = peters_inflow(n_inflow)
        self.n_inflow = n_inflow
        strips, width, b, d, cla, cm0, cd0, cos_sweep = [], [], [], [], [], [], [], []
        flap_id, cl_d, cm_d, cd_d = [], [], [], []
        self.controls: list[str] = []
        seen = set()
        for index, srf in enumerate(surfaces):
            if not isinstance(srf, dict):
                raise ValueError(f"aerodynamic surface #{index} must be a mapping")
            unknown = set(srf) - set(SURFACE_KEYS)
            if unknown:
                raise ValueError(f"aerodynamic surface #{index}: unknown key(s) {sorted(unknown)}")
            member = srf.get("member")
            if member not in beam.member_elements:
                raise ValueError(f"aerodynamic surface #{index}: unknown member {member!r}")
            if member in seen:
                raise ValueError(f"member {member!r} has two aerodynamic surfaces")
            seen.add(member)
            for key in ("chord", "ref_axis"):
                if key not in srf:
                    raise ValueError(f"aerodynamic surface on {member!r} is missing {key!r}")
            els = beam.member_elements[member]
            frac = (np.arange(len(els)) + 0.5) / len(els)
            chord = _linear(srf["chord"], frac, f"{member}: chord")
            ref = _linear(srf["ref_axis"], frac, f"{member}: ref_axis")
            direction = value_in_si(srf.get("chord_direction", "normal"), f"{member}: chord_direction")
            if direction not in CHORD_DIRECTIONS:
                raise ValueError(f"{member}: chord_direction must be one of {CHORD_DIRECTIONS}, got {direction!r}")
            tangent = beam.kinematics(beam.eps0, stations=[beam.midpoints.start + int(e) for e in els]).H[:, :3, 0]
            sweep_cos = np.sqrt(np.clip(1.0 - (tangent @ FORWARD) ** 2, 0.0, 1.0))
            if direction == "streamwise":
                chord = chord * sweep_cos
            cos_sweep += list(sweep_cos if direction == "streamwise" else np.ones(len(els)))
            if np.any(chord <= 0) or np.any((ref < 0) | (ref > 1)):
                raise ValueError(f"{member}: chord must be > 0 and ref_axis in [0, 1]")
            strips += [beam.midpoints.start + int(e) for e in els]
            width += list(beam.elem_length[els])
            b += list(chord / 2)
            d += list(chord * (ref - 0.5))               # mid-chord ahead of the reference axis
            cla += [float(value_in_si(srf.get("lift_slope", 2 * np.pi)))] * len(els)
            cm0 += [float(value_in_si(srf.get("cm0", 0.0)))] * len(els)
            cd0 += [float(value_in_si(srf.get("cd0", 0.0)))] * len(els)
            flap = srf.get("flap")
            fid = np.full(len(els), -1)
            fcl = np.zeros(len(els))
            fcm = np.zeros(len(els))
            fcd = np.zeros(len(els))
            if flap:
                unknown = set(flap) - set(FLAP_KEYS)
                if unknown:
                    raise ValueError(f"{member}: flap has unknown key(s) {sorted(unknown)}")
                fname = flap.get("name", f"flap_{member}")
                if fname not in self.controls:
                    self.controls.append(fname)
                lo, hi = value_in_si(flap.get("span", (0.0, 1.0)))
                on = (frac >= lo) & (frac <= hi)
                fid[on] = self.controls.index(fname)
                fcl[on] = float(value_in_si(flap.get("cl_delta", 0.0)))
                fcm[on] = float(value_in_si(flap.get("cm_delta", 0.0)))
                fcd[on] = float(value_in_si(flap.get("cd_delta", 0.0)))
            flap_id += list(fid)
            cl_d += list(fcl)
            cm_d += list(fcm)
            cd_d += list(fcd)
        if not strips:
            raise ValueError("no aerodynamic surfaces given")
        self.stations = np.array(strips)
        self.cos_sweep = np.array(cos_sweep)
        self.width, self.b, self.d = np.array(width), np.array(b), np.array(d)
        self.cla, self.cm0, self.cd0 = np.array(cla), np.array(cm0), np.array(cd0)
        self.flap_id = np.array(flap_id)
        self.cl_d, self.cm_d, self.cd_d = np.array(cl_d), np.array(cm_d), np.array(cd_d)
        self.n_strips = len(strips)
        self.n_states = self.n_strips * n_inflow

    # -- per-strip loads ------------------------------------------------------------------------------------
    def apparent_mass(self, rho: float) -> np.ndarray:
        """Apparent-mass matrices (times strip width) on the body twist (v, w) of each strip.

        Parameters
        ----------
        rho : float
            Air density, kg/m^3.

        Returns
        -------
        numpy.ndarray, shape (n_strips, 6, 6)
            Non-zero in the (v_z, w_x) block: pi rho b^2 [[1, d], [d, b^2/8 + d^2]] times the width.
        """
        Ma = np.zeros((self.n_strips, 6, 6))
        m = np.pi * rho * self.b ** 2 * self.width
        Ma[:, 2, 2] = m
        Ma[:, 2, 3] = Ma[:, 3, 2] = m * self.d
        Ma[:, 3, 3] = m * (self.b ** 2 / 8 + self.d ** 2)
        return Ma

    def strip_wrench(self, rho: float, u, w, lam, delta):
        """Section-frame wrench (f, m) per strip (times width) without the acceleration terms.

        Parameters
        ----------
        rho : float
            Air density, kg/m^3.
        u : numpy.ndarray, shape (..., n_strips, 3)
            Velocity of the section relative to the air, section frame, m/s.
        w : numpy.ndarray, shape (..., n_strips, 3)
            Angular velocity of the section, section frame, rad/s.
        lam : numpy.ndarray, shape (..., n_strips, N)
            Inflow states, m/s.
        delta : numpy.ndarray, shape (..., n_strips)
            Control deflection seen by each strip, rad.

        Returns
        -------
        numpy.ndarray, shape (..., n_strips, 6)
            Force (N) and moment (N m) per strip in the section frame; only f_y, f_z and m_x are non-zero.
        """
        b, d = self.b, self.d
        uy, uz, wx = u[..., 1], u[..., 2], w[..., 0]
        lam0 = 0.5 * lam @ self.inflow.b
        uze = uz + lam0
        V2 = uy * uy + uze * uze
        V = np.sqrt(V2 + 1e-24)         # regular at rest (no wind): then lift and drag vanish anyway
        w34 = -uz + (b / 2 - d) * wx - lam0
        q = 0.5 * rho * V2
        chord = 2 * b
        lift = rho * b * self.cla * uy * w34 + q * chord * self.cl_d * delta
        drag = q * chord * (self.cd0 + self.cd_d * delta)
        eLy, eLz = -uze / V, uy / V
        eDy, eDz = -uy / V, -uze / V
        nc = np.pi * rho * b ** 2 * uy * wx
        fy = lift * eLy + drag * eDy
        fz_circ = lift * eLz + drag * eDz
        fz = fz_circ + nc
        mx = (d + b / 2) * fz_circ + nc * (d - b / 2) + q * chord ** 2 * (self.cm0 + self.cm_d * delta)
        W = np.zeros(np.shape(fz) + (6,), dtype=np.result_type(fz, fy, float))
        W[..., 1] = fy * self.width
        W[..., 2] = fz * self.width
        W[..., 3] = mx * self.width
        return W

    def inflow_forcing(self, u, w, accel_z, accel_wx):
        """Scalar part of the right side c (-a_z + u_y w_x + (b/2 - d) a_wx) of the inflow equation (thesis eq. 2.14).

        Parameters
        ----------
        u : numpy.ndarray, shape (..., n_strips, 3)
            Relative velocity, section frame, m/s.
        w : numpy.ndarray, shape (..., n_strips, 3)
            Angular velocity, section frame, rad/s.
        accel_z : numpy.ndarray, shape (..., n_strips)
            Normal acceleration a_z of the section, m/s^2.
        accel_wx : numpy.ndarray, shape (..., n_strips)
            Pitch acceleration a_wx, rad/s^2.

        Returns
        -------
        numpy.ndarray, shape (..., n_strips)
            -a_z + u_y w_x + (b/2 - d) a_wx, m/s^2.
        """
        return -accel_z + u[..., 1] * w[..., 0] + (self.b / 2 - self.d) * accel_wx

    def strip_deltas(self, controls) -> np.ndarray:
        """Deflection per strip from a control vector (rad), one entry per name in `self.controls`.

        Parameters
        ----------
        controls : array_like or None
            Control deflections, rad, in the order of ``self.controls``; None for all zero.

        Returns
        -------
        numpy.ndarray, shape (n_strips,)
            Deflection of each strip's flap (0 on strips without one), rad.

        Raises
        ------
        ValueError
            If `controls` has the wrong length.
        """
        controls = np.zeros(len(self.controls)) if controls is None else np.asarray(controls, dtype=float)
        if controls.shape != (len(self.controls),):
            raise ValueError(f"controls must have {len(self.controls)} entries ({self.controls}), got {controls.shape}")
        out = np.zeros(self.n_strips)
        on = self.flap_id >= 0
        out[on] = controls[self.flap_id[on]]
        return out


class FlowNormalStrips(StripAerodynamics):
    """Strips whose section pitches about the axis normal to the flight direction (AeroBeams.jl's basis W).

    AeroBeams.jl (L. G. P. dos Santos, open Julia code; src/Aerodynamics.jl and src/AeroProperties.jl of the
    versions whose documented BWB flutter example finds 132.5 m/s) resolves the relative wind and the angular
    velocity of each element in a basis W, the beam basis yawed by the sweep Lambda, so W_x is normal to the flight
    direction; the section's pitch rate is Omega_a = W_x . omega, its moment acts about W_x, and its loads per unit
    beam length are 1/2 rho U^2 c cos^2(Lambda) [c_t, c_n, c c_m] with c the streamwise chord. With the same
    streamwise chord our strips (:class:`~aselib.aero.strip.StripAerodynamics`, section normal to the beam)
    have the same lift, apparent mass and reduced-time scale; they differ in:

    * `kinematics`: the pitch rate is the component along the beam, w_x, instead of
      W_x . omega / cos(Lambda) = w_x + t w_y (t = tan(Lambda) signed, w_y the bending-slope rate), so a swept
      member's bending rate does not pitch our section; and the section moment acts about w_x instead of
      W_x (the moment (m_x, t m_x, 0) in the section frame, so that its work with w_x + t w_y is unchanged).
      Here every pitch-rate term (the 3/4-chord upwash, the apparent mass, the moment terms, the inflow
      forcing) uses w_x + t w_y; a flight model reads t from `pitch_axis_slope` and passes the acceleration
      a_wx + t a_wy to :meth:`inflow_forcing` (the BWB's, aselib.aircraft.bwb.flight, does);
    * `coefficients`: cm0, the control-surface coefficients and cd0 multiply the streamwise section's
      1/2 rho U^2 c cos^2(Lambda) (moment about W_x) in AeroBeams.jl, ours the normal section's
      1/2 rho (U cos Lambda)^2 (c cos Lambda): here they are divided by cos(Lambda) to match (the moment
      coefficients' projection on w_x included).

    Parameters
    ----------
    beam : aselib.structures.strain_beam.StrainBeam
        The structure.
    surfaces : sequence of dict
        As for :class:`~aselib.aero.strip.StripAerodynamics` (the chord read "streamwise" is the case of the
        peers).
    n_inflow : int, optional
        Peters inflow states per strip. Default 6.
    kinematics : bool, optional
        Pitch about the flow-normal axis. Default True.
    coefficients : bool, optional
        Section coefficients of the streamwise section. Default True.

    Raises
    ------
    ValueError
        As :class:`~aselib.aero.strip.StripAerodynamics`, or if neither change is asked for.
    """

    def __init__(self, beam, surfaces, n_inflow: int = 6, kinematics: bool = True, coefficients: bool = True):
        if not (kinematics or coefficients):
            raise ValueError("FlowNormalStrips needs kinematics or coefficients (otherwise use StripAerodynamics)")
        super().__init__(beam, surfaces, n_inflow=n_inflow)
        H = beam.kinematics(beam.eps0, stations=self.stations).H
        wx, wy = H[:, :3, 0], H[:, :3, 1]
        # the in-plane axis normal to the flight direction, with the sense of the beam axis
        normal = wx - np.outer(wx @ FORWARD, FORWARD)
        normal /= np.linalg.norm(normal, axis=1)[:, None]
        cos_sweep = np.einsum("ka,ka->k", normal, wx)
        self.pitch_axis_slope = (np.einsum("ka,ka->k", normal, wy) / cos_sweep) if kinematics else np.zeros(
            self.n_strips)
        self.kinematics, self.coefficients = bool(kinematics), bool(coefficients)
        if coefficients:
            # only where the chord was read streamwise (cos_sweep < 1): there the section is the streamwise one
            scale = np.where(self.cos_sweep < 1.0, 1.0 / self.cos_sweep, 1.0)
            self.cm0, self.cd0 = self.cm0 * scale, self.cd0 * scale
            self.cl_d, self.cm_d, self.cd_d = self.cl_d * scale, self.cm_d * scale, self.cd_d * scale

    def _projection(self) -> np.ndarray:
        """P (n_strips, 6, 6): body twist (v, w) -> (v, w with w_x replaced by w_x + t w_y)."""
        P = np.broadcast_to(np.eye(6), (self.n_strips, 6, 6)).copy()
        P[:, 3, 4] = self.pitch_axis_slope
        return P

    def apparent_mass(self, rho: float) -> np.ndarray:
        """Apparent-mass matrices P^T M_a P on the body twist of each strip (pitch about the flow-normal axis).

        Parameters
        ----------
        rho : float
            Air density, kg/m^3.

        Returns
        -------
        numpy.ndarray, shape (n_strips, 6, 6)
            The matrices of :meth:`StripAerodynamics.apparent_mass` in the coordinates (v, w_x + t w_y).
        """
        P = self._projection()
        return np.swapaxes(P, -1, -2) @ super().apparent_mass(rho) @ P

    def _pitch(self, w):
        w = np.array(w, dtype=np.result_type(w, float))
        w[..., 0] = w[..., 0] + self.pitch_axis_slope * w[..., 1]
        return w

    def strip_wrench(self, rho: float, u, w, lam, delta):
        """Section-frame wrench per strip with the pitch rate and moment about the flow-normal axis.

        Parameters
        ----------
        rho : float
            Air density, kg/m^3.
        u, w : numpy.ndarray, shape (..., n_strips, 3)
            Relative velocity and angular velocity of the section, section frame.
        lam : numpy.ndarray, shape (..., n_strips, N)
            Inflow states, m/s.
        delta : numpy.ndarray, shape (..., n_strips)
            Control deflection per strip, rad.

        Returns
        -------
        numpy.ndarray, shape (..., n_strips, 6)
            Force and moment per strip in the section frame; the moment is (m_x, t m_x, 0).
        """
        W = super().strip_wrench(rho, u, self._pitch(w), lam, delta)
        W[..., 4] = self.pitch_axis_slope * W[..., 3]
        return W

    def inflow_forcing(self, u, w, accel_z, accel_wx):
        """Inflow forcing with the pitch rate and acceleration about the flow-normal axis.

        Parameters
        ----------
        u, w : numpy.ndarray, shape (..., n_strips, 3)
            Relative velocity and angular velocity of the section, section frame.
        accel_z, accel_wx : numpy.ndarray, shape (..., n_strips)
            Normal acceleration and the pitch acceleration about the flow-normal axis, a_wx + t a_wy (what the
            flight model passes for these strips).

        Returns
        -------
        numpy.ndarray, shape (..., n_strips)
            -a_z + u_y (w_x + t w_y) + (b/2 - d) (a_wx + t a_wy), m/s^2.
        """
        return super().inflow_forcing(u, self._pitch(w), accel_z, accel_wx)


def model_from_dict(data: dict, n_inflow: int = 6) -> tuple[StrainBeam, StripAerodynamics]:
    """Structure and strips from one data dict (the StrainBeam format plus an `aero` list of surfaces).

    The optional key ``strip_section`` (a value of :data:`STRIP_SECTIONS`, or ``{value: ..., source: ...}``) says
    how the section of a swept member is formulated: "beam_normal" (default, :class:`StripAerodynamics`) or
    "flow_normal" (:class:`FlowNormalStrips`, pitch about the flow-normal axis and the streamwise section's
    coefficients).

    Parameters
    ----------
    data : dict
        Model description (:meth:`StrainBeam.from_dict` keys plus ``aero`` and optionally ``strip_section``).
    n_inflow : int, optional
        Peters inflow states per strip. Default 6.

    Returns
    -------
    beam : aselib.structures.strain_beam.StrainBeam
        The structure.
    aero : StripAerodynamics
        Its strips (a :class:`FlowNormalStrips` for "flow_normal").

    Raises
    ------
    ValueError
        If there is no ``aero`` list, ``strip_section`` is not one of :data:`STRIP_SECTIONS`, or the structure or
        surfaces are refused.
    """
    if "aero" not in data or not data["aero"]:
        raise ValueError("model data has no 'aero' surfaces")
    section = value_in_si(data.get("strip_section", "beam_normal"), "strip_section")
    if section not in STRIP_SECTIONS:
        raise ValueError(f"strip_section must be one of {STRIP_SECTIONS}, got {section!r}")
    beam = StrainBeam.from_dict(data)
    strips = FlowNormalStrips if section == "flow_normal" else StripAerodynamics
    return beam, strips(beam, list(data["aero"]), n_inflow=n_inflow)


def model_from_yaml(path, n_inflow: int = 6) -> tuple[StrainBeam, StripAerodynamics]:
    """Structure and strips from a YAML model file (see :func:`model_from_dict`).

    Parameters
    ----------
    path : str or pathlib.Path
        The model file.
    n_inflow : int, optional
        Peters inflow states per strip. Default 6.

    Returns
    -------
    beam : aselib.structures.strain_beam.StrainBeam
        The structure.
    aero : StripAerodynamics
        Its strips.

    Raises
    ------
    aselib.datafile.DataFileError
        If the file is missing, not valid YAML or not a mapping (:func:`aselib.datafile.read_yaml`).
    ValueError
        If :func:`model_from_dict` refuses it.
    """
    return model_from_dict(read_yaml(path), n_inflow)


# ---------------------------------------------------------------------------------------------------------------
# The clamped wing in an air stream
# ---------------------------------------------------------------------------------------------------------------
@dataclass
class Linearization:
    """E x_dot = F x + G u about an equilibrium.

    x = (free strains, their rates, lambda), u = controls then the gust velocity per strip (its quasi-steady part:
    the terms driven by dw/dt, apparent mass and inflow forcing, would need w_dot as a further input and are not in
    G).

    Attributes
    ----------
    E : numpy.ndarray, shape (n_x, n_x)
        Descriptor (mass) matrix.
    F : numpy.ndarray, shape (n_x, n_x)
        State matrix of the implicit form.
    G : numpy.ndarray, shape (n_x, n_controls + n_strips)
        Input matrix (controls in rad, gust velocities in m/s).
    eps : numpy.ndarray, shape (n_strains,)
        The full strain vector linearised about.
    speed : float
        Airspeed, m/s.
    """

    E: np.ndarray
    F: np.ndarray
    G: np.ndarray
    eps: np.ndarray
    speed: float

    @property
    def A(self):
        """Explicit state matrix E^-1 F."""
        return np.linalg.solve(self.E, self.F)

    @property
    def B(self):
        """Explicit input matrix E^-1 G."""
        return np.linalg.solve(self.E, self.G)

    def eigenvalues(self) -> np.ndarray:
        """Eigenvalues of the explicit state matrix A.

        Returns
        -------
        numpy.ndarray
            Complex eigenvalues, 1/s.
        """
        return linalg.eigvals(self.A)


@dataclass
class WingSimulation:
    """A nonlinear time history of :meth:`ClampedWing.simulate`.

    Attributes
    ----------
    t : numpy.ndarray, shape (n_t,)
        Times, s.
    eps : numpy.ndarray, shape (n_t, n_free)
        The free strains (``ClampedWing.free``; the full vector with :meth:`ClampedWing.full_strains`).
    eps_dot : numpy.ndarray, shape (n_t, n_free)
        Their rates, 1/s.
    inflow : numpy.ndarray, shape (n_t, n_strips, n_inflow)
        Inflow states, m/s.
    n_rhs : int
        Number of right-hand-side evaluations.
    """
    t: np.ndarray
    eps: np.ndarray          # (n_t, n_strains)
    eps_dot: np.ndarray
    inflow: np.ndarray       # (n_t, n_strips, n_inflow)
    n_rhs: int


def frozen_gust(profile: Callable, speed: float, flow_direction=(0.0, -1.0, 0.0), start: float = 0.0) -> Callable:
    """A frozen vertical gust field w(xi) met by a wing in a stream of `speed`: returns gust(t, positions).

    xi = speed t - start + positions . (-flow_direction) is the distance a point has travelled into the gust (points
    further upstream meet it first).

    Parameters
    ----------
    profile : callable
        Maps xi (m, array) to the vertical velocity (m/s, +z), e.g. a 1-cos gust from aselib.dynamics.gusts; must
        return 0 for xi < 0.
    speed : float
        Airspeed, m/s.
    flow_direction : array_like, shape (3,), optional
        Direction of the air velocity in the base frame (normalised here). Default (0, -1, 0).
    start : float, optional
        Distance subtracted from xi, m: the gust edge is met at t = start / speed by a point at the origin. Default 0.

    Returns
    -------
    callable
        ``gust(t, positions) -> numpy.ndarray``: vertical velocity (m/s) at positions (n, 3) at time t (s).
    """
    d = np.asarray(flow_direction, dtype=float)
    d = d / np.linalg.norm(d)

    def gust(t, positions):
        xi = speed * t - start - np.asarray(positions) @ d
        return np.asarray(profile(xi), dtype=float)
    return gust


def as_gust(gust, n_strips: int):
    """Normalise a gust input to ``gust(t, positions) -> per-strip vertical velocity``, or None.

    Parameters
    ----------
    gust : None, float, array_like or callable
        None; a number or per-strip array (steady, m/s); w(t) (uniform along the span); or gust(t, positions).
    n_strips : int
        Number of strips (length of a per-strip array).

    Returns
    -------
    callable or None
        ``gust(t, positions)``, or None for no gust.

    Raises
    ------
    ValueError
        For an array whose length is not `n_strips`.
    """
    if gust is None:
        return None
    if callable(gust):
        import inspect

        try:
            n_args = len(inspect.signature(gust).parameters)
        except (TypeError, ValueError):
            n_args = 2
        if n_args == 1:
            return lambda t, pos: np.full(len(pos), float(gust(t)))
        return gust
    w = np.asarray(gust, dtype=float)
    if w.shape == ():
        return lambda t, pos: np.full(len(pos), float(w))
    if w.shape != (n_strips,):
        raise ValueError(f"gust array must have one value per strip ({n_strips}), got shape {w.shape}")
    return lambda t, pos: w


@dataclass
class FlutterResult:
    """Flutter and divergence speeds of a clamped-wing eigenvalue sweep (:meth:`ClampedWing.flutter`).

    Attributes
    ----------
    speed : float
        Flutter speed, m/s; NaN if none in the range.
    frequency : float
        Frequency of the critical root at the flutter speed, rad/s; NaN without flutter.
    divergence_speed : float
        Divergence speed, m/s; NaN if none in the range.
    speeds : numpy.ndarray
        The sweep speeds, m/s.
    max_real : numpy.ndarray
        Largest real part of the oscillatory roots at each speed, 1/s.
    roots : list of numpy.ndarray
        Eigenvalues at each speed of the sweep.
    no_equilibrium : list of float
        Speeds where Newton found no static equilibrium (linearised about the last one found).
    """
    speed: float                 # m/s, nan if none in the range
    frequency: float             # rad/s at the flutter speed
    divergence_speed: float      # m/s, nan if none in the range
    speeds: np.ndarray
    max_real: np.ndarray         # largest real part of the oscillatory roots at each speed (1/s)
    roots: list                  # eigenvalues at each speed of the sweep
    no_equilibrium: list         # speeds where Newton found no static equilibrium (linearised about the last one)


class ClampedWing:
    """A wing clamped at the base frame in a uniform air stream: structure + strips + inflow.

    With `rigid_extension` the state is x = (q, q_dot, lambda), q the free strains ``self.free``.

    Parameters
    ----------
    beam : aselib.structures.strain_beam.StrainBeam
        The structure.
    aero : StripAerodynamics
        Its strips.
    density : float, optional
        Air density, kg/m^3; give exactly one of `density` and `altitude`.
    altitude : float, optional
        ISA altitude, m (density from :func:`aselib.dynamics.atmosphere.isa`).
    gravity : array_like, shape (3,), optional
        Gravitational acceleration in the base frame, m/s^2. Default zero.
    flow_direction : array_like, shape (3,), optional
        Direction of the air velocity in the base frame (normalised here); default -y: the leading edges point to
        +y.
    rigid_extension : bool, optional
        Hold the extension strains at eps0 (their frequencies, sqrt(EA/m)/L ~ 1e4-1e5 rad/s for aircraft beams,
        otherwise set the time step of the simulation). Default False.

    Raises
    ------
    ValueError
        If both or neither of density and altitude are given, or the density is not positive.
    """

    def __init__(self, beam: StrainBeam, aero: StripAerodynamics, density: float | None = None,
                 altitude: float | None = None, gravity=(0.0, 0.0, 0.0), flow_direction=(0.0, -1.0, 0.0),
                 rigid_extension: bool = False):
        if (density is None) == (altitude is None):
            raise ValueError("give exactly one of density (kg/m^3) or altitude (m)")
        self.rho = float(density) if density is not None else isa(altitude).density
        if not self.rho > 0:
            raise ValueError(f"density must be positive, got {self.rho}")
        self.beam, self.aero = beam, aero
        self.gravity = Loads(gravity=tuple(gravity))
        fd = np.asarray(flow_direction, dtype=float)
        self.flow_direction = fd / np.linalg.norm(fd)
        self.Ma = aero.apparent_mass(self.rho)
        n = beam.n_strains
        self.free = np.array([i for i in range(n) if not (rigid_extension and i % 4 == 0)])
        self.n_free = len(self.free)
        self.n_states = 2 * self.n_free + aero.n_states

    def full_strains(self, q) -> np.ndarray:
        """Strain vector from the free strains (frozen ones at eps0).

        Parameters
        ----------
        q : array_like, shape (n_free,)
            The free strains.

        Returns
        -------
        numpy.ndarray, shape (n_strains,)
            The full strain vector.
        """
        eps = self.beam.eps0.copy()
        eps[self.free] = q
        return eps

    # -- loads ----------------------------------------------------------------------------------------------
    def _strip_kin(self, eps):
        return self.beam.kinematics(eps, stations=self.aero.stations)

    def _relative(self, kin: Kinematics, eta, speed, gust_w=None):
        """Relative velocity u = v_b - R^T V_air and angular velocity w per strip."""
        V = speed * self.flow_direction
        Vair = np.broadcast_to(V, kin.H.shape[:-2] + (3,)).astype(float)
        if gust_w is not None:
            Vair = Vair.copy()
            Vair[..., 2] += gust_w
        u = eta[..., :3] - np.einsum("...ji,...j->...i", kin.R, Vair)
        return u, eta[..., 3:]

    def static_aero_force(self, eps, speed, controls=None):
        """Generalised force of the steady aerodynamic loads (eps_dot = 0, lambda = 0); batch- and complex-safe.

        Parameters
        ----------
        eps : array_like, shape (n_strains,) or (B, n_strains)
            Full strain vector(s).
        speed : float
            Airspeed, m/s.
        controls : array_like, optional
            Control deflections, rad (:meth:`StripAerodynamics.strip_deltas`).

        Returns
        -------
        numpy.ndarray, shape (..., n_strains)
            The generalised aerodynamic force.
        """
        kin = self._strip_kin(eps)
        eta = np.zeros(kin.H.shape[:-2] + (6,))
        u, w = self._relative(kin, eta, speed)
        lam = np.zeros(u.shape[:-1] + (self.aero.n_inflow,))
        W = self.aero.strip_wrench(self.rho, u, w, lam, self.aero.strip_deltas(controls))
        return np.einsum("...kai,...ka->...i", kin.J, W)

    def static_equilibrium(self, speed, controls=None, eps_start=None, load_steps=1):
        """Static aeroelastic equilibrium K (eps - eps0) = Q_gravity + Q_aero (Newton, exact tangent).

        Parameters
        ----------
        speed : float
            Airspeed, m/s.
        controls : array_like, optional
            Control deflections, rad.
        eps_start : array_like, shape (n_strains,), optional
            Starting strains; default eps0.
        load_steps : int, optional
            Load steps of the Newton continuation. Default 1.

        Returns
        -------
        aselib.structures.strain_beam.StaticSolution
            The equilibrium (solved for the free strains only).

        Raises
        ------
        RuntimeError
            If Newton does not converge (:meth:`StrainBeam.static_solution`).
        """
        return self.beam.static_solution(self.gravity, extra_force=lambda e: self.static_aero_force(e, speed, controls),
                                         eps_start=eps_start, load_steps=load_steps, free=self.free)

    # -- nonlinear dynamics -----------------------------------------------------------------------------------
    def rhs(self, t, x, speed, controls=None, gust: Callable | None = None):
        """x_dot of the nonlinear model, x = (free strains, their rates, lambda).

        Parameters
        ----------
        t : float
            Time, s.
        x : numpy.ndarray, shape (n_states,)
            State.
        speed : float
            Airspeed, m/s.
        controls : array_like or callable, optional
            Control deflections (rad), or a function of time returning them.
        gust : callable, optional
            ``gust(t, positions (n_strips, 3))`` -> vertical air velocity per strip (m/s, +z of the base frame);
            its time derivative is taken by central differences (step 1e-6 s).

        Returns
        -------
        numpy.ndarray, shape (n_states,)
            The state derivative.
        """
        beam, aero = self.beam, self.aero
        nf, N, ns, f = self.n_free, aero.n_inflow, aero.n_strips, self.free
        eps = self.full_strains(x[:nf])
        eps_dot = np.zeros(beam.n_strains)
        eps_dot[f] = x[nf:2 * nf]
        lam = x[2 * nf:].reshape(ns, N)
        M, h, kin, eta, bias = beam.inertial_terms(eps, eps_dot)
        st = aero.stations
        Hs, Js = kin.H[st], kin.J[st]
        ks = Kinematics(Hs, Js)
        gw = gdot = None
        if gust is not None:
            pos = Hs[:, :3, 3]
            gw = np.asarray(gust(t, pos), dtype=float)
            dt = 1e-6
            gdot = (np.asarray(gust(t + dt, pos)) - np.asarray(gust(t - dt, pos))) / (2 * dt)
        u, w = self._relative(ks, eta[st], speed, gw)
        delta = aero.strip_deltas(controls(t) if callable(controls) else controls)
        W = aero.strip_wrench(self.rho, u, w, lam, delta)
        # acceleration of the section relative to the air, minus its eps_ddot part: bias + w x v - R^T Vdot_air
        extra = np.zeros((ns, 6))
        extra[:, :3] = bias[st, :3] + np.cross(eta[st, 3:], eta[st, :3])
        extra[:, 3:] = bias[st, 3:]
        if gdot is not None:
            extra[:, :3] -= Hs[:, 2, :3] * gdot[:, None]            # R^T (0, 0, wdot)
        W = W - np.einsum("kab,kb->ka", self.Ma, extra)
        Mtot = M + np.tensordot(Js, self.Ma @ Js, axes=([0, 1], [0, 1]))
        Q = (np.einsum("kai,ka->i", Js, W) - h - beam.damping_matrix @ eps_dot - beam.stiffness_matrix @ (eps - beam.eps0)
             + beam.generalized_force(eps, self.gravity, kin))
        eps_ddot = np.zeros(beam.n_strains)
        eps_ddot[f] = linalg.solve(Mtot[np.ix_(f, f)], Q[f], assume_a="pos")
        acc = Js @ eps_ddot + extra
        force = aero.inflow_forcing(u, w, acc[:, 2], acc[:, 3])
        rhs_l = -(u[:, 1] / aero.b)[:, None] * lam + force[:, None] * aero.inflow.c[None, :]
        lam_dot = np.linalg.solve(aero.inflow.A, rhs_l.T).T
        return np.concatenate([eps_dot[f], eps_ddot[f], lam_dot.ravel()])

    def simulate(self, t_end: float, speed: float, x0=None, controls=None, gust=None, method: str = "Radau",
                 rtol: float = 1e-6, atol: float = 1e-8, t_eval=None, linear_jacobian: bool = True) -> WingSimulation:
        """Nonlinear aeroelastic response by solve_ivp (explicit method choice; Radau by default: stiff extension).

        With `linear_jacobian` the implicit solver's Newton iterations use the linearisation about x0's strains (a
        constant Jacobian: it only affects convergence of the Newton iterations, not the accuracy of the solution).

        Parameters
        ----------
        t_end : float
            Final time, s (the run starts at 0).
        speed : float
            Airspeed, m/s.
        x0 : array_like, shape (n_states,), optional
            Initial state; default the undeformed state at rest with zero inflow.
        controls : array_like or callable, optional
            Control deflections (rad), or a function of time returning them.
        gust : optional
            Any gust accepted by :func:`as_gust`.
        method : str, optional
            solve_ivp method. Default ``"Radau"``.
        rtol, atol : float, optional
            Solver tolerances. Default 1e-6 and 1e-8.
        t_eval : array_like, optional
            Output times, s.
        linear_jacobian : bool, optional
            Pass the constant linearised Jacobian to Radau, BDF or LSODA. Default True.

        Returns
        -------
        WingSimulation
            The time history.

        Raises
        ------
        ValueError
            If x0 has the wrong length.
        RuntimeError
            On solver failure.
        """
        from scipy import integrate

        n, ns, N = self.n_free, self.aero.n_strips, self.aero.n_inflow
        if x0 is None:
            x0 = np.concatenate([self.beam.eps0[self.free], np.zeros(n + ns * N)])
        x0 = np.asarray(x0, dtype=float)
        if x0.shape != (self.n_states,):
            raise ValueError(f"x0 must have {self.n_states} entries (free strains, their rates, lambda)")
        g = as_gust(gust, ns)
        count = [0]

        def f(t, x):
            count[0] += 1
            return self.rhs(t, x, speed, controls, g)

        options = {}
        if linear_jacobian and method in ("Radau", "BDF", "LSODA"):
            u0 = controls(0.0) if callable(controls) else controls
            options["jac"] = self.linearize(speed, eps=self.full_strains(x0[:n]), controls=u0).A
        sol = integrate.solve_ivp(f, (0.0, t_end), x0, method=method, rtol=rtol, atol=atol, t_eval=t_eval,
                                  **options)
        if not sol.success:
            raise RuntimeError(f"aeroelastic simulation failed at t = {sol.t[-1]:.4g} s: {sol.message}")
        y = sol.y.T
        return WingSimulation(sol.t, y[:, :n], y[:, n:2 * n], y[:, 2 * n:].reshape(-1, ns, N), count[0])

    # -- linearisation ----------------------------------------------------------------------------------------
    def linearize(self, speed, eps=None, controls=None) -> Linearization:
        """Linearisation about the static aeroelastic equilibrium eps (computed when not given).

        Exact derivatives: the tangent stiffness by complex step of the static residual (structure, gravity,
        steady aerodynamics), the aerodynamic damping and inflow coupling from complex-step derivatives of the
        strip loads on the strip body twists. Valid about a static state (eps_dot = 0, lambda = 0).

        Parameters
        ----------
        speed : float
            Airspeed, m/s.
        eps : array_like, shape (n_strains,), optional
            Full strain vector of the equilibrium; default :meth:`static_equilibrium` at `speed`.
        controls : array_like, optional
            Control deflections, rad.

        Returns
        -------
        Linearization
            E, F, G of the free strains, their rates and the inflow states.

        Raises
        ------
        ValueError
            If `eps` is not the full strain vector.
        RuntimeError
            If the equilibrium has to be computed and Newton does not converge.
        """
        beam, aero = self.beam, self.aero
        n, N, ns = beam.n_strains, aero.n_inflow, aero.n_strips
        if eps is None:
            eps = self.static_equilibrium(speed, controls).eps
        eps = np.asarray(eps, dtype=float)
        if eps.shape != (n,):
            raise ValueError(f"linearize needs the full strain vector ({n} entries), got shape {eps.shape}")
        KT = beam.tangent(lambda e: (e - beam.eps0) @ beam.stiffness_matrix.T
                          - beam.generalized_force(e, self.gravity) - self.static_aero_force(e, speed, controls), eps)
        kin = beam.kinematics(eps)
        M = beam.mass_matrix(eps, kin)
        st = aero.stations
        Js = kin.J[st]
        ks = Kinematics(kin.H[st], Js)
        u0, w0 = self._relative(ks, np.zeros((ns, 6)), speed)
        lam0 = np.zeros((ns, N))
        delta0 = aero.strip_deltas(controls)
        h = COMPLEX_STEP

        def dW(var, j):
            args = [u0.astype(complex), w0.astype(complex), lam0.astype(complex), delta0.astype(complex)]
            args[var] = args[var].copy()
            if var == 3:
                args[3] = args[3] + 1j * h
            else:
                args[var][:, j] += 1j * h
            return aero.strip_wrench(self.rho, *args).imag / h          # (ns, 6)

        dWdu = np.stack([dW(0, j) for j in range(3)], axis=-1)          # (ns, 6, 3)
        dWdw = np.stack([dW(1, j) for j in range(3)], axis=-1)
        dWdl = np.stack([dW(2, j) for j in range(N)], axis=-1)          # (ns, 6, N)
        dWdd = dW(3, 0)                                                  # (ns, 6)
        Ca = -np.tensordot(Js, dWdu @ Js[:, :3] + dWdw @ Js[:, 3:], axes=([0, 1], [0, 1]))
        Ql = np.einsum("kai,kan->ikn", Js, dWdl).reshape(n, ns * N)
        Mtot = M + np.tensordot(Js, self.Ma @ Js, axes=([0, 1], [0, 1]))
        c = aero.inflow.c
        # inflow rows: A lam_dot - c (-J_z + (b/2-d) J_wx) eps_ddot = c u_y J_wx eps_dot - (u_y/b) lam
        acc_row = -Js[:, 2] + (aero.b / 2 - aero.d)[:, None] * Js[:, 3]          # (ns, n)
        # reduce to the free strains
        f = self.free
        KT, Ca, Mtot = KT[np.ix_(f, f)], Ca[np.ix_(f, f)], Mtot[np.ix_(f, f)]
        Cs = beam.damping_matrix[np.ix_(f, f)]
        Ql, acc_row, Js_f = Ql[f], acc_row[:, f], Js[:, :, f]
        n = self.n_free
        E = np.zeros((self.n_states, self.n_states))
        F = np.zeros_like(E)
        i1, i2 = slice(0, n), slice(n, 2 * n)
        E[i1, i1] = np.eye(n)
        E[i2, i2] = Mtot
        F[i1, i2] = np.eye(n)
        F[i2, i1] = -KT
        F[i2, i2] = -(Cs + Ca)
        F[i2, 2 * n:] = Ql
        for k in range(ns):
            r = slice(2 * n + k * N, 2 * n + (k + 1) * N)
            E[r, r] = aero.inflow.A
            E[r, i2] = -np.outer(c, acc_row[k])
            F[r, i2] = np.outer(c, u0[k, 1] * Js_f[k, 3])
            F[r, r] = -(u0[k, 1] / aero.b[k]) * np.eye(N)
        # inputs: controls, then the gust velocity per strip (quasi-steady part; its rate also drives the inflow)
        nc = len(aero.controls)
        G = np.zeros((self.n_states, nc + ns))
        for j in range(nc):
            mask = (aero.flap_id == j).astype(float)
            G[i2, j] = np.einsum("kai,ka->i", Js_f, dWdd * mask[:, None])
        # gust w (up) at strip k: du = -R^T e_z w -> section-frame components -R[k][2, :]
        ez_local = ks.R[:, 2, :]
        G[i2, nc:] = -np.einsum("kai,kab,kb->ik", Js_f, dWdu, ez_local)
        return Linearization(E, F, G, eps, float(speed))

    def flutter(self, speeds, refine: bool = True, eps_per_speed: bool = True, tol: float = 1e-3,
                growth_floor: float = 1e-6) -> FlutterResult:
        """Flutter (oscillatory root crossing) and divergence (real root crossing) speeds by an eigenvalue sweep.

        The linearisation is taken about the static aeroelastic equilibrium at each speed; crossings are refined by
        Brent's method on the largest real part. A root counts as unstable when its real part exceeds `growth_floor`:
        undamped modes (edgewise bending without drag) sit at zero to round-off.

        Parameters
        ----------
        speeds : array_like
            Increasing positive airspeeds of the sweep, m/s (at least two).
        refine : bool, optional
            Refine the crossings by Brent's method; otherwise report the first unstable grid speed. Default True.
        eps_per_speed : bool, optional
            Linearise about the static equilibrium at each speed (continuing from the last one found); otherwise about
            eps0. Default True.
        tol : float, optional
            Speed tolerance of the refinement, m/s. Default 1e-3.
        growth_floor : float, optional
            Real part above which a root counts as unstable, 1/s. Default 1e-6.

        Returns
        -------
        FlutterResult
            Flutter and divergence speeds (NaN when none in the range), the flutter frequency and the sweep.

        Raises
        ------
        ValueError
            If the speeds are not an increasing array of at least two positive values, or the wing already has an
            unstable root at the first speed of the grid (start the grid lower).
        """
        speeds = np.asarray(speeds, dtype=float)
        if speeds.ndim != 1 or len(speeds) < 2 or np.any(np.diff(speeds) <= 0) or speeds[0] <= 0:
            raise ValueError("speeds must be an increasing array of positive speeds")

        cache = {}
        failed = []
        last = [self.beam.eps0.copy()]

        def equilibrium(U):
            if not eps_per_speed:
                return self.beam.eps0
            for steps in (1, 6):
                try:
                    eps = self.static_equilibrium(U, eps_start=last[0], load_steps=steps).eps
                    last[0] = eps
                    return eps
                except RuntimeError:
                    continue
            failed.append(float(U))          # e.g. past divergence: linearise about the last equilibrium found
            return last[0]

        def roots_at(U):
            if U not in cache:
                cache[U] = self.linearize(U, eps=equilibrium(U)).eigenvalues()
            return cache[U]

        def growth(U, oscillatory):
            r = roots_at(U)
            r = r[np.isfinite(r)]
            sel = np.abs(r.imag) > 1e-6 if oscillatory else np.abs(r.imag) <= 1e-6
            return (np.max(r.real[sel]) if np.any(sel) else -np.inf) - growth_floor

        roots, max_osc, max_real = [], [], []
        for U in speeds:
            r = roots_at(U)
            r = r[np.isfinite(r)]
            roots.append(r)
            osc = np.abs(r.imag) > 1e-6
            max_osc.append(np.max(r.real[osc]) if np.any(osc) else -np.inf)
            max_real.append(np.max(r.real[~osc]) if np.any(~osc) else -np.inf)
        max_osc, max_real = np.array(max_osc), np.array(max_real)
        if max(max_osc[0], max_real[0]) > growth_floor:
            kind = "an oscillatory" if max_osc[0] >= max_real[0] else "a real"
            raise ValueError(f"the wing already has {kind} unstable root at the first speed of the grid "
                             f"({speeds[0]:g} m/s, growth {max(max_osc[0], max_real[0]):.3g} 1/s): start the speed "
                             f"grid lower")

        def first_unstable(values):
            idx = np.nonzero(values > growth_floor)[0]
            return None if len(idx) == 0 else int(idx[0])

        def crossing(values, oscillatory):
            i = first_unstable(values)
            if i is None:
                return np.nan
            if not refine:
                return float(speeds[i])
            return float(optimize.brentq(lambda U: growth(U, oscillatory), speeds[i - 1], speeds[i], xtol=tol))

        Uf = crossing(max_osc, True)
        Ud = crossing(max_real, False)
        freq = np.nan
        if np.isfinite(Uf):
            # the critical root: the most unstable one at the first unstable sweep speed, followed back to Uf
            r_hi = roots[first_unstable(max_osc)]
            target = abs(r_hi[np.argmax(np.where(np.abs(r_hi.imag) > 1e-6, r_hi.real, -np.inf))].imag)
            r = roots_at(Uf)
            r = r[np.isfinite(r) & (np.abs(r.imag) > 1e-6)]
            near = r[np.abs(r.real) < 1e-3 * np.abs(r.imag) + 10 * growth_floor]
            pool = near if len(near) else r
            freq = float(abs(pool[np.argmin(np.abs(np.abs(pool.imag) - target))].imag))
        return FlutterResult(Uf, freq, Ud, speeds, max_osc, roots, sorted(set(failed)))
