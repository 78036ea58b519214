"""Scaled small gain: robust stability against block-diagonal repeated-scalar uncertainty (talk slides 54, 58).

The loop u_delta = Delta y_delta with Delta = diag(d_1 I_r1, d_2 I_r2, ...), |d_k| <= 1 (slide 58: d_1 = dV,
d_2 = dV^2, each repeated r_k times by the LFT's SVD factors), closed around the channel u_delta -> y_delta of a
generalised plant, is stable for every such Delta if, for a scaling D = blkdiag(D_1, ..., D_k) > 0 with full
blocks D_k (they commute with Delta), ||D^1/2 T D^-1/2||_inf < 1 (Packard & Doyle, Automatica 29(1), 1993; the
unstructured small gain of slide 54 is the case D = I). With S = D^-1 and X = P^-1 the bounded-real lemma of the
scaled channel reads

    [[A_c X + X A_c' + B_d S B_d', (C_c X)'], [C_c X, -gamma^2 S]] < 0,   A_c X = A X + B_u W,  C_c X = C X + D_u W,

linear in (X, W, S) for a fixed gamma, with the state-feedback gain K = W X^-1 (W = 0 for analysis). The least
gamma is found by bisection; gamma < 1 certifies robust stability (for complex d_k too, so it is conservative for
the real speed parameter). The channel must have no feedthrough from u_delta (the speed LFT has none).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import cvxpy as cp
import numpy as np
import scipy.linalg

from .generalized_plant import GeneralizedPlant
from .lmi import DEFAULT_SOLVER, LmiError, LmiSolverFailure, solve_lmi, sym
from .norm_lmi import _settings, hinf_norm


@dataclass
class ScaledSmallGain:
    """Least scaled gain found: `gamma` (verified, see :func:`scaled_gain`), its gain K (zeros for analysis), the
    scaling D = S^-1, and `lower`, the largest gamma at which the LMIs had no trusted solution."""

    gamma: float
    lower: float
    K: np.ndarray
    D: np.ndarray
    scaled_hinf: float             # ||D^1/2 T D^-1/2||_inf of the closed loop, recomputed without LMIs

    @property
    def certifies(self) -> bool:
        """Whether robust stability is certified (scaled gain below 1)."""
        return self.scaled_hinf < 1.0


def _channel(plant: GeneralizedPlant, channel: str, blocks: Sequence[int]):
    B, C, D, Du = plant.channel(channel)
    blocks = tuple(int(b) for b in blocks)
    if not blocks or min(blocks) < 1:
        raise ValueError(f"blocks must be positive block sizes, got {blocks!r}")
    if B.shape[1] != C.shape[0] or sum(blocks) != B.shape[1]:
        raise ValueError(f"channel {channel!r} is {C.shape[0]}x{B.shape[1]}; the blocks {blocks} need a square "
                         f"channel of size {sum(blocks)}")
    if np.any(D != 0):
        raise ValueError(f"channel {channel!r}: the scaled small gain here needs no feedthrough from u_delta")
    return B, C, Du, blocks


def _feasible(plant, channel, blocks, gamma, synthesize, K, margin, solver, options):
    B, C, Du, blocks = _channel(plant, channel, blocks)
    n, nu = plant.n_states, plant.B_u.shape[1]
    A = plant.A if K is None else plant.A + plant.B_u @ K
    Cc = C if K is None else C + Du @ K
    X = cp.Variable((n, n), symmetric=True)
    S_blocks = [cp.Variable((b, b), symmetric=True) for b in blocks]
    S = cp.bmat([[S_blocks[i] if i == j else np.zeros((blocks[i], blocks[j])) for j in range(len(blocks))]
                 for i in range(len(blocks))])
    W = cp.Variable((nu, n)) if synthesize else np.zeros((nu, n))
    AX, CX = A @ X + plant.B_u @ W, Cc @ X + Du @ W
    r = sum(blocks)
    cons = [X >> margin * np.eye(n)] + [Sk >> margin * np.eye(Sk.shape[0]) for Sk in S_blocks]
    cons.append(sym(cp.bmat([[AX + AX.T + B @ S @ B.T, CX.T], [CX, -gamma**2 * S]])) << -margin * np.eye(n + r))
    problem = cp.Problem(cp.Minimize(0), cons)
    try:
        solve_lmi(problem, solver, **options)
    except LmiError as exc:
        return None, str(exc)
    if synthesize:
        Kc = np.linalg.solve(0.5 * (X.value + X.value.T), W.value.T).T          # K = W X^-1
    else:
        Kc = np.zeros((nu, n)) if K is None else np.asarray(K, dtype=float)
    Sv = 0.5 * (S.value + S.value.T)
    return (Kc, np.linalg.inv(Sv)), "solved"


def min_scaled_gain(plant: GeneralizedPlant, channel: str, blocks: Sequence[int], *, synthesize: bool = True,
                    K=None, upper: float = 1e4, rtol: float = 1e-3, margin: float = 1e-8,
                    solver: str = DEFAULT_SOLVER, **solver_options) -> ScaledSmallGain:
    """Least gamma with ||D^1/2 T D^-1/2||_inf < gamma over block scalings D (and state-feedback gains if
    `synthesize`), by bisection on the LMI of the module docstring; each accepted point is verified by recomputing
    the scaled closed loop's H-infinity norm without LMIs (it must not exceed gamma by more than `rtol`)."""
    if not (math.isfinite(upper) and upper > 0 and 0 < rtol < 1):
        raise ValueError(f"need upper > 0 and 0 < rtol < 1, got upper={upper!r}, rtol={rtol!r}")
    if synthesize and K is not None:
        raise ValueError("give K only for analysis (synthesize=False)")
    options = _settings(solver, solver_options)
    B, C, Du, blocks = _channel(plant, channel, blocks)
    if K is not None:
        Kc = np.atleast_2d(np.asarray(K, dtype=float))
        if Kc.shape != (plant.B_u.shape[1], plant.n_states):
            raise ValueError(f"K is {Kc.shape[0]}x{Kc.shape[1]}, expected {plant.B_u.shape[1]}x{plant.n_states}")
        K = Kc
    found = {}

    def accepted(gamma):
        sol, why = _feasible(plant, channel, blocks, gamma, synthesize, K, margin, solver, options)
        if sol is None:
            return False, why
        Kc, D = sol
        A = plant.A + plant.B_u @ Kc
        if np.max(np.linalg.eigvals(A).real) >= 0:
            return False, "the gain does not stabilise the nominal loop"
        half, inv_half = scipy.linalg.sqrtm(D).real, scipy.linalg.sqrtm(np.linalg.inv(D)).real
        value = hinf_norm((A, B @ inv_half, half @ (C + Du @ Kc), np.zeros((C.shape[0], B.shape[1]))))
        if value > gamma * (1 + rtol):
            return False, f"scaled norm {value:.6g} exceeds gamma {gamma:.6g}: not trusted"
        found[gamma] = (Kc, D, value)
        return True, "verified"

    ok, why = accepted(upper)
    if not ok:
        raise LmiSolverFailure(f"scaled small gain: no verified solution at gamma = {upper:g} ({why})")
    g_hi, g_lo = upper, upper * 1e-6
    if accepted(g_lo)[0]:
        g_hi, g_lo = g_lo, 0.0
    while g_lo > 0 and g_hi / g_lo - 1 > rtol:          # bisection in log(gamma): relative accuracy rtol
        mid = math.sqrt(g_hi * g_lo)
        g_hi, g_lo = (mid, g_lo) if accepted(mid)[0] else (g_hi, mid)
    Kc, D, value = found[g_hi]
    return ScaledSmallGain(g_hi, g_lo, Kc, D, value)
