"""ONERA dynamic-stall correction for a two-dimensional aerofoil: static stall curve and the stall lag equation.

The ONERA model (Tran & Petot, Vertica 5, 1981; in the form of Peters, J. AHS 30(3), 1985, "Toward a unified lift
model") writes the lift coefficient as an attached-flow part plus a stall correction C_L2 that obeys, in reduced
time tau = U t / b (' = d/dtau),

    C_L2'' + a C_L2' + r C_L2 = -( r dCL + e dCL' ),
    a = a0 + a2 dCL^2,   sqrt(r) = r0 + r2 dCL^2,   e = e2 dCL^2,

where dCL(alpha) = cl_alpha alpha - C_L,static(alpha) is the deviation of the static lift curve from its linear
extension (zero below stall). In steady flow C_L2 -> -dCL, so the total lift returns to the static curve.
Talk slide 90 writes the same structure with circulations (rho U Gamma_L); coefficient form is used here.

This module holds only the aerofoil data (static curve, coefficients); the coupling with the wing-section
structure, the attached-flow lag states and the flap lives in :mod:`aselib.aircraft.section.typical_section`.
"""
from __future__ import annotations

import bisect
import math
from dataclasses import dataclass

import numpy as np

from aselib.datafile import DataFileError, load_parameters


def _logistic(u):
    return 0.5 * (1.0 + np.tanh(0.5 * u))


def _softplus(u):
    return np.logaddexp(0.0, u)


@dataclass(frozen=True)
class StaticStallCurve:
    """Smooth, odd static lift curve C_L,static(alpha) = cl_alpha alpha - dCL(alpha) of a symmetric aerofoil.

    dCL(alpha) = G(alpha) - G(-alpha),  G(alpha) = (cl_alpha - post_slope) width softplus(u) + drop logistic(u),
    u = (alpha - stall_angle) / width. Below `stall_angle` the curve is linear with slope cl_alpha; above it the
    slope falls to `post_slope` over a transition of `width` (rad) and the lift drops by `drop`. The odd
    construction keeps dCL smooth through alpha = 0, so the linearisation is exact to machine precision.

    Attributes
    ----------
    cl_alpha : float
        Attached-flow lift slope, 1/rad; positive.
    stall_angle : float
        Stall angle, rad; positive.
    width : float
        Width of the stall transition, rad; positive.
    post_slope : float
        Lift slope after stall, 1/rad; <= cl_alpha.
    drop : float
        Lift lost at stall; >= 0.

    Raises
    ------
    ValueError
        On construction, for a value outside the ranges above or not finite.
    """

    cl_alpha: float
    stall_angle: float
    width: float
    post_slope: float
    drop: float

    def __post_init__(self):
        for name in ("cl_alpha", "stall_angle", "width"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"static stall curve: {name} must be positive and finite, got {value!r}")
        if not (math.isfinite(self.post_slope) and self.post_slope <= self.cl_alpha):
            raise ValueError(f"static stall curve: post_slope must be finite and <= cl_alpha, got {self.post_slope}")
        if not (math.isfinite(self.drop) and self.drop >= 0):
            raise ValueError(f"static stall curve: drop must be finite and >= 0, got {self.drop!r}")

    def _g(self, alpha, order: int):
        u = (np.asarray(alpha, dtype=float) - self.stall_angle) / self.width
        s = _logistic(u)
        slope = self.cl_alpha - self.post_slope
        if order == 0:
            return slope * self.width * _softplus(u) + self.drop * s
        ds = s * (1.0 - s)
        if order == 1:
            return slope * s + self.drop * ds / self.width
        return slope * ds / self.width + self.drop * ds * (1.0 - 2.0 * s) / self.width ** 2

    def deficit_and_slope(self, alpha: float) -> tuple[float, float]:
        """dCL and its slope at one angle, in plain floats (the fast path of the time simulation).

        Parameters
        ----------
        alpha : float
            Angle of attack, rad.

        Returns
        -------
        deficit : float
            dCL(alpha).
        slope : float
            d dCL / d alpha, 1/rad.
        """
        slope = self.cl_alpha - self.post_slope
        value = 0.0
        derivative = 0.0
        for sign in (1.0, -1.0):
            u = (sign * alpha - self.stall_angle) / self.width
            s = 0.5 * (1.0 + math.tanh(0.5 * u))
            softplus = max(u, 0.0) + math.log1p(math.exp(-abs(u)))
            value += sign * (slope * self.width * softplus + self.drop * s)
            derivative += slope * s + self.drop * s * (1.0 - s) / self.width
        return value, derivative

    def deficit(self, alpha):
        """dCL(alpha): linear lift minus static lift (0 below stall, positive above for alpha > 0).

        Parameters
        ----------
        alpha : float or array_like
            Angle of attack, rad.

        Returns
        -------
        numpy.ndarray
            dCL at each alpha.
        """
        return self._g(alpha, 0) - self._g(-np.asarray(alpha, dtype=float), 0)

    def deficit_slope(self, alpha):
        """d dCL / d alpha.

        Parameters
        ----------
        alpha : float or array_like
            Angle of attack, rad.

        Returns
        -------
        numpy.ndarray
            The slope, 1/rad.
        """
        return self._g(alpha, 1) + self._g(-np.asarray(alpha, dtype=float), 1)

    def deficit_curvature(self, alpha):
        """d^2 dCL / d alpha^2.

        Parameters
        ----------
        alpha : float or array_like
            Angle of attack, rad.

        Returns
        -------
        numpy.ndarray
            The curvature, 1/rad^2.
        """
        return self._g(alpha, 2) - self._g(-np.asarray(alpha, dtype=float), 2)

    def lift(self, alpha):
        """The static lift coefficient C_L,static(alpha).

        Parameters
        ----------
        alpha : float or array_like
            Angle of attack, rad.

        Returns
        -------
        numpy.ndarray
            C_L,static at each alpha.
        """
        return self.cl_alpha * np.asarray(alpha, dtype=float) - self.deficit(alpha)


@dataclass(frozen=True)
class OneraCoefficients:
    """Stall-lag coefficients a = a0 + a2 dCL^2, sqrt(r) = r0 + r2 dCL^2, e = e2 dCL^2 (Peters 1985).

    Attributes
    ----------
    a0, a2 : float
        Damping coefficients of the stall lag; a0 > 0. Defaults 0.3, 0.2.
    r0, r2 : float
        Frequency coefficients (of sqrt(r)); r0 > 0. Defaults 0.2, 0.2.
    e2 : float
        Rate coefficient. Default -2.86.
    deficit_cap : float
        |dCL| beyond which a, r, e stop growing (the fits' range of validity); positive. Default inf.

    Raises
    ------
    ValueError
        On construction, for a non-finite coefficient, a0 or r0 not positive, or a non-positive cap.
    """

    a0: float = 0.3
    a2: float = 0.2
    r0: float = 0.2
    r2: float = 0.2
    e2: float = -2.86
    deficit_cap: float = math.inf   # |dCL| beyond which a, r, e stop growing (the fits' range of validity)

    def __post_init__(self):
        if not self.deficit_cap > 0:
            raise ValueError("ONERA deficit_cap must be positive")
        for name in ("a0", "a2", "r0", "r2", "e2"):
            if not math.isfinite(getattr(self, name)):
                raise ValueError(f"ONERA coefficient {name} must be finite")
        if self.a0 <= 0 or self.r0 <= 0:
            raise ValueError("ONERA coefficients a0 and r0 must be positive (a stable stall lag)")

    def evaluate(self, deficit):
        """(a, r, e) and their derivatives with respect to dCL, at the lift deficit dCL.

        Parameters
        ----------
        deficit : float
            The lift deficit dCL (clipped to +-deficit_cap).

        Returns
        -------
        a, r, e : float
            The stall-lag coefficients.
        da, dr, de : float
            Their derivatives with respect to dCL (zero beyond the cap).
        """
        d = float(deficit)
        capped = abs(d) > self.deficit_cap
        d = min(max(d, -self.deficit_cap), self.deficit_cap)     # a float: min/max, not np.clip (same value)
        a = self.a0 + self.a2 * d * d
        sqrt_r = self.r0 + self.r2 * d * d
        r = sqrt_r * sqrt_r
        e = self.e2 * d * d
        da = 2.0 * self.a2 * d
        dr = 2.0 * sqrt_r * 2.0 * self.r2 * d
        de = 2.0 * self.e2 * d
        if capped:
            da = dr = de = 0.0
        return a, r, e, da, dr, de


class TabulatedStaticCurve:
    """Static lift of a symmetric aerofoil from a table C_l(alpha), alpha >= 0, extended as an odd function.

    A shape-preserving cubic (PCHIP, Fritsch & Carlson 1980) through the points gives C_l and its first two
    derivatives; the table's lift is rescaled by cl_alpha / (its slope from 0 to the first tabulated angle) so
    that the deficit dCL = cl_alpha alpha - C_l,static vanishes in the attached range and the linearisation about
    alpha = 0 is that of the unsteady model. Beyond the last tabulated angle the cubic of the last interval is
    extrapolated.

    Parameters
    ----------
    alpha : array_like
        Tabulated angles of attack, rad; 1-D, starting at 0, strictly increasing, at least 3 points.
    cl : array_like
        Static lift coefficient at each angle (same shape as `alpha`), starting at 0.
    cl_alpha : float
        Attached-flow lift slope of the unsteady model, 1/rad; positive. The table is rescaled to it.

    Attributes
    ----------
    cl_alpha : float
        The attached-flow lift slope, 1/rad.
    alpha, cl : numpy.ndarray
        The table as given (angles in rad, lift not rescaled).
    table_slope : float
        The table's own slope cl[1] / alpha[1], 1/rad.
    max_angle : float
        The last tabulated angle, rad.

    Raises
    ------
    ValueError
        For arrays of mismatched shape, not 1-D or shorter than 3; non-finite entries; a table that does not start
        at (0, 0) or whose angles do not increase; a cl_alpha not positive and finite.
    """

    def __init__(self, alpha, cl, cl_alpha: float):
        from scipy.interpolate import PchipInterpolator
        alpha = np.asarray(alpha, dtype=float)
        cl = np.asarray(cl, dtype=float)
        if alpha.ndim != 1 or alpha.shape != cl.shape or len(alpha) < 3:
            raise ValueError("a static lift table needs matching 1-D angle and lift arrays of at least 3 points")
        if not (np.all(np.isfinite(alpha)) and np.all(np.isfinite(cl))):
            raise ValueError("the static lift table has non-finite entries")
        if alpha[0] != 0.0 or cl[0] != 0.0 or np.any(np.diff(alpha) <= 0):
            raise ValueError("the static lift table must start at (0, 0) with increasing angles")
        if not (math.isfinite(cl_alpha) and cl_alpha > 0):
            raise ValueError(f"cl_alpha must be positive, got {cl_alpha!r}")
        self.cl_alpha = float(cl_alpha)
        self.alpha = alpha
        self.cl = cl
        self.table_slope = float(cl[1] / alpha[1])
        scale = self.cl_alpha / self.table_slope
        full_alpha = np.concatenate([-alpha[:0:-1], alpha])
        full_cl = np.concatenate([-cl[:0:-1], cl]) * scale
        self._p = PchipInterpolator(full_alpha, full_cl, extrapolate=True)
        self._dp = self._p.derivative(1)
        self._ddp = self._p.derivative(2)
        self.max_angle = float(alpha[-1])
        self._breaks = [float(v) for v in self._p.x]
        self._coefficients = [tuple(float(v) for v in self._p.c[:, i]) for i in range(self._p.c.shape[1])]

    def lift(self, alpha):
        """The static lift coefficient C_l,static(alpha) (rescaled table, odd extension).

        Parameters
        ----------
        alpha : float or array_like
            Angle of attack, rad.

        Returns
        -------
        numpy.ndarray
            C_l,static at each alpha.
        """
        return self._p(np.asarray(alpha, dtype=float))

    def deficit(self, alpha):
        """dCL(alpha) = cl_alpha alpha - C_l,static(alpha).

        Parameters
        ----------
        alpha : float or array_like
            Angle of attack, rad.

        Returns
        -------
        numpy.ndarray
            dCL at each alpha.
        """
        alpha = np.asarray(alpha, dtype=float)
        return self.cl_alpha * alpha - self._p(alpha)

    def deficit_slope(self, alpha):
        """d dCL / d alpha.

        Parameters
        ----------
        alpha : float or array_like
            Angle of attack, rad.

        Returns
        -------
        numpy.ndarray
            The slope, 1/rad.
        """
        return self.cl_alpha - self._dp(np.asarray(alpha, dtype=float))

    def deficit_curvature(self, alpha):
        """d^2 dCL / d alpha^2.

        Parameters
        ----------
        alpha : float or array_like
            Angle of attack, rad.

        Returns
        -------
        numpy.ndarray
            The curvature, 1/rad^2.
        """
        return -self._ddp(np.asarray(alpha, dtype=float))

    def deficit_and_slope(self, alpha: float) -> tuple[float, float]:
        """dCL and its slope at one angle in plain floats (the same cubic, evaluated without array overhead).

        Parameters
        ----------
        alpha : float
            Angle of attack, rad.

        Returns
        -------
        deficit : float
            dCL(alpha).
        slope : float
            d dCL / d alpha, 1/rad.
        """
        x = self._breaks
        i = min(max(bisect.bisect_right(x, alpha) - 1, 0), len(x) - 2)
        c3, c2, c1, c0 = self._coefficients[i]
        t = alpha - x[i]
        value = ((c3 * t + c2) * t + c1) * t + c0
        slope = (3.0 * c3 * t + 2.0 * c2) * t + c1
        return self.cl_alpha * alpha - value, self.cl_alpha - slope


@dataclass(frozen=True)
class LiftTable:
    """Static lift coefficient tables of one aerofoil at several Reynolds numbers.

    Read from a data file by :func:`load_lift_table` (see data/07_flutter_onera_lpv_naca0012_lift.yaml).

    Attributes
    ----------
    columns : dict
        Reynolds number (float) -> (alpha, C_l): arrays of angles of attack, rad, increasing, and the static lift
        coefficient at each.
    kinematic_viscosity : float
        Kinematic viscosity of the air the Reynolds numbers refer to, m^2/s.
    """

    columns: dict
    kinematic_viscosity: float

    @property
    def reynolds_numbers(self) -> np.ndarray:
        """The tabulated Reynolds numbers, sorted increasing."""
        return np.array(sorted(self.columns))

    def lift_at(self, reynolds: float, alpha) -> np.ndarray:
        """C_l(alpha) at a Reynolds number inside the tabulated range.

        Each column's shape-preserving cubic (PCHIP) in alpha, interpolated linearly in log(Re) between the two
        columns that bracket `reynolds`; no extrapolation in Re.

        Parameters
        ----------
        reynolds : float
            Reynolds number, between the smallest and largest tabulated one.
        alpha : float or array_like
            Angle of attack, rad.

        Returns
        -------
        numpy.ndarray
            The static lift coefficient at each alpha.

        Raises
        ------
        ValueError
            When `reynolds` is not finite or lies outside the tabulated range.
        """
        from scipy.interpolate import PchipInterpolator
        res = self.reynolds_numbers
        if not (math.isfinite(reynolds) and res[0] <= reynolds <= res[-1]):
            raise ValueError(f"Reynolds number {reynolds!r} outside the tabulated range {res[0]:g} to {res[-1]:g}")
        upper = int(min(np.searchsorted(res, reynolds), len(res) - 1))
        lower = max(upper - 1, 0)
        weight = 0.0 if upper == lower else math.log(reynolds / res[lower]) / math.log(res[upper] / res[lower])
        values = []
        for re_ in (res[lower], res[upper]):
            a, cl = self.columns[re_]
            values.append(PchipInterpolator(a, cl)(np.asarray(alpha, dtype=float)))
        return (1.0 - weight) * values[0] + weight * values[1]

    def curve(self, reynolds: float, cl_alpha: float) -> TabulatedStaticCurve:
        """The static curve at a Reynolds number, on the union of the columns' angles (see :meth:`lift_at`).

        Parameters
        ----------
        reynolds : float
            Reynolds number, inside the tabulated range.
        cl_alpha : float
            Attached-flow lift slope the curve is rescaled to, 1/rad.

        Returns
        -------
        TabulatedStaticCurve
            The odd, rescaled static curve at `reynolds`.
        """
        angles = np.unique(np.concatenate([a for a, _ in self.columns.values()]))
        return TabulatedStaticCurve(angles, self.lift_at(reynolds, angles), cl_alpha)


def load_lift_table(path) -> LiftTable:
    """Read a lift table data file.

    The file holds `kinematic_viscosity`, then per column `columns.<name>.reynolds` and `columns.<name>.lift.deg_NN`
    (C_l at NN degrees), each value with its source or assumption (:mod:`aselib.datafile`).

    Parameters
    ----------
    path : str or os.PathLike
        The YAML data file.

    Returns
    -------
    LiftTable
        The columns keyed by Reynolds number, angles converted to rad, and the kinematic viscosity in m^2/s.

    Raises
    ------
    DataFileError
        When the file has no columns, a lift point is not named deg_NN, a column has fewer than 3 points, or two
        columns share a Reynolds number (and, from :func:`aselib.datafile.load_parameters`, for a malformed file).
    """
    params = load_parameters(path)
    names = sorted({key.split(".")[1] for key in params.items if key.startswith("columns.")})
    if not names:
        raise DataFileError(f"{path}: no columns")
    columns = {}
    for name in names:
        reynolds = params.si(f"columns.{name}.reynolds")
        points = []
        for key, parameter in params.items.items():
            prefix = f"columns.{name}.lift."
            if key.startswith(prefix):
                label = key[len(prefix):]
                if not (label.startswith("deg_") and label[4:].isdigit()):
                    raise DataFileError(f"{path}: {key}: lift points are named deg_NN (NN the angle in degrees)")
                points.append((math.radians(int(label[4:])), parameter.value))
        if len(points) < 3:
            raise DataFileError(f"{path}: column {name} needs at least 3 lift points")
        points.sort()
        if reynolds in columns:
            raise DataFileError(f"{path}: two columns at Re = {reynolds:g}")
        columns[reynolds] = (np.array([p[0] for p in points]), np.array([p[1] for p in points]))
    return LiftTable(columns, params.si("kinematic_viscosity"))
