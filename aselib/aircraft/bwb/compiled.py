"""The flexible aircraft's residual as one compiled kernel: same equations as FlexibleAircraftBase.evaluate, faster.

aselib.aircraft.bwb.flight.FlexibleAircraftBase.evaluate is the readable numpy statement of the equations of motion
(thesis, Chiego, eq. 2.6-2.14) and stays the reference; CompiledResidual evaluates the same x_dot and generalised
force Q by the numba kernel aselib.aircraft.bwb._flight_kernels.flight_residual, and its complex-step Jacobians by
the kernel's complex specialisation in one call. On notebook 09's BWB (115 states) the numpy residual spends most of
its time in the overhead of some hundred small array operations around the compiled kinematics
(benchmarks/09_strain_beam.py measures both in the same run). tests/aircraft/bwb/test_compiled.py checks the two to
round-off on random states (real and complex) and on a short closed-loop simulation, for the beam-normal strips
of aselib.aero.strip and the flow-normal strips of aselib.aircraft.bwb.peers (the only two it implements: other
strips are refused, :func:`strip_pitch_slope`).

:meth:`CompiledResidual.run_steps` is aselib.aircraft.bwb.simulation.simulate's ROS2 step loop compiled around the
same kernel (for the two attitude descriptions of this package), tested against simulate's Python loop.

Set-up: ``python -m aselib.aircraft.bwb.compiled`` compiles and caches the kernels (``./ase.sh setup`` runs it).
"""
from __future__ import annotations

import glob
import os
import sys
import time

import numpy as np

from aselib.aircraft.bwb import flight
from aselib.aircraft.bwb._flight_kernels import PITCH_PLANE, QUATERNION, flight_residual, ros2_run
from aselib.aircraft.bwb.flight import FlexibleAircraftBase
from aselib.structures import strain_beam
from aselib.structures.strain_beam import COMPLEX_STEP

#: the residual implementations aselib.aircraft.bwb.simulation.simulate can use
RESIDUALS = ("compiled", "numpy")
#: how CompiledResidual takes the strain-rate derivative of the Jacobians
JDOT_METHODS = ("analytic", "central")


class CompiledResidual:
    """The residual of a FlexibleAircraftBase model (half or whole aircraft) by the compiled kernel.

    Parameters
    ----------
    model : aselib.aircraft.bwb.flight.FlexibleAircraftBase
        The model; its arrays are copied at construction (a later change of the model is not seen).
    jdot : {"analytic", "central"}, optional
        How the strain-rate derivative of the station Jacobians along the strain rates, J_dot zeta, is taken:
        "analytic" (the default) exactly, from the directional derivative of the SE(3) left Jacobian
        (aselib.structures._strain_kernels.twist_rate_bias: one vector pass over the frames already formed);
        "central" by the numpy reference's central difference (two more kinematics passes; equal to the
        reference to round-off). The two differ by the central difference's truncation and round-off, about
        1e-10 of the convective terms.

    Raises
    ------
    TypeError
        If `model` is not a FlexibleAircraftBase.
    ValueError
        For an unknown `jdot`.
    NotImplementedError
        If the model's strips are of a kind the kernel does not implement (:func:`strip_pitch_slope`).
    """

    def __init__(self, model: FlexibleAircraftBase, jdot: str = "analytic"):
        if not isinstance(model, FlexibleAircraftBase):
            raise TypeError(f"CompiledResidual needs a FlexibleAircraftBase model, got {type(model).__name__}")
        if jdot not in JDOT_METHODS:
            raise ValueError(f"jdot must be one of {JDOT_METHODS}, got {jdot!r}")
        self.model = model
        beam, aero = model.beam, model.aero
        pitch_slope = strip_pitch_slope(aero)
        data = model.kernel_data()
        parent, parent_at_end, ancestors = beam.member_tree
        stations = np.concatenate([data["mass_stations"], aero.stations]).astype(np.int64)
        self._mass_pos = np.arange(len(data["mass_stations"]), dtype=np.int64)
        self._strip_pos = len(data["mass_stations"]) + np.arange(aero.n_strips, dtype=np.int64)
        columns, base = beam.jacobian_columns(model.free, data["rigid_components"])
        st_elem = beam.st_elem[stations].astype(np.int64)
        flap = np.full(aero.n_strips, -1, dtype=np.int64)
        on = aero.flap_id >= 0
        flap[on] = np.asarray(model.flap_columns())[aero.flap_id[on]]
        self._args = dict(
            free=model.free.astype(np.int64), eps0=np.asarray(beam.eps0, float), n_rb=model.nrb,
            elem_length=beam.elem_length, parent=parent, parent_at_end=parent_at_end,
            ancestors=ancestors, st_elem=st_elem, st_s=np.asarray(beam.st_s[stations], float),
            columns=columns, base=base, mass_pos=self._mass_pos,
            Mb=np.ascontiguousarray(data["station_inertias"]), strip_pos=self._strip_pos, Ma=np.ascontiguousarray(model.Ma),
            K=np.ascontiguousarray(data["stiffness"]), C=np.ascontiguousarray(data["damping"]), thrust_row=data["thrust_row"],
            thrust_input=model.nc, g=model.g, strip_control=flap,
            b=aero.b, d=aero.d, width=aero.width, cla=aero.cla, cm0=aero.cm0, cd0=aero.cd0, cl_d=aero.cl_d,
            cm_d=aero.cm_d, cd_d=aero.cd_d, pitch_slope=pitch_slope, rho=float(model.rho), inflow_b=aero.inflow.b, inflow_c=aero.inflow.c,
            inflow_A_inv=np.ascontiguousarray(data["inflow_A_inv"]), lam_start=model.index["lam"].start,
            fd_step=flight.FD_STEP, analytic_jdot=jdot == "analytic")
        self._G = {np.dtype(float): np.ascontiguousarray(beam.elem_G, dtype=float),
                   np.dtype(complex): np.ascontiguousarray(beam.elem_G, dtype=complex)}
        self._series = (strain_beam.KERNEL_SERIES, strain_beam.SERIES_LIMIT)
        self._attitude = _step_attitude(model)
        self._kinematic = np.ones(model.nx, bool)      # the attitude entries, filled by the model's own rates
        self._kinematic[:2 * model.nf + model.nrb] = False
        self._kinematic[model.index["lam"]] = False

    def _residual_args(self):
        a = self._args
        return (a["free"], a["eps0"], a["n_rb"], a["elem_length"], a["parent"], a["parent_at_end"],
                self._G[np.dtype(float)], a["ancestors"], a["st_elem"], a["st_s"], self._series[0], self._series[1],
                a["columns"], a["base"], a["mass_pos"], a["Mb"], a["strip_pos"], a["Ma"], a["K"], a["C"],
                a["thrust_row"], a["thrust_input"], a["g"], a["strip_control"], a["b"], a["d"], a["width"], a["cla"],
                a["cm0"], a["cd0"], a["cl_d"], a["cm_d"], a["cd_d"], a["pitch_slope"], a["rho"], a["inflow_b"],
                a["inflow_c"], a["inflow_A_inv"], a["lam_start"], a["fd_step"], a["analytic_jdot"])

    @property
    def has_step_loop(self) -> bool:
        """Whether :meth:`run_steps` can integrate this model: its attitude is one the compiled loop carries (the
        pitch plane of SymmetricFlexibleAircraft, the quaternion of FlexibleAircraft6DOF), otherwise the caller
        steps in Python around :meth:`evaluate`."""
        return self._attitude is not None

    def run_steps(self, k, k_end, check_first, rows, X, Xs, inverses, ref_state, strain_limit, WG, WGD, UT, K, XT,
                  h, control_limit, actuator_time, refresh_pitch, max_pitch, max_strain, sat_steps, max_err,
                  evaluations, stale, failed, worst) -> int:
        """ROS2 steps of :func:`aselib.aircraft.bwb.simulation.simulate` for the live rows, compiled
        (aselib.aircraft.bwb._flight_kernels.ros2_run): the same stages, servo, clipping, refresh test and
        divergence tests as simulate's Python loop, until grid index `k_end`, a step whose iteration matrix must be
        recomputed first (`stale` marks the rows; the step is not taken) or a step at which a row diverges
        (`failed`: 1 not finite, 2 pitch, 3 strain, the worst free strain in `worst`). The arrays are simulate's
        own and are updated in place.

        Parameters
        ----------
        k, k_end : int
            First and last grid index.
        check_first : bool
            Apply the refresh test before the first step (False right after the caller refreshed).
        rows : numpy.ndarray of int64
            The live rows of the batch.
        X, Xs, inverses, ref_state, strain_limit, WG, WGD, UT, K, XT : numpy.ndarray
            simulate's states (B, na), stored states (B, n_t, na), step inverses, states of the last refresh,
            strain refresh limit per row, gusts and rates (B, n_t, ns), trim inputs and states, gains (B, nc, nx).
        h, control_limit, actuator_time, refresh_pitch, max_pitch, max_strain : float
            Step (s) and simulate's options.
        sat_steps, max_err, evaluations, stale, failed, worst : numpy.ndarray
            Per-row counters and flags, updated.

        Returns
        -------
        int
            The grid index reached.

        Raises
        ------
        TypeError
            If the model has no compiled step loop (:attr:`has_step_loop`).
        """
        if self._attitude is None:
            raise TypeError(f"no compiled step loop for {type(self.model).__name__}")
        m = self.model
        kind, att = self._attitude
        return int(ros2_run(kind, att, m.index["beta"].start, int(k), int(k_end), bool(check_first),
                            np.asarray(rows, np.int64), X, Xs, inverses, ref_state, strain_limit, WG, WGD, UT, K, XT,
                            m.nc, float(h), float(control_limit), float(actuator_time), float(refresh_pitch),
                            float(max_pitch), float(max_strain), m.nf, self._residual_args(), sat_steps, max_err,
                            evaluations, stale, failed, worst))

    def evaluate(self, x, u, wg=None, wgd=None):
        """x_dot (B, nx) and the generalised force Q (B, nf + nrb) for a batch of states, as
        :meth:`aselib.aircraft.bwb.flight.FlexibleAircraftBase.evaluate` (complex-safe).

        Parameters
        ----------
        x : array_like, shape (nx,) or (B, nx)
            States.
        u : array_like, shape (nu,) or (B, nu)
            Inputs (controls, the model's thrust share).
        wg, wgd : array_like, shape (ns,) or (B, ns), optional
            Gust velocity per strip (inertial +z, m/s) and its rate (m/s^2); default zero.

        Returns
        -------
        xdot : numpy.ndarray, shape (B, nx)
            State derivatives.
        Q : numpy.ndarray, shape (B, nf + nrb)
            Generalised force on the strains and the free twist components of B.
        """
        m = self.model
        x = np.atleast_2d(x)
        Bn = x.shape[0]
        ns = m.ns
        dtype = np.result_type(x, u, float) if wg is None and wgd is None else np.result_type(x, u, wg, wgd, float)
        dtype = np.dtype(complex) if np.issubdtype(dtype, np.complexfloating) else np.dtype(float)
        X = np.require(x, dtype, ("C", "W"))
        U = _batch(u, (Bn, m.nu), dtype)
        WG = np.zeros((Bn, ns), dtype) if wg is None else _batch(wg, (Bn, ns), dtype)
        WGD = np.zeros((Bn, ns), dtype) if wgd is None else _batch(wgd, (Bn, ns), dtype)
        Rb = m.body_rotation(X)
        up = np.ascontiguousarray(Rb[:, 2, :], dtype=dtype)
        xdot = np.empty((Bn, m.nx), dtype)
        Q = np.empty((Bn, m.nf + m.nrb), dtype)
        a = self._args
        flight_residual(
            X, U, WG, WGD, up, a["free"], a["eps0"], a["n_rb"], a["elem_length"], a["parent"], a["parent_at_end"],
            self._G[dtype], a["ancestors"], a["st_elem"], a["st_s"], self._series[0], self._series[1], a["columns"],
            a["base"], a["mass_pos"], a["Mb"], a["strip_pos"], a["Ma"], a["K"], a["C"],
            a["thrust_row"], a["thrust_input"], a["g"], a["strip_control"], a["b"], a["d"], a["width"], a["cla"],
            a["cm0"], a["cd0"], a["cl_d"], a["cm_d"], a["cd_d"], a["pitch_slope"], a["rho"], a["inflow_b"], a["inflow_c"],
            a["inflow_A_inv"], a["lam_start"], a["fd_step"], a["analytic_jdot"], xdot, Q)
        xdot[:, self._kinematic] = m.kinematic_rates(X, X[:, m.index["beta"]], Rb)
        return xdot, Q

    def jacobians(self, x, u, gust: bool = True):
        """(A, B, Bw, Bwd) = d x_dot / d (x, u, w_g, w_g_dot) at (x, u, 0, 0) by complex step (exact), all columns
        in one call of the kernel; as :meth:`aselib.aircraft.bwb.flight.FlexibleAircraftBase.jacobians`.

        Parameters
        ----------
        x : array_like, shape (nx,)
            State.
        u : array_like, shape (nu,)
            Inputs.
        gust : bool, optional
            Also the gust columns Bw, Bwd; with False they are returned as None. Default True.

        Returns
        -------
        A, B, Bw, Bwd : numpy.ndarray or None
            Shapes (nx, nx), (nx, nu), (nx, ns), (nx, ns).
        """
        m = self.model
        nx, nu, ns = m.nx, m.nu, m.ns
        n_all = nx + nu + (2 * ns if gust else 0)
        P = np.repeat(np.concatenate([np.asarray(x, float), np.asarray(u, float), np.zeros(2 * ns)])[None]
                      .astype(complex), n_all, axis=0)
        P[np.arange(n_all), np.arange(n_all)] += 1j * COMPLEX_STEP
        a, b = nx, nx + nu
        D = (self.evaluate(P[:, :a], P[:, a:b], P[:, b:b + ns], P[:, b + ns:])[0].imag / COMPLEX_STEP).T
        if not gust:
            return D[:, :a], D[:, a:b], None, None
        return D[:, :a], D[:, a:b], D[:, b:b + ns], D[:, b + ns:]


#: the strip methods whose equations the kernel carries (a subclass overriding one of them is another model)
_STRIP_METHODS = ("strip_wrench", "inflow_forcing", "apparent_mass", "_pitch", "_projection")


def strip_pitch_slope(aero) -> np.ndarray:
    """The slope t per strip of the pitch axis w_x + t w_y that the kernel uses for `aero`'s strips.

    The kernel implements two strip formulations exactly: the beam-normal section of
    aselib.aero.strip.StripAerodynamics (t = 0) and the section pitched about the flow-normal axis of
    aselib.aircraft.bwb.peers.FlowNormalStrips (its `pitch_axis_slope`; its streamwise section coefficients are
    attributes of the strips, read as they are). Any other strip class, including a subclass of either that
    overrides one of their load, inflow or apparent-mass methods, is refused rather than evaluated by equations
    that are not its own.

    Parameters
    ----------
    aero : aselib.aero.strip.StripAerodynamics
        The model's strips.

    Returns
    -------
    numpy.ndarray, shape (n_strips,)
        t per strip (zeros for the beam-normal strips).

    Raises
    ------
    NotImplementedError
        For strips whose equations the kernel does not implement.
    """
    from aselib.aero.strip import StripAerodynamics
    from aselib.aircraft.bwb.peers import FlowNormalStrips

    kind = type(aero)
    for known in (FlowNormalStrips, StripAerodynamics):
        if all(getattr(kind, name, None) is getattr(known, name, None) for name in _STRIP_METHODS):
            if known is StripAerodynamics:
                return np.zeros(aero.n_strips)
            return np.ascontiguousarray(aero.pitch_axis_slope, dtype=float)
    raise NotImplementedError(
        f"the compiled residual implements the strips of StripAerodynamics and FlowNormalStrips only, not "
        f"{kind.__module__}.{kind.__qualname__}: use residual='numpy' (FlexibleAircraftBase.evaluate) for it")


def _step_attitude(model):
    """(attitude kind, index of the first attitude state) of the compiled step loop, or None for a model whose
    attitude it does not carry (its own body_rotation, kinematic_rates and pitch)."""
    from aselib.aircraft.bwb.flight import SymmetricFlexibleAircraft
    from aselib.aircraft.bwb.whole_aircraft import FlexibleAircraft6DOF

    names = ("body_rotation", "kinematic_rates", "pitch", "kinematic_states", "rigid_components")
    for known, kind, first in ((SymmetricFlexibleAircraft, PITCH_PLANE, "theta"),
                               (FlexibleAircraft6DOF, QUATERNION, "quat")):
        if all(getattr(type(model), n) is getattr(known, n) for n in names):
            start = model.index[first]
            return kind, int(start if isinstance(start, (int, np.integer)) else start.start)
    return None


def _batch(a, shape, dtype):
    """`a` as a writable C-contiguous array of `shape` and `dtype` (broadcast only when needed: this runs every
    step). Writable as well as contiguous: numba types a read-only array (a broadcast view of one state, which
    numpy calls contiguous) as an argument type of its own and compiles the kernel anew for it (the same machine
    code, about half a minute each); so each dtype needs one specialisation only."""
    a = np.asarray(a, dtype=dtype)
    if a.shape != shape:
        a = np.broadcast_to(a, shape)
    return np.require(a, requirements=("C", "W"))


def compile_kernels() -> float:
    """Compile (or load from numba's cache) the flight residual kernel for real and complex states and the
    simulation's step loop.

    numba keys its cache by the kernel's own file, not by the kinematics kernel it calls
    (aselib.structures._strain_kernels): the set-up step therefore drops this kernel's cached machine code first
    (it runs when either file has changed), so a stale copy cannot outlive a change of the kinematics. In a process
    that has already loaded the kernel the cache is left alone.

    Returns
    -------
    float
        Wall-clock seconds taken, s.
    """
    from aselib.aircraft.bwb.variants import ModelSettings
    from aselib.datafile import REPO_ROOT

    start = time.perf_counter()
    cache = os.path.join(os.path.dirname(sys.modules[flight_residual.__module__].__file__), "__pycache__")
    if not flight_residual.signatures:        # a fresh process: nothing of the kernel loaded yet
        for path in glob.glob(os.path.join(cache, "_flight_kernels.*.nb[ic]")):
            os.remove(path)
    model = ModelSettings(6096.0, n_inflow=2).build(flight.load_model_data(REPO_ROOT / "data" / "09_bwb_lqr_model.yaml"))
    res = CompiledResidual(model)
    x = model.state(model.beam.eps0[model.free], 0.05, 100.0)
    res.evaluate(x, np.zeros(model.nu))
    res.evaluate(x + 1e-3, np.zeros(model.nu))                    # non-zero strain rates
    res.evaluate(x + 1e-30j, np.zeros(model.nu))
    central = CompiledResidual(model, jdot="central")                  # the reference's central difference
    central.evaluate(x + 1e-3, np.zeros(model.nu))
    central.evaluate(x + 1e-30j, np.zeros(model.nu))
    # the step loop, with the argument types simulate passes (zero step matrices: the state stays put)
    n, na = 1, model.nx + model.nc
    X = np.concatenate([x, np.zeros(model.nc)])[None]
    res.run_steps(0, 1, True, np.zeros(n, np.int64), X, np.zeros((n, 2, na)), np.zeros((n, na, na)), X.copy(),
                  np.full(n, 0.05), np.zeros((n, 2, model.ns)), np.zeros((n, 2, model.ns)), np.zeros((n, model.nu)),
                  np.zeros((n, model.nc, model.nx)), x[None].copy(), 0.0025, 0.5, 0.02, 0.2, 2.0, 2.0,
                  np.zeros(n, np.int64), np.zeros(n), np.zeros(n, np.int64), np.zeros(n, bool), np.zeros(n, np.int64),
                  np.zeros(n, np.int64))
    return time.perf_counter() - start


if __name__ == "__main__":
    seconds = compile_kernels()
    print(f"flight residual and step-loop kernels ready ({seconds:.1f} s)", file=sys.stderr)
