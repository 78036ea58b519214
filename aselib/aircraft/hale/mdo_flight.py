"""Flight dynamics of an optimised wing (notebook 05, slide 76): the flexible HALE aircraft of notebook 02 rebuilt
with the span, area, spar wall and twist of an OpenAeroStruct optimum, flown by notebook 04's controllers.

The optimisation (aselib.aircraft.hale.mdo) sizes the wing statically; slide 76 shows time histories (load factor, altitude) and
stress envelopes of the OFF and ON designs in a manoeuvre and a gust. They need a dynamic model of each optimum:

* :func:`design_aircraft`: aselib.aircraft.hale.structure.make_hale_aircraft with the optimum's span, planform area, wing
  mass (the rest of the aircraft is the optimisation's fixed mass), its spar wall (linear between OpenAeroStruct's
  element centres) and twist (linear between its mesh nodes), and the spar tube radius of the optimisation
  (OpenAeroStruct's tube fills the section depth, r = (t/c) c / 2, where notebook 02's tube is 13.97 % deep);
* :func:`design_controllers`: for one design, notebook 04's "H2" tracking controller (no stress weight: load
  alleviation OFF; the exact LQR optimum of the tracking channel) and its nominal mixed H2/Hg controller
  (tracking plus the Hg norm of the root stress: load alleviation ON), both by state feedback at one speed.

* :func:`fly_design`: both, then the manoeuvre and gust responses (aselib.aircraft.hale.norm_design.simulate_cases, as in
  notebook 04) with the two laws and with the controls held at trim, and the closed-loop poles.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from aselib.aircraft.hale import norm_design as hd
from aselib.control import norm_lmi
from aselib.control.generalized_plant import GeneralizedPlant, unscale_gain
from aselib.aircraft.hale.data import HaleData, load_aircraft_data
from aselib.aircraft.hale.model import build_hale_model
from aselib.aircraft.hale.structure import HaleAircraft, make_hale_aircraft
from aselib.aircraft.hale.mdo import MDOConfig, WingState
from aselib.control.norm_checks import h2_state_feedback_riccati, riccati_coordinates

LOAD_ALLEVIATION_OFF = "OFF: H2 (tracking)"
LOAD_ALLEVIATION_ON = "ON: H2/Hg (tracking + stress)"
CONTROLS_FIXED = "controls fixed"


def design_aircraft(state: WingState, cfg: MDOConfig, n_modes: int = 6,
                    data: HaleData | None = None) -> HaleAircraft:
    """The notebook-02 aircraft with the wing of `state` (an analysed or optimised design of aselib.aircraft.hale.mdo).

    Parameters
    ----------
    state : aselib.aircraft.hale.mdo.WingState
        The design: span (m), planform area (m^2), wing mass (kg), spar wall per element (m), twist per mesh node
        (deg) and the mesh nodes (m), root to tip.
    cfg : aselib.aircraft.hale.mdo.MDOConfig
        The optimisation's set-up (fixed mass, kg; thickness-to-chord ratio).
    n_modes : int, optional
        Number of wing modes kept. Default 6.
    data : HaleData, optional
        The aircraft data the wing replaces (default: :func:`aselib.aircraft.hale.data.load_aircraft_data`).

    Returns
    -------
    HaleAircraft
        The aircraft with the design's wing, the spar tube filling the section depth.

    Raises
    ------
    ValueError
        When the state's mesh nodes (from the root), wall thickness per element and twist per node do not match.
    """
    data = load_aircraft_data() if data is None else data
    half = state.design.span / 2
    edges = np.asarray(state.y_nodes, dtype=float) / half           # root (0) -> tip (1)
    wall = np.asarray(state.thickness, dtype=float)                   # per element, root -> tip
    twist = np.radians(np.asarray(state.twist, dtype=float))          # at the nodes, root -> tip
    if edges.shape != (wall.size + 1,) or twist.shape != edges.shape or abs(edges[0]) > 1e-9:
        raise ValueError("state: y_nodes (root to tip), thickness per element and twist per node do not match")

    centres = 0.5 * (edges[:-1] + edges[1:])

    def spar_wall(eta):
        # OpenAeroStruct's walls are its thickness B-spline sampled at its element centres: between the centres the
        # wall is interpolated linearly (constant outside them), so that notebook 02's finer elements see a smooth
        # wall and no steps at OpenAeroStruct's element boundaries (which would put a stress jump there)
        return np.interp(eta, centres, wall)

    def wing_twist(eta):
        return np.interp(eta, edges, twist)

    changes = {"geometry.wing_span": state.design.span, "geometry.wing_area": state.S_planform,
               "mass.design_mass": cfg.fixed_mass + state.wing_mass,
               "airfoil.spar_thickness_to_chord": cfg.t_over_c, "sizing.spar_radius_fraction": 1.0}
    return make_hale_aircraft(data.replace(**changes), n_modes=n_modes, spar_wall=spar_wall, wing_twist=wing_twist)


@dataclass
class DesignControllers:
    """The two state-feedback controllers of one design at one speed, on the physical states of `plant`.

    Attributes
    ----------
    plant : GeneralizedPlant
        The weighted design plant (notebook 04's) on its physical states.
    gains : dict of str to numpy.ndarray
        Law name (:data:`LOAD_ALLEVIATION_OFF`, :data:`LOAD_ALLEVIATION_ON`) -> gain K, u = K x.
    levels : dict of str to float
        Law name -> the design's objective: the H2 norm of the tracking channel (OFF), or the mixed objective
        rho_t alpha_H2 + rho_s alpha_Hg (ON).
    """

    plant: GeneralizedPlant
    gains: dict                  # name -> K (u = K x)
    levels: dict                 # name -> the design's objective (H2 norm, or the mixed objective)


def design_controllers(synthesis_model, weights: hd.HaleDesignWeights, solver: str = "CLARABEL") -> DesignControllers:
    """OFF: the H2 optimum of the tracking channel (Riccati, exact); ON: the mixed objective rho_t alpha_H2(tracking)
    + rho_s alpha_Hg(stress) of notebook 04 (aselib.control.norm_lmi, in the Riccati coordinates of the tracking channel,
    where the LMIs are well conditioned), on the weighted plant of `synthesis_model` (a HaleModel).

    Parameters
    ----------
    synthesis_model : aselib.aircraft.hale.model.HaleModel
        The linear synthesis model at the design speed.
    weights : aselib.aircraft.hale.norm_design.HaleDesignWeights
        Notebook 04's weights (rho_t, rho_s and the channel weights).
    solver : str, optional
        cvxpy solver of the mixed LMIs. Default ``"CLARABEL"``.

    Returns
    -------
    DesignControllers
        The weighted plant and the OFF and ON gains with their objective values.
    """
    plant = hd.hale_design_plant(synthesis_model, weights)
    h2 = h2_state_feedback_riccati(plant, "tracking")
    T = riccati_coordinates(plant, "tracking")
    mixed = norm_lmi.synthesize(plant.transform_states(T), hd.mixed_specs(weights), solver=solver,
                                accept_inaccurate=True)
    return DesignControllers(plant, {LOAD_ALLEVIATION_OFF: h2.K, LOAD_ALLEVIATION_ON: unscale_gain(mixed.K, T)},
                             {LOAD_ALLEVIATION_OFF: h2.level, LOAD_ALLEVIATION_ON: mixed.objective})


@dataclass
class DesignFlight:
    """The responses of one design: {(kind, V, law): response} for the two laws and CONTROLS_FIXED.

    Attributes
    ----------
    aircraft : HaleAircraft
        The simulation model's aircraft.
    span : aselib.aircraft.hale.norm_design.SpanwiseStress
        Spanwise bending stress per unit modal coordinate of that aircraft.
    responses : dict
        (kind, V, law) -> response of :func:`aselib.aircraft.hale.norm_design.simulate_cases` (with
        "max_stress"), for the OFF and ON laws and :data:`CONTROLS_FIXED`.
    poles : dict of str to numpy.ndarray
        Law (OFF, ON) -> closed-loop poles on the simulation model at the design speed, 1/s.
    """

    aircraft: HaleAircraft          # the simulation model's aircraft
    span: hd.SpanwiseStress
    responses: dict
    poles: dict                     # law -> closed-loop poles on the simulation model


def fly_design(state: WingState, cfg: MDOConfig, weights: hd.HaleDesignWeights, *, n_synthesis_modes: int,
               n_simulation_modes: int, speed: float, altitude: float, cases, altitude_command: float,
               gust_amplitude: float, gust_length: float, gust_start: float,
               stress_weight_factor: float = 1.0) -> DesignFlight:
    """Build the design's aircraft (synthesis and simulation models, as notebook 04), design the OFF and ON laws
    at `speed` with rho_s = stress_weight_factor x weights.rho_stress, and simulate `cases`
    (aselib.aircraft.hale.norm_design.simulate_cases) with both laws and with the controls held at trim.

    Parameters
    ----------
    state : aselib.aircraft.hale.mdo.WingState
        The wing design.
    cfg : aselib.aircraft.hale.mdo.MDOConfig
        The optimisation's set-up.
    weights : aselib.aircraft.hale.norm_design.HaleDesignWeights
        Notebook 04's weights.
    n_synthesis_modes : int
        Wing modes of the synthesis model (quasi-steady aerodynamics, no gust delay).
    n_simulation_modes : int
        Wing modes of the simulation model (Jones lag aerodynamics, gust delay).
    speed : float
        Design speed of the laws, m/s.
    altitude : float
        Altitude, m.
    cases : sequence of tuple
        (kind, V, duration, dt): kind "maneuver" or "gust", speed m/s, duration and step s.
    altitude_command : float
        Altitude step of a manoeuvre, m.
    gust_amplitude : float
        1-cos gust amplitude, m/s.
    gust_length : float
        Gust length, m.
    gust_start : float
        Time the gust starts, s.
    stress_weight_factor : float, optional
        Factor on weights.rho_stress for the ON law. Default 1.

    Returns
    -------
    DesignFlight
        The simulation aircraft, its spanwise stress, the responses and the closed-loop poles.
    """
    ac_syn = design_aircraft(state, cfg, n_modes=n_synthesis_modes)
    ac_sim = design_aircraft(state, cfg, n_modes=n_simulation_modes)
    weights = dataclasses.replace(weights, rho_stress=weights.rho_stress * stress_weight_factor)
    synthesis = build_hale_model(speed, altitude, n_synthesis_modes, "unified", aircraft=ac_syn,
                                 aero="quasi_steady", gust_delay=False)
    controllers = design_controllers(synthesis, weights)
    gains = dict(controllers.gains)
    gains[CONTROLS_FIXED] = np.zeros_like(gains[LOAD_ALLEVIATION_OFF])
    feedback = {name: "state" for name in gains}

    def simulation_model(V):
        return build_hale_model(V, altitude, n_simulation_modes, "unified", aircraft=ac_sim, aero="jones",
                                gust_delay=True)

    span = hd.spanwise_stress_modal(ac_sim)
    responses = hd.simulate_cases(simulation_model, gains, controllers.plant, weights, feedback, span, cases,
                                  altitude_command=altitude_command, gust_amplitude=gust_amplitude,
                                  gust_length=gust_length, gust_start=gust_start)
    target = hd.hale_design_plant(simulation_model(speed), weights)
    poles = {name: hd.closed_loop_poles(K, controllers.plant, target) for name, K in controllers.gains.items()}
    return DesignFlight(ac_sim, span, responses, poles)


def maneuver_load_reduction(responses: dict, speed: float) -> float:
    """The fraction of the manoeuvre's stress above trim that the ON law removes, against the OFF law.

    r = 1 - max_y(sigma_ON(y) - sigma_trim(y)) / max_y(sigma_OFF(y) - sigma_trim(y)), with sigma_law(y) the
    spanwise envelope (maximum over time) of the manoeuvre flown with each law and sigma_trim(y) that of the
    controls held at trim (no manoeuvre: the 1 g stress). In a linear closed loop both increments scale with the
    command, so r does not depend on its size: it is the r of the optimisation's alleviated load factor
    n_eff = 1 + (1 - r)(n - 1) (aselib.aircraft.hale.mdo.alleviated_load_factor) for a manoeuvre of this shape.

    Parameters
    ----------
    responses : dict
        :attr:`DesignFlight.responses` with the ("maneuver", speed, law) responses of the two laws and
        :data:`CONTROLS_FIXED`.
    speed : float
        The manoeuvre's speed, m/s.

    Returns
    -------
    float
        The load reduction r (1 removes the whole increment; negative when the ON law raises the stress).

    Raises
    ------
    KeyError
        When a manoeuvre response of one of the three laws is missing.
    """
    env = {law: np.asarray(responses[("maneuver", speed, law)]["max_stress"], dtype=float)
           for law in (LOAD_ALLEVIATION_OFF, LOAD_ALLEVIATION_ON, CONTROLS_FIXED)}
    trim = env[CONTROLS_FIXED]
    return float(1.0 - np.max(env[LOAD_ALLEVIATION_ON] - trim) / np.max(env[LOAD_ALLEVIATION_OFF] - trim))


@dataclass
class ControllerLoop:
    """The alternating scheme of :func:`controller_in_the_loop`, one entry per outer iteration.

    Attributes
    ----------
    reductions : numpy.ndarray
        The manoeuvre load reduction r_k each optimisation was run with.
    computed : numpy.ndarray
        The reduction R(r_k) the ON law, synthesised on that optimum, delivers (:func:`maneuver_load_reduction`).
    results : list of aselib.aircraft.hale.mdo.OptimizationResult
        The optimum of each iteration.
    responses : dict
        The manoeuvre responses of the last optimum (:attr:`DesignFlight.responses`).
    converged : bool
        Whether |R(r_k) - r_k| <= tol at the last iteration.
    tol : float
        The tolerance on |R(r) - r|.
    """

    reductions: np.ndarray
    computed: np.ndarray
    results: list
    responses: dict
    converged: bool
    tol: float

    @property
    def final(self):
        """The last optimum (:class:`aselib.aircraft.hale.mdo.OptimizationResult`)."""
        return self.results[-1]


def controller_in_the_loop(settings: dict, start, fly: dict, r0: float, *, tol: float = 0.01,
                           max_iter: int = 4) -> ControllerLoop:
    """Optimum and controller to a fixed point: the manoeuvre load reduction computed, not assumed.

    Slide 66 synthesises the controller inside the MDA for every candidate wing. Here the two alternate: (1) the
    wing is optimised (aselib.aircraft.hale.mdo.optimise) with the manoeuvre load reduced by r_k; (2) on that
    optimum the OFF and ON laws are synthesised (:func:`fly_design`: notebook 04's H2 and mixed H2/Hg designs on
    notebook 02's model of this wing) and the manoeuvre flown, giving the reduction R(r_k) the ON law delivers
    (:func:`maneuver_load_reduction`); (3) r_{k+1} = R(r_k) after the first step, then the secant step on
    R(r) - r = 0 from the last two iterates (clipped to [0, 0.95]), each optimisation starting from the previous
    optimum; stop when |R(r_k) - r_k| <= tol. Finite-difference gradients of R through SLSQP would cost one
    synthesis and simulation per design variable per iteration; the alternation needs one per outer iteration.

    Parameters
    ----------
    settings : dict
        Overrides of aselib.aircraft.hale.mdo.MDOConfig.from_file (without ``maneuver_alleviation_reduction``,
        which the loop sets); the gust keeps ``load_alleviation_reduction``.
    start : aselib.aircraft.hale.mdo.WingDesign or None
        The first optimisation's starting design (None: the baseline wing).
    fly : dict
        Keyword arguments of :func:`fly_design` other than the state and the settings (weights, model sizes,
        speed, altitude, the manoeuvre case, its command, the gust shape, the ON law's stress weight factor).
    r0 : float
        The first manoeuvre load reduction, in [0, 1).
    tol : float, optional
        Tolerance on |R(r) - r|. Default 0.01.
    max_iter : int, optional
        Outer iterations at most. Default 4.

    Returns
    -------
    ControllerLoop
        Every iterate and whether it converged.

    Raises
    ------
    ValueError
        When `settings` sets the manoeuvre reduction itself, or `fly` has no manoeuvre case.
    """
    from aselib.aircraft.hale import mdo

    if "maneuver_alleviation_reduction" in settings:
        raise ValueError("settings must not set maneuver_alleviation_reduction: the loop computes it")
    speed = fly["speed"]
    if not any(c[0] == "maneuver" and c[1] == speed for c in fly["cases"]):
        raise ValueError(f"fly['cases'] needs a manoeuvre at the design speed {speed} m/s")
    rs, Rs, results = [], [], []
    r, responses, converged = float(r0), {}, False
    for k in range(max_iter):
        cfg = mdo.MDOConfig.from_file(**settings, maneuver_alleviation_reduction=r)
        res = mdo.optimise(cfg, start)
        flight = fly_design(res.state, cfg, **fly)
        R = maneuver_load_reduction(flight.responses, speed)
        rs.append(r)
        Rs.append(R)
        results.append(res)
        responses = flight.responses
        start = res.state.design
        if abs(R - r) <= tol:
            converged = True
            break
        if k == 0:
            r_next = R
        else:
            g0, g1 = Rs[-2] - rs[-2], R - r
            r_next = r - g1 * (r - rs[-2]) / (g1 - g0) if g1 != g0 else R
        r = float(np.clip(r_next, 0.0, 0.95))
    return ControllerLoop(np.array(rs), np.array(Rs), results, responses, converged, tol)
