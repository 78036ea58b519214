"""Compiled residual of the free-flying flexible aircraft (numba): the whole of FlexibleAircraftBase.evaluate.

One kernel evaluates, for a batch of states, everything the numpy reference
(aselib.aircraft.bwb.flight.FlexibleAircraftBase.evaluate) does around the compiled kinematics: the strain-rate
derivative of the Jacobians (the same central difference along eps_dot, same step, taken of the station twists
J(eps +- h eps_dot) zeta, aselib.structures._strain_kernels.station_twists, rather than of J), the mass matrix and the
convective, gravity, elastic, damping and thrust terms (thesis eq. 2.6-2.7), the strip loads with Peters inflow
(eq. 2.11-2.14, as aselib.aero.strip.StripAerodynamics.strip_wrench and inflow_forcing), the apparent mass, the
solve for the accelerations and the inflow rates. The attitude rates (model-specific, a few flops) are left to the
caller. The kinematics are those of aselib.structures._strain_kernels (station_kinematics, station_twists),
called from here.

Written as scalar loops; the mass matrix skips the columns a station's Jacobian cannot have (strains of elements
that are neither the station's own nor its ancestors). Real and complex (complex-step Jacobians) states compile to
separate specialisations, cached on disk by numba (cache=True). numba's cache is keyed by this file only: after a
change of _strain_kernels.py the cached machine code here is stale, which is why the set-up step
(aselib.aircraft.bwb.compiled.compile_kernels) drops this module's cache before compiling.
tests/aircraft/bwb/test_compiled.py checks the kernel against the numpy reference to round-off.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from aselib.structures._strain_kernels import station_kinematics, station_twists


@njit(cache=True)
def flight_residual(x, u, wg, wgd, up, free, eps0, n_rb, elem_length, parent, parent_at_end, G, ancestors,
                    st_elem, st_s, series, limit, columns, base, st_cols, st_ncols, mass_pos, Mb, strip_pos, Ma,
                    K, C, thrust_row, thrust_input, g, strip_control, b, d, width, cla, cm0, cd0, cl_d, cm_d, cd_d,
                    pitch_slope, rho, inflow_b, inflow_c, inflow_A_inv, lam_start, fd_step, xdot, Q_out):
    """Fill xdot (B, nx; all but the attitude-state entries) and Q_out (B, nf + n_rb) for states x (B, nx).

    up[bi] is the inertial vertical seen in B (third row of B's rotation); strip_control[j] is the column of u that
    deflects strip j (-1: none); thrust_input the column of u of the thrust share, added to Q row thrust_row.
    pitch_slope[j] is t of a strip pitching about w_x + t w_y (aselib.aircraft.bwb.peers.FlowNormalStrips; zero for
    the beam-normal strips of aselib.aero.strip): its pitch rate, moment axis (m_x, t m_x, 0) and inflow forcing.
    Stations: the kinematics are computed at st_elem/st_s (the mass stations then the strips, as indexed by
    mass_pos and strip_pos); st_cols[p, :st_ncols[p]] are the Jacobian columns station p can have."""
    n_batch = x.shape[0]
    nf = free.shape[0]
    nz = nf + n_rb
    n_strain = eps0.shape[0]
    n_st = st_elem.shape[0]
    ns, N = strip_pos.shape[0], inflow_b.shape[0]
    dt = xdot.dtype
    zero = 0.0 * x[0, 0]
    E3 = np.zeros((3, n_strain), dtype=dt)
    R2 = np.zeros((2, n_strain), dtype=dt)
    B2 = np.zeros((2, 6), dtype=dt)
    T2 = np.empty((2, n_st, 6), dtype=dt)
    J1 = np.zeros((1, n_st, 6, nz), dtype=dt)
    H1 = np.empty((1, n_st, 4, 4), dtype=dt)
    zeta = np.empty(nz, dtype=dt)
    eta = np.empty((n_st, 6), dtype=dt)
    bias = np.zeros((n_st, 6), dtype=dt)
    M = np.empty((nz, nz), dtype=dt)
    Q = np.empty(nz, dtype=dt)
    MJ = np.empty((6, nz), dtype=dt)
    wr = np.empty(6, dtype=dt)
    ext = np.empty((ns, 6), dtype=dt)
    urel = np.empty((ns, 3), dtype=dt)
    rl = np.empty(N, dtype=dt)
    for bi in range(n_batch):
        # strains, strain rates, zeta = (eps_dot[free], beta)
        any_rate = False
        size = 0.0
        for i in range(n_strain):
            E3[0, i] = eps0[i]
        for j in range(nf):
            E3[0, free[j]] = x[bi, j]
            r = x[bi, nf + j]
            zeta[j] = r
            if r != 0:
                any_rate = True
            a = abs(r.real)
            if a > size:
                size = a
        for j in range(n_rb):
            zeta[nf + j] = x[bi, 2 * nf + j]
        J1[:] = 0.0
        station_kinematics(E3[:1], elem_length, parent, parent_at_end, G, ancestors, st_elem, st_s, series,
                           limit, columns, base, H1, J1)
        H, J = H1[0], J1[0]
        if any_rate:
            # the reference's step: h |eps_dot| near fd_step, real (a complex step through here stays exact); the
            # central difference of J(eps +- h eps_dot) zeta is that of the station twists at eps +- h eps_dot
            h = fd_step / max(size, 1e-300)
            h = min(max(h, fd_step), 1e-2)
            for i in range(n_strain):
                E3[1, i] = E3[0, i]
                E3[2, i] = E3[0, i]
                R2[0, i] = zero
            for j in range(nf):
                E3[1, free[j]] = E3[0, free[j]] + h * zeta[j]
                E3[2, free[j]] = E3[0, free[j]] - h * zeta[j]
                R2[0, free[j]] = zeta[j]
            for i in range(6):
                B2[0, i] = zero
            for j in range(n_rb):
                B2[0, base[j]] = zeta[nf + j]
            for i in range(n_strain):
                R2[1, i] = R2[0, i]
            for i in range(6):
                B2[1, i] = B2[0, i]
            station_twists(E3[1:], R2, B2, elem_length, parent, parent_at_end, G, ancestors, st_elem, st_s, series,
                           limit, T2)
            for p in range(n_st):
                for a in range(6):
                    bias[p, a] = (T2[0, p, a] - T2[1, p, a]) / (2.0 * h)
        else:
            bias[:] = 0.0
        for p in range(n_st):
            for a in range(6):
                acc = zero
                for cc in range(st_ncols[p]):
                    c = st_cols[p, cc]
                    acc += J[p, a, c] * zeta[c]
                eta[p, a] = acc
        M[:] = 0.0
        Q[:] = 0.0
        gB0, gB1, gB2 = -g * up[bi, 0], -g * up[bi, 1], -g * up[bi, 2]
        # structure and lumped masses: M, convective and gravity terms
        for m in range(mass_pos.shape[0]):
            p = mass_pos[m]
            Mk = Mb[m]
            nc_p = st_ncols[p]
            v0, v1, v2, w0, w1, w2 = eta[p, 0], eta[p, 1], eta[p, 2], eta[p, 3], eta[p, 4], eta[p, 5]
            # gravity in the station frame: R^T g_B
            gk0 = H[p, 0, 0] * gB0 + H[p, 1, 0] * gB1 + H[p, 2, 0] * gB2
            gk1 = H[p, 0, 1] * gB0 + H[p, 1, 1] * gB1 + H[p, 2, 1] * gB2
            gk2 = H[p, 0, 2] * gB0 + H[p, 1, 2] * gB1 + H[p, 2, 2] * gB2
            for a in range(6):
                me = zero
                mb = zero
                for c in range(6):
                    me += Mk[a, c] * eta[p, c]
                    mb += Mk[a, c] * bias[p, c]
                wr[a] = me              # M eta, then the wrench below
                MJ[a, 0] = mb
            f0, f1, f2, m0, m1, m2 = wr[0], wr[1], wr[2], wr[3], wr[4], wr[5]
            # wrench = M bias - ad_eta^T M eta, ad^T (f, m) = (-w x f, -v x f - w x m); minus gravity's
            wr[0] = MJ[0, 0] + (w1 * f2 - w2 * f1)
            wr[1] = MJ[1, 0] + (w2 * f0 - w0 * f2)
            wr[2] = MJ[2, 0] + (w0 * f1 - w1 * f0)
            wr[3] = MJ[3, 0] + (v1 * f2 - v2 * f1) + (w1 * m2 - w2 * m1)
            wr[4] = MJ[4, 0] + (v2 * f0 - v0 * f2) + (w2 * m0 - w0 * m2)
            wr[5] = MJ[5, 0] + (v0 * f1 - v1 * f0) + (w0 * m1 - w1 * m0)
            for a in range(6):
                wr[a] -= Mk[a, 0] * gk0 + Mk[a, 1] * gk1 + Mk[a, 2] * gk2
            for cc in range(nc_p):
                c = st_cols[p, cc]
                acc = zero
                for a in range(6):
                    acc += J[p, a, c] * wr[a]
                Q[c] -= acc
                for a in range(6):
                    s = zero
                    for r in range(6):
                        s += Mk[a, r] * J[p, r, c]
                    MJ[a, c] = s
            for ci in range(nc_p):
                i = st_cols[p, ci]
                for cj in range(ci, nc_p):
                    j = st_cols[p, cj]
                    acc = zero
                    for a in range(6):
                        acc += J[p, a, i] * MJ[a, j]
                    M[i, j] += acc
        # elastic and structural damping on the strains, thrust along y_B
        for i in range(nf):
            acc = zero
            for j in range(nf):
                acc += K[i, j] * (x[bi, j] - eps0[free[j]]) + C[i, j] * x[bi, nf + j]
            Q[i] -= acc
        Q[thrust_row] += u[bi, thrust_input]
        # strips: loads without the accelerations, apparent mass
        for js in range(ns):
            p = strip_pos[js]
            nc_p = st_ncols[p]
            wgj, wgdj = wg[bi, js], wgd[bi, js]
            for a in range(3):
                air = H[p, 0, a] * up[bi, 0] + H[p, 1, a] * up[bi, 1] + H[p, 2, a] * up[bi, 2]   # R^T up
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
            for cc in range(nc_p):
                c = st_cols[p, cc]
                acc = zero
                for a in range(6):
                    acc += J[p, a, c] * wr[a]
                Q[c] += acc
                for a in range(6):
                    s = zero
                    for r in range(6):
                        s += Mk[a, r] * J[p, r, c]
                    MJ[a, c] = s
            for ci in range(nc_p):
                i = st_cols[p, ci]
                for cj in range(ci, nc_p):
                    j = st_cols[p, cj]
                    acc = zero
                    for a in range(6):
                        acc += J[p, a, i] * MJ[a, j]
                    M[i, j] += acc
        for i in range(nz):
            for j in range(i):
                M[i, j] = M[j, i]
            Q_out[bi, i] = Q[i]
        zd = np.linalg.solve(M, Q)
        for j in range(nf):
            xdot[bi, j] = x[bi, nf + j]
        for j in range(nz):
            xdot[bi, nf + j] = zd[j]
        # inflow: A lambda_dot = -(u_y / b) lambda + c (-a_z + u_y w_x + (b/2 - d) a_wx)
        for js in range(ns):
            p = strip_pos[js]
            tj = pitch_slope[js]
            a_z = ext[js, 2]
            a_wx = ext[js, 3] + tj * ext[js, 4]
            for cc in range(st_ncols[p]):
                c = st_cols[p, cc]
                a_z += J[p, 2, c] * zd[c]
                a_wx += (J[p, 3, c] + tj * J[p, 4, c]) * zd[c]
            uy = urel[js, 1]
            force = -a_z + uy * (eta[p, 3] + tj * eta[p, 4]) + (b[js] / 2 - d[js]) * a_wx
            for n in range(N):
                rl[n] = -(uy / b[js]) * x[bi, lam_start + js * N + n] + force * inflow_c[n]
            for n in range(N):
                acc = zero
                for m in range(N):
                    acc += inflow_A_inv[n, m] * rl[m]
                xdot[bi, lam_start + js * N + n] = acc
