"""The 2-DOF mixed-norm LMI design of talk slides 52-64 applied to the flexible HALE aircraft (notebook 04).

Glue between :mod:`aselib.aircraft.hale.model` (the plant), :mod:`aselib.control.two_dof_plant` (the weighted generalised plant of
slide 52), :mod:`aselib.control.speed_lft` (the speed fit and LFT of slide 58) and :mod:`aselib.control.norm_lmi` (the LMIs):

* :class:`HaleDesignWeights`: W_u, W_ref, W_e, W_s, W_g of slide 52 and the rho_i of slide 57, from
  ``data/04_mixed_norm_lmi_design.yaml`` (all assumptions: the talk prints none);
* :func:`hale_design_plant`: the weighted plant, w = [ref_altitude, ref_airspeed, w_gust], u = [elevator, aileron],
  channels "tracking" (W_e e, W_u u) and "stress" (W_s sigma_root, W_u u), state names kept;
* :func:`fit_speed_family`: the plant at several speeds in one set of LMI coordinates (balancing, then optionally
  the Riccati coordinates), the quadratic fit of (A, B_u, B_w) in dV = (V - V0)/(0.2 V0) and its LFT (slide 58);
* :func:`map_gain`, :func:`target_state_gain`, :func:`closed_loop_poles`, :func:`closed_loop_system`: a gain
  designed on the reduced model applied to another model (more modes, lag and delay states), by state name (state
  feedback) or through that model's own sensors (output feedback);
* :func:`spanwise_stress_modal`: bending stress along the right wing per unit modal coordinate, for the
  "maximum stress vs span position" panels of slides 60, 62, 64.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Callable, Sequence

import control as ct
import numpy as np

from aselib.control import speed_lft
from aselib.control import two_dof_plant as two_dof
from aselib.datafile import DATA_DIR, load_parameters
from aselib.control.generalized_plant import GeneralizedPlant, balancing_scaling, unscale_gain
from aselib.control.norm_checks import riccati_coordinates

DESIGN_FILE = DATA_DIR / "04_mixed_norm_lmi_design.yaml"
TRACKED = ("altitude", "airspeed")
MEASURED = ("altitude", "pitch", "pitch_rate", "airspeed", "angle_of_attack")
STRESS = ("root_stress",)
CONTROLS = ("elevator", "aileron")


@dataclass(frozen=True)
class HaleDesignWeights:
    """Slide-52 weights (SI): W_u = 1/(k u_s), W_ref = diag(r_h, r_V)/(tau s + 1), W_e = diag(1/e_h, 1/e_V) (s + z)/(k (s + p))
    on the altitude and airspeed errors,
    W_s = 1/(k sigma_s), W_g = g_s (static), with k = output_scale; and the rho_i of the mixed objective.

    Attributes
    ----------
    output_scale : float
        k, the common scale of the weighted outputs.
    control_scale : float
        u_s, the control deflection scale, rad.
    reference_time_constant : float
        tau of the reference filter W_ref, s.
    error_scale : float
        e_h, the altitude-error scale, m.
    error_zero : float
        z of W_e, rad/s.
    error_pole : float
        p of W_e, rad/s (below z).
    stress_scale : float
        sigma_s, the root-stress scale, Pa.
    gust_intensity : float
        g_s, the gust intensity of W_g, m/s.
    rho_tracking : float
        rho_t, weight of the tracking H2 norm in the mixed objective (slide 57).
    rho_stress : float
        rho_s, weight of the stress generalised-H2 norm.
    rho_uncertainty : float
        Weight on gamma of the LFT channel (slide 54); tried, not in the final design.
    airspeed_error_scale : float
        e_V, the airspeed-error scale in W_e, m/s.
    reference_scale : float
        r_h, the altitude reference intensity in W_ref, m.
    airspeed_reference_scale : float
        r_V, the airspeed reference intensity in W_ref, m/s.

    Raises
    ------
    ValueError
        If a weight is not a positive finite number, or error_pole is not below error_zero.
    """

    output_scale: float
    control_scale: float            # rad
    reference_time_constant: float  # s
    error_scale: float              # m, altitude error
    error_zero: float               # rad/s
    error_pole: float               # rad/s
    stress_scale: float             # Pa
    gust_intensity: float           # m/s
    rho_tracking: float
    rho_stress: float
    rho_uncertainty: float          # on gamma of the LFT channel (slide 54); tried, not in the final design
    airspeed_error_scale: float     # m/s: the airspeed error's scale in W_e (same dynamics)
    reference_scale: float          # m: altitude reference intensity in W_ref
    airspeed_reference_scale: float  # m/s: airspeed reference intensity in W_ref

    def __post_init__(self):
        for f in fields(self):
            v = getattr(self, f.name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ValueError(f"weight {f.name} must be a positive finite number, got {v!r}")
        if self.error_pole >= self.error_zero:
            raise ValueError(f"W_e: error_pole ({self.error_pole}) must be below error_zero ({self.error_zero}) "
                             "so that the weight is larger at low frequency")

    @classmethod
    def from_file(cls, path=DESIGN_FILE, **overrides) -> "HaleDesignWeights":
        """The weights of the design file (``weights.*``), in SI, with some replaced.

        Parameters
        ----------
        path : str or pathlib.Path, optional
            The design file; default the project's (``DESIGN_FILE``).
        **overrides : float
            Weights to replace, by field name.

        Returns
        -------
        HaleDesignWeights
            The weights.

        Raises
        ------
        TypeError
            For an override that names no weight.
        """
        p = load_parameters(path)
        values = {f.name: p.si(f"weights.{f.name}") for f in fields(cls)}
        unknown = set(overrides) - set(values)
        if unknown:
            raise TypeError(f"unknown weight(s) {sorted(unknown)}")
        values.update(overrides)
        return cls(**values)

    def systems(self) -> dict:
        """Keyword arguments of :func:`aselib.control.two_dof_plant.two_dof_plant`.

        Returns
        -------
        dict
            ``W_u``, ``W_ref``, ``W_e``, ``W_s`` (static gains or python-control systems) and ``W_d``.
        """
        k = self.output_scale
        shape = ct.ss(ct.tf([1.0, self.error_zero], [k, k * self.error_pole]))
        W_e = ct.append(shape * (1.0 / self.error_scale), shape * (1.0 / self.airspeed_error_scale))
        return dict(W_u=1.0 / (k * self.control_scale),
                    W_ref=ct.append(ct.ss(ct.tf([self.reference_scale], [self.reference_time_constant, 1.0])),
                                    ct.ss(ct.tf([self.airspeed_reference_scale],
                                                [self.reference_time_constant, 1.0]))),
                    W_e=W_e,
                    W_s=1.0 / (k * self.stress_scale), W_d=self.gust_intensity)


def hale_design_plant(model, weights: HaleDesignWeights, *, tracked: Sequence[str] = TRACKED,
                      measured: Sequence[str] = MEASURED, tracking_sees_gust: bool = False) -> GeneralizedPlant:
    """The weighted 2-DOF generalised plant (slides 52-53) of a HaleModel; state names 'G_<state>' and weights'.

    The tracking channel (z_rigid = {e, u}) sees the references only (the rigid-body manoeuvre), unless
    `tracking_sees_gust`; the stress channel (z_flexible = {s, u}) sees the references and the gust.

    Parameters
    ----------
    model : aselib.aircraft.hale.model.HaleModel
        The linear aircraft model.
    weights : HaleDesignWeights
        The slide-52 weights.
    tracked : sequence of str, optional
        Tracked outputs (default altitude and airspeed, ``TRACKED``).
    measured : sequence of str, optional
        Measured outputs (``MEASURED``).
    tracking_sees_gust : bool, optional
        Let the tracking channel see the gust too. Default False.

    Returns
    -------
    aselib.control.generalized_plant.GeneralizedPlant
        The weighted plant, with channels ``tracking`` and ``stress``.
    """
    outputs = list(dict.fromkeys(list(measured) + list(tracked) + list(STRESS)))
    G = model.select(outputs, list(CONTROLS) + ["gust"])
    P = two_dof.two_dof_plant(G, control_inputs=list(CONTROLS), disturbances=["gust"], measured=list(measured),
                              tracked=list(tracked), stress=list(STRESS), **weights.systems())
    if tracking_sees_gust:
        return P
    kw = {f: getattr(P, f) for f in P.__dataclass_fields__}
    kw["channel_inputs"] = {"tracking": [f"ref_{t}" for t in tracked], "stress": list(P.w_names)}
    return GeneralizedPlant(**kw)


@dataclass
class SpeedFamily:
    """Design plants at the fit speeds in the LMI coordinates x = T x_s (T = `coordinates`), the quadratic fits and
    the LFT of slide 58.

    Attributes
    ----------
    speeds : numpy.ndarray
        The fit speeds, m/s.
    V0 : float
        The nominal speed, m/s.
    scale : float
        The speed normalisation: dV = (V - V0) / (scale V0).
    coordinates : numpy.ndarray
        T, x = T x_s: a diagonal balancing, times the Riccati coordinates if asked.
    plants : list of aselib.control.generalized_plant.GeneralizedPlant
        The design plants at `speeds`, in the coordinates x_s.
    fit_A, fit_B_u, fit_B_w : aselib.control.speed_lft.QuadraticFit
        Quadratic fits in dV of A, B_u and B_w.
    lft : aselib.control.speed_lft.SpeedLft
        The LFT factorisation of the fit (slide 58).
    """

    speeds: np.ndarray
    V0: float
    scale: float
    coordinates: np.ndarray         # T, x = T x_s: a diagonal balancing, times the Riccati coordinates if asked
    plants: list                    # GeneralizedPlants at `speeds`, in the coordinates x_s
    fit_A: speed_lft.QuadraticFit
    fit_B_u: speed_lft.QuadraticFit
    fit_B_w: speed_lft.QuadraticFit
    lft: speed_lft.SpeedLft

    def to_coordinates(self, plant: GeneralizedPlant) -> GeneralizedPlant:
        """A design plant (of the same structure, physical states) in this family's coordinates.

        Parameters
        ----------
        plant : aselib.control.generalized_plant.GeneralizedPlant
            The plant, physical states.

        Returns
        -------
        aselib.control.generalized_plant.GeneralizedPlant
            The plant in the coordinates x_s.
        """
        return plant.transform_states(self.coordinates)

    def physical_gain(self, K) -> np.ndarray:
        """A state-feedback gain of the family's plants as a gain on the physical states (K T^-1).

        Parameters
        ----------
        K : array_like, shape (n_u, n_x)
            Gain on the family's coordinates x_s.

        Returns
        -------
        numpy.ndarray, shape (n_u, n_x)
            Gain on the physical states.
        """
        return unscale_gain(K, self.coordinates)

    @property
    def nominal(self) -> GeneralizedPlant:
        """The fitted plant at dV = 0 (the LFT's nominal matrices)."""
        return self.plants[0].with_A(self.fit_A.terms[0], self.fit_B_u.terms[0], self.fit_B_w.terms[0])

    def fitted_plant(self, V: float) -> GeneralizedPlant:
        """The nominal design plant with A, B_u, B_w of the quadratic fit at speed V.

        Parameters
        ----------
        V : float
            Speed, m/s.

        Returns
        -------
        aselib.control.generalized_plant.GeneralizedPlant
            The fitted plant, coordinates x_s.
        """
        return self.plants[0].with_A(self.fit_A(V), self.fit_B_u(V), self.fit_B_w(V))

    def lft_plant(self, V: float) -> GeneralizedPlant:
        """The nominal design plant with A, B_u, B_w rebuilt from the LFT at speed V (equals :meth:`fitted_plant`).

        Parameters
        ----------
        V : float
            Speed, m/s.

        Returns
        -------
        aselib.control.generalized_plant.GeneralizedPlant
            The plant, coordinates x_s.
        """
        A, B, Bw = self.lft.reconstruct(float(speed_lft.normalized_speed(V, self.V0, self.scale)))
        return self.plants[0].with_A(A, B, Bw)

    def with_uncertainty_channel(self, plant: GeneralizedPlant, name: str = "delta") -> GeneralizedPlant:
        """`plant` (the nominal or a fitted vertex) with the LFT channel u_delta -> y_delta of slide 54 appended;
        for a vertex other than the nominal the channel keeps the nominal's matrices, so an LMI on it belongs at
        the nominal vertex only (``ChannelSpec(..., vertices=(k,))``).

        Parameters
        ----------
        plant : aselib.control.generalized_plant.GeneralizedPlant
            The nominal or a fitted vertex plant, coordinates x_s.
        name : str, optional
            Name of the channel. Default ``"delta"``.

        Returns
        -------
        aselib.control.generalized_plant.GeneralizedPlant
            The plant with the channel's inputs first in w.
        """
        with_channel = speed_lft.add_uncertainty_channel(self.nominal, self.lft, name)
        r = self.lft.B_delta.shape[1]
        return with_channel.with_A(plant.A, plant.B_u, np.hstack([with_channel.B_w[:, :r], plant.B_w]))

    def polygon_plants(self, V_min: float, V_max: float, n_tangents: int = 4) -> list:
        """The fitted plant at the vertices of the polygon covering (dV, dV^2) for V_min <= V <= V_max
        (:func:`aselib.control.speed_lft.covering_polygon`): LMIs at these vertices hold for every speed between.

        Parameters
        ----------
        V_min, V_max : float
            The speed range, m/s.
        n_tangents : int, optional
            Tangent points on the parabola dV^2 of the covering polygon. Default 4.

        Returns
        -------
        list of aselib.control.generalized_plant.GeneralizedPlant
            One plant per vertex.
        """
        lo, hi = (float(speed_lft.normalized_speed(V, self.V0, self.scale)) for V in (V_min, V_max))
        return speed_lft.polytope_plants(self.nominal, self.fit_A.terms, self.fit_B_u.terms, self.fit_B_w.terms,
                                         speed_lft.covering_polygon(lo, hi, n_tangents))

    def relative_misfit(self, plant: GeneralizedPlant, V: float) -> float:
        """max |[A B_u B_w]_fit(V) - [A B_u B_w]_plant| / max |[A B_u B_w]_plant| for a plant at V in the family's
        coordinates (see :meth:`to_coordinates`).

        Parameters
        ----------
        plant : aselib.control.generalized_plant.GeneralizedPlant
            The real plant at V, in the family's coordinates.
        V : float
            Its speed, m/s.

        Returns
        -------
        float
            The relative misfit of the fit.
        """
        real = np.hstack([plant.A, plant.B_u, plant.B_w])
        fit = np.hstack([self.fit_A(V), self.fit_B_u(V), self.fit_B_w(V)])
        return float(np.abs(fit - real).max() / np.abs(real).max())


def fit_speed_family(build: Callable[[float], GeneralizedPlant], speeds: Sequence[float], V0: float,
                     scale: float = 0.2, scaling=None, riccati_channel: str | None = None,
                     lft_rtol: float = 1e-9) -> SpeedFamily:
    """Build the design plant at each speed (`build(V)`), put them all in one set of coordinates, fit A, B_u, B_w
    quadratically in dV and factor the fit into the LFT.

    Coordinates: a diagonal balancing of the plant nearest V0 (unless `scaling` is given) and then, if
    `riccati_channel` names a channel, the Riccati coordinates of that plant and channel
    (:func:`aselib.control.norm_checks.riccati_coordinates`: the H2 optimum's Gramian becomes ~ I, which conditions
    the LMIs).

    Parameters
    ----------
    build : callable
        ``build(V)`` -> the design plant at speed V (physical states).
    speeds : sequence of float
        The fit speeds, m/s (at least three).
    V0 : float
        The nominal speed, m/s.
    scale : float, optional
        Speed normalisation, dV = (V - V0) / (scale V0). Default 0.2.
    scaling : array_like, optional
        Diagonal state scaling replacing the balancing.
    riccati_channel : str, optional
        Channel whose Riccati coordinates are used.
    lft_rtol : float, optional
        Relative rank tolerance of the LFT factorisation. Default 1e-9.

    Returns
    -------
    SpeedFamily
        The plants, fits and LFT.
    """
    speeds = np.asarray(speeds, dtype=float)
    raw = [build(float(V)) for V in speeds]
    near = int(np.argmin(np.abs(speeds - V0)))
    if scaling is None:
        scaling = balancing_scaling(raw[near].A)
    T = np.diag(np.asarray(scaling, dtype=float))
    if riccati_channel is not None:
        T = T @ riccati_coordinates(raw[near].scale_states(scaling), riccati_channel)
    plants = [P.transform_states(T) for P in raw]
    fA = speed_lft.fit_quadratic(speeds, [P.A for P in plants], V0, scale)
    fB = speed_lft.fit_quadratic(speeds, [P.B_u for P in plants], V0, scale)
    fW = speed_lft.fit_quadratic(speeds, [P.B_w for P in plants], V0, scale)
    lft = speed_lft.speed_lft(fA.terms, fB.terms, fW.terms, rtol=lft_rtol)
    return SpeedFamily(speeds, float(V0), float(scale), T, plants, fA, fB, fW, lft)


# -- gains across models ----------------------------------------------------------------------------------------
def map_gain(K, from_names: Sequence[str], to_names: Sequence[str]) -> np.ndarray:
    """A state-feedback gain over states `from_names` re-indexed to states `to_names` (zero gain on states the
    design model lacks). Every designed state must exist in the target.

    Parameters
    ----------
    K : array_like, shape (n_u, len(from_names))
        The gain.
    from_names : sequence of str
        The design model's state names.
    to_names : sequence of str
        The target model's state names.

    Returns
    -------
    numpy.ndarray, shape (n_u, len(to_names))
        The re-indexed gain.

    Raises
    ------
    ValueError
        If K's columns do not match `from_names` or a designed state is missing from the target.
    """
    K = np.atleast_2d(np.asarray(K, dtype=float))
    if K.shape[1] != len(from_names):
        raise ValueError(f"K has {K.shape[1]} columns for {len(from_names)} state names")
    index = {n: i for i, n in enumerate(to_names)}
    missing = [n for n in from_names if n not in index]
    if missing:
        raise ValueError(f"the target model lacks the designed states {missing}")
    out = np.zeros((K.shape[0], len(to_names)))
    for j, n in enumerate(from_names):
        out[:, index[n]] = K[:, j]
    return out


def target_state_gain(K, design: GeneralizedPlant, target: GeneralizedPlant, feedback: str = "state") -> np.ndarray:
    """The gain of `design` (physical states) as a state gain of `target` (a design plant of another model).

    feedback="state": u = K x, re-indexed by state name (:func:`map_gain`). feedback="output": u = K y with the
    target's own measurements (same names as the design's, no feedthrough from w), i.e. K C_y of the target.

    Parameters
    ----------
    K : array_like or controller
        The gain of `design` on its physical states (``"state"``), on its measurements (``"output"``), or a
        full-order controller with A, B, C, D (``"dynamic"``).
    design : aselib.control.generalized_plant.GeneralizedPlant
        The unscaled design plant K was designed on.
    target : aselib.control.generalized_plant.GeneralizedPlant
        A design plant of the model the loop is closed around.
    feedback : str, optional
        ``"state"`` (default), ``"output"`` or ``"dynamic"``.

    Returns
    -------
    numpy.ndarray
        The gain on the target's states.

    Raises
    ------
    ValueError
        For another `feedback`, measurements named differently, or a target with a feedthrough from w to y.
    """
    if feedback == "state":
        return map_gain(K, design.x_names, target.x_names)
    if feedback != "output":
        raise ValueError(f"feedback must be 'state' or 'output', got {feedback!r}")
    if tuple(target.y_names or ()) != tuple(design.y_names or ()):
        raise ValueError(f"the target measures {target.y_names}, the design {design.y_names}")
    if np.any(target.D_yw != 0):
        raise ValueError("the target's measurements have a feedthrough from w; u = K y is then not u = K' x")
    return np.atleast_2d(np.asarray(K, dtype=float)) @ target.C_y


def closed_loop_poles(K, design: GeneralizedPlant, target: GeneralizedPlant, feedback: str = "state") -> np.ndarray:
    """Closed-loop poles of `target` (a design plant of another model, unscaled) under the gain K of `design`
    (feedback "state" or "output": a static gain; "dynamic": K a full-order controller with A, B, C, D on the
    target's measurements, :mod:`aselib.control.dynamic_lmi`).

    Parameters
    ----------
    K : array_like or controller
        The gain of `design` on its physical states (``"state"``), on its measurements (``"output"``), or a
        full-order controller with A, B, C, D (``"dynamic"``).
    design : aselib.control.generalized_plant.GeneralizedPlant
        The unscaled design plant K was designed on.
    target : aselib.control.generalized_plant.GeneralizedPlant
        A design plant of the model the loop is closed around.
    feedback : str, optional
        ``"state"`` (default), ``"output"`` or ``"dynamic"``.

    Returns
    -------
    numpy.ndarray of complex
        The eigenvalues of the closed loop.
    """
    A, _ = augmented_loop(K, design, target, feedback)
    return np.linalg.eigvals(A)


def augmented_loop(K, design: GeneralizedPlant, target: GeneralizedPlant, feedback: str = "state"):
    """(A_cl, U) of `target` closed by K: states [x; x_K] (x_K only for a dynamic controller) and u = U [x; x_K].

    feedback "state"/"output": u = K x or K y (:func:`target_state_gain`); "dynamic": x_K' = A_K x_K + B_K y,
    u = C_K x_K + D_K y with the target's own measurements y = C_y x (same names as the design's, no feedthrough).

    Parameters
    ----------
    K : array_like or controller
        The gain of `design` on its physical states (``"state"``), on its measurements (``"output"``), or a
        full-order controller with A, B, C, D (``"dynamic"``).
    design : aselib.control.generalized_plant.GeneralizedPlant
        The unscaled design plant K was designed on.
    target : aselib.control.generalized_plant.GeneralizedPlant
        A design plant of the model the loop is closed around.
    feedback : str, optional
        ``"state"`` (default), ``"output"`` or ``"dynamic"``.

    Returns
    -------
    A_cl : numpy.ndarray
        Closed-loop state matrix.
    U : numpy.ndarray
        The control as a gain on [x; x_K].

    Raises
    ------
    ValueError
        For a dynamic controller with measurements named differently or a feedthrough from w to y (and as
        :func:`target_state_gain`).
    """
    if feedback != "dynamic":
        Kt = target_state_gain(K, design, target, feedback)
        return target.A + target.B_u @ Kt, Kt
    if tuple(target.y_names or ()) != tuple(design.y_names or ()):
        raise ValueError(f"the target measures {target.y_names}, the design {design.y_names}")
    if np.any(target.D_yw != 0):
        raise ValueError("the target's measurements have a feedthrough from w; the loop would need D_yw")
    Cy, Bu = target.C_y, target.B_u
    U = np.hstack([K.D @ Cy, K.C])
    A = np.block([[target.A + Bu @ K.D @ Cy, Bu @ K.C], [K.B @ Cy, K.A]])
    return A, U


@dataclass
class ClosedLoop:
    """Closed loop of a HaleModel with the weights' states and u = K x: inputs [ref_altitude (m), ref_airspeed
    (m/s), gust (m/s)]; outputs the model's outputs, then the controls, then the modal coordinates xi.

    Attributes
    ----------
    sys : control.StateSpace
        The closed loop.
    output_names : list of str
        Names of its outputs.
    n_modes : int
        Number of modal coordinates among the outputs.
    """

    sys: ct.StateSpace
    output_names: list
    n_modes: int

    def simulate(self, t, ref_altitude=0.0, ref_airspeed=0.0, gust=0.0) -> dict:
        """The closed loop's response to reference and gust time histories.

        Parameters
        ----------
        t : array_like
            Uniform time grid, s.
        ref_altitude : float or array_like, optional
            Altitude reference increment, m (scalar: held). Default 0.
        ref_airspeed : float or array_like, optional
            Airspeed reference increment, m/s. Default 0.
        gust : float or array_like, optional
            Vertical gust velocity, m/s. Default 0.

        Returns
        -------
        dict of str to numpy.ndarray
            Each output's time history by name, and ``"t"``.

        Raises
        ------
        FloatingPointError
            If an output becomes non-finite.
        """
        t = np.asarray(t, dtype=float)
        U = np.vstack([np.broadcast_to(np.asarray(v, float), t.shape) for v in (ref_altitude, ref_airspeed, gust)])
        resp = ct.forced_response(self.sys, t, U)
        y = np.asarray(resp.outputs)
        if not np.all(np.isfinite(y)):
            raise FloatingPointError("the closed-loop simulation diverged (non-finite outputs)")
        return {name: y[i] for i, name in enumerate(self.output_names)} | {"t": t}


def closed_loop_system(model, K, design: GeneralizedPlant, weights: HaleDesignWeights,
                       feedback: str = "state") -> ClosedLoop:
    """u = K x or u = K y (`feedback`; K from the unscaled `design` plant), or a dynamic controller K
    (feedback "dynamic", see :func:`augmented_loop`), closed around `model` (any HaleModel with the designed
    states, or the designed measurements).

    The weights' states (reference filter, error weights) are the controller's states; the gust enters in m/s.

    Parameters
    ----------
    model : aselib.aircraft.hale.model.HaleModel
        The model the loop is closed around.
    K : array_like or controller
        The gain (or dynamic controller) of `design`.
    design : aselib.control.generalized_plant.GeneralizedPlant
        The unscaled design plant.
    weights : HaleDesignWeights
        The weights (their states become the controller's).
    feedback : str, optional
        ``"state"`` (default), ``"output"`` or ``"dynamic"``.

    Returns
    -------
    ClosedLoop
        The closed loop, inputs [ref_altitude, ref_airspeed, gust].
    """
    P = hale_design_plant(model, weights)
    A, Kf = augmented_loop(K, design, P, feedback)
    n_aug = A.shape[0]
    names = model.state_names
    E = np.zeros((len(names), n_aug))
    for i, n in enumerate(names):
        E[i, P.x_names.index(f"G_{n}")] = 1.0
    s = model.sys
    iu = [model.input_index(c) for c in CONTROLS]
    ig = model.input_index("gust")
    B = np.zeros((n_aug, P.B_w.shape[1]))
    B[:P.n_states] = P.B_w @ np.diag([1.0 / weights.reference_scale, 1.0 / weights.airspeed_reference_scale,
                                      1.0 / weights.gust_intensity])
    C_out = np.asarray(s.C) @ E + np.asarray(s.D)[:, iu] @ Kf
    D_out = np.zeros((s.C.shape[0], B.shape[1]))
    D_out[:, -1] = np.asarray(s.D)[:, ig]
    xi = [names.index(n) for n in names if n.startswith("xi_")]
    C = np.vstack([C_out, Kf, E[xi]])
    D = np.vstack([D_out, np.zeros((len(CONTROLS) + len(xi), B.shape[1]))])
    out = list(model.output_names) + list(CONTROLS) + [names[i] for i in xi]
    return ClosedLoop(ct.ss(A, B, C, D), out, len(xi))


def simulate_cases(simulation_model: Callable, gains: dict, design: GeneralizedPlant, weights: HaleDesignWeights,
                   feedback: dict, span: "SpanwiseStress", cases: Sequence, *, altitude_command: float,
                   gust_amplitude: float, gust_length: float, gust_start: float) -> dict:
    """The responses of slides 59-64 (and 76): for each case (kind, V, duration, dt), kind "maneuver" (an altitude
    step of `altitude_command` m at t = 0) or "gust" (a 1-cos gust of `gust_amplitude` m/s and `gust_length` m,
    starting at `gust_start` s), and each controller of `gains` (u = K x or K y, `feedback[name]`, designed on
    `design`), the closed loop around simulation_model(V). Returns {(kind, V, name): response}, each response the
    ClosedLoop.simulate dict plus "max_stress": the spanwise maximum over time of |sigma_trim(y) + dsigma(y, t)|.

    Parameters
    ----------
    simulation_model : callable
        ``simulation_model(V)`` -> the HaleModel flown at speed V.
    gains : dict
        Controller name -> gain or controller.
    design : aselib.control.generalized_plant.GeneralizedPlant
        The unscaled design plant.
    weights : HaleDesignWeights
        The weights.
    feedback : dict of str to str
        Controller name -> ``"state"``, ``"output"`` or ``"dynamic"``.
    span : SpanwiseStress
        The spanwise stress per mode.
    cases : sequence of tuple
        ``(kind, V m/s, duration s, dt s)``.
    altitude_command : float
        Altitude step, m.
    gust_amplitude : float
        Gust amplitude, m/s.
    gust_length : float
        Gust length, m.
    gust_start : float
        Gust start time, s.

    Returns
    -------
    dict
        ``(kind, V, name)`` -> response dict (with ``"max_stress"``, Pa).

    Raises
    ------
    ValueError
        For a case kind other than ``"maneuver"`` or ``"gust"``.
    """
    from aselib.dynamics.gusts import one_minus_cosine_gust_by_length

    responses = {}
    for kind, V, T, dt in cases:
        if kind not in ("maneuver", "gust"):
            raise ValueError(f"case kind must be 'maneuver' or 'gust', got {kind!r}")
        model = simulation_model(V)
        t = np.arange(0.0, T + dt / 2, dt)
        trim_stress = span.stress(model.trim.xi)
        for name, K in gains.items():
            loop = closed_loop_system(model, K, design, weights, feedback[name])
            if kind == "maneuver":
                r = loop.simulate(t, ref_altitude=np.where(t >= 0, altitude_command, 0.0))
            else:
                r = loop.simulate(t, gust=one_minus_cosine_gust_by_length(V * t, gust_amplitude, gust_length,
                                                                           V * gust_start))
            xi = np.vstack([r[f"xi_{i + 1}"] for i in range(loop.n_modes)])
            r["max_stress"] = np.abs(trim_stress[:, None] + span.stress(xi)).max(axis=1)
            responses[(kind, V, name)] = r
    return responses


# -- spanwise stress ------------------------------------------------------------------------------------------------
@dataclass
class SpanwiseStress:
    """Bending stress at the inboard end of each right-wing element per unit modal coordinate (Pa), tip-up
    bending positive (outer fibre), by the mode-displacement method as the model's root_stress.

    Attributes
    ----------
    y : numpy.ndarray
        Spanwise station of each element's inboard end, m (root = 0).
    per_mode : numpy.ndarray, shape (n_elements, n_modes)
        Stress per unit modal coordinate, Pa.
    """

    y: np.ndarray                   # spanwise station of each element's inboard end (m, root = 0)
    per_mode: np.ndarray            # (n_elements, n_modes)

    def stress(self, xi) -> np.ndarray:
        """sigma(y) for modal coordinates xi (n_modes,) or (n_modes, n_t) -> (n_elements,) or (n_elements, n_t).

        Parameters
        ----------
        xi : array_like, shape (n_modes,) or (n_modes, n_t)
            Modal coordinates.

        Returns
        -------
        numpy.ndarray, shape (n_elements,) or (n_elements, n_t)
            Stress, Pa.
        """
        return self.per_mode @ np.asarray(xi, dtype=float)


def spanwise_stress_modal(ac) -> SpanwiseStress:
    """The bending stress along the right wing per unit modal coordinate (mode-displacement method).

    Each element's end moment under each mode over its tube's section modulus; the sign set by a unit upward tip
    force so that tip-up bending is positive.

    Parameters
    ----------
    ac : aselib.aircraft.hale.structure.HaleAircraft
        The aircraft.

    Returns
    -------
    SpanwiseStress
        Stations and stress per mode.
    """
    beam, root, tip = ac.beam, ac.root_node, ac.tip_node
    elements = list(range(root, tip))
    free = np.setdiff1d(np.arange(beam.n_dof), np.r_[6 * root:6 * root + 6])
    probe_f = np.zeros(beam.n_dof)
    probe_f[6 * tip + 2] = -1.0                     # unit upward tip force: sets the tip-up sign per element
    probe = np.zeros(beam.n_dof)
    probe[free] = np.linalg.solve(ac.K[np.ix_(free, free)], probe_f[free])
    rows, ys = [], []
    for e in elements:
        sign = np.sign(beam.element_end_forces(e, probe)[4])
        r, t = ac.outer_radius[e], ac.wall[e]
        modulus = np.pi / 4 * (r**4 - (r - t) ** 4) / r
        rows.append([sign * beam.element_end_forces(e, ac.modes.shapes[:, k])[4] / modulus
                     for k in range(ac.n_modes)])
        ys.append(abs(beam.nodes[e, 1] - beam.nodes[root, 1]))
    return SpanwiseStress(np.asarray(ys), np.asarray(rows))


# -- the two designs of the notebook ------------------------------------------------------------------------------
def h2_specs() -> list:
    """The "H2" controller: the H2 norm of the tracking channel alone (z_rigid, slide 53).

    Returns
    -------
    list of aselib.control.norm_lmi.ChannelSpec
        One H2 specification on the tracking channel.
    """
    from aselib.control.norm_lmi import ChannelSpec

    return [ChannelSpec("tracking", "h2")]


def mixed_specs(weights: HaleDesignWeights) -> list:
    """The mixed controller: rho_t alpha_H2(tracking) + rho_s alpha_Hg(stress) (slide 57, without the H-infinity
    uncertainty term, which is replaced by imposing the LMIs at several speeds).

    Parameters
    ----------
    weights : HaleDesignWeights
        Its rho_tracking and rho_stress weigh the two terms.

    Returns
    -------
    list of aselib.control.norm_lmi.ChannelSpec
        H2 on tracking, generalised H2 on stress.
    """
    from aselib.control.norm_lmi import ChannelSpec

    return [ChannelSpec("tracking", "h2", weights.rho_tracking), ChannelSpec("stress", "hg", weights.rho_stress)]
