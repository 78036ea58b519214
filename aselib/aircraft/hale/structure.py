"""The flexible HALE aircraft independent of the flight condition: structure, masses, modes (talk, slides 33-35, 37).

* The wing is a 3-D beam finite-element model (:mod:`aselib.structures.beams`), a thick aluminium tube spar at the data file's
  spar chord fraction, sized by :func:`make_hale_aircraft` to the ultimate load factor (whole lift on the wing,
  less the wing's own weight: inertia relief), clamped to the fuselage at its root. Its displacement is
  d = Phi_r xi with the clamped (fixed-interface) vibration modes as shape functions (slide 33); the symmetric and
  antisymmetric modes are solved in mirrored subspaces and the symmetric ones kept.
* The fuselage, tails, payload and engines form one rigid body (assumption, stated in the data file), placed so the
  centre of mass of the undeformed aircraft gives the stated static margin; the body frame F_B has its origin O
  there, x forward, y right, z down.
* Inertia integrals of slide 34 from the finite-element mass matrix M_s (:meth:`HaleAircraft.inertia_integrals`):
  with R_t, R_r the nodal patterns of rigid translation and rotation about O, S1 = R_t' M_s Phi (int rho Phi),
  S2 = R_r' M_s Phi (int rho r~ Phi), X1 = (S1 xi)~ (int rho (Phi xi)~), S2 + X2 = R_r(r + d)' M_s Phi,
  J = R_r(r + d)' M_s R_r(r + d) + fuselage group, Mee = Phi' M_s Phi = I. The mass matrix of slide 37
  (:meth:`InertiaIntegrals.mass_matrix`) is [[m I, X1', S1], [X1, J0, S2 + X2], [S1', (S2 + X2)', Mee]], which
  equals T' M T with T = [R_t, R_r(r + d0), Phi].
* Root bending moment and stress per unit xi by the mode-displacement method (end forces of the root element), and
  the tip deflection per unit xi, for the outputs of the linear model.
* Checks and descriptions: :func:`free_free_model` (the whole aircraft as one free-free finite-element model),
  :func:`in_vacuo_frequencies` (slide 37's mass matrix with blockdiag(0_6, Kee)), :func:`mode_labels`.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Callable

import numpy as np
from scipy import linalg

from aselib.dynamics.atmosphere import G0
from aselib.structures.beams import BeamModel, BeamSection, Modes, rigid_body_modes, skew, tube_section
from aselib.aircraft.hale.data import HaleData, load_aircraft_data
from aselib.aero.vortex_lattice import Surface, tapered_chord, tapered_surface, flap_effectiveness

__all__ = ["InertiaIntegrals", "HaleAircraft", "make_hale_aircraft", "free_free_model", "in_vacuo_frequencies",
           "mode_labels"]


# ---------------------------------------------------------------------------------------------------------------
# The aircraft (structure, masses, aero geometry), independent of the flight condition
# ---------------------------------------------------------------------------------------------------------------
@dataclass
class InertiaIntegrals:
    """The inertia integrals of slide 34 about O (body axes), for a deformation xi.

    m (kg); S1 = int rho Phi (3 x n); S2 = int rho r~ Phi (3 x n); X1 = (int rho Phi xi)~ (3 x 3); X2 so that
    S2 + X2 = int rho (r + Phi xi)~ Phi; J = inertia tensor of the deformed aircraft (3 x 3); Mee (n x n).

    Attributes
    ----------
    m : float
        Total mass, kg.
    S1 : numpy.ndarray, shape (3, n)
        int rho Phi dV, kg per unit modal coordinate.
    S2 : numpy.ndarray, shape (3, n)
        int rho r~ Phi dV about O at the undeformed shape, kg m.
    X1 : numpy.ndarray, shape (3, 3)
        (int rho Phi xi dV)~, kg m.
    X2 : numpy.ndarray, shape (3, n)
        The deformation's addition to S2, kg m.
    J : numpy.ndarray, shape (3, 3)
        Inertia tensor of the deformed aircraft about O, kg m^2.
    Mee : numpy.ndarray, shape (n, n)
        Modal mass matrix Phi' M Phi.
    """

    m: float
    S1: np.ndarray
    S2: np.ndarray
    X1: np.ndarray
    X2: np.ndarray
    J: np.ndarray
    Mee: np.ndarray

    def mass_matrix(self) -> np.ndarray:
        """The (6 + n) mass matrix of slide 37: [[m I, X1', S1], [X1, J, S2 + X2], [S1', (S2 + X2)', Mee]].

        Returns
        -------
        numpy.ndarray, shape (6 + n, 6 + n)
            The symmetric mass matrix for [v, omega, xi-dot].
        """
        top = np.hstack([self.m * np.eye(3), self.X1.T, self.S1])
        mid = np.hstack([self.X1, self.J, self.S2 + self.X2])
        bot = np.hstack([self.S1.T, (self.S2 + self.X2).T, self.Mee])
        return np.vstack([top, mid, bot])


@dataclass
class HaleAircraft:
    """The flexible aircraft: wing beam model and modes, rigid fuselage group, lifting surfaces (SI, body axes).

    Attributes
    ----------
    data : HaleData
        The aircraft data it was built from.
    beam : aselib.structures.beams.BeamModel
        The wing finite-element model, nodes relative to O (the centre of mass).
    K, M : numpy.ndarray
        Stiffness and mass matrices of the wing beam (all DOFs).
    modes : aselib.structures.beams.Modes
        The symmetric clamped wing modes used as shape functions.
    all_modes : aselib.structures.beams.Modes
        All clamped modes computed (symmetric and antisymmetric).
    symmetric : numpy.ndarray of bool
        Which of `all_modes` are symmetric.
    root_node, tip_node : int
        Node indices of the wing root and of the right tip.
    wing_mass : float
        Wing mass (spar and non-structural), kg.
    spar_mass : float
        Spar mass, kg.
    rigid_points : list of tuple
        The fuselage group: (name, mass kg, position relative to O m, own inertia 3 x 3 kg m^2).
    wall : numpy.ndarray
        Spar tube wall thickness per element, m.
    outer_radius : numpy.ndarray
        Spar tube outer radius per element, m.
    wing, tail : aselib.aero.vortex_lattice.Surface
        The lifting-surface strips of the wing (with ailerons) and the horizontal tail.
    cg_station : float
        Station of the undeformed aircraft's centre of mass aft of the nose, m.
    neutral_point_station : float
        Station of the neutral point aft of the nose, m.
    mean_chord : float
        Mean aerodynamic chord, m.
    root_moment_modal : numpy.ndarray, shape (n_modes,)
        Root bending moment per unit modal coordinate, N m, tip-up positive.
    root_section_modulus : float
        I / r_o of the spar at the root, m^3.
    tip_z_modal : numpy.ndarray, shape (n_modes,)
        z displacement of the right tip per unit modal coordinate, m (down positive).
    stiffness_scale : float
        Factor on E and G after sizing (1 as designed).
    n_modes : int
        Number of shape functions (property).
    mass : float
        Total mass, kg (property).
    """

    data: HaleData
    beam: BeamModel
    K: np.ndarray
    M: np.ndarray
    modes: Modes                  # the symmetric clamped wing modes used as shape functions
    all_modes: Modes              # all clamped modes computed (symmetric and antisymmetric)
    symmetric: np.ndarray         # flags of all_modes
    root_node: int
    tip_node: int
    wing_mass: float
    spar_mass: float
    rigid_points: list            # (name, mass, position rel. O, own inertia 3x3) of the fuselage group
    wall: np.ndarray              # spar wall thickness per element
    outer_radius: np.ndarray
    wing: Surface
    tail: Surface
    cg_station: float             # of the undeformed aircraft, aft of the nose
    neutral_point_station: float
    mean_chord: float
    root_moment_modal: np.ndarray  # root bending moment per unit xi (N m), tip-up positive
    root_section_modulus: float    # I / r_o at the root (m^3)
    tip_z_modal: np.ndarray        # z displacement of the right tip per unit xi (down positive)
    stiffness_scale: float = 1.0

    @property
    def n_modes(self) -> int:
        return self.modes.shapes.shape[1]

    @property
    def mass(self) -> float:
        return self.wing_mass + sum(p[1] for p in self.rigid_points)

    def rigid_group_inertia(self) -> np.ndarray:
        """Inertia tensor of the rigid fuselage group about O.

        Returns
        -------
        numpy.ndarray, shape (3, 3)
            Sum of each point's own inertia and m (|r|^2 I - r r'), kg m^2.
        """
        J = np.zeros((3, 3))
        for _, mass, r, own in self.rigid_points:
            J += own + mass * (r @ r * np.eye(3) - np.outer(r, r))
        return J

    def rigid_group_first_moment(self) -> np.ndarray:
        """First moment of mass of the rigid fuselage group about O.

        Returns
        -------
        numpy.ndarray, shape (3,)
            Sum of m r over the group's points, kg m.
        """
        return sum(mass * r for _, mass, r, _ in self.rigid_points)

    def deformation(self, xi) -> np.ndarray:
        """Nodal displacements (n_nodes x 6) of the wing for modal coordinates xi.

        Parameters
        ----------
        xi : array_like, shape (n_modes,)
            Modal coordinates.

        Returns
        -------
        numpy.ndarray, shape (n_nodes, 6)
            Displacements (m) and rotations (rad) of each node.
        """
        return (self.modes.shapes @ np.asarray(xi, float)).reshape(-1, 6)

    def inertia_integrals(self, xi=None) -> InertiaIntegrals:
        """S1, S2, X1, X2, J, Mee (slide 34) about O, from the finite-element mass matrix; xi = 0 by default.

        Parameters
        ----------
        xi : array_like, shape (n_modes,), optional
            Modal coordinates of the deformation; zero by default.

        Returns
        -------
        InertiaIntegrals
            The integrals of the deformed aircraft (wing and fuselage group).
        """
        Phi = self.modes.shapes
        xi = np.zeros(self.n_modes) if xi is None else np.asarray(xi, float)
        R0 = rigid_body_modes(self.beam.nodes)
        Rd = rigid_body_modes(self.beam.nodes + self.deformation(xi)[:, :3])
        MPhi = self.M @ Phi
        S1 = R0[:, :3].T @ MPhi
        S2 = R0[:, 3:].T @ MPhi
        X2 = Rd[:, 3:].T @ MPhi - S2
        J = Rd[:, 3:].T @ self.M @ Rd[:, 3:] + self.rigid_group_inertia()
        s = S1 @ xi
        return InertiaIntegrals(self.mass, S1, S2, skew(s), X2, J, Phi.T @ MPhi)


def make_hale_aircraft(data: HaleData | None = None, n_modes: int = 6, stiffness_scale: float = 1.0, *,
                       spar_wall: Callable | None = None, wing_twist: Callable | None = None,
                       **unknown) -> HaleAircraft:
    """Build the aircraft from the data file: size the spar, place the CG, compute the clamped wing modes.

    The steps, each a function of this module: the lifting surfaces (:func:`hale_surfaces`), the spar wall sized
    at the ultimate load (:func:`size_spar`), the wing beam (:func:`wing_beam`), the mass layout that places the
    centre of gravity at the static margin (:func:`mass_layout`), and the symmetric clamped wing modes with the root
    bending moment per mode (:func:`wing_modes`).

    Parameters
    ----------
    data : HaleData, optional
        The aircraft data (default: the project's data file).
    n_modes : int
        Symmetric clamped wing modes kept (1 to 20).
    stiffness_scale : float
        Multiplies E and G after sizing (masses unchanged), for studies of the rigid limit.
    spar_wall : callable, optional
        A wing designed elsewhere (notebook 05's optimum): a function of eta = |y| / (b/2) at the element centres
        giving the tube wall (m) that replaces the sizing.
    wing_twist : callable, optional
        A function of eta giving the twist (rad) added to the wing incidence per strip.

    Returns
    -------
    HaleAircraft
        Span, area and masses come from `data` as usual.

    Other Parameters
    ----------------
    **unknown
        Refused: any other keyword is a TypeError (a misspelt option never passes silently).

    Raises
    ------
    TypeError
        On an unknown keyword argument.
    ValueError
        On an invalid `n_modes` or `stiffness_scale`, a spar that cannot carry the load, a `spar_wall` or
        `wing_twist` of the wrong shape or range, or masses inconsistent with the static margin.
    """
    if unknown:
        raise TypeError(f"make_hale_aircraft got unknown keyword arguments {sorted(unknown)}")
    data = load_aircraft_data() if data is None else data
    if not isinstance(n_modes, (int, np.integer)) or not (1 <= n_modes <= 20):
        raise ValueError(f"n_modes must be an integer from 1 to 20, got {n_modes!r}")
    if not (np.isfinite(stiffness_scale) and stiffness_scale > 0):
        raise ValueError(f"stiffness_scale must be positive, got {stiffness_scale!r}")
    wing, tail = hale_surfaces(data, wing_twist)
    wall, r_out = size_spar(data, wing, spar_wall)
    beam = wing_beam(data, wing, wall, r_out, stiffness_scale)
    layout = mass_layout(data, beam, wing, tail)
    # shift everything to O, the aircraft's centre of mass
    beam.nodes = beam.nodes - layout.origin
    for surf in (wing, tail):
        surf.x_quarter = surf.x_quarter - layout.origin[0]
        surf.x_ref = surf.x_ref - layout.origin[0]
    K, M = beam.assemble()
    n_half = int(data["aerodynamics.wing_panels_half_span"])
    wm = wing_modes(beam, K, M, n_half, n_modes, r_out, wall)
    return HaleAircraft(data, beam, K, M, wm.modes, wm.all_modes, wm.symmetric, n_half, 2 * n_half,
                        layout.wing_mass, layout.spar_mass, layout.rigid_points, wall, r_out, wing, tail,
                        -layout.origin[0], -layout.neutral_point_x, layout.mean_chord, wm.root_moment,
                        wm.root_section_modulus, wm.tip_z, stiffness_scale)


def hale_surfaces(d: HaleData, wing_twist: Callable | None = None) -> tuple[Surface, Surface]:
    """The wing and horizontal tail strips (slide 65 planform) in the nose frame (x = -station).

    Parameters
    ----------
    d : HaleData
        The aircraft data.
    wing_twist : callable, optional
        Twist (rad) added to the wing incidence, a function of eta = |y| / (b/2) at the strip centres.

    Returns
    -------
    (Surface, Surface)
        The wing (with ailerons) and the horizontal tail (all-moving elevator), Glauert flap effectiveness times
        the data file's correction.

    Raises
    ------
    ValueError
        If `wing_twist` does not return one finite angle per strip.
    """
    b, S, lam = d["geometry.wing_span"], d["geometry.wing_area"], d["geometry.wing_taper_ratio"]
    half = b / 2
    n_half = int(d["aerodynamics.wing_panels_half_span"])
    n_tail = int(d["aerodynamics.htail_panels_half_span"])
    spar_frac = d["geometry.wing_spar_chord_fraction"]
    a0 = d["airfoil.section_lift_curve_slope"]
    corr = d["aerodynamics.flap_effectiveness_correction"]
    tau_a = corr * flap_effectiveness(d["aerodynamics.aileron_chord_fraction"])
    tau_e = corr * flap_effectiveness(d["aerodynamics.elevator_chord_fraction"])
    a_start, a_end = d["aerodynamics.aileron_span_start"], d["aerodynamics.aileron_span_end"]
    wing = tapered_surface("wing", b, S, lam, n_half, -d["geometry.wing_root_quarter_chord_station"], spar_frac, a0,
                           d["geometry.wing_incidence"], d["airfoil.moment_coefficient_quarter_chord"],
                           d["airfoil.zero_lift_angle"],
                           lambda eta: ((np.abs(eta) >= a_start) & (np.abs(eta) <= a_end)).astype(float), tau_a)
    tail = tapered_surface("htail", d["geometry.htail_span"], d["geometry.htail_area"],
                           d["geometry.htail_taper_ratio"], n_tail, -d["geometry.htail_root_quarter_chord_station"],
                           0.25, d["airfoil.htail_section_lift_curve_slope"], d["geometry.htail_incidence"], 0.0, 0.0,
                           lambda eta: np.ones_like(eta), tau_e)
    if wing_twist is not None:
        eta_strips = np.abs(0.5 * (wing.y_edges[:-1] + wing.y_edges[1:])) / half
        twist = np.asarray(wing_twist(eta_strips), dtype=float)
        if twist.shape != eta_strips.shape or not np.all(np.isfinite(twist)):
            raise ValueError(f"wing_twist must return {eta_strips.size} finite angles (rad), one per strip")
        wing = dataclasses.replace(wing, incidence=wing.incidence + twist)
    return wing, tail


def size_spar(d: HaleData, wing: Surface, spar_wall: Callable | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The spar tube's wall per element, sized at the ultimate load factor (or handed in), and its outer radius.

    The whole lift acts on the wing, minus the wing's own weight at the same load factor (inertia relief); the
    sizing is iterated because the spar mass depends on the wall.

    Parameters
    ----------
    d : HaleData
        The aircraft data.
    wing : Surface
        The wing strips (:func:`hale_surfaces`).
    spar_wall : callable, optional
        A wall designed elsewhere, a function of eta = |y| / (b/2) at the element centres (m): no sizing.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        Wall thickness and outer radius per element (m).

    Raises
    ------
    ValueError
        When even a solid tube cannot carry the load, or `spar_wall` gives a wall of the wrong shape or outside
        (0, outer radius].
    """
    half = d["geometry.wing_span"] / 2
    n_ult = d["sizing.limit_load_factor"] * d["sizing.ultimate_factor"]
    lift_shape = wing.chord * wing.width * wing.Q.sum(axis=1)
    strip_lift = n_ult * d["mass.design_mass"] * G0 * lift_shape / lift_shape.sum()
    y_nodes = wing.y_edges
    y_mid = 0.5 * (y_nodes[:-1] + y_nodes[1:])
    sigma = d["material.ultimate_strength"]
    tc = d["airfoil.spar_thickness_to_chord"]
    r_out = d["sizing.spar_radius_fraction"] * 0.5 * tc * wing.chord
    rho_m = d["material.density"]
    m_ns_strip = d["mass.wing_nonstructural_areal_density"] * wing.chord * wing.width
    inboard_y = np.where(y_mid >= 0, y_nodes[:-1], y_nodes[1:])   # inboard edge of each strip
    outboard = (np.abs(y_mid)[None, :] > np.abs(inboard_y)[:, None]) & (np.sign(y_mid)[None, :]
                                                                          == np.sign(y_mid)[:, None])
    arm = np.clip(np.abs(y_mid)[None, :] - np.abs(inboard_y)[:, None], 0, None) * outboard
    if spar_wall is None:
        wall = np.full_like(r_out, d["sizing.minimum_wall"])
        for _ in range(30):
            m_spar_strip = rho_m * np.pi * (r_out**2 - (r_out - wall) ** 2) * wing.width
            net = strip_lift - n_ult * G0 * (m_spar_strip + m_ns_strip)
            moment = arm @ net                              # bending moment at each element's inboard end
            I_req = np.maximum(moment, 0.0) * r_out / sigma
            ri4 = r_out**4 - 4 * I_req / np.pi
            if np.any(ri4 <= 0):
                raise ValueError("the spar tube cannot carry the sizing load even when solid: increase the spar "
                                 "radius or the material strength")
            new = np.clip(r_out - ri4**0.25, d["sizing.minimum_wall"], r_out)
            if np.max(np.abs(new - wall)) < 1e-7:
                break
            wall = new
        return new, r_out
    wall = np.asarray(spar_wall(np.abs(y_mid) / half), dtype=float)
    if wall.shape != r_out.shape or not np.all(np.isfinite(wall)):
        raise ValueError(f"spar_wall must return {r_out.size} finite wall thicknesses (m), one per element")
    bad = (wall <= 0) | (wall > r_out)
    if np.any(bad):
        i = int(np.argmax(bad))
        raise ValueError(f"spar_wall {wall[i]:.4g} m at element {i} is outside (0, outer radius "
                         f"{r_out[i]:.4g} m]")
    return wall, r_out


def wing_beam(d: HaleData, wing: Surface, wall, r_out, stiffness_scale: float = 1.0) -> BeamModel:
    """The wing's finite-element beam at the spar line (nose frame): tube sections plus non-structural masses.

    Parameters
    ----------
    d : HaleData
        The aircraft data.
    wing : Surface
        The wing strips; one beam element per strip.
    wall, r_out : numpy.ndarray
        Spar wall and outer radius per element (m).
    stiffness_scale : float
        Multiplies E and G (masses unchanged).

    Returns
    -------
    BeamModel
        Nodes at the strip edges, tube sections with the chordwise stiffness factor, non-structural mass lumped
        half to each node of its strip at its chordwise offset.
    """
    lam, half = d["geometry.wing_taper_ratio"], d["geometry.wing_span"] / 2
    root_chord = 2 * d["geometry.wing_area"] / (d["geometry.wing_span"] * (1 + lam))
    spar_frac = d["geometry.wing_spar_chord_fraction"]
    y_nodes = wing.y_edges
    nodes = np.column_stack([np.zeros_like(y_nodes), y_nodes, np.zeros_like(y_nodes)])
    c_nodes = tapered_chord(y_nodes, root_chord, lam, half)
    nodes[:, 0] = -d["geometry.wing_root_quarter_chord_station"] - (spar_frac - 0.25) * c_nodes
    beam = BeamModel(nodes)
    E, G = d["material.youngs_modulus"], d["material.shear_modulus"]
    rho_m = d["material.density"]
    chordwise = d["sizing.chordwise_stiffness_factor"]
    ns_density = d["mass.wing_nonstructural_areal_density"]
    ns_offset = spar_frac - d["mass.wing_nonstructural_chord_fraction"]
    k_gyr = d["mass.wing_nonstructural_gyration_fraction"]
    for e in range(len(y_nodes) - 1):
        sec = tube_section(r_out[e], wall[e], E * stiffness_scale, G * stiffness_scale, rho_m)
        sec = BeamSection(sec.EA, sec.EIy, sec.EIz * chordwise, sec.GJ, sec.mass_per_length,
                          sec.polar_inertia_per_length)
        beam.add_element(e, e + 1, sec, orientation=(0.0, 0.0, 1.0))
        m_ns = ns_density * wing.chord[e] * wing.width[e]
        c_e = wing.chord[e]
        inertia = np.diag([0.0, 1.0, 1.0]) * 0.5 * m_ns * (k_gyr * c_e) ** 2
        for node in (e, e + 1):
            beam.add_point_mass(node, 0.5 * m_ns, offset=(ns_offset * c_e, 0.0, 0.0), inertia=inertia)
    return beam


@dataclass(frozen=True)
class MassLayout:
    """Where the masses sit (nose frame): the CG placed at the static margin, the rigid fuselage group around it.

    Attributes
    ----------
    origin : numpy.ndarray
        Position of the aircraft's centre of mass O in the nose frame (m).
    neutral_point_x : float
        x of the rigid aircraft's neutral point in the nose frame (m).
    mean_chord : float
        Mean aerodynamic chord (m).
    wing_mass, spar_mass : float
        Whole wing and its spar (kg), from the assembled mass matrix.
    rigid_points : list
        (name, mass, position relative to O, own inertia 3x3) of the fuselage group and the tails.
    """

    origin: np.ndarray
    neutral_point_x: float
    mean_chord: float
    wing_mass: float
    spar_mass: float
    rigid_points: list


def mass_layout(d: HaleData, beam: BeamModel, wing: Surface, tail: Surface) -> MassLayout:
    """The neutral point of the rigid aircraft, the CG at the static margin ahead of it, and the fuselage group
    placed so the design mass has that CG.

    Parameters
    ----------
    d : HaleData
        The aircraft data.
    beam : BeamModel
        The wing beam in the nose frame (:func:`wing_beam`).
    wing, tail : Surface
        The lifting surfaces in the nose frame.

    Returns
    -------
    MassLayout

    Raises
    ------
    ValueError
        When the design mass is below the wing and tail masses, or the fuselage group's centre of mass would fall
        outside the fuselage.
    """
    b, S, lam = d["geometry.wing_span"], d["geometry.wing_area"], d["geometry.wing_taper_ratio"]
    root_chord = 2 * S / (b * (1 + lam))
    mac = 2 / 3 * root_chord * (1 + lam + lam**2) / (1 + lam)
    ar = b**2 / S
    e_osw = d["aerodynamics.oswald_efficiency"]
    dw = d["aerodynamics.downwash_factor"] * 2 / (np.pi * e_osw * ar)
    cla_w = np.sum(wing.chord * wing.width * wing.Q.sum(axis=1)) / S
    lw = cla_w * S
    lt = np.sum(tail.chord * tail.width * tail.Q.sum(axis=1)) * (1 - dw * cla_w)
    x_np = (lw * wing.x_quarter.mean() + lt * tail.x_quarter.mean()) / (lw + lt)
    x_cg = x_np + d["mass.static_margin"] * mac
    _, M_nose = beam.assemble()
    R = rigid_body_modes(beam.nodes)
    rig = R.T @ M_nose @ R
    m_w = rig[0, 0]
    block = -rig[0:3, 3:6] / m_w                     # = skew(r_cg) of the wing (R_t' M R_r = -m r_cg~)
    cg_w = np.array([block[2, 1], block[0, 2], block[1, 0]])
    m_design = d["mass.design_mass"]
    tail_density = d["mass.tail_areal_density"]
    m_ht = tail_density * d["geometry.htail_area"]
    m_vt = tail_density * d["geometry.vtail_area"]
    x_ht = -d["geometry.htail_root_quarter_chord_station"]
    wing_mass = m_w                                  # from the assembled mass matrix (element lengths)
    spar_mass = m_w - d["mass.wing_nonstructural_areal_density"] * np.sum(wing.chord * wing.width)
    m_fus = m_design - wing_mass - m_ht - m_vt
    if m_fus <= 0:
        raise ValueError(f"design mass {m_design:.0f} kg is less than the wing and tail masses")
    x_fus = (m_design * x_cg - m_w * cg_w[0] - (m_ht + m_vt) * x_ht) / m_fus
    L_fus = d["geometry.fuselage_length"]
    if not (-L_fus < x_fus < 0):
        raise ValueError(f"the fuselage group's centre of mass would be {-x_fus:.1f} m aft of the nose, outside "
                         "the fuselage: the static margin or the masses are inconsistent")
    origin = np.array([x_cg, 0.0, 0.0])
    kp, kr = d["mass.fuselage_gyration_pitch"], d["mass.fuselage_gyration_roll"]
    c_ht = 2 * d["geometry.htail_area"] / (d["geometry.htail_span"] * (1 + d["geometry.htail_taper_ratio"]))
    rigid_points = [
        ("fuselage group", m_fus, np.array([x_fus, 0, 0]) - origin, m_fus * np.diag([kr**2, kp**2, kp**2])),
        ("horizontal tail", m_ht, np.array([x_ht, 0, 0]) - origin,
         m_ht * np.diag([d["geometry.htail_span"] ** 2 / 12, c_ht**2 / 12, d["geometry.htail_span"] ** 2 / 12])),
        ("vertical tail", m_vt, np.array([x_ht, 0, -0.5 * d["geometry.vtail_span"]]) - origin,
         m_vt * np.diag([d["geometry.vtail_span"] ** 2 / 12, d["geometry.vtail_span"] ** 2 / 12, 0.0])),
    ]
    # the vertical tail sits above the fuselage: shift the fuselage group down so the CG stays at z = 0
    z_shift = -(m_vt * rigid_points[2][2][2]) / m_fus
    rigid_points[0] = (rigid_points[0][0], m_fus, rigid_points[0][2] + np.array([0, 0, z_shift]),
                       rigid_points[0][3])
    return MassLayout(origin, x_np, mac, wing_mass, spar_mass, rigid_points)


@dataclass(frozen=True)
class WingModes:
    """The clamped wing modes and the modal root bending moment.

    Attributes
    ----------
    modes : Modes
        The `n_modes` symmetric clamped modes (the shape functions of the unified model).
    all_modes : Modes
        Symmetric and antisymmetric modes, by frequency.
    symmetric : numpy.ndarray
        Flags of `all_modes`.
    root_moment : numpy.ndarray
        Right-wing root bending moment per unit modal coordinate (N m), tip-up positive.
    root_section_modulus : float
        I / r_o of the spar at the root (m^3).
    tip_z : numpy.ndarray
        z displacement of the right tip per unit modal coordinate (down positive).
    """

    modes: Modes
    all_modes: Modes
    symmetric: np.ndarray
    root_moment: np.ndarray
    root_section_modulus: float
    tip_z: np.ndarray


def wing_modes(beam: BeamModel, K, M, n_half: int, n_modes: int, r_out, wall) -> WingModes:
    """Clamped wing modes (symmetric and antisymmetric subspaces solved apart) and the root moment per mode.

    The two halves are clamped at the root, so symmetric and antisymmetric modes are degenerate pairs: each is
    solved in its own subspace (displacements of the right half mirrored to the left, :func:`mirrored_modes`).

    Parameters
    ----------
    beam : BeamModel
        The wing beam about O.
    K, M : numpy.ndarray
        Its assembled stiffness and mass matrices.
    n_half : int
        Elements per half span (the root node's index).
    n_modes : int
        Modes kept in each subspace.
    r_out, wall : numpy.ndarray
        Spar outer radius and wall per element (m), for the root section modulus.

    Returns
    -------
    WingModes
    """
    root, tip = n_half, 2 * n_half
    sym_modes = mirrored_modes(beam, K, M, root, n_modes, +1)
    anti_modes = mirrored_modes(beam, K, M, root, n_modes, -1)
    omega_all = np.r_[sym_modes.omega, anti_modes.omega]
    order = np.argsort(omega_all, kind="stable")
    all_modes = Modes(omega_all[order], np.hstack([sym_modes.shapes, anti_modes.shapes])[:, order],
                      sym_modes.free_dofs)
    symmetric = np.r_[np.ones(n_modes, bool), np.zeros(n_modes, bool)][order]
    modes = sym_modes
    # root bending moment (right wing) per mode: end force of the first right element, sign tip-up positive
    right_root_element = n_half
    probe = np.zeros(beam.n_dof)
    free = np.setdiff1d(np.arange(beam.n_dof), np.r_[6 * root:6 * root + 6])
    probe_f = np.zeros(beam.n_dof)
    probe_f[6 * tip + 2] = -1.0                       # unit upward force at the right tip
    probe[free] = np.linalg.solve(K[np.ix_(free, free)], probe_f[free])
    sign = np.sign(beam.element_end_forces(right_root_element, probe)[4])
    root_moment = np.array([sign * beam.element_end_forces(right_root_element, modes.shapes[:, k])[4]
                            for k in range(n_modes)])
    r0, t0 = r_out[right_root_element], wall[right_root_element]
    section_modulus = np.pi / 4 * (r0**4 - (r0 - t0) ** 4) / r0
    tip_z = modes.shapes[6 * tip + 2, :].copy()
    return WingModes(modes, all_modes, symmetric, root_moment, section_modulus, tip_z)


def mirrored_modes(beam: BeamModel, K, M, root: int, n_modes: int, parity: int) -> Modes:
    """Clamped-root modes that are symmetric (parity +1) or antisymmetric (-1) about the plane y = 0.

    Nodes are mirror images in pairs (i, n - 1 - i) about the root node. Under the reflection y -> -y the DOFs
    [u_x, u_y, u_z, th_x, th_y, th_z] change sign as [+, -, +, -, +, -] (rotations are pseudovectors).

    Parameters
    ----------
    beam : aselib.structures.beams.BeamModel
        The whole wing (both halves), nodes mirrored about the root.
    K, M : numpy.ndarray
        Its stiffness and mass matrices.
    root : int
        The root node (clamped).
    n_modes : int
        Number of modes (lowest frequencies).
    parity : int
        +1 for symmetric, -1 for antisymmetric modes.

    Returns
    -------
    aselib.structures.beams.Modes
        Frequencies (rad/s) and mass-normalised shapes over all DOFs, each signed so that its largest entry is
        positive.
    """
    n_nodes = beam.n_nodes
    right = np.arange(root + 1, n_nodes)
    signs = np.array([1, -1, 1, -1, 1, -1], float) * parity
    B = np.zeros((6 * n_nodes, 6 * len(right)))
    for k, i in enumerate(right):
        j = n_nodes - 1 - i
        B[6 * i:6 * i + 6, 6 * k:6 * k + 6] = np.eye(6)
        B[6 * j:6 * j + 6, 6 * k:6 * k + 6] = np.diag(signs)
    values, vectors = linalg.eigh(B.T @ K @ B, B.T @ M @ B, subset_by_index=[0, n_modes - 1])
    shapes = B @ vectors
    for j in range(n_modes):
        if shapes[np.argmax(np.abs(shapes[:, j])), j] < 0:
            shapes[:, j] *= -1
    free = np.setdiff1d(np.arange(6 * n_nodes), np.r_[6 * root:6 * root + 6])
    return Modes(np.sqrt(np.clip(values, 0, None)), shapes, free)


# ---------------------------------------------------------------------------------------------------------------
# Checks and descriptions
# ---------------------------------------------------------------------------------------------------------------
def free_free_model(ac: HaleAircraft) -> BeamModel:
    """The whole aircraft as one free-free finite-element model: the wing beam with the rigid fuselage group
    attached to the root node by rigid links (for checking the unified model's in-vacuo dynamics).

    Parameters
    ----------
    ac : HaleAircraft
        The aircraft.

    Returns
    -------
    aselib.structures.beams.BeamModel
        The wing beam with the fuselage group's points as point masses at the root.
    """
    model = BeamModel(ac.beam.nodes.copy())
    model.elements = list(ac.beam.elements)
    model.point_masses = list(ac.beam.point_masses)
    root = ac.beam.nodes[ac.root_node]
    for _, mass, r, own in ac.rigid_points:
        model.add_point_mass(ac.root_node, mass, offset=r - root, inertia=own)
    return model


def in_vacuo_frequencies(ac: HaleAircraft, xi=None) -> np.ndarray:
    """Natural frequencies (rad/s) of the unified structural model without aerodynamics or gravity: mass matrix
    of slide 37 with stiffness blockdiag(0_6, Kee). Six zeros (rigid body) then the coupled elastic modes.

    Parameters
    ----------
    ac : HaleAircraft
        The aircraft.
    xi : array_like, optional
        Modal coordinates of the deformation the mass matrix is taken at; zero by default.

    Returns
    -------
    numpy.ndarray, shape (6 + n_modes,)
        The frequencies, ascending.
    """
    Mu = ac.inertia_integrals(xi).mass_matrix()
    Ku = linalg.block_diag(np.zeros((6, 6)), np.diag(ac.modes.omega**2))
    values = linalg.eigh(Ku, Mu, eigvals_only=True)
    return np.sqrt(np.clip(values, 0, None))


def mode_labels(ac: HaleAircraft, modes: Modes | None = None) -> list[str]:
    """Short descriptions of the modes ("1st flap bending", "1st torsion", ...) from their kinetic-energy split
    over the DOF types (flapwise u_z, in-plane u_x, torsion theta_y, ...).

    Parameters
    ----------
    ac : HaleAircraft
        The aircraft (its mass matrix weighs the energy).
    modes : aselib.structures.beams.Modes, optional
        The modes to label; default ``ac.modes``.

    Returns
    -------
    list of str
        One label per mode, numbered per kind.
    """
    modes = ac.modes if modes is None else modes
    kinds = {2: "flap bending", 0: "in-plane bending", 4: "torsion", 1: "axial", 3: "flap bending", 5: "in-plane"}
    counts: dict[str, int] = {}
    labels = []
    for j in range(modes.shapes.shape[1]):
        phi = modes.shapes[:, j]
        energy = (phi * (ac.M @ phi)).reshape(-1, 6).sum(axis=0)
        kind = kinds[int(np.argmax(energy))]
        counts[kind] = counts.get(kind, 0) + 1
        k = counts[kind]
        labels.append(f"{k}{'st' if k == 1 else 'nd' if k == 2 else 'rd' if k == 3 else 'th'} {kind}")
    return labels
