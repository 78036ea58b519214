"""Control-integrated aerostructural design optimisation of the HALE wing (talk slides 65-77), on OpenAeroStruct.

The source's MDO (slide 66) varies wing area, aspect ratio, twist and spar thickness, runs an MDA of unsteady panel
aerodynamics (ERA reduced-order model), co-rotational nonlinear beam, aerostructural trim and controller synthesis,
and maximises "endurance" under gust and manoeuvre stress constraints with the load alleviation controller off or
on (slide 74). This module is the documented stand-in:

* Engine: OpenAeroStruct (vortex lattice + tubular spar FE, coupled by block Gauss-Seidel; von Mises stresses
  aggregated by a KS function; OpenMDAO's SLSQP driver with analytic total derivatives).
* Design variables: span and a chord multiplier (hence area and aspect ratio; taper fixed at 0.48), twist control
  points (root fixed, the angle of attack carries the mean incidence), spar wall thickness control points, and one
  angle of attack per flight point.
* Points: cruise (80 m/s, trimmed for lift = weight: slide 73's trim, pitch balance not included since OpenAeroStruct
  has no tail here), limit manoeuvre n = 2.5, and the Pratt-formula gust load factor
  n_g = 1 + K_g rho_0 U_de V_e a / (2 W/S), K_g = 0.88 mu / (5.3 + mu), mu = 2 (W/S) / (rho c a g)
  (NACA Report 1206; a from Helmbold's formula with the section slope). All points fly at the cruise speed (linear
  aerodynamics: only the load factor matters for the stress distribution shape).
* Load alleviation (the "reduced load" route): the controller lowers the incremental load above 1 g by a fraction
  r, n_eff = 1 + (1 - r)(n - 1), at the gust point (r measured by notebook 03's MPC) and at the manoeuvre point
  (`maneuver_alleviation_reduction`, by default the same r: an assumption); r = 0 is OFF.
* Objective: minimum cruise power P = V (D_wing + q f_other) at the fixed cruise speed, i.e. maximum endurance
  t = E eta / P for a given stored energy. The slide-74 "endurance factor" is reported as C_L^(3/2) / C_D of the
  whole aircraft at cruise (the definition consistent with slide 74's own numbers: EF / (L/D) = C_L^(1/2));
  with `objective="endurance_factor"` it is maximised instead (then a cruise C_L cap matters: C_L <= cl_max).
* Constraints: lift = weight at every point, KS(von Mises / (sigma_ult / 1.5)) - 1 <= 0 at the manoeuvre and gust
  points, wall thickness <= tube radius, cruise C_L <= cl_max (1.2 V_stall margin).
"""
from __future__ import annotations

import os

os.environ.setdefault("OPENMDAO_REPORTS", "0")       # no report folders written next to the notebook

import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from aselib.dynamics.atmosphere import isa
from aselib.datafile import DATA_DIR, load_parameters

G0 = 9.80665
RHO0 = 1.225
DATA_FILE = DATA_DIR / "05_mdo_design.yaml"


class MDOError(ValueError):
    """Invalid settings or design, a failed aerostructural analysis, or an optimum that violates a constraint."""


class MDOInfeasibleError(MDOError):
    """The optimiser stopped at a design that violates its constraints."""


# --------------------------------------------------------------------------------------------------------------
# settings
# --------------------------------------------------------------------------------------------------------------
@dataclass
class MDOConfig:
    """All inputs of the optimisation (SI); `from_file` reads data/05_mdo_design.yaml.

    Attributes
    ----------
    span0 : float
        Baseline span (slide 65), m.
    area0 : float
        Baseline wing area, m^2.
    taper : float
        Taper ratio.
    spar_fraction : float
        Spar position, fraction of the chord.
    t_over_c : float
        Thickness-to-chord ratio of the tube's envelope.
    E, G : float
        Young's and shear moduli of the spar, Pa.
    density : float
        Spar material density, kg/m^3.
    sigma_ult : float
        Ultimate strength, Pa.
    safety_factor : float
        Factor between ultimate and allowable stress.
    fixed_mass : float
        Mass besides the wing (fuselage, payload, systems), kg.
    nonstructural_areal_weight : float
        Wing mass besides the spar, per unit area, kg/m^2.
    other_drag_area : float
        Drag area of the rest of the aircraft, m^2.
    section_lift_slope : float
        Airfoil lift-curve slope, 1/rad.
    cl_max : float
        Largest cruise lift coefficient allowed.
    num_y, num_x : int
        Vortex-lattice mesh nodes spanwise (full span, odd) and chordwise.
    speed : float
        Cruise speed, m/s.
    altitude : float
        Altitude, m.
    limit_load_factor : float
        Manoeuvre limit load factor.
    gust_velocity : float
        Design gust velocity (EAS), m/s.
    load_alleviation_reduction : float
        Fraction of the load above 1 g the controller removes, in [0, 1).
    span_min, span_max : float
        Span bounds, m.
    chord_scale_min, chord_scale_max : float
        Chord-multiplier bounds.
    twist_min, twist_max : float
        Twist bounds, deg.
    thickness_min, thickness_max : float
        Spar wall bounds, m.
    n_twist_cp, n_thickness_cp : int
        Control points of twist and wall.
    initial_thickness : float
        Wall of the baseline spar, m.
    optimizer_tol : float
        SLSQP tolerance.
    optimizer_maxiter : int
        SLSQP iteration limit.
    objective : str
        ``"power"`` (minimise) or ``"endurance_factor"`` (maximise).
    maneuver_alleviation_reduction : float or None
        Reduction at the manoeuvre point; None for the same as the gust's.
    free_planform : bool
        False holds span and chord scale at the starting design.
    maneuver_reduction : float
        The reduction applied at the manoeuvre point (property).
    root_chord0 : float
        Baseline root chord, m (property).
    atmosphere : aselib.dynamics.atmosphere.AtmosphereState
        ISA at the altitude (property).

    Raises
    ------
    MDOError
        For an unknown objective, a reduction outside [0, 1), an even or too small num_y, too few control points,
        or a lower bound not below its upper bound.
    """

    span0: float
    area0: float
    taper: float
    spar_fraction: float
    t_over_c: float
    E: float
    G: float
    density: float
    sigma_ult: float
    safety_factor: float
    fixed_mass: float
    nonstructural_areal_weight: float
    other_drag_area: float
    section_lift_slope: float
    cl_max: float
    num_y: int
    num_x: int
    speed: float
    altitude: float
    limit_load_factor: float
    gust_velocity: float
    load_alleviation_reduction: float
    span_min: float
    span_max: float
    chord_scale_min: float
    chord_scale_max: float
    twist_min: float            # deg
    twist_max: float            # deg
    thickness_min: float
    thickness_max: float
    n_twist_cp: int
    n_thickness_cp: int
    initial_thickness: float
    optimizer_tol: float
    optimizer_maxiter: int
    objective: str = "power"
    maneuver_alleviation_reduction: float | None = None     # None: the same fraction as for the gust
    free_planform: bool = True          # False: span and chord scale stay at the starting design (structure + twist)

    @property
    def maneuver_reduction(self) -> float:
        r = self.maneuver_alleviation_reduction
        return self.load_alleviation_reduction if r is None else r

    @classmethod
    def from_file(cls, path=DATA_FILE, **overrides) -> "MDOConfig":
        """The settings of the design file in SI (twist in degrees, as OpenAeroStruct takes it), with some replaced.

        Parameters
        ----------
        path : str or pathlib.Path, optional
            The design file; default data/05_mdo_design.yaml.
        **overrides
            Settings to replace, by field name.

        Returns
        -------
        MDOConfig
            The settings.

        Raises
        ------
        MDOError
            For an override that names no setting.
        """
        p = load_parameters(path)
        names = {"span0": "baseline.wing_span", "area0": "baseline.wing_area", "taper": "baseline.wing_taper_ratio",
                 "spar_fraction": "baseline.spar_chord_fraction", "t_over_c": "baseline.thickness_to_chord",
                 "E": "material.youngs_modulus", "G": "material.shear_modulus", "density": "material.density",
                 "sigma_ult": "material.ultimate_strength", "safety_factor": "material.safety_factor",
                 "fixed_mass": "mass.fixed_mass", "nonstructural_areal_weight": "mass.wing_nonstructural_areal_weight",
                 "other_drag_area": "aerodynamics.other_drag_area",
                 "section_lift_slope": "aerodynamics.section_lift_curve_slope",
                 "cl_max": "aerodynamics.cruise_cl_max", "num_y": "aerodynamics.num_y", "num_x": "aerodynamics.num_x",
                 "speed": "flight.cruise_speed", "altitude": "flight.altitude",
                 "limit_load_factor": "loads.limit_load_factor", "gust_velocity": "loads.gust_velocity",
                 "load_alleviation_reduction": "loads.load_alleviation_reduction"}
        for key in ("span_min", "span_max", "chord_scale_min", "chord_scale_max", "thickness_min", "thickness_max",
                    "n_twist_cp", "n_thickness_cp", "initial_thickness", "optimizer_tol", "optimizer_maxiter"):
            names[key] = f"design.{key}"
        values = {k: p.si(v) for k, v in names.items()}
        values["twist_min"] = p["design.twist_min"].given_value       # OpenAeroStruct takes twist in degrees
        values["twist_max"] = p["design.twist_max"].given_value
        for key in ("num_y", "num_x", "n_twist_cp", "n_thickness_cp", "optimizer_maxiter"):
            values[key] = int(round(values[key]))
        unknown = set(overrides) - set(cls.__dataclass_fields__)
        if unknown:
            raise MDOError(f"unknown setting(s) {sorted(unknown)}")
        values.update(overrides)
        return cls(**values)

    def __post_init__(self):
        if self.objective not in ("power", "endurance_factor"):
            raise MDOError(f"objective must be 'power' or 'endurance_factor', got {self.objective!r}")
        for key in ("load_alleviation_reduction", "maneuver_alleviation_reduction"):
            r = getattr(self, key)
            if r is not None and not 0.0 <= r < 1.0:
                raise MDOError(f"{key} must be in [0, 1), got {r}")
        if self.num_y < 5 or self.num_y % 2 == 0:
            raise MDOError(f"num_y must be odd and >= 5 (full-span nodes of a symmetric mesh), got {self.num_y}")
        if self.n_twist_cp < 2 or self.n_thickness_cp < 1:
            raise MDOError("need at least 2 twist and 1 thickness control points")
        for name in ("span", "chord_scale", "twist", "thickness"):
            lo, hi = getattr(self, f"{name}_min"), getattr(self, f"{name}_max")
            if not lo < hi:
                raise MDOError(f"bounds of {name}: min {lo} must be below max {hi}")

    @property
    def root_chord0(self) -> float:
        return 2 * self.area0 / (self.span0 * (1 + self.taper))

    @property
    def atmosphere(self):
        return isa(self.altitude)

    def bounds(self) -> dict:
        """The bounds of the design variables.

        Returns
        -------
        dict
            ``span`` (m), ``chord_scale``, ``twist_cp`` (deg), ``thickness_cp`` (m): (min, max) each; ``n_twist_free``.
        """
        n_tw = self.n_twist_cp - 1
        return {"span": (self.span_min, self.span_max), "chord_scale": (self.chord_scale_min, self.chord_scale_max),
                "twist_cp": (self.twist_min, self.twist_max), "thickness_cp": (self.thickness_min, self.thickness_max),
                "n_twist_free": n_tw}


@dataclass
class WingDesign:
    """The design variables: span [m], chord multiplier [-], twist control points tip -> root [deg] (root entry
    held at 0 by the optimiser), spar wall control points tip -> root [m].

    Attributes
    ----------
    span : float
        Span, m.
    chord_scale : float
        Chord multiplier of the baseline planform.
    twist_cp : numpy.ndarray
        Twist control points, tip -> root, deg.
    thickness_cp : numpy.ndarray
        Spar wall control points, tip -> root, m.
    """

    span: float
    chord_scale: float
    twist_cp: np.ndarray
    thickness_cp: np.ndarray

    def area(self, cfg: MDOConfig) -> float:
        """Wing area of the design.

        Parameters
        ----------
        cfg : MDOConfig
            The settings.

        Returns
        -------
        float
            area0 chord_scale span / span0, m^2.
        """
        return cfg.area0 * self.chord_scale * self.span / cfg.span0

    def aspect_ratio(self, cfg: MDOConfig) -> float:
        """Aspect ratio of the design.

        Parameters
        ----------
        cfg : MDOConfig
            The settings.

        Returns
        -------
        float
            span^2 / area.
        """
        return self.span ** 2 / self.area(cfg)


def baseline_design(cfg: MDOConfig) -> WingDesign:
    """The slide-65 wing with an untwisted uniform spar wall (the optimiser's starting point).

    Parameters
    ----------
    cfg : MDOConfig
        The settings.

    Returns
    -------
    WingDesign
        Baseline span, chord scale 1, zero twist, the initial wall.
    """
    return WingDesign(cfg.span0, 1.0, np.zeros(cfg.n_twist_cp), np.full(cfg.n_thickness_cp, cfg.initial_thickness))


def check_design(cfg: MDOConfig, design: WingDesign) -> None:
    """Raise MDOError naming any design variable that is outside its bounds or has the wrong size.

    Parameters
    ----------
    cfg : MDOConfig
        The settings.
    design : WingDesign
        The design.

    Raises
    ------
    MDOError
        For the wrong number of control points, a non-finite variable or one outside its bounds.
    """
    tw, th = np.asarray(design.twist_cp, float), np.asarray(design.thickness_cp, float)
    if tw.shape != (cfg.n_twist_cp,) or th.shape != (cfg.n_thickness_cp,):
        raise MDOError(f"design has {tw.size} twist and {th.size} thickness control points; the settings ask for "
                       f"{cfg.n_twist_cp} and {cfg.n_thickness_cp}")
    checks = [("span", np.array([design.span]), cfg.span_min, cfg.span_max, "m"),
              ("chord_scale", np.array([design.chord_scale]), cfg.chord_scale_min, cfg.chord_scale_max, "-"),
              ("twist_cp", tw, cfg.twist_min, cfg.twist_max, "deg"),
              ("thickness_cp", th, cfg.thickness_min, cfg.thickness_max, "m")]
    for name, vals, lo, hi, unit in checks:
        if not np.all(np.isfinite(vals)):
            raise MDOError(f"design variable {name!r} is not finite: {vals}")
        bad = np.flatnonzero((vals < lo - 1e-12) | (vals > hi + 1e-12))
        if bad.size:
            raise MDOError(f"design variable {name!r} = {vals[bad[0]]:.6g} {unit} (entry {bad[0]}) is outside its "
                           f"bounds [{lo:.6g}, {hi:.6g}] {unit}")


# --------------------------------------------------------------------------------------------------------------
# hand formulas (the checks and the gust load)
# --------------------------------------------------------------------------------------------------------------
def helmbold_lift_slope(aspect_ratio, section_slope: float = 2 * np.pi):
    """Helmbold's finite-wing lift slope a = a0 A / (sqrt(1 + (a0 / (pi A))^2) + a0 / (pi A)) (unswept).

    Parameters
    ----------
    aspect_ratio : float or array_like
        Aspect ratio A.
    section_slope : float, optional
        Airfoil lift slope a0, 1/rad. Default 2 pi.

    Returns
    -------
    float or numpy.ndarray
        Wing lift slope, 1/rad.
    """
    k = section_slope / (np.pi * aspect_ratio)
    return section_slope / (np.sqrt(1 + k ** 2) + k)


def pratt_gust_load_factor(wing_loading, mean_chord, lift_slope, rho, speed, gust_velocity):
    """Pratt's gust load factor increment (NACA Report 1206; 14 CFR 25.341 before amendment 25-86).

    Delta n = K_g rho_0 U_de V_e a / (2 W/S), K_g = 0.88 mu / (5.3 + mu), mu = 2 (W/S) / (rho c a g); U_de is an
    equivalent (EAS) gust velocity, V_e = V sqrt(rho / rho_0).

    Parameters
    ----------
    wing_loading : float
        W/S, N/m^2.
    mean_chord : float
        Mean geometric chord, m.
    lift_slope : float
        Wing lift slope, 1/rad.
    rho : float
        Air density, kg/m^3.
    speed : float
        True airspeed, m/s.
    gust_velocity : float
        Equivalent gust velocity U_de, m/s.

    Returns
    -------
    float
        Delta n.
    """
    mu = 2 * wing_loading / (rho * mean_chord * lift_slope * G0)
    kg = 0.88 * mu / (5.3 + mu)
    v_e = speed * np.sqrt(rho / RHO0)
    return kg * RHO0 * gust_velocity * v_e * lift_slope / (2 * wing_loading)


def alleviated_load_factor(n, reduction):
    """n_eff = 1 + (1 - r)(n - 1): the controller removes the fraction r of the load above 1 g.

    Parameters
    ----------
    n : float
        Load factor without the controller.
    reduction : float
        Fraction r removed, in [0, 1).

    Returns
    -------
    float
        n_eff.
    """
    return 1.0 + (1.0 - reduction) * (n - 1.0)


# --------------------------------------------------------------------------------------------------------------
# the OpenMDAO model
# --------------------------------------------------------------------------------------------------------------
POINTS = ("cruise", "maneuver", "gust")


def _om():
    import openmdao.api as om
    return om


def _surface(cfg: MDOConfig) -> dict:
    from openaerostruct.meshing.mesh_generator import generate_mesh

    mesh = generate_mesh({"num_y": cfg.num_y, "num_x": cfg.num_x, "wing_type": "rect", "symmetry": True,
                          "span": cfg.span0, "root_chord": cfg.root_chord0, "span_cos_spacing": 0.0,
                          "chord_cos_spacing": 0.0})
    return {"name": "wing", "symmetry": True, "S_ref_type": "projected", "mesh": mesh, "span": cfg.span0,
            "taper": cfg.taper, "fem_model_type": "tube", "chord_cp": np.ones(1),
            "twist_cp": np.zeros(cfg.n_twist_cp), "thickness_cp": np.full(cfg.n_thickness_cp, cfg.initial_thickness),
            "t_over_c_cp": np.array([cfg.t_over_c]), "CL0": 0.0, "CD0": 0.0, "k_lam": 0.05, "c_max_t": 0.3,
            "with_viscous": True, "with_wave": False, "E": cfg.E, "G": cfg.G, "yield": cfg.sigma_ult,
            "safety_factor": cfg.safety_factor, "mrho": cfg.density, "fem_origin": cfg.spar_fraction,
            "wing_weight_ratio": 1.0, "struct_weight_relief": True, "distributed_fuel_weight": False,
            "exact_failure_constraint": False}


def _gust_component(cfg: MDOConfig):
    om = _om()
    atm = cfg.atmosphere

    class GustLoad(om.ExplicitComponent):
        """Pratt gust load factor of the current design, alleviated by the controller (complex-step partials)."""

        def setup(self):
            self.add_input("S", 1.0, units="m**2")
            self.add_input("span", 1.0, units="m")
            self.add_input("mass", 1.0, units="kg")
            self.add_output("n_gust", 1.0)
            self.add_output("n_gust_eff", 1.0)
            self.declare_partials("*", "*", method="cs")

        def compute(self, inputs, outputs):
            S, b, m = inputs["S"], inputs["span"], inputs["mass"]
            a = helmbold_lift_slope(b ** 2 / S, cfg.section_lift_slope)
            dn = pratt_gust_load_factor(m * G0 / S, S / b, a, atm.density, cfg.speed, cfg.gust_velocity)
            outputs["n_gust"] = 1 + dn
            outputs["n_gust_eff"] = alleviated_load_factor(1 + dn, cfg.load_alleviation_reduction)

    return GustLoad()



_HISTORY_SOURCES = {"power": "performance.cruise_power", "endurance_factor": "performance.endurance_factor",
                    "wing_mass": "masses.wing_mass", "S": "planform.S", "CL": "AS_cruise.CL",
                    "failure_maneuver": "AS_maneuver.wing_perf.failure", "failure_gust": "AS_gust.wing_perf.failure",
                    "lw_cruise": "AS_cruise.L_equals_W", "lw_maneuver": "AS_maneuver.L_equals_W",
                    "lw_gust": "AS_gust.L_equals_W", "intersects": "AS_cruise.wing_perf.thickness_intersects"}


def _logging_slsqp(**options):
    """OpenMDAO's ScipyOptimizeDriver that keeps every objective evaluation in memory (`driver.log`).

    OpenMDAO's SQLite recorder commits once per case and dominated the run time; a component-based log is skipped
    by OpenMDAO's relevance pruning. The hook is the driver's objective callback (`_objfunc`).
    """
    om = _om()

    class LoggingSLSQP(om.ScipyOptimizeDriver):
        def __init__(self, **kw):
            super().__init__(**kw)
            self.log = []

        def _objfunc(self, x_new):
            value = super()._objfunc(x_new)
            prob = self._problem()
            self.log.append({k: np.array(prob.get_val(v)) for k, v in _HISTORY_SOURCES.items()})
            return value

    return LoggingSLSQP(**options)


@dataclass
class WingProblem:
    """The OpenMDAO problem and its settings (build with :func:`build_problem`).

    Attributes
    ----------
    cfg : MDOConfig
        The settings.
    prob : openmdao.api.Problem
        The problem (three aerostructural points).
    surface : dict
        OpenAeroStruct's surface dictionary.
    """

    cfg: MDOConfig
    prob: object
    surface: dict

    def set_design(self, design: WingDesign, alphas=(6.0, 15.0, 12.0)) -> None:
        """Set the design variables and the points' starting angles of attack.

        Parameters
        ----------
        design : WingDesign
            The design (checked against the bounds).
        alphas : tuple of float, optional
            Starting angles of attack of cruise, manoeuvre and gust, deg.
        """
        check_design(self.cfg, design)
        p = self.prob
        p.set_val("wing.geometry.span", design.span, units="m")
        p.set_val("wing.geometry.chord_cp", [design.chord_scale])
        p.set_val("wing.twist_cp", np.asarray(design.twist_cp, float), units="deg")
        p.set_val("wing.thickness_cp", np.asarray(design.thickness_cp, float), units="m")
        for name, a in zip(POINTS, alphas):
            p.set_val(f"alpha_{name}", a, units="deg")

    def design(self) -> WingDesign:
        """The design variables as the problem holds them.

        Returns
        -------
        WingDesign
            A copy.
        """
        p = self.prob
        return WingDesign(float(p.get_val("wing.geometry.span", units="m")[0]), float(p.get_val("wing.geometry.chord_cp")[0]),
                          p.get_val("wing.twist_cp", units="deg").copy(),
                          p.get_val("wing.thickness_cp", units="m").copy())


def build_problem(cfg: MDOConfig, *, driver: bool = True, cache_fem: bool = True) -> WingProblem:
    """Three aerostructural points (cruise, manoeuvre, gust) on one wing geometry; optimiser set up if `driver`
    (SLSQP logging every evaluation in memory: no recorder file is written).

    Parameters
    ----------
    cfg : MDOConfig
        The settings.
    driver : bool, optional
        Set up the optimiser and its objective and constraints. Default True.
    cache_fem : bool, optional
        Factorise each point's spar stiffness matrix once per design instead of once per Gauss-Seidel iteration
        (:class:`aselib.aircraft.hale.mdo_fem.CachedFEM`: the same results bit for bit). Default True; False
        keeps OpenAeroStruct's component as it is (the reference of the tests).

    Returns
    -------
    WingProblem
        The problem, set up.
    """
    om = _om()
    from openaerostruct.integration.aerostruct_groups import AerostructGeometry, AerostructPoint

    surface = _surface(cfg)
    atm = cfg.atmosphere
    mu = 1.458e-6 * atm.temperature ** 1.5 / (atm.temperature + 110.4)          # Sutherland's law
    prob = om.Problem(reports=False)
    model = prob.model
    ivc = om.IndepVarComp()
    ivc.add_output("v", cfg.speed, units="m/s")
    ivc.add_output("Mach_number", cfg.speed / atm.speed_of_sound)
    ivc.add_output("re", atm.density * cfg.speed / mu, units="1/m")
    ivc.add_output("rho", atm.density, units="kg/m**3")
    ivc.add_output("speed_of_sound", atm.speed_of_sound, units="m/s")
    ivc.add_output("CT", 0.5 / 3600, units="1/s")
    ivc.add_output("R", 1.0e6, units="m")
    ivc.add_output("empty_cg", np.zeros(3), units="m")
    ivc.add_output("fuel_mass", 0.0, units="kg")
    ivc.add_output("n_cruise", 1.0)
    ivc.add_output("n_maneuver", alleviated_load_factor(cfg.limit_load_factor, cfg.maneuver_reduction))
    for name in POINTS:
        ivc.add_output(f"alpha_{name}", 5.0, units="deg")
    model.add_subsystem("prob_vars", ivc, promotes=["*"])
    model.add_subsystem("wing", AerostructGeometry(surface=surface))
    model.add_subsystem("planform", om.ExecComp(f"S = {cfg.area0!r} * chord_scale * span / {cfg.span0!r}",
                                                S={"units": "m**2"}, span={"units": "m"}, chord_scale={"shape": 1}))
    model.connect("wing.geometry.span", "planform.span")
    model.connect("wing.geometry.chord_cp", "planform.chord_scale")
    w_ns = cfg.nonstructural_areal_weight / G0
    model.add_subsystem("masses", om.ExecComp(
        [f"W0 = {cfg.fixed_mass!r} + {w_ns!r} * S", f"wing_mass = spar_mass + {w_ns!r} * S",
         f"total_mass = {cfg.fixed_mass!r} + spar_mass + {w_ns!r} * S"],
        W0={"units": "kg"}, S={"units": "m**2"}, spar_mass={"units": "kg"}, wing_mass={"units": "kg"},
        total_mass={"units": "kg"}))
    model.connect("planform.S", "masses.S")
    model.connect("wing.structural_mass", "masses.spar_mass")
    model.add_subsystem("gust_load", _gust_component(cfg))
    model.connect("planform.S", "gust_load.S")
    model.connect("wing.geometry.span", "gust_load.span")
    model.connect("masses.total_mass", "gust_load.mass")
    load_source = {"cruise": "n_cruise", "maneuver": "n_maneuver", "gust": "gust_load.n_gust_eff"}
    for name in POINTS:
        pt = f"AS_{name}"
        model.add_subsystem(pt, AerostructPoint(surfaces=[surface], internally_connect_fuelburn=False))
        for var in ("v", "Mach_number", "re", "rho", "speed_of_sound", "CT", "R", "empty_cg"):
            model.connect(var, f"{pt}.{var}")
        model.connect("masses.W0", f"{pt}.W0")
        model.connect(f"alpha_{name}", f"{pt}.alpha")
        model.connect(load_source[name], f"{pt}.load_factor")
        model.connect(load_source[name], f"{pt}.coupled.load_factor")
        model.connect("fuel_mass", f"{pt}.total_perf.L_equals_W.fuelburn")
        model.connect("fuel_mass", f"{pt}.total_perf.CG.fuelburn")
        perf = f"{pt}.wing_perf."
        model.connect("wing.local_stiff_transformed", f"{pt}.coupled.wing.local_stiff_transformed")
        model.connect("wing.nodes", f"{pt}.coupled.wing.nodes")
        model.connect("wing.mesh", f"{pt}.coupled.wing.mesh")
        model.connect("wing.element_mass", f"{pt}.coupled.wing.element_mass")
        model.connect("wing.nodes", perf + "nodes")
        model.connect("wing.cg_location", f"{pt}.total_perf.wing_cg_location")
        model.connect("wing.structural_mass", f"{pt}.total_perf.wing_structural_mass")
        model.connect("wing.radius", perf + "radius")
        model.connect("wing.thickness", perf + "thickness")
        model.connect("wing.t_over_c", perf + "t_over_c")
    q = 0.5 * atm.density * cfg.speed ** 2
    f = cfg.other_drag_area
    model.add_subsystem("performance", om.ExecComp(
        [f"CD_total = CD + {f!r} / S", f"L_over_D = CL / (CD + {f!r} / S)",
         f"endurance_factor = CL**1.5 / (CD + {f!r} / S)",
         f"cruise_power = {q * cfg.speed!r} * (S * CD + {f!r})"],
        S={"units": "m**2"}, cruise_power={"units": "W"}))
    model.connect("AS_cruise.CL", "performance.CL")
    model.connect("AS_cruise.CD", "performance.CD")
    model.connect("AS_cruise.coupled.wing.S_ref", "performance.S")

    if driver:
        b = cfg.bounds()
        if cfg.free_planform:
            model.add_design_var("wing.geometry.span", lower=cfg.span_min, upper=cfg.span_max, units="m",
                                 scaler=1 / cfg.span0)
            model.add_design_var("wing.geometry.chord_cp", lower=cfg.chord_scale_min, upper=cfg.chord_scale_max)
        model.add_design_var("wing.twist_cp", lower=cfg.twist_min, upper=cfg.twist_max, units="deg", scaler=0.1,
                             indices=list(range(b["n_twist_free"])))          # root (last) control point fixed
        model.add_design_var("wing.thickness_cp", lower=cfg.thickness_min, upper=cfg.thickness_max, units="m",
                             scaler=1 / cfg.initial_thickness)
        for name in POINTS:
            model.add_design_var(f"alpha_{name}", lower=-10.0, upper=30.0, units="deg", scaler=0.1)
            model.add_constraint(f"AS_{name}.L_equals_W", equals=0.0)
        for name in ("maneuver", "gust"):
            model.add_constraint(f"AS_{name}.wing_perf.failure", upper=0.0)
        model.add_constraint("AS_cruise.wing_perf.thickness_intersects", upper=0.0, scaler=1 / cfg.initial_thickness)
        model.add_constraint("AS_cruise.CL", upper=cfg.cl_max)
        if cfg.objective == "power":
            model.add_objective("performance.cruise_power", scaler=1e-6)
        else:
            model.add_objective("performance.endurance_factor", scaler=-1 / 30.0)
        prob.driver = _logging_slsqp(optimizer="SLSQP", tol=cfg.optimizer_tol,
                                             maxiter=cfg.optimizer_maxiter, disp=False)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        prob.setup(check=False, mode="rev")
    if cache_fem:
        from aselib.aircraft.hale.mdo_fem import cache_fem_factors
        cache_fem_factors(model)
    for name in POINTS:                     # the coupled groups exist only after setup; options are read at solve
        nl = getattr(model, f"AS_{name}").coupled.nonlinear_solver
        nl.options.update({"iprint": -1, "atol": 1e-9, "rtol": 1e-12, "maxiter": 200})
    return WingProblem(cfg, prob, surface)


# --------------------------------------------------------------------------------------------------------------
# analysis results
# --------------------------------------------------------------------------------------------------------------
@dataclass
class PointState:
    """One aerostructural point at its converged state.

    Attributes
    ----------
    name : str
        ``"cruise"``, ``"maneuver"`` or ``"gust"``.
    load_factor : float
        Its load factor.
    alpha_deg : float
        Angle of attack, deg.
    CL : float
        Lift coefficient.
    lift_equals_weight : float
        OpenAeroStruct's L/(n W) - 1.
    failure : float
        KS(sigma / sigma_allow) - 1 (<= 0 when the spar holds).
    vonmises : numpy.ndarray
        Largest von Mises stress of each element's two ends, Pa, tip -> root.
    tip_deflection : float
        Vertical tip deflection, m.
    coupled_residual : float
        Norm of the coupled group's residuals after the solve.
    nlbgs_iterations : int
        Iterations of the coupled (Gauss-Seidel) solver.
    """

    name: str
    load_factor: float
    alpha_deg: float
    CL: float
    lift_equals_weight: float           # OpenAeroStruct's L/(n W) - 1
    failure: float                      # KS(sigma / sigma_allow) - 1
    vonmises: np.ndarray                # max over the element's two ends [Pa], tip -> root
    tip_deflection: float               # vertical [m]
    coupled_residual: float             # norm of the coupled group's residuals after the solve
    nlbgs_iterations: int


@dataclass
class WingState:
    """A design and its analysis: the slide-74 quantities and the distributions of slides 75-76.

    Attributes
    ----------
    design : WingDesign
        The design.
    S_ref : float
        Deformed projected area of the coefficients, m^2.
    S_planform : float
        Planform area, m^2.
    aspect_ratio : float
        Aspect ratio.
    CL : float
        Cruise lift coefficient.
    CD_total : float
        Cruise drag coefficient, the rest of the aircraft included.
    lift_to_drag : float
        Cruise L/D.
    endurance_factor : float
        CL^1.5 / CD.
    power : float
        Power required at cruise, W.
    spar_mass : float
        Spar mass, kg.
    wing_mass : float
        Wing mass, kg.
    total_mass : float
        Aircraft mass, kg.
    n_gust : float
        Pratt gust load factor without the controller.
    sigma_allow : float
        Allowable stress, Pa.
    points : dict of str to PointState
        The three points.
    y_elements : numpy.ndarray
        Element centres, root (0) -> tip, m.
    thickness : numpy.ndarray
        Wall per element, root -> tip, m.
    radius : numpy.ndarray
        Tube radius per element, m.
    y_nodes : numpy.ndarray
        Mesh nodes, root -> tip, m.
    twist : numpy.ndarray
        Twist at the mesh nodes, root -> tip, deg.
    """

    design: WingDesign
    S_ref: float                # deformed projected area used for the coefficients [m^2]
    S_planform: float
    aspect_ratio: float
    CL: float
    CD_total: float
    lift_to_drag: float
    endurance_factor: float
    power: float
    spar_mass: float
    wing_mass: float
    total_mass: float
    n_gust: float               # Pratt, without the controller
    sigma_allow: float
    points: dict
    y_elements: np.ndarray      # element centres, root (0) -> tip [m]
    thickness: np.ndarray       # wall per element, root -> tip [m]
    radius: np.ndarray
    y_nodes: np.ndarray
    twist: np.ndarray           # twist at the mesh nodes, root -> tip [deg]

    def point(self, name: str) -> PointState:
        """One of the three points.

        Parameters
        ----------
        name : str
            ``"cruise"``, ``"maneuver"`` or ``"gust"``.

        Returns
        -------
        PointState
            Its state.
        """
        return self.points[name]


def _coupled_residual(prob, pt: str) -> tuple[float, int]:
    group = getattr(prob.model, pt).coupled
    group.run_apply_nonlinear()
    return float(group._residuals.get_norm()), int(group.nonlinear_solver._iter_count)


def collect_state(wp: WingProblem) -> WingState:
    """Read every quantity of interest from a converged problem.

    Parameters
    ----------
    wp : WingProblem
        A problem whose points are converged (and trimmed).

    Returns
    -------
    WingState
        The design's quantities.
    """
    p, cfg = wp.prob, wp.cfg
    design = wp.design()
    points = {}
    for name in POINTS:
        pt = f"AS_{name}"
        vm = p.get_val(f"{pt}.wing_perf.vonmises", units="Pa")
        disp = p.get_val(f"{pt}.coupled.wing.disp", units="m")
        res, its = _coupled_residual(p, pt)
        points[name] = PointState(
            name=name, load_factor=float(p.get_val(f"{pt}.load_factor")[0]),
            alpha_deg=float(p.get_val(f"alpha_{name}", units="deg")[0]), CL=float(p.get_val(f"{pt}.CL")[0]),
            lift_equals_weight=float(p.get_val(f"{pt}.L_equals_W")[0]),
            failure=float(p.get_val(f"{pt}.wing_perf.failure")[0]), vonmises=vm.max(axis=1),
            tip_deflection=float(disp[0, 2]), coupled_residual=res, nlbgs_iterations=its)
    nodes = p.get_val("wing.nodes", units="m")
    y_nodes = -nodes[:, 1]                                                    # left half: y from -b/2 to 0
    y_el = 0.5 * (y_nodes[:-1] + y_nodes[1:])
    twist = p.get_val("wing.geometry.twist", units="deg")
    S_ref = float(p.get_val("AS_cruise.coupled.wing.S_ref", units="m**2")[0])
    return WingState(
        design=design, S_ref=S_ref, S_planform=float(p.get_val("planform.S", units="m**2")[0]),
        aspect_ratio=design.span ** 2 / float(p.get_val("planform.S", units="m**2")[0]),
        CL=float(p.get_val("AS_cruise.CL")[0]), CD_total=float(p.get_val("performance.CD_total")[0]),
        lift_to_drag=float(p.get_val("performance.L_over_D")[0]),
        endurance_factor=float(p.get_val("performance.endurance_factor")[0]),
        power=float(p.get_val("performance.cruise_power", units="W")[0]),
        spar_mass=float(p.get_val("wing.structural_mass", units="kg")[0]),
        wing_mass=float(p.get_val("masses.wing_mass", units="kg")[0]),
        total_mass=float(p.get_val("masses.total_mass", units="kg")[0]),
        n_gust=float(p.get_val("gust_load.n_gust")[0]), sigma_allow=cfg.sigma_ult / cfg.safety_factor,
        points=points, y_elements=y_el[::-1], thickness=p.get_val("wing.thickness", units="m").ravel()[::-1].copy(),
        radius=p.get_val("wing.radius", units="m").ravel()[::-1].copy(), y_nodes=y_nodes[::-1].copy(),
        twist=np.asarray(twist).ravel()[::-1].copy())


def _run_model(wp: WingProblem) -> None:
    from openmdao.core.analysis_error import AnalysisError

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            wp.prob.run_model()
    except (AnalysisError, ValueError, np.linalg.LinAlgError) as exc:
        raise MDOError(f"the aerostructural solve (block Gauss-Seidel) failed: {str(exc)[:300]}. The design is too "
                       "flexible (static divergence) or the load too high") from None
    for name in POINTS:
        if not np.all(np.isfinite(wp.prob.get_val(f"AS_{name}.coupled.wing.disp"))):
            raise MDOError(f"the aerostructural solve of the {name} point gave non-finite displacements "
                           "(static divergence)")


def trim_alphas(wp: WingProblem, tol: float = 1e-10, max_iter: int = 30) -> np.ndarray:
    """Set each point's angle of attack so that lift = n W (secant iteration on OpenAeroStruct's L_equals_W).

    The points share the design but not their angles of attack or states, so their secant iterations are
    independent: all points take their secant step together and one model run evaluates them all (a point that has
    converged keeps its angle). Each point's sequence of angles is the one it would follow alone.

    Parameters
    ----------
    wp : WingProblem
        The problem.
    tol : float, optional
        Tolerance on |L/(n W) - 1|. Default 1e-10.
    max_iter : int, optional
        Secant iterations per point. Default 30.

    Returns
    -------
    numpy.ndarray
        The trimmed angles of attack, deg, in the order of the points.

    Raises
    ------
    MDOError
        If a point's trim does not converge.
    """
    p = wp.prob

    def residuals():
        return np.array([float(p.get_val(f"AS_{name}.L_equals_W")[0]) for name in POINTS])

    a0 = np.array([float(p.get_val(f"alpha_{name}", units="deg")[0]) for name in POINTS])
    _run_model(wp)
    r0 = residuals()
    a1 = a0 + 1.0
    done = np.zeros(len(POINTS), dtype=bool)
    r1 = r0
    for _ in range(max_iter):
        for name, a in zip(POINTS, a1):
            p.set_val(f"alpha_{name}", a, units="deg")
        _run_model(wp)
        r1 = residuals()
        done |= np.abs(r1) < tol
        if done.all():
            break
        step = ~done
        a_next = a1 - r1 * (a1 - a0) / np.where(step, r1 - r0, 1.0)
        a0, r0 = np.where(step, a1, a0), np.where(step, r1, r0)
        a1 = np.where(step, a_next, a1)
    else:
        name = POINTS[int(np.argmin(done))]
        raise MDOError(f"trim of the {name} point did not converge (L/W - 1 = {r1[POINTS.index(name)]:.2e})")
    return a1


# settings only the optimiser reads (objective, which variables are free, bounds, SLSQP's options): two settings
# that differ only in these build the same aerostructural model
_DRIVER_ONLY = ("objective", "free_planform", "span_min", "span_max", "chord_scale_min", "chord_scale_max",
                "twist_min", "twist_max", "thickness_min", "thickness_max", "optimizer_tol", "optimizer_maxiter")


class StartTrims:
    """Trimmed designs memoised by the aerostructural model's settings, the design and the starting angles.

    Notebook 05 trims the same wing under the same model more than once: the slide-65 wing is analysed, then it
    starts the OFF optimisation and the fixed-planform OFF optimisation (settings differing only in what the
    optimiser reads, :data:`_DRIVER_ONLY`), and at r = 0.31 it starts both the controller loop's first optimisation
    and the fixed-planform ON one. The trim (:func:`trim_alphas`, about five coupled solves of the three points) is
    done once per distinct (model settings, design, starting angles); a repeat restores the converged model
    (OpenMDAO's output, input and residual vectors) and returns a copy of the state, so what follows (the
    optimiser's iterations from that point) is what a fresh trim would have given, bit for bit.

    Attributes
    ----------
    trims : int
        Trims computed (distinct keys).
    hits : int
        Trims restored from the memo.
    """

    def __init__(self):
        self._memo: dict = {}
        self.trims = 0
        self.hits = 0

    @staticmethod
    def key(wp: WingProblem) -> tuple:
        """The memo key of a problem set to its design and starting angles.

        Parameters
        ----------
        wp : WingProblem
            The problem (after :meth:`WingProblem.set_design`).

        Returns
        -------
        tuple
            The model's settings (the manoeuvre reduction as applied), the design variables and the angles.
        """
        cfg = wp.cfg
        fields = {f: getattr(cfg, f) for f in cfg.__dataclass_fields__ if f not in _DRIVER_ONLY}
        fields["maneuver_alleviation_reduction"] = cfg.maneuver_reduction
        d = wp.design()
        alphas = [float(wp.prob.get_val(f"alpha_{name}", units="deg")[0]) for name in POINTS]
        return (tuple(sorted(fields.items())), float(d.span), float(d.chord_scale), tuple(np.ravel(d.twist_cp)),
                tuple(np.ravel(d.thickness_cp)), tuple(alphas))

    def trim(self, wp: WingProblem) -> WingState:
        """Trim the problem (:func:`trim_alphas`) and return its state (:func:`collect_state`), or restore both.

        Parameters
        ----------
        wp : WingProblem
            The problem, set to its design and starting angles.

        Returns
        -------
        WingState
            The trimmed state (a copy when restored).
        """
        import copy

        model = wp.prob.model

        def vectors():                  # they exist after OpenMDAO's final set-up (a model run does it)
            return tuple(model._vectors[kind]["nonlinear"] for kind in ("output", "input", "residual"))

        key = self.key(wp)
        if key in self._memo:
            saved, state = self._memo[key]
            wp.prob.final_setup()
            for vec, values in zip(vectors(), saved):
                vec.set_val(values)
            self.hits += 1
            return copy.deepcopy(state)
        trim_alphas(wp)
        state = collect_state(wp)
        self._memo[key] = (tuple(vec.asarray(copy=True) for vec in vectors()), copy.deepcopy(state))
        self.trims += 1
        return state


def analyse(cfg: MDOConfig, design: WingDesign | None = None, *, trims: StartTrims | None = None) -> WingState:
    """Trimmed aerostructural analysis of one design at the three points (the MDA of slide 73).

    Parameters
    ----------
    cfg : MDOConfig
        The settings.
    design : WingDesign, optional
        The design; default the baseline.
    trims : StartTrims, optional
        A memo of trims to look in and add to. Default None (trim).

    Returns
    -------
    WingState
        The analysis.
    """
    wp = build_problem(cfg, driver=False)
    wp.set_design(design or baseline_design(cfg))
    if trims is not None:
        return trims.trim(wp)
    trim_alphas(wp)
    return collect_state(wp)


# --------------------------------------------------------------------------------------------------------------
# optimisation
# --------------------------------------------------------------------------------------------------------------
@dataclass
class OptimizationResult:
    """An SLSQP optimum with its history and first-order optimality check.

    Attributes
    ----------
    state : WingState
        The optimum.
    start : WingState
        The starting design's analysis.
    history : dict
        Arrays per evaluation: objective, power, endurance factor, largest constraint violation, ...
    kkt_residual : float
        |grad f + J_active' lambda| / |grad f| at the optimum (scaled).
    multipliers : dict
        Least-squares Lagrange multipliers of the active constraints.
    max_violation : float
        Largest scaled constraint violation at the optimum.
    active : list of str
        The active constraints and bounds.
    iterations : int
        SLSQP iterations (-1 when not reported).
    n_evaluations : int
        Number of model evaluations.
    success : bool
        Whether SLSQP reported success.
    message : str
        SLSQP's message.
    reduction : float
        The load-alleviation reduction of the settings.
    extra : dict
        Further details.
    """

    state: WingState
    start: WingState
    history: dict                        # iteration arrays: objective, power, EF, max constraint violation, ...
    kkt_residual: float                  # |grad f + J_active^T lambda| / |grad f| at the optimum (scaled)
    multipliers: dict                    # least-squares Lagrange multipliers of the active constraints
    max_violation: float                 # largest scaled constraint violation at the optimum
    active: list
    iterations: int
    n_evaluations: int
    success: bool
    message: str
    reduction: float
    extra: dict = field(default_factory=dict)


def _scaled_bound(meta: dict, key: str):
    """A bound of a design variable or constraint in the driver's scaled units; None when absent or infinite."""
    value = meta.get(key)
    if value is None or np.all(np.abs(np.asarray(value, float)) >= 1e29):
        return None
    return (np.asarray(value, float) + (meta.get("total_adder") or 0.0)) * (meta.get("total_scaler") or 1.0)


def _violation(meta: dict, value) -> np.ndarray:
    """Scaled violation of one constraint (0 when satisfied)."""
    value = np.atleast_1d(np.asarray(value, float))
    equals, upper, lower = (_scaled_bound(meta, k) for k in ("equals", "upper", "lower"))
    if equals is not None:
        return np.abs(value - equals)
    v = np.zeros_like(value)
    if upper is not None:
        v = np.maximum(v, value - upper)
    if lower is not None:
        v = np.maximum(v, lower - value)
    return v


def _kkt(prob, active_tol: float = 1e-5):
    """Least-squares Lagrange multipliers and the stationarity residual, in the driver's scaled variables.

    Active set: equality constraints, inequalities within `active_tol` of their bound, and design variables at a
    bound (a unit column). Returns (|grad f + A lambda| / |grad f|, multipliers by name, active names).
    """
    driver = prob.driver
    # public API: compute_totals' default 'of'/'wrt' are the driver's objective, constraints and design variables
    totals = prob.compute_totals(driver_scaling=True, return_format="array")
    cons = driver.get_constraint_values(driver_scaling=True)
    dvs = driver.get_design_var_values(driver_scaling=True)
    n_dv = sum(np.size(v) for v in dvs.values())
    grad_f, jac = totals[0], totals[1:]
    columns, names = [], []
    row = 0
    for name, meta in prob.model.get_constraints().items():
        vals = np.atleast_1d(cons[name])
        equals, upper, lower = (_scaled_bound(meta, k) for k in ("equals", "upper", "lower"))
        for k, val in enumerate(vals):
            grad = jac[row + k]
            if equals is not None:
                columns.append(grad)
                names.append(f"{name}[{k}]")
            elif upper is not None and abs(val - np.ravel(upper)[min(k, np.size(upper) - 1)]) < active_tol:
                columns.append(grad)
                names.append(f"{name}[{k}] (upper)")
            elif lower is not None and abs(val - np.ravel(lower)[min(k, np.size(lower) - 1)]) < active_tol:
                columns.append(-grad)
                names.append(f"{name}[{k}] (lower)")
        row += vals.size
    col = 0
    for name, meta in prob.model.get_design_vars().items():
        lo, hi = _scaled_bound(meta, "lower"), _scaled_bound(meta, "upper")
        for k, v in enumerate(np.atleast_1d(dvs[name])):
            unit = np.zeros(n_dv)
            unit[col + k] = 1.0
            if hi is not None and abs(v - np.ravel(hi)[min(k, np.size(hi) - 1)]) < active_tol:
                columns.append(unit)
                names.append(f"{name}[{k}] (upper bound)")
            elif lo is not None and abs(v - np.ravel(lo)[min(k, np.size(lo) - 1)]) < active_tol:
                columns.append(-unit)
                names.append(f"{name}[{k}] (lower bound)")
        col += np.size(dvs[name])
    if columns:
        A = np.column_stack(columns)
        lam, *_ = np.linalg.lstsq(A, -grad_f, rcond=None)
        resid = grad_f + A @ lam
    else:
        lam, resid = np.zeros(0), grad_f
    return float(np.linalg.norm(resid) / max(np.linalg.norm(grad_f), 1e-300)), dict(zip(names, lam)), names


def optimise(cfg: MDOConfig, start: WingDesign | None = None, *, feasibility_tol: float = 1e-5,
             trims: StartTrims | None = None) -> OptimizationResult:
    """SLSQP optimum of the wing (slide 66), from `start` (default: the baseline wing).

    Raises MDOError for a start outside the bounds or whose analysis fails, and MDOInfeasibleError when the
    optimiser ends at a design that violates a constraint by more than `feasibility_tol` (scaled).

    Parameters
    ----------
    cfg : MDOConfig
        The settings.
    start : WingDesign, optional
        The starting design; default the baseline.
    feasibility_tol : float, optional
        Largest scaled constraint violation accepted. Default 1e-5.
    trims : StartTrims, optional
        A memo of trimmed starts to look in and add to (the same optimum as without). Default None (trim).

    Returns
    -------
    OptimizationResult
        The optimum, its history and optimality check.

    Raises
    ------
    MDOError
        For a start outside the bounds or an analysis that fails during the optimisation.
    MDOInfeasibleError
        For an end point that violates a constraint by more than `feasibility_tol`.
    """
    om = _om()
    start = start or baseline_design(cfg)
    check_design(cfg, start)
    from openmdao.core.analysis_error import AnalysisError

    wp = build_problem(cfg, driver=True)
    wp.set_design(start)
    if trims is not None:
        start_state = trims.trim(wp)
    else:
        trim_alphas(wp)
        start_state = collect_state(wp)
    log = wp.prob.driver.log
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            failed = wp.prob.run_driver()
    except (AnalysisError, ValueError, np.linalg.LinAlgError) as exc:
        raise MDOError(f"an aerostructural solve failed during the optimisation: {str(exc)[:300]}") from None
    history = _history_arrays(cfg, list(log))
    success = bool(failed.success)
    scipy_result = getattr(wp.prob.driver, "_scipy_optimize_result", None)   # documented attribute of the driver
    message = str(scipy_result.message) if scipy_result is not None else ""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        wp.prob.run_model()
    state = collect_state(wp)
    cons = wp.prob.driver.get_constraint_values(driver_scaling=True)
    viol = {k: _violation(m, cons[k]) for k, m in wp.prob.model.get_constraints().items()}
    worst_name = max(viol, key=lambda k: float(np.max(viol[k])))
    worst = float(np.max(viol[worst_name]))
    kkt, lam, active = _kkt(wp.prob)
    if worst > feasibility_tol:
        raise MDOInfeasibleError(
            f"SLSQP stopped at an infeasible design: constraint {worst_name!r} is violated by {worst:.3g} (scaled); "
            f"optimiser message: {message or 'none'}. Start from a feasible design or relax the bounds")
    return OptimizationResult(state=state, start=start_state, history=history, kkt_residual=kkt, multipliers=lam,
                              max_violation=worst, active=active, iterations=int(getattr(scipy_result, "nit", -1)),
                              n_evaluations=len(history["objective"]), success=success, message=message,
                              reduction=cfg.load_alleviation_reduction)


def _history_arrays(cfg: MDOConfig, log: list) -> dict:
    """Every model evaluation of the optimiser (line searches included): objective and largest violation."""
    hist = {k: np.array([float(np.max(entry[k])) for entry in log]) for k in _HISTORY_SOURCES}
    hist["objective"] = (hist["power"] * 1e-6 if cfg.objective == "power" else -hist["endurance_factor"] / 30.0)
    viol = np.vstack([np.abs(hist["lw_cruise"]), np.abs(hist["lw_maneuver"]), np.abs(hist["lw_gust"]),
                      np.maximum(hist["failure_maneuver"], 0), np.maximum(hist["failure_gust"], 0),
                      np.maximum(hist["intersects"] / cfg.initial_thickness, 0),
                      np.maximum(hist["CL"] - cfg.cl_max, 0)])
    hist["max_violation"] = viol.max(axis=0)
    return hist


# --------------------------------------------------------------------------------------------------------------
# hand checks of the OpenAeroStruct model
# --------------------------------------------------------------------------------------------------------------
def wing_lift_slope(cfg: MDOConfig, design: WingDesign | None = None, *, rigid: bool = True,
                    d_alpha_deg: float = 1.0) -> float:
    """dC_L/d alpha [1/rad] of the wing at the cruise point (OpenAeroStruct, coupled solve).

    `rigid=True` multiplies E and G by 1e6 (the vortex-lattice wing alone); `rigid=False` gives the elastic slope
    (the spar at 45 % chord lies behind the aerodynamic centre: lift twists the unswept wing nose-up and raises it).

    Parameters
    ----------
    cfg : MDOConfig
        The settings.
    design : WingDesign, optional
        The design; default the baseline.
    rigid : bool, optional
        Stiffen the spar by 1e6 (default True).
    d_alpha_deg : float, optional
        Angle-of-attack step of the difference, deg. Default 1.

    Returns
    -------
    float
        The lift slope, 1/rad.
    """
    from dataclasses import replace

    c = replace(cfg, E=cfg.E * 1e6, G=cfg.G * 1e6) if rigid else cfg
    wp = build_problem(c, driver=False)
    wp.set_design(design or baseline_design(c))
    cl = []
    for a in (4.0, 4.0 + d_alpha_deg):
        wp.prob.set_val("alpha_cruise", a, units="deg")
        _run_model(wp)
        cl.append(float(wp.prob.get_val("AS_cruise.CL")[0]))
    return (cl[1] - cl[0]) / np.radians(d_alpha_deg)


@dataclass
class SparCheck:
    """Tip deflection and rotation of OpenAeroStruct's tube spar under a tip load, with Euler-Bernoulli theory.

    Attributes
    ----------
    tip_load : float
        Tip load P, N.
    length : float
        Semispan L, m.
    EI : float
        Bending stiffness, N m^2.
    deflection_oas : float
        Tip deflection by OpenAeroStruct, m.
    deflection_theory : float
        P L^3 / (3 E I), m.
    rotation_oas : float
        Tip rotation by OpenAeroStruct, rad.
    rotation_theory : float
        P L^2 / (2 E I), rad.
    """

    tip_load: float
    length: float
    EI: float
    deflection_oas: float
    deflection_theory: float
    rotation_oas: float
    rotation_theory: float


def spar_tip_deflection(cfg: MDOConfig, tip_load: float = 1.0e4, wall: float = 0.02) -> SparCheck:
    """A uniform tube (rectangular baseline planform, constant wall) clamped at the root, loaded at the tip.

    Beam theory: w = P L^3 / (3 E I), theta = P L^2 / (2 E I), I = pi/4 (r_o^4 - r_i^4) (cubic elements: exact).

    Parameters
    ----------
    cfg : MDOConfig
        The settings.
    tip_load : float, optional
        Tip load, N. Default 1e4.
    wall : float, optional
        Tube wall, m. Default 0.02.

    Returns
    -------
    SparCheck
        Both deflections and rotations.
    """
    om = _om()
    from openaerostruct.structures.struct_groups import SpatialBeamAlone

    s = _surface(cfg)
    s.pop("taper")
    s.update(struct_weight_relief=False, thickness_cp=np.full(2, wall))
    ny = s["mesh"].shape[1]
    prob = om.Problem(reports=False)
    ivc = om.IndepVarComp()
    loads = np.zeros((ny, 6))
    loads[0, 2] = tip_load                           # node 0 is the tip of the left half wing
    ivc.add_output("loads", loads, units="N")
    prob.model.add_subsystem("ivc", ivc, promotes=["*"])
    prob.model.add_subsystem("wing", SpatialBeamAlone(surface=s))
    prob.model.connect("loads", "wing.loads")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        prob.setup(check=False)
        prob.run_model()
    disp = prob.get_val("wing.disp")
    nodes = prob.get_val("wing.nodes", units="m")
    ro = float(prob.get_val("wing.radius", units="m")[0])
    ri = ro - wall
    EI = cfg.E * np.pi / 4 * (ro ** 4 - ri ** 4)
    L = float(nodes[-1, 1] - nodes[0, 1])
    return SparCheck(tip_load, L, EI, float(disp[0, 2]), tip_load * L ** 3 / (3 * EI), float(abs(disp[0, 3])),
                     tip_load * L ** 2 / (2 * EI))


# --------------------------------------------------------------------------------------------------------------
# independent optimisations as sweep cases
# --------------------------------------------------------------------------------------------------------------
def optimise_case(case: tuple, trims: StartTrims | None = None) -> OptimizationResult:
    """One optimisation of a sweep: `case` = (settings, start), settings the keyword overrides of
    :meth:`MDOConfig.from_file`, start a WingDesign or None (the baseline wing).

    A module-level function of the case alone, so that independent optimisations can go through
    aselib.pipeline.sweep.map_cases (each in its own process) with the same result as in this process.

    Parameters
    ----------
    case : tuple of (dict, WingDesign or None)
        The settings and the starting design.
    trims : StartTrims, optional
        A memo of trimmed starts (:func:`optimise`). Default None.

    Returns
    -------
    OptimizationResult
        The optimum (:func:`optimise`).
    """
    settings, start = case
    return optimise(MDOConfig.from_file(**settings), start, trims=trims)


# --------------------------------------------------------------------------------------------------------------
# the optimum's aerostructural solution with geometric nonlinearity (co-rotational beam, slides 69-72)
# --------------------------------------------------------------------------------------------------------------
@dataclass
class CorotationalCheck:
    """The converged loads of one aerostructural point applied to the wing's spar as a planar co-rotational beam.

    Attributes
    ----------
    point : str
        The aerostructural point (cruise, maneuver, gust).
    y : numpy.ndarray
        Beam nodes, root (0) to tip, m.
    force : numpy.ndarray
        Vertical nodal force of OpenAeroStruct's converged solution (aerodynamic loads plus structural weight), N.
    deflection_oas, deflection_linear, deflection_nonlinear : numpy.ndarray
        Vertical displacement of the nodes, m: OpenAeroStruct's (linear 6-DOF beam with torsion), the planar beam
        linearised (first Newton step from the undeformed state), and the co-rotational solution (dead loads).
    inboard_shift : numpy.ndarray
        Inboard displacement of the nodes in the co-rotational solution, m (zero in a linear beam).
    stress_linear, stress_nonlinear : numpy.ndarray
        Bending stress of each element at the outer fibre, E r (theta_2 - theta_1) / L, Pa (OpenAeroStruct's
        measure, without its axial and torsional terms), linear and co-rotational.
    newton_iterations : int
        Largest number of Newton iterations of a load step.
    """

    point: str
    y: np.ndarray
    force: np.ndarray
    deflection_oas: np.ndarray
    deflection_linear: np.ndarray
    deflection_nonlinear: np.ndarray
    inboard_shift: np.ndarray
    stress_linear: np.ndarray
    stress_nonlinear: np.ndarray
    newton_iterations: int

    @property
    def tip_change(self) -> float:
        """(nonlinear - linear) / linear tip deflection."""
        return float(self.deflection_nonlinear[-1] / self.deflection_linear[-1] - 1)

    @property
    def peak_stress_change(self) -> float:
        """(nonlinear - linear) / linear of the largest bending stress along the span."""
        return float(np.max(np.abs(self.stress_nonlinear)) / np.max(np.abs(self.stress_linear)) - 1)


def corotational_check(cfg: MDOConfig, design: WingDesign, point: str = "maneuver", *,
                       n_steps: int = 10) -> CorotationalCheck:
    """Re-solve the spar of a trimmed design with the co-rotational beam, under the converged loads of `point`.

    OpenAeroStruct's beam is linear; the optima deflect about a third of the semispan at the limit manoeuvre. The
    vertical nodal forces and the bending moments about the chordwise axis of the trimmed, converged point
    (aerodynamic loads transferred to the spar plus the structural weight) are applied as dead loads to a planar co-rotational cantilever with the same nodes and
    tube sections (EI, EA per element; aselib.structures.corotational_beam, slides 69-72), solved by Newton in
    load steps. The linearised solution of the same beam must match OpenAeroStruct's deflection (same loads, same
    sections; torsion is left out); the co-rotational one shows the
    effect of geometric nonlinearity alone, with the loads held (no aerodynamic redistribution on the deformed
    wing, dead directions: the lift does not tilt with the wing).

    Parameters
    ----------
    cfg : MDOConfig
        The optimisation's settings (load factors, material).
    design : WingDesign
        The design, e.g. an optimum's ``state.design``.
    point : str, optional
        "cruise", "maneuver" or "gust". Default "maneuver".
    n_steps : int, optional
        Load steps of the Newton solution. Default 10.

    Returns
    -------
    CorotationalCheck
        Deflections and stresses, linear and nonlinear.

    Raises
    ------
    MDOError
        For an unknown point or a failed aerostructural solve.
    """
    from aselib.structures import corotational_beam as cb

    if point not in POINTS:
        raise MDOError(f"point must be one of {POINTS}, got {point!r}")
    wp = build_problem(cfg, driver=False)
    wp.set_design(design)
    trim_alphas(wp)
    p = wp.prob
    pt = f"AS_{point}"
    loads = p.get_val(f"{pt}.coupled.wing.struct_states.total_loads.total_loads", units="N")[::-1]   # root -> tip
    disp = p.get_val(f"{pt}.coupled.wing.disp", units="m")[::-1]
    y = -p.get_val("wing.nodes", units="m")[::-1, 1]
    radius = p.get_val("wing.radius", units="m").ravel()[::-1]
    wall = p.get_val("wing.thickness", units="m").ravel()[::-1]
    inertia = np.pi / 4 * (radius ** 4 - (radius - wall) ** 4)
    area = np.pi * (radius ** 2 - (radius - wall) ** 2)
    beam = cb.CorotationalBeam(np.column_stack([y - y[0], np.zeros_like(y)]), cfg.E * area, cfg.E * inertia)
    force = loads[:, 2].copy()
    f = np.zeros(beam.n_dof)
    f[1::3] = force
    f[2::3] = -loads[:, 3]          # moment about the chordwise axis x: the planar rotation (s, z) is about -x
    fixed = [0, 1, 2]
    free = np.setdiff1d(np.arange(beam.n_dof), fixed)
    _, K0 = cb.assemble(beam, np.zeros(beam.n_dof))
    u_lin = np.zeros(beam.n_dof)
    u_lin[free] = np.linalg.solve(K0[np.ix_(free, free)], f[free])
    sol = cb.solve_static(beam, f, fixed, n_steps=n_steps)
    u = sol.final

    def element_stress(v):
        # OpenAeroStruct's measure: E r times the element's mean curvature (theta_2 - theta_1) / L (exact for
        # the cubic element; in the co-rotational element the local rotations differ by the same amount)
        return cfg.E * radius * np.diff(v[2::3]) / beam.L0

    return CorotationalCheck(point=point, y=y - y[0], force=force, deflection_oas=disp[:, 2].copy(),
                             deflection_linear=u_lin[1::3].copy(), deflection_nonlinear=u[1::3].copy(),
                             inboard_shift=-u[0::3].copy(), stress_linear=element_stress(u_lin),
                             stress_nonlinear=element_stress(u), newton_iterations=int(sol.iterations.max()))
