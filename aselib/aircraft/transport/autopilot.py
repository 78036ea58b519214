"""Altitude-hold and heading-hold autopilots of a jet transport: design on the linear model (python-control),
verification on the nonlinear 6-DOF model (notebook 08, talk slides 96-98).

Control laws (deviations from trim; the nonlinear version adds the saturations):

* pitch attitude (inner):  de_c = de0 + k_theta (theta - theta_c) + k_q q
* climb rate (middle, PI):  theta_c = theta0 + k_hdot e + ki_hdot int e,  e = hdot_c - hdot,  |theta_c - theta0| <= 8 deg
* altitude (outer):         hdot_c = sat(k_h (h_c - h), +-hdot_max)   (a steady climb at hdot_max, then capture)
* auto-throttle (PI):       n_c = n0 + k_V (V_c - V) + ki_V int (V_c - V)   (true airspeed held)
* bank angle (inner):       da_c = k_phi (phi_c - phi) - k_p p
* heading (outer):          phi_c = sat(k_psi wrap(psi_c - psi), +-phi_max)
* yaw damper + turn coordination: dr_c = k_r wo(r - r_turn) - k_beta beta, with washout wo(s) = s tau_w / (1 + s tau_w)
  and r_turn = g sin(phi) cos(theta) / V, the body yaw rate of a coordinated turn.

Design (:func:`design_autopilot`): successive loop closure from the inner loops out; each proportional gain is set so
that its loop, broken at that gain with the inner loops closed, crosses over at a chosen frequency (PD and PI zeros
at fixed ratios of it), the yaw-damper gain by a one-dimensional search for the Dutch-roll damping. Margins are then
evaluated for every loop broken at the plant input with *all* other loops closed.

Requirements (talk slide 96): overshoot <= 10 %, steady-state error <= 5 %, measured on the nonlinear response as
:func:`step_metrics` defines.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np
from scipy.integrate import solve_ivp

from aselib.aircraft.transport.six_dof import IX, AircraftModel, EnvelopeError, Linearization, SixDofTrim, check_altitude_command
from aselib.control.block_diagram import Diagram
from aselib.dynamics.atmosphere import G0, isa

DEG = math.pi / 180


@dataclass(frozen=True)
class AutopilotGains:
    """Gains (SI, rad) of the control laws in the module docstring.

    Attributes
    ----------
    k_theta, k_q : float
        Pitch-attitude gain (rad/rad) and pitch-rate gain (rad per rad/s).
    k_hdot, ki_hdot : float
        Climb-rate PI gains (rad per m/s, rad per m).
    k_h : float
        Altitude gain, 1/s.
    hdot_max : float
        Climb-rate limit, m/s.
    k_V, ki_V : float
        Auto-throttle PI gains (per m/s, per m).
    k_phi, k_p : float
        Bank-angle gain (rad/rad) and roll-rate gain (rad per rad/s).
    k_psi : float
        Heading gain, rad/rad.
    phi_max : float
        Bank limit, rad.
    k_r : float
        Yaw-damper gain, rad per rad/s.
    washout_tau : float
        Washout time constant, s.
    k_beta : float
        Sideslip gain of the turn coordination, rad/rad.
    theta_authority : float
        Limit of |theta_c - theta0|, rad. Default 8 deg.
    """

    k_theta: float
    k_q: float
    k_hdot: float
    ki_hdot: float
    k_h: float
    hdot_max: float
    k_V: float
    ki_V: float
    k_phi: float
    k_p: float
    k_psi: float
    phi_max: float
    k_r: float
    washout_tau: float
    k_beta: float
    theta_authority: float = 8 * DEG


@dataclass(frozen=True)
class DesignTargets:
    """Crossover frequencies [rad/s] and zero ratios of the successive loop closure.

    Attributes
    ----------
    pitch_crossover : float
        Pitch loop crossover, rad/s. Default 1.5.
    pitch_lead : float
        k_q / k_theta, s. Default 0.7.
    hdot_crossover : float
        Climb-rate loop crossover, rad/s. Default 0.5.
    hdot_pi_ratio : float
        PI zero ki / k as a fraction of the crossover. Default 0.2.
    altitude_crossover : float
        Altitude loop crossover, rad/s. Default 0.12.
    speed_crossover : float
        Auto-throttle crossover, rad/s. Default 0.15.
    speed_pi_ratio : float
        Its PI zero as a fraction of the crossover. Default 0.25.
    roll_crossover : float
        Bank loop crossover, rad/s. Default 1.2.
    roll_lead : float
        k_p / k_phi, s. Default 0.5.
    heading_crossover : float
        Heading loop crossover, rad/s. Default 0.12.
    dutch_roll_damping : float
        Target damping ratio of the yaw-damper search. Default 0.5.
    washout_tau : float
        Washout time constant, s. Default 2.
    k_beta : float
        Sideslip gain, rad/rad. Default 0.5.
    hdot_max : float
        Climb-rate limit, m/s. Default 600 ft/min.
    phi_max : float
        Bank limit, rad. Default 25 deg.
    """

    pitch_crossover: float = 1.5
    pitch_lead: float = 0.7          # k_q / k_theta [s]
    hdot_crossover: float = 0.5
    hdot_pi_ratio: float = 0.2       # PI zero ki / k as a fraction of the crossover
    altitude_crossover: float = 0.12
    speed_crossover: float = 0.15
    speed_pi_ratio: float = 0.25
    roll_crossover: float = 1.2
    roll_lead: float = 0.5           # k_p / k_phi [s]
    heading_crossover: float = 0.12
    dutch_roll_damping: float = 0.5  # target of the yaw-damper search
    washout_tau: float = 2.0
    k_beta: float = 0.5
    hdot_max: float = 600 * 0.3048 / 60
    phi_max: float = 25 * DEG


@dataclass(frozen=True)
class LoopMargins:
    """Margins of one loop broken at a plant input, all other loops closed.

    Attributes
    ----------
    name : str
        The loop.
    gain_margin_db : float
        Gain margin, dB (negative for a conditionally stable loop; inf if no phase crossover).
    phase_margin_deg : float
        Phase margin, deg (inf if no gain crossover).
    crossover : float
        Gain-crossover frequency, rad/s (NaN if none).
    delay_margin : float
        Phase margin / crossover, s (inf without crossover).
    """

    name: str
    gain_margin_db: float
    phase_margin_deg: float
    crossover: float

    @property
    def delay_margin(self) -> float:
        return math.radians(self.phase_margin_deg) / self.crossover if self.crossover > 0 else math.inf


@dataclass
class AutopilotDesign:
    """Result of :func:`design_autopilot`.

    Attributes
    ----------
    gains : AutopilotGains
        The designed gains.
    targets : DesignTargets
        The targets used.
    margins : list of LoopMargins
        Margins of the elevator, throttle, aileron and rudder loops.
    loops : dict of str to control.StateSpace
        Plant input name to its loop transfer (all other loops closed).
    closed_loop_poles : numpy.ndarray or None
        Poles of the linear closed loop, 1/s.
    """
    gains: AutopilotGains
    targets: DesignTargets
    margins: list[LoopMargins]
    loops: dict = field(default_factory=dict)     # name -> python-control loop transfer (all other loops closed)
    closed_loop_poles: np.ndarray | None = None


# ---------------------------------------------------------------------------------------------------------------
# Linear closed loop
# ---------------------------------------------------------------------------------------------------------------
def _controller_blocks(g: AutopilotGains, V0: float, theta0: float, opened: str | None = None):
    """python-control blocks of the linear control laws; `opened` renames one plant input to break that loop."""
    import control as ct

    blocks = [
        ct.ss([], [], [], [[g.k_theta, g.k_q, -g.k_theta]], inputs=["theta", "q", "theta_c"], outputs=["de_cmd"]),
        ct.ss([[0.0]], [[1.0, -1.0]], [[g.ki_hdot]], [[g.k_hdot, -g.k_hdot]], inputs=["hdot_c", "hdot"],
              outputs=["theta_c"]),
        ct.ss([], [], [], [[g.k_h, -g.k_h]], inputs=["h_c", "h"], outputs=["hdot_c"]),
        ct.ss([[0.0]], [[1.0, -1.0]], [[g.ki_V]], [[g.k_V, -g.k_V]], inputs=["V_c", "V"], outputs=["n_cmd"]),
        ct.ss([], [], [], [[g.k_phi, -g.k_phi, -g.k_p]], inputs=["phi_c", "phi", "p"], outputs=["da_cmd"]),
        ct.ss([], [], [], [[g.k_psi, -g.k_psi]], inputs=["psi_c", "psi"], outputs=["phi_c"]),
        # washout on r - (g/V) cos(theta0) phi, minus k_beta beta
        ct.ss([[-1.0 / g.washout_tau]], [[-1.0 / g.washout_tau, G0 * math.cos(theta0) / V0 / g.washout_tau, 0.0]],
              [[g.k_r]], [[g.k_r, -g.k_r * G0 * math.cos(theta0) / V0, -g.k_beta]], inputs=["r", "phi", "beta"],
              outputs=["dr_cmd"]),
    ]
    return blocks


def _plant(lin: Linearization, opened: str | None = None):
    import control as ct

    names = {"de_c": "de_cmd", "da_c": "da_cmd", "dr_c": "dr_cmd", "n_c": "n_cmd"}
    if opened is not None:
        names[opened] = opened + "_open"
    P = lin.ss
    keep = [i for i, s in enumerate(P.state_labels) if s not in ("x_N", "y_E")]  # position: no feedback on it
    return ct.ss(P.A[np.ix_(keep, keep)], P.B[keep], P.C[:, keep], P.D,
                 inputs=[names[k] for k in ("de_c", "da_c", "dr_c", "n_c")], outputs=list(P.output_labels),
                 states=[P.state_labels[i] for i in keep])


def closed_loop(lin: Linearization, gains: AutopilotGains, *, opened: str | None = None):
    """Linear closed loop from [h_c, V_c, psi_c] (and the opened plant input, if any) to the outputs (+ commands).

    Parameters
    ----------
    lin : aselib.aircraft.transport.six_dof.Linearization
        Linearisation of the 6-DOF model about a trim.
    gains : AutopilotGains
        The gains.
    opened : {None, "de_c", "da_c", "dr_c", "n_c"}, optional
        A plant input to break: it becomes an extra input ``<name>_open``, and the controller's command to it an
        extra output.

    Returns
    -------
    control.StateSpace
        The interconnection (python-control ``interconnect`` of linear blocks: a ``LinearICSystem``).
    """
    import control as ct

    tr = lin.trim
    blocks = [_plant(lin, opened)] + _controller_blocks(gains, tr.V, tr.alpha + tr.gamma)
    inputs = ["h_c", "V_c", "psi_c"]
    outputs = list(lin.ss.output_labels)
    if opened is not None:
        inputs.append(opened + "_open")
        outputs.append({"de_c": "de_cmd", "da_c": "da_cmd", "dr_c": "dr_cmd", "n_c": "n_cmd"}[opened])
    return ct.interconnect(blocks, inplist=inputs, outlist=outputs, check_unused=False)


def loop_transfer(lin: Linearization, gains: AutopilotGains, plant_input: str):
    """L(s) broken at one plant input (de_c, da_c, dr_c, n_c) with all other loops closed; negative-feedback sign.

    Parameters
    ----------
    lin : aselib.aircraft.transport.six_dof.Linearization
        Linearisation of the 6-DOF model about a trim.
    gains : AutopilotGains
        The gains.
    plant_input : {"de_c", "da_c", "dr_c", "n_c"}
        Where the loop is broken.

    Returns
    -------
    control.StateSpace
        The SISO loop transfer L(s).
    """
    sys = closed_loop(lin, gains, opened=plant_input)
    n_in, n_out = sys.ninputs, sys.noutputs
    import control as ct

    siso = ct.ss(sys.A, sys.B[:, n_in - 1:n_in], sys.C[n_out - 1:n_out, :], sys.D[n_out - 1:n_out, n_in - 1:n_in])
    return -siso


def _margins(name, L, w_min: float = 1e-3, w_max: float = 1e2, n: int = 4000) -> LoopMargins:
    """Gain and phase margins of a loop L(s) evaluated on a frequency grid [w_min, w_max] rad/s.

    Phase margin: the smallest 180 + angle(L) (taken in (-180, 180]) over the gain crossovers |L| = 1. Gain margin:
    over the phase crossovers angle(L) = -180 (mod 360), the -20 log10 |L| of smallest magnitude (positive: the gain
    may rise by that much; negative: a conditionally stable loop that may not fall by that much); inf if none.
    """
    w = np.logspace(math.log10(w_min), math.log10(w_max), n)
    resp = np.array([complex(L(1j * wi)) for wi in w])
    mag = np.abs(resp)
    ph = np.unwrap(np.angle(resp))
    pm, wc = math.inf, math.nan
    for i in np.nonzero(np.diff(np.sign(mag - 1.0)))[0]:
        f = (1.0 - mag[i]) / (mag[i + 1] - mag[i])
        phase = ph[i] + f * (ph[i + 1] - ph[i])
        margin = 180.0 + math.degrees((phase + math.pi) % (2 * math.pi) - math.pi)
        if margin < pm:
            pm, wc = margin, float(w[i] + f * (w[i + 1] - w[i]))
    gm = math.inf
    shifted = (ph + math.pi) / (2 * math.pi)
    for i in np.nonzero(np.floor(shifted[:-1]) != np.floor(shifted[1:]))[0]:
        db = -20 * math.log10(0.5 * (mag[i] + mag[i + 1]))
        if abs(db) < abs(gm):
            gm = db
    return LoopMargins(name, gm, pm, wc)


def _gain_for_crossover(make_L, wc: float) -> float:
    """Scale k so that |L_k(j wc)| = 1, for a loop linear in k (L_k = k L_1)."""
    L1 = make_L(1.0)
    mag = abs(complex(L1(1j * wc)))
    if not np.isfinite(mag) or mag == 0:
        raise ValueError(f"loop has no gain at {wc} rad/s")
    return 1.0 / mag


def design_autopilot(lin: Linearization, targets: DesignTargets = DesignTargets()) -> AutopilotDesign:
    """Successive loop closure (module docstring) on the linearisation `lin`; returns gains, margins and loops.

    Parameters
    ----------
    lin : aselib.aircraft.transport.six_dof.Linearization
        Linearisation of the 6-DOF model about a trim.
    targets : DesignTargets, optional
        Crossovers and ratios. Default ``DesignTargets()``.

    Returns
    -------
    AutopilotDesign
        Gains, the margins of every loop, the loop transfers and the closed-loop poles.

    Raises
    ------
    ValueError
        If a loop has no gain at its target crossover, or no Dutch-roll pole is found.
    """
    t = targets
    big = dict(k_theta=0.0, k_q=0.0, k_hdot=0.0, ki_hdot=0.0, k_h=0.0, hdot_max=t.hdot_max, k_V=0.0, ki_V=0.0,
               k_phi=0.0, k_p=0.0, k_psi=0.0, phi_max=t.phi_max, k_r=0.0, washout_tau=t.washout_tau, k_beta=0.0)
    g = AutopilotGains(**big)

    def L_at(gains, plant_input):
        return loop_transfer(lin, gains, plant_input)

    # 1. pitch attitude with pitch-rate lead
    k = _gain_for_crossover(lambda s: L_at(replace(g, k_theta=s, k_q=s * t.pitch_lead), "de_c"), t.pitch_crossover)
    g = replace(g, k_theta=k, k_q=k * t.pitch_lead)
    # 2. yaw damper (before the roll loop): 1-D search of k_r for the Dutch-roll damping
    g = replace(g, k_beta=t.k_beta)
    g = replace(g, k_r=_yaw_damper_gain(lin, g, t.dutch_roll_damping))
    # 3. bank angle with roll-rate lead
    k = _gain_for_crossover(lambda s: L_at(replace(g, k_phi=s, k_p=s * t.roll_lead), "da_c"), t.roll_crossover)
    g = replace(g, k_phi=k, k_p=k * t.roll_lead)
    # 4. climb rate PI, 5. altitude, 6. auto-throttle PI, 7. heading: each broken at its own gain
    k = _gain_at_command(lin, g, "k_hdot", "ki_hdot", t.hdot_pi_ratio * t.hdot_crossover, t.hdot_crossover)
    g = replace(g, k_hdot=k, ki_hdot=k * t.hdot_pi_ratio * t.hdot_crossover)
    g = replace(g, k_h=_gain_at_command(lin, g, "k_h", None, 0.0, t.altitude_crossover))
    k = _gain_at_command(lin, g, "k_V", "ki_V", t.speed_pi_ratio * t.speed_crossover, t.speed_crossover)
    g = replace(g, k_V=k, ki_V=k * t.speed_pi_ratio * t.speed_crossover)
    g = replace(g, k_psi=_gain_at_command(lin, g, "k_psi", None, 0.0, t.heading_crossover))

    margins = []
    loops = {}
    for name, plant_input in (("elevator (pitch, climb rate, altitude)", "de_c"), ("throttle (auto-throttle)", "n_c"),
                              ("aileron (bank, heading)", "da_c"), ("rudder (yaw damper)", "dr_c")):
        L = L_at(g, plant_input)
        loops[plant_input] = L
        margins.append(_margins(name, L))
    cl = closed_loop(lin, g)
    return AutopilotDesign(g, t, margins, loops, np.linalg.eigvals(cl.A))


def dutch_roll_pole(A: np.ndarray) -> complex:
    """The Dutch-roll pole of a closed loop whose first 14 states are the plant's (x_N, y_E removed).

    The oscillatory pole (imaginary part above 0.05 rad/s) whose eigenvector is dominated by sideslip velocity and
    yaw rate (v / V and r against w / V and q).

    Parameters
    ----------
    A : numpy.ndarray
        Closed-loop state matrix.

    Returns
    -------
    complex
        The pole (positive imaginary part), 1/s.

    Raises
    ------
    ValueError
        If no oscillatory mode is dominated by v and r.
    """
    lam, vec = np.linalg.eig(A)
    best, score = None, 0.0
    for k, p in enumerate(lam):
        if p.imag <= 0.05:
            continue
        e = vec[:, k]
        j = {k: IX[k] - 2 for k in ("u", "v", "w", "q", "r")}  # plant states without x_N, y_E come first
        lat = abs(e[j["v"]]) / 200 + abs(e[j["r"]])
        lon = abs(e[j["w"]]) / 200 + abs(e[j["q"]]) + abs(e[j["u"]]) / 200
        ratio = lat / (lon + 1e-30)
        if ratio > 1 and lat > score:
            best, score = p, lat
    if best is None:
        raise ValueError("no Dutch-roll pole found (no oscillatory mode dominated by v and r)")
    return complex(best)


def _yaw_damper_gain(lin, g, zeta_target):
    """Smallest k_r in [0, 4] giving the Dutch roll at least `zeta_target` (the most damped one otherwise)."""
    best = None
    for k_r in np.linspace(0.0, 4.0, 81):
        p = dutch_roll_pole(closed_loop(lin, replace(g, k_r=k_r)).A)
        zeta = -p.real / abs(p)
        if zeta >= zeta_target:
            return float(k_r)
        if best is None or zeta > best[1]:
            best = (float(k_r), zeta)
    return best[0]


def _gain_at_command(lin, g, kname, kiname, zero, wc):
    """Gain k for crossover wc of the loop broken at the output of the law owning `kname` (PI zero at `zero`)."""
    def with_k(k):
        changes = {kname: k}
        if kiname:
            changes[kiname] = k * zero
        return replace(g, **changes)

    return _gain_for_crossover(lambda k: _outer_loop(lin, with_k(k), kname), wc)


def _outer_loop(lin, g, kname):
    """Loop transfer of an outer loop, broken at its own law's output (inner loops closed, itself and outer open)."""
    import control as ct

    tr = lin.trim
    opened = {"k_hdot": ("theta_c", "hdot"), "k_h": ("hdot_c", "h"), "k_V": ("n_cmd", "V"),
              "k_psi": ("phi_c", "psi")}[kname]
    # Remove the law that produces `opened[0]` (and the laws outside it) from the blocks, feed opened[0] in.
    zero = {"k_hdot": dict(k_hdot=0.0, ki_hdot=0.0, k_h=0.0), "k_h": dict(k_h=0.0), "k_V": dict(k_V=0.0, ki_V=0.0),
            "k_psi": dict(k_psi=0.0)}[kname]
    g_open = replace(g, **zero)
    blocks = [_plant(lin)] + _controller_blocks(g_open, tr.V, tr.alpha + tr.gamma)
    # The block producing the opened signal is replaced by an external input of the same name.
    producer = {"theta_c": 1, "hdot_c": 2, "n_cmd": 3, "phi_c": 5}[opened[0]]
    del blocks[producer + 1]
    inner = ct.interconnect(blocks, inplist=[opened[0]], outlist=[opened[1]], check_unused=False)
    law = _controller_blocks(g, tr.V, tr.alpha + tr.gamma)[producer]
    # The law's transfer from its measured input (negative sign) to its output.
    meas_index = list(law.input_labels).index(opened[1])
    C = ct.ss(law.A, law.B[:, meas_index:meas_index + 1], law.C, law.D[:, meas_index:meas_index + 1])
    return -(C * inner)


# ---------------------------------------------------------------------------------------------------------------
# Nonlinear closed-loop simulation
# ---------------------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Manoeuvre:
    """Commands: altitude [m], heading change [rad], both applied at t_start; true airspeed held at trim.

    Attributes
    ----------
    altitude : float
        Commanded altitude, m.
    heading_change : float
        Heading change, rad, |change| < pi. Default 0.
    t_start : float
        Time the commands are applied, s. Default 5.

    Raises
    ------
    aselib.aircraft.transport.six_dof.EnvelopeError
        On construction, for non-finite commands or a heading change of 180 deg or more.
    """

    altitude: float
    heading_change: float = 0.0
    t_start: float = 5.0

    def __post_init__(self):
        if not all(math.isfinite(v) for v in (self.altitude, self.heading_change, self.t_start)):
            raise EnvelopeError(f"manoeuvre commands must be finite, got {self}")
        if abs(self.heading_change) >= math.pi:
            raise EnvelopeError("a heading change of 180 deg or more cannot be flown by a heading hold (it turns "
                                "the short way); validate turns with heading_command")


@dataclass(frozen=True)
class ClosedLoopResponse:
    """Nonlinear closed-loop time histories (SI, rad).

    Attributes
    ----------
    t : numpy.ndarray
        Output times, s.
    h, hdot : numpy.ndarray
        Altitude (m) and climb rate (m/s).
    V : numpy.ndarray
        True airspeed, m/s.
    alpha, beta, phi, theta, psi : numpy.ndarray
        Aerodynamic and Euler angles, rad.
    elevator, aileron, rudder : numpy.ndarray
        Surface positions, rad.
    throttle : numpy.ndarray
        Engine power fraction.
    h_command, psi_command : float
        Final altitude (m) and heading (rad) commands.
    h0, psi0 : float
        Trim altitude (m) and heading (rad).
    nfev : int
        Right-hand-side evaluations.
    """

    t: np.ndarray
    h: np.ndarray
    hdot: np.ndarray
    V: np.ndarray
    alpha: np.ndarray
    beta: np.ndarray
    phi: np.ndarray
    theta: np.ndarray
    psi: np.ndarray
    elevator: np.ndarray
    aileron: np.ndarray
    rudder: np.ndarray
    throttle: np.ndarray
    h_command: float
    psi_command: float
    h0: float
    psi0: float
    nfev: int


def heading_command(psi0: float, turn: float, *, V: float, bank_limit: float, turn_rate: float | None = None,
                    max_bank: float = 30 * DEG) -> float:
    """Validated heading command psi0 + turn [rad] for a turn the aircraft can fly.

    Parameters
    ----------
    psi0 : float
        Current heading, rad.
    turn : float
        Heading change, rad, |turn| < pi.
    V : float
        True airspeed, m/s.
    bank_limit : float
        Bank limit of the heading hold, rad, in (0, max_bank].
    turn_rate : float, optional
        A requested turn rate, rad/s, checked against the bank limit (phi = atan(V chi' / g)).
    max_bank : float, optional
        Airline autopilot bank limit, rad. Default 30 deg.

    Returns
    -------
    float
        psi0 + turn, rad.

    Raises
    ------
    aselib.aircraft.transport.six_dof.EnvelopeError
        When an input is not finite, the turn is 180 deg or more (a heading hold turns the short way, so the request
        would be flown in the other direction), the bank limit is outside (0, max_bank], or the requested turn rate
        needs more bank than the limit.
    """
    for name, val in (("turn", turn), ("bank_limit", bank_limit), ("psi0", psi0)):
        if not math.isfinite(val):
            raise EnvelopeError(f"{name} must be finite, got {val!r}")
    if abs(turn) >= math.pi:
        raise EnvelopeError(f"a heading change of {math.degrees(turn):.0f} deg cannot be commanded to a heading "
                            "hold: it turns the short way (|turn| must be < 180 deg; split the turn)")
    if not 0 < bank_limit <= max_bank:
        raise EnvelopeError(f"bank limit {math.degrees(bank_limit):.1f} deg outside (0, {math.degrees(max_bank):.0f}] "
                            "deg")
    if turn_rate is not None:
        need = math.atan(V * abs(turn_rate) / G0)
        if need > bank_limit:
            raise EnvelopeError(f"a turn rate of {math.degrees(turn_rate):.2f} deg/s at {V:.0f} m/s needs "
                                f"{math.degrees(need):.1f} deg of bank, above the {math.degrees(bank_limit):.0f} deg "
                                "limit")
    return psi0 + turn


def _wrap(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


class ClosedLoop:
    """Nonlinear model + autopilot: state = 16 plant states + [int hdot error, int V error, washout].

    Parameters
    ----------
    model : aselib.aircraft.transport.six_dof.AircraftModel
        The nonlinear model.
    trim : aselib.aircraft.transport.six_dof.SixDofTrim
        The trim the laws are written about.
    gains : AutopilotGains
        The gains.
    manoeuvre : Manoeuvre
        The commands.
    """

    def __init__(self, model: AircraftModel, trim: SixDofTrim, gains: AutopilotGains, manoeuvre: Manoeuvre):
        self.m, self.tr, self.g, self.man = model, trim, gains, manoeuvre
        self.psi_c = trim.x0[IX["psi"]] + manoeuvre.heading_change

    def commands(self, t):
        """Altitude and heading commands at time t (trim values before the manoeuvre starts).

        Parameters
        ----------
        t : float
            Time, s.

        Returns
        -------
        h_c : float
            Altitude command, m.
        psi_c : float
            Heading command, rad.
        """
        if t < self.man.t_start:
            return self.tr.altitude, self.tr.x0[IX["psi"]]
        return self.man.altitude, self.psi_c

    def control(self, t, x, xc):
        """The control laws of the module docstring, with saturations and anti-windup.

        Parameters
        ----------
        t : float
            Time, s.
        x : numpy.ndarray, shape (16,)
            Plant state.
        xc : numpy.ndarray, shape (3,)
            Controller states [int hdot error, int V error, washout].

        Returns
        -------
        u : numpy.ndarray, shape (4,)
            Commands [de_c, da_c, dr_c, n_c].
        xc_dot : numpy.ndarray, shape (3,)
            Controller state rates (an integrator frozen while its law saturates).
        """
        g, tr = self.g, self.tr
        y = self.m.outputs(x)
        V, beta, h, hdot, phi, theta, psi, p, q, r = y[0], y[2], y[3], y[4], y[5], y[6], y[7], y[8], y[9], y[10]
        h_c, psi_c = self.commands(t)
        theta0 = tr.alpha + tr.gamma
        hdot_c = min(max(g.k_h * (h_c - h), -g.hdot_max), g.hdot_max)
        e = hdot_c - hdot
        dtheta = g.k_hdot * e + g.ki_hdot * xc[0]
        theta_c = theta0 + min(max(dtheta, -g.theta_authority), g.theta_authority)
        de = tr.elevator + g.k_theta * (theta - theta_c) + g.k_q * q
        n = tr.throttle + g.k_V * (tr.V - V) + g.ki_V * xc[1]
        phi_c = min(max(g.k_psi * _wrap(psi_c - psi), -g.phi_max), g.phi_max)
        da = g.k_phi * (phi_c - phi) - g.k_p * p
        r_err = r - G0 * math.sin(phi) * math.cos(theta) / V
        hp = r_err - xc[2]
        dr = g.k_r * hp - g.k_beta * beta
        # anti-windup: freeze an integrator while its law saturates
        int_e = 0.0 if abs(dtheta) >= g.theta_authority and e * dtheta > 0 else e
        n_lim = self.m.data.propulsion
        int_v = tr.V - V
        if (n >= 1.0 and int_v > 0) or (n <= n_lim.throttle_min and int_v < 0):
            int_v = 0.0
        return np.array([de, da, dr, n]), np.array([int_e, int_v, hp / g.washout_tau])

    def derivative(self, t, z):
        """Rate of the closed-loop state [plant (16); controller (3)].

        Parameters
        ----------
        t : float
            Time, s.
        z : numpy.ndarray, shape (19,)
            Closed-loop state.

        Returns
        -------
        numpy.ndarray, shape (19,)
            Its derivative.
        """
        x, xc = z[:16], z[16:]
        u, xc_dot = self.control(t, x, xc)
        return np.concatenate([self.m.derivative(t, x, u), xc_dot])


def simulate(model: AircraftModel, trim: SixDofTrim, gains: AutopilotGains, manoeuvre: Manoeuvre, *, t_final: float,
             dt_out: float = 0.5, rtol: float = 1e-5, max_step: float = 1.0) -> ClosedLoopResponse:
    """Fly a manoeuvre on the nonlinear model with the autopilot.

    The altitude command is first validated by :func:`aselib.aircraft.transport.six_dof.check_altitude_command`.
    Integrator: LSODA (scipy), because the 0.05 s actuators make the 300 s manoeuvre stiff for an explicit method
    (RK45 needs about 10x more evaluations for the same result). The envelope of the aerodynamic model is checked on
    every output sample (EnvelopeError naming the time), not on the integrator's trial points.

    Parameters
    ----------
    model : aselib.aircraft.transport.six_dof.AircraftModel
        The nonlinear model.
    trim : aselib.aircraft.transport.six_dof.SixDofTrim
        Initial trim.
    gains : AutopilotGains
        The gains.
    manoeuvre : Manoeuvre
        The commands.
    t_final : float
        Final time, s; after the manoeuvre start.
    dt_out : float, optional
        Output interval, s. Default 0.5.
    rtol : float, optional
        Relative tolerance of LSODA. Default 1e-5.
    max_step : float, optional
        Largest step, s. Default 1.

    Returns
    -------
    ClosedLoopResponse
        The time histories.

    Raises
    ------
    ValueError
        If t_final does not exceed the manoeuvre start.
    aselib.aircraft.transport.six_dof.EnvelopeError
        If the altitude command is invalid or the response leaves the model's envelope.
    RuntimeError
        If the integration fails.
    """
    if not (math.isfinite(t_final) and t_final > manoeuvre.t_start):
        raise ValueError(f"t_final must exceed the manoeuvre start {manoeuvre.t_start} s, got {t_final!r}")
    if manoeuvre.altitude != trim.altitude:
        check_altitude_command(model, manoeuvre.altitude, trim.mach)   # raises EnvelopeError naming the limit
    loop = ClosedLoop(model, trim, gains, manoeuvre)
    z0 = np.concatenate([trim.x0, np.zeros(3)])
    t_eval = np.arange(0.0, t_final + 1e-9, dt_out)
    atol = np.concatenate([[1e-2, 1e-2, 1e-3], np.full(3, 1e-6), np.full(3, 1e-4), np.full(3, 1e-6),
                           np.full(4, 1e-6), [1e-4, 1e-4, 1e-6]])
    model.check_envelope = False
    try:
        sol = solve_ivp(loop.derivative, (0.0, t_final), z0, method="LSODA", t_eval=t_eval, rtol=rtol, atol=atol,
                        max_step=max_step)
    finally:
        model.check_envelope = True
    if not sol.success:
        raise RuntimeError(f"closed-loop simulation failed: {sol.message}")
    Y = sol.y.T
    outs = np.array([model.outputs(y[:16]) for y in Y])
    for t, y in zip(sol.t, outs):
        model.check_in_envelope(y[1], y[2], y[0] / isa(y[3]).speed_of_sound, t)
    h_c, psi_c = loop.commands(t_final)
    return ClosedLoopResponse(
        t=sol.t, h=outs[:, 3], hdot=outs[:, 4], V=outs[:, 0], alpha=outs[:, 1], beta=outs[:, 2], phi=outs[:, 5],
        theta=outs[:, 6], psi=outs[:, 7], elevator=Y[:, IX["de"]], aileron=Y[:, IX["da"]], rudder=Y[:, IX["dr"]],
        throttle=Y[:, IX["n"]], h_command=h_c, psi_command=psi_c, h0=trim.altitude, psi0=trim.x0[IX["psi"]],
        nfev=sol.nfev)


@dataclass(frozen=True)
class StepMetrics:
    """Overshoot and steady-state error of a step-like response, in % of the commanded change.

    Attributes
    ----------
    overshoot_pct : float
        Overshoot, %.
    steady_state_error_pct : float
        Steady-state error, %.
    settle_window : float
        Length of the final window averaged for the steady state, s.
    """

    overshoot_pct: float
    steady_state_error_pct: float
    settle_window: float


def step_metrics(t, y, y0: float, y_command: float, *, window: float = 30.0) -> StepMetrics:
    """Overshoot and steady-state error of a step-like response (talk slide 96's requirements).

    Overshoot = max(0, max over t of s (y - y_c)) / |y_c - y0| x 100 with s the sign of the change;
    steady-state error = |mean of y over the last `window` s - y_c| / |y_c - y0| x 100.

    Parameters
    ----------
    t : array_like
        Times, s.
    y : array_like
        The response.
    y0 : float
        Initial value.
    y_command : float
        Commanded value.
    window : float, optional
        Final averaging window, s; the response must last at least twice as long. Default 30.

    Returns
    -------
    StepMetrics
        Overshoot and steady-state error.

    Raises
    ------
    ValueError
        For a zero commanded change or a response shorter than two windows.
    """
    t, y = np.asarray(t, float), np.asarray(y, float)
    delta = y_command - y0
    if delta == 0:
        raise ValueError("step_metrics needs a non-zero commanded change")
    if t[-1] - t[0] < 2 * window:
        raise ValueError(f"response of {t[-1] - t[0]:.0f} s is too short for a {window:.0f} s settling window")
    s = math.copysign(1.0, delta)
    over = max(0.0, float(np.max(s * (y - y_command)))) / abs(delta) * 100
    tail = y[t >= t[-1] - window]
    sse = abs(float(np.mean(tail)) - y_command) / abs(delta) * 100
    return StepMetrics(over, sse, window)


def autopilot_diagram(ax) -> np.ndarray:
    """The altitude-hold / auto-throttle / heading-hold / yaw-damper loops of this module, as a block diagram.

    Talk slide 97, 'Simulation Block'.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes to draw on.

    Returns
    -------
    numpy.ndarray, shape (n, 2)
        The anchor points drawn (saved with the figure).
    """
    d = Diagram(ax, 100, 62)
    ac_x, ac_w = 91, 11
    d.box(ac_x, 31, ac_w, 56, "CRJ200\nnonlinear\n6-DOF\n\nRigid-\nBody6DOF\nVLM aero\nISA\nengines",
          color="#f5e6cc")
    left = ac_x - ac_w / 2 - 0.3
    fb = left - 5          # x of the feedback labels

    def feedback(y_line, x_to, y_to, label):
        d.arrow((left, y_line), (x_to, y_line), (x_to, y_to - 1.3))
        d.text(fb, y_line + 0.5, label, ha="center", va="bottom")

    # altitude / climb rate / pitch (top)
    y = 53
    d.text(0.3, y + 0.8, r"$h_c$", va="bottom")
    d.junction(5, y)
    d.arrow((0.5, y), (3.7, y))
    d.box(12.5, y, 8, 5, "$k_h$, sat\n$\\pm\\dot h_{max}$")
    d.arrow((6.3, y), (8.5, y))
    d.junction(24, y)
    d.arrow((16.5, y), (22.7, y), label=r"$\dot h_c$", dy=1.4)
    d.box(31.5, y, 8, 5, "PI\n$\\dot h$ loop")
    d.arrow((25.3, y), (27.5, y))
    d.junction(42, y)
    d.arrow((35.5, y), (40.7, y), label=r"$\theta_c$", dy=1.4)
    d.box(51, y, 9, 5, "$k_\\theta$, $k_q$\npitch attitude")
    d.arrow((43.3, y), (46.5, y))
    d.box(67, y, 8, 5, "elevator\nactuator")
    d.arrow((55.5, y), (63, y), label=r"$\delta_{e,c}$", dy=1.4)
    d.arrow((71, y), (left, y), label=r"$\delta_e$", dy=1.4)
    feedback(y - 6, 42, y, r"$\theta,\ q$")
    feedback(y - 9, 24, y, r"$\dot h$")
    feedback(y - 12, 5, y, r"$h$")

    # auto-throttle
    y = 34
    d.text(0.3, y + 0.8, r"$V_c$", va="bottom")
    d.junction(5, y)
    d.arrow((0.5, y), (3.7, y))
    d.box(19, y, 12, 5, "PI auto-throttle")
    d.arrow((6.3, y), (13, y))
    d.box(42, y, 13, 5, "engine lag $\\tau_e$\n$T = n\\,T_{max}(h, M)$")
    d.arrow((25, y), (35.5, y), label=r"$n_c$", dy=1.4)
    d.arrow((48.5, y), (left, y), label="thrust", dy=1.4)
    feedback(y - 5, 5, y, r"$V$")

    # heading / bank (lower)
    y = 21
    d.text(0.3, y + 0.8, r"$\psi_c$", va="bottom")
    d.junction(5, y)
    d.arrow((0.5, y), (3.7, y))
    d.box(12.5, y, 8, 5, "$k_\\psi$, sat\n$\\pm\\phi_{max}$")
    d.arrow((6.3, y), (8.5, y))
    d.junction(24, y)
    d.arrow((16.5, y), (22.7, y), label=r"$\phi_c$", dy=1.4)
    d.box(33, y, 9, 5, "$k_\\phi$, $k_p$\nbank angle")
    d.arrow((25.3, y), (28.5, y))
    d.box(67, y, 8, 5, "aileron\nactuator")
    d.arrow((37.5, y), (63, y), label=r"$\delta_{a,c}$", dy=1.4)
    d.arrow((71, y), (left, y), label=r"$\delta_a$", dy=1.4)
    feedback(y - 5, 24, y, r"$\phi,\ p$")
    feedback(y - 8, 5, y, r"$\psi$")

    # yaw damper / turn coordination
    y = 4.5
    d.box(38, y, 33, 5, "yaw damper: washout of $r - g \\sin\\phi \\cos\\theta / V$\n"
          "turn coordination: $-k_\\beta\\,\\beta$", color="#e3f0dc")
    d.box(67, y, 8, 5, "rudder\nactuator")
    d.arrow((54.8, y), (63, y), label=r"$\delta_{r,c}$", dy=1.4)
    d.arrow((71, y), (left, y), label=r"$\delta_r$", dy=1.4)
    d.arrow((left, 10), (18, 10), (18, y), (21.5, y))
    d.text(fb, 10.5, r"$r,\ \phi,\ \beta$", ha="center", va="bottom")
    return np.array(d.anchors)
