"""The BWB model built from its data file with named changes: one stated assumption each (notebook 09's
sensitivity study and its scenarios).

A change is named, described and applied to a copy of the model data (and, for the few that are not in the file,
to the build settings); nothing is matched by substrings. ModelSettings holds everything a model is built from
(altitude, inflow states, damping, the wing flat-bending factor, the changes), so a scenario of notebook 09 is one
ModelSettings and its calibration sweep varies only the factor.
"""
from __future__ import annotations

import copy
from dataclasses import dataclass, replace
from typing import Callable

import numpy as np

from .flight import G0, SymmetricFlexibleAircraft


@dataclass(frozen=True)
class ModelSettings:
    """What a BWB model is built from besides its data file.

    Parameters
    ----------
    altitude : float
        m; the (constant) density is the ISA density there.
    n_inflow : int
        Peters inflow states per strip.
    stiffness_damping : float
        s, stiffness-proportional structural damping C = c K.
    flat_bending_factor : float
        Factor on the wing's flat-bending rigidity EI_flat (the thesis's 'larger flat bending rigidity').
    changes : tuple of str
        Names of CHANGES applied in order.
    gravity : float
        m/s^2.

    Raises
    ------
    ValueError
        On construction, for a name in `changes` that is not a key of :data:`CHANGES`.
    """

    altitude: float
    n_inflow: int = 4
    stiffness_damping: float = 1e-4
    flat_bending_factor: float = 1.0
    changes: tuple = ()
    gravity: float = G0

    def __post_init__(self):
        unknown = [c for c in self.changes if c not in CHANGES]
        if unknown:
            raise ValueError(f"unknown model change(s) {unknown}; known: {sorted(CHANGES)}")

    def with_factor(self, factor: float) -> "ModelSettings":
        """A copy with another flat-bending factor (the calibration sweep's one knob).

        Parameters
        ----------
        factor : float
            Factor on the wing's EI_flat.

        Returns
        -------
        ModelSettings
            The copy.
        """
        return replace(self, flat_bending_factor=float(factor))

    def with_changes(self, *names: str) -> "ModelSettings":
        """A copy with more changes appended (applied after the existing ones).

        Parameters
        ----------
        *names : str
            Keys of :data:`CHANGES`.

        Returns
        -------
        ModelSettings
            The copy (an unknown name raises ValueError on its construction).
        """
        return replace(self, changes=tuple(self.changes) + tuple(names))

    def describe(self) -> str:
        """The changes in words ('baseline' when there are none).

        Returns
        -------
        str
            The descriptions of the changes, joined by "; ".
        """
        return "; ".join(CHANGES[c].description for c in self.changes) or "baseline"

    def resolved(self, data: dict) -> tuple[dict, "ModelSettings"]:
        """A copy of the data and the settings with every change applied.

        The changes are applied in the order of `changes`, each to the result of the one before (so e.g.
        "prandtl_glauert" reads the altitude as the changes before it left it).

        Parameters
        ----------
        data : dict
            The BWB model data (as read from its data file); not modified.

        Returns
        -------
        data : dict
            The changed copy of the data.
        settings : ModelSettings
            The settings after the changes.
        """
        data = copy.deepcopy(data)
        settings = self
        for name in self.changes:
            data, settings = CHANGES[name].apply(data, settings)
        return data, settings

    def build(self, data: dict, cls=SymmetricFlexibleAircraft, **kwargs):
        """The model (SymmetricFlexibleAircraft by default; any FlexibleAircraftBase subclass with from_dict).

        Parameters
        ----------
        data : dict
            The BWB model data; the changes are applied to a copy (:meth:`resolved`).
        cls : type, optional
            The model class, built by ``cls.from_dict``. Default
            :class:`~aselib.aircraft.bwb.flight.SymmetricFlexibleAircraft`.
        **kwargs
            Further keyword arguments of ``cls.from_dict``.

        Returns
        -------
        aselib.aircraft.bwb.flight.FlexibleAircraftBase
            The model at the settings' altitude, inflow states, flat-bending factor, damping and gravity.
        """
        d, s = self.resolved(data)
        return cls.from_dict(d, s.altitude, n_inflow=s.n_inflow, flat_bending_factor=s.flat_bending_factor,
                             stiffness_damping=s.stiffness_damping, gravity=s.gravity, **kwargs)


@dataclass(frozen=True)
class Change:
    """One named assumption changed: description (for tables) and apply(data, settings) -> (data, settings),
    working on copies.

    Attributes
    ----------
    description : str
        The change in words, for tables.
    apply : callable
        ``apply(data, settings) -> (data, settings)``; `data` is already a copy (it may be changed in place),
        `settings` a frozen :class:`ModelSettings` (changed through ``dataclasses.replace``).
    """

    description: str
    apply: Callable


def _surfaces(data):
    return {a["member"]: a for a in data["aero"]}


def _outer_elevon(data, s):
    _surfaces(data)["wing"]["flap"]["span"] = [0.25, 1.0]
    return data, s


def _prandtl_glauert(data, s):
    # a representative Prandtl-Glauert factor at the instability speeds (M 0.35-0.5): the lift slope is constant
    factor = 1.07 if s.altitude > 0 else 1.09
    for a in data["aero"]:
        a["lift_slope"] = 2 * np.pi * factor
    return data, s


def _chord(direction):
    def apply(data, s):
        for a in data["aero"]:
            a["chord_direction"] = direction
        return data, s
    return apply


def _strip_section(section):
    def apply(data, s):
        data["strip_section"] = section
        return data, s
    return apply


def _field(**values):
    def apply(data, s):
        return data, replace(s, **values)
    return apply


def _wing_elements_16(data, s):
    for member in data["members"]:
        if member["name"] == "wing":
            member["n_elements"] = 16
    for lumped in data["lumped_masses"]:
        if lumped.get("member") == "wing":            # keep the 2 kg masses at the original 9 stations
            lumped["node"] = 2 * lumped["node"]
    return data, s


def _no_wing_point_masses(data, s):
    data["lumped_masses"] = [m for m in data["lumped_masses"] if m.get("member") != "wing"]
    return data, s


def _cm0_zero(data, s):
    for a in data["aero"]:
        a["cm0"] = 0.0
    return data, s


CHANGES: dict[str, Change] = {
    "sea_level": Change("sea level (instead of the scenario's altitude)", _field(altitude=0.0)),
    "outer_elevon": Change("outer 3/4 elevon (instead of inner 3/4)", _outer_elevon),
    "prandtl_glauert": Change("Prandtl-Glauert lift slope (x1.07 at altitude, x1.09 at sea level)",
                              _prandtl_glauert),
    "chord_normal": Change("tabulated chord read normal to the reference line (instead of streamwise)",
                           _chord("normal")),
    "chord_streamwise": Change("tabulated chord read streamwise", _chord("streamwise")),
    "beam_normal": Change("section normal to the reference line pitching about it (instead of the peers' "
                          "flow-normal section)", _strip_section("beam_normal")),
    "flow_normal": Change("the peers' flow-normal section (pitch about the flow-normal axis, streamwise "
                          "coefficients)", _strip_section("flow_normal")),
    "no_damping": Change("structural damping 0 (instead of 1e-4 s)", _field(stiffness_damping=0.0)),
    "inflow_6": Change("6 inflow states (instead of 4)", _field(n_inflow=6)),
    "inflow_2": Change("2 inflow states (instead of 4)", _field(n_inflow=2)),
    "wing_elements_16": Change("16 wing elements (instead of 8)", _wing_elements_16),
    "no_wing_point_masses": Change("no wing point masses", _no_wing_point_masses),
    "cm0_zero": Change("cm0 = 0 (instead of +0.10: other trim)", _cm0_zero),
    "half_gravity": Change("gravity / 2", _field(gravity=G0 / 2)),
}
