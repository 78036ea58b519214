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


@njit(cache=True)
def _coefficients_and_slopes(x, series, limit):
    """The coefficients b, c, d, e of :func:`_coefficients` and their derivatives with respect to x = theta^2:
    below `limit` the term-by-term derivative of the series, above it the closed forms b' = d - c/2, c' = -e,
    d' = (c/2 - 2 d)/x, e' = (2 b - a)/(4 x^2) - 5 e/(2 x) (from a = sin t/t, ... differentiated in t = sqrt x)."""
    if x.real < limit:
        zero = 0.0 * x
        b, c, d, e = zero, zero, zero, zero
        b1, c1, d1, e1 = zero, zero, zero, zero
        p = zero + 1.0
        p1 = zero                       # d/dx x^j
        for j in range(series.shape[0]):
            b += series[j, 1] * p
            c += series[j, 2] * p
            d += series[j, 3] * p
            e += series[j, 4] * p
            b1 += series[j, 1] * p1
            c1 += series[j, 2] * p1
            d1 += series[j, 3] * p1
            e1 += series[j, 4] * p1
            p1 = (j + 1) * p
            p = p * x
        return b, c, d, e, b1, c1, d1, e1
    a, b, c, d, e = _coefficients(x, series, limit)
    return b, c, d, e, d - 0.5 * c, -e, (0.5 * c - 2.0 * d) / x, (2.0 * b - a) / (4.0 * x * x) - 2.5 * e / x


@njit(cache=True)
def _cross(a0, a1, a2, b0, b1, b2):
    return a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0


@njit(cache=True)
def _cr(a, b):
    """a x b of two 3-tuples."""
    return _cross(a[0], a[1], a[2], b[0], b[1], b[2])


@njit(cache=True)
def _add(a, b, k):
    """a + k b of two 3-tuples."""
    return a[0] + k * b[0], a[1] + k * b[1], a[2] + k * b[2]


@njit(cache=True)
def tangent_slope(xi, r, scale, series, limit, out):
    """out (6) = D J_l(x)[y] y, the derivative of the SE(3) left Jacobian J_l(x) (:func:`_exp_and_tangent`) along
    y, applied to y, at x = scale xi and y = scale S r (S r = (r_0, 0, 0, r_1, r_2, r_3): strain rates r as twist
    components). With J_l = [[V, Q], [0, V]], x = (v, w), y = (u, o) and the coefficients b..e of theta^2 = w.w,
    V = I + b W + c W^2 and Q = V^/2 + c (W V^ + V^ W + W V^ W) + d (W^2 V^ + V^ W^2 - 3 W V^ W)
    + e (W V^ W^2 + W^2 V^ W): every matrix product differentiated by the product rule and applied to o or u as
    cross products (the terms ending in O o vanish); the coefficients change by 2 (w.o) times their slopes."""
    v = (scale * xi[0], scale * xi[1], scale * xi[2])
    w = (scale * xi[3], scale * xi[4], scale * xi[5])
    u = (scale * r[0], 0.0 * r[0], 0.0 * r[0])
    o = (scale * r[1], scale * r[2], scale * r[3])
    b, c, d, e, b1, c1, d1, e1 = _coefficients_and_slopes(w[0] * w[0] + w[1] * w[1] + w[2] * w[2], series, limit)
    s = 2.0 * (w[0] * o[0] + w[1] * o[1] + w[2] * o[2])
    wo = _cr(w, o)
    wwo = _cr(w, wo)
    owo = _cr(o, wo)
    # the lower block: D(V o)[o] = s (b' W o + c' W^2 o) + c O W o
    for i in range(3):
        out[3 + i] = s * (b1 * wo[i] + c1 * wwo[i]) + c * owo[i]
    # the upper block: D(V u)[o] + D(Q o)[(u, o)]
    wu = _cr(w, u)
    ou = _cr(o, u)
    uo = _cr(u, o)
    vo = _cr(v, o)
    vwo = _cr(v, wo)
    uwo = _cr(u, wo)
    wvo = _cr(w, vo)
    wvwo = _cr(w, vwo)
    wuwo = _cr(w, uwo)
    ovwo = _cr(o, vwo)
    wwu = _cr(w, wu)
    own = _add(_cr(o, wu), _cr(w, ou), 1.0)                                 # (O W + W O) u
    a1 = _add(_add(wvo, vwo, 1.0), wvwo, 1.0)                               # (W V^ + V^ W + W V^ W) o
    a2 = _add(_add(_cr(w, wvo), _cr(v, wwo), 1.0), wvwo, -3.0)              # (W^2 V^ + V^ W^2 - 3 W V^ W) o
    vwwo = _cr(v, wwo)
    a3 = _add(_cr(w, vwwo), _cr(w, wvwo), 1.0)                              # (W V^ W^2 + W^2 V^ W) o
    b1v = _add(_add(_add(_add(_cr(o, vo), _cr(w, uo), 1.0), uwo, 1.0), ovwo, 1.0), wuwo, 1.0)
    b2v = _add(_add(_add(_add(_cr(o, wvo), _cr(w, _cr(o, vo)), 1.0), _cr(w, _cr(w, uo)), 1.0), _cr(u, wwo), 1.0),
               _cr(v, owo), 1.0)
    b2v = _add(b2v, _add(ovwo, wuwo, 1.0), -3.0)
    b3v = _add(_add(_cr(o, vwwo), _cr(w, _cr(u, wwo)), 1.0), _cr(w, _cr(v, owo)), 1.0)
    b3v = _add(_add(b3v, _cr(o, wvwo), 1.0), _add(_cr(w, ovwo), _cr(w, wuwo), 1.0), 1.0)
    for i in range(3):
        out[i] = (s * (b1 * wu[i] + c1 * wwu[i]) + b * ou[i] + c * own[i] + 0.5 * uo[i]
                  + s * (c1 * a1[i] + d1 * a2[i] + e1 * a3[i]) + c * b1v[i] + d * b2v[i] + e * b3v[i])


@njit(cache=True)
def _ad_times(V, X, out):
    """out = ad_V X for twists ordered (v, w): (w x X_v + v x X_w, w x X_w)."""
    a0, a1, a2 = _cross(V[3], V[4], V[5], X[0], X[1], X[2])
    c0, c1, c2 = _cross(V[0], V[1], V[2], X[3], X[4], X[5])
    d0, d1, d2 = _cross(V[3], V[4], V[5], X[3], X[4], X[5])
    out[0], out[1], out[2] = a0 + c0, a1 + c1, a2 + c2
    out[3], out[4], out[5] = d0, d1, d2


@njit(cache=True)
def twist_rate_bias(xi, elem_length, Ad_start, Zr, Vst, r_el, ancestors, st_elem, st_s, O, Adinv, eta, series,
                    limit, dZr, dVst, bias):
    """bias[k] (n_st, 6) = d/dtau J_k(eps + tau eps_dot) zeta at tau = 0 (J_dot zeta, the convective part of the
    stations' accelerations), with zeta = (eps_dot, beta), from the frames and twists of one element and station
    pass: xi, Ad_start (as :func:`element_frames`), Zr[e] = Z_e r_e, Vst = :func:`ancestor_sums` of Zr, r_el the
    strain rates per element (n_el, 4), O and Adinv = Ad_{H_k^-1} of the stations, eta their twists J zeta.
    dZr, dVst (n_el, 6) are scratch.

    With V_k = Vst[e] + O_k r_e + beta the base-frame twist of station k (eta = Ad_{H_k^-1} V_k): the frame moves
    by H^-1 dH = delta^, delta = Ad_{H_k^-1} (Vst[e] + O_k r_e) (eta without beta), so d Ad_{H^-1} = -ad_delta Ad_{H^-1};
    a column block Z = L Ad_{H_start} J_l(L xi) S changes by ad_{Vst} Z (its start frame) plus
    L Ad_{H_start} D J_l(L xi)[L S r] S (:func:`tangent_slope`), and likewise O. Hence
    bias = -ad_delta eta + Ad_{H_k^-1} (sum over ancestors of dZ_e r_e + dO_k r_e): one vector pass instead of
    the central difference of the twists, exact."""
    n_el = xi.shape[0]
    dt = bias.dtype
    q = np.empty(6, dtype=dt)
    t6 = np.empty(6, dtype=dt)
    Or = np.empty(6, dtype=dt)
    V = np.empty(6, dtype=dt)
    dV = np.empty(6, dtype=dt)
    delta = np.empty(6, dtype=dt)
    for el in range(n_el):
        tangent_slope(xi[el], r_el[el], elem_length[el], series, limit, q)
        _ad_times(Vst[el], Zr[el], t6)
        for i in range(6):
            acc = t6[i]
            for j in range(6):
                acc += Ad_start[el, i, j] * q[j]
            dZr[el, i] = acc
    ancestor_sums(dZr, ancestors, dVst)
    for k in range(st_elem.shape[0]):
        el = st_elem[k]
        for i in range(6):
            acc = 0.0 * q[0]
            for c in range(4):
                acc += O[k, i, c] * r_el[el, c]
            Or[i] = acc
            V[i] = Vst[el, i] + acc
        tangent_slope(xi[el], r_el[el], st_s[k], series, limit, q)
        _ad_times(Vst[el], Or, t6)
        for i in range(6):
            acc = dVst[el, i] + t6[i]
            for j in range(6):
                acc += Ad_start[el, i, j] * q[j]
            dV[i] = acc
        for i in range(6):
            acc = 0.0 * q[0]
            for j in range(6):
                acc += Adinv[k, i, j] * V[j]
            delta[i] = acc
        _ad_times(delta, eta[k], t6)
        for i in range(6):
            acc = -t6[i]
            for j in range(6):
                acc += Adinv[k, i, j] * dV[j]
            bias[k, i] = acc


@njit(cache=True)
def _twists_pass(eps, rates, base_twist, elem_length, parent, parent_at_end, G, ancestors, st_elem, st_s, series,
                 limit, eta_out, bias_out, with_bias):
    """The stations' twists into eta_out and, if with_bias, their J_dot zeta into bias_out: the one element and
    station pass of :func:`station_twists` and :func:`station_twist_rates` (see there)."""
    n_batch, n_el = eps.shape[0], elem_length.shape[0]
    n_st = st_elem.shape[0]
    dt = eta_out.dtype
    xi = np.zeros((n_el, 6), dtype=dt)
    H_start = np.zeros((n_el, 4, 4), dtype=dt)
    H_end = np.zeros((n_el, 4, 4), dtype=dt)
    Z = np.zeros((n_el, 6, 4), dtype=dt)
    Zr = np.zeros((n_el, 6), dtype=dt)            # Z_e eps_dot_e: the base-frame twist element e's rates give
    r_el = np.zeros((n_el, 4), dtype=dt)
    Vs = np.zeros((n_el, 6), dtype=dt)            # sum over the ancestors of each element
    dZr = np.zeros((n_el, 6), dtype=dt)
    dVs = np.zeros((n_el, 6), dtype=dt)
    E = np.zeros((4, 4), dtype=dt)
    T = np.zeros((6, 6), dtype=dt)
    AdT = np.zeros((6, 6), dtype=dt)
    Ad_start = np.zeros((n_el, 6, 6), dtype=dt)
    Adinv = np.zeros((n_st, 6, 6), dtype=dt)
    Hs = np.zeros((4, 4), dtype=dt)
    O = np.zeros((n_st, 6, 4), dtype=dt)
    V = np.zeros(6, dtype=dt)
    work = np.zeros((9, 3, 3), dtype=dt)
    for bi in range(n_batch):
        element_frames(eps[bi], elem_length, parent, parent_at_end, G, series, limit, xi, H_start, H_end, Ad_start,
                       Z, E, T, AdT, work)
        for el in range(n_el):
            for c in range(4):
                r_el[el, c] = rates[bi, 4 * el + c]
            for i in range(6):
                acc = 0.0 * xi[0, 0]
                for c in range(4):
                    acc += Z[el, i, c] * r_el[el, c]
                Zr[el, i] = acc
        ancestor_sums(Zr, ancestors, Vs)
        for k in range(n_st):
            el, s = st_elem[k], st_s[k]
            station_frame(xi[el], s, H_start[el], Ad_start[el], series, limit, Hs, O[k], E, T, AdT, work)
            for i in range(6):
                acc = Vs[el, i] + base_twist[bi, i]
                for c in range(4):
                    acc += O[k, i, c] * r_el[el, c]
                V[i] = acc
            adjoint(Hs, Adinv[k], True, work[8])
            for i in range(6):
                acc = 0.0 * xi[0, 0]
                for r in range(6):
                    acc += Adinv[k, i, r] * V[r]
                eta_out[bi, k, i] = acc
        if with_bias:
            twist_rate_bias(xi, elem_length, Ad_start, Zr, Vs, r_el, ancestors, st_elem, st_s, O, Adinv,
                            eta_out[bi], series, limit, dZr, dVs, bias_out[bi])


@njit(cache=True)
def station_twists(eps, rates, base_twist, elem_length, parent, parent_at_end, G, ancestors, st_elem, st_s, series,
                   limit, eta_out):
    """Fill eta_out (B, n_st, 6) with the body twists J(eps) (eps_dot, beta) of the stations, without forming J.

    rates (B, 4 n_el) are the strain rates (zero for a strain left out of J), base_twist (B, 6) the base frame's
    body twist (zero in the components that are not free). The same element and station passes as
    station_kinematics (:func:`element_frames`, :func:`station_frame`), summed before the adjoint:
    eta = Ad_{H^-1} (sum over ancestors of Z_e eps_dot_e + O eps_dot_el + beta), a few 6-vectors per station
    instead of the columns of J (for the strain-rate derivative of the Jacobians along eps_dot, which needs
    J(eps +- h eps_dot) only through these products). :func:`station_twist_rates` without J_dot zeta."""
    _twists_pass(eps, rates, base_twist, elem_length, parent, parent_at_end, G, ancestors, st_elem, st_s, series,
                 limit, eta_out, eta_out, False)


@njit(cache=True)
def station_twist_rates(eps, rates, base_twist, elem_length, parent, parent_at_end, G, ancestors, st_elem, st_s,
                        series, limit, eta_out, bias_out):
    """Fill eta_out (B, n_st, 6) with the stations' twists J(eps) zeta (as :func:`station_twists`) and bias_out
    (B, n_st, 6) with J_dot zeta = d/dtau J(eps + tau eps_dot) zeta (:func:`twist_rate_bias`), zeta the strain
    rates `rates` (B, 4 n_el; eps_dot, zero for held strains) and the base twist `base_twist` (B, 6)."""
    _twists_pass(eps, rates, base_twist, elem_length, parent, parent_at_end, G, ancestors, st_elem, st_s, series,
                 limit, eta_out, bias_out, True)
