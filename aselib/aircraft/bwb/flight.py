"""A free-flying very flexible aircraft in symmetric (longitudinal) flight: strain-based beam + rigid body + strips.

Thesis (Chiego) sec. 2.1.1-2.1.5, eq. 2.6-2.22, after Su & Cesnik (J. Aircraft 47(5), 2010): the strain-based
beam of aselib.structures.strain_beam is attached to a body frame B that flies; the state is x = (eps, eps_dot, beta, theta,
h, lambda) with beta the body twist (velocity and angular velocity of B in B), theta the pitch angle, h the
altitude and lambda the Peters inflow states of every strip.

The equations below are written once, in FlexibleAircraftBase, for any set of free twist components of B; the
whole aircraft in six degrees of freedom (both halves, quaternion attitude) is aselib.aircraft.bwb.whole_aircraft.

Symmetric half model (stated assumption). The data file describes the right half of the aircraft. The thesis's
cases are all symmetric (vertical gusts uniform along the span, symmetric elevons), so only the right half is
modelled and the motion of B is restricted to the plane of symmetry: forward and vertical velocity (v_y, v_z in B:
y forward, z up, x along the right wing) and the pitch rate w_x about x. The beam root is clamped to B at the
centreline, which enforces the symmetry conditions there (no roll or yaw slope, no lateral displacement). The half
model carries half of the aircraft's mass and loads (the centreline masses of the data file are already halves),
so its accelerations are those of the whole aircraft. Pitch is one angle (no quaternion is needed in the plane).

Equations of motion (Kane's equations with body twists): every mass station k (Gauss points, lumped masses) has the
body twist eta_k = Ad_{H_k(eps)^-1} S beta + J_k(eps) eps_dot = Jf_k(eps) zeta, zeta = (eps_dot, beta), and

    sum_k Jf_k^T (M_k eta_dot_k - ad_eta_k^T M_k eta_k) + C eps_dot + K (eps - eps0) = Q_gravity + Q_aero + Q_thrust,

with eta_dot_k = Jf_k zeta_dot + Jf_dot_k zeta (the strain-rate derivative of Jf; a central difference of the
closed-form kinematics along eps_dot, complex-step safe). This is eq. 2.6 with the rigid-body rows of eq. 2.7.
Gravity is (0, 0, -g) in the inertial frame (z up), seen in B as (0, -g sin theta, -g cos theta). The thrust
(one input, the half aircraft's share) acts along y_B through the origin of B (no pitching moment: assumption, the
source gives no thrust line). The density is that of the trim altitude (constant; h is an output only).

Aerodynamics: the strips of aselib.aero.strip (thin aerofoil + Peters inflow, apparent mass in the mass matrix),
relative to still air plus a vertical gust w_g per strip (inertial +z) and its rate.

Everything is complex-step safe, so the linearisation about trim (eq. 2.15-2.22) is exact to round-off.
"""
from __future__ import annotations

import copy
import functools
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy import linalg

from aselib.datafile import DataFileError, read_yaml
from aselib.dynamics.atmosphere import isa
from aselib.dynamics.frames import cross
from aselib.structures.strain_beam import COMPLEX_STEP, StrainBeam, ad_matrix
from aselib.aero.strip import StripAerodynamics, model_from_dict

G0 = 9.80665
_FD_STEP = 1e-6                  # h * |eps_dot| of the central difference for Jdot (exact under an outer complex step)
FD_STEP = _FD_STEP               # exported on purpose: a compiled residual must take the same difference


def _gram(J, MJ):
    """sum_k J_k^T MJ_k over stations for batches (B, k, 6, n)."""
    B, k, a, n = J.shape
    return np.swapaxes(J.reshape(B, k * a, n), -1, -2) @ MJ.reshape(B, k * a, MJ.shape[-1])


def _project(J, W):
    """sum_k J_k^T W_k for J (B, k, 6, n), W (B, k, 6)."""
    B, k, a, n = J.shape
    return (np.swapaxes(J.reshape(B, k * a, n), -1, -2) @ W.reshape(W.shape[0], k * a, 1))[..., 0]


def load_model_data(path) -> dict:
    """The aircraft model file (YAML, the StrainBeam format plus `aero` surfaces) as a dict, read once through
    aselib.datafile.read_yaml; the builders (from_dict, aselib.aircraft.bwb.variants.ModelSettings.build) take it
    from here. Raises ModelFileError naming the problem.

    Parameters
    ----------
    path : str or pathlib.Path
        The YAML model file.

    Returns
    -------
    dict
        The parsed file.

    Raises
    ------
    ModelFileError
        If the file is missing or unreadable.
    """
    try:
        return read_yaml(path)
    except DataFileError as exc:
        raise ModelFileError(f"aircraft model file: {exc}") from None


class TrimError(RuntimeError):
    """Level-flight trim has no solution (or Newton failed) at the requested condition."""


class ModelFileError(ValueError):
    """The aircraft model file is missing, unreadable or malformed."""


@dataclass
class FlexibleTrim:
    """Level-flight trim: body angle (= angle of attack, level flight), thrust (whole aircraft), elevon, strains.

    Attributes
    ----------
    speed : float
        Flight speed, m/s.
    altitude : float
        Altitude, m.
    theta : float
        Pitch angle (= angle of attack in level flight), rad.
    thrust : float
        Thrust of the whole aircraft, N.
    controls : numpy.ndarray
        Deflection of each control surface, rad (one collective value).
    eps : numpy.ndarray
        The full strain vector.
    x : numpy.ndarray, shape (nx,)
        The state at trim.
    u : numpy.ndarray, shape (nu,)
        The inputs at trim: controls, then the model's thrust share (N).
    residual_norm : float
        |generalised force residual| at the solution (N, N m).
    iterations : int
        Newton iterations.
    """

    speed: float
    altitude: float
    theta: float                 # rad
    thrust: float                # N, whole aircraft (twice the half model's)
    controls: np.ndarray         # rad, one per control surface
    eps: np.ndarray              # full strain vector
    x: np.ndarray                # state at trim
    u: np.ndarray                # inputs at trim (controls, the model's thrust share)
    residual_norm: float         # |generalised force residual| (N, N m)
    iterations: int


@dataclass
class LinearModel:
    """x_dot = A x + B u + Bw w_g + Bwd w_g_dot about a trim; u = (controls, half-model thrust); w_g per strip.

    Attributes
    ----------
    A : numpy.ndarray, shape (nx, nx)
        State matrix.
    B : numpy.ndarray, shape (nx, nu)
        Input matrix (controls, then the thrust share).
    Bw : numpy.ndarray, shape (nx, n_strips)
        Gust-velocity input matrix, per strip.
    Bwd : numpy.ndarray, shape (nx, n_strips)
        Gust-rate input matrix, per strip.
    trim : FlexibleTrim
        The trim linearised about.
    index : dict
        State slices (or indices) by name: ``q``, ``qd``, ``beta``, attitude states, ``lam``.
    """

    A: np.ndarray
    B: np.ndarray
    Bw: np.ndarray
    Bwd: np.ndarray
    trim: FlexibleTrim
    index: dict = field(default_factory=dict)     # state slices by name

    def eigenvalues(self) -> np.ndarray:
        """Eigenvalues of A.

        Returns
        -------
        numpy.ndarray of complex
            The eigenvalues, 1/s.
        """
        return linalg.eigvals(self.A)


@dataclass
class FreeFreeModes:
    """Natural frequencies of the free-free aircraft in vacuo (:meth:`FlexibleAircraftBase.free_free_modes`).

    Attributes
    ----------
    frequencies : numpy.ndarray
        rad/s, ascending, the rigid-body modes first (~0).
    n_rigid : int
        Number of zero frequencies (rigid-body modes).
    """
    frequencies: np.ndarray      # rad/s, ascending, rigid-body modes first (~0)
    n_rigid: int


class FlexibleAircraftBase:
    """Strain-based beam on a flying body frame B, with strips and gravity: the equations of motion shared by the
    symmetric half model (SymmetricFlexibleAircraft) and the whole aircraft in six degrees of freedom
    (aselib.aircraft.bwb.whole_aircraft.FlexibleAircraft6DOF). A subclass fixes which twist components of B are free
    (`rigid_components`: indices into (v_x, v_y, v_z, w_x, w_y, w_z)), the attitude states that follow them
    (`kinematic_states`: name -> size), how they give the rotation of B (`body_rotation`) and how they move
    (`kinematic_rates`), and the level-flight state (`state`).

    Parameters
    ----------
    beam : aselib.structures.strain_beam.StrainBeam
        The strain-based beam, root clamped to B.
    aero : aselib.aero.strip.StripAerodynamics
        The strips with Peters inflow.
    altitude : float
        Altitude of the (constant) air density, m.
    rigid_extension : bool, optional
        Hold the extension strains at their initial values (default True).
    gravity : float, optional
        Gravitational acceleration, m/s^2. Default g0.
    root_moment_element : tuple of (str, int), optional
        Member and element whose flat bending moment is the root-moment output. Default the first wing element.
    tip : tuple of (str, int), optional
        Member and node of the tip-displacement output; default the last node of the last member.
    """

    rigid_components: tuple = ()
    kinematic_states: tuple = ()
    thrust_share = 1.0           # the model's thrust input as a fraction of the whole aircraft's thrust
    mass_factor = 1.0            # whole-aircraft mass / modelled mass

    def __init__(self, beam: StrainBeam, aero: StripAerodynamics, altitude: float, rigid_extension: bool = True,
                 gravity: float = G0, root_moment_element: tuple[str, int] = ("wing", 0),
                 tip: tuple[str, int] | None = None):
        self.beam, self.aero = beam, aero
        self.altitude = float(altitude)
        self.rho = isa(self.altitude).density
        self.g = float(gravity)
        self.Ma = aero.apparent_mass(self.rho)
        n = beam.n_strains
        self.free = np.array([i for i in range(n) if not (rigid_extension and i % 4 == 0)])
        self.nf = nf = len(self.free)
        self.ns, self.N = aero.n_strips, aero.n_inflow
        self.nc = len(aero.controls)
        self._rb = list(self.rigid_components)
        self.nrb = nrb = len(self._rb)
        # the generalised-force rows that level-flight trim zeroes: strains, forward and vertical force, pitch
        self._trim_rows = np.r_[np.arange(nf), nf + np.array([self._rb.index(c) for c in (1, 2, 3)])]
        self._thrust_row = nf + self._rb.index(1)
        self.index = {"q": slice(0, nf), "qd": slice(nf, 2 * nf), "beta": slice(2 * nf, 2 * nf + nrb)}
        at = 2 * nf + nrb
        for name, size in self.kinematic_states:
            self.index[name] = at if size == 1 else slice(at, at + size)
            at += size
        self.index["lam"] = slice(at, at + self.ns * self.N)
        self.nx = at + self.ns * self.N
        self.nu = self.nc + 1
        self._inflow_A_inv = np.linalg.inv(aero.inflow.A)
        # strips that pitch about another axis than w_x (w_x + t w_y, aselib.aircraft.bwb.peers.FlowNormalStrips)
        # state t per strip; their inflow forcing takes the acceleration about that axis
        self._pitch_axis_slope = np.asarray(getattr(aero, "pitch_axis_slope", np.zeros(aero.n_strips)), float)
        self._ms = beam.mass_stations
        self._Mb = beam.station_inertias[self._ms]
        self._K = beam.stiffness_matrix[np.ix_(self.free, self.free)]
        self._C = beam.damping_matrix[np.ix_(self.free, self.free)]
        self.root_moment_strain = beam.strain_index(root_moment_element[0], root_moment_element[1], 2)
        el = beam.member_elements[root_moment_element[0]][root_moment_element[1]]
        self.root_EI = float(beam.elem_D[el][2, 2])
        last = beam.members[-1]
        self.tip_station = beam.node(*(tip or (last, len(beam.member_elements[last]))))

    # -- construction -------------------------------------------------------------------------------------------
    @classmethod
    def from_yaml(cls, path, altitude: float, n_inflow: int = 4, flat_bending_factor: float = 1.0,
                  factor_sections=("wing",), stiffness_damping: float | None = None, **kwargs) -> "SymmetricFlexibleAircraft":
        """Load the half-aircraft file (load_model_data); multiply EI_flat of `factor_sections` by
        flat_bending_factor (the thesis's 'larger flat bending rigidity in the wings'). Raises ModelFileError naming
        the problem.

        Parameters
        ----------
        path : str or pathlib.Path
            The model file.
        altitude : float
            Altitude, m.
        n_inflow : int, optional
            Peters inflow states per strip. Default 4.
        flat_bending_factor : float, optional
            Factor on EI_flat of `factor_sections`. Default 1.
        factor_sections : tuple of str, optional
            Sections the factor applies to. Default the wing.
        stiffness_damping : float, optional
            Stiffness-proportional damping, s, replacing the file's.
        **kwargs
            Passed to the constructor.

        Returns
        -------
        FlexibleAircraftBase
            The model (of the class it is called on).
        """
        return cls.from_dict(load_model_data(path), altitude, n_inflow, flat_bending_factor, factor_sections,
                             source=str(path), stiffness_damping=stiffness_damping, **kwargs)

    @classmethod
    def from_dict(cls, data: dict, altitude: float, n_inflow: int = 4, flat_bending_factor: float = 1.0,
                  factor_sections=("wing",), source: str = "model data", stiffness_damping: float | None = None,
                  **kwargs):
        """As from_yaml, from a dict; stiffness_damping (s) replaces the file's stiffness-proportional damping.

        Parameters
        ----------
        data : dict
            The model file's content (copied, not modified).
        altitude : float
            Altitude, m.
        n_inflow : int, optional
            Peters inflow states per strip. Default 4.
        flat_bending_factor : float, optional
            Factor on EI_flat of `factor_sections`; positive. Default 1.
        factor_sections : tuple of str, optional
            Sections the factor applies to. Default the wing.
        source : str, optional
            Where the data come from, for messages.
        stiffness_damping : float, optional
            Stiffness-proportional damping, s, replacing the file's.
        **kwargs
            Passed to the constructor.

        Returns
        -------
        FlexibleAircraftBase
            The model.

        Raises
        ------
        ValueError
            For a non-positive `flat_bending_factor`.
        ModelFileError
            For a model without sections, a factor section missing, or a malformed model.
        """
        if not (np.isfinite(flat_bending_factor) and flat_bending_factor > 0):
            raise ValueError(f"flat_bending_factor must be positive, got {flat_bending_factor}")
        data = copy.deepcopy(data)
        if stiffness_damping is not None:
            data["stiffness_damping"] = float(stiffness_damping)
        sections = data.get("sections")
        if not isinstance(sections, dict):
            raise ModelFileError(f"{source}: no 'sections' mapping")
        for name in factor_sections:
            if name not in sections:
                raise ModelFileError(f"{source}: section {name!r} (flat-bending factor) is missing")
            entry = sections[name].get("EI_flat")
            if isinstance(entry, dict):
                entry["value"] = float(entry["value"]) * flat_bending_factor
            elif entry is not None:
                sections[name]["EI_flat"] = float(entry) * flat_bending_factor
        try:
            beam, aero = model_from_dict(data, n_inflow=n_inflow)
        except (KeyError, TypeError, ValueError) as exc:
            raise ModelFileError(f"{source}: malformed model ({exc})") from exc
        return cls(beam, aero, altitude, **kwargs)

    # -- nonlinear dynamics -------------------------------------------------------------------------------------
    def full_strains(self, q):
        """The full strain vector(s) from the free strains (the held extension strains at their initial values).

        Parameters
        ----------
        q : array_like, shape (..., nf)
            Free strains.

        Returns
        -------
        numpy.ndarray, shape (..., n_strains)
            Full strains.
        """
        q = np.asarray(q)
        eps = np.broadcast_to(self.beam.eps0, q.shape[:-1] + (self.beam.n_strains,)).astype(q.dtype)
        eps[..., self.free] = q
        return eps

    def _kin(self, eps):
        """Frames and the combined Jacobians Jf (strain rates then the free twist components of B) at all
        stations."""
        kin = self.beam.kinematics(eps, free=self.free, base_components=self._rb)
        return kin.H, kin.J

    def body_rotation(self, x):
        """Rotation matrices (B, 3, 3) of B in the inertial frame (z up) for a batch of states.

        Parameters
        ----------
        x : numpy.ndarray, shape (B, nx)
            States.

        Raises
        ------
        NotImplementedError
            In the base class; each model defines it.
        """
        raise NotImplementedError

    def kinematic_rates(self, x, beta, R):
        """Time derivatives (B, n) of the attitude and position states.

        Parameters
        ----------
        x : numpy.ndarray, shape (B, nx)
            States.
        beta : numpy.ndarray, shape (B, nrb)
            Free twist components of B.
        R : numpy.ndarray, shape (B, 3, 3)
            Rotation of B (:meth:`body_rotation`).

        Raises
        ------
        NotImplementedError
            In the base class; each model defines it.
        """
        raise NotImplementedError

    def state(self, q, theta, speed, h=None):
        """Level-flight state: strains q, pitch theta, inertial velocity `speed` horizontal, zero rates.

        Parameters
        ----------
        q : array_like, shape (nf,)
            Free strains.
        theta : float
            Pitch angle, rad.
        speed : float
            Horizontal inertial speed, m/s.
        h : float, optional
            Altitude, m; default the model's.

        Raises
        ------
        NotImplementedError
            In the base class; each model defines it.
        """
        raise NotImplementedError

    def pitch(self, X) -> np.ndarray:
        """Pitch angle (rad) of a batch of states (B, nx): elevation of the forward axis y_B (within +-90 deg).

        Parameters
        ----------
        X : array_like, shape (B, nx) or (nx,)
            States.

        Returns
        -------
        numpy.ndarray, shape (B,)
            Pitch angles, rad.
        """
        return np.arcsin(np.clip(self.body_rotation(np.atleast_2d(X))[:, 2, 1].real, -1.0, 1.0))

    def altitude_of(self, X) -> np.ndarray:
        """Altitude (m) of the origin of B for a batch of states (B, nx).

        Parameters
        ----------
        X : array_like, shape (B, nx) or (nx,)
            States.

        Raises
        ------
        NotImplementedError
            In the base class; each model defines it.
        """
        raise NotImplementedError

    def attitude_rows(self, trim: FlexibleTrim) -> tuple[np.ndarray, np.ndarray]:
        """Rows of C (nx,) giving the plunge (m) and pitch (rad) deviations from the states, about `trim`.

        Parameters
        ----------
        trim : FlexibleTrim
            The trim.

        Raises
        ------
        NotImplementedError
            In the base class; each model defines it.
        """
        raise NotImplementedError

    def evaluate(self, x, u, wg=None, wgd=None):
        """The nonlinear model for a batch of states x (B, nx), inputs u (controls, thrust share), gust w_g and
        dw_g/dt per strip; complex-safe. Returns x_dot (B, nx) and the generalised force Q (B, nf + nrb) on the
        strains and on the free twist components of B that the accelerations balance (Mtot zeta_dot = Q; zero at
        trim).

        Parameters
        ----------
        x : array_like, shape (B, nx)
            States.
        u : array_like, shape (nu,) or (B, nu)
            Inputs: control deflections (rad), then the thrust share (N).
        wg : array_like, shape (n_strips,) or (B, n_strips), optional
            Gust velocity per strip, m/s; zero by default.
        wgd : array_like, optional
            Its rate per strip, m/s^2; zero by default.

        Returns
        -------
        xdot : numpy.ndarray, shape (B, nx)
            State derivatives.
        Q : numpy.ndarray, shape (B, nf + nrb)
            Generalised forces.
        """
        x = np.atleast_2d(x)
        Bn = x.shape[0]
        nf, ns, N, aero = self.nf, self.ns, self.N, self.aero
        ix = self.index
        u = np.broadcast_to(np.asarray(u), (Bn, self.nu))
        wg = np.zeros((Bn, ns)) if wg is None else np.broadcast_to(np.asarray(wg), (Bn, ns))
        wgd = np.zeros((Bn, ns)) if wgd is None else np.broadcast_to(np.asarray(wgd), (Bn, ns))
        q, qd, beta = x[:, ix["q"]], x[:, ix["qd"]], x[:, ix["beta"]]
        Rb = self.body_rotation(x)
        up = Rb[:, 2, :]                 # the inertial vertical seen in B: R_B^T (0, 0, 1)
        lam = x[:, ix["lam"]].reshape(Bn, ns, N)
        eps = self.full_strains(q)
        epsd = np.zeros_like(eps)
        epsd[:, self.free] = qd
        zeta = np.concatenate([qd, beta], axis=1)
        # shortcuts that keep linearisation cheap: one kinematics for a batch sharing its strains (a leading
        # batch axis of 1 broadcasts below), no Jdot when every strain rate is zero
        same = bool(np.all(eps == eps[:1]))
        base = eps[:1] if same else eps
        if not np.any(epsd):
            H, Jf = self._kin(base)
            bias = np.zeros(zeta.shape[:1] + (Jf.shape[1], 6), dtype=Jf.dtype)
        else:
            # step scaled by the real strain rates only (so a complex step through here stays exact); the
            # product h * eps_dot stays near 1e-6 where round-off and truncation balance
            size = np.max(np.abs(np.real(epsd)), axis=1)
            h = np.clip(_FD_STEP / np.maximum(size, 1e-300), _FD_STEP, 1e-2)[:, None]
            nb = base.shape[0]
            H3, Jf3 = self._kin(np.concatenate([base, eps + h * epsd, eps - h * epsd], axis=0))
            H, Jf = H3[:nb], Jf3[:nb]
            bias = ((Jf3[nb:nb + Bn] - Jf3[nb + Bn:]) @ zeta[:, None, :, None])[..., 0] / (2 * h[:, None])
        eta = (Jf @ zeta[:, None, :, None])[..., 0]
        s = self._ms
        Mb = self._Mb
        Js, etas = Jf[:, s], eta[:, s]
        # the station rows picked out are not contiguous: _gram and _project flatten them, which copies; one copy
        # serves all three (the same values in the same layout as each copy was, so the same products)
        Js_flat = np.ascontiguousarray(Js)
        Meta = (Mb @ etas[..., None])[..., 0]
        wrench = (Mb @ bias[:, s, :, None])[..., 0] - (np.swapaxes(ad_matrix(etas), -1, -2) @ Meta[..., None])[..., 0]
        M = _gram(Js_flat, Mb @ Js)
        Q = -_project(Js_flat, wrench)
        # gravity in B, then in each station frame
        gB = -self.g * up
        R = H[:, s, :3, :3]
        gk = (np.swapaxes(R, -1, -2) @ gB[:, None, :, None])[..., 0]
        Q = Q + _project(Js_flat, (Mb[:, :, :3] @ gk[..., None])[..., 0])
        # elastic and structural damping
        epsf = eps[:, self.free] - self.beam.eps0[self.free]
        Q[:, :nf] -= epsf @ self._K.T + qd @ self._C.T
        # thrust (the model's share) along y_B through the origin of B
        Q[:, self._thrust_row] += u[:, self.nc]
        # aerodynamics
        st = aero.stations
        Rst = H[:, st, :3, :3]
        Jst, etst = Jf[:, st], eta[:, st]
        Jst_flat = np.ascontiguousarray(Jst)
        airB = wg[..., None] * up[:, None, :]          # R_B^T (0, 0, w_g)
        airdB = wgd[..., None] * up[:, None, :]
        urel = etst[..., :3] - (np.swapaxes(Rst, -1, -2) @ airB[..., None])[..., 0]
        wrel = etst[..., 3:]
        delta = u[:, self.flap_columns()] if self.nc else np.zeros((Bn, 0))
        dstrip = np.zeros((Bn, ns), dtype=np.result_type(u, float))
        on = aero.flap_id >= 0
        dstrip[:, on] = delta[:, aero.flap_id[on]]
        W = aero.strip_wrench(self.rho, urel, wrel, lam, dstrip)
        extra = bias[:, st].copy()
        extra[..., :3] = extra[..., :3] + cross(etst[..., 3:], etst[..., :3]) \
            - (np.swapaxes(Rst, -1, -2) @ airdB[..., None])[..., 0]
        W = W - (self.Ma @ extra[..., None])[..., 0]
        Q = Q + _project(Jst_flat, W)
        Mtot = M + _gram(Jst_flat, self.Ma @ Jst)
        zd = np.linalg.solve(Mtot, Q[..., None])[..., 0]         # LAPACK gesv: no condition estimate per call
        acc = (Jst @ zd[:, None, :, None])[..., 0] + extra
        force = aero.inflow_forcing(urel, wrel, acc[..., 2], acc[..., 3] + self._pitch_axis_slope * acc[..., 4])
        rl = -(urel[..., 1] / aero.b)[..., None] * lam + force[..., None] * aero.inflow.c
        lamd = np.einsum("ij,bkj->bki", self._inflow_A_inv, rl).reshape(Bn, ns * N)
        xdot = np.concatenate([qd, zd, self.kinematic_rates(x, beta, Rb), lamd], axis=1)
        return xdot, Q

    def kernel_data(self) -> dict:
        """The model's assembled arrays, for a compiled residual that evaluates :meth:`evaluate` in one kernel
        (aselib.aircraft.bwb.compiled); read-only views, not copies.

        Returns
        -------
        dict
            ``mass_stations`` (the beam stations carrying mass), ``rigid_components`` (base twist components that
            are coordinates), ``station_inertias`` (6 x 6 per mass station), ``stiffness``, ``damping`` (over the free
            strains), ``thrust_row`` (the generalised-force row of the thrust), ``inflow_A_inv`` (the inverse of the
            inflow model's mass matrix).
        """
        return dict(mass_stations=self._ms, rigid_components=self._rb, station_inertias=self._Mb, stiffness=self._K,
                    damping=self._C, thrust_row=self._thrust_row, inflow_A_inv=self._inflow_A_inv)

    def flap_columns(self):
        """Columns of the inputs that are control surfaces (the thrust is the last input).

        Returns
        -------
        numpy.ndarray of int
            ``0 .. n_controls - 1``.
        """
        return np.arange(self.nc)

    def rhs(self, x, u, wg=None, wgd=None):
        """x_dot of the nonlinear model for one state (nx,).

        Parameters
        ----------
        x : array_like, shape (nx,)
            State.
        u : array_like, shape (nu,)
            Inputs.
        wg : array_like, shape (n_strips,), optional
            Gust velocity per strip, m/s.
        wgd : array_like, shape (n_strips,), optional
            Its rate, m/s^2.

        Returns
        -------
        numpy.ndarray, shape (nx,)
            x_dot.
        """
        return self.evaluate(np.asarray(x)[None], u, wg, wgd)[0][0]

    # -- trim ---------------------------------------------------------------------------------------------------
    def trim(self, speed: float, start: FlexibleTrim | None = None, tol: float = 1e-8, max_iter: int = 40,
             theta_limit_deg: float = 25.0, control_limit_deg: float = 30.0, evaluator=None) -> FlexibleTrim:
        """Level flight at `speed` by Newton on z = (free strains, theta, elevon(s) one collective, thrust share);
        equations: zero generalised force on strains and on v_y, v_z, w_x of B (in a whole-aircraft model the
        lateral ones vanish by symmetry). Exact (complex-step) Jacobian,
        backtracking. Raises TrimError when Newton fails or the solution needs a body angle, elevon or thrust
        outside physical limits (|theta| <= theta_limit, |delta| <= control_limit, thrust >= 0).

        Parameters
        ----------
        speed : float
            Flight speed, m/s; positive.
        start : FlexibleTrim, optional
            Starting point (a nearby trim).
        tol : float, optional
            Tolerance on the scaled residual. Default 1e-8.
        max_iter : int, optional
            Newton iterations. Default 40.
        theta_limit_deg : float, optional
            Largest |pitch| accepted, deg. Default 25.
        control_limit_deg : float, optional
            Largest |elevon| accepted, deg. Default 30.
        evaluator : object, optional
            What evaluates the residual: an object with this model's ``evaluate(x, u) -> (x_dot, Q)``, e.g.
            aselib.aircraft.bwb.compiled.CompiledResidual(model) (the same equations, equal to round-off); default
            the model's own numpy :meth:`evaluate`, the reference.

        Returns
        -------
        FlexibleTrim
            The trim.

        Raises
        ------
        ValueError
            For a non-positive speed.
        TrimError
            For a model without control surface, a singular Jacobian, no convergence, or a solution beyond the limits
            (the message names the limit argument to raise).
        """
        speed = float(speed)
        if not (np.isfinite(speed) and speed > 0):
            raise ValueError(f"speed must be positive, got {speed}")
        nf, nc = self.nf, self.nc
        if nc < 1:
            raise TrimError("trim needs at least one control surface")
        z = np.zeros(nf + 3)
        if start is not None:
            z[:nf] = start.eps[self.free]
            z[nf], z[nf + 1], z[nf + 2] = start.theta, start.controls[0], start.thrust * self.thrust_share
        else:
            z[:nf] = self.beam.eps0[self.free]
            z[nf] = 0.05
            z[nf + 2] = 0.02 * 0.5 * self.rho * speed ** 2

        def resid(Z):
            Z = np.atleast_2d(Z)
            x = self.state(Z[:, :nf], Z[:, nf], speed)
            u = np.concatenate([np.repeat(Z[:, nf + 1:nf + 2], nc, axis=1), Z[:, nf + 2:nf + 3]], axis=1)
            return residual.evaluate(x, u)[1][:, self._trim_rows]

        residual = self if evaluator is None else evaluator
        scale = np.concatenate([np.full(nf, 1.0), np.full(3, 1.0)])
        r = resid(z)[0].real
        it = 0
        for it in range(1, max_iter + 1):
            Zc = np.repeat(z[None].astype(complex), len(z), axis=0)
            Zc[np.arange(len(z)), np.arange(len(z))] += 1j * COMPLEX_STEP
            T = (resid(Zc).imag / COMPLEX_STEP).T
            try:
                dz = np.linalg.solve(T, -r)
            except np.linalg.LinAlgError:
                raise TrimError(f"trim at {speed:g} m/s: singular Jacobian at Newton iteration {it}") from None
            alpha, r0 = 1.0, np.linalg.norm(r / scale)
            while True:
                trial = z + alpha * dz
                rt = resid(trial)[0].real
                if np.linalg.norm(rt / scale) <= (1 - 1e-4 * alpha) * r0 or alpha < 1e-3:
                    break
                alpha *= 0.5
            z, r = trial, rt
            if np.linalg.norm(alpha * dz) < tol * (1 + np.linalg.norm(z)) and np.linalg.norm(r) < 1e-6:
                break
        else:
            raise TrimError(f"no level-flight trim at {speed:g} m/s, {self.altitude:g} m: Newton did not converge "
                            f"(residual {np.linalg.norm(r):.3g})")
        theta, delta, thrust_model = z[nf], z[nf + 1], z[nf + 2]
        thrust = thrust_model / self.thrust_share
        problems = []
        if abs(np.degrees(theta)) > theta_limit_deg:
            problems.append(f"body angle {np.degrees(theta):.1f} deg beyond +-{theta_limit_deg:g} deg (the limit is "
                            f"the argument theta_limit_deg; raise it if such an attitude is acceptable)")
        if abs(np.degrees(delta)) > control_limit_deg:
            problems.append(f"elevon {np.degrees(delta):.1f} deg beyond +-{control_limit_deg:g} deg (the limit is "
                            f"the argument control_limit_deg; raise it if such a deflection is acceptable)")
        if thrust < 0:
            problems.append(f"negative thrust {thrust:.3g} N")
        if problems:
            raise TrimError(f"no level-flight trim at {speed:g} m/s, {self.altitude:g} m: " + "; ".join(problems))
        eps = self.full_strains(z[:nf])
        u = np.r_[np.full(nc, delta), thrust_model]
        return FlexibleTrim(speed, self.altitude, float(theta), float(thrust), np.full(nc, delta), eps,
                    self.state(z[:nf], theta, speed), u, float(np.linalg.norm(r)), it)

    # -- linearisation ------------------------------------------------------------------------------------------
    def jacobians(self, x, u, chunk: int = 64, gust: bool = True, grouped: bool = True):
        """(A, B, Bw, Bwd) = d x_dot / d (x, u, w_g, w_g_dot) at (x, u, 0, 0) by complex step (exact). With
        gust=False only A and B are computed (Bw, Bwd returned as None): the refresh of the nonlinear simulation's
        iteration matrix.

        The columns are evaluated in three groups, each in batches of at most `chunk`: the strains (each column its
        own kinematics), the strain rates (one kinematics and the central difference of Jdot for the whole batch)
        and the rest (body velocities, attitude, inflow, inputs, gusts: one kinematics, no Jdot). A mixed batch
        would run every column through the Jdot difference and its own kinematics; since each row of the batched
        residual is its own state's, the grouping changes only the cost (about half), not a bit of the result
        (tests, against the columns in plain order, ``grouped=False``, the reference).

        Parameters
        ----------
        x : array_like, shape (nx,)
            State.
        u : array_like, shape (nu,)
            Inputs.
        chunk : int, optional
            Columns evaluated per batch. Default 64.
        gust : bool, optional
            Compute Bw and Bwd too. Default True.
        grouped : bool, optional
            Evaluate the columns grouped by kind (default) or in plain order (the reference).

        Returns
        -------
        A, B, Bw, Bwd : numpy.ndarray
            The Jacobians (Bw, Bwd None without `gust`).
        """
        x = np.asarray(x, float)
        u = np.asarray(u, float)
        ns, nx, nu = self.ns, self.nx, self.nu
        n_all = nx + nu + (2 * ns if gust else 0)
        base = np.concatenate([x, u, np.zeros(2 * ns)])
        strains, rates = np.arange(nx)[self.index["q"]], np.arange(nx)[self.index["qd"]]
        rest = np.setdiff1d(np.arange(n_all), np.concatenate([strains, rates]))
        D = np.empty((n_all, nx))
        for cols in (strains, rates, rest) if grouped else (np.arange(n_all),):
            for j0 in range(0, len(cols), chunk):
                c = cols[j0:j0 + chunk]
                P = np.repeat(base[None].astype(complex), len(c), axis=0)
                P[np.arange(len(c)), c] += 1j * COMPLEX_STEP
                xd = self.evaluate(P[:, :nx], P[:, nx:nx + nu], P[:, nx + nu:nx + nu + ns], P[:, nx + nu + ns:])[0]
                D[c] = xd.imag / COMPLEX_STEP
        D = D.T
        a, b = nx, nx + nu
        if not gust:
            return D[:, :a], D[:, a:b], None, None
        return D[:, :a], D[:, a:b], D[:, b:b + ns], D[:, b + ns:]

    def linearize(self, trim: FlexibleTrim) -> LinearModel:
        """The linear model about a trim (exact complex-step Jacobians, thesis eq. 2.15-2.22).

        Parameters
        ----------
        trim : FlexibleTrim
            The trim.

        Returns
        -------
        LinearModel
            A, B, Bw, Bwd and the state index.
        """
        A, B, Bw, Bwd = self.jacobians(trim.x, trim.u)
        return LinearModel(A, B, Bw, Bwd, trim, dict(self.index))

    # -- outputs ------------------------------------------------------------------------------------------------
    def output_matrix(self, trim: FlexibleTrim) -> tuple[np.ndarray, list[str]]:
        """Rows of y = C dx: plunge h (m), pitch theta (rad), vertical tip displacement in B (m), wing-root flat
        bending moment (N m, EI_flat k_y of the first wing element).

        Parameters
        ----------
        trim : FlexibleTrim
            The trim.

        Returns
        -------
        C : numpy.ndarray, shape (4, nx)
            The output rows.
        names : list of str
            ``plunge``, ``pitch``, ``tip_displacement``, ``root_moment``.
        """
        names = ["plunge", "pitch", "tip_displacement", "root_moment"]
        C = np.zeros((4, self.nx))
        C[0], C[1] = self.attitude_rows(trim)
        q0 = trim.eps[self.free]
        Zc = np.repeat(q0[None].astype(complex), self.nf, axis=0)
        Zc[np.arange(self.nf), np.arange(self.nf)] += 1j * COMPLEX_STEP
        ztip = self.beam.kinematics(self.full_strains(Zc), stations=[self.tip_station]).H[:, 0, 2, 3]
        C[2, self.index["q"]] = ztip.imag / COMPLEX_STEP
        j = int(np.nonzero(self.free == self.root_moment_strain)[0][0])
        C[3, self.index["q"].start + j] = self.root_EI
        return C, names

    def tip_height(self, eps) -> float:
        """Vertical position of the tip node in B, m, for the strains `eps`.

        Parameters
        ----------
        eps : array_like, shape (n_strains,)
            Full strains.

        Returns
        -------
        float
            The z coordinate in B, m (up positive).
        """
        return float(self.beam.kinematics(eps, stations=[self.tip_station]).H[0, 2, 3])

    def root_moment(self, eps) -> float:
        """Flat bending moment of the root-moment element, N m: EI_flat times its curvature change.

        Parameters
        ----------
        eps : array_like, shape (n_strains,)
            Full strains.

        Returns
        -------
        float
            The moment, N m.
        """
        return float(self.root_EI * (eps[self.root_moment_strain] - self.beam.eps0[self.root_moment_strain]))

    # -- free-free structure ------------------------------------------------------------------------------------
    def structural_mass_matrix(self, eps=None) -> np.ndarray:
        """M(eps) of zeta = (free strain rates, free twist components of B): the structure's and lumped masses'
        sum_k Jf_k^T M_k Jf_k, without the apparent mass of the air (the kinetic energy is 1/2 zeta^T M zeta).

        Parameters
        ----------
        eps : array_like, optional
            Full strains; default the initial ones.

        Returns
        -------
        numpy.ndarray, shape (nf + nrb, nf + nrb)
            The mass matrix.
        """
        eps = self.beam.eps0 if eps is None else np.asarray(eps)
        _, Jf = self._kin(eps[None])
        s = self._ms
        return np.einsum("kai,kac,kcj->ij", Jf[0, s], self._Mb, Jf[0, s])

    def free_free_modes(self, n_modes: int = 12) -> FreeFreeModes:
        """Vibration of the free-free aircraft in vacuo about the undeformed state: M(eps0) with the rigid-body
        columns of B, stiffness blockdiag(K, 0): the rigid-body modes come out at zero frequency (three symmetric
        ones, fore-aft, plunge and pitch, in the half model; six in the whole aircraft).

        Parameters
        ----------
        n_modes : int, optional
            Frequencies kept. Default 12.

        Returns
        -------
        FreeFreeModes
            Frequencies and the number of rigid-body modes.
        """
        M = self.structural_mass_matrix()
        K = linalg.block_diag(self._K, np.zeros((self.nrb, self.nrb)))
        w2 = np.sort(linalg.eigh(K, M, eigvals_only=True))
        freq = np.sign(w2) * np.sqrt(np.abs(w2))
        n_rigid = int(np.sum(np.abs(freq) < 1e-6 * np.abs(freq).max()))   # zero to round-off
        return FreeFreeModes(freq[:n_modes], n_rigid)

    def total_mass(self) -> float:
        """Mass of the whole aircraft (twice the beam's in the half model).

        Returns
        -------
        float
            Mass, kg.
        """
        return self.mass_factor * self.beam.total_mass()


class SymmetricFlexibleAircraft(FlexibleAircraftBase):
    """The right half of a symmetric flexible aircraft in longitudinal flight (module docstring for the model):
    B moves in the plane of symmetry (v_y, v_z, w_x), its attitude is the pitch angle theta, h the altitude."""

    rigid_components = (1, 2, 3)
    kinematic_states = (("theta", 1), ("h", 1))
    thrust_share = 0.5
    mass_factor = 2.0

    def body_rotation(self, x):
        """Rotation matrices of B in the inertial frame: the pitch rotation about x_B.

        Parameters
        ----------
        x : numpy.ndarray, shape (B, nx)
            States.

        Returns
        -------
        numpy.ndarray, shape (B, 3, 3)
            The rotation matrices.
        """
        th = x[:, self.index["theta"]]
        c, s = np.cos(th), np.sin(th)
        R = np.zeros((x.shape[0], 3, 3), dtype=np.result_type(th, float))
        R[:, 0, 0] = 1.0
        R[:, 1, 1], R[:, 1, 2], R[:, 2, 1], R[:, 2, 2] = c, -s, s, c
        return R

    def kinematic_rates(self, x, beta, R):
        # theta' = w_x; h' = vertical component of the velocity of B (v_x = 0)
        """theta' = w_x and h' = the vertical inertial velocity of B.

        Parameters
        ----------
        x : numpy.ndarray, shape (B, nx)
            States.
        beta : numpy.ndarray, shape (B, 3)
            (v_y, v_z, w_x) of B.
        R : numpy.ndarray, shape (B, 3, 3)
            Rotation of B.

        Returns
        -------
        numpy.ndarray, shape (B, 2)
            (theta', h').
        """
        hdot = R[:, 2, 1] * beta[:, 0] + R[:, 2, 2] * beta[:, 1]
        return np.stack([beta[:, 2], hdot], axis=1)

    def state(self, q, theta, speed, h=None):
        """Level-flight state: strains q, pitch theta, inertial velocity (0, speed, 0) horizontal, zero rates.

        Parameters
        ----------
        q : array_like, shape (nf,)
            Free strains.
        theta : float
            Pitch angle, rad.
        speed : float
            Horizontal inertial speed, m/s.
        h : float, optional
            Altitude, m; default the model's.

        Returns
        -------
        numpy.ndarray, shape (nx,)
            The state (body-axis velocity from theta and speed, inflow zero).
        """
        q = np.asarray(q)
        x = np.zeros(q.shape[:-1] + (self.nx,), dtype=np.result_type(q, theta, float))
        x[..., self.index["q"]] = q
        x[..., self.index["beta"].start] = speed * np.cos(theta)
        x[..., self.index["beta"].start + 1] = -speed * np.sin(theta)
        x[..., self.index["theta"]] = theta
        x[..., self.index["h"]] = self.altitude if h is None else h
        return x

    def pitch(self, X) -> np.ndarray:
        """Pitch angle (rad) of a batch of states: the theta state.

        Parameters
        ----------
        X : array_like, shape (B, nx) or (nx,)
            States.

        Returns
        -------
        numpy.ndarray, shape (B,)
            Pitch angles, rad.
        """
        return np.atleast_2d(X)[:, self.index["theta"]]

    def altitude_of(self, X) -> np.ndarray:
        """Altitude (m) of a batch of states: the h state.

        Parameters
        ----------
        X : array_like, shape (B, nx) or (nx,)
            States.

        Returns
        -------
        numpy.ndarray, shape (B,)
            Altitudes, m.
        """
        return np.atleast_2d(X)[:, self.index["h"]]

    def attitude_rows(self, trim: FlexibleTrim) -> tuple[np.ndarray, np.ndarray]:
        """Rows of C giving plunge (m) and pitch (rad) deviations from the states.

        Parameters
        ----------
        trim : FlexibleTrim
            The trim.

        Returns
        -------
        plunge : numpy.ndarray, shape (nx,)
            Row of the plunge deviation, m.
        pitch : numpy.ndarray, shape (nx,)
            Row of the pitch deviation, rad.
        """
        plunge, pitch = np.zeros(self.nx), np.zeros(self.nx)
        plunge[self.index["h"]] = 1.0
        pitch[self.index["theta"]] = 1.0
        return plunge, pitch


# ---------------------------------------------------------------------------------------------------------------
# Stability sweeps
# ---------------------------------------------------------------------------------------------------------------
def open_loop_roots(model: FlexibleAircraftBase, trim: FlexibleTrim, evaluator=None) -> np.ndarray:
    """Eigenvalues of the state matrix A at a trim: ``model.linearize(trim).eigenvalues()`` without the gust
    columns (B_w, B_wd), which the eigenvalues do not need. The columns of A are the same complex-step evaluations
    (each row of a batched residual is its own state's), so A and its eigenvalues are those of `linearize` to the
    last bit (tests).

    Parameters
    ----------
    model : FlexibleAircraftBase
        The aircraft.
    trim : FlexibleTrim
        The trim.
    evaluator : object, optional
        What takes the Jacobians: an object with this model's ``jacobians(x, u, gust=False)``, e.g.
        aselib.aircraft.bwb.compiled.CompiledResidual(model) (equal to round-off); default the model's numpy
        :meth:`~FlexibleAircraftBase.jacobians`, the reference.

    Returns
    -------
    numpy.ndarray of complex
        The eigenvalues, 1/s.
    """
    A, _, _, _ = (model if evaluator is None else evaluator).jacobians(trim.x, trim.u, gust=False)
    return linalg.eigvals(A)


@dataclass
class RootLocus:
    """Trims and eigenvalues of the linear model along a speed sweep (:func:`root_locus`).

    Attributes
    ----------
    speeds : numpy.ndarray
        Speeds, m/s.
    roots : list of numpy.ndarray
        Eigenvalues at each speed, 1/s.
    trims : list of FlexibleTrim
        Trim at each speed.
    growth : numpy.ndarray
        Largest real part of the oscillatory roots (|imag| > min_frequency), 1/s; -inf where none.
    """
    speeds: np.ndarray
    roots: list
    trims: list
    growth: np.ndarray           # largest real part of the oscillatory flexible roots (|imag| > min_frequency)


def root_locus(model: SymmetricFlexibleAircraft, speeds, min_frequency: float = 1.0, trim_start=None,
               make_evaluator=None) -> RootLocus:
    """Trim and linearise at each speed (warm-started); eigenvalues; the growth rate of the flexible roots.

    Parameters
    ----------
    model : SymmetricFlexibleAircraft
        The aircraft.
    speeds : array_like
        Speeds, m/s (each trim starts from the previous one).
    min_frequency : float, optional
        Smallest |imag| (rad/s) of a root counted as oscillatory. Default 1.
    trim_start : FlexibleTrim, optional
        Starting point of the first trim.
    make_evaluator : callable, optional
        ``make_evaluator(model)`` makes the residual's evaluator of the trims and eigenvalues, as in
        :func:`instability_speed_search`; default the model's numpy methods.

    Returns
    -------
    RootLocus
        The sweep.
    """
    speeds = np.asarray(speeds, float)
    roots, trims, growth = [], [], []
    t = trim_start
    evaluator = None if make_evaluator is None else make_evaluator(model)
    for U in speeds:
        t = model.trim(U, start=t, evaluator=evaluator)
        r = open_loop_roots(model, t, evaluator)
        roots.append(r)
        trims.append(t)
        osc = np.abs(r.imag) > min_frequency
        growth.append(np.max(r.real[osc]) if np.any(osc) else -np.inf)
    return RootLocus(speeds, roots, trims, np.array(growth))


def instability_speed_search(model: SymmetricFlexibleAircraft, speeds, min_frequency: float = 1.0,
                             xtol: float = 0.05, make_evaluator=None):
    """First speed of `speeds` (increasing grid) where an oscillatory root (|imag| > min_frequency) has a positive
    real part, refined by Brent's method on the largest real part; (speed, the frequency there). nan if none.

    Parameters
    ----------
    model : SymmetricFlexibleAircraft
        The aircraft.
    speeds : array_like
        Increasing speed grid, m/s.
    min_frequency : float, optional
        Smallest |imag| of an oscillatory root, rad/s. Default 1.
    xtol : float, optional
        Speed tolerance of Brent's method, m/s. Default 0.05.
    make_evaluator : callable, optional
        ``make_evaluator(model)`` makes what evaluates the residual and its Jacobians for the trims and eigenvalues
        (an object with the model's ``evaluate`` and ``jacobians``), e.g. the class
        aselib.aircraft.bwb.compiled.CompiledResidual (the same equations, equal to round-off, about four times
        faster here); default the model's numpy methods, the reference.

    Returns
    -------
    speed : float
        The instability speed, m/s (nan if none on the grid or already unstable at its first speed).
    frequency : float
        |imag| of the critical root there, rad/s.
    """
    from scipy import optimize

    speeds = np.asarray(speeds, float)
    # Every point is a trim from a given start, then the eigenvalues there. Brent's method starts from the
    # bracket's ends, the upper one trimmed from the lower one's trim as on the grid, and returns a speed it has
    # evaluated: those two points are looked up (the same trim from the same start), not computed again.
    points = {}
    evaluator = None if make_evaluator is None else make_evaluator(model)

    def growth(U, start):
        key = (float(U), id(start))
        if key not in points:
            t = model.trim(U, start=start, evaluator=evaluator)
            r = open_loop_roots(model, t, evaluator)
            osc = np.abs(r.imag) > min_frequency
            i = int(np.argmax(np.where(osc, r.real, -np.inf)))
            points[key] = float(r.real[i]), float(abs(r.imag[i])), t
        return points[key]

    prev = None
    for U in speeds:
        g, w, t = growth(U, prev[2] if prev else None)
        if g > 0:
            if prev is None:
                return float("nan"), float("nan")
            lo, t_lo = prev[0], prev[2]
            Uc = optimize.brentq(lambda s: growth(s, t_lo)[0], lo, U, xtol=xtol)
            return float(Uc), growth(Uc, t_lo)[1]
        prev = (U, g, t)
    return float("nan"), float("nan")


# ---------------------------------------------------------------------------------------------------------------
# LQR on strains and strain rates (thesis eq. 2.23-2.31) and linear time responses
# ---------------------------------------------------------------------------------------------------------------
@dataclass
class StrainLQR:
    """u = u0 - K dx from an LQR whose state weights are on the strain and strain-rate states only (thesis
    sec. 2.2); K uses every state but altitude (feedback "full") or the strains and strain rates only ("strains").
    riccati_residual: |A^T P + P A - P B R^-1 B^T P + Q| over its largest term (the solution's accuracy).

    Attributes
    ----------
    K : numpy.ndarray, shape (n_controls, nx)
        The gain (zero in the columns the feedback leaves out).
    Q : numpy.ndarray, shape (nx, nx)
        The state weight.
    R : numpy.ndarray, shape (n_controls, n_controls)
        The control weight.
    design_eigenvalues : numpy.ndarray
        Eigenvalues of the design model's closed loop.
    riccati_residual : float
        Relative residual of the Riccati solution.
    """

    K: np.ndarray                # (n_controls, nx): zero in the columns the feedback leaves out
    Q: np.ndarray
    R: np.ndarray
    design_eigenvalues: np.ndarray
    riccati_residual: float = float("nan")


def strain_lqr(lin: LinearModel, max_strain: float, max_strain_rate: float, max_control: float,
               q_weight: float = 1.0, r_weight: float = 1.0, feedback: str = "full") -> StrainLQR:
    """LQR with Bryson's rule weights on the strain and strain-rate states only (thesis eq. 2.23-2.31):
    Q_ii = q_weight / max_i^2 on strains and strain rates, zero elsewhere; R = r_weight / max_control^2 on the
    control surfaces (thrust held at trim). The Riccati equation is solved by scipy's balanced Schur method
    (solve_continuous_are): on the BWB (strain modes from 0.1 to 1.5e4 rad/s) python-control's lqr (slycot
    SB02MD, unbalanced) left a relative residual of 2e-4 and a gain that moved by 1e-5 for a 1e-15 change of A,
    against 5e-12 and 1e-12 here (measured 2026-12-18; tests/aircraft/bwb/test_flight.py checks both properties).

    feedback = "full": the Riccati solution of the whole linear model (the altitude state, which feeds nothing back
    at constant density, left out): the weights are on strains only, the gain uses every state.
    feedback = "strains": the Riccati solution of the structural subsystem (strain and strain-rate rows and
    columns of A; rigid body and inflow held at trim), so the gain acts on strains and strain rates only.

    Parameters
    ----------
    lin : LinearModel
        The linear model.
    max_strain : float
        Largest acceptable strain (Bryson), 1/m.
    max_strain_rate : float
        Largest acceptable strain rate, 1/(m s).
    max_control : float
        Largest acceptable deflection, rad.
    q_weight : float, optional
        Factor on Q. Default 1.
    r_weight : float, optional
        Factor on R. Default 1.
    feedback : str, optional
        ``"full"`` (default) or ``"strains"``.

    Returns
    -------
    StrainLQR
        The gain and its weights.

    Raises
    ------
    ValueError
        For a non-positive scale or weight, or another `feedback`.
    """
    for name, v in (("max_strain", max_strain), ("max_strain_rate", max_strain_rate),
                    ("max_control", max_control), ("q_weight", q_weight), ("r_weight", r_weight)):
        if not (np.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be positive, got {v}")
    if feedback not in ("full", "strains"):
        raise ValueError(f"feedback must be 'full' or 'strains', got {feedback!r}")
    ix = lin.index
    nf = ix["q"].stop
    n = lin.A.shape[0]
    nc = lin.B.shape[1] - 1
    e = np.arange(2 * nf)
    qdiag = np.zeros(n)
    qdiag[e] = q_weight * np.r_[np.full(nf, 1 / max_strain ** 2), np.full(nf, 1 / max_strain_rate ** 2)]
    keep = e if feedback == "strains" else np.array([i for i in range(n) if i != ix["h"]])
    A = lin.A[np.ix_(keep, keep)]
    B = lin.B[np.ix_(keep, np.arange(nc))]
    Q = np.diag(qdiag[keep])
    R = r_weight * np.eye(nc) / max_control ** 2
    P = linalg.solve_continuous_are(A, B, Q, R)
    Kk = np.linalg.solve(R, B.T @ P)
    AtP = A.T @ P
    terms = (AtP + AtP.T, P @ B @ Kk, Q)
    residual = np.abs(terms[0] - terms[1] + terms[2]).max() / max(np.abs(t).max() for t in terms)
    K = np.zeros((nc, n))
    K[:, keep] = Kk
    return StrainLQR(K, np.diag(qdiag), R, linalg.eigvals(A - B @ Kk), float(residual))


def closed_loop_matrix(lin: LinearModel, lqr: StrainLQR | None, actuator_time: float | None = None) -> np.ndarray:
    """A - B_c K (u = u0 - K dx on the control surfaces, thrust held). With actuator_time tau (s) each surface is a
    first-order servo, delta' = (u_cmd - delta) / tau, and the matrix is that of (dx, delta): [[A, B_c], [-K/tau,
    -I/tau]] (open loop: K = 0).

    Parameters
    ----------
    lin : LinearModel
        The linear model.
    lqr : StrainLQR or None
        The gain; None for the open loop.
    actuator_time : float, optional
        Servo time constant, s; none by default.

    Returns
    -------
    numpy.ndarray
        The closed-loop matrix (nx, or nx + n_controls with servos).
    """
    nc = lin.B.shape[1] - 1
    if actuator_time is None:
        return lin.A if lqr is None else lin.A - lin.B[:, :nc] @ lqr.K
    K = np.zeros((nc, lin.A.shape[0])) if lqr is None else lqr.K
    return servo_loop_matrix(lin.A, lin.B[:, :nc], K, actuator_time)


def servo_loop_matrix(A, B_c, K, actuator_time: float) -> np.ndarray:
    """[[A, B_c], [-K/tau, -I/tau]]: the loop u_cmd = -K dx through first-order servos delta' = (u_cmd - delta)/tau,
    state (dx, delta).

    Parameters
    ----------
    A : numpy.ndarray, shape (nx, nx)
        Plant state matrix.
    B_c : numpy.ndarray, shape (nx, n_controls)
        Control-surface columns of B.
    K : numpy.ndarray, shape (n_controls, nx)
        The gain.
    actuator_time : float
        Servo time constant tau, s; positive.

    Returns
    -------
    numpy.ndarray, shape (nx + n_controls, nx + n_controls)
        The loop matrix.

    Raises
    ------
    ValueError
        If `actuator_time` is not positive.
    """
    if not (np.isfinite(actuator_time) and actuator_time > 0):
        raise ValueError(f"actuator_time must be positive (s), got {actuator_time}")
    nc = B_c.shape[1]
    return np.block([[A, B_c], [-K / actuator_time, -np.eye(nc) / actuator_time]])


@dataclass
class LinearResponse:
    """A time response of the linear model (:func:`linear_response`).

    Attributes
    ----------
    t : numpy.ndarray, shape (n_t,)
        Time, s.
    x : numpy.ndarray, shape (n_t, nx)
        State deviations from trim.
    y : dict of str to numpy.ndarray
        Output name -> deviations (SI; pitch in rad).
    control : numpy.ndarray, shape (n_t, n_controls)
        Control-surface deviations, rad.
    """
    t: np.ndarray
    x: np.ndarray                # (n_t, nx) deviations from trim
    y: dict                      # output name -> (n_t,) deviations (SI; pitch in rad)
    control: np.ndarray          # (n_t, n_controls) deviation of the control surfaces (rad)


def strip_forward_positions(model: SymmetricFlexibleAircraft, trim: FlexibleTrim) -> np.ndarray:
    """Forward (y_B) position of every strip at trim (m): how far ahead of B's origin it meets a frozen gust.

    Parameters
    ----------
    model : SymmetricFlexibleAircraft
        The aircraft.
    trim : FlexibleTrim
        The trim.

    Returns
    -------
    numpy.ndarray, shape (n_strips,)
        Forward positions, m.
    """
    H = model.beam.kinematics(trim.eps, stations=model.aero.stations).H
    return H[:, 1, 3]


def linear_response(model: SymmetricFlexibleAircraft, lin: LinearModel, lqr: StrainLQR | None, t, wg, wgd,
                    max_state: float = 1e6, actuator_time: float | None = None) -> LinearResponse:
    """Response of the linear model to per-strip gust velocities wg (n_t, ns) and rates wgd, open loop (lqr None)
    or with u = -K dx (through first-order servos of time constant actuator_time, if given); exact zero-order-hold
    discretisation on the uniform grid t. Raises RuntimeError when a state exceeds max_state (diverging).

    Parameters
    ----------
    model : SymmetricFlexibleAircraft
        The aircraft.
    lin : LinearModel
        Its linear model.
    lqr : StrainLQR or None
        The gain; None for the open loop.
    t : array_like
        Uniform time grid, s.
    wg : array_like, shape (n_t, n_strips)
        Gust velocity per strip, m/s.
    wgd : array_like, shape (n_t, n_strips)
        Its rate, m/s^2.
    max_state : float, optional
        Largest |state| before the response is declared divergent. Default 1e6.
    actuator_time : float, optional
        Servo time constant, s; none by default.

    Returns
    -------
    LinearResponse
        States, outputs and controls.

    Raises
    ------
    ValueError
        If `t` is not uniform.
    RuntimeError
        When a state exceeds `max_state`.
    """
    t = np.asarray(t, float)
    dt = t[1] - t[0]
    if not np.allclose(np.diff(t), dt, rtol=1e-9, atol=1e-12):
        raise ValueError("t must be a uniform grid")
    A = closed_loop_matrix(lin, lqr, actuator_time)
    Bg = np.concatenate([lin.Bw, lin.Bwd], axis=1)
    nx = lin.A.shape[0]
    Bg = np.vstack([Bg, np.zeros((A.shape[0] - nx, Bg.shape[1]))])
    n, m = A.shape[0], Bg.shape[1]
    aug = np.zeros((n + m, n + m))
    aug[:n, :n], aug[:n, n:] = A * dt, Bg * dt
    E = linalg.expm(aug)
    Ad, Bd = E[:n, :n], E[:n, n:]
    w = np.concatenate([np.asarray(wg, float), np.asarray(wgd, float)], axis=1)
    X = np.zeros((len(t), n))
    for k in range(len(t) - 1):
        X[k + 1] = Ad @ X[k] + Bd @ w[k]
        if not np.all(np.abs(X[k + 1]) < max_state):
            raise RuntimeError(f"linear response diverges (state beyond {max_state:g}) at t = {t[k + 1]:.3g} s")
    C, names = model.output_matrix(lin.trim)
    Y = X[:, :nx] @ C.T
    nc = lin.B.shape[1] - 1
    if actuator_time is not None:
        ctrl = X[:, nx:]
    else:
        ctrl = np.zeros((len(t), nc)) if lqr is None else -X @ lqr.K.T
    return LinearResponse(t, X[:, :nx], dict(zip(names, Y.T)), ctrl)


def count_periods(t, y, window: float, prominence: float = 0.05) -> int:
    """Oscillation periods of y in [0, window]: local maxima with a prominence above `prominence` times the
    signal's range there (reading of the thesis's 'periods of vibration in the first four seconds').

    Parameters
    ----------
    t : array_like
        Time, s.
    y : array_like
        The signal.
    window : float
        End of the window, s.
    prominence : float, optional
        Smallest prominence as a fraction of the signal's range in the window. Default 0.05.

    Returns
    -------
    int
        Number of peaks (0 for a constant signal).
    """
    from scipy.signal import find_peaks

    t, y = np.asarray(t), np.asarray(y)
    sel = t <= window
    ys = y[sel]
    span = np.ptp(ys)
    if span == 0:
        return 0
    peaks, _ = find_peaks(ys, prominence=prominence * span)
    return int(len(peaks))


@dataclass
class FlatBendingCalibration:
    """Instability speed against the wing flat-bending factor, and the factor that best meets the target.

    Attributes
    ----------
    factors : numpy.ndarray
        The flat-bending factors swept.
    speeds : numpy.ndarray
        Instability speed per factor, m/s (nan: none in the search range).
    frequencies : numpy.ndarray
        Frequency of the critical root per factor, rad/s.
    target : float
        The target instability speed, m/s.
    factor : float
        The interpolated factor meeting the target, or the factor closest to it.
    bracketed : bool
        Whether the sweep spans the target (then `factor` meets it).
    """

    factors: np.ndarray
    speeds: np.ndarray           # instability speed per factor (nan: none in the search range)
    frequencies: np.ndarray      # rad/s of the critical root
    target: float
    factor: float                # interpolated factor meeting the target, or the factor closest to it
    bracketed: bool              # True when the sweep spans the target (then `factor` meets it)


def _factor_instability(build, search_speeds, min_frequency, xtol, make_evaluator, factor):
    return instability_speed_search(build(factor), search_speeds, min_frequency, xtol, make_evaluator)


def calibrate_flat_bending(build, factors, target: float, search_speeds, min_frequency: float = 1.0,
                           xtol: float = 0.05, mapper=None, make_evaluator=None) -> FlatBendingCalibration:
    """Instability speed (instability_speed_search) for each flat-bending factor; build(factor) makes the model.
    When the target lies between two factors' speeds, the factor is interpolated linearly between them (to be
    verified by the caller); otherwise the factor whose speed is nearest to the target is returned, bracketed
    False (no silent fit: the caller must report that the target is out of reach).

    The factors are independent: ``mapper(func, factors)`` (e.g. aselib.pipeline.sweep.map_cases, which runs them
    in parallel processes) computes them, by default one after another; each is the same function of its factor.

    Parameters
    ----------
    build : callable
        ``build(factor)`` -> the model.
    factors : array_like
        Factors, ascending.
    target : float
        Target instability speed, m/s.
    search_speeds : array_like
        Speed grid of each search, m/s.
    min_frequency : float, optional
        Smallest |imag| of an oscillatory root, rad/s. Default 1.
    xtol : float, optional
        Speed tolerance, m/s. Default 0.05.
    mapper : callable, optional
        ``mapper(func, factors)`` -> list in factor order; default one after another.
    make_evaluator : callable, optional
        Passed to :func:`instability_speed_search` (e.g. aselib.aircraft.bwb.compiled.CompiledResidual); default
        the models' numpy methods.

    Returns
    -------
    FlatBendingCalibration
        The sweep and the factor.

    Raises
    ------
    RuntimeError
        If no factor has an instability in the search range.
    """
    factors = np.asarray(factors, float)
    func = functools.partial(_factor_instability, build, search_speeds, min_frequency, xtol, make_evaluator)
    out = [func(f) for f in factors] if mapper is None else list(mapper(func, [float(f) for f in factors]))
    speeds = np.array([o[0] for o in out])
    freqs = np.array([o[1] for o in out])
    ok = np.isfinite(speeds)
    if not np.any(ok):
        raise RuntimeError(f"no instability in {search_speeds[0]:g}..{search_speeds[-1]:g} m/s for any factor")
    d = speeds - target
    for i in range(len(factors) - 1):
        if ok[i] and ok[i + 1] and d[i] * d[i + 1] <= 0 and d[i] != d[i + 1]:
            f = factors[i] + (factors[i + 1] - factors[i]) * d[i] / (d[i] - d[i + 1])
            return FlatBendingCalibration(factors, speeds, freqs, float(target), float(f), True)
    best = int(np.nanargmin(np.abs(np.where(ok, d, np.nan))))
    return FlatBendingCalibration(factors, speeds, freqs, float(target), float(factors[best]), False)


def discrete_gust_inputs(model: SymmetricFlexibleAircraft, trim: FlexibleTrim, t, amplitude: float, length: float,
                         offset: float):
    """Per-strip (w_g, dw_g/dt) of the thesis's 1-cos gust (eq. 2.32; aselib.dynamics.gusts.one_minus_cosine_gust_by_length)
    frozen in space, uniform along the span, its leading edge `offset` m ahead of B's origin at t = 0; each strip
    meets it according to its forward position (gust penetration at the trim speed).

    Parameters
    ----------
    model : SymmetricFlexibleAircraft
        The aircraft.
    trim : FlexibleTrim
        The trim.
    t : array_like
        Time, s.
    amplitude : float
        Peak gust velocity, m/s.
    length : float
        Gust length, m.
    offset : float
        Distance of its leading edge ahead of B's origin at t = 0, m.

    Returns
    -------
    wg : numpy.ndarray, shape (n_t, n_strips)
        Gust velocity at each strip, m/s (inertial +z).
    wgd : numpy.ndarray, shape (n_t, n_strips)
        Its rate, m/s^2.
    """
    from aselib.dynamics.gusts import gust_penetration, one_minus_cosine_gust_by_length

    t = np.asarray(t, float)
    y = strip_forward_positions(model, trim)
    x = np.stack([gust_penetration(t, trim.speed, edge_ahead=offset, point_ahead=yk) for yk in y], axis=1)
    wg = one_minus_cosine_gust_by_length(x, amplitude, length)
    # exact rate: w = (w0/2)(1 - cos(2 pi x/L)) on [0, L] -> dw/dt = V (w0/2)(2 pi/L) sin(2 pi x/L)
    inside = (x >= 0) & (x <= length)
    wgd = np.where(inside, trim.speed * 0.5 * amplitude * (2 * np.pi / length) * np.sin(2 * np.pi * x / length), 0.0)
    return wg, wgd


def dryden_gust_inputs(model: SymmetricFlexibleAircraft, trim: FlexibleTrim, t, sigma_w: float, L_w: float, seed: int,
                       smoothing_time: float | None = None):
    """Per-strip (w_g, dw_g/dt) of a seeded Dryden vertical gust (aselib.dynamics.gusts.dryden_time_series, MIL-spec form),
    frozen: a strip y metres ahead of B's origin sees the series y / V earlier (linear interpolation). The rate:
    with smoothing_time (s) the exact rate of the lagged series (see dryden_time_series: the raw Dryden rate is
    white noise), otherwise central differences of the sampled series (their size then depends on the step).

    Parameters
    ----------
    model : SymmetricFlexibleAircraft
        The aircraft.
    trim : FlexibleTrim
        The trim.
    t : array_like
        Uniform time grid, s.
    sigma_w : float
        RMS gust velocity, m/s.
    L_w : float
        Scale length, m.
    seed : int
        Random seed.
    smoothing_time : float, optional
        Time constant of the lag that makes the rate exact, s; none by default.

    Returns
    -------
    wg : numpy.ndarray, shape (n_t, n_strips)
        Gust velocity at each strip, m/s (inertial +z).
    wgd : numpy.ndarray, shape (n_t, n_strips)
        Its rate, m/s^2.
    """
    from aselib.dynamics.gusts import dryden_time_series

    t = np.asarray(t, float)
    dt = t[1] - t[0]
    y = strip_forward_positions(model, trim)
    lead = float(np.max(np.abs(y))) / trim.speed + dt
    series = dryden_time_series(t[-1] + 2 * lead, dt, trim.speed, sigma_w, L_w, seed, smoothing_time=smoothing_time)
    ts = series.t - lead
    wg = np.stack([np.interp(t + yk / trim.speed, ts, series.w) for yk in y], axis=1)
    if series.w_rate is not None:
        wgd = np.stack([np.interp(t + yk / trim.speed, ts, series.w_rate) for yk in y], axis=1)
    else:
        wgd = np.gradient(wg, dt, axis=0)
    return wg, wgd
