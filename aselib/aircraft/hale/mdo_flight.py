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
  notebook 04) with the two laws and with the controls held at trim, and the closed-loop poles;
* :func:`gust_load_reduction`: notebook 03's MPC gust load alleviation (its plant, reduced prediction model, weights,
  horizons and surface limits) designed on the design's model and flown through a 1-cos gust: slide 44's peak
  root-stress reduction against the controls held;
* :func:`controller_in_the_loop`: the optimisation and these designs alternated to a fixed point R(r) = r of the
  manoeuvre and gust load reductions (:func:`fixed_point_step`).
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from aselib.aircraft.hale import norm_design as hd
from aselib.control import norm_lmi
from aselib.control.generalized_plant import GeneralizedPlant, unscale_gain
from aselib.aircraft.hale.data import HaleData, load_aircraft_data
from aselib.aircraft.hale.model import HaleModelBuilds, build_hale_model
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

    # one build per speed: the cases at the design speed and the closed-loop poles there share it (each call a copy)
    simulation_model = HaleModelBuilds(ac_sim, altitude, "unified", aero="jones", gust_delay=True)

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



@dataclass(frozen=True)
class GustSpec:
    """A 1-cos design gust for the gust-load-alleviation design of a candidate wing.

    Either a fixed duration (notebook 03's gusts of slide 44: 5 m/s lasting L_g s) or a length in mean chords of
    the candidate (the gust shape behind Pratt's load factor, 25 chords, so the duration changes with the wing).

    Attributes
    ----------
    amplitude : float
        Peak gust velocity, m/s (true airspeed).
    duration : float or None
        Gust duration, s (None: from `length_chords`).
    length_chords : float or None
        Gust length in mean aerodynamic chords S/b of the candidate (None: from `duration`).

    Raises
    ------
    ValueError
        Unless exactly one of `duration` and `length_chords` is given and it and `amplitude` are positive.
    """

    amplitude: float
    duration: float | None = None
    length_chords: float | None = None

    def __post_init__(self):
        if (self.duration is None) == (self.length_chords is None):
            raise ValueError("GustSpec: give exactly one of duration (s) and length_chords")
        given = self.duration if self.duration is not None else self.length_chords
        if not (self.amplitude > 0 and given > 0):
            raise ValueError(f"GustSpec: amplitude and duration/length must be positive, got {self.amplitude}, "
                             f"{given}")

    def duration_for(self, state: WingState, speed: float) -> float:
        """The gust's duration on the wing of `state` at `speed` (m/s), s.

        Parameters
        ----------
        state : aselib.aircraft.hale.mdo.WingState
            The candidate wing (its mean chord S/b sets a length given in chords).
        speed : float
            Flight speed, m/s.

        Returns
        -------
        float
            The duration, s.
        """
        if self.duration is not None:
            return float(self.duration)
        return float(self.length_chords * state.S_planform / state.design.span / speed)


@dataclass
class GustAlleviation:
    """Notebook 03's MPC gust load alleviation on one candidate wing in one 1-cos gust.

    Attributes
    ----------
    reduction : float
        Slide 44's stress-level reduction as a fraction: 1 - max|dsigma_root|_MPC / max|dsigma_root|_open, the
        peak incremental root bending stress (proportional to the root bending moment of the same spar) with the
        MPC and with the controls held at trim.
    peak_open, peak_closed : float
        The two peaks, Pa.
    peak_surfaces : numpy.ndarray
        Peak |elevator|, |aileron| of the MPC, rad.
    duration : float
        The gust's duration on this wing, s.
    runs : dict
        ``"no_gla"`` and the controller's name -> :class:`aselib.aircraft.hale.gust_alleviation.GlaRun`.
    """

    reduction: float
    peak_open: float
    peak_closed: float
    peak_surfaces: np.ndarray
    duration: float
    runs: dict


def gust_load_reduction(state: WingState, cfg: MDOConfig, design, gust: GustSpec, *, controller: str = "mpc",
                        solver: str = "daqp") -> GustAlleviation:
    """Notebook 03's gust load alleviation design on notebook 02's model of a candidate wing, flown in a gust.

    The plant (Jones lags, gust delay) and the controller's reduced prediction model (quasi-steady, fewer modes, no
    gust delay) of notebook 03 (aselib.aircraft.hale.gust_alleviation.build_setup_from_design) are built on the
    aircraft of :func:`design_aircraft`; the MPC (weights, horizons, terminal weight, surface position and rate
    limits of `design`, talk slides 40-42, 50) is designed on that prediction model; the plant flies the 1-cos gust
    with the controls held at trim and with the MPC; the reduction is slide 44's (talk, slide 44:
    stress-level reduction of the peak incremental root stress).

    Parameters
    ----------
    state : aselib.aircraft.hale.mdo.WingState
        The candidate wing.
    cfg : aselib.aircraft.hale.mdo.MDOConfig
        The optimisation's set-up (fixed mass, t/c; its speed and altitude must be the design's).
    design : aselib.aircraft.hale.gust_alleviation.GlaDesign
        Notebook 03's design knobs (data/03_mpc_gla_design.yaml); its gust amplitude is replaced by `gust`'s.
    gust : GustSpec
        The design gust.
    controller : str, optional
        ``"mpc"`` (plain MPC, notebook 03's 31 % row) or ``"mpc_pe"`` (with prediction-error correction).
        Default ``"mpc"``.
    solver : str, optional
        QP solver. Default ``"daqp"``.

    Returns
    -------
    GustAlleviation
        The reduction, the peaks and the two runs.

    Raises
    ------
    ValueError
        When the design's flight condition is not the optimisation's, or `controller` is not an MPC of notebook 03.
    """
    from aselib.aircraft.hale import gust_alleviation as gla

    if abs(design.speed - cfg.speed) > 1e-9 or abs(design.altitude - cfg.altitude) > 1e-6:
        raise ValueError(f"the GLA design flies at {design.speed} m/s, {design.altitude} m; the optimisation at "
                         f"{cfg.speed} m/s, {cfg.altitude} m")
    if controller not in ("mpc", "mpc_pe", "mpc_pe_bias"):
        raise ValueError(f"controller must be one of notebook 03's MPCs (mpc, mpc_pe, mpc_pe_bias), got {controller!r}")
    setup = gla.build_setup_from_design(design, design_aircraft(state, cfg, n_modes=design.plant_modes),
                                        design_aircraft(state, cfg, n_modes=design.model_modes))
    ctrls = gla.design_controllers(setup, design, solver=solver)
    duration = gust.duration_for(state, design.speed)
    runs = gla.one_minus_cosine_runs(setup, ctrls, design.replace(gust_amplitude=gust.amplitude), [duration],
                                     names=("no_gla", controller))
    runs = {name: run for (name, _), run in runs.items()}
    peak_open = float(np.max(np.abs(runs["no_gla"].out("root_stress"))))
    peak_closed = float(np.max(np.abs(runs[controller].out("root_stress"))))
    reduction = gla.stress_reduction(peak_closed, peak_open) / 100.0
    return GustAlleviation(reduction, peak_open, peak_closed, np.max(np.abs(runs[controller].u), axis=0), duration,
                           runs)


LOOP_CHANNELS = ("maneuver", "gust")


@dataclass
class ControllerLoop:
    """The alternating scheme of :func:`controller_in_the_loop`, one entry per outer iteration.

    Attributes
    ----------
    channels : tuple of str
        The load reductions computed in the loop: ``("maneuver",)`` or ``("maneuver", "gust")``.
    reductions : dict of str to numpy.ndarray
        Channel -> the reduction r_k each optimisation was run with.
    computed : dict of str to numpy.ndarray
        Channel -> the reduction R(r_k) the controllers designed on that optimum deliver (manoeuvre:
        :func:`maneuver_load_reduction`; gust: :func:`gust_load_reduction`).
    results : list of aselib.aircraft.hale.mdo.OptimizationResult
        The optimum of each iteration.
    responses : dict
        The manoeuvre responses of the last optimum (:attr:`DesignFlight.responses`).
    gust : list of GustAlleviation
        The gust alleviation of each optimum (empty when the gust reduction is not computed).
    converged : bool
        Whether max over the channels of |R(r_k) - r_k| <= tol at the last iteration.
    tol : float
        The tolerance on |R(r) - r|.
    fixed_gust_reduction : float or None
        The gust reduction held (settings' ``load_alleviation_reduction``) when it is not computed.
    """

    channels: tuple
    reductions: dict
    computed: dict
    results: list
    responses: dict
    gust: list
    converged: bool
    tol: float
    fixed_gust_reduction: float | None = None

    @property
    def final(self):
        """The last optimum (:class:`aselib.aircraft.hale.mdo.OptimizationResult`)."""
        return self.results[-1]

    @property
    def iterations(self) -> int:
        """The number of outer iterations run."""
        return len(self.results)

    def residual(self) -> float:
        """max over the channels of |R(r) - r| at the last iteration.

        Returns
        -------
        float
            The fixed-point residual.
        """
        return max(abs(float(self.computed[c][-1] - self.reductions[c][-1])) for c in self.channels)

    def gust_reduction_used(self) -> np.ndarray:
        """The gust reduction of each iteration's optimisation (computed channel or the held value).

        Returns
        -------
        numpy.ndarray
            One per outer iteration.
        """
        if "gust" in self.channels:
            return self.reductions["gust"]
        return np.full(self.iterations, self.fixed_gust_reduction)


def fixed_point_step(r_hist, R_hist, lower: float = 0.0, upper: float = 0.95) -> np.ndarray:
    """The next iterate of a fixed point R(r) = r, channel by channel: R(r_0) after the first evaluation, then the
    secant step on g(r) = R(r) - r from the last two iterates of each channel (the substitution r = R(r) where the
    channel did not move or the secant is flat), clipped to [lower, upper].

    Parameters
    ----------
    r_hist : array_like, shape (k, n)
        The iterates r_0..r_{k-1} of the n channels.
    R_hist : array_like, shape (k, n)
        R at those iterates.
    lower, upper : float, optional
        Bounds of the next iterate. Default 0 and 0.95.

    Returns
    -------
    numpy.ndarray, shape (n,)
        r_k.

    Raises
    ------
    ValueError
        When the histories are empty or their shapes differ.
    """
    r_hist, R_hist = np.atleast_2d(np.asarray(r_hist, float)), np.atleast_2d(np.asarray(R_hist, float))
    if r_hist.shape != R_hist.shape or r_hist.shape[0] == 0:
        raise ValueError(f"r and R histories must have one shape (k >= 1, channels), got {r_hist.shape}, "
                         f"{R_hist.shape}")
    nxt = R_hist[-1].copy()
    if r_hist.shape[0] >= 2:
        g1, g0 = R_hist[-1] - r_hist[-1], R_hist[-2] - r_hist[-2]
        dr = r_hist[-1] - r_hist[-2]
        secant = (np.abs(dr) > 1e-12) & (g1 != g0)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = r_hist[-1] - g1 * dr / (g1 - g0)
        nxt = np.where(secant, step, nxt)
    return np.clip(nxt, lower, upper)


def controller_in_the_loop(settings: dict, start, fly: dict, r0, *, gust: dict | None = None, tol: float = 0.01,
                           max_iter: int = 4, trims=None) -> ControllerLoop:
    """Optimum and controllers to a fixed point: the manoeuvre (and gust) load reductions computed, not assumed.

    Slide 66 synthesises the controller inside the MDA for every candidate wing. Here the two alternate: (1) the
    wing is optimised (aselib.aircraft.hale.mdo.optimise) with the manoeuvre load above 1 g reduced by r_k and,
    when `gust` is given, the gust load by its own r_k; (2) on that optimum (a) the OFF and ON laws are synthesised
    (:func:`fly_design`: notebook 04's H2 and mixed H2/Hg designs on notebook 02's model of this wing) and the
    manoeuvre flown, giving the manoeuvre reduction R(r_k) the ON law delivers (:func:`maneuver_load_reduction`),
    and (b) notebook 03's MPC is designed on the same wing and flown through the design gust, giving the gust
    reduction (:func:`gust_load_reduction`); (3) the next iterate per channel by :func:`fixed_point_step` (R(r_0),
    then secant steps), each optimisation starting from the previous optimum; stop when every channel has
    |R(r_k) - r_k| <= tol. Finite-difference gradients of R through SLSQP would cost one synthesis and simulation
    per design variable per iteration; the alternation needs one per outer iteration.

    Parameters
    ----------
    settings : dict
        Overrides of aselib.aircraft.hale.mdo.MDOConfig.from_file (without ``maneuver_alleviation_reduction``,
        which the loop sets; without ``load_alleviation_reduction`` when `gust` is given, else it is the gust's
        reduction held fixed).
    start : aselib.aircraft.hale.mdo.WingDesign or None
        The first optimisation's starting design (None: the baseline wing).
    fly : dict
        Keyword arguments of :func:`fly_design` other than the state and the settings (weights, model sizes,
        speed, altitude, the manoeuvre case, its command, the gust shape, the ON law's stress weight factor).
    r0 : float or sequence of float
        The first manoeuvre reduction, or (manoeuvre, gust) when `gust` is given (a single value starts both).
    gust : dict, optional
        Keyword arguments of :func:`gust_load_reduction` other than the state and the settings (``design``,
        ``gust``, optionally ``controller`` and ``solver``): the gust reduction is then computed in the loop.
        Default None (held at the settings' value).
    tol : float, optional
        Tolerance on |R(r) - r|. Default 0.01.
    max_iter : int, optional
        Outer iterations at most. Default 4.
    trims : aselib.aircraft.hale.mdo.StartTrims, optional
        A memo of trimmed starting designs shared with other optimisations (the same optima as without). Default
        None.

    Returns
    -------
    ControllerLoop
        Every iterate and whether it converged.

    Raises
    ------
    ValueError
        When `settings` sets a reduction the loop computes, `fly` has no manoeuvre case, or `r0` has the wrong
        number of values.
    """
    from aselib.aircraft.hale import mdo

    channels = LOOP_CHANNELS if gust is not None else LOOP_CHANNELS[:1]
    if "maneuver_alleviation_reduction" in settings:
        raise ValueError("settings must not set maneuver_alleviation_reduction: the loop computes it")
    if gust is not None and "load_alleviation_reduction" in settings:
        raise ValueError("settings must not set load_alleviation_reduction when the loop computes the gust reduction")
    speed = fly["speed"]
    if not any(c[0] == "maneuver" and c[1] == speed for c in fly["cases"]):
        raise ValueError(f"fly['cases'] needs a manoeuvre at the design speed {speed} m/s")
    r = np.atleast_1d(np.asarray(r0, dtype=float))
    if r.size == 1:
        r = np.full(len(channels), r[0])
    if r.size != len(channels):
        raise ValueError(f"r0 needs one value per computed reduction {channels}, got {r.size}")
    rs, Rs, results, gusts = [], [], [], []
    responses, converged = {}, False
    for _ in range(max_iter):
        chosen = dict(maneuver_alleviation_reduction=float(r[0]))
        if gust is not None:
            chosen["load_alleviation_reduction"] = float(r[1])
        cfg = mdo.MDOConfig.from_file(**settings, **chosen)
        res = mdo.optimise(cfg, start, trims=trims)
        flight = fly_design(res.state, cfg, **fly)
        R = [maneuver_load_reduction(flight.responses, speed)]
        if gust is not None:
            gusts.append(gust_load_reduction(res.state, cfg, **gust))
            R.append(gusts[-1].reduction)
        rs.append(r.copy())
        Rs.append(np.array(R))
        results.append(res)
        responses = flight.responses
        start = res.state.design
        if np.max(np.abs(Rs[-1] - r)) <= tol:
            converged = True
            break
        r = fixed_point_step(rs, Rs)
    rs, Rs = np.array(rs), np.array(Rs)
    held = None if gust is not None else mdo.MDOConfig.from_file(**settings).load_alleviation_reduction
    return ControllerLoop(channels, {c: rs[:, j] for j, c in enumerate(channels)},
                          {c: Rs[:, j] for j, c in enumerate(channels)}, results, responses, gusts, converged, tol,
                          held)
