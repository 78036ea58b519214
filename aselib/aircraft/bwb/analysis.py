"""Analyses of the BWB's linear models: eigenvalue matching between models, and the closed-loop study of the
strain-weighted LQR with its strain-only variants (thesis, Chiego, sec. 2.1.5, eq. 2.23-2.31).

The thesis feeds back "only the strain and strain rate states" (eq. 2.26). Read literally as an LQR designed on
the structural subsystem (strain and strain-rate rows of A, the rigid body and the inflow held), that gain is
applied here to the free-flying aircraft; the study reports which root it destabilises, how that root's
eigenvector is shared among the state groups, and which feedback path carries the instability (the closed loop
recomputed with the rigid body held, with the inflow held, and with the strain or the strain-rate columns alone).
The remedy tried is the LQ-optimal static output feedback on the same strains and strain rates, designed on the
whole model (aselib.control.output_feedback); the full-state gain is the stated comparison.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import linalg

from aselib.control.output_feedback import OutputFeedbackError, output_feedback_lqr

from .flight import LinearModel, closed_loop_matrix, strain_lqr


# ---------------------------------------------------------------------------------------------------------------
# Eigenvalues of one model among another's
# ---------------------------------------------------------------------------------------------------------------
@dataclass
class EigenvalueMatch:
    """How the eigenvalues of one model lie among those of a larger one (:func:`match_eigenvalues`).

    Attributes
    ----------
    mismatch : float
        The largest distance of a `subset` eigenvalue from the nearest `superset` one, relative to
        max(1, |eigenvalue|).
    matched : numpy.ndarray of bool
        Per superset eigenvalue, whether a subset eigenvalue lies within rtol of it.
    extra : numpy.ndarray
        The superset eigenvalues not matched (those the larger model adds).
    """

    mismatch: float
    matched: np.ndarray
    extra: np.ndarray


def match_eigenvalues(subset, superset, rtol: float = 1e-6) -> EigenvalueMatch:
    """Find the eigenvalues (or frequencies) of a model among those of a larger one, e.g. the symmetric half
    model's among the whole aircraft's: every subset value should have a superset value within rtol (relative to
    max(1, |value|)); the superset values without a subset partner are what the larger model adds.

    Parameters
    ----------
    subset, superset : array_like
        Complex or real values.
    rtol : float
        Relative tolerance of a match.

    Returns
    -------
    EigenvalueMatch
        The largest relative mismatch, the matched superset values and the extra ones.

    Raises
    ------
    ValueError
        For an empty set of values or a non-positive rtol.
    """
    sub = np.asarray(subset).ravel()
    sup = np.asarray(superset).ravel()
    if sub.size == 0 or sup.size == 0:
        raise ValueError("match_eigenvalues needs two non-empty sets of values")
    if not (np.isfinite(rtol) and rtol > 0):
        raise ValueError(f"rtol must be positive, got {rtol}")
    dist = np.abs(sup[None, :] - sub[:, None])                          # (n_sub, n_sup)
    mismatch = float(np.max(np.min(dist, axis=1) / np.maximum(1.0, np.abs(sub))))
    matched = np.min(dist, axis=0) <= rtol * np.maximum(1.0, np.abs(sup))
    return EigenvalueMatch(mismatch, matched, sup[~matched])


def slow_roots(roots, max_imag: float = 3.0, max_modulus: float = 20.0, neutral: float = 1e-6):
    """The slow (flight-mechanics) roots among `roots`: |Im| < max_imag and |root| < max_modulus, the neutral ones
    (|root| < neutral: heading, position, quaternion norm) left out, one of each complex pair (Im >= 0), sorted by
    modulus.

    Parameters
    ----------
    roots : array_like
        Eigenvalues, 1/s.
    max_imag : float, optional
        Largest |Im| of a slow root, rad/s. Default 3.
    max_modulus : float, optional
        Largest |root| of a slow root, 1/s. Default 20.
    neutral : float, optional
        |root| below which a root is neutral, 1/s. Default 1e-6.

    Returns
    -------
    slow : numpy.ndarray
        The slow roots (Im >= 0), sorted by modulus.
    n_neutral : int
        Number of neutral roots.
    """
    r = np.asarray(roots).ravel()
    is_neutral = np.abs(r) < neutral
    sel = r[~is_neutral & (np.abs(r.imag) < max_imag) & (np.abs(r) < max_modulus)]
    sel = sel[sel.imag >= 0]
    return sel[np.argsort(np.abs(sel))], int(np.sum(is_neutral))


def sorted_roots(roots) -> np.ndarray:
    """Eigenvalues in an order that does not depend on the order LAPACK returns them in (which can differ between
    machines): by imaginary then real part, each rounded to 1e-6 for the sort only.

    Parameters
    ----------
    roots : array_like
        Eigenvalues, 1/s.

    Returns
    -------
    numpy.ndarray
        The same values, sorted.
    """
    r = np.asarray(roots)
    return r[np.lexsort((np.round(r.real, 6), np.round(r.imag, 6)))]


@dataclass
class LocusPoint:
    """One speed of a root locus, summarised (notebook 09's root-locus tables; thesis sec. 2.1.6, figs. 2.6-2.7).

    Attributes
    ----------
    speed : float
        Flight speed, m/s.
    slow_max_real : float
        Largest real part of the slow (phugoid) roots, 1/s.
    slow_max_imag : float
        Largest |Im| of the slow roots (the phugoid's frequency when they are a pair), rad/s.
    oscillatory_max_real : float
        Largest real part of the oscillatory roots (the least damped one), 1/s.
    oscillatory_frequency : float
        |Im| of that root, rad/s.
    """

    speed: float
    slow_max_real: float
    slow_max_imag: float
    oscillatory_max_real: float
    oscillatory_frequency: float


def locus_point(speed: float, roots, slow_modulus: float = 1.0, neutral: float = 1e-8, min_frequency: float = 1.0,
                max_frequency: float = np.inf) -> LocusPoint:
    """The slow roots (neutral < |root| < slow_modulus) and the least damped oscillatory root (min_frequency < |Im|
    < max_frequency) of one speed's eigenvalues.

    Parameters
    ----------
    speed : float
        Flight speed, m/s (recorded).
    roots : array_like
        Eigenvalues of the linear model at that speed, 1/s.
    slow_modulus : float, optional
        |root| below which a root is slow, 1/s. Default 1.
    neutral : float, optional
        |root| below which a root is neutral (the altitude integrator) and left out, 1/s. Default 1e-8.
    min_frequency, max_frequency : float, optional
        Band of |Im| of the oscillatory roots, rad/s. Default 1 and no upper bound.

    Returns
    -------
    LocusPoint

    Raises
    ------
    ValueError
        When there is no slow or no oscillatory root in the bands.
    """
    r = np.asarray(roots).ravel()
    slow = r[(np.abs(r) > neutral) & (np.abs(r) < slow_modulus)]
    osc = r[(np.abs(r.imag) > min_frequency) & (np.abs(r.imag) < max_frequency)]
    if len(slow) == 0 or len(osc) == 0:
        raise ValueError(f"{speed:g} m/s: no {'slow' if len(slow) == 0 else 'oscillatory'} root in the band")
    worst = int(np.argmax(osc.real))
    return LocusPoint(float(speed), float(np.max(slow.real)), float(np.max(np.abs(slow.imag))),
                      float(osc.real[worst]), float(abs(osc[worst].imag)))


# ---------------------------------------------------------------------------------------------------------------
# The strain-weighted LQR, its strain-only variants and an output feedback on strains and strain rates
# ---------------------------------------------------------------------------------------------------------------
STATE_GROUPS = ("strains", "strain rates", "rigid body", "attitude", "inflow")


def _groups(index):
    nf = index["q"].stop
    theta, h = index["theta"], index["h"]
    return {"strains": index["q"], "strain rates": index["qd"], "rigid body": index["beta"],
            "attitude": np.r_[theta, h], "inflow": index["lam"]}, nf


def largest_root(A) -> complex:
    """The eigenvalue of A with the largest real part, exact zeros (the altitude integrator) left out.

    Parameters
    ----------
    A : array_like, shape (n, n)
        State matrix, 1/s.

    Returns
    -------
    complex
        The eigenvalue (|lambda| > 1e-8) with the largest real part, 1/s.
    """
    e = np.linalg.eigvals(A)
    e = e[np.abs(e) > 1e-8]            # the altitude integrator (and any exact zero) left out
    return e[int(np.argmax(e.real))]


@dataclass
class StrainFeedbackDiagnosis:
    """Why a gain on strains and strain rates destabilises the free-flying aircraft.
    root: the closed loop's most unstable eigenvalue; shares: the fraction of that eigenvector's norm in each state
    group (strain rates and body velocities are rates, strains and attitude displacements: the shares show where
    the motion is, not an energy split); max_real_*: the closed loop's largest real part with the rigid body held
    (its rows and columns removed), with the inflow held, with only the strain columns or only the strain-rate
    columns of the gain, and with the gain scaled by 0.01.

    Attributes
    ----------
    root : complex
        The closed loop's most unstable eigenvalue, 1/s.
    shares : dict of str to float
        State group (:data:`STATE_GROUPS`) -> fraction of the unit eigenvector's squared norm in it.
    max_real_rigid_body_held : float
        Largest real part with the rigid-body and attitude states held (rows and columns removed), 1/s.
    max_real_inflow_held : float
        Largest real part with the inflow states held, 1/s.
    max_real_strain_columns : float
        Largest real part with only the strain columns of the gain, 1/s.
    max_real_rate_columns : float
        Largest real part with only the strain-rate columns of the gain, 1/s.
    max_real_gain_x001 : float
        Largest real part with the gain scaled by 0.01, 1/s.
    """

    root: complex
    shares: dict
    max_real_rigid_body_held: float
    max_real_inflow_held: float
    max_real_strain_columns: float
    max_real_rate_columns: float
    max_real_gain_x001: float

    COLUMNS = ("root Re (1/s)", "root Im (rad/s)") + tuple(f"share {g}" for g in STATE_GROUPS) + (
        "rigid body held, max Re (1/s)", "inflow held, max Re (1/s)", "strain columns only, max Re (1/s)",
        "strain-rate columns only, max Re (1/s)", "gain x 0.01, max Re (1/s)")

    def row(self) -> list:
        """The diagnosis as one table row, in the order of `COLUMNS`.

        Returns
        -------
        list
            Root real and |imaginary| parts, the shares, then the largest real parts.
        """
        return ([self.root.real, abs(self.root.imag)] + [self.shares[g] for g in STATE_GROUPS]
                + [self.max_real_rigid_body_held, self.max_real_inflow_held, self.max_real_strain_columns,
                   self.max_real_rate_columns, self.max_real_gain_x001])


def diagnose_strain_feedback(lin: LinearModel, K: np.ndarray) -> StrainFeedbackDiagnosis:
    """The closed loop A - B_c K of a gain K that uses strains and strain rates only (dataclass docstring).

    Parameters
    ----------
    lin : aselib.aircraft.bwb.flight.LinearModel
        The linear model (its last input, the thrust, is left out).
    K : numpy.ndarray, shape (n_controls, n)
        Gain u = -K x, nonzero only on the strain and strain-rate columns.

    Returns
    -------
    StrainFeedbackDiagnosis
        The most unstable root, its eigenvector shares and the closed loops with parts removed.

    Raises
    ------
    ValueError
        For a gain with nonzero columns beyond the strains and strain rates.
    """
    groups, nf = _groups(lin.index)
    nc = lin.B.shape[1] - 1
    Bc = lin.B[:, :nc]
    if np.any(K[:, 2 * nf:] != 0):
        raise ValueError("diagnose_strain_feedback expects a gain on strains and strain rates only")
    w, V = linalg.eig(lin.A - Bc @ K)
    k = int(np.argmax(np.where(np.abs(w) > 1e-8, w.real, -np.inf)))
    v = V[:, k] / np.linalg.norm(V[:, k])
    shares = {g: float(np.linalg.norm(v[s]) ** 2) for g, s in groups.items()}

    def held(drop):
        keep = np.setdiff1d(np.arange(lin.A.shape[0]), drop)
        return float(largest_root(lin.A[np.ix_(keep, keep)] - Bc[keep] @ K[:, keep]).real)

    def columns(cols):
        Kc = np.zeros_like(K)
        Kc[:, cols] = K[:, cols]
        return float(largest_root(lin.A - Bc @ Kc).real)

    rb = np.r_[np.arange(lin.A.shape[0])[groups["rigid body"]], groups["attitude"]]
    return StrainFeedbackDiagnosis(complex(w[k]), shares, held(rb),
                                   held(np.arange(lin.A.shape[0])[groups["inflow"]]),
                                   columns(np.arange(nf)), columns(np.arange(nf, 2 * nf)),
                                   float(largest_root(lin.A - 0.01 * Bc @ K).real))


@dataclass
class ClosedLoopStudy:
    """Largest real parts (1/s, altitude integrator excluded) at one trim: open loop; the full-state LQR with
    strain-only weights (and with the elevon servo); the strain-only designs (structural-subsystem LQR; the full
    gain with its rigid-body and inflow columns cut; the former with its sign flipped); the LQ-optimal output
    feedback on strains and strain rates (None when no stabilising start was available); and the diagnosis of the
    structural-subsystem gain; lqg: the largest real part with the full-state gain on a Kalman estimate from
    strain and strain-rate measurements (strain_lqg; None when the estimator cannot be stabilised).

    Attributes
    ----------
    speed : float
        Trim speed, m/s.
    open_loop : float
        Largest real part of the open loop, 1/s.
    lqr : float
        With the full-state LQR (strain-only weights), 1/s.
    lqr_servo : float
        With the full-state LQR and the elevon servo, 1/s; nan when no actuator time was given.
    strain_only : float
        With the structural-subsystem LQR (thesis eq. 2.26), 1/s.
    full_gain_cut : float
        With the full-state gain's rigid-body and inflow columns cut, 1/s.
    strain_only_flipped : float
        With the structural-subsystem gain's sign flipped, 1/s.
    max_gain : float
        max |K| of the full-state LQR, rad per strain unit.
    output_feedback : float or None
        With the LQ-optimal output feedback on strains and strain rates, 1/s; None when none was found.
    output_feedback_cost_ratio : float or None
        Its cost over the full-state LQR's (>= 1); None likewise.
    output_feedback_gain : numpy.ndarray or None
        Its gain embedded in the state vector (zero outside strains and strain rates); None likewise.
    lqg : float or None
        With the full-state gain on a Kalman estimate from strains and strain rates, 1/s; None when no
        estimator was found.
    diagnosis : StrainFeedbackDiagnosis
        Of the structural-subsystem gain.
    lqr_gain : numpy.ndarray
        The full-state LQR gain, u = -K x.
    """

    speed: float
    open_loop: float
    lqr: float
    lqr_servo: float
    strain_only: float
    full_gain_cut: float
    strain_only_flipped: float
    max_gain: float
    output_feedback: float | None
    output_feedback_cost_ratio: float | None
    output_feedback_gain: np.ndarray | None
    lqg: float | None
    diagnosis: StrainFeedbackDiagnosis
    lqr_gain: np.ndarray

    COLUMNS = ("speed (m/s)", "open loop max Re (1/s)", "LQR max Re (1/s)", "LQR with elevon servo, max Re (1/s)",
               "strain-only LQR (eq. 2.26) max Re (1/s)", "full gain, strain columns only, max Re (1/s)",
               "strain-only LQR, sign flipped, max Re (1/s)", "output feedback on strains, max Re (1/s)",
               "output feedback cost / LQR cost", "LQG on strains, max Re (1/s)", "max |K| (rad per strain unit)")

    def row(self) -> list:
        """The study as one table row, in the order of `COLUMNS` ("none found" for a missing entry).

        Returns
        -------
        list
            Speed, largest real parts, cost ratio and the largest gain entry.
        """
        none = lambda v: "none found" if v is None else v
        return [self.speed, self.open_loop, self.lqr, self.lqr_servo, self.strain_only, self.full_gain_cut,
                self.strain_only_flipped, none(self.output_feedback), none(self.output_feedback_cost_ratio),
                none(self.lqg), self.max_gain]


def output_feedback_design(lin: LinearModel, max_strain: float, max_strain_rate: float, max_control: float,
                           q_weight: float = 1.0, F0=None, max_iterations: int = 40, full=None):
    """LQ-optimal static output feedback u = -F (strains, strain rates) on the whole linear model (altitude left
    out), with the weights of strain_lqr (Bryson's rule on strains and strain rates, R on the control surfaces) and
    unit initial-state covariance.

    Parameters
    ----------
    lin : aselib.aircraft.bwb.flight.LinearModel
        The linear model.
    max_strain : float
        Bryson's-rule bound on the strains, 1/m.
    max_strain_rate : float
        Bryson's-rule bound on the strain rates, 1/(m s).
    max_control : float
        Bryson's-rule bound on the control deflections, rad.
    q_weight : float, optional
        Scale of Q. Default 1.
    F0 : array_like, optional
        Stabilising start, shape (n_controls, 2 nf); default zero (needs a stable open loop).
    max_iterations : int, optional
        Iteration limit of the descent. Default 40.
    full : aselib.aircraft.bwb.flight.StrainLQR, optional
        The full-state design of `strain_lqr` with these bounds and `q_weight` (its Q and R are the weights), when
        the caller has it; computed here by default.

    Returns
    -------
    sof : aselib.control.output_feedback.OutputFeedbackLQR
        The design (F over the 2 nf measured states).
    K : numpy.ndarray, shape (n_controls, n)
        The gain embedded in the state vector (zero outside strains and strain rates), u = -K x.
    """
    if full is None:
        full = strain_lqr(lin, max_strain, max_strain_rate, max_control, q_weight=q_weight)
    ix = lin.index
    nf = ix["q"].stop
    n = lin.A.shape[0]
    nc = lin.B.shape[1] - 1
    keep = np.array([i for i in range(n) if i != ix["h"]])
    A = lin.A[np.ix_(keep, keep)]
    B = lin.B[np.ix_(keep, np.arange(nc))]
    Q = full.Q[np.ix_(keep, keep)]
    C = np.zeros((2 * nf, len(keep)))
    C[np.arange(2 * nf), np.arange(2 * nf)] = 1.0       # strains and strain rates come first in the state vector
    sof = output_feedback_lqr(A, B, C, Q, full.R, F0=F0, max_iterations=max_iterations)
    K = np.zeros((nc, n))
    K[:, :2 * nf] = sof.F
    return sof, K


def strain_lqg(lin: LinearModel, K: np.ndarray, gust_sigma: float = 1.0, strain_noise: float = 1e-5,
               strain_rate_noise: float = 1e-4, process_floor: float = 1e-8):
    """Dynamic output feedback on strains and strain rates: the full-state gain K acting on a steady Kalman
    estimate of the state from strain and strain-rate measurements (LQG by the separation principle). Process
    noise: the per-strip gust input Bw with intensity gust_sigma^2 plus process_floor on every state (for
    numerical rank); measurement noise: strain_noise (1/m) and strain_rate_noise (1/(m s)) white. Altitude is left
    out (unobservable, feeds nothing back). Returns (largest real part of the closed loop of plant and
    estimator, the estimator's largest real part), or None when no stabilising estimator exists (an unstable
    mode the strains do not see).

    Parameters
    ----------
    lin : aselib.aircraft.bwb.flight.LinearModel
        The linear model (with its per-strip gust input matrix Bw).
    K : numpy.ndarray, shape (n_controls, n)
        Full-state gain, u = -K x.
    gust_sigma : float, optional
        Gust intensity on every strip's input, m/s. Default 1.
    strain_noise : float, optional
        Strain measurement noise intensity, 1/m. Default 1e-5.
    strain_rate_noise : float, optional
        Strain-rate measurement noise intensity, 1/(m s). Default 1e-4.
    process_floor : float, optional
        Process-noise intensity added on every state. Default 1e-8.

    Returns
    -------
    tuple of float or None
        (largest real part of plant and estimator closed loop, largest real part of the estimator), 1/s; None
        when the estimator Riccati equation has no stabilising solution.
    """
    ix = lin.index
    nf = ix["q"].stop
    n = lin.A.shape[0]
    nc = lin.B.shape[1] - 1
    keep = np.array([i for i in range(n) if i != ix["h"]])
    A = lin.A[np.ix_(keep, keep)]
    B = lin.B[np.ix_(keep, np.arange(nc))]
    Kk = K[:, keep]
    Bw = lin.Bw[keep]
    C = np.zeros((2 * nf, len(keep)))
    C[np.arange(2 * nf), np.arange(2 * nf)] = 1.0
    W = gust_sigma ** 2 * Bw @ Bw.T + process_floor * np.eye(len(keep))
    V = np.diag(np.r_[np.full(nf, strain_noise ** 2), np.full(nf, strain_rate_noise ** 2)])
    try:
        S = linalg.solve_continuous_are(A.T, C.T, W, V)
    except (np.linalg.LinAlgError, ValueError):
        return None
    L = S @ C.T @ np.linalg.inv(V)
    estimator = float(np.max(np.linalg.eigvals(A - L @ C).real))
    loop = np.block([[A, -B @ Kk], [L @ C, A - B @ Kk - L @ C]])
    return float(largest_root(loop).real), estimator


def closed_loop_study(lin: LinearModel, max_strain: float, max_strain_rate: float, max_control: float,
                      q_weight: float = 1.0, actuator_time: float | None = None, output_feedback_start=None,
                      output_feedback: bool = True) -> ClosedLoopStudy:
    """The closed-loop comparisons at one trim (ClosedLoopStudy). output_feedback_start: a stabilising start of
    the output-feedback design (e.g. the gain found at a lower speed); by default zero, which needs a stable open
    loop; without a stabilising start the output-feedback entries are None.

    Parameters
    ----------
    lin : aselib.aircraft.bwb.flight.LinearModel
        The linear model at the trim.
    max_strain : float
        Bryson's-rule bound on the strains, 1/m.
    max_strain_rate : float
        Bryson's-rule bound on the strain rates, 1/(m s).
    max_control : float
        Bryson's-rule bound on the control deflections, rad.
    q_weight : float, optional
        Scale of Q. Default 1.
    actuator_time : float, optional
        Elevon servo time constant for the `lqr_servo` entry, s; None (default) leaves it nan.
    output_feedback_start : array_like, optional
        A stabilising start of the output-feedback design, embedded in the state vector (e.g. a study's
        `output_feedback_gain` at a lower speed).
    output_feedback : bool, optional
        Attempt the output-feedback design. Default True.

    Returns
    -------
    ClosedLoopStudy
        The largest real parts of every closed loop compared.
    """
    nc = lin.B.shape[1] - 1
    Bc = lin.B[:, :nc]
    mx = lambda A: float(largest_root(A).real)
    full = strain_lqr(lin, max_strain, max_strain_rate, max_control, q_weight=q_weight)
    so = strain_lqr(lin, max_strain, max_strain_rate, max_control, q_weight=q_weight, feedback="strains")
    nf = lin.index["q"].stop
    K_cut = np.zeros_like(full.K)
    K_cut[:, :2 * nf] = full.K[:, :2 * nf]
    servo = (mx(closed_loop_matrix(lin, full, actuator_time=actuator_time)) if actuator_time is not None
             else float("nan"))
    sof_re = sof_ratio = sof_K = None
    if output_feedback:
        try:
            sof, sof_K = output_feedback_design(lin, max_strain, max_strain_rate, max_control, q_weight,
                                                F0=None if output_feedback_start is None
                                                else np.asarray(output_feedback_start)[:, :2 * nf], full=full)
            sof_re, sof_ratio = mx(lin.A - Bc @ sof_K), sof.cost / sof.state_feedback_cost
        except OutputFeedbackError:
            pass
    lqg = strain_lqg(lin, full.K)
    return ClosedLoopStudy(float(lin.trim.speed), mx(lin.A), mx(lin.A - Bc @ full.K), servo, mx(lin.A - Bc @ so.K),
                           mx(lin.A - Bc @ K_cut), mx(lin.A + Bc @ so.K), float(np.abs(full.K).max()),
                           sof_re, sof_ratio, sof_K, None if lqg is None else lqg[0],
                           diagnose_strain_feedback(lin, so.K), full.K)
