"""The thesis's flight cases on the BWB and the reading of its claims from their responses (Chiego, ch. 3-4).

Cases (thesis sec. 3.1-3.3): a 1-cos gust and a Dryden gust at 90, 110, 120 m/s, no gust at 120 and 125 m/s,
each open loop and with the LQR; here also no gust at 120/112 and 125/112 of the model's own instability speed
(the thesis's post-flutter positions relative to its 112 m/s). thesis_cases builds the GustCase list for
aselib.aircraft.bwb.simulation.simulate; claim readings turn the responses into the numbers the thesis states.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from .flight import count_periods, discrete_gust_inputs, dryden_gust_inputs, strain_lqr
from .simulation import GustCase, TwinGap, simulate, twin_case, twin_gap  # noqa: F401 (the twins, re-exported)


@dataclass(frozen=True)
class CaseSettings:
    """The parameters of the thesis's cases (notebook 09's parameters cell).

    Attributes
    ----------
    gust_speeds : tuple of float
        Speeds of the 1-cos and Dryden gust cases, m/s. Default (90, 110, 120).
    nogust_speeds : tuple of float
        Speeds of the no-gust cases, m/s. Default (120, 125).
    gust_amplitude : float
        1-cos gust amplitude, m/s. Default 3.6.
    gust_length : float
        1-cos gust length, m. Default 25.
    gust_offset : float
        Distance of the gust's leading edge ahead of B's origin at t = 0, m. Default 18.
    dryden_sigma_w : float
        Dryden vertical gust intensity, m/s. Default 6.
    dryden_scale : float
        Dryden scale length L_w, m. Default 533.4.
    dryden_seed : int
        Seed of the Dryden series. Default 9.
    penetration_chord : float
        Chord whose transit time smooths the Dryden series (smoothing time = chord / U), m. Default 0.549.
    max_strain : float
        Bryson's-rule bound on the strains for the Dryden 90 m/s LQR, 1/m. Default 0.01.
    max_strain_rate : float
        Bryson's-rule bound on the strain rates, 1/(m s). Default 0.1.
    max_control : float
        Bryson's-rule bound on the control deflections, rad. Default 10 degrees.
    q_weight : float
        Scale of Q of every other case's LQR; recorded here only (the caller designs the `lqrs` passed to
        :func:`thesis_cases`). Default 1.
    q_weight_dryden_90 : float
        Scale of Q of the Dryden 90 m/s LQR (thesis sec. 3.2.1, '12 compared to 1'). Default 12.
    nogust_pitch_rate : float
        Pitch-rate kick that starts the no-gust cases, rad/s. Default 1 degree/s.
    """

    gust_speeds: tuple = (90.0, 110.0, 120.0)
    nogust_speeds: tuple = (120.0, 125.0)
    gust_amplitude: float = 3.6
    gust_length: float = 25.0
    gust_offset: float = 18.0
    dryden_sigma_w: float = 6.0
    dryden_scale: float = 533.4
    dryden_seed: int = 9
    penetration_chord: float = 0.549
    max_strain: float = 0.01
    max_strain_rate: float = 0.1
    max_control: float = np.radians(10.0)
    q_weight: float = 1.0
    q_weight_dryden_90: float = 12.0
    nogust_pitch_rate: float = np.radians(1.0)


def thesis_cases(model, lins: dict, lqrs: dict, t, settings: CaseSettings, scaled_speeds: dict):
    """GustCase list and keys (kind, speed label, loop) of the thesis's cases: 'discrete' and 'dryden' at the gust
    speeds, 'nogust' at the printed no-gust speeds, 'scaled' at scaled_speeds ({label: speed}); lins/lqrs hold the
    linear model and LQR per speed (all speeds used must be present). The Dryden 90 m/s case uses its own Q scale
    (thesis sec. 3.2.1, '12 compared to 1').

    Parameters
    ----------
    model : aselib.aircraft.bwb.flight.SymmetricFlexibleAircraft
        The aircraft model (strip positions for the gust inputs, state layout for the kick).
    lins : dict
        Speed (m/s) -> aselib.aircraft.bwb.flight.LinearModel at its trim.
    lqrs : dict
        Speed (m/s) -> aselib.aircraft.bwb.flight.StrainLQR.
    t : array_like
        The time grid of the runs, s.
    settings : CaseSettings
        The case parameters.
    scaled_speeds : dict
        Label -> speed (m/s) of the extra no-gust cases at scaled speeds (e.g. {120: 120/112 of the instability
        speed}).

    Returns
    -------
    cases : list of aselib.aircraft.bwb.simulation.GustCase
        Open and closed loop of every case.
    keys : list of tuple
        (kind, speed or label, "ol" or "cl") of each case: kind "discrete", "dryden", "nogust" (label: the int
        speed) or "scaled" (label of `scaled_speeds`).
    """
    s = settings
    cases, keys = [], []
    for kind in ("discrete", "dryden"):
        for U in s.gust_speeds:
            lin = lins[U]
            if kind == "discrete":
                wg, wgd = discrete_gust_inputs(model, lin.trim, t, s.gust_amplitude, s.gust_length, s.gust_offset)
                lqr = lqrs[U]
            else:
                wg, wgd = dryden_gust_inputs(model, lin.trim, t, s.dryden_sigma_w, s.dryden_scale, s.dryden_seed,
                                             smoothing_time=s.penetration_chord / U)
                lqr = lqrs[U] if U != 90.0 else strain_lqr(lin, s.max_strain, s.max_strain_rate, s.max_control,
                                                          q_weight=s.q_weight_dryden_90)
            for loop, K in (("ol", None), ("cl", lqr)):
                cases.append(GustCase(lin, K, wg, wgd, name=f"{kind} {U:g} m/s {loop}"))
                keys.append((kind, U, loop))
    kick = np.zeros(model.nx)
    kick[model.index["beta"].start + 2] = s.nogust_pitch_rate
    for kind, speeds in (("nogust", {int(U): U for U in s.nogust_speeds}), ("scaled", scaled_speeds)):
        for label, U in speeds.items():
            for loop, K in (("ol", None), ("cl", lqrs[U])):
                cases.append(GustCase(lins[U], K, dx0=kick, name=f"{kind} {U:.1f} m/s {loop}"))
                keys.append((kind, label, loop))
    return cases, keys


def _simulate_batch(model, t, options, cases):
    return simulate(model, cases, t, **options)


def simulate_parallel(model, cases, t, batches: int | None = None, mapper=None, **simulate_options) -> list:
    """The cases split into independent lockstep batches (aselib.aircraft.bwb.simulation.simulate), which
    ``mapper(func, batches)`` computes, e.g. aselib.pipeline.sweep.map_cases (parallel processes or a Dask
    cluster); by default one after another in this process. Case i goes to batch i mod `batches`, so the split
    depends on the cases and `batches` only, never on where or on how many workers they run; and since the members
    of a batch do not interact (each row of the batched residual is that state's own), a case's response is the
    one it has alone or in one batch of all the cases (the tests check this to the last bit).

    A batch costs about half as much per case as a case alone (one residual call per step for all members), so a
    few batches per worker are the efficient split.

    Parameters
    ----------
    model : aselib.aircraft.bwb.flight.FlexibleAircraftBase
        The nonlinear aircraft model.
    cases : list of aselib.aircraft.bwb.simulation.GustCase
        The cases (for instance the runs and their round-off twins, :func:`twin_case`, in one list).
    t : array_like
        Uniform time grid of every case, s.
    batches : int, optional
        Number of batches (at least 1; at most one per case); default one per case.
    mapper : callable, optional
        ``mapper(func, batches) -> list`` in batch order; default: in this process, in order.
    **simulate_options
        Passed to `simulate` (control_limit, actuator_time, on_divergence, ...).

    Returns
    -------
    list of aselib.aircraft.bwb.simulation.NonlinearResponse
        One per case, in the order of `cases`.

    Raises
    ------
    ValueError
        For no cases or fewer than one batch (and from `simulate`).
    """
    cases = list(cases)
    if not cases:
        raise ValueError("no cases to simulate")
    n = len(cases) if batches is None else int(batches)
    if n < 1:
        raise ValueError(f"batches must be at least 1, got {batches}")
    n = min(n, len(cases))
    groups = [cases[k::n] for k in range(n)]
    func = functools.partial(_simulate_batch, model, np.asarray(t, float), dict(simulate_options))
    done = [func(g) for g in groups] if mapper is None else list(mapper(func, groups))
    responses = [None] * len(cases)
    for k, group in enumerate(done):
        responses[k::n] = group
    return responses


RESPONSE_PANELS = (("plunge", 1.0, "plunge (m)"), ("pitch", float(np.degrees(1.0)), "pitch (deg)"),
                   ("tip_displacement", 1.0, "tip disp. (m)"), ("root_moment", 1.0, "root moment (N m)"))


def plot_responses(title: str, ol, cl, ref=None, t_end: float | None = None):
    """Draw one case of the thesis (its figures of ch. 3): plunge, pitch, tip displacement and root moment, open
    loop (grey) against the LQR (blue), the linear model's closed loop dashed, and the elevon; a stopped run is
    annotated.

    Parameters
    ----------
    title : str
        The case, e.g. "1-cos gust, 90 m/s" (" (nonlinear model)" is appended).
    ol, cl : aselib.aircraft.bwb.simulation.NonlinearResponse
        Open- and closed-loop runs.
    ref : aselib.aircraft.bwb.flight.LinearResponse, optional
        The linear model's closed loop.
    t_end : float, optional
        Right end of the time axis, s; default the closed-loop run's last time.

    Returns
    -------
    fig : matplotlib.figure.Figure
        Five stacked panels.
    arrays : dict of str to numpy.ndarray
        What the figure draws ("ol_<output>", "cl_<output>", "t_ol", "t_cl", "cl_elevon" in rad), for
        aselib.pipeline.outputs.NotebookOutputs.figure.
    """
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(5, 1, figsize=(7, 7), sharex=True)
    for ax, (k, scale, label) in zip(axes, RESPONSE_PANELS):
        ax.plot(ol.t, scale * ol.y[k], color="0.5", label="open loop")
        ax.plot(cl.t, scale * cl.y[k], color="C0", label="LQR")
        if ref is not None:
            ax.plot(ref.t, scale * ref.y[k], color="C0", ls="--", lw=0.8, alpha=0.7, label="LQR, linear model")
        ax.set_ylabel(label, fontsize=8)
    axes[4].plot(cl.t, np.degrees(cl.control[:, 0]), color="C0")
    axes[4].set_ylabel("elevon (deg)", fontsize=8)
    axes[4].set_xlabel("t (s)")
    axes[4].set_xlim(0, cl.t[-1] if t_end is None else t_end)
    axes[0].legend(fontsize=7, loc="upper right")
    axes[0].set_title(title + " (nonlinear model)")
    for r, c in ((ol, "0.5"), (cl, "C0")):
        if r.diverged:
            axes[1].annotate("run stopped: " + r.diverged.split("(")[-1].rstrip(")"), (r.t[-1], 0),
                             fontsize=7, color=c)
    fig.tight_layout()
    arrays = {f"ol_{k}": ol.y[k] for k in ol.y} | {f"cl_{k}": cl.y[k] for k in cl.y}
    arrays |= {"t_ol": ol.t, "t_cl": cl.t, "cl_elevon": cl.control[:, 0]}
    return fig, arrays


def peak(run, output: str) -> float:
    """Peak absolute deviation of one output over a run.

    Parameters
    ----------
    run : aselib.aircraft.bwb.simulation.NonlinearResponse
        The response.
    output : str
        A key of ``run.y`` ("plunge", "pitch", "tip_displacement", "root_moment").

    Returns
    -------
    float
        max |y(t)|, in the output's unit (m, rad, m, N m).
    """
    return float(np.max(np.abs(run.y[output])))


def departure_time(run, pitch_limit_deg: float):
    """First time the pitch deviation exceeds pitch_limit_deg, or the end of a run that stopped (diverged);
    None if neither (the aircraft stayed controllable over the run).

    Parameters
    ----------
    run : aselib.aircraft.bwb.simulation.NonlinearResponse
        The response.
    pitch_limit_deg : float
        Pitch deviation from trim that counts as a departure, deg.

    Returns
    -------
    float or None
        The time, s, or None.
    """
    over = np.nonzero(np.abs(np.degrees(run.y["pitch"])) > pitch_limit_deg)[0]
    if len(over):
        return float(run.t[over[0]])
    return float(run.t[-1]) if run.diverged else None


def period_counts(responses: dict, window: float) -> dict:
    """Pitch maxima in the first `window` seconds (count_periods), open and closed loop, per 1-cos gust speed.

    Parameters
    ----------
    responses : dict
        (kind, speed) -> (open-loop, closed-loop) NonlinearResponse; only kind "discrete" is read.
    window : float
        Length of the counting window from t = 0, s.

    Returns
    -------
    dict
        Speed (m/s) -> (open-loop count, closed-loop count).
    """
    return {U: (count_periods(ol.t, ol.y["pitch"], window), count_periods(cl.t, cl.y["pitch"], window))
            for (kind, U), (ol, cl) in responses.items() if kind == "discrete"}


@dataclass
class ClaimReading:
    """One claim of the thesis read from a scenario's responses. key: the id after 'bwb.' (the data/paper id of
    the claim where it has one); value None when the reading does not exist (e.g. no departure within the run);
    thesis: the claim in words; holds: whether our reading bears the claim out (None when it is a number without a
    yes/no sense, compared by its tolerance instead).

    Attributes
    ----------
    key : str
        The claim's id after 'bwb.' (its data/paper id where it has one).
    value : float or None
        The number read; None when the reading does not exist (e.g. no departure within the run).
    unit : str
        Unit of `value` ("-" for a pure number).
    thesis : str
        The claim in words.
    note : str
        What was read, and from which model and runs.
    holds : bool or None
        Whether the reading bears the claim out; None for a number without a yes/no sense.
    """

    key: str
    value: float | None
    unit: str
    thesis: str
    note: str
    holds: bool | None = None


def _el(run):
    return np.degrees(run.control[:, 0])


def quantitative_claims(responses: dict, sims: dict, trims: dict, period_window: float, departure_pitch_deg: float,
                        scaled_speeds: dict, instability_speed: float) -> list[ClaimReading]:
    """The thesis's numbers read from the nonlinear responses (notebook 09: periods are pitch maxima in the first
    period_window s, amplitudes peak |deviation|, reductions peak |dM| open against closed loop, elevon numbers the
    controller's deflection about trim). responses: (kind, speed) -> (open, closed) runs; sims: (kind, label, loop)
    -> run; trims: speed -> FlexibleTrim (for the absolute pitch).

    Parameters
    ----------
    responses : dict
        (kind, speed) -> (open-loop, closed-loop) NonlinearResponse of the gust cases.
    sims : dict
        (kind, label, loop) -> NonlinearResponse, every case of :func:`thesis_cases`.
    trims : dict
        Speed (m/s) -> aselib.aircraft.bwb.flight.FlexibleTrim.
    period_window : float
        Window of the period counts, s.
    departure_pitch_deg : float
        Pitch deviation that counts as a departure, deg.
    scaled_speeds : dict
        Label -> speed (m/s) of the scaled no-gust cases.
    instability_speed : float
        The model's instability speed, m/s (nan when none was found), quoted in a note.

    Returns
    -------
    list of ClaimReading
        One per quantitative claim.
    """
    out = []
    nl = "nonlinear model; "
    for U, (n_ol, n_cl) in period_counts(responses, period_window).items():
        if U not in (90.0, 110.0):
            continue
        u = int(U)
        out += [ClaimReading(f"discrete.speed_{u}.pitch_periods.open_loop", n_ol, "-", "pitch periods in 4 s, open",
                             nl + "pitch maxima in 4 s"),
                ClaimReading(f"discrete.speed_{u}.pitch_periods.closed_loop", n_cl, "-", "pitch periods in 4 s, LQR",
                             nl + "pitch maxima in 4 s")]
        ol, cl = responses[("discrete", U)]
        el = _el(cl)
        if U == 90.0:
            out += [ClaimReading("discrete.speed_90.pitch_amplitude.open_loop", np.degrees(peak(ol, "pitch")), "deg",
                                 "open-loop pitch amplitude over 2 deg", nl + "peak |pitch deviation|"),
                    ClaimReading("discrete.speed_90.pitch_amplitude.closed_loop", np.degrees(peak(cl, "pitch")),
                                 "deg", "closed-loop pitch amplitude under 1 deg", nl + "peak |pitch deviation|"),
                    ClaimReading("discrete.speed_90.frequency_ratio", n_cl / n_ol if n_ol else None, "-",
                                 "frequency of vibration halved", nl + "ratio of the period counts"
                                 + ("" if n_ol else " (no open-loop pitch oscillation counted)")),
                    ClaimReading("discrete.speed_90.root_moment_reduction",
                                 peak(ol, "root_moment") - peak(cl, "root_moment"), "N m",
                                 "root moment reduced by 100 N m", nl + "peak |dM| open minus closed loop "
                                 "(negative: the LQR, weighting strains, raises it)"),
                    ClaimReading("discrete.speed_90.elevator_max", float(np.max(np.abs(el))), "deg",
                                 "max elevator 4 deg", nl + "peak |elevon| about trim"),
                    ClaimReading("discrete.speed_90.elevator_swing_min", float(el.min()), "deg",
                                 "elevator -4 deg", nl + "min elevon about trim"),
                    ClaimReading("discrete.speed_90.elevator_swing_max", float(el.max()), "deg",
                                 "elevator +4 deg", nl + "max elevon about trim"),
                    ClaimReading("discrete.speed_90.elevator_swing_time",
                                 float(abs(cl.t[np.argmax(el)] - cl.t[np.argmin(el)])), "s",
                                 "-4 to 4 deg within 0.1 s", nl + "time between the elevon's min and max")]
        else:
            out.append(ClaimReading("discrete.speed_110.elevator_shift", float(np.ptp(el)), "deg",
                                    "8 deg elevator shift", nl + "peak-to-peak elevon"))
    ol, cl = responses[("discrete", 120.0)]
    out.append(ClaimReading("discrete.speed_120.open_loop.pitch_final",
                            np.degrees(trims[120.0].theta + ol.y["pitch"][-1]), "deg",
                            "open loop pitch settles at -90 deg", nl + f"pitch at {ol.t[-1]:g} s"))
    candidates = [("the 1-cos gust at 120 m/s", ol), ("no gust at 120 m/s", sims[("nogust", 120, "ol")])]
    if ("scaled", 120, "ol") in sims:
        candidates.append((f"no gust at {scaled_speeds[120]:.1f} m/s (120/112 of the instability speed)",
                           sims[("scaled", 120, "ol")]))
    departures = [(departure_time(r, departure_pitch_deg), name) for name, r in candidates]
    departures = sorted([d for d in departures if d[0] is not None])
    out.append(ClaimReading("discrete.speed_120.open_loop.unflyable_time", departures[0][0] if departures else None,
                            "s", "open loop unflyable within 10 s at 120 m/s",
                            nl + f"first time the pitch deviation passes {departure_pitch_deg:g} deg (or the run stops) "
                            "in the open-loop runs " + ", ".join(n for n, _ in candidates)
                            + (f": first in {departures[0][1]}" if departures else ": none departs")
                            + (f"; the instability is at {instability_speed:.1f} m/s"
                               if np.isfinite(instability_speed) else "")))
    out += [ClaimReading("discrete.speed_120.root_moment_reduction_factor",
                         peak(ol, "root_moment") / peak(cl, "root_moment"), "-",
                         "root moment reduced by an order of magnitude (1-cos, 120 m/s)", nl + "peak |dM| open / closed"),
            ClaimReading("discrete.speed_120.elevator_shift", float(np.ptp(_el(cl))), "deg",
                         "8 deg elevator shift (120 m/s)", nl + "peak-to-peak elevon")]
    ol, cl = responses[("dryden", 120.0)]
    out.append(ClaimReading("dryden.speed_120.root_moment_reduction_factor",
                            peak(ol, "root_moment") / peak(cl, "root_moment"), "-",
                            "root moment reduced by an order of magnitude (Dryden, 120 m/s)",
                            nl + "peak |dM| open / closed"))
    ol, cl = sims[("nogust", 120, "ol")], sims[("nogust", 120, "cl")]
    out.append(ClaimReading("nogust.speed_120.root_moment_reduction_factor",
                            peak(ol, "root_moment") / peak(cl, "root_moment"), "-",
                            "root moment reduced by an order of magnitude (no gust, 120 m/s)",
                            nl + "peak |dM| open / closed after the pitch-rate kick"))
    els = np.concatenate([_el(r[1]) for k, r in responses.items() if k[0] in ("discrete", "dryden")])
    out += [ClaimReading("elevator_jump.min", float(els.min()), "deg", "elevator jumps down to -8 deg",
                         nl + "min elevon over all closed-loop gust cases"),
            ClaimReading("elevator_jump.max", float(els.max()), "deg", "elevator jumps up to +8 deg",
                         nl + "max elevon over all closed-loop gust cases")]
    return out


def stability_claims(instability_speed: float, locus_speeds, locus_roots, studies: dict, responses: dict,
                     sims: dict, departure_pitch_deg: float, target: float = 112.0,
                     min_frequency: float = 1.0) -> list[ClaimReading]:
    """The thesis's yes/no claims (sec. 2.1.6, 3.1.3, 3.2.2, 3.3): the coupled bending modes cross at 112 m/s
    (stable at 110, unstable at 120); phugoid and short period stable over the root locus; the LQR holds the
    post-flutter 120 m/s cases and fails at 125 m/s; the open loop departs at 120 m/s; in turbulence at 110 m/s
    the open loop goes unstable and the LQR suppresses it. studies: speed -> ClosedLoopStudy; locus: speeds and
    eigenvalues of the root locus.

    Parameters
    ----------
    instability_speed : float
        The model's open-loop instability speed, m/s.
    locus_speeds : array_like
        Speeds of the root locus, m/s (110 and 120 among them).
    locus_roots : sequence of array_like
        Eigenvalues of the linear model at each locus speed, 1/s.
    studies : dict
        Speed (m/s) -> aselib.aircraft.bwb.analysis.ClosedLoopStudy (110, 120 and 125 needed).
    responses : dict
        (kind, speed) -> (open-loop, closed-loop) NonlinearResponse of the gust cases.
    sims : dict
        (kind, label, loop) -> NonlinearResponse, every case of :func:`thesis_cases`.
    departure_pitch_deg : float
        Pitch deviation that counts as a departure, deg.
    target : float, optional
        The thesis's instability speed, m/s (unused by the readings). Default 112.
    min_frequency : float, optional
        |Im| above which a root counts as oscillatory and |root| below which as slow, rad/s. Default 1.

    Returns
    -------
    list of ClaimReading
        One per yes/no claim (and the instability speed itself, without a yes/no sense).
    """
    def osc(r):
        r = np.asarray(r)
        return float(np.max(r.real[np.abs(r.imag) > min_frequency]))

    locus = dict(zip([float(U) for U in locus_speeds], locus_roots))
    slow = max(float(np.max(r.real[(np.abs(r) > 1e-8) & (np.abs(r) < min_frequency)])) for r in locus_roots)
    out = [ClaimReading("flutter_speed", instability_speed, "m/s", "coupled bending modes unstable at 112 m/s",
                        "first oscillatory root in the right half plane", None),
           ClaimReading("claim.pre_flutter_110", osc(locus[110.0]), "1/s", "stable at 110 m/s (pre-flutter)",
                        "largest real part of the oscillatory roots (|Im| > 1 rad/s) at 110 m/s",
                        osc(locus[110.0]) < 0),
           ClaimReading("claim.post_flutter_120", osc(locus[120.0]), "1/s", "unstable at 120 m/s (post-flutter)",
                        "largest real part of the oscillatory roots at 120 m/s", osc(locus[120.0]) > 0),
           ClaimReading("claim.phugoid_short_period_stable", slow, "1/s",
                        "phugoid and short period stable from 100 to 125 m/s",
                        "largest real part of the slow roots (|root| < 1 rad/s) over the root locus", slow < 0)]
    for U, words in ((120.0, "the LQR holds the post-flutter aircraft at 120 m/s"),
                     (125.0, "the controller fails at 125 m/s")):
        st = studies[U]
        run = sims[("nogust", int(U), "cl")]
        dep = departure_time(run, departure_pitch_deg)
        held = st.lqr < 0 and dep is None
        out.append(ClaimReading(f"claim.lqr_speed_{int(U)}", st.lqr, "1/s", words,
                                "largest real part with the full-state LQR (linear); the nonlinear no-gust closed "
                                "loop " + ("stays within the pitch limit" if dep is None else f"departs at {dep:.2f} s"),
                                held if U == 120.0 else not held))
    ol = sims[("nogust", 120, "ol")]
    dep = departure_time(ol, departure_pitch_deg)
    out.append(ClaimReading("claim.open_loop_departs_120", float(np.degrees(peak(ol, "pitch"))), "deg",
                            "open loop plunges and becomes unflyable within 10 s at 120 m/s",
                            "peak pitch deviation of the no-gust open loop at 120 m/s"
                            + ("; no departure" if dep is None else f"; departs at {dep:.2f} s"), dep is not None))
    ol, cl = responses[("dryden", 110.0)]
    st = studies[110.0]
    out.append(ClaimReading("claim.dryden_110_open_loop_unstable", st.open_loop, "1/s",
                            "in turbulence at 110 m/s the open loop goes unstable (amplitude growing)",
                            f"largest real part of the open loop at 110 m/s; Dryden peak pitch deviation "
                            f"{np.degrees(peak(ol, 'pitch')):.2f} deg open, {np.degrees(peak(cl, 'pitch')):.2f} deg "
                            "closed loop", st.open_loop > 0))
    return out


THESIS_CLAIMS = ("bending_stable_at_100",
                 "bending_unstable_at_125",
                 "rigid_modes_stable",
                 "discrete_90.open_loop_stable",
                 "discrete_90.lqr_fewer_periods",
                 "discrete_90.lqr_smaller_pitch",
                 "discrete_90.tip_reduced",
                 "discrete_90.root_moment_reduced",
                 "discrete_110.frequency_higher_than_90",
                 "discrete_110.loading_higher_than_90",
                 "discrete_110.lqr_fewer_periods",
                 "discrete_110.tip_reduced",
                 "discrete_110.root_moment_reduced",
                 "discrete_120.open_loop_unstable",
                 "discrete_120.lqr_controls",
                 "dryden_90.open_loop_stable",
                 "dryden_90.pitch_extremes_aligned",
                 "dryden_90.reduced_less_than_discrete",
                 "dryden_110.open_loop_unstable",
                 "dryden_110.lqr_suppresses",
                 "dryden_120.quicker_than_110",
                 "dryden_120.lqr_suppresses",
                 "nogust_120.open_loop_unstable",
                 "nogust_120.plunges_faster_than_gust_cases",
                 "nogust_120.elevator_minimal",
                 "controller_fails_125",
                 "controller_125_reduces_vibration",
                 "best_post_flutter",
                 "gust_profile_indifferent",
                 "dryden_90.pitch_not_reduced",
                 "delays_instability",
                 "rigid_states_no_benefit")
"""The claims of the thesis evaluated by claim_evidence (ids after 'bwb.claim.' in data/paper/09_bwb_lqr.yaml)."""


@dataclass
class Evidence:
    """What one claim of the thesis is evaluated on, in the form of the project's claim records: `values` (a
    dict of named numbers, or an array over `grid`) or `observed` (a boolean check); note says what was read.
    None everywhere: nothing of ours can evaluate it (not-reproducible).

    Attributes
    ----------
    values : dict or numpy.ndarray or None
        Named numbers, or an array over `grid`.
    grid : numpy.ndarray or None
        The grid of an array `values` (e.g. speeds, m/s).
    observed : bool or None
        The outcome of a boolean check.
    note : str
        What was read.
    """

    values: dict | np.ndarray | None = None
    grid: np.ndarray | None = None
    observed: bool | None = None
    note: str = ""


def claim_evidence(locus_speeds, locus_roots, studies: dict, open_loop: dict, responses: dict, sims: dict,
                   instability_speed: float, departure_pitch_deg: float, min_frequency: float = 1.0) -> dict:
    """The evidence of every claim of the thesis (ids after 'bwb.claim.'), read from one scenario: root locus
    (speeds, eigenvalues), closed-loop studies per speed, open-loop largest real part per speed (open_loop),
    the nonlinear responses ((kind, speed) -> (open, closed)) and runs ((kind, label, loop) -> run).

    Parameters
    ----------
    locus_speeds : array_like
        Speeds of the root locus, m/s.
    locus_roots : sequence of array_like
        Eigenvalues at each locus speed, 1/s.
    studies : dict
        Speed (m/s) -> aselib.aircraft.bwb.analysis.ClosedLoopStudy.
    open_loop : dict
        Speed (m/s) -> largest real part of the open loop, 1/s (90 m/s needed).
    responses : dict
        (kind, speed) -> (open-loop, closed-loop) NonlinearResponse of the gust cases.
    sims : dict
        (kind, label, loop) -> NonlinearResponse, every case of :func:`thesis_cases`.
    instability_speed : float
        The model's open-loop instability speed, m/s (nan when none was found).
    departure_pitch_deg : float
        Pitch deviation that counts as a departure, deg.
    min_frequency : float, optional
        |Im| above which a root counts as oscillatory and |root| below which as slow, rad/s. Default 1.

    Returns
    -------
    dict of str to Evidence
        Claim id (after 'bwb.claim.', every entry of :data:`THESIS_CLAIMS`) -> its evidence.
    """
    speeds = np.asarray(locus_speeds, float)
    osc = np.array([float(np.max(np.asarray(r).real[np.abs(np.asarray(r).imag) > min_frequency]))
                    for r in locus_roots])
    slow = np.array([float(np.max(np.asarray(r).real[(np.abs(r) > 1e-8) & (np.abs(r) < min_frequency)]))
                     for r in locus_roots])
    lqr_speeds = np.array(sorted(studies))
    ol_growth = np.array([studies[U].open_loop for U in lqr_speeds])
    cl_growth = np.array([studies[U].lqr for U in lqr_speeds])
    pk = lambda r, k: peak(r, k)
    held = lambda r: departure_time(r, departure_pitch_deg) is None
    D, Y = responses, sims
    osc_note = "largest real part of the oscillatory roots (|Im| > 1 rad/s), root locus"
    n90, n110 = (count_periods(D[("discrete", U)][0].t, D[("discrete", U)][0].y["pitch"], 4.0) for U in (90.0, 110.0))
    c90, c110 = (count_periods(D[("discrete", U)][1].t, D[("discrete", U)][1].y["pitch"], 4.0) for U in (90.0, 110.0))
    red = lambda kind, U: pk(D[(kind, U)][0], "root_moment") / pk(D[(kind, U)][1], "root_moment")
    ev = {
        "bending_stable_at_100": Evidence(osc, speeds, note=osc_note),
        "bending_unstable_at_125": Evidence(osc, speeds, note=osc_note),
        "rigid_modes_stable": Evidence(slow, speeds, note="largest real part of the slow roots (|root| < 1 rad/s: "
                                                          "phugoid; the short period is coupled with bending here)"),
        "discrete_90.open_loop_stable": Evidence(observed=bool(open_loop[90.0] < 0 and held(D[("discrete", 90.0)][0])),
                                                 note=f"open-loop largest real part {open_loop[90.0]:.3g} 1/s at "
                                                      "90 m/s; the 1-cos run stays within the pitch limit"),
        "discrete_90.lqr_fewer_periods": Evidence({"closed": c90, "open": n90}, note="pitch maxima in 4 s"),
        "discrete_90.lqr_smaller_pitch": Evidence({"closed": pk(D[("discrete", 90.0)][1], "pitch"),
                                                   "open": pk(D[("discrete", 90.0)][0], "pitch")},
                                                  note="peak |pitch deviation| (rad)"),
        "discrete_90.tip_reduced": Evidence({"closed": pk(D[("discrete", 90.0)][1], "tip_displacement"),
                                             "open": pk(D[("discrete", 90.0)][0], "tip_displacement")},
                                            note="peak |tip displacement| (m)"),
        "discrete_90.root_moment_reduced": Evidence({"closed": pk(D[("discrete", 90.0)][1], "root_moment"),
                                                     "open": pk(D[("discrete", 90.0)][0], "root_moment")},
                                                    note="peak |root moment deviation| (N m)"),
        "discrete_110.frequency_higher_than_90": Evidence({"periods_110": n110, "periods_90": n90},
                                                          note="open-loop pitch maxima in 4 s"),
        "discrete_110.loading_higher_than_90": Evidence({"moment_110": pk(D[("discrete", 110.0)][0], "root_moment"),
                                                         "moment_90": pk(D[("discrete", 90.0)][0], "root_moment")},
                                                        note="open-loop peak |root moment deviation| (N m)"),
        "discrete_110.lqr_fewer_periods": Evidence({"closed": c110, "open": n110}, note="pitch maxima in 4 s"),
        "discrete_110.tip_reduced": Evidence({"closed": pk(D[("discrete", 110.0)][1], "tip_displacement"),
                                              "open": pk(D[("discrete", 110.0)][0], "tip_displacement")},
                                             note="peak |tip displacement| (m)"),
        "discrete_110.root_moment_reduced": Evidence({"closed": pk(D[("discrete", 110.0)][1], "root_moment"),
                                                      "open": pk(D[("discrete", 110.0)][0], "root_moment")},
                                                     note="peak |root moment deviation| (N m)"),
        "discrete_120.open_loop_unstable": Evidence(osc, speeds, note=osc_note),
        "discrete_120.lqr_controls": Evidence(observed=bool(held(D[("discrete", 120.0)][1])
                                                            and not D[("discrete", 120.0)][1].diverged),
                                              note="the 1-cos closed loop at 120 m/s stays within the pitch limit"),
        "dryden_90.open_loop_stable": Evidence(observed=bool(open_loop[90.0] < 0 and held(D[("dryden", 90.0)][0])),
                                               note="open loop linearly stable at 90 m/s and the Dryden run bounded"),
        "dryden_90.pitch_extremes_aligned": Evidence(
            observed=bool(0.8 <= pk(D[("dryden", 90.0)][1], "pitch") / pk(D[("dryden", 90.0)][0], "pitch") <= 1.25),
            note=f"closed/open peak pitch ratio "
                 f"{pk(D[('dryden', 90.0)][1], 'pitch') / pk(D[('dryden', 90.0)][0], 'pitch'):.3g} (0.8-1.25 read as "
                 "'closely aligned')"),
        "dryden_90.reduced_less_than_discrete": Evidence({"dryden": red("dryden", 90.0),
                                                          "discrete": red("discrete", 90.0)},
                                                         note="root-moment reduction factor, open / closed peak"),
        "dryden_110.open_loop_unstable": Evidence(ol_growth, lqr_speeds,
                                                  note="largest real part of the open loop (linear; the gust does not "
                                                       "change stability)"),
        "dryden_110.lqr_suppresses": Evidence(observed=bool(held(D[("dryden", 110.0)][1])
                                                            and pk(D[("dryden", 110.0)][1], "pitch")
                                                            < pk(D[("dryden", 110.0)][0], "pitch")),
                                              note="Dryden 110 m/s closed loop bounded with a smaller peak pitch"),
        "dryden_120.quicker_than_110": Evidence({"plunge_120": pk(D[("dryden", 120.0)][0], "plunge"),
                                                 "plunge_110": pk(D[("dryden", 110.0)][0], "plunge")},
                                                note="open-loop peak |plunge| (m) over the run"),
        "dryden_120.lqr_suppresses": Evidence(observed=bool(held(D[("dryden", 120.0)][1]) and red("dryden", 120.0) > 1),
                                              note="Dryden 120 m/s closed loop bounded, root moment reduced"),
        "nogust_120.open_loop_unstable": Evidence(osc, speeds, note=osc_note),
        "nogust_120.plunges_faster_than_gust_cases": Evidence(
            {"nogust": pk(Y[("nogust", 120, "ol")], "plunge"),
             "gust": max(pk(D[(k, 120.0)][0], "plunge") for k in ("discrete", "dryden"))},
            note="open-loop peak |plunge| (m), no gust against the larger of the two gust cases at 120 m/s"),
        "nogust_120.elevator_minimal": Evidence(
            {"nogust": float(np.max(np.abs(Y[("nogust", 120, "cl")].control))),
             "gust": max(float(np.max(np.abs(D[(k, 120.0)][1].control))) for k in ("discrete", "dryden"))},
            note="peak |elevon| about trim (rad)"),
        "controller_fails_125": Evidence(cl_growth, lqr_speeds, note="largest real part with the LQR (linear)"),
        "controller_125_reduces_vibration": Evidence({"closed": pk(Y[("nogust", 125, "cl")], "tip_displacement"),
                                                      "open": pk(Y[("nogust", 125, "ol")], "tip_displacement")},
                                                     note="no gust, 125 m/s: peak |tip displacement| (m)"),
        "best_post_flutter": Evidence({"120": red("discrete", 120.0), "110": red("discrete", 110.0),
                                       "90": red("discrete", 90.0)},
                                      note="1-cos root-moment reduction factor (open / closed peak)"),
        "gust_profile_indifferent": Evidence(
            observed=bool(all(0.5 <= red("dryden", U) / red("discrete", U) <= 2.0 for U in (90.0, 110.0, 120.0))),
            note="Dryden / 1-cos reduction factors within a factor 2 at 90, 110, 120 m/s: "
                 + ", ".join(f"{red('dryden', U) / red('discrete', U):.2f}" for U in (90.0, 110.0, 120.0))),
        "dryden_90.pitch_not_reduced": Evidence(
            observed=bool(pk(D[("dryden", 90.0)][1], "pitch") >= 0.9 * pk(D[("dryden", 90.0)][0], "pitch")),
            note="closed-loop peak pitch at least 0.9 of the open loop's (Dryden 90 m/s)"),
    }
    if np.all(cl_growth < 0) and np.isfinite(instability_speed) and instability_speed < lqr_speeds.max():
        ev["delays_instability"] = Evidence({"closed": float(lqr_speeds.max()), "open": instability_speed},
                                            note="closed loop stable at every speed examined (its instability is "
                                                 "above the value given, a lower bound)")
    else:
        ev["delays_instability"] = Evidence(note="the closed-loop instability speed is not bracketed by the speeds "
                                                 "examined, or the open loop's lies above them")
    ev["rigid_states_no_benefit"] = Evidence(note="weights on the rigid-body states were not tried")
    return ev


def with_twins(responses: dict, sims: dict, twins: dict) -> tuple[dict, dict]:
    """The nonlinear readings of a scenario with each Dryden closed-loop run replaced by its round-off twin.

    A claim read from a run whose twin parts from it (:func:`twin_gap`) is decided by round-off when the twin's
    readings give the other verdict; evaluating :func:`claim_evidence` on these readings as well shows which
    claims that is.

    Parameters
    ----------
    responses : dict
        (kind, speed) -> (open-loop, closed-loop) NonlinearResponse, as :func:`claim_evidence` takes them.
    sims : dict
        (kind, label, loop) -> NonlinearResponse, every case of :func:`thesis_cases`.
    twins : dict
        Speed (m/s) -> the twin NonlinearResponse of the Dryden closed-loop run at that speed.

    Returns
    -------
    responses, sims : dict
        Copies with ("dryden", speed) / ("dryden", speed, "cl") holding the twins; the other entries are the same
        objects.

    Raises
    ------
    KeyError
        For a twin whose speed has no Dryden closed-loop run.
    """
    responses, sims = dict(responses), dict(sims)
    for U, twin in twins.items():
        if ("dryden", U, "cl") not in sims or ("dryden", U) not in responses:
            raise KeyError(f"no Dryden closed-loop run at {U} m/s to replace by its twin")
        sims[("dryden", U, "cl")] = twin
        responses[("dryden", U)] = (responses[("dryden", U)][0], twin)
    return responses, sims
