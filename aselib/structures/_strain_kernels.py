"""Compiled kinematics of the strain-based beam (numba): frames and body-twist Jacobians at the stations.

The same closed forms as the vectorised numpy reference in aselib.structures.strain_beam (`se3_exp`, `se3_left_jacobian`,
`adjoint`, `adjoint_inverse`; thesis sec. 2.1.2-2.1.3, eq. 2.4-2.5): every element's frame is
H_end = H_start exp(L xi^), every station's H = H_start exp(s xi^), and the station's body-twist Jacobian is
J = Ad_{H^-1} [Z_ancestors | Ad_{H_start} J_l(s xi) S s] with Z_e = Ad_{H_start,e} J_l(L xi_e) S L. Written as
scalar loops over elements and stations: on notebook 09's BWB (11 elements, 57 stations) the numpy reference
spends about 0.4 ms per call in the overhead of some hundred small array operations; the loops take a few
microseconds (benchmarks/09_strain_beam.py measures both).

Real strain vectors and complex ones (complex-step derivatives) compile to separate specialisations; both are
cached on disk (numba's cache=True) so a new process pays the compilation once per source version.
tests/structures/test_strain_beam.py checks the kernel against the numpy reference (real, complex, batches, station
subsets, branched members).
"""
from __future__ import annotations

import numpy as np
from numba import njit

# the strain components (eps_x, k_x, k_y, k_z) are twist components (v_x, w_x, w_y, w_z): rows 0, 3, 4, 5
_STRAIN_ROWS = np.array([0, 3, 4, 5])


@njit(cache=True)
def _coefficients(x, series, limit):
    """a = sin t/t, b = (1-cos t)/t^2, c = (t-sin t)/t^3, d = (t^2/2+cos t-1)/t^4,
    e = (2t-3 sin t+t cos t)/(2t^5) of theta^2 = x; the series (columns a, b, c, d, e) below `limit`."""
    if x.real < limit:
        zero = 0.0 * x
        a, b, c, d, e = zero, zero, zero, zero, zero
        p = zero + 1.0
        for j in range(series.shape[0]):
            a += series[j, 0] * p
            b += series[j, 1] * p
            c += series[j, 2] * p
            d += series[j, 3] * p
            e += series[j, 4] * p
            p = p * x
        return a, b, c, d, e
    t = np.sqrt(x)
    s, co = np.sin(t), np.cos(t)
    return s / t, (1.0 - co) / x, (t - s) / (x * t), (0.5 * x + co - 1.0) / (x * x), \
        (2.0 * t - 3.0 * s + t * co) / (2.0 * x * x * t)


@njit(cache=True)
def _hat(v0, v1, v2, out):
    out[0, 0], out[0, 1], out[0, 2] = 0.0, -v2, v1
    out[1, 0], out[1, 1], out[1, 2] = v2, 0.0, -v0
    out[2, 0], out[2, 1], out[2, 2] = -v1, v0, 0.0


@njit(cache=True)
def _mm(A, B, out):
    """out = A @ B for small square-compatible matrices (no BLAS call for 3x3 and 6x6)."""
    n, m, k = A.shape[0], B.shape[1], A.shape[1]
    for i in range(n):
        for j in range(m):
            acc = 0.0 * A[0, 0]
            for r in range(k):
                acc += A[i, r] * B[r, j]
            out[i, j] = acc


@njit(cache=True)
def _exp_and_tangent(xi, scale, series, limit, H, T, work):
    """H = exp(scale xi^) (4x4) and T = J_l(scale xi) (6x6), the left Jacobian of SE(3) (Barfoot 2017,
    sec. 7.1.5): J_l = [[V, Q], [0, V]], V = I + b W + c W^2,
    Q = V^/2 + c (W V^ + V^ W + W V^ W) + d (W^2 V^ + V^ W^2 - 3 W V^ W) + e (W V^ W^2 + W^2 V^ W)."""
    v0, v1, v2 = scale * xi[0], scale * xi[1], scale * xi[2]
    w0, w1, w2 = scale * xi[3], scale * xi[4], scale * xi[5]
    a, b, c, d, e = _coefficients(w0 * w0 + w1 * w1 + w2 * w2, series, limit)
    W, W2, Vh, WV, VW, WVW, X, Y = work[0], work[1], work[2], work[3], work[4], work[5], work[6], work[7]
    _hat(w0, w1, w2, W)
    _mm(W, W, W2)
    for i in range(3):
        for j in range(3):
            eye = 1.0 if i == j else 0.0
            H[i, j] = eye + a * W[i, j] + b * W2[i, j]
            T[i, j] = eye + b * W[i, j] + c * W2[i, j]
            T[i + 3, j + 3] = T[i, j]
            T[i + 3, j] = 0.0
        H[i, 3] = T[i, 0] * v0 + T[i, 1] * v1 + T[i, 2] * v2
        H[3, i] = 0.0
    H[3, 3] = 1.0
    _hat(v0, v1, v2, Vh)
    _mm(W, Vh, WV)
    _mm(Vh, W, VW)
    _mm(WV, W, WVW)
    _mm(W2, Vh, X)                  # W^2 V^
    _mm(VW, W, Y)                   # V^ W^2
    for i in range(3):
        for j in range(3):
            T[i, j + 3] = 0.5 * Vh[i, j] + c * (WV[i, j] + VW[i, j] + WVW[i, j]) \
                + d * (X[i, j] + Y[i, j] - 3.0 * WVW[i, j])
    _mm(WVW, W, X)                  # W V^ W^2
    _mm(W2, VW, Y)                  # W^2 V^ W
    for i in range(3):
        for j in range(3):
            T[i, j + 3] += e * (X[i, j] + Y[i, j])


@njit(cache=True)
def adjoint(H, out, inverse, P):
    """Ad_H = [[R, p^ R], [0, R]] or Ad_{H^-1} = [[R^T, -R^T p^], [0, R^T]] (twists ordered (v, w)); P is a
    3x3 scratch for p^."""
    _hat(H[0, 3], H[1, 3], H[2, 3], P)
    for i in range(3):
        for j in range(3):
            r = H[j, i] if inverse else H[i, j]
            out[i, j] = r
            out[i + 3, j + 3] = r
            out[i + 3, j] = 0.0
            if inverse:
                out[i, j + 3] = -(H[0, i] * P[0, j] + H[1, i] * P[1, j] + H[2, i] * P[2, j])
            else:
                out[i, j + 3] = P[i, 0] * H[0, j] + P[i, 1] * H[1, j] + P[i, 2] * H[2, j]


@njit(cache=True)
def element_frames(eps, elem_length, parent, parent_at_end, G, series, limit, xi, H_start, H_end, Ad_start, Z,
                   E, T, AdT, work):
    """The element pass for one strain vector eps (4 n_el): each element's twist xi (n_el, 6), start and end frames
    H_start, H_end (n_el, 4, 4) along the member tree (parents come first), Ad_start = Ad_{H_start} (n_el, 6, 6)
    and Z (n_el, 6, 4) = L Ad_start J_l(L xi) S, the base-frame twist per unit strain rate of the element's end.
    E, T, AdT (4x4, 6x6, 6x6) and work (9, 3, 3) are scratch."""
    n_el = elem_length.shape[0]
    for el in range(n_el):
        xi[el, 0] = 1.0 + eps[4 * el]
        xi[el, 1] = 0.0
        xi[el, 2] = 0.0
        for c in range(1, 4):
            xi[el, 2 + c] = eps[4 * el + c]
    for el in range(n_el):
        p = parent[el]
        if p < 0:
            H_start[el] = G[el]
        elif parent_at_end[el]:
            _mm(H_end[p], G[el], H_start[el])
        else:
            _mm(H_start[p], G[el], H_start[el])
        _exp_and_tangent(xi[el], elem_length[el], series, limit, E, T, work)
        _mm(H_start[el], E, H_end[el])
        adjoint(H_start[el], Ad_start[el], False, work[8])
        _strain_columns(Ad_start[el], T, elem_length[el], Z[el])


@njit(cache=True)
def station_frame(xi, s, H_start, Ad_start, series, limit, Hs, O, E, T, AdT, work):
    """The station pass at arc length s of an element (twist xi, start frame H_start, Ad_start = Ad_{H_start}):
    its frame Hs = H_start exp(s xi^) (4x4) and O (6x4) = s Ad_start J_l(s xi) S, the base-frame twist per unit
    strain rate of its own element. E, T, AdT and work are scratch as for :func:`element_frames`."""
    _exp_and_tangent(xi, s, series, limit, E, T, work)
    _mm(H_start, E, Hs)
    _strain_columns(Ad_start, T, s, O)


@njit(cache=True)
def _strain_columns(Ad, T, scale, out):
    """out (6x4) = scale (Ad T)[:, (0, 3, 4, 5)] for Ad = [[R, P], [0, R]] (an adjoint) and T = [[V, Q], [0, V]] (a
    left Jacobian): the products of the blocks that are not zero, (R V_0; 0) and (R Q + P V; R V), each sum in the
    order of the full product, so that the columns are those of the full product to the bit."""
    for i in range(3):
        acc = 0.0 * T[0, 0]
        for r in range(3):
            acc += Ad[i, r] * T[r, 0]
        out[i, 0] = scale * acc
        out[i + 3, 0] = 0.0 * acc
        for j in range(3):
            top = 0.0 * T[0, 0]
            bottom = 0.0 * T[0, 0]
            for r in range(3):          # the terms in the order of the full product (the same round-off)
                top += Ad[i, r] * T[r, 3 + j]
            for r in range(3):
                top += Ad[i, 3 + r] * T[3 + r, 3 + j]
                bottom += Ad[3 + i, 3 + r] * T[3 + r, 3 + j]
            out[i, 1 + j] = scale * top
            out[i + 3, 1 + j] = scale * bottom


@njit(cache=True)
def station_kinematics(eps, elem_length, parent, parent_at_end, G, ancestors, st_elem, st_s, series, limit,
                       columns, base_components, H_out, J_out):
    """Fill H_out (B, n_st, 4, 4) and J_out (B, n_st, 6, n_cols; zeroed by the caller) for strains eps (B, 4 n_el).

    parent[e] = parent element (-1: the base frame), parent_at_end[e]: attached at the parent's end (else its
    start), G[e] the constant offset frame (same dtype as H_out), ancestors[e, e2]: strains of e2 move e's start
    frame. columns[i] is the column of J_out that strain i goes to (-1: left out); the last
    len(base_components) columns are the station's body twist per unit base-frame twist component,
    the columns base_components of Ad_{H^-1}."""
    n_batch, n_el = eps.shape[0], elem_length.shape[0]
    n_st = st_elem.shape[0]
    dt = H_out.dtype
    xi = np.zeros((n_el, 6), dtype=dt)
    H_start = np.zeros((n_el, 4, 4), dtype=dt)
    H_end = np.zeros((n_el, 4, 4), dtype=dt)
    Z = np.zeros((n_el, 6, 4), dtype=dt)
    E = np.zeros((4, 4), dtype=dt)
    T = np.zeros((6, 6), dtype=dt)
    Ad_start = np.zeros((n_el, 6, 6), dtype=dt)     # Ad of each element's start frame
    Ad = np.zeros((6, 6), dtype=dt)
    AdT = np.zeros((6, 6), dtype=dt)
    own = np.zeros((6, 4), dtype=dt)
    Hs = np.zeros((4, 4), dtype=dt)
    work = np.zeros((9, 3, 3), dtype=dt)         # 0-7: _exp_and_tangent, 8: adjoint
    for bi in range(n_batch):
        element_frames(eps[bi], elem_length, parent, parent_at_end, G, series, limit, xi, H_start, H_end, Ad_start,
                       Z, E, T, AdT, work)
        for k in range(n_st):
            el, s = st_elem[k], st_s[k]
            station_frame(xi[el], s, H_start[el], Ad_start[el], series, limit, Hs, own, E, T, AdT, work)
            H_out[bi, k] = Hs
            adjoint(Hs, Ad, True, work[8])
            first_base = J_out.shape[3] - base_components.shape[0]
            for r in range(base_components.shape[0]):
                for i in range(6):
                    J_out[bi, k, i, first_base + r] = Ad[i, base_components[r]]
            for e2 in range(n_el):
                if e2 == el:
                    cols = own
                elif ancestors[el, e2]:
                    cols = Z[e2]
                else:
                    continue
                for c in range(4):
                    col = columns[4 * e2 + c]
                    if col < 0:
                        continue
                    for i in range(6):
                        acc = 0.0 * Hs[0, 0]
                        for r in range(6):
                            acc += Ad[i, r] * cols[r, c]
                        J_out[bi, k, i, col] = acc


@njit(cache=True)
def station_twists(eps, rates, base_twist, elem_length, parent, parent_at_end, G, ancestors, st_elem, st_s, series,
                   limit, eta_out):
    """Fill eta_out (B, n_st, 6) with the body twists J(eps) (eps_dot, beta) of the stations, without forming J.

    rates (B, 4 n_el) are the strain rates (zero for a strain left out of J), base_twist (B, 6) the base frame's
    body twist (zero in the components that are not free). The same element and station passes as
    station_kinematics (:func:`element_frames`, :func:`station_frame`), summed before the adjoint:
    eta = Ad_{H^-1} (sum over ancestors of Z_e eps_dot_e + O eps_dot_el + beta), a few 6-vectors per station
    instead of the columns of J (for the strain-rate derivative of the Jacobians along eps_dot, which needs
    J(eps +- h eps_dot) only through these products)."""
    n_batch, n_el = eps.shape[0], elem_length.shape[0]
    n_st = st_elem.shape[0]
    dt = eta_out.dtype
    xi = np.zeros((n_el, 6), dtype=dt)
    H_start = np.zeros((n_el, 4, 4), dtype=dt)
    H_end = np.zeros((n_el, 4, 4), dtype=dt)
    Z = np.zeros((n_el, 6, 4), dtype=dt)
    Zr = np.zeros((n_el, 6), dtype=dt)            # Z_e eps_dot_e: the base-frame twist element e's rates give
    Vs = np.zeros((n_el, 6), dtype=dt)            # sum over the ancestors of each element
    E = np.zeros((4, 4), dtype=dt)
    T = np.zeros((6, 6), dtype=dt)
    AdT = np.zeros((6, 6), dtype=dt)
    Ad_start = np.zeros((n_el, 6, 6), dtype=dt)
    Ad = np.zeros((6, 6), dtype=dt)
    Hs = np.zeros((4, 4), dtype=dt)
    O = np.zeros((6, 4), dtype=dt)
    V = np.zeros(6, dtype=dt)
    work = np.zeros((9, 3, 3), dtype=dt)
    for bi in range(n_batch):
        element_frames(eps[bi], elem_length, parent, parent_at_end, G, series, limit, xi, H_start, H_end, Ad_start,
                       Z, E, T, AdT, work)
        for el in range(n_el):
            for i in range(6):
                acc = 0.0 * xi[0, 0]
                for c in range(4):
                    acc += Z[el, i, c] * rates[bi, 4 * el + c]
                Zr[el, i] = acc
        ancestor_sums(Zr, ancestors, Vs)
        for k in range(n_st):
            el, s = st_elem[k], st_s[k]
            station_frame(xi[el], s, H_start[el], Ad_start[el], series, limit, Hs, O, E, T, AdT, work)
            for i in range(6):
                acc = Vs[el, i] + base_twist[bi, i]
                for c in range(4):
                    acc += O[i, c] * rates[bi, 4 * el + c]
                V[i] = acc
            adjoint(Hs, Ad, True, work[8])
            for i in range(6):
                acc = 0.0 * xi[0, 0]
                for r in range(6):
                    acc += Ad[i, r] * V[r]
                eta_out[bi, k, i] = acc


@njit(cache=True)
def ancestor_sums(per_element, ancestors, out):
    """out[e] = sum of per_element[e2] over the (strict) ancestors e2 of e: the base-frame twist at the start of
    every element from the elements above it (per_element (n_el, 6), ancestors[e, e2] as station_kinematics)."""
    n_el = per_element.shape[0]
    for el in range(n_el):
        for i in range(out.shape[1]):
            acc = 0.0 * per_element[0, 0]
            for e2 in range(n_el):
                if ancestors[el, e2]:
                    acc += per_element[e2, i]
            out[el, i] = acc
