"""Stability derivatives read from a JSBSim aircraft file's aerodynamics tables (cross-check of notebook 08).

JSBSim (jsbsim.org, LGPL) describes each force or moment coefficient as an XML function, usually a product of
properties (dynamic pressure, reference area and length, the state variable) with a constant or a table. This
module evaluates those functions with a small interpreter (product, sum, difference, quotient, value, property,
table in 1 or 2 dimensions; anything else raises :class:`UnsupportedFunction`), sets the reference quantities to 1,
and differentiates each axis sum numerically with respect to alpha, beta, the nondimensional rates
(``aero/bi2vel`` and ``aero/ci2vel`` set to 1 make ``p-aero-rad_sec`` equal to p b / 2V) and the control positions.

Moments are about the file's aerodynamic reference point (AERORP) by default; with ``about_cg=True`` they are
transferred to the file's empty-weight centre of gravity, Cm_cg = Cm_rp + CL (x_cg - x_rp) / c and
Cn_cg = Cn_rp + CY (x_cg - x_rp) / b (JSBSim's structural x points aft).
The LIFT/DRAG/SIDE axes are wind axes, the moments body axes. Control sign conventions are the file's own.
"""
from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

IN = 0.0254
_UNIT_ONE = ("aero/qbar-psf", "metrics/Sw-sqft", "metrics/bw-ft", "metrics/cbarw-ft", "aero/bi2vel",
             "aero/ci2vel")
#: derivative name -> (axis coefficient, property varied, step)
DERIVATIVES = {
    "CL_alpha": ("CL", "aero/alpha-rad", 0.01), "Cm_alpha": ("Cm", "aero/alpha-rad", 0.01),
    "Cm_q": ("Cm", "velocities/q-aero-rad_sec", 0.01), "Cm_alphadot": ("Cm", "aero/alphadot-rad_sec", 0.01),
    "Cm_de": ("Cm", "fcs/elevator-pos-rad", 0.01), "CL_de": ("CL", "fcs/elevator-pos-rad", 0.01),
    "CY_beta": ("CY", "aero/beta-rad", 0.01), "Cl_beta": ("Cl", "aero/beta-rad", 0.01),
    "Cn_beta": ("Cn", "aero/beta-rad", 0.01), "Cl_p": ("Cl", "velocities/p-aero-rad_sec", 0.01),
    "Cl_r": ("Cl", "velocities/r-aero-rad_sec", 0.01), "Cn_r": ("Cn", "velocities/r-aero-rad_sec", 0.01),
    "Cn_p": ("Cn", "velocities/p-aero-rad_sec", 0.01), "Cl_da": ("Cl", "fcs/left-aileron-pos-rad", 0.01),
    "Cn_da": ("Cn", "fcs/left-aileron-pos-rad", 0.01), "Cn_dr": ("Cn", "fcs/rudder-pos-rad", 0.01),
    "CY_dr": ("CY", "fcs/rudder-pos-rad", 0.01), "Cl_dr": ("Cl", "fcs/rudder-pos-rad", 0.01),
}
_AXES = {"LIFT": "CL", "DRAG": "CD", "SIDE": "CY", "ROLL": "Cl", "PITCH": "Cm", "YAW": "Cn"}


class UnsupportedFunction(ValueError):
    """A JSBSim function element this small interpreter does not evaluate."""


def _table(elem, props):
    variables = [v.text.strip() for v in elem.findall("independentVar")]
    rows = [list(map(float, line.split())) for line in elem.find("tableData").text.strip().splitlines()
            if line.strip()]
    if len(variables) == 1:
        data = np.array(rows)
        return float(np.interp(props.get(variables[0], 0.0), data[:, 0], data[:, 1]))
    if len(variables) == 2:
        cols = np.array(rows[0])
        body = np.array(rows[1:])
        row_var, col_var = (variables if elem.find("independentVar").get("lookup", "row") == "row"
                            else variables[::-1])
        r = props.get(row_var, 0.0)
        c = props.get(col_var, 0.0)
        along_rows = np.array([np.interp(c, cols, line[1:]) for line in body])
        return float(np.interp(r, body[:, 0], along_rows))
    raise UnsupportedFunction(f"table with {len(variables)} independent variables")


def _eval(elem, props, functions):
    tag = elem.tag
    if tag == "value":
        return float(elem.text)
    if tag == "property":
        name = elem.text.strip()
        if name in functions:
            return _eval_function(functions[name], props, functions)
        return props.get(name, 0.0)
    if tag == "table":
        return _table(elem, props)
    kids = [k for k in elem if k.tag != "description"]
    vals = [_eval(k, props, functions) for k in kids]
    if tag == "product":
        return float(np.prod(vals))
    if tag == "sum":
        return float(np.sum(vals))
    if tag == "difference":
        return vals[0] - sum(vals[1:])
    if tag == "quotient":
        return vals[0] / vals[1]
    raise UnsupportedFunction(f"element <{tag}>")


def _eval_function(fn, props, functions):
    kids = [k for k in fn if k.tag != "description"]
    if len(kids) != 1:
        raise UnsupportedFunction(f"function {fn.get('name')} has {len(kids)} children")
    return _eval(kids[0], props, functions)


@dataclass(frozen=True)
class JSBSimAircraft:
    """Reference data and differentiated coefficients of one JSBSim model (SI; per rad).

    Attributes
    ----------
    name : str
        The JSBSim aircraft name (the folder and file name read, e.g. ``"fokker100"``).
    wing_area : float
        Reference area, m^2.
    span : float
        Wing span, m.
    chord : float
        Reference chord, m.
    ixx, iyy, izz : float
        Moments of inertia from the file's mass balance, kg m^2.
    empty_mass : float
        Empty mass, kg.
    derivatives : dict of str to float
        The derivatives of `DERIVATIVES` by name, per rad (rates non-dimensional).
    skipped : tuple of str
        Functions left out because the interpreter does not evaluate them, with the reason.
    """

    name: str
    wing_area: float
    span: float
    chord: float
    ixx: float
    iyy: float
    izz: float
    empty_mass: float
    derivatives: dict[str, float]
    skipped: tuple[str, ...]


def jsbsim_aircraft_dir() -> Path:
    """The ``aircraft`` folder of the installed JSBSim package.

    Returns
    -------
    pathlib.Path
        ``<jsbsim root>/aircraft``.
    """
    import jsbsim

    return Path(jsbsim.get_default_root_dir()) / "aircraft"


def load_jsbsim_derivatives(name: str, *, mach: float = 0.74, alpha: float = math.radians(2.0),
                            path: Path | None = None, about_cg: bool = False) -> JSBSimAircraft:
    """Parse ``aircraft/<name>/<name>.xml`` of the installed JSBSim package and differentiate its coefficients.

    Central differences of each axis sum with the steps of `DERIVATIVES`, at the given Mach number and angle of
    attack, other states zero.

    Parameters
    ----------
    name : str
        JSBSim aircraft name.
    mach : float, optional
        Mach number of the evaluation. Default 0.74.
    alpha : float, optional
        Angle of attack, rad. Default 2 deg.
    path : pathlib.Path, optional
        An aircraft file to read instead of the package's.
    about_cg : bool, optional
        Transfer the moments to the empty-weight centre of gravity (module docstring). Default False.

    Returns
    -------
    JSBSimAircraft
        Reference data and derivatives.

    Raises
    ------
    FileNotFoundError
        If the aircraft file does not exist.
    """
    path = Path(path) if path else jsbsim_aircraft_dir() / name / f"{name}.xml"
    if not path.is_file():
        raise FileNotFoundError(f"no JSBSim aircraft file {path}")
    root = ET.parse(path).getroot()
    m = root.find("metrics")
    ft2, ft, slugft2, lb = 0.09290304, 0.3048, 1.3558179483, 0.45359237
    rp = m.find("location[@name='AERORP']")
    mb = root.find("mass_balance")
    cg = mb.find("location[@name='CG']")
    chord = float(m.find("chord").text) * ft
    span = float(m.find("wingspan").text) * ft
    dx = (float(cg.find("x").text) - float(rp.find("x").text)) * IN if about_cg else 0.0
    aero = root.find("aerodynamics")
    functions = {f.get("name"): f for f in aero.iter("function")}
    per_axis: dict[str, list] = {}
    skipped = []
    for axis in aero.findall("axis"):
        coefficient = _AXES.get(axis.get("name"))
        if coefficient is None:
            continue
        for fn in axis.findall("function"):
            per_axis.setdefault(coefficient, []).append(fn)

    base = {k: 1.0 for k in _UNIT_ONE}
    base.update({"aero/alpha-rad": alpha, "velocities/mach": mach, "aero/h_b-mac-ft": 10.0,
                 "aero/function/kCDge": 1.0, "aero/function/kCLge": 1.0, "aero/function/kCmge": 1.0})

    def coefficient(props, name):
        total = 0.0
        for fn in per_axis.get(name, []):
            try:
                total += _eval_function(fn, props, functions)
            except UnsupportedFunction as exc:
                label = f"{fn.get('name')}: {exc}"
                if label not in skipped:
                    skipped.append(label)
        return total

    def at_cg(props, name):
        value = coefficient(props, name)
        if name == "Cm":
            value += coefficient(props, "CL") * dx / chord
        if name == "Cn":
            value += coefficient(props, "CY") * dx / span
        return value

    derivs = {}
    for key, (axis_coefficient, var, step) in DERIVATIVES.items():
        hi, lo = dict(base), dict(base)
        hi[var] = base.get(var, 0.0) + step
        lo[var] = base.get(var, 0.0) - step
        d = (at_cg(hi, axis_coefficient) - at_cg(lo, axis_coefficient)) / (2 * step)
        derivs[key] = d
    return JSBSimAircraft(
        name=name, wing_area=float(m.find("wingarea").text) * ft2, span=span, chord=chord,
        ixx=float(mb.find("ixx").text) * slugft2, iyy=float(mb.find("iyy").text) * slugft2,
        izz=float(mb.find("izz").text) * slugft2, empty_mass=float(mb.find("emptywt").text) * lb,
        derivatives=derivs, skipped=tuple(skipped))
