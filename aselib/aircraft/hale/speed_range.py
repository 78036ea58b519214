"""The mixed-norm designs of notebook 04 across the speed range (talk, slides 54-58): the slowest closed-loop pole on
the real models between the design speeds, the polytopic route over a covering polygon, and where a response of an
unstable loop stops saying anything.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np

from aselib.aircraft.hale.norm_design import closed_loop_poles
from aselib.control import norm_lmi as nl
from aselib.control.lmi import LmiError

#: 1/s: slowest poles this close to the imaginary axis (time constants above 55 min) are the neutral speed mode;
#: their sign and size are solver round-off, so they are reported as neutral, not as stable or unstable
NEUTRAL_POLE = 3e-4


def worst_pole(K_physical, design_plant: Callable, V0: float, speeds: Sequence[float], feedback: str = "state") -> float:
    """The largest real part of the closed-loop poles over a grid of speeds, on the real (not the fitted) models.

    Parameters
    ----------
    K_physical : numpy.ndarray or StateSpace
        The gain in the physical coordinates of the plant at `V0` (``SpeedFamily.physical_gain``), or the output
        feedback gain or dynamic controller (see `feedback`).
    design_plant : callable
        ``design_plant(V) -> GeneralizedPlant``, the weighted plant at speed V.
    V0 : float
        The speed whose plant defines the gain's coordinates, m/s.
    speeds : sequence of float
        Speeds of the check, m/s.
    feedback : {"state", "output", "dynamic"}
        What `K_physical` is (:func:`aselib.aircraft.hale.norm_design.closed_loop_poles`).

    Returns
    -------
    float
        max over the speeds of max Re(pole), 1/s.
    """
    P_design = design_plant(V0)
    return max(closed_loop_poles(K_physical, P_design, design_plant(V), feedback).real.max() for V in speeds)


def describe_worst_pole(worst: float) -> str:
    """The slowest pole in words: neutral within :data:`NEUTRAL_POLE` of the axis, else its value."""
    if abs(worst) < NEUTRAL_POLE:
        return "slowest pole within 3e-4 1/s of the axis: the neutral speed mode"
    return f"max Re(pole) = {worst:.2g} 1/s"


def saved_slowest_pole(max_real_parts: Sequence[float]) -> tuple[float, str]:
    """The slowest pole over a speed grid as it is saved: 0 when neutral (within :data:`NEUTRAL_POLE` of the axis,
    where its sign and size are solver round-off), else its value.

    Parameters
    ----------
    max_real_parts : sequence of float
        max Re(pole) at each speed, 1/s.

    Returns
    -------
    value : float
        The saved value, 1/s.
    remark : str
        What the note adds: why a neutral pole is saved as 0, or nothing.
    """
    worst = float(max(max_real_parts))
    if abs(worst) < NEUTRAL_POLE:
        return 0.0, " (within +-3e-4 1/s of the axis: neutral, saved as 0)"
    return worst, ""


@dataclass(frozen=True)
class PolytopeRoute:
    """The polytopic route over one speed range.

    Attributes
    ----------
    design : object or None
        The mixed-norm design with one Lyapunov matrix at the polygon's vertices, or None when the LMIs are
        infeasible (or the solver failed).
    message : str
        The outcome in words: the check on the real models, or the solver's certificate/failure.
    """

    design: object | None
    message: str


def polytope_route(family, V_min: float, V_max: float, tangents: int, specs, check: Callable[[object, np.ndarray],
                   float], *, solver: str, n_check: int = 17) -> PolytopeRoute:
    """Mixed H2/Hg LMIs with one X at the vertices of the polygon covering (dV, dV^2) over [V_min, V_max]
    (``SpeedFamily.polygon_plants``); the gain is then checked on the real models over the range.

    Parameters
    ----------
    family : SpeedFamily
        The fitted speed family.
    V_min, V_max : float
        The speed range, m/s.
    tangents : int
        Tangents of the covering polygon.
    specs : list of ChannelSpec
        The channel specifications.
    check : callable
        ``check(K_physical, speeds) -> worst Re(pole)`` on the real models (e.g. :func:`worst_pole`).
    solver : str
        The conic solver.
    n_check : int, optional
        Speeds of the check (default 17).

    Returns
    -------
    PolytopeRoute
        The design (None when infeasible) and the outcome.
    """
    try:
        d = nl.synthesize(family.polygon_plants(V_min, V_max, tangents), specs, solver=solver, accept_inaccurate=True)
    except LmiError as exc:
        return PolytopeRoute(None, str(exc))
    worst = check(family.physical_gain(d.K), np.linspace(V_min, V_max, n_check))
    return PolytopeRoute(d, f"gain found ({d.solution.status}); on the real models {V_min:.1f}-{V_max:.1f} m/s: "
                            f"{describe_worst_pole(worst)}")


def cut_index(response: dict, stable_responses: Sequence[dict], *, quantities=("load_factor", "altitude",
              "root_bending_moment"), factor: float = 3.0) -> int:
    """How many samples of an unstable loop's response to show: up to where a quantity first leaves `factor` times
    the range of the stable loops' curves (after that the growth is exponential and says nothing; before it the
    response is a deterministic transient); all when there is no stable loop to compare with or it never leaves.

    Parameters
    ----------
    response : dict
        The unstable loop's response (``"t"`` and the `quantities`, arrays of one length).
    stable_responses : sequence of dict
        The stable loops' responses of the same case.
    quantities : sequence of str
        The quantities checked.
    factor : float
        Multiple of the stable loops' largest absolute value.

    Returns
    -------
    int
        Samples kept.
    """
    n = len(response["t"])
    out_of_range = np.zeros(n, dtype=bool)
    for q in quantities:
        scale = factor * max(np.abs(x[q]).max() for x in stable_responses) if stable_responses else np.inf
        out_of_range |= np.abs(response[q]) > scale
    return int(np.argmax(out_of_range)) if out_of_range.any() else n


def plotted_quantity(response: dict, quantity: str) -> np.ndarray:
    """A quantity of a response as the slides plot it: load factor 1 + dn (g), altitude change (m), root-moment
    increment (N m), spanwise maximum stress (MPa).

    Parameters
    ----------
    response : dict
        A ``hd.simulate_cases`` response.
    quantity : {"load_factor", "altitude", "root_moment", "max_stress"}
        The slide's quantity.

    Returns
    -------
    numpy.ndarray
        The plotted values.
    """
    series = {"load_factor": lambda r: 1 + r["load_factor"], "altitude": lambda r: r["altitude"],
              "root_moment": lambda r: r["root_bending_moment"], "max_stress": lambda r: r["max_stress"] / 1e6}
    if quantity not in series:
        raise ValueError(f"unknown plotted quantity {quantity!r}; known: {', '.join(series)}")
    return series[quantity](response)


def envelope(responses: Sequence[dict], quantity: str) -> tuple[float, float]:
    """(min, max) of a plotted quantity over several responses (the curves a slide's axis range bounds).

    Parameters
    ----------
    responses : sequence of dict
        The responses (at least one).
    quantity : str
        As :func:`plotted_quantity`.

    Returns
    -------
    tuple of float
        Smallest and largest plotted value.
    """
    if not responses:
        raise ValueError("an envelope needs at least one response")
    values = [plotted_quantity(r, quantity) for r in responses]
    return float(np.min(values)), float(np.max(values))
