"""Compiled residual of the free-flying flexible aircraft (numba): the whole of FlexibleAircraftBase.evaluate.

One kernel evaluates, for a batch of states, everything the numpy reference
(aselib.aircraft.bwb.flight.FlexibleAircraftBase.evaluate) does around the kinematics: the strain-rate derivative of
the Jacobians J_dot zeta (by default exactly, aselib.structures._strain_kernels.twist_rate_bias, from the frames and
base-frame sums of the one element and station pass; or, as the reference, by the central difference along eps_dot
with its step, taken of the station twists J(eps +- h eps_dot) zeta, aselib.structures._strain_kernels.station_twists,
rather than of J), the mass matrix and the
convective, gravity, elastic, damping and thrust terms (thesis eq. 2.6-2.7), the strip loads with Peters inflow
(eq. 2.11-2.14, as aselib.aero.strip.StripAerodynamics.strip_wrench and inflow_forcing, with the pitch axis
w_x + t w_y of aselib.aircraft.bwb.peers.FlowNormalStrips), the apparent mass, the solve for the accelerations and
the inflow rates. The attitude rates (model-specific, a few flops) are left to the caller.

The Jacobians are never formed. The station twist Jacobian is J_k = Ad_{H_k^-1} Jb_k, with Jb_k in the base frame
B: the columns Z_e (aselib.structures._strain_kernels.element_frames) of every ancestor element e, O_k
(station_frame) of its own element, unit columns for the free twist components of B. So
sum_k J_k^T M_k J_k = sum_k Jb_k^T Mb_k Jb_k with the inertia in B, Mb_k = Ad_{H_k^-1}^T M_k Ad_{H_k^-1}, and it is
assembled down the member tree: with C_e the sum of Mb_k over the stations of the elements below e (composite
inertia) and D_e the sum of Mb_k O_k over e's own stations, the block of elements a above e is Z_a^T (C_e Z_e + D_e),
the diagonal block Z_e^T C_e Z_e + sum_k O_k^T Mb_k O_k, the rows of B are those of C_e Z_e + D_e and of the sum of
all Mb_k; the generalised forces likewise from the station wrenches in B. Per station that is a 6x6 congruence
and a few 6x4 products instead of the Gram product of up to 36 columns. The station twists J v of a vector of
generalised rates (the twists eta = J zeta, the accelerations J z_dot at the strips) are one pass over the same
base-frame sums (:func:`_stations_from_rates`).

Written as scalar loops. Real and complex (complex-step Jacobians) states compile to separate specialisations,
cached on disk by numba (cache=True). numba's cache is keyed by this file only: after a change of
_strain_kernels.py the cached machine code here is stale, which is why the set-up step
(aselib.aircraft.bwb.compiled.compile_kernels) drops this module's cache before compiling.
tests/aircraft/bwb/test_compiled.py checks the kernel against the numpy reference to round-off.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from aselib.structures._strain_kernels import (adjoint, ancestor_sums, element_frames, station_frame, station_twists,
                                               twist_rate_bias)


@njit(cache=True)
def _element_rates(Z, zeta, columns, n_el, out_el, out_local):
    """out_el[e] = Z_e r_e (6) and out_local[e] = r_e (4): r_e the rates of element e's strains from zeta
    (columns[4 e + c] its column, -1: held, rate zero)."""
    zero = 0.0 * Z[0, 0, 0]
    for el in range(n_el):
        for c in range(4):
            col = columns[4 * el + c]
            out_local[el, c] = zeta[col] if col >= 0 else zero
        for i in range(6):
            acc = zero
            for c in range(4):
                acc += Z[el, i, c] * out_local[el, c]
            out_el[el, i] = acc


@njit(cache=True)
def _station_twist(Adinv, Vst, O, r, base_vec, out):
    """out = Ad_{H^-1} (Vst + O r + base_vec): a station's twist (or acceleration) from the base-frame sums."""
    V = np.empty(6, dtype=out.dtype)
    for i in range(6):
        acc = Vst[i] + base_vec[i]
        for c in range(4):
            acc += O[i, c] * r[c]
        V[i] = acc
    for i in range(6):
        acc = 0.0 * V[0]
        for j in range(6):
            acc += Adinv[i, j] * V[j]
        out[i] = acc


@njit(cache=True)
def _stations_from_rates(Z, Adinv, O, v, columns, ancestors, base, nf, st_elem, positions, Zr, r_el, Vst, bvec,
                         out):
    """out[i] = J_k v at the stations k = positions[i]: v = (strain rates of the free strains, base-frame twist
    components) in generalised coordinates (nf strain columns, then the free components `base` of B's twist).
    Leaves the pass's base-frame sums behind: Zr[e] = Z_e r_e, r_el[e] = r_e (the element's rates) and
    Vst = their ancestor sums, bvec the base twist (6)."""
    _element_rates(Z, v, columns, Z.shape[0], Zr, r_el)
    ancestor_sums(Zr, ancestors, Vst)
    for i in range(6):
        bvec[i] = 0.0 * v[0]
    for j in range(base.shape[0]):
        bvec[base[j]] = v[nf + j]
    for i in range(positions.shape[0]):
        p = positions[i]
        el = st_elem[p]
        _station_twist(Adinv[p], Vst[el], O[p], r_el[el], bvec, out[i])


@njit(cache=True)
def _inertia_to_base(Adinv, Mk, O, el, Sel, Del, OOel, MA, Mh, MO):
    """Add a station's inertia Mk (station frame) to its element's sums in B: Sel += Mb, Del += Mb O,
    OOel += O^T Mb O, with Mb = Ad^-T Mk Ad^-1 (Ad^-1 = Adinv). MA, Mh (6x6), MO (6x4) are scratch."""
    zero = 0.0 * Adinv[0, 0]
    for a in range(6):
        for j in range(6):
            acc = zero
            for r in range(6):
                acc += Mk[a, r] * Adinv[r, j]
            MA[a, j] = acc
    for i in range(6):
        for j in range(i, 6):
            acc = zero
            for a in range(6):
                acc += Adinv[a, i] * MA[a, j]
            Mh[i, j] = acc
            Mh[j, i] = acc
    for i in range(6):
        for j in range(6):
            Sel[el, i, j] += Mh[i, j]
        for c in range(4):
            acc = zero
            for j in range(6):
                acc += Mh[i, j] * O[j, c]
            MO[i, c] = acc
            Del[el, i, c] += acc
    for c in range(4):
        for c2 in range(4):
            acc = zero
            for i in range(6):
                acc += O[i, c] * MO[i, c2]
            OOel[el, c, c2] += acc


@njit(cache=True)
def _wrench_to_base(Adinv, wr, O, el, Wel, Wown, wh):
    """Add a station's wrench wr (station frame) to its element's sums in B: Wel += Ad^-T wr,
    Wown += O^T Ad^-T wr. wh (6) is scratch."""
    zero = 0.0 * Adinv[0, 0]
    for i in range(6):
        acc = zero
        for a in range(6):
            acc += Adinv[a, i] * wr[a]
        wh[i] = acc
        Wel[el, i] += acc
    for c in range(4):
        acc = zero
        for i in range(6):
            acc += O[i, c] * wh[i]
        Wown[el, c] += acc


@njit(cache=True)
def _mass_matrix(Adinv, O, Z, st_elem, mass_pos, Mb, strip_pos, Ma, ancestors, columns, base, n_rb, Sel, Cel, Del,
                 OOel, P, MA, Mh, MO, M):
    """The mass matrix M (nz x nz) of the stations' inertias Mb (mass stations) and Ma (apparent mass of the
    strips), assembled down the member tree (module docstring); Sel, Cel, Del, OOel, P, MA, Mh, MO are scratch."""
    n_el = Z.shape[0]
    nz = M.shape[0]
    col_base = nz - n_rb
    zero = 0.0 * Adinv[0, 0, 0]
    Sel[:] = 0.0
    Del[:] = 0.0
    OOel[:] = 0.0
    for m in range(mass_pos.shape[0]):
        p = mass_pos[m]
        _inertia_to_base(Adinv[p], Mb[m], O[p], st_elem[p], Sel, Del, OOel, MA, Mh, MO)
    for js in range(strip_pos.shape[0]):
        p = strip_pos[js]
        _inertia_to_base(Adinv[p], Ma[js], O[p], st_elem[p], Sel, Del, OOel, MA, Mh, MO)
    # composite inertias of the elements below each element
    for el in range(n_el):
        for i in range(6):
            for j in range(6):
                acc = zero
                for e2 in range(n_el):
                    if ancestors[e2, el]:
                        acc += Sel[e2, i, j]
                Cel[el, i, j] = acc
    M[:] = 0.0
    for i in range(n_rb):
        for j in range(n_rb):
            acc = zero
            for el in range(n_el):
                acc += Sel[el, base[i], base[j]]
            M[col_base + i, col_base + j] = acc
    for e in range(n_el):
        # P = C_e Z_e + D_e: the base-frame momentum per unit rate of e's strains, of e and all below it
        for i in range(6):
            for c in range(4):
                acc = Del[e, i, c]
                for j in range(6):
                    acc += Cel[e, i, j] * Z[e, j, c]
                P[i, c] = acc
        for c in range(4):
            ce = columns[4 * e + c]
            if ce < 0:
                continue
            # the rows of B
            for r in range(n_rb):
                M[col_base + r, ce] = P[base[r], c]
                M[ce, col_base + r] = P[base[r], c]
            # the diagonal block Z^T C Z + sum O^T Mb O
            for c2 in range(4):
                ce2 = columns[4 * e + c2]
                if ce2 < 0:
                    continue
                acc = OOel[e, c, c2]
                for i in range(6):
                    acc += Z[e, i, c] * (P[i, c2] - Del[e, i, c2])
                M[ce, ce2] = acc
            # blocks with the elements a above e: Z_a^T P
            for a_el in range(n_el):
                if not ancestors[e, a_el]:
                    continue
                for ca in range(4):
                    cola = columns[4 * a_el + ca]
                    if cola < 0:
                        continue
                    acc = zero
                    for i in range(6):
                        acc += Z[a_el, i, ca] * P[i, c]
                    M[cola, ce] = acc
                    M[ce, cola] = acc


@njit(cache=True)
def flight_residual(x, u, wg, wgd, up, free, eps0, n_rb, elem_length, parent, parent_at_end, G, ancestors,
                    st_elem, st_s, series, limit, columns, base, mass_pos, Mb, strip_pos, Ma,
                    K, C, thrust_row, thrust_input, g, strip_control, b, d, width, cla, cm0, cd0, cl_d, cm_d, cd_d,
                    pitch_slope, rho, inflow_b, inflow_c, inflow_A_inv, lam_start, fd_step, analytic_jdot, xdot,
                    Q_out):
    """Fill xdot (B, nx; all but the attitude-state entries) and Q_out (B, nf + n_rb) for states x (B, nx).

    up[bi] is the inertial vertical seen in B (third row of B's rotation); strip_control[j] is the column of u that
    deflects strip j (-1: none); thrust_input the column of u of the thrust share, added to Q row thrust_row.
    pitch_slope[j] is t of a strip pitching about w_x + t w_y (aselib.aircraft.bwb.peers.FlowNormalStrips; zero for
    the beam-normal strips of aselib.aero.strip): its pitch rate, moment axis (m_x, t m_x, 0) and inflow forcing.
    Stations: the kinematics are computed at st_elem/st_s (the mass stations then the strips, as indexed by
    mass_pos and strip_pos); columns[i] is the generalised coordinate of strain i (-1: held), base the free twist
    components of B (the last n_rb coordinates). The strain-rate term J_dot zeta: analytic_jdot True, exact
    (aselib.structures._strain_kernels.twist_rate_bias); False, the reference's central difference with step
    fd_step (the numpy residual's, to round-off)."""
    n_batch = x.shape[0]
    nf = free.shape[0]
    nz = nf + n_rb
    n_strain = eps0.shape[0]
    n_el = elem_length.shape[0]
    n_st = st_elem.shape[0]
    ns, N = strip_pos.shape[0], inflow_b.shape[0]
    dt = xdot.dtype
    zero = 0.0 * x[0, 0]
    eps = np.zeros(n_strain, dtype=dt)
    E3 = np.zeros((2, n_strain), dtype=dt)
    R2 = np.zeros((2, n_strain), dtype=dt)
    B2 = np.zeros((2, 6), dtype=dt)
    T2 = np.empty((2, n_st, 6), dtype=dt)
    xi = np.zeros((n_el, 6), dtype=dt)
    H_start = np.zeros((n_el, 4, 4), dtype=dt)
    H_end = np.zeros((n_el, 4, 4), dtype=dt)
    Ad_start = np.zeros((n_el, 6, 6), dtype=dt)
    Z = np.zeros((n_el, 6, 4), dtype=dt)
    Ework = np.zeros((4, 4), dtype=dt)
    Twork = np.zeros((6, 6), dtype=dt)
    AdT = np.zeros((6, 6), dtype=dt)
    work = np.zeros((9, 3, 3), dtype=dt)
    Hs = np.zeros((n_st, 4, 4), dtype=dt)
    O = np.zeros((n_st, 6, 4), dtype=dt)
    Adinv = np.zeros((n_st, 6, 6), dtype=dt)
    Zr = np.zeros((n_el, 6), dtype=dt)
    r_el = np.zeros((n_el, 4), dtype=dt)
    Vst = np.zeros((n_el, 6), dtype=dt)
    dZr = np.zeros((n_el, 6), dtype=dt)
    dVst = np.zeros((n_el, 6), dtype=dt)
    all_st = np.arange(n_st)
    Sel = np.zeros((n_el, 6, 6), dtype=dt)
    Cel = np.zeros((n_el, 6, 6), dtype=dt)
    Del = np.zeros((n_el, 6, 4), dtype=dt)
    OOel = np.zeros((n_el, 4, 4), dtype=dt)
    Wel = np.zeros((n_el, 6), dtype=dt)
    Wbelow = np.zeros((n_el, 6), dtype=dt)
    Wown = np.zeros((n_el, 4), dtype=dt)
    P = np.zeros((6, 4), dtype=dt)
    MA = np.zeros((6, 6), dtype=dt)
    Mh = np.zeros((6, 6), dtype=dt)
    MO = np.zeros((6, 4), dtype=dt)
    wh = np.zeros(6, dtype=dt)
    zeta = np.empty(nz, dtype=dt)
    bvec = np.zeros(6, dtype=dt)
    eta = np.empty((n_st, 6), dtype=dt)
    bias = np.zeros((n_st, 6), dtype=dt)
    M = np.empty((nz, nz), dtype=dt)
    Q = np.empty(nz, dtype=dt)
    mb = np.empty(6, dtype=dt)
    wr = np.empty(6, dtype=dt)
    ext = np.empty((ns, 6), dtype=dt)
    urel = np.empty((ns, 3), dtype=dt)
    acc_strip = np.empty((ns, 6), dtype=dt)
    rl = np.empty(N, dtype=dt)
    col_base = nz - n_rb
    for bi in range(n_batch):
        # strains, strain rates, zeta = (eps_dot[free], beta); a batch member with the strains (and the rates) of
        # the one before it (most columns of a complex-step Jacobian) reuses its frames and mass matrix (and its
        # strain-rate term): they depend on nothing else
        same_eps = bi > 0
        same_zeta = bi > 0
        any_rate = False
        size = 0.0
        for j in range(nf):
            if x[bi, j] != x[bi - 1, j] if bi > 0 else False:
                same_eps = False
            if (x[bi, nf + j] != x[bi - 1, nf + j]) if bi > 0 else False:
                same_zeta = False
            r = x[bi, nf + j]
            zeta[j] = r
            if r != 0:
                any_rate = True
            a = abs(r.real)
            if a > size:
                size = a
        for j in range(n_rb):
            if (x[bi, 2 * nf + j] != x[bi - 1, 2 * nf + j]) if bi > 0 else False:
                same_zeta = False
            zeta[nf + j] = x[bi, 2 * nf + j]
        same_zeta = same_zeta and same_eps
        if not same_eps:
            for i in range(n_strain):
                eps[i] = eps0[i]
            for j in range(nf):
                eps[free[j]] = x[bi, j]
            # element and station frames
            element_frames(eps, elem_length, parent, parent_at_end, G, series, limit, xi, H_start, H_end, Ad_start,
                           Z, Ework, Twork, AdT, work)
            for p in range(n_st):
                el = st_elem[p]
                station_frame(xi[el], st_s[p], H_start[el], Ad_start[el], series, limit, Hs[p], O[p], Ework, Twork,
                              AdT, work)
                adjoint(Hs[p], Adinv[p], True, work[8])
            _mass_matrix(Adinv, O, Z, st_elem, mass_pos, Mb, strip_pos, Ma, ancestors, columns, base, n_rb, Sel, Cel,
                         Del, OOel, P, MA, Mh, MO, M)
        # the stations' twists eta = Ad^-1 (sum of ancestors' Z r + O r + beta)
        _stations_from_rates(Z, Adinv, O, zeta, columns, ancestors, base, nf, st_elem, all_st, Zr, r_el, Vst, bvec,
                             eta)
        if same_zeta:
            pass                    # the strain-rate term of the member before
        elif any_rate and analytic_jdot:
            # d/dtau J(eps + tau eps_dot) zeta from this pass's frames and base-frame sums
            twist_rate_bias(xi, elem_length, Ad_start, Zr, Vst, r_el, ancestors, st_elem, st_s, O, Adinv, eta,
                            series, limit, dZr, dVst, bias)
        elif any_rate:
            # the reference's step: h |eps_dot| near fd_step, real (a complex step through here stays exact); the
            # central difference of J(eps +- h eps_dot) zeta is that of the station twists at eps +- h eps_dot
            h = fd_step / max(size, 1e-300)
            h = min(max(h, fd_step), 1e-2)
            for i in range(n_strain):
                E3[0, i] = eps[i]
                E3[1, i] = eps[i]
                R2[0, i] = zero
            for j in range(nf):
                E3[0, free[j]] = eps[free[j]] + h * zeta[j]
                E3[1, free[j]] = eps[free[j]] - h * zeta[j]
                R2[0, free[j]] = zeta[j]
            for i in range(n_strain):
                R2[1, i] = R2[0, i]
            for i in range(6):
                B2[0, i] = bvec[i]
                B2[1, i] = bvec[i]
            station_twists(E3, R2, B2, elem_length, parent, parent_at_end, G, ancestors, st_elem, st_s, series,
                           limit, T2)
            for p in range(n_st):
                for a in range(6):
                    bias[p, a] = (T2[0, p, a] - T2[1, p, a]) / (2.0 * h)
        else:
            bias[:] = 0.0
        Wel[:] = 0.0
        Wown[:] = 0.0
        gB0, gB1, gB2 = -g * up[bi, 0], -g * up[bi, 1], -g * up[bi, 2]
        # structure and lumped masses: inertia, convective and gravity terms
        for m in range(mass_pos.shape[0]):
            p = mass_pos[m]
            Mk = Mb[m]
            v0, v1, v2, w0, w1, w2 = eta[p, 0], eta[p, 1], eta[p, 2], eta[p, 3], eta[p, 4], eta[p, 5]
            # gravity in the station frame: R^T g_B
            gk0 = Hs[p, 0, 0] * gB0 + Hs[p, 1, 0] * gB1 + Hs[p, 2, 0] * gB2
            gk1 = Hs[p, 0, 1] * gB0 + Hs[p, 1, 1] * gB1 + Hs[p, 2, 1] * gB2
            gk2 = Hs[p, 0, 2] * gB0 + Hs[p, 1, 2] * gB1 + Hs[p, 2, 2] * gB2
            for a in range(6):
                me = zero
                mbi = zero
                for c in range(6):
                    me += Mk[a, c] * eta[p, c]
                    mbi += Mk[a, c] * bias[p, c]
                wr[a] = me              # M eta, then the wrench below
                mb[a] = mbi
            f0, f1, f2, m0, m1, m2 = wr[0], wr[1], wr[2], wr[3], wr[4], wr[5]
            # the generalised force takes minus (M bias - ad_eta^T M eta - M g), ad^T (f, m) = (-w x f, -v x f - w x m)
            wr[0] = mb[0] + (w1 * f2 - w2 * f1)
            wr[1] = mb[1] + (w2 * f0 - w0 * f2)
            wr[2] = mb[2] + (w0 * f1 - w1 * f0)
            wr[3] = mb[3] + (v1 * f2 - v2 * f1) + (w1 * m2 - w2 * m1)
            wr[4] = mb[4] + (v2 * f0 - v0 * f2) + (w2 * m0 - w0 * m2)
            wr[5] = mb[5] + (v0 * f1 - v1 * f0) + (w0 * m1 - w1 * m0)
            for a in range(6):
                wr[a] = -(wr[a] - (Mk[a, 0] * gk0 + Mk[a, 1] * gk1 + Mk[a, 2] * gk2))
            _wrench_to_base(Adinv[p], wr, O[p], st_elem[p], Wel, Wown, wh)
        # strips: loads without the accelerations, apparent mass
        for js in range(ns):
            p = strip_pos[js]
            wgj, wgdj = wg[bi, js], wgd[bi, js]
            for a in range(3):
                air = Hs[p, 0, a] * up[bi, 0] + Hs[p, 1, a] * up[bi, 1] + Hs[p, 2, a] * up[bi, 2]   # R^T up
                urel[js, a] = eta[p, a] - air * wgj
                ext[js, a] = bias[p, a] - air * wgdj
                ext[js, a + 3] = bias[p, a + 3]
            v0, v1, v2, w0, w1, w2 = eta[p, 0], eta[p, 1], eta[p, 2], eta[p, 3], eta[p, 4], eta[p, 5]
            ext[js, 0] += w1 * v2 - w2 * v1
            ext[js, 1] += w2 * v0 - w0 * v2
            ext[js, 2] += w0 * v1 - w1 * v0
            tj = pitch_slope[js]
            uy, uz, wx = urel[js, 1], urel[js, 2], w0 + tj * w1
            lam0 = zero
            for n in range(N):
                lam0 += x[bi, lam_start + js * N + n] * inflow_b[n]
            lam0 = 0.5 * lam0
            fc = strip_control[js]
            delta = u[bi, fc] if fc >= 0 else zero
            bj, dj = b[js], d[js]
            uze = uz + lam0
            V2 = uy * uy + uze * uze
            V = np.sqrt(V2 + 1e-24)
            w34 = -uz + (bj / 2 - dj) * wx - lam0
            qd = 0.5 * rho * V2
            chord = 2 * bj
            lift = rho * bj * cla[js] * uy * w34 + qd * chord * cl_d[js] * delta
            drag = qd * chord * (cd0[js] + cd_d[js] * delta)
            eLy, eLz = -uze / V, uy / V
            eDy, eDz = -uy / V, -uze / V
            ncirc = np.pi * rho * bj ** 2 * uy * wx
            fy = lift * eLy + drag * eDy
            fz_circ = lift * eLz + drag * eDz
            fz = fz_circ + ncirc
            mx = (dj + bj / 2) * fz_circ + ncirc * (dj - bj / 2) + qd * chord ** 2 * (cm0[js] + cm_d[js] * delta)
            for a in range(6):
                wr[a] = zero
            wr[1] = fy * width[js]
            wr[2] = fz * width[js]
            wr[3] = mx * width[js]
            wr[4] = tj * wr[3]
            Mk = Ma[js]
            for a in range(6):
                acc = zero
                for c in range(6):
                    acc += Mk[a, c] * ext[js, c]
                wr[a] -= acc
            _wrench_to_base(Adinv[p], wr, O[p], st_elem[p], Wel, Wown, wh)
        # down the member tree: the wrenches of the elements below each element, the generalised forces
        for el in range(n_el):
            for i in range(6):
                acc = zero
                for e2 in range(n_el):
                    if ancestors[e2, el]:
                        acc += Wel[e2, i]
                Wbelow[el, i] = acc
        for i in range(n_rb):
            acc = zero
            for el in range(n_el):
                acc += Wel[el, base[i]]
            Q[col_base + i] = acc
        for e in range(n_el):
            for c in range(4):
                ce = columns[4 * e + c]
                if ce < 0:
                    continue
                # Z_e^T (wrenches below e) + O^T (wrenches on e)
                acc = Wown[e, c]
                for i in range(6):
                    acc += Z[e, i, c] * Wbelow[e, i]
                Q[ce] = acc
        # elastic and structural damping on the strains, thrust along y_B
        for i in range(nf):
            acc = zero
            for j in range(nf):
                acc += K[i, j] * (x[bi, j] - eps0[free[j]]) + C[i, j] * x[bi, nf + j]
            Q[i] -= acc
        Q[thrust_row] += u[bi, thrust_input]
        for i in range(nz):
            Q_out[bi, i] = Q[i]
        zd = np.linalg.solve(M, Q)
        for j in range(nf):
            xdot[bi, j] = x[bi, nf + j]
        for j in range(nz):
            xdot[bi, nf + j] = zd[j]
        # inflow: A lambda_dot = -(u_y / b) lambda + c (-a_z + u_y w_x + (b/2 - d) a_wx), the accelerations
        # J zd + ext at the strips from the same base-frame sums as the twists
        _stations_from_rates(Z, Adinv, O, zd, columns, ancestors, base, nf, st_elem, strip_pos, Zr, r_el, Vst, bvec,
                             acc_strip)
        for js in range(ns):
            p = strip_pos[js]
            acc6 = acc_strip[js]
            tj = pitch_slope[js]
            a_z = ext[js, 2] + acc6[2]
            a_wx = ext[js, 3] + acc6[3] + tj * (ext[js, 4] + acc6[4])
            uy = urel[js, 1]
            force = -a_z + uy * (eta[p, 3] + tj * eta[p, 4]) + (b[js] / 2 - d[js]) * a_wx
            for n in range(N):
                rl[n] = -(uy / b[js]) * x[bi, lam_start + js * N + n] + force * inflow_c[n]
            for n in range(N):
                acc = zero
                for m in range(N):
                    acc += inflow_A_inv[n, m] * rl[m]
                xdot[bi, lam_start + js * N + n] = acc


# attitude kinds of the step loop: the model's attitude states right after beta, and how they give B's rotation
PITCH_PLANE = 0          # (theta, h): SymmetricFlexibleAircraft
QUATERNION = 1           # (quaternion w x y z, position): FlexibleAircraft6DOF


@njit(cache=True)
def _attitude(kind, x, att, R):
    """B's rotation R (3x3) from the attitude states starting at x[att] (as the models' body_rotation)."""
    if kind == PITCH_PLANE:
        th = x[att]
        c, s = np.cos(th), np.sin(th)
        R[:] = 0.0
        R[0, 0] = 1.0
        R[1, 1], R[1, 2], R[2, 1], R[2, 2] = c, -s, s, c
    else:
        qw, qx, qy, qz = x[att], x[att + 1], x[att + 2], x[att + 3]
        n2 = qw * qw + qx * qx + qy * qy + qz * qz
        R[0, 0] = (qw * qw + qx * qx - qy * qy - qz * qz) / n2
        R[0, 1] = (2 * (qx * qy - qw * qz)) / n2
        R[0, 2] = (2 * (qx * qz + qw * qy)) / n2
        R[1, 0] = (2 * (qx * qy + qw * qz)) / n2
        R[1, 1] = (qw * qw - qx * qx + qy * qy - qz * qz) / n2
        R[1, 2] = (2 * (qy * qz - qw * qx)) / n2
        R[2, 0] = (2 * (qx * qz - qw * qy)) / n2
        R[2, 1] = (2 * (qy * qz + qw * qx)) / n2
        R[2, 2] = (qw * qw - qx * qx - qy * qy + qz * qz) / n2


@njit(cache=True)
def _pitch(kind, x, att, R):
    """Pitch angle of a state (as the models' pitch)."""
    if kind == PITCH_PLANE:
        return x[att]
    _attitude(kind, x, att, R)
    return np.arcsin(min(max(R[2, 1], -1.0), 1.0))


@njit(cache=True)
def _attitude_rates(kind, x, beta0, R, out, att):
    """The attitude-state rates into out[att:] (as the models' kinematic_rates)."""
    if kind == PITCH_PLANE:
        out[att] = x[beta0 + 2]
        out[att + 1] = R[2, 1] * x[beta0] + R[2, 2] * x[beta0 + 1]
    else:
        qw, qx, qy, qz = x[att], x[att + 1], x[att + 2], x[att + 3]
        wx, wy, wz = x[beta0 + 3], x[beta0 + 4], x[beta0 + 5]
        out[att] = 0.5 * (-(qx * wx + qy * wy + qz * wz))
        out[att + 1] = 0.5 * (qw * wx + qy * wz - qz * wy)
        out[att + 2] = 0.5 * (qw * wy + qz * wx - qx * wz)
        out[att + 3] = 0.5 * (qw * wz + qx * wy - qy * wx)
        for i in range(3):
            out[att + 4 + i] = R[i, 0] * x[beta0] + R[i, 1] * x[beta0 + 1] + R[i, 2] * x[beta0 + 2]


@njit(cache=True)
def _loop_rhs(kind, att, beta0, Xa, k, rows, WG, WGD, UT, K, XT, nc, control_limit, actuator_time, residual_args,
              out):
    """The simulation's right-hand side for the rows of the batch: aircraft (servo deflections added to the trim
    controls) and servo rates (cmd - delta) / tau with cmd = clip(-K (x - x_trim)), as simulate's rhs."""
    (free, eps0, n_rb, elem_length, parent, parent_at_end, G, ancestors, st_elem, st_s, series, limit, columns, base,
     mass_pos, Mb, strip_pos, Ma, Kmat, Cmat, thrust_row, thrust_input, g, strip_control, b, d, width, cla, cm0, cd0,
     cl_d, cm_d, cd_d, pitch_slope, rho, inflow_b, inflow_c, inflow_A_inv, lam_start, fd_step,
     analytic_jdot) = residual_args
    nb = rows.shape[0]
    nx = XT.shape[1]
    nu = UT.shape[1]
    ns = WG.shape[2]
    X = np.empty((nb, nx))
    U = np.empty((nb, nu))
    wg = np.empty((nb, ns))
    wgd = np.empty((nb, ns))
    up = np.empty((nb, 3))
    R = np.empty((nb, 3, 3))
    for j in range(nb):
        i = rows[j]
        for a in range(nx):
            X[j, a] = Xa[j, a]
        for a in range(nu):
            U[j, a] = UT[i, a]
        for a in range(nc):
            U[j, a] += Xa[j, nx + a]
        for a in range(ns):
            wg[j, a] = WG[i, k, a]
            wgd[j, a] = WGD[i, k, a]
        _attitude(kind, X[j], att, R[j])
        for a in range(3):
            up[j, a] = R[j, 2, a]
    xdot = np.empty((nb, nx))
    Q = np.empty((nb, free.shape[0] + n_rb))
    flight_residual(X, U, wg, wgd, up, free, eps0, n_rb, elem_length, parent, parent_at_end, G, ancestors, st_elem,
                    st_s, series, limit, columns, base, mass_pos, Mb, strip_pos, Ma, Kmat, Cmat, thrust_row,
                    thrust_input, g, strip_control, b, d, width, cla, cm0, cd0, cl_d, cm_d, cd_d, pitch_slope, rho,
                    inflow_b, inflow_c, inflow_A_inv, lam_start, fd_step, analytic_jdot, xdot, Q)
    for j in range(nb):
        i = rows[j]
        _attitude_rates(kind, X[j], beta0, R[j], xdot[j], att)
        for a in range(nx):
            out[j, a] = xdot[j, a]
        for c in range(nc):
            du = 0.0
            for a in range(nx):
                du -= K[i, c, a] * (Xa[j, a] - XT[i, a])
            cmd = min(max(du, -control_limit), control_limit)
            out[j, nx + c] = (cmd - Xa[j, nx + c]) / actuator_time


@njit(cache=True)
def ros2_run(kind, att, beta0, k, k_end, check_first, rows, X, Xs, inverses, ref_state, strain_limit, WG, WGD, UT,
             K, XT, nc, h, control_limit, actuator_time, refresh_pitch, max_pitch, max_strain, q_stop,
             residual_args, sat_steps, max_err, evaluations, stale, failed, worst):
    """ROS2 steps of aselib.aircraft.bwb.simulation.simulate for the live rows of the batch, from grid index k
    until k_end, the first step whose iteration matrix must be recomputed first (returned before it is taken, the
    rows concerned marked in stale; with check_first False the first step is taken without that test) or
    the first step at which a row diverges (taken; the row's failed entry set: 1 not finite, 2 pitch, 3 strain with
    its worst free strain in worst, the row's state left at its last good value). Returns the next grid index.

    The same operations as simulate's loop: the refresh test (pitch from ref_state beyond refresh_pitch or a free
    strain, the first q_stop states, beyond strain_limit[i]), the saturation count, the two stages
    k1 = W^-1 f(x), k2 = W^-1 (f(x + h k1) - 2 k1), x + h (3 k1 + k2) / 2 with the servo travel clipped, the local
    error h (k1 + k2) / 2 and the divergence tests."""
    nb = rows.shape[0]
    na = X.shape[1]
    nx = XT.shape[1]
    Rw = np.empty((3, 3))
    Xr = np.empty((nb, na))
    Xst = np.empty((nb, na))
    f = np.empty((nb, na))
    k1 = np.empty((nb, na))
    k2 = np.empty((nb, na))
    first = True
    while k < k_end:
        if check_first or not first:
            any_stale = False
            for j in range(nb):
                i = rows[j]
                dev = 0.0
                for a in range(q_stop):
                    dev = max(dev, abs(X[i, a] - ref_state[i, a]))
                if (abs(_pitch(kind, X[i], att, Rw) - _pitch(kind, ref_state[i], att, Rw)) > refresh_pitch
                        or dev > strain_limit[i]):
                    stale[i] = True
                    any_stale = True
            if any_stale:
                return k
        first = False
        for j in range(nb):
            i = rows[j]
            clipped = False
            for c in range(nc):
                du = 0.0
                for a in range(nx):
                    du -= K[i, c, a] * (X[i, a] - XT[i, a])
                if abs(du) > control_limit:
                    clipped = True
            if clipped:
                sat_steps[i] += 1
            for a in range(na):
                Xr[j, a] = X[i, a]
        _loop_rhs(kind, att, beta0, Xr, k, rows, WG, WGD, UT, K, XT, nc, control_limit, actuator_time,
                  residual_args, f)
        for j in range(nb):
            i = rows[j]
            for a in range(na):
                acc = 0.0
                for c in range(na):
                    acc += inverses[i, a, c] * f[j, c]
                k1[j, a] = acc
            for a in range(na):
                Xst[j, a] = Xr[j, a] + h * k1[j, a]
        _loop_rhs(kind, att, beta0, Xst, k + 1, rows, WG, WGD, UT, K, XT, nc, control_limit, actuator_time,
                  residual_args, f)
        any_failed = False
        for j in range(nb):
            i = rows[j]
            evaluations[i] += 2
            for a in range(na):
                f[j, a] = f[j, a] - 2.0 * k1[j, a]
            for a in range(na):
                acc = 0.0
                for c in range(na):
                    acc += inverses[i, a, c] * f[j, c]
                k2[j, a] = acc
            finite = True
            e = 0.0
            for a in range(na):
                xn = Xr[j, a] + 0.5 * h * (3.0 * k1[j, a] + k2[j, a])
                if a >= nx and not np.isnan(xn):                   # the servo's travel (a NaN stays NaN)
                    xn = min(max(xn, -control_limit), control_limit)
                Xst[j, a] = xn
                e = max(e, abs(0.5 * h * (k1[j, a] + k2[j, a])))
                if not np.isfinite(xn):
                    finite = False
            max_err[i] = max(max_err[i], e)
            if not finite:
                failed[i] = 1
            elif abs(_pitch(kind, Xst[j], att, Rw) - _pitch(kind, XT[i], att, Rw)) > max_pitch:
                failed[i] = 2
            else:
                dev, w = 0.0, 0
                for a in range(q_stop):
                    da = abs(Xst[j, a] - XT[i, a])
                    if da > dev:
                        dev, w = da, a
                if dev > max_strain:
                    failed[i] = 3
                    worst[i] = w
            if failed[i]:
                any_failed = True
            else:
                for a in range(na):
                    X[i, a] = Xst[j, a]
                    Xs[i, k + 1, a] = Xst[j, a]
        k += 1
        if any_failed:
            return k
    return k
