"""The closed-loop MPC step with DAQP as one compiled kernel (numba), calling DAQP's and numpy's C code directly.

:meth:`aselib.control.mpc.MpcController.step` with ``solver="daqp"`` spends most of its time around the solver: some
fifteen small numpy operations (the linear term q = Kx x + Kb u_{k-1} + Ke e, the moving bound rows, the model
prediction) and the DAQP Python wrapper, whose ``update`` and ``solve`` convert and copy their arguments and results
(on notebook 03's HALE problem the solve itself takes about 1 us of a 30 us step). :func:`daqp_mpc_step` does the
whole step in one call on buffers laid out once (:func:`step_layout`) and calls the same C functions the wrapper
calls (``daqp_update_ldp`` and ``daqp_solve`` of the installed DAQP) and, for every matrix-vector product, the
``cblas_dgemv`` numpy's ``matmul`` calls, with the same arguments. So the numbers are the same as the numpy/wrapper
path's, bit for bit (asserted by the tests on the HALE problem and on random problems), not only to round-off.

The C functions are called by address (:func:`c_entry_points`), passed to the kernel at run time, so that the machine
code does not depend on where the libraries are loaded and numba can cache it on disk (``cache=True``;
``python -m aselib.control.mpc`` compiles it, ``./ase.sh setup`` runs that). The DAQP data structures are
laid out as in DAQP's C headers (``DAQPProblem``, ``DAQPResult``); the layout is used only for the DAQP versions in
:data:`DAQP_VERSIONS` and only after a self-check in the running process (:func:`c_entry_points`: a small QP solved
through the wrapper and through the direct calls must agree bitwise), else the caller keeps the wrapper path.
"""
from __future__ import annotations

import ctypes
import glob
import os
import weakref
from importlib import metadata

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.extending import intrinsic

#: DAQP releases whose C structures (DAQPProblem: n, m, ms, H, f, A, bupper, blower, sense, break_points, nh,
#: problem_type; DAQPResult: x, lam, fval, soft_slack, exitflag, iter, nodes, solve_time, setup_time) and set-up
#: sequence (allocate_daqp_settings, setup_daqp_main(qp, work, &time, 0); update: daqp_update_ldp(mask, work, qp))
#: were checked against the installed binary
DAQP_VERSIONS = ("0.11.0",)
#: daqp_update_ldp masks (DAQP's constants.h): the linear term v and the bounds d
UPDATE_V, UPDATE_D = 4, 8
#: bytes reserved for a DAQPWorkspace (its C struct is about 330 bytes in 0.11.0; DAQP allocates its arrays itself)
WORKSPACE_BYTES = 4096
#: kernel return code for a non-finite measured state (DAQP's exit flags are small integers)
NOT_FINITE = -1000
#: offset added to a failed daqp_update_ldp exit flag in the kernel's return code
UPDATE_FAILED = -2000


class _Problem(ctypes.Structure):
    _fields_ = [("n", ctypes.c_int), ("m", ctypes.c_int), ("ms", ctypes.c_int), ("H", ctypes.c_void_p),
                ("f", ctypes.c_void_p), ("A", ctypes.c_void_p), ("bupper", ctypes.c_void_p),
                ("blower", ctypes.c_void_p), ("sense", ctypes.c_void_p), ("break_points", ctypes.c_void_p),
                ("nh", ctypes.c_int), ("problem_type", ctypes.c_int)]


class _Result(ctypes.Structure):
    _fields_ = [("x", ctypes.c_void_p), ("lam", ctypes.c_void_p), ("fval", ctypes.c_double),
                ("soft_slack", ctypes.c_double), ("exitflag", ctypes.c_int), ("iter", ctypes.c_int),
                ("nodes", ctypes.c_int), ("solve_time", ctypes.c_double), ("setup_time", ctypes.c_double)]


PROBLEM_SLOTS, RESULT_SLOTS = ctypes.sizeof(_Problem) // 8, ctypes.sizeof(_Result) // 8   # 10 and 8 float64 slots
_EXITFLAG_BYTE, _ITER_BYTE, _SOLVE_TIME_SLOT = _Result.exitflag.offset, _Result.iter.offset, _Result.solve_time.offset // 8


# ---- calls of C functions by address, and raw memory access, from compiled code ----

def _int64_args(*tys):
    return all(isinstance(t, types.Integer) and t.bitwidth == 64 for t in tys)


@intrinsic
def _address(typingctx, arr):
    """The data address of a numpy array, as an int64."""
    if not isinstance(arr, types.Array):
        return None

    def codegen(context, builder, signature, args):
        ary = context.make_array(signature.args[0])(context, builder, args[0])
        return builder.ptrtoint(ary.data, ir.IntType(64))
    return types.int64(arr), codegen


@intrinsic
def _load_i32(typingctx, address):
    """The int32 at a memory address."""
    if not _int64_args(address):
        return None

    def codegen(context, builder, signature, args):
        return builder.load(builder.inttoptr(args[0], ir.IntType(32).as_pointer()))
    return types.int32(address), codegen


@intrinsic
def _gemv(typingctx, fn, rows, cols, a, x, y):
    """y = A x by cblas_dgemv at address `fn` (ILP64: 64-bit integers), A row-major rows x cols at address `a`,
    called as numpy's matmul calls it for a C-contiguous matrix: (RowMajor, NoTrans, rows, cols, 1.0, a, cols, x, 1,
    0.0, y, 1)."""
    if not _int64_args(fn, rows, cols, a, x, y):
        return None

    def codegen(context, builder, signature, args):
        i32, i64, f64, ptr = ir.IntType(32), ir.IntType(64), ir.DoubleType(), ir.IntType(8).as_pointer()
        fnty = ir.FunctionType(ir.VoidType(), [i32, i32, i64, i64, f64, ptr, i64, ptr, i64, f64, ptr, i64])
        f, nrows, ncols, pa, px, py = args
        one = ir.Constant(i64, 1)
        builder.call(builder.inttoptr(f, fnty.as_pointer()),
                     [ir.Constant(i32, 101), ir.Constant(i32, 111), nrows, ncols, ir.Constant(f64, 1.0),
                      builder.inttoptr(pa, ptr), ncols, builder.inttoptr(px, ptr), one, ir.Constant(f64, 0.0),
                      builder.inttoptr(py, ptr), one])
        return context.get_dummy_value()
    return types.void(fn, rows, cols, a, x, y), codegen


@intrinsic
def _daqp_update(typingctx, fn, mask, work, problem):
    """int daqp_update_ldp(int mask, DAQPWorkspace *work, DAQPProblem *qp) at address `fn`."""
    if not _int64_args(fn, mask, work, problem):
        return None

    def codegen(context, builder, signature, args):
        i32, ptr = ir.IntType(32), ir.IntType(8).as_pointer()
        fnty = ir.FunctionType(i32, [i32, ptr, ptr])
        f, msk, pw, pq = args
        return builder.call(builder.inttoptr(f, fnty.as_pointer()),
                            [builder.trunc(msk, i32), builder.inttoptr(pw, ptr), builder.inttoptr(pq, ptr)])
    return types.int32(fn, mask, work, problem), codegen


@intrinsic
def _daqp_solve(typingctx, fn, result, work):
    """void daqp_solve(DAQPResult *res, DAQPWorkspace *work) at address `fn`."""
    if not _int64_args(fn, result, work):
        return None

    def codegen(context, builder, signature, args):
        ptr = ir.IntType(8).as_pointer()
        fnty = ir.FunctionType(ir.VoidType(), [ptr, ptr])
        f, pr, pw = args
        builder.call(builder.inttoptr(f, fnty.as_pointer()), [builder.inttoptr(pr, ptr), builder.inttoptr(pw, ptr)])
        return context.get_dummy_value()
    return types.void(fn, result, work), codegen


# ---- the step ----

# int64 slots of the layout vector I: sizes and flags, C addresses, then offsets of the blocks in the float buffer F
(_N, _M, _NW, _NU, _MC, _RATE, _PE, _FIRST, _HAVE_PRED, _MASK,
 _GEMV, _UPDATE, _SOLVE, _WORK,
 _KX, _KB, _KE, _KW, _KR, _A, _B, _BW, _Q, _TMP, _SLO, _SHI, _LO, _HI, _XPRED, _XTMP, _X, _LAM, _PROBLEM, _RESULT,
 _SLOTS) = range(35)
#: the float blocks of F in order (sizes from :func:`step_layout`)
BLOCKS = ("Kx", "Kb", "Ke", "Kw", "Kr", "A", "B", "Bw", "q", "tmp", "static_lower", "static_upper", "lower", "upper",
          "x_pred", "x_tmp", "x", "lam", "problem", "result")


@njit(cache=True)
def _add_into(q, F, start, size):
    for i in range(size):
        q[i] += F[start + i]


@njit(cache=True)
def daqp_mpc_step(x, u_prev, wz, n_w, n_r, F, I, out):
    """One MPC step (:meth:`aselib.control.mpc.MpcController.step`, solver "daqp") on the buffers of
    :func:`step_layout`.

    The operations of the numpy/wrapper path in its order: e = x - x^p (zero at the first step); q = Kx x, then
    + Kb u_{k-1} (with a rate weight), + Ke e (with a correction gain L), + Kw W (with a preview), + Kr Z_ref (with a
    reference), each product by cblas_dgemv into a scratch vector and added; the first rate rows' bounds = their
    static value + u_{k-1}; daqp_update_ldp (linear term, and bounds if they move) and daqp_solve; then
    x^p = A x + B u_k (+ Bw w_k with a preview) for the next step's prediction error.

    Parameters
    ----------
    x : numpy.ndarray, shape (n,)
        Measured model state (float64, contiguous).
    u_prev : numpy.ndarray, shape (m,)
        u_{k-1}.
    wz : numpy.ndarray
        The stacked preview W (first `n_w` entries) then the stacked reference (next `n_r`); may be empty.
    n_w, n_r : int
        Lengths of W and of the reference in `wz` (0: absent).
    F : numpy.ndarray of float64
        The float buffer of :func:`step_layout` (matrices, work vectors, DAQP's problem and result structures).
    I : numpy.ndarray of int64
        Its layout vector (sizes, flags, C addresses, block offsets); the "have a prediction" flag is set here.
    out : numpy.ndarray, shape (Nu m + n,)
        Receives the optimal sequence U and the prediction error e.

    Returns
    -------
    flag : int
        DAQP's exit flag (> 0 solved), :data:`NOT_FINITE` for a non-finite state, or :data:`UPDATE_FAILED` + the
        flag of a failed update.
    iterations : int
        DAQP's iterations.
    solve_time : float
        DAQP's solve time, s.
    """
    n, m, nw, nU = I[_N], I[_M], I[_NW], I[_NU]
    for i in range(n):
        if not np.isfinite(x[i]):
            return NOT_FINITE, 0, 0.0
    base = _address(F)
    gemv, tmp, q = I[_GEMV], I[_TMP], I[_Q]
    e = out[nU:]
    if I[_HAVE_PRED]:
        xp = I[_XPRED]
        for i in range(n):
            e[i] = x[i] - F[xp + i]
    else:
        e[:] = 0.0
    qv = F[q:q + nU]
    _gemv(gemv, nU, n, base + 8 * I[_KX], _address(x), base + 8 * q)
    if I[_RATE]:
        _gemv(gemv, nU, m, base + 8 * I[_KB], _address(u_prev), base + 8 * tmp)
        _add_into(qv, F, tmp, nU)
    if I[_PE]:
        _gemv(gemv, nU, n, base + 8 * I[_KE], _address(out) + 8 * nU, base + 8 * tmp)
        _add_into(qv, F, tmp, nU)
    if n_w > 0:
        _gemv(gemv, nU, n_w, base + 8 * I[_KW], _address(wz), base + 8 * tmp)
        _add_into(qv, F, tmp, nU)
    if n_r > 0:
        _gemv(gemv, nU, n_r, base + 8 * I[_KR], _address(wz) + 8 * n_w, base + 8 * tmp)
        _add_into(qv, F, tmp, nU)
    first = I[_FIRST]
    if first >= 0:
        lo, hi, slo, shi = I[_LO] + first, I[_HI] + first, I[_SLO] + first, I[_SHI] + first
        for i in range(m):
            F[lo + i] = F[slo + i] + u_prev[i]
            F[hi + i] = F[shi + i] + u_prev[i]
    flag = _daqp_update(I[_UPDATE], I[_MASK], I[_WORK], base + 8 * I[_PROBLEM])
    if flag < 0:
        return UPDATE_FAILED + flag, 0, 0.0
    result = base + 8 * I[_RESULT]
    _daqp_solve(I[_SOLVE], result, I[_WORK])
    flag = _load_i32(result + _EXITFLAG_BYTE)
    iterations = _load_i32(result + _ITER_BYTE)
    solve_time = F[I[_RESULT] + _SOLVE_TIME_SLOT]
    if flag <= 0:
        return flag, iterations, solve_time
    xs = I[_X]
    for i in range(nU):
        out[i] = F[xs + i]
    xp, xt = I[_XPRED], I[_XTMP]
    _gemv(gemv, n, n, base + 8 * I[_A], _address(x), base + 8 * xp)
    _gemv(gemv, n, m, base + 8 * I[_B], _address(out), base + 8 * xt)       # u_k = U[:m]
    _add_into(F[xp:xp + n], F, xt, n)
    if n_w > 0 and nw > 0:
        _gemv(gemv, n, nw, base + 8 * I[_BW], _address(wz), base + 8 * xt)  # w_k = W[:nw]
        _add_into(F[xp:xp + n], F, xt, n)
    I[_HAVE_PRED] = 1
    return flag, iterations, solve_time


# ---- C entry points, buffers and the DAQP workspace (Python side) ----

_ENTRY_POINTS: dict | None = None


def _numpy_gemv():
    """(address of cblas_dgemv, its library) of the BLAS numpy's matmul uses (numpy wheels: scipy-openblas, ILP64), or
    (None, reason)."""
    here = os.path.dirname(np.__file__)
    for lib_path in sorted(glob.glob(os.path.join(here, os.pardir, "numpy.libs", "lib*openblas*.so*"))):
        lib = ctypes.CDLL(lib_path)
        for name in ("scipy_cblas_dgemv64_", "cblas_dgemv64_"):
            fn = getattr(lib, name, None)
            if fn is not None:
                return ctypes.cast(fn, ctypes.c_void_p).value, lib
    return None, "numpy's ILP64 OpenBLAS (cblas_dgemv) not found beside numpy"


def c_entry_points() -> dict:
    """Addresses of the C functions the kernel calls, checked in this process; ``{"reason": ...}`` if unavailable.

    The check: numpy's matmul and the found cblas_dgemv agree bitwise on random matrices of several shapes, and a
    small box-and-rate QP solved twice (the second warm-started) through the DAQP wrapper (``daqp.Model``) and through
    the direct calls gives the same solution, multipliers, exit flag and iterations, bit for bit.

    Returns
    -------
    dict
        ``gemv``, ``update``, ``solve`` (addresses), ``lib`` (the DAQP library handle), or ``reason`` alone.
    """
    global _ENTRY_POINTS
    if _ENTRY_POINTS is None:
        _ENTRY_POINTS = _find_entry_points()
    return _ENTRY_POINTS


def _find_entry_points():
    import daqp

    try:
        version = metadata.version("daqp")
    except metadata.PackageNotFoundError:
        version = "unknown"
    if version not in DAQP_VERSIONS:
        return {"reason": f"daqp {version}: its C structures were checked only for {', '.join(DAQP_VERSIONS)}"}
    gemv, blas = _numpy_gemv()
    if gemv is None:
        return {"reason": blas}
    rng = np.random.default_rng(1)
    fn = ctypes.CFUNCTYPE(None, ctypes.c_int, ctypes.c_int, ctypes.c_int64, ctypes.c_int64, ctypes.c_double,
                          ctypes.c_void_p, ctypes.c_int64, ctypes.c_void_p, ctypes.c_int64, ctypes.c_double,
                          ctypes.c_void_p, ctypes.c_int64)(gemv)
    for rows, cols in ((2, 1), (3, 2), (13, 13), (20, 13), (20, 2), (13, 2), (30, 40), (7, 31)):
        A, v = rng.standard_normal((rows, cols)), rng.standard_normal(cols)
        y = np.empty(rows)
        fn(101, 111, rows, cols, 1.0, A.ctypes.data, cols, v.ctypes.data, 1, 0.0, y.ctypes.data, 1)
        if not np.array_equal(y, A @ v):
            return {"reason": f"cblas_dgemv differs from numpy's matmul on a {rows}x{cols} matrix"}
    lib = ctypes.CDLL(daqp.__file__)
    points = {"gemv": gemv, "lib": lib, "blas": blas}
    for key, name in (("update", "daqp_update_ldp"), ("solve", "daqp_solve")):
        points[key] = ctypes.cast(getattr(lib, name), ctypes.c_void_p).value
    lib.setup_daqp_main.restype = ctypes.c_int
    lib.setup_daqp_main.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.POINTER(ctypes.c_double), ctypes.c_int]
    lib.daqp_update_ldp.restype = ctypes.c_int
    lib.daqp_update_ldp.argtypes = [ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p]
    for name in ("allocate_daqp_settings", "free_daqp_workspace", "free_daqp_ldp"):
        getattr(lib, name).restype, getattr(lib, name).argtypes = None, [ctypes.c_void_p]
    lib.daqp_solve.restype, lib.daqp_solve.argtypes = None, [ctypes.c_void_p, ctypes.c_void_p]
    reason = _self_check(points, rng)
    return points if reason is None else {"reason": reason}


def _self_check(points, rng):
    """None if a small QP solves bitwise alike through daqp.Model and through DirectDaqp, else the difference."""
    import daqp

    n = 4
    L = rng.standard_normal((n, n))
    H = L @ L.T + n * np.eye(n)
    A = np.eye(n) - np.eye(n, k=-1)
    lower = -np.r_[np.full(n, 0.3), np.full(n, 0.1)]
    upper = -lower
    model = daqp.Model()
    model.setup(H, np.zeros(n), A, upper.copy(), lower.copy(), np.zeros(2 * n, dtype=np.int32))
    buf = np.zeros(8 * n + PROBLEM_SLOTS + RESULT_SLOTS)
    f, lo, hi, x, lam = buf[:n], buf[n:3 * n], buf[3 * n:5 * n], buf[5 * n:6 * n], buf[6 * n:8 * n]
    lo[:], hi[:] = lower, upper
    direct = DirectDaqp(points, H, A, n, f, lo, hi, x, lam, buf, 8 * n, 8 * n + PROBLEM_SLOTS)
    for q in (rng.standard_normal(n) * 10, rng.standard_normal(n) * 10):
        lo[n:n + 1] -= 0.05
        hi[n:n + 1] -= 0.05
        model.update(f=q, blower=lo.copy(), bupper=hi.copy())
        xm, _, flag_m, info = model.solve()
        f[:] = q
        flag_d, iters_d = direct.solve(UPDATE_V | UPDATE_D)
        if not (flag_m == flag_d and info["iterations"] == iters_d and np.array_equal(xm, x)
                and np.array_equal(info["lam"], lam)):
            return "the direct DAQP calls differ from daqp.Model on a test QP (an incompatible DAQP build)"
    return None


class DirectDaqp:
    """A DAQP workspace driven by direct C calls, its data in caller-owned buffers (used by :func:`daqp_mpc_step`).

    Set up as ``daqp.Model.setup`` does it (``allocate_daqp_settings``, then ``setup_daqp_main`` with an initial
    zero linear term and the given bounds, all constraints inequalities) on a DAQPProblem structure written into
    `buffer` at slot `problem_slot` (pointing to `f`, `lower`, `upper`, P and A), with a DAQPResult at `result_slot`
    (pointing to `x` and `lam`). The buffers must stay where they are for the workspace's life (numpy arrays do);
    the workspace is freed with this object.

    Parameters
    ----------
    points : dict
        :func:`c_entry_points`.
    P : numpy.ndarray, shape (n, n)
        Hessian, C-contiguous (kept referenced).
    A : numpy.ndarray, shape (mA, n)
        General constraint rows, C-contiguous; the first m - mA rows of the bounds are simple bounds.
    n : int
        Number of variables.
    f, lower, upper, x, lam : numpy.ndarray
        Views into `buffer`: linear term (zero at set-up), bounds (m), solution (n), multipliers (m).
    buffer : numpy.ndarray of float64
        The buffer holding the views and the two structures.
    problem_slot, result_slot : int
        Float slots of the DAQPProblem (10 slots) and DAQPResult (8) structures in `buffer`.

    Raises
    ------
    RuntimeError
        If DAQP's set-up fails.
    """

    def __init__(self, points, P, A, n, f, lower, upper, x, lam, buffer, problem_slot, result_slot):
        lib = points["lib"]
        m = lower.shape[0]
        self._keep = (np.ascontiguousarray(P, dtype=float), np.ascontiguousarray(A, dtype=float),
                      np.zeros(m, dtype=np.int32), buffer)
        H, Ag, sense, _ = self._keep
        base = buffer.ctypes.data
        self.problem_address, self.result_address = base + 8 * problem_slot, base + 8 * result_slot
        problem = _Problem.from_address(self.problem_address)
        problem.n, problem.m, problem.ms = n, m, m - Ag.shape[0]
        problem.H, problem.f, problem.A = H.ctypes.data, f.ctypes.data, Ag.ctypes.data if Ag.shape[0] else None
        problem.bupper, problem.blower, problem.sense = upper.ctypes.data, lower.ctypes.data, sense.ctypes.data
        problem.break_points, problem.nh, problem.problem_type = None, 0, 0
        result = _Result.from_address(self.result_address)
        result.x, result.lam = x.ctypes.data, lam.ctypes.data
        self._work = np.zeros(WORKSPACE_BYTES // 8)
        self.work_address = self._work.ctypes.data
        lib.allocate_daqp_settings(self.work_address)
        seconds = ctypes.c_double(0.0)
        flag = lib.setup_daqp_main(self.problem_address, self.work_address, ctypes.byref(seconds), 0)
        # free DAQP's own allocations (not the workspace struct, which is this object's buffer) with the object
        self._finalizer = weakref.finalize(self, _free_workspace, lib, self._work)
        if flag < 0:
            raise RuntimeError(f"DAQP set-up by direct call failed: exit flag {flag}")
        self._lib, self._x, self._lam = lib, x, lam

    def solve(self, mask: int) -> tuple[int, int]:
        """daqp_update_ldp(mask) and daqp_solve from Python (for checks): (exit flag, iterations).

        Parameters
        ----------
        mask : int
            Update mask (:data:`UPDATE_V`, :data:`UPDATE_D`).

        Returns
        -------
        tuple of int
            DAQP's exit flag and iterations.
        """
        flag = self._lib.daqp_update_ldp(mask, self.work_address, self.problem_address)
        if flag < 0:
            return UPDATE_FAILED + flag, 0
        self._lib.daqp_solve(self.result_address, self.work_address)
        result = _Result.from_address(self.result_address)
        return int(result.exitflag), int(result.iter)


def _free_workspace(lib, work):
    lib.free_daqp_workspace(work.ctypes.data)
    lib.free_daqp_ldp(work.ctypes.data)


def step_layout(sizes: dict) -> tuple[np.ndarray, np.ndarray, dict, dict]:
    """The float buffer F and layout vector I of :func:`daqp_mpc_step` for blocks of the given sizes.

    Parameters
    ----------
    sizes : dict
        Number of float64 slots of each block of :data:`BLOCKS` ("problem" and "result" are set here).

    Returns
    -------
    F : numpy.ndarray of float64
        Zeroed buffer.
    I : numpy.ndarray of int64
        Layout vector with the block offsets filled in (the sizes, flags and addresses are the caller's).
    views : dict
        Block name -> view into F.
    offsets : dict
        Block name -> its first slot in F.
    """
    sizes = {**sizes, "problem": PROBLEM_SLOTS, "result": RESULT_SLOTS}
    offsets, total = {}, 0
    for name in BLOCKS:
        offsets[name] = total
        total += int(sizes[name])
    F = np.zeros(max(total, 1))
    I = np.zeros(_SLOTS, dtype=np.int64)
    for name, slot in zip(BLOCKS, range(_KX, _SLOTS)):
        I[slot] = offsets[name]
    return F, I, {name: F[offsets[name]:offsets[name] + int(sizes[name])] for name in BLOCKS}, offsets


#: slots of I set by the caller, by name
SLOTS = {"n": _N, "m": _M, "nw": _NW, "nU": _NU, "mc": _MC, "rate": _RATE, "pe": _PE, "first": _FIRST,
         "have_pred": _HAVE_PRED, "mask": _MASK, "gemv": _GEMV, "update": _UPDATE, "solve": _SOLVE, "work": _WORK}
