"""The BWB against its peers: the modelling differences that move the sea-level instability (notebook 09).

Two other codes published the instability of the same aircraft (Su & Cesnik's BWB, same data) at sea level:
UM/NAST (University of Michigan, 2024 version; its eigenvalue table is the reference data shipped with AeroBeams.jl)
and AeroBeams.jl (L. G. P. dos Santos, open Julia code). This module holds what is needed to test, one at a time,
each modelling difference between them and our model:

* reading the peers' published tables: the crossing of a damping curve sampled on a coarse speed grid
  (:func:`crossing_bracket`; both peers give their number by linear interpolation on a 5 m/s grid), and the
  stiffness-proportional structural damping a mode's speed-independent real part implies
  (:func:`implied_stiffness_damping`);
* the peers' section of a swept member, :class:`~aselib.aero.strip.FlowNormalStrips` (re-exported here; the
  default of the BWB's data file since notebook 09 adopted it, key ``strip_section``): the section is pitched
  about the axis normal to the flight direction (AeroBeams.jl's basis W, the beam basis yawed by the sweep, so the
  bending-slope rate of a swept member pitches the streamwise section and the section moment acts about that
  axis), and the section coefficients (cm0, control surface, cd0) refer to the streamwise section;
* :func:`build_variant`, the model of a :class:`~aselib.aircraft.bwb.variants.ModelSettings` with strips other
  than the data file's (the halves of that formulation, one at a time, in the gap study).

The peers' numbers themselves, with their citations, are in notebook 09's data file of peer results.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from aselib.aero.strip import FlowNormalStrips  # noqa: F401  (re-exported: the peers' section)

from .flight import SymmetricFlexibleAircraft


@dataclass(frozen=True)
class Crossing:
    """Where a sampled growth-rate curve first crosses zero.

    Attributes
    ----------
    speed : float
        Linear interpolation between the last stable and the first unstable sample, m/s (NaN if no crossing).
    low, high : float
        The two samples bracketing the crossing, m/s: all the table itself says.
    """

    speed: float
    low: float
    high: float


def crossing_bracket(speeds, growth) -> Crossing:
    """First zero crossing (stable to unstable) of a growth rate sampled on a speed grid.

    This is how both peers state their flutter speed (UM/NAST's 137.7 m/s between its 135 and 140 m/s samples,
    AeroBeams.jl's "approximately 132.5 m/s" on its 5 m/s grid): the interpolated value, and the bracket that is
    all the samples establish when the curve is not straight between them.

    Parameters
    ----------
    speeds : array_like
        Increasing speeds, m/s.
    growth : array_like
        Real part of the mode's eigenvalue (1/s) at each speed; positive is unstable.

    Returns
    -------
    Crossing
        The interpolated speed and its bracket (all NaN when the curve does not cross).

    Raises
    ------
    ValueError
        If the arrays differ in length, have fewer than two points or the speeds do not increase.
    """
    speeds, growth = np.asarray(speeds, float), np.asarray(growth, float)
    if speeds.shape != growth.shape or speeds.ndim != 1 or len(speeds) < 2 or np.any(np.diff(speeds) <= 0):
        raise ValueError("speeds and growth must be 1-D arrays of the same length (>= 2), speeds increasing")
    for i in range(len(speeds) - 1):
        if growth[i] <= 0 < growth[i + 1]:
            s = speeds[i] + (speeds[i + 1] - speeds[i]) * (-growth[i]) / (growth[i + 1] - growth[i])
            return Crossing(float(s), float(speeds[i]), float(speeds[i + 1]))
    return Crossing(float("nan"), float("nan"), float("nan"))


def implied_stiffness_damping(frequency_hz, real_part) -> np.ndarray:
    """The coefficient c of a stiffness-proportional damping C = c K that gives a mode its real part.

    For M q'' + c K q' + K q = 0 each undamped mode w_n has the roots -c w_n^2 / 2 +- i w_d with
    w_d^2 = w_n^2 - (c w_n^2 / 2)^2, so c = -2 Re / (w_d^2 + Re^2) exactly. Applied to a mode of a peer's
    eigenvalue table whose real part does not change with airspeed (no aerodynamic damping), it recovers the
    peer's structural damping.

    Parameters
    ----------
    frequency_hz : array_like
        Damped frequency w_d / (2 pi), Hz.
    real_part : array_like
        Real part of the root, 1/s (negative when damped).

    Returns
    -------
    numpy.ndarray
        c, s (same shape as the inputs).
    """
    wd = 2 * np.pi * np.asarray(frequency_hz, float)
    re = np.asarray(real_part, float)
    return -2.0 * re / (wd ** 2 + re ** 2)


def build_variant(settings, data: dict, strips: type = FlowNormalStrips, **strip_options):
    """The model of `settings` (a :class:`~aselib.aircraft.bwb.variants.ModelSettings`) with other strips.

    Parameters
    ----------
    settings : aselib.aircraft.bwb.variants.ModelSettings
        Altitude, inflow states, damping, flat-bending factor and changes, as for ``settings.build``.
    data : dict
        The BWB model data (not modified).
    strips : type, optional
        A :class:`~aselib.aero.strip.StripAerodynamics` subclass built as ``strips(beam, surfaces, n_inflow,
        **strip_options)``. Default :class:`FlowNormalStrips`.
    **strip_options
        Further keyword arguments of `strips`.

    Returns
    -------
    aselib.aircraft.bwb.flight.SymmetricFlexibleAircraft
        The symmetric half model, identical to ``settings.build(data)`` except for its strips.
    """
    model = settings.build(data)
    d, s = settings.resolved(data)
    aero = strips(model.beam, list(d["aero"]), n_inflow=s.n_inflow, **strip_options)
    return SymmetricFlexibleAircraft(model.beam, aero, s.altitude, gravity=s.gravity)


# ---------------------------------------------------------------------------------------------------------------
# The peers' published numbers and the tested differences
# ---------------------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class PeerMode:
    """One mode of a peer's eigenvalue table at each of its speeds.

    Attributes
    ----------
    frequency_hz : numpy.ndarray
        The mode's frequency at each speed, Hz.
    real_part : numpy.ndarray
        Its eigenvalue's real part at each speed, 1/s (positive: unstable).
    """

    frequency_hz: np.ndarray
    real_part: np.ndarray


@dataclass(frozen=True)
class PeerData:
    """UM/NAST's trim and eigenvalue tables of the BWB at sea level and the flutter speeds both peers state.

    Attributes
    ----------
    speeds : numpy.ndarray
        UM/NAST's speeds, m/s.
    trim_aoa_deg, trim_elevon_deg : numpy.ndarray
        UM/NAST's trim root angle of attack and elevon, deg.
    modes : dict
        Name -> :class:`PeerMode` (UM/NAST).
    umnast_speed, umnast_frequency : float
        UM/NAST's flutter speed (m/s) and frequency (rad/s) as stated.
    aerobeams_speed, aerobeams_grid_step : float
        AeroBeams.jl's documented flutter speed with the streamwise chord and the step of its speed grid, m/s.
    aerobeams_normal_speed : float
        AeroBeams.jl's later flutter speed with the chord read normal to the beam, m/s.
    """

    speeds: np.ndarray
    trim_aoa_deg: np.ndarray
    trim_elevon_deg: np.ndarray
    modes: dict
    umnast_speed: float
    umnast_frequency: float
    aerobeams_speed: float
    aerobeams_grid_step: float
    aerobeams_normal_speed: float

    def umnast_crossing(self) -> Crossing:
        """The crossing of UM/NAST's critical mode on its own grid (:func:`crossing_bracket`).

        Returns
        -------
        Crossing
            The two grid speeds bracketing the sign change and the straight-line interpolated speed.
        """
        return crossing_bracket(self.speeds, self.modes["critical_7p9hz"].real_part)

    def umnast_structural_damping(self) -> np.ndarray:
        """The stiffness-proportional damping c (s) that UM/NAST's 13.8 Hz antisymmetric mode implies at each speed
        (:func:`implied_stiffness_damping`; its real part does not change with speed).

        Returns
        -------
        numpy.ndarray
            c at each of UM/NAST's speeds, s.
        """
        m = self.modes["antisymmetric_13p8hz"]
        return implied_stiffness_damping(m.frequency_hz, m.real_part)


def load_peer_data(path) -> PeerData:
    """Read the peers' data file (notebook 09's data/09_bwb_lqr_peers.yaml).

    Parameters
    ----------
    path : str or pathlib.Path
        The file.

    Returns
    -------
    PeerData
        The tables and numbers, in the units named by the fields.

    Raises
    ------
    aselib.datafile.DataFileError
        If the file cannot be read.
    ValueError
        If a table's length differs from the speeds'.
    """
    from aselib.datafile import read_yaml

    d = read_yaml(path)
    um, ab = d["umnast"], d["aerobeams"]
    speeds = np.asarray(um["speeds"]["value"], float)

    def row(entry, what):
        v = np.asarray(entry["value"], float)
        if v.shape != speeds.shape:
            raise ValueError(f"{path}: {what} has {v.size} values for {speeds.size} speeds")
        return v

    modes = {name: PeerMode(row(m["frequency"], f"{name}.frequency"), row(m["real_part"], f"{name}.real_part"))
             for name, m in um["modes"].items()}
    return PeerData(speeds, row(um["trim_root_aoa"], "trim_root_aoa"), row(um["trim_elevon"], "trim_elevon"), modes,
                    float(um["flutter_speed"]["value"]), float(um["flutter_frequency"]["value"]),
                    float(ab["streamwise"]["flutter_speed"]["value"]), float(ab["streamwise"]["grid_step"]["value"]),
                    float(ab["normal"]["flutter_speed"]["value"]))


@dataclass(frozen=True)
class GapCase:
    """One modelling difference tested against the peers: a name, words, and how the model changes.

    Attributes
    ----------
    name : str
        Short key (a row of notebook 09's table).
    description : str
        The difference in words.
    settings : dict
        Fields of :class:`~aselib.aircraft.bwb.variants.ModelSettings` replaced (n_inflow, stiffness_damping,
        gravity).
    changes : tuple of str
        Names of :data:`aselib.aircraft.bwb.variants.CHANGES` appended.
    strips : dict or None
        Options of :class:`FlowNormalStrips` (None: the strips of the base settings' data, the beam-normal ones
        in notebook 09's gap study, whose base carries the change "beam_normal").
    """

    name: str
    description: str
    settings: tuple = ()
    changes: tuple = ()
    strips: tuple | None = None

    def build(self, base, data: dict):
        """The model of this case on top of the settings `base`.

        Parameters
        ----------
        base : aselib.aircraft.bwb.variants.ModelSettings
            The baseline settings (sea level, factor 1 and the beam-normal section in notebook 09).
        data : dict
            The BWB model data.

        Returns
        -------
        aselib.aircraft.bwb.flight.SymmetricFlexibleAircraft
            The model.
        """
        from dataclasses import replace

        s = replace(base, **dict(self.settings)).with_changes(*self.changes)
        return s.build(data) if self.strips is None else build_variant(s, data, **dict(self.strips))


FLOW_NORMAL = (("kinematics", True), ("coefficients", True))

#: the differences tested in notebook 09 on the beam-normal section (each alone, then the flow-normal section,
#: notebook 09's default since it adopted the peers' convention, with the others)
GAP_CASES: dict[str, GapCase] = {c.name: c for c in [
    GapCase("baseline", "beam-normal section (the thesis's w frame), Peters 4 states, damping 1e-4 s"),
    GapCase("inflow_6", "6 Peters inflow states (instead of 4)", settings=(("n_inflow", 6),)),
    GapCase("inflow_8", "8 Peters inflow states", settings=(("n_inflow", 8),)),
    GapCase("damping_3e-5", "structural damping 3e-5 s (AeroBeams.jl's example and create_BWB set none)",
            settings=(("stiffness_damping", 3e-5),)),
    GapCase("damping_umnast", "structural damping 5e-4 s (UM/NAST's, implied by its 13.8 Hz mode)",
            settings=(("stiffness_damping", 5e-4),)),
    GapCase("wing_elements_16", "16 wing elements (instead of 8)", changes=("wing_elements_16",)),
    GapCase("no_gravity", "no gravity (linearised about the weightless trim)", settings=(("gravity", 0.0),)),
    GapCase("prandtl_glauert", "Prandtl-Glauert lift slope x1.09", changes=("prandtl_glauert",)),
    GapCase("section_coefficients", "cm0, elevon and cd0 of the streamwise section (AeroBeams.jl)",
            strips=(("kinematics", False), ("coefficients", True))),
    GapCase("flow_normal_pitch", "section pitching about the flow-normal axis (AeroBeams.jl's basis W)",
            strips=(("kinematics", True), ("coefficients", False))),
    GapCase("flow_normal", "both: AeroBeams.jl's streamwise section", strips=FLOW_NORMAL),
    GapCase("flow_normal+inflow_6", "streamwise section, 6 inflow states", settings=(("n_inflow", 6),),
            strips=FLOW_NORMAL),
    GapCase("flow_normal+damping_umnast", "streamwise section, UM/NAST's damping 5e-4 s",
            settings=(("stiffness_damping", 5e-4),), strips=FLOW_NORMAL),
    GapCase("flow_normal+inflow_6+damping_umnast", "streamwise section, 6 inflow states, damping 5e-4 s",
            settings=(("n_inflow", 6), ("stiffness_damping", 5e-4)), strips=FLOW_NORMAL),
]}


@dataclass(frozen=True)
class GapResult:
    """The sea-level instability of one :class:`GapCase` and its trim at a reference speed.

    Attributes
    ----------
    name : str
        The case's name.
    speed : float
        Its first instability speed at sea level, m/s.
    frequency : float
        The unstable mode's frequency there, rad/s.
    trim_aoa_deg : float
        Trim angle of attack at the reference speed, deg.
    trim_elevon_deg : float
        Trim elevon deflection at the reference speed, deg.
    """

    name: str
    speed: float
    frequency: float
    trim_aoa_deg: float
    trim_elevon_deg: float


def gap_case_instability(job) -> GapResult:
    """Instability speed of one case (a picklable job for :func:`aselib.pipeline.sweep.map_cases`).

    Parameters
    ----------
    job : tuple
        (case name in :data:`GAP_CASES`, base ModelSettings, model data, search speeds, xtol, trim speed), and
        optionally a seventh entry, ``make_evaluator`` of
        :func:`~aselib.aircraft.bwb.flight.instability_speed_search` (e.g.
        aselib.aircraft.bwb.compiled.CompiledResidual), used for the search and the trim; default the numpy
        residual.

    Returns
    -------
    GapResult
        First oscillatory instability (:func:`~aselib.aircraft.bwb.flight.instability_speed_search`) and the
        trim (root angle of attack = body angle, elevon) at the trim speed.

    Raises
    ------
    ValueError
        For a job of another length.
    """
    from .flight import instability_speed_search

    name, base, data, speeds, xtol, trim_speed, *rest = job
    if len(rest) > 1:
        raise ValueError(f"a gap job has six or seven entries, got {len(job)}")
    make_evaluator = rest[0] if rest else None
    model = GAP_CASES[name].build(base, data)
    U, w = instability_speed_search(model, speeds, xtol=xtol, make_evaluator=make_evaluator)
    tr = model.trim(trim_speed, evaluator=None if make_evaluator is None else make_evaluator(model))
    return GapResult(name, U, w, float(np.degrees(tr.theta)), float(np.degrees(tr.controls[0])))
