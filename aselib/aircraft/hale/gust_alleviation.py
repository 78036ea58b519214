"""Gust load alleviation (GLA) on the flexible HALE aircraft: plant vs prediction model, LQR, MPC, MPC with
prediction-error correction, and the metrics of the talk's slides 44, 46 and 49.

The setting (the source gives none of it; the notebook's data file states every knob):

* *Plant* (simulated): the unified HALE model of :mod:`aselib.aircraft.hale.model` with R. T. Jones's two-lag
  unsteady aerodynamics, ``n_modes_plant`` wing modes and the Pade gust delay to the tail, discretised by zero-order
  hold (inputs and gust held over a step).
* *Prediction model* (inside the controllers): deliberately simpler, quasi-steady aerodynamics, fewer modes, no
  gust delay. The controllers measure the model's states [u, w, q, theta, h, xi_1..m, eta_1..m] of the plant;
  the lag and delay states and the truncated modes are not measured. The modal coordinates are mapped by the
  mass-weighted projection Phi_model' M Phi_plant (= [I 0] here: the same clamped modes, fewest first).
* *Controllers*: all three use the same tracked outputs z (load factor, root stress, pitch, ...) and weights.
  The LQR is the discrete infinite-horizon optimum of the same stage cost (cross term from the load factor's
  direct feedthrough) on the prediction model, u = -K x, with the actuator's position and rate limits applied by
  clipping. The MPC (:class:`aselib.control.mpc.MpcController`, slides 40-42) uses the LQR's Riccati solution as
  terminal weight (slide 50) and honours the limits as QP constraints; "MPC with PE" adds the prediction-error
  correction L e_k of slide 41 with slide 42's G_o (the correction propagated by the model, rho = 0 of
  :func:`aselib.control.mpc.prediction_matrices`, the design's ``pe_decay``); "MPC with PE, bias" is the named
  variant that holds L e_k as a constant bias over the horizon (rho = 1). By default no gust preview: the gust
  reaches the controllers only through the measured states (and, for MPC with PE, through the prediction error);
  with ``preview_steps = p`` the MPCs are told the next p gust samples (:func:`preview_sweep`; the source does not say
  whether its controller knew the gust ahead).
"""
from __future__ import annotations

import functools
from dataclasses import dataclass, field

import control as ct
import numpy as np
import scipy.linalg as sla

from aselib.control.mpc import MpcController, MpcModel, MpcStep, mpc_model, simulate_closed_loop
from aselib.datafile import DATA_DIR

__all__ = ["GlaSetup", "build_gla_setup", "crippled", "LqrGain", "lqr_gain", "StateFeedback", "GlaRun", "run_gla",
           "GlaMetrics", "gla_metrics", "average_metrics", "stress_reduction", "make_controllers", "MODEL_STATES",
           "bending_stress_modal", "GlaDesign", "load_gla_design", "design_controllers", "SIGNALS", "CONTROLLERS",
           "build_setup_from_design", "one_minus_cosine_runs", "stress_reductions", "dryden_runs",
           "input_weight_sweep", "spans", "preview_sweep", "crossing", "DrydenStatistics", "dryden_statistics",
           "StressReading", "stress_readings", "run_gla_nonlinear", "one_minus_cosine_gust", "variance_share_below",
           "DESIGN_FILE"]

#: notebook 03's design file (every knob with its source or assumption)
DESIGN_FILE = DATA_DIR / "03_mpc_gla_design.yaml"
MODEL_STATES = ("u", "w", "q", "theta", "h")
#: tracked outputs and their scale to the unit the weights are given in (root stress in MPa)
OUTPUT_SCALE = {"load_factor": 1.0, "root_stress": 1e-6, "pitch": 1.0, "pitch_rate": 1.0, "altitude": 1.0,
                "angle_of_attack": 1.0, "tip_deflection": 1.0, "root_bending_moment": 1e-6, "airspeed": 1.0}


@dataclass
class GlaSetup:
    """Plant and prediction model at one flight condition, sampled at ``dt``.

    Attributes
    ----------
    plant : aselib.aircraft.hale.model.HaleModel
        The simulated plant (continuous, Jones aerodynamics).
    model : aselib.aircraft.hale.model.HaleModel
        The prediction model (continuous).
    plant_d : control.StateSpace
        The plant sampled at `dt` (zero-order hold), inputs [elevator, aileron, gust], all plant outputs.
    mpc_model : aselib.control.mpc.MpcModel
        The sampled prediction model: tracked outputs z (scaled by ``OUTPUT_SCALE``), 2 controls and the gust.
    state_map : numpy.ndarray
        Model states = state_map @ plant states (the measurement map).
    tracked : tuple of str
        The tracked outputs z.
    dt : float
        Sample time, s.
    info : dict
        Sizes, aerodynamic models and the largest off-diagonal of the modal projection.
    """

    plant: object                 # HaleModel (continuous, Jones aero)
    model: object                 # HaleModel of the prediction model (continuous)
    plant_d: ct.StateSpace        # discrete plant, inputs [elevator, aileron, gust], all plant outputs
    mpc_model: MpcModel           # discrete prediction model, tracked outputs z (scaled), 2 controls + gust
    state_map: np.ndarray         # model states = state_map @ plant states
    tracked: tuple
    dt: float
    info: dict = field(default_factory=dict)

    def output(self, name: str) -> int:
        """Index of a plant output by name.

        Parameters
        ----------
        name : str
            Output name.

        Returns
        -------
        int
            Its row in ``plant_d``'s C and D.
        """
        return list(self.plant_d.output_labels).index(name)


def _discrete(sys: ct.StateSpace, dt: float) -> ct.StateSpace:
    d = ct.sample_system(sys, dt, method="zoh")
    return ct.ss(d.A, d.B, d.C, d.D, dt, states=list(sys.state_labels), inputs=list(sys.input_labels),
                 outputs=list(sys.output_labels))


def build_gla_setup(plant, model, dt: float, tracked=("load_factor", "root_stress", "pitch")) -> GlaSetup:
    """Sample the plant and the prediction model (two :class:`HaleModel`, built by the caller so they can be
    reused) at ``dt`` and build the measurement map. ``tracked``: the model outputs z of the cost, scaled by
    :data:`OUTPUT_SCALE` (root stress in MPa).

    Parameters
    ----------
    plant : aselib.aircraft.hale.model.HaleModel
        The plant.
    model : aselib.aircraft.hale.model.HaleModel
        The prediction model (quasi-steady, no gust delay, at most the plant's modes).
    dt : float
        Sample time, s; positive.
    tracked : sequence of str, optional
        Tracked outputs. Default load factor, root stress, pitch.

    Returns
    -------
    GlaSetup
        The sampled plant and model with the measurement map.

    Raises
    ------
    ValueError
        For a non-positive `dt`, a tracked output the model lacks, different inputs, more model modes than plant
        modes, or model states that cannot be measured (lag or delay states).
    """
    if not dt > 0:
        raise ValueError(f"sample time dt must be positive, got {dt}")
    unknown = [o for o in tracked if o not in OUTPUT_SCALE or o not in model.output_names]
    if unknown:
        raise ValueError(f"tracked outputs {unknown} are not outputs of the prediction model "
                         f"(available: {model.output_names})")
    if plant.input_names != model.input_names:
        raise ValueError("plant and model must have the same inputs")
    pn, mn = plant.state_names, model.state_names
    nm = model.metadata["n_modes"]
    npm = plant.metadata["n_modes"]
    if nm > npm:
        raise ValueError(f"the prediction model has more modes ({nm}) than the plant ({npm})")
    extra = [s for s in mn if s not in MODEL_STATES and not s.startswith(("xi_", "eta_"))]
    if extra:
        raise ValueError(f"the prediction model has unmeasurable states {extra}: build it with gust_delay=False "
                         "and quasi-steady aerodynamics")
    Mx = np.zeros((len(mn), len(pn)))
    for s in MODEL_STATES:
        Mx[mn.index(s), pn.index(s)] = 1.0
    ac_m, ac_p = model.aircraft, plant.aircraft
    T = ac_m.modes.shapes.T @ ac_p.M @ ac_p.modes.shapes        # modal projection (mass-normalised modes)
    for kind in ("xi", "eta"):
        rows = [mn.index(f"{kind}_{k + 1}") for k in range(nm)]
        cols = [pn.index(f"{kind}_{k + 1}") for k in range(npm)]
        Mx[np.ix_(rows, cols)] = T
    scale = np.array([OUTPUT_SCALE[o] for o in tracked])
    zsys = model.select(list(tracked), list(model.input_names))
    zsys = ct.ss(zsys.A, zsys.B, scale[:, None] * zsys.C, scale[:, None] * zsys.D, states=mn,
                 inputs=list(model.input_names), outputs=list(tracked))
    mm = mpc_model(_discrete(zsys, dt), 2)
    info = {"plant_states": len(pn), "model_states": len(mn), "plant_modes": npm, "model_modes": nm,
            "plant_aero": plant.aero, "model_aero": model.aero,
            "modal_projection_offdiag": float(np.abs(T - np.eye(nm, npm)).max())}
    return GlaSetup(plant, model, _discrete(plant.sys, dt), mm, Mx, tuple(tracked), float(dt), info)


def crippled(plant_d: ct.StateSpace, *, elevator: float = 1.0, aileron: float = 1.0) -> ct.StateSpace:
    """The plant with control effectiveness scaled (damage): the elevator's and aileron's input columns of B and D
    multiplied by ``elevator`` and ``aileron`` (1 healthy, 0 lost). The controllers are not told.

    Parameters
    ----------
    plant_d : control.StateSpace
        The sampled plant, inputs [elevator, aileron, gust].
    elevator : float, optional
        Elevator effectiveness in [0, 1]. Default 1.
    aileron : float, optional
        Aileron effectiveness in [0, 1]. Default 1.

    Returns
    -------
    control.StateSpace
        The damaged plant.

    Raises
    ------
    ValueError
        For an effectiveness outside [0, 1].
    """
    for name, f in (("elevator", elevator), ("aileron", aileron)):
        if not 0.0 <= f <= 1.0:
            raise ValueError(f"{name} effectiveness must lie in [0, 1], got {f}")
    s = np.array([elevator, aileron, 1.0])
    return ct.ss(plant_d.A, np.asarray(plant_d.B) * s, plant_d.C, np.asarray(plant_d.D) * s, plant_d.dt,
                 states=list(plant_d.state_labels), inputs=list(plant_d.input_labels),
                 outputs=list(plant_d.output_labels))


@dataclass(frozen=True)
class LqrGain:
    """Discrete LQR of the tracked-output cost: u = -K x; X the Riccati solution (MPC terminal weight, slide 50).

    Attributes
    ----------
    K : numpy.ndarray, shape (n_controls, n_states)
        The gain, u = -K x.
    X : numpy.ndarray, shape (n_states, n_states)
        The (symmetrised) Riccati solution.
    Qx : numpy.ndarray
        State weight Cz' Q Cz.
    N : numpy.ndarray
        Cross weight Cz' Q Dz.
    R : numpy.ndarray
        Input weight R + Dz' Q Dz.
    """

    K: np.ndarray
    X: np.ndarray
    Qx: np.ndarray
    N: np.ndarray
    R: np.ndarray


def lqr_gain(model: MpcModel, Q, R) -> LqrGain:
    """Minimise sum z'Qz + u'Ru with z = Cz x + Dz u (controls only): state weight Cz'QCz, cross term Cz'QDz,
    input weight R + Dz'QDz; scipy's DARE with the cross term (independent of the MPC code).

    Parameters
    ----------
    model : aselib.control.mpc.MpcModel
        The sampled prediction model.
    Q : array_like
        Weight on the tracked outputs z.
    R : array_like
        Weight on the controls.

    Returns
    -------
    LqrGain
        Gain and Riccati solution.

    Raises
    ------
    ValueError
        If the closed loop of the prediction model is not stable.
    """
    A, B, Cz = model.A, model.B, model.Cz
    Dz = model.Dz[:, :model.n_controls]
    Q, R = np.atleast_2d(Q), np.atleast_2d(R)
    Qx, N, Re = Cz.T @ Q @ Cz, Cz.T @ Q @ Dz, R + Dz.T @ Q @ Dz
    X = sla.solve_discrete_are(A, B, Qx, Re, s=N)
    K = np.linalg.solve(Re + B.T @ X @ B, B.T @ X @ A + N.T)
    if max(abs(np.linalg.eigvals(A - B @ K))) >= 1.0:
        raise ValueError("the LQR closed loop of the prediction model is not stable")
    return LqrGain(K, (X + X.T) / 2, Qx, N, Re)


class StateFeedback:
    """u_k = sat(-K x_k): position limits and rate limits (per step) applied by clipping, for
    :func:`aselib.control.mpc.simulate_closed_loop` (same interface as :class:`MpcController`). K = 0 is "no GLA".

    Parameters
    ----------
    model : aselib.control.mpc.MpcModel
        The prediction model (its sizes).
    K : array_like, shape (n_controls, n_states)
        The gain.
    u_min, u_max : array_like, optional
        Position limits per control, rad; none by default.
    du_min, du_max : array_like, optional
        Limits on the change per step, rad; none by default.
    name : str, optional
        Reported as the controller's solver. Default ``"lqr"``.
    """

    def __init__(self, model: MpcModel, K, *, u_min=None, u_max=None, du_min=None, du_max=None, name="lqr"):
        m, n = model.n_controls, model.n_states
        self.model, self.K = model, np.asarray(K, dtype=float).reshape(m, n)
        full = lambda v, d: np.full(m, d) if v is None else np.broadcast_to(np.asarray(v, float), (m,)).copy()
        self.u_min, self.u_max = full(u_min, -np.inf), full(u_max, np.inf)
        self.du_min, self.du_max = full(du_min, -np.inf), full(du_max, np.inf)
        self.solver, self.Np, self.Nu = name, 0, 0
        self.reset()

    def reset(self, u_prev=None):
        """Forget the previous control (start of a run).

        Parameters
        ----------
        u_prev : array_like, optional
            The control before the first step; zero by default.
        """
        m = self.model.n_controls
        self.u_prev = np.zeros(m) if u_prev is None else np.asarray(u_prev, float).reshape(m)
        self.k = 0

    def step(self, x, *, reference=None, w_preview=None) -> MpcStep:
        """The control for the measured state, clipped to the rate and position limits.

        Parameters
        ----------
        x : array_like, shape (n_states,)
            Measured model state.
        reference : optional
            Ignored (interface of the MPC).
        w_preview : None
            Must be None: state feedback uses no preview.

        Returns
        -------
        aselib.control.mpc.MpcStep
            The control (no solve time, no iterations).

        Raises
        ------
        ValueError
            If a gust preview is given.
        """
        if w_preview is not None:
            raise ValueError("state feedback cannot use a gust preview")
        u = -self.K @ np.asarray(x, float)
        u = np.clip(u, self.u_prev + self.du_min, self.u_prev + self.du_max)
        u = np.clip(u, self.u_min, self.u_max)
        self.u_prev, self.k = u, self.k + 1
        return MpcStep(u, u, np.zeros(self.model.n_states), 0.0, 0)


@dataclass
class GlaRun:
    """One gust response: time, gust, controls (rad), all plant outputs (SI), plant states, controller stats.

    Attributes
    ----------
    t : numpy.ndarray, shape (N,)
        Sample times, s.
    gust : numpy.ndarray, shape (N,)
        Gust velocity per sample, m/s.
    u : numpy.ndarray, shape (N, 2)
        Controls [elevator, aileron], rad (increments about trim).
    y : numpy.ndarray, shape (N, n_outputs)
        Plant outputs, SI increments.
    x : numpy.ndarray, shape (N, n_states)
        Plant state increments.
    output_names, state_names : list of str
        Names of the columns of `y` and `x`.
    solve_time : numpy.ndarray
        Controller time per step, s.
    iterations : numpy.ndarray
        Solver iterations per step.
    elevator, aileron : numpy.ndarray
        The columns of `u` (properties).
    """

    t: np.ndarray
    gust: np.ndarray
    u: np.ndarray
    y: np.ndarray
    x: np.ndarray
    output_names: list
    state_names: list
    solve_time: np.ndarray
    iterations: np.ndarray

    def out(self, name: str) -> np.ndarray:
        """One plant output's history.

        Parameters
        ----------
        name : str
            Output name.

        Returns
        -------
        numpy.ndarray, shape (N,)
            Its increments.
        """
        return self.y[:, self.output_names.index(name)]

    def state(self, name: str) -> np.ndarray:
        """One plant state's history.

        Parameters
        ----------
        name : str
            State name.

        Returns
        -------
        numpy.ndarray, shape (N,)
            Its increments.
        """
        return self.x[:, self.state_names.index(name)]

    @property
    def elevator(self):
        return self.u[:, 0]

    @property
    def aileron(self):
        return self.u[:, 1]


def run_gla(setup: GlaSetup, controller, gust, *, plant_d: ct.StateSpace | None = None,
            preview_steps: int = 0) -> GlaRun:
    """Simulate the discrete plant (``setup.plant_d`` or a damaged one) under ``controller`` from trim (zero
    deviation) for the gust samples ``gust`` (m/s, one per step); outputs y_k at the sample instants.
    ``preview_steps``: gust samples the controller is told ahead (0: none; state feedback ignores them).

    Parameters
    ----------
    setup : GlaSetup
        Plant and prediction model.
    controller : aselib.control.mpc.MpcController or StateFeedback
        The controller.
    gust : array_like, shape (N,)
        Gust samples, m/s.
    plant_d : control.StateSpace, optional
        A plant replacing ``setup.plant_d`` (e.g. :func:`crippled`).
    preview_steps : int, optional
        Gust samples told ahead to an MPC. Default 0.

    Returns
    -------
    GlaRun
        The response.
    """
    plant = setup.plant_d if plant_d is None else plant_d
    gust = np.asarray(gust, float).ravel()
    p = preview_steps if isinstance(controller, MpcController) else 0
    res = simulate_closed_loop(plant, controller, np.zeros(plant.nstates), gust[:, None], len(gust),
                               state_map=setup.state_map, preview_steps=p)
    return GlaRun(res.t[:-1], gust, res.u, res.y, res.x[:-1], list(plant.output_labels),
                  list(plant.state_labels), res.solve_time, res.iterations)


@dataclass(frozen=True)
class GlaMetrics:
    """RMS and peak |.| of the incremental responses (slides 46/49): load factor (g), root stress (MPa),
    elevator and aileron (deg).

    Attributes
    ----------
    rms : dict of str to float
        RMS of each signal of ``SIGNALS``.
    peak : dict of str to float
        Peak |.| of each.
    """

    rms: dict
    peak: dict


SIGNALS = ("load_factor", "root_stress", "elevator", "aileron")


def gla_metrics(run: GlaRun, *, skip: int = 0) -> GlaMetrics:
    """RMS sqrt(mean(s^2)) and peak max|s| of each signal of :data:`SIGNALS` from sample ``skip`` on.
    Increments about trim: the load factor in g, the root stress in MPa, the surfaces in degrees.

    Parameters
    ----------
    run : GlaRun
        The response.
    skip : int, optional
        Samples skipped at the start. Default 0.

    Returns
    -------
    GlaMetrics
        RMS and peaks.
    """
    sig = {"load_factor": run.out("load_factor"), "root_stress": run.out("root_stress") / 1e6,
           "elevator": np.degrees(run.elevator), "aileron": np.degrees(run.aileron)}
    sig = {k: np.asarray(v)[skip:] for k, v in sig.items()}
    return GlaMetrics({k: float(np.sqrt(np.mean(v ** 2))) for k, v in sig.items()},
                      {k: float(np.max(np.abs(v))) for k, v in sig.items()})


def average_metrics(metrics) -> GlaMetrics:
    """Average RMS and average peak over realisations (slide 46: 'average RMS and peak values').

    Parameters
    ----------
    metrics : iterable of GlaMetrics
        One per realisation.

    Returns
    -------
    GlaMetrics
        The means.
    """
    metrics = list(metrics)
    return GlaMetrics({k: float(np.mean([m.rms[k] for m in metrics])) for k in SIGNALS},
                      {k: float(np.mean([m.peak[k] for m in metrics])) for k in SIGNALS})


def stress_reduction(peak_controlled: float, peak_reference: float) -> float:
    """Slide 44's stress-level reduction in %: 100 (1 - peak_controlled / peak_reference), peaks of the
    incremental root stress |sigma - sigma_trim| with and without GLA.

    Parameters
    ----------
    peak_controlled : float
        Peak incremental root stress with GLA.
    peak_reference : float
        Without GLA (same unit); positive.

    Returns
    -------
    float
        The reduction, %.

    Raises
    ------
    ValueError
        If `peak_reference` is not positive.
    """
    if not peak_reference > 0:
        raise ValueError(f"reference peak must be positive, got {peak_reference}")
    return 100.0 * (1.0 - peak_controlled / peak_reference)


def make_controllers(setup: GlaSetup, *, Q, R, Np: int, Nu: int, u_max, du_max, pe_decay: float = 0.0,
                     pe_gain: float = 1.0, solver: str = "daqp", S=None) -> dict:
    """The controllers of slides 44-46 on one setup: "no_gla" (K = 0), "lqr", "mpc", "mpc_pe" (L = pe_gain I,
    correction profile rho = ``pe_decay``; 0 is slide 42's G_o) and the named variant "mpc_pe_bias" (the same with
    rho = 1: L e_k held as a constant bias). ``u_max``, ``du_max``: symmetric limits (rad, rad per step) for
    [elevator, aileron].

    Parameters
    ----------
    setup : GlaSetup
        Plant and prediction model.
    Q : array_like
        Weight on the tracked outputs.
    R : array_like
        Weight on [elevator, aileron].
    Np : int
        Prediction horizon, steps.
    Nu : int
        Control horizon, steps.
    u_max : array_like
        Position limits, rad.
    du_max : array_like
        Rate limits per step, rad.
    pe_decay : float, optional
        Profile rho of the prediction-error correction. Default 0.
    pe_gain : float, optional
        L = pe_gain I. Default 1.
    solver : str, optional
        QP solver of the MPCs. Default ``"daqp"``.
    S : array_like, optional
        Weight on the control moves.

    Returns
    -------
    dict
        Name -> controller, and ``"_lqr_gain"`` -> the :class:`LqrGain`.
    """
    mm = setup.mpc_model
    lq = lqr_gain(mm, Q, R)
    lim = dict(u_min=-np.asarray(u_max, float), u_max=np.asarray(u_max, float),
               du_min=-np.asarray(du_max, float), du_max=np.asarray(du_max, float))
    ctrls = {"no_gla": StateFeedback(mm, np.zeros_like(lq.K), name="none"),
             "lqr": StateFeedback(mm, lq.K, **lim)}
    common = dict(Qf=lq.X, terminal="state", S=S, solver=solver, **lim)
    ctrls["mpc"] = MpcController(mm, Np, Nu, Q, R, **common)
    ctrls["mpc_pe"] = MpcController(mm, Np, Nu, Q, R, L=pe_gain * np.eye(mm.n_states), pe_decay=pe_decay, **common)
    ctrls["mpc_pe_bias"] = MpcController(mm, Np, Nu, Q, R, L=pe_gain * np.eye(mm.n_states), pe_decay=1.0, **common)
    ctrls["_lqr_gain"] = lq
    return ctrls


def bending_stress_modal(aircraft, fraction: float) -> tuple[float, np.ndarray]:
    """Bending stress at the outer fibre of the right wing's spar tube per unit modal coordinate xi (Pa), at the
    inboard end of the element that starts at ``fraction`` of the semispan (0: the root, as
    ``aircraft.root_moment_modal / root_section_modulus``), tip-up bending positive; returns (station y, row).
    sigma = M r_o / I, M from the element's end forces (the beam model's own stiffness).

    Parameters
    ----------
    aircraft : aselib.aircraft.hale.structure.HaleAircraft
        The aircraft.
    fraction : float
        Station as a fraction of the semispan, in [0, 1).

    Returns
    -------
    y : float
        Spanwise station, m.
    row : numpy.ndarray, shape (n_modes,)
        Stress per unit modal coordinate, Pa.

    Raises
    ------
    ValueError
        For `fraction` outside [0, 1).
    """
    if not 0.0 <= fraction < 1.0:
        raise ValueError(f"fraction of the semispan must lie in [0, 1), got {fraction}")
    ac, beam = aircraft, aircraft.beam
    n_half = ac.root_node
    element = n_half + int(round(fraction * n_half))
    element = min(element, 2 * n_half - 1)
    probe_f = np.zeros(beam.n_dof)
    probe_f[6 * ac.tip_node + 2] = -1.0                      # unit upward tip force: fixes the sign convention
    free = np.setdiff1d(np.arange(beam.n_dof), np.r_[6 * n_half:6 * n_half + 6])
    probe = np.zeros(beam.n_dof)
    probe[free] = np.linalg.solve(ac.K[np.ix_(free, free)], probe_f[free])
    sign = np.sign(beam.element_end_forces(element, probe)[4])
    moment = np.array([sign * beam.element_end_forces(element, ac.modes.shapes[:, k])[4]
                       for k in range(ac.n_modes)])
    r0, t0 = ac.outer_radius[element], ac.wall[element]
    modulus = np.pi / 4 * (r0 ** 4 - (r0 - t0) ** 4) / r0
    y = float(beam.nodes[beam.elements[element][0], 1])
    return y, moment / modulus


@dataclass(frozen=True)
class GlaDesign:
    """The knobs of data/03_mpc_gla_design.yaml in SI (angles in rad, rates in rad/s).

    Attributes
    ----------
    speed : float
        Flight speed, m/s.
    altitude : float
        Altitude, m.
    plant_modes : int
        Wing modes of the plant.
    plant_aero : str
        Aerodynamics of the plant (``"jones"``).
    plant_gust_delay : bool
        Gust delay to the tail in the plant.
    model_modes : int
        Wing modes of the prediction model.
    model_aero : str
        Aerodynamics of the prediction model.
    dt : float
        Sample time, s.
    Np, Nu : int
        Prediction and control horizons, steps.
    Q : numpy.ndarray
        Weight on (load factor g, root stress MPa, pitch rad, altitude m).
    R : numpy.ndarray
        Weight on (elevator, aileron), rad.
    pe_gain : float
        Prediction-error gain.
    pe_decay : float
        Prediction-error profile rho.
    u_max : numpy.ndarray
        Position limits, rad.
    rate_max : numpy.ndarray
        Rate limits, rad/s.
    gust_amplitude : float
        Gust amplitude (1-cos) and Dryden sigma_w, m/s.
    gust_start : float
        Start of the 1-cos gust, s.
    discrete_duration : float
        Length of a 1-cos run, s.
    dryden_scale_length : float
        Dryden scale length, m.
    dryden_duration : float
        Length of a Dryden run, s.
    dryden_realisations : int
        Number of seeded realisations.
    crippled_elevator, crippled_aileron : float
        Effectiveness of the damaged surfaces, in [0, 1].
    tracked : tuple of str
        Tracked outputs, in the order of Q.
    """

    speed: float
    altitude: float
    plant_modes: int
    plant_aero: str
    plant_gust_delay: bool
    model_modes: int
    model_aero: str
    dt: float
    Np: int
    Nu: int
    Q: np.ndarray                 # on (load_factor [g], root_stress [MPa], pitch [rad], altitude [m])
    R: np.ndarray                 # on (elevator, aileron) [rad]
    pe_gain: float
    pe_decay: float
    u_max: np.ndarray             # rad
    rate_max: np.ndarray          # rad/s
    gust_amplitude: float
    gust_start: float
    discrete_duration: float
    dryden_scale_length: float
    dryden_duration: float
    dryden_realisations: int
    crippled_elevator: float
    crippled_aileron: float
    tracked: tuple = ("load_factor", "root_stress", "pitch", "altitude")

    def replace(self, **changes) -> "GlaDesign":
        """A copy with some knobs changed.

        Parameters
        ----------
        **changes
            New values by field name.

        Returns
        -------
        GlaDesign
            The copy.
        """
        from dataclasses import replace
        return replace(self, **changes)


def load_gla_design(path=DESIGN_FILE) -> GlaDesign:
    """Read the design data file (every knob with value, unit and source or assumption).

    Parameters
    ----------
    path : str or pathlib.Path, optional
        The design file; default :data:`DESIGN_FILE` (data/03_mpc_gla_design.yaml).

    Returns
    -------
    GlaDesign
        The knobs in SI.

    Raises
    ------
    aselib.datafile.DataFileError
        For a non-integer count or a missing model option.
    """
    from aselib.datafile import DataFileError, load_parameters

    p = load_parameters(path)
    ints = ("plant.n_modes", "prediction_model.n_modes", "horizons.prediction", "horizons.control",
            "gusts.dryden_realisations")
    for name in ints:
        if p.si(name) != int(p.si(name)):
            raise DataFileError(f"{path}: {name} must be an integer, got {p.si(name)}")
    for key in ("plant.aero", "prediction_model.aero", "plant.gust_delay"):
        if key not in p.extras:
            raise DataFileError(f"{path}: missing {key}")
    w = p.section("weights")
    a = p.section("actuators")
    return GlaDesign(
        speed=p.si("flight.speed"), altitude=p.si("flight.altitude"),
        plant_modes=int(p.si("plant.n_modes")), plant_aero=str(p.extras["plant.aero"]),
        plant_gust_delay=bool(p.extras["plant.gust_delay"]),
        model_modes=int(p.si("prediction_model.n_modes")), model_aero=str(p.extras["prediction_model.aero"]),
        dt=p.si("sampling.dt"), Np=int(p.si("horizons.prediction")), Nu=int(p.si("horizons.control")),
        Q=np.diag([w["load_factor"], w["root_stress"], w["pitch"], w["altitude"]]),
        R=np.diag([w["elevator"], w["aileron"]]), pe_gain=p.si("correction.gain"), pe_decay=p.si("correction.decay"),
        u_max=np.array([a["elevator_max"], a["aileron_max"]]),
        rate_max=np.array([a["elevator_rate_max"], a["aileron_rate_max"]]),
        gust_amplitude=p.si("gusts.amplitude"), gust_start=p.si("gusts.start"),
        discrete_duration=p.si("gusts.discrete_duration"), dryden_scale_length=p.si("gusts.dryden_scale_length"),
        dryden_duration=p.si("gusts.dryden_duration"), dryden_realisations=int(p.si("gusts.dryden_realisations")),
        crippled_elevator=p.si("crippled.elevator_effectiveness"),
        crippled_aileron=p.si("crippled.aileron_effectiveness"))


def design_controllers(setup: GlaSetup, design: GlaDesign, *, solver: str = "daqp") -> dict:
    """:func:`make_controllers` with the design's weights, horizons, limits and correction.

    Parameters
    ----------
    setup : GlaSetup
        Plant and prediction model.
    design : GlaDesign
        The design knobs.
    solver : str, optional
        QP solver. Default ``"daqp"``.

    Returns
    -------
    dict
        As :func:`make_controllers`.

    Raises
    ------
    ValueError
        If the setup tracks other outputs than the design weighs.
    """
    if setup.tracked != design.tracked:
        raise ValueError(f"the setup tracks {setup.tracked}, the design weights {design.tracked}")
    return make_controllers(setup, Q=design.Q, R=design.R, Np=design.Np, Nu=design.Nu, u_max=design.u_max,
                            du_max=design.rate_max * setup.dt, pe_decay=design.pe_decay, pe_gain=design.pe_gain,
                            solver=solver)


CONTROLLERS = ("no_gla", "lqr", "mpc", "mpc_pe", "mpc_pe_bias")


def build_setup_from_design(design: GlaDesign, plant_aircraft, model_aircraft) -> GlaSetup:
    """Plant and prediction model of the design at its flight condition (aircraft built once by the caller with
    ``make_hale_aircraft(n_modes=design.plant_modes)`` and ``(n_modes=design.model_modes)``).

    Parameters
    ----------
    design : GlaDesign
        The design knobs.
    plant_aircraft : aselib.aircraft.hale.structure.HaleAircraft
        Aircraft with the plant's modes.
    model_aircraft : aselib.aircraft.hale.structure.HaleAircraft
        Aircraft with the prediction model's modes.

    Returns
    -------
    GlaSetup
        The setup.
    """
    from aselib.aircraft.hale.model import build_hale_model

    plant = build_hale_model(design.speed, design.altitude, design.plant_modes, "unified", aircraft=plant_aircraft,
                             aero=design.plant_aero, gust_delay=design.plant_gust_delay)
    model = build_hale_model(design.speed, design.altitude, design.model_modes, "unified",
                             aircraft=model_aircraft, aero=design.model_aero, gust_delay=False)
    return build_gla_setup(plant, model, design.dt, tracked=design.tracked)


def one_minus_cosine_runs(setup: GlaSetup, controllers: dict, design: GlaDesign, durations, *,
                          plant_d=None, names=CONTROLLERS, preview_steps: int = 0) -> dict:
    """1-cos gusts of the design's amplitude and the given durations L_g (s): {(controller, L_g): GlaRun}.

    Parameters
    ----------
    setup : GlaSetup
        Plant and prediction model.
    controllers : dict
        Controllers by name (:func:`make_controllers`).
    design : GlaDesign
        The design knobs.
    durations : sequence of float
        1-cos gust durations L_g, s.
    plant_d : control.StateSpace, optional
        A plant replacing the setup's.
    names : sequence of str, optional
        Controllers to run. Default all.
    preview_steps : int, optional
        Gust samples told ahead. Default 0.

    Returns
    -------
    dict
        ``(controller, L_g)`` -> :class:`GlaRun`.
    """
    t = np.arange(int(round(design.discrete_duration / setup.dt))) * setup.dt
    runs = {}
    for Lg in durations:
        w = one_minus_cosine_gust(setup, design, Lg, t)
        for name in names:
            runs[(name, float(Lg))] = run_gla(setup, controllers[name], w, plant_d=plant_d,
                                              preview_steps=preview_steps)
    return runs


def one_minus_cosine_gust(setup: GlaSetup, design: GlaDesign, duration: float, t=None) -> np.ndarray:
    """The design's 1-cos gust of duration L_g (s) sampled at the setup's step (m/s).

    Parameters
    ----------
    setup : GlaSetup
        Plant and prediction model.
    design : GlaDesign
        The design knobs.
    duration : float
        Gust duration L_g, s.
    t : array_like, optional
        Sample times; default the design's run length at the setup's step.

    Returns
    -------
    numpy.ndarray
        Gust velocity per sample, m/s.
    """
    from aselib.dynamics.gusts import one_minus_cosine_gust_by_duration

    t = np.arange(int(round(design.discrete_duration / setup.dt))) * setup.dt if t is None else t
    return one_minus_cosine_gust_by_duration(t, design.gust_amplitude, duration, design.gust_start)


def stress_reductions(runs: dict, durations, names=None) -> dict:
    """Slide 44's table from :func:`one_minus_cosine_runs`: {(controller, L_g): % reduction of the peak
    incremental root stress relative to no GLA} for the controllers run (all but no GLA).

    Parameters
    ----------
    runs : dict
        As :func:`one_minus_cosine_runs` returns them (with ``no_gla``).
    durations : sequence of float
        1-cos gust durations L_g, s.
    names : sequence of str, optional
        Controllers; default all run but no GLA.

    Returns
    -------
    dict
        ``(controller, L_g)`` -> reduction, %.
    """
    table = {}
    for Lg in durations:
        ref = gla_metrics(runs[("no_gla", float(Lg))]).peak["root_stress"]
        run_names = [n for (n, d) in runs if d == float(Lg) and n != "no_gla"] if names is None else names
        for name in run_names:
            table[(name, float(Lg))] = stress_reduction(gla_metrics(runs[(name, float(Lg))]).peak["root_stress"],
                                                        ref)
    return table


def _mapped(mapper, func, cases) -> list:
    """``[func(c) for c in cases]`` through ``mapper(func, cases)`` when one is given (e.g.
    ``aselib.pipeline.sweep.map_cases``, which runs the independent cases in parallel and keeps their order)."""
    cases = list(cases)
    return [func(c) for c in cases] if mapper is None else list(mapper(func, cases))


def dryden_runs(setup: GlaSetup, controllers: dict, design: GlaDesign, *, names=CONTROLLERS, plant_d=None,
                sigma_w: float | None = None, preview_steps: int = 0, mapper=None) -> dict:
    """Seeded Dryden realisations (seeds 0..n-1, sigma_w = the design's gust amplitude unless given):
    {controller: [GlaRun per seed]}; ``preview_steps`` gust samples told ahead to the MPCs. Each controller flies
    all realisations in seed order; ``mapper(func, cases)`` (optional) maps that over the controllers.

    Parameters
    ----------
    setup : GlaSetup
        Plant and prediction model.
    controllers : dict
        Controllers by name (:func:`make_controllers`).
    design : GlaDesign
        The design knobs.
    names : sequence of str, optional
        Controllers to run. Default all.
    plant_d : control.StateSpace, optional
        A plant replacing the setup's.
    sigma_w : float, optional
        Gust intensity, m/s; default the design's amplitude.
    preview_steps : int, optional
        Gust samples told ahead. Default 0.
    mapper : callable, optional
        ``mapper(func, cases)`` mapping the independent cases in order (e.g. aselib.pipeline.sweep.map_cases, in
        parallel); a plain loop by default.

    Returns
    -------
    dict of str to list of GlaRun
        Controller -> one run per seed.
    """
    from aselib.dynamics.gusts import dryden_time_series

    sigma = design.gust_amplitude if sigma_w is None else sigma_w
    n = int(round(design.dryden_duration / setup.dt))
    gusts_ = [dryden_time_series(design.dryden_duration, setup.dt, design.speed, sigma, design.dryden_scale_length,
                                 seed).w[:n] for seed in range(design.dryden_realisations)]
    one = functools.partial(_dryden_case, setup, gusts_, plant_d, preview_steps)
    names = list(names)
    return dict(zip(names, _mapped(mapper, one, [controllers[name] for name in names])))


def _dryden_case(setup, gusts_, plant_d, preview_steps, controller) -> list:
    return [run_gla(setup, controller, g, plant_d=plant_d, preview_steps=preview_steps) for g in gusts_]


def input_weight_sweep(setup: GlaSetup, design: GlaDesign, scales, durations, *, solver: str = "daqp",
                       mapper=None) -> np.ndarray:
    """Slide-44 reductions with the input weight R scaled by each of ``scales``: array [scale, controller
    (lqr, mpc, mpc_pe, mpc_pe_bias), duration] in %. ``mapper(func, cases)`` (optional) maps over the scales.

    Parameters
    ----------
    setup : GlaSetup
        Plant and prediction model.
    design : GlaDesign
        The design knobs.
    scales : sequence of float
        Factors on R.
    durations : sequence of float
        1-cos gust durations L_g, s.
    solver : str, optional
        QP solver. Default ``"daqp"``.
    mapper : callable, optional
        ``mapper(func, cases)`` mapping the independent cases in order (e.g. aselib.pipeline.sweep.map_cases, in
        parallel); a plain loop by default.

    Returns
    -------
    numpy.ndarray, shape (len(scales), 4, len(durations))
        Reductions, %.
    """
    durations = [float(Lg) for Lg in durations]
    rows = _mapped(mapper, functools.partial(_input_weight_case, setup, design, durations, solver), scales)
    return np.array(rows, dtype=float).reshape(len(rows), len(CONTROLLERS) - 1, len(durations))


def _input_weight_case(setup, design, durations, solver, scale) -> list:
    ctrls = design_controllers(setup, design.replace(R=design.R * scale), solver=solver)
    red = stress_reductions(one_minus_cosine_runs(setup, ctrls, design, durations), durations)
    return [[red[(name, Lg)] for Lg in durations] for name in CONTROLLERS[1:]]


def spans(values, target: float) -> bool:
    """True when ``target`` lies within [min, max] of ``values`` (a sweep brackets the source's number).

    Parameters
    ----------
    values : array_like
        The swept values.
    target : float
        The source's number.

    Returns
    -------
    bool
        Whether min(values) <= target <= max(values).
    """
    values = np.asarray(values, float)
    return bool(values.min() <= target <= values.max())


def preview_sweep(setup: GlaSetup, controllers: dict, design: GlaDesign, previews, durations,
                  names=("mpc", "mpc_pe"), *, mapper=None) -> np.ndarray:
    """Slide-44 reductions (%) when the MPCs are told the next p gust samples, p in ``previews`` (0: none):
    array [preview, controller (``names``), duration]. The no-GLA reference does not depend on p.
    ``mapper(func, cases)`` (optional) maps over the previews.

    Parameters
    ----------
    setup : GlaSetup
        Plant and prediction model.
    controllers : dict
        Controllers by name (:func:`make_controllers`).
    design : GlaDesign
        The design knobs.
    previews : sequence of int
        Preview lengths p, samples.
    durations : sequence of float
        1-cos gust durations L_g, s.
    names : sequence of str, optional
        MPCs to run. Default ``("mpc", "mpc_pe")``.
    mapper : callable, optional
        ``mapper(func, cases)`` mapping the independent cases in order (e.g. aselib.pipeline.sweep.map_cases, in
        parallel); a plain loop by default.

    Returns
    -------
    numpy.ndarray, shape (len(previews), len(names), len(durations))
        Reductions, %.
    """
    durations = [float(Lg) for Lg in durations]
    names = tuple(names)
    ref = one_minus_cosine_runs(setup, controllers, design, durations, names=("no_gla",))
    used = {name: controllers[name] for name in names}
    rows = _mapped(mapper, functools.partial(_preview_case, setup, used, design, durations, names, ref), previews)
    return np.array(rows, dtype=float).reshape(len(rows), len(names), len(durations))


def _preview_case(setup, controllers, design, durations, names, ref, p) -> list:
    runs = {**ref, **one_minus_cosine_runs(setup, controllers, design, durations, names=names, preview_steps=p)}
    red = stress_reductions(runs, durations, names=names)
    return [[red[(name, Lg)] for Lg in durations] for name in names]


def crossing(x, y, target: float) -> float:
    """The first x at which the piecewise-linear curve y(x) reaches ``target`` (NaN if it never does): where a
    swept unknown meets the source's value.

    Parameters
    ----------
    x : array_like
        Swept values.
    y : array_like
        Curve values at `x`.
    target : float
        The value sought.

    Returns
    -------
    float
        The interpolated x, or NaN.
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    for i in range(len(x) - 1):
        lo, hi = sorted((y[i], y[i + 1]))
        if lo <= target <= hi:
            return float(x[i] if y[i + 1] == y[i] else x[i] + (target - y[i]) * (x[i + 1] - x[i]) / (y[i + 1] - y[i]))
    return float("nan")


@dataclass(frozen=True)
class DrydenStatistics:
    """Statistics over Dryden realisations of one controller: per-realisation RMS and peak arrays (realisation x
    signal, :data:`SIGNALS` order), their means (slide 46's 'average RMS and peak'), and the ratio of each RMS to the
    no-GLA RMS of the same realisation (mean and standard deviation over the realisations).

    Attributes
    ----------
    rms : numpy.ndarray, shape (n, 4)
        RMS per realisation and signal.
    peak : numpy.ndarray, shape (n, 4)
        Peak per realisation and signal.
    ratio_rms : numpy.ndarray, shape (n, 4)
        RMS over the reference's RMS on the same gust (NaN for the surfaces).
    n : int
        Number of realisations (property).
    """

    rms: np.ndarray
    peak: np.ndarray
    ratio_rms: np.ndarray          # realisation x signal: RMS / no-GLA RMS of the same gust (NaN for surfaces)

    @property
    def n(self) -> int:
        return self.rms.shape[0]

    def mean(self, kind: str, signal: str) -> float:
        """Mean over the realisations of one statistic of one signal.

        Parameters
        ----------
        kind : str
            ``"rms"``, ``"peak"`` or ``"ratio_rms"``.
        signal : str
            One of ``SIGNALS``.

        Returns
        -------
        float
            The mean.
        """
        return float(np.mean(getattr(self, kind)[:, SIGNALS.index(signal)]))

    def std(self, kind: str, signal: str) -> float:
        """Sample standard deviation over the realisations (ddof = 1).

        Parameters
        ----------
        kind : str
            ``"rms"``, ``"peak"`` or ``"ratio_rms"``.
        signal : str
            One of ``SIGNALS``.

        Returns
        -------
        float
            The standard deviation.
        """
        return float(np.std(getattr(self, kind)[:, SIGNALS.index(signal)], ddof=1))


def dryden_statistics(runs: dict, reference: str = "no_gla") -> dict:
    """{controller: DrydenStatistics} from :func:`dryden_runs` (all controllers flew the same realisations);
    ratios to the ``reference`` controller's RMS on the same realisation, for load factor and root stress.

    Parameters
    ----------
    runs : dict of str to list of GlaRun
        As :func:`dryden_runs` returns them.
    reference : str, optional
        The reference controller. Default ``"no_gla"``.

    Returns
    -------
    dict of str to DrydenStatistics
        Per controller.

    Raises
    ------
    ValueError
        If the reference was not run or a controller flew another number of realisations.
    """
    if reference not in runs:
        raise ValueError(f"the reference controller {reference!r} was not run (runs: {sorted(runs)})")
    ref = np.array([[gla_metrics(r).rms[s] for s in SIGNALS] for r in runs[reference]])
    stats = {}
    for name, rs in runs.items():
        if len(rs) != len(ref):
            raise ValueError(f"{name} flew {len(rs)} realisations, {reference} {len(ref)}")
        m = [gla_metrics(r) for r in rs]
        rms = np.array([[x.rms[s] for s in SIGNALS] for x in m])
        peak = np.array([[x.peak[s] for s in SIGNALS] for x in m])
        ratio = np.full_like(rms, np.nan)
        for s in ("load_factor", "root_stress"):
            i = SIGNALS.index(s)
            ratio[:, i] = rms[:, i] / ref[:, i]
        stats[name] = DrydenStatistics(rms, peak, ratio)
    return stats


@dataclass(frozen=True)
class StressReading:
    """One reading of a printed stress table (slides 46, 49): the stress values (MPa) it implies for each row, and
    what it predicts: peak / RMS per row and RMS stress per RMS g.

    Attributes
    ----------
    name : str
        ``"as_printed"`` or ``"pa_mantissa"``.
    rms_mpa : numpy.ndarray
        RMS stress per row, MPa.
    peak_mpa : numpy.ndarray
        Peak stress per row, MPa.
    peak_over_rms : numpy.ndarray
        Peak / RMS per row.
    mpa_per_g : numpy.ndarray
        RMS stress per RMS load factor, MPa/g.
    """

    name: str
    rms_mpa: np.ndarray
    peak_mpa: np.ndarray
    peak_over_rms: np.ndarray
    mpa_per_g: np.ndarray


def stress_readings(rms_printed, peak_printed, load_factor_rms) -> dict:
    """Two readings of a stress column printed as RMS and peak per row (numbers as printed, ``load_factor_rms`` the
    same rows' RMS load factor in g):

    * "as_printed": MPa as the column header says;
    * "pa_mantissa": every entry is the mantissa (in [1, 10)) of a value in Pa whose power of ten was lost in
      extraction (MATLAB prints 4.7404e+07): the RMS entries x 1e7 Pa, each peak at the smallest power of ten that
      makes it at least its row's RMS (x 1e7 or 1e8 Pa).

    A lost decimal digit of the four impossible peaks ("1.0166" for 10.166 MPa) gives the same peak/RMS as
    "pa_mantissa" and the stress per g of "as_printed"; the readings differ by the overall scale, which the stress per
    g decides against the talk's other slides.

    Parameters
    ----------
    rms_printed : array_like
        The RMS column as printed.
    peak_printed : array_like
        The peak column as printed.
    load_factor_rms : array_like
        RMS load factor of the same rows, g.

    Returns
    -------
    dict of str to StressReading
        The two readings.

    Raises
    ------
    ValueError
        For rows of different shapes, or a printed value outside [1, 10) (no mantissa reading).
    """
    rms, peak, n = (np.asarray(a, float) for a in (rms_printed, peak_printed, load_factor_rms))
    if not (rms.shape == peak.shape == n.shape):
        raise ValueError("rms, peak and load factor rows must have the same shape")
    out = {"as_printed": StressReading("as_printed", rms, peak, peak / rms, rms / n)}
    if np.any((rms < 1) | (rms >= 10) | (peak < 1) | (peak >= 10)):
        raise ValueError("the mantissa reading needs every printed stress in [1, 10)")
    rms_pa = rms * 1e7
    peak_pa = np.where(peak * 1e7 >= rms_pa, peak * 1e7, peak * 1e8)
    out["pa_mantissa"] = StressReading("pa_mantissa", rms_pa / 1e6, peak_pa / 1e6, peak_pa / rms_pa, rms_pa / 1e6 / n)
    return out


def run_gla_nonlinear(setup: GlaSetup, controller, gust, plant, *, substeps: int = 8,
                      preview_steps: int = 0) -> GlaRun:
    """:func:`run_gla` on the unified *nonlinear* plant ``plant``
    (:func:`aselib.aircraft.hale.nonlinear.nonlinear_plant` of the setup's plant aircraft and flight condition, same
    state layout as ``setup.plant``): the controller measures state_map (x - x_trim) at each sample, its move and
    the gust sample are held over the step (zero-order hold, as in the discrete linear plant) and the plant is
    integrated by ROS2 with ``substeps`` steps per sample.
    Outputs are increments about trim, controls increments about the trim elevator.

    Parameters
    ----------
    setup : GlaSetup
        Plant and prediction model.
    controller : aselib.control.mpc.MpcController or StateFeedback
        The controller.
    gust : array_like, shape (N,)
        Gust samples, m/s.
    plant : aselib.aircraft.hale.nonlinear.NonlinearHale
        The nonlinear plant.
    substeps : int, optional
        ROS2 steps per sample. Default 8.
    preview_steps : int, optional
        Gust samples told ahead to an MPC. Default 0.

    Returns
    -------
    GlaRun
        The response (states as increments about trim).

    Raises
    ------
    ValueError
        If the plant's states differ from the setup's plant.
    FloatingPointError
        If the state becomes non-finite.
    """
    from aselib.aircraft.hale.nonlinear import integrate_held

    if plant.state_names != setup.plant.state_names:
        raise ValueError("the nonlinear plant's states differ from the setup's plant (build it from the same "
                         "aircraft, aero model and gust delay)")
    gust = np.asarray(gust, float).ravel()
    n = len(gust)
    p = preview_steps if isinstance(controller, MpcController) else 0
    step_x = integrate_held(plant, setup.dt, substeps)
    x = plant.x_trim.copy()
    xs, us, ys = np.zeros((n, len(x))), np.zeros((n, 2)), np.zeros((n, len(plant.output_names)))
    times, iters = np.zeros(n), np.zeros(n, dtype=int)
    controller.reset()
    for k in range(n):
        W = None
        if p:
            W = np.zeros((controller.Np + 1, 1))
            idx = np.minimum(np.arange(k, k + p), n - 1)
            W[:p, 0] = gust[idx]
        s = controller.step(setup.state_map @ (x - plant.x_trim), w_preview=W)
        u_abs = plant.u_trim + np.r_[s.u, gust[k]]
        xs[k], us[k], ys[k] = x, s.u, plant.outputs(x, u_abs)
        times[k], iters[k] = s.solve_time, s.iterations
        x = step_x(x, u_abs)
        if not np.all(np.isfinite(x)):
            raise FloatingPointError(f"the nonlinear closed loop diverged at step {k}")
    t = np.arange(n) * setup.dt
    return GlaRun(t, gust, us, ys, xs - plant.x_trim, list(plant.output_names), list(plant.state_names), times, iters)


def variance_share_below(signal, dt: float, f_cut: float, *, segment: int = 512) -> float:
    """Share of the variance of ``signal`` (sampled every ``dt`` s) at frequencies below ``f_cut`` (Hz), from its
    Welch power spectral density (Hann segments of ``segment`` samples): where a turbulence response lives.

    Parameters
    ----------
    signal : array_like
        The samples.
    dt : float
        Sample time, s; positive.
    f_cut : float
        Cut-off frequency, Hz; positive.
    segment : int, optional
        Welch segment length, samples. Default 512.

    Returns
    -------
    float
        The share, in [0, 1].

    Raises
    ------
    ValueError
        If `f_cut` or `dt` is not positive.
    """
    from scipy.signal import welch

    x = np.asarray(signal, float)
    if not (f_cut > 0 and dt > 0):
        raise ValueError(f"f_cut and dt must be positive, got {f_cut}, {dt}")
    f, P = welch(x - x.mean(), fs=1.0 / dt, nperseg=min(segment, len(x)))
    return float(P[f < f_cut].sum() / P.sum())
