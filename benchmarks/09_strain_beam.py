"""Benchmark of the strain-based beam and strip aerodynamics (not a test): timings, ratios and hot spots.

Run:  OMP_NUM_THREADS=1 .venv/bin/python benchmarks/09_strain_beam.py [--profile] [--quick [--case-seconds 10]]

--quick (under 30 s): only the headline, notebook 09's BWB in one closed-loop Dryden case (110 m/s, the notebook's
2.5 ms step, its first 2 s; --case-seconds 10 for the whole 10 s case) with the compiled residual and step loop
(aselib.aircraft.bwb.compiled) and with the numpy reference (Python step loop), same run, both after the kernels
are loaded; the last line is `BWB one case at 2.5 ms: <number>x real time`, from this process's CPU time.

Times, on the Patil-Hodges-Cesnik HALE wing (16 m, 16 elements, 64 strains, 6 inflow states per strip):
  * the kinematics (frames and Jacobians at every station): the compiled kernel (aselib.structures._strain_kernels) against
    its vectorised numpy reference (StrainBeam.kinematics_reference), same run;
  * the mass matrix M(eps) (kinematics + assembly), against a plain approach that builds every Gauss-point frame
    and Jacobian with scipy.linalg.expm of the 4x4 twist and finite differences of the frame (the first
    exploration's approach);
  * the nonlinear residual (x_dot of the aeroelastic model, with the complex-step convective terms);
  * the linearisation and a flutter sweep;
  * short nonlinear simulations (8-element model, 0.6 s at 0.9 and 1.05 of its flutter speed, Radau, constant
    linearised Jacobian, extension strains held rigid).
  * the BWB of notebook 09 (data/09_bwb_lqr_model.yaml, factor 3 as the notebook uses, 4 inflow states, 115
    states): trim plus linearisation (goal under 10 s); a 10 s nonlinear 1-cos gust simulation with the LQR and its
    servo in the loop by aselib.aircraft.bwb.simulation (ROS2 W-method; simulated seconds per wall second, goal at least
    1, one case alone and 12 as a batch, at h = 5 and 2.5 ms), and, open loop on the first 0.2 s, against scipy's
    Radau with a constant Jacobian (plain approach, same run: residual calls and wall time).
With --profile, prints the top functions by internal time for the simulation (and for the BWB run).
"""
from __future__ import annotations

import cProfile
import io
import os
import pstats
import time

import numpy as np
from scipy import linalg

from aselib.structures.strain_beam import cantilever, hat, strains_to_twists
from aselib.aero.strip import ClampedWing, StripAerodynamics

PATIL = dict(EA=1e9, GJ=1e4, EI_flat=2e4, EI_edge=4e6, mass_per_length=0.75, i_xx=0.1, i_yy=0.1 * 2e4 / 4e6,
             i_zz=0.1 * (1 - 2e4 / 4e6))


def best_of(fn, repeat=5, number=1):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        times.append((time.perf_counter() - t0) / number)
    return min(times)


def plain_mass_matrix(beam, eps, h=1e-7):
    """The plain approach: frames by scipy expm per Gauss point, Jacobians by finite differences of the frames."""
    def frames(e):
        xi = strains_to_twists(e.reshape(-1, 4))
        out, H = [], np.eye(4)
        starts = []
        for k in range(beam.n_elements):
            starts.append(H)
            X = np.zeros((4, 4))
            X[:3, :3] = hat(xi[k, 3:])
            X[:3, 3] = xi[k, :3]
            H = H @ linalg.expm(beam.elem_length[k] * X)
        for k in range(beam.gauss.start, beam.gauss.stop):
            e_k, s = beam.st_elem[k], beam.st_s[k]
            X = np.zeros((4, 4))
            X[:3, :3] = hat(xi[e_k, 3:])
            X[:3, 3] = xi[e_k, :3]
            out.append(starts[e_k] @ linalg.expm(s * X))
        return np.array(out)
    H0 = frames(eps)
    J = np.zeros((len(H0), 6, beam.n_strains))
    for j in range(beam.n_strains):
        d = np.zeros(beam.n_strains)
        d[j] = h
        dH = (frames(eps + d) - H0) / h
        Rt = np.swapaxes(H0[:, :3, :3], 1, 2)
        J[:, :3, j] = np.einsum("kij,kj->ki", Rt, dH[:, :3, 3])
        W = Rt @ dH[:, :3, :3]
        J[:, 3:, j] = np.stack([W[:, 2, 1], W[:, 0, 2], W[:, 1, 0]], axis=1)
    Mb = beam._Mb[beam.gauss]
    return np.einsum("kai,kab,kbj->ij", J, Mb, J)


def main(profile: bool = False):
    beam = cantilever(16.0, 16, PATIL)
    aero = StripAerodynamics(beam, [dict(member="beam", chord=1.0, ref_axis=0.5)], n_inflow=6)
    wing = ClampedWing(beam, aero, altitude=20000.0)
    rng = np.random.default_rng(0)
    eps = 0.01 * rng.normal(size=beam.n_strains)
    print(f"model: {beam.n_elements} elements, {beam.n_strains} strains, {aero.n_strips} strips, "
          f"{wing.n_states} states")

    t_fast = best_of(lambda: beam.mass_matrix(eps), repeat=7, number=5)
    t_plain = best_of(lambda: plain_mass_matrix(beam, eps), repeat=2)
    err = np.abs(beam.mass_matrix(eps) - plain_mass_matrix(beam, eps)).max() / np.abs(beam.mass_matrix(eps)).max()
    print(f"mass matrix:        {t_fast * 1e3:8.2f} ms   plain expm + finite differences {t_plain * 1e3:8.1f} ms   "
          f"ratio {t_plain / t_fast:6.0f}x   (relative difference {err:.1e})")
    beam.kinematics(eps)                                      # compile (or load numba's cache) first
    t_kin = best_of(lambda: beam.kinematics(eps), repeat=7, number=5)
    t_ref = best_of(lambda: beam.kinematics_reference(eps), repeat=7, number=5)
    print(f"kinematics (all {beam.n_stations} stations): compiled {t_kin * 1e3:8.3f} ms   numpy reference "
          f"{t_ref * 1e3:8.3f} ms   ratio {t_ref / t_kin:5.1f}x")

    x = np.concatenate([eps, 0.1 * rng.normal(size=beam.n_strains), np.zeros(aero.n_states)])
    t_rhs = best_of(lambda: wing.rhs(0.0, x, 30.0), repeat=7, number=5)
    print(f"nonlinear residual: {t_rhs * 1e3:8.2f} ms  (x_dot incl. convective terms by complex step)")
    t_lin = best_of(lambda: wing.linearize(30.0, eps=np.zeros(beam.n_strains)), repeat=3)
    print(f"linearisation:      {t_lin * 1e3:8.2f} ms")
    t0 = time.perf_counter()
    fl = wing.flutter(np.arange(20.0, 45.0, 5.0))
    t_fl = time.perf_counter() - t0
    print(f"flutter sweep:      {t_fl:8.2f} s   -> {fl.speed:.3f} m/s, {fl.frequency:.3f} rad/s; divergence "
          f"{fl.divergence_speed:.3f} m/s (Patil et al. 2001: 32.21 m/s, 22.61 rad/s, 37.29 m/s)")

    # nonlinear simulation: extension strains held rigid (their ~6e4 rad/s modes otherwise set Radau's step:
    # 0.2 s took 11 min, 18700 steps, in a first run of this script)
    # on an 8-element model: the undamped high bending modes (~1e4 rad/s with 16 elements) still set the step
    coarse = cantilever(16.0, 8, PATIL)
    rigid = ClampedWing(coarse, StripAerodynamics(coarse, [dict(member="beam", chord=1.0, ref_axis=0.5)], n_inflow=6),
                        altitude=20000.0, rigid_extension=True)
    fl = rigid.flutter(np.arange(20.0, 45.0, 5.0))
    nf = rigid.n_free
    x0 = np.zeros(rigid.n_states)
    x0[nf::3] = 0.05                                  # a twist-rate disturbance in every element
    prof = cProfile.Profile() if profile else None
    for factor in (0.9, 1.05):
        U = factor * fl.speed
        t0 = time.perf_counter()
        if prof and factor == 0.9:
            prof.enable()
        sim = rigid.simulate(0.6, U, x0=x0, rtol=1e-5, atol=1e-7, t_eval=np.linspace(0.0, 0.6, 61))
        if prof and factor == 0.9:
            prof.disable()
        t_sim = time.perf_counter() - t0
        twist = sim.eps[:, 0]
        print(f"nonlinear simulation (8 elements, 0.6 s at {factor:.2f} U_f = {U:.1f} m/s, Radau, rigid extension): "
              f"{t_sim:7.2f} s, {sim.n_rhs} residual calls; root twist amplitude {np.abs(twist[:20]).max():.2e} "
              f"(0-0.2 s) -> {np.abs(twist[40:]).max():.2e} (0.4-0.6 s)")
    if prof:
        stream = io.StringIO()
        pstats.Stats(prof, stream=stream).sort_stats("tottime").print_stats(12)
        print(stream.getvalue())
    bwb_simulation(profile)


def bwb_simulation(profile: bool = False):
    """Notebook 09's nonlinear simulation: ROS2 (fixed step) against Radau (adaptive, constant Jacobian)."""
    from pathlib import Path

    from scipy import integrate

    from aselib.aircraft.bwb import flight as ff
    from aselib.aircraft.bwb.simulation import GustCase, simulate

    path = Path(__file__).resolve().parent.parent / "data" / "09_bwb_lqr_model.yaml"
    model = ff.SymmetricFlexibleAircraft.from_yaml(path, 6096.0, n_inflow=4, flat_bending_factor=3.0,
                                                   stiffness_damping=1e-4)
    t0 = time.perf_counter()
    trim = model.trim(110.0)
    lin = model.linearize(trim)
    print(f"BWB ({model.nx} states): trim + linearisation at 110 m/s {time.perf_counter() - t0:6.2f} s "
          f"(goal < 10 s)")
    lqr = ff.strain_lqr(lin, 0.01, 0.1, np.radians(10.0))
    xb = trim.x.copy()
    xb[model.index["qd"]] += 0.01
    batch = model.full_strains(np.repeat(xb[None, model.index["q"]], 3, axis=0))     # the residual's 3 kinematics
    t_kin = best_of(lambda: model.beam.kinematics(batch), repeat=5, number=20)
    t_ref = best_of(lambda: model.beam.kinematics_reference(batch), repeat=5, number=20)
    print(f"  kinematics of 3 strain vectors ({model.beam.n_stations} stations): compiled {t_kin * 1e3:.3f} ms, "
          f"numpy reference {t_ref * 1e3:.3f} ms ({t_ref / t_kin:.1f}x)")
    from aselib.aircraft.bwb.compiled import CompiledResidual
    res = CompiledResidual(model)
    t_comp = best_of(lambda: res.evaluate(xb, trim.u), repeat=5, number=20)
    t_eval = best_of(lambda: model.evaluate(xb[None], trim.u), repeat=5, number=20)
    print(f"  residual, one state: compiled kernel {t_comp * 1e3:.3f} ms, numpy {t_eval * 1e3:.3f} ms "
          f"({t_eval / t_comp:.1f}x)")
    t_eval12 = best_of(lambda: model.evaluate(np.repeat(xb[None], 12, axis=0), trim.u), repeat=5, number=5)
    print(f"  residual: {t_eval * 1e3:.2f} ms for one state, {t_eval12 * 1e3:.2f} ms for a batch of 12 "
          f"({12 * t_eval / t_eval12:.1f}x per state)")
    for dt in (0.005, 0.0025):
        t = np.arange(0.0, 10.0 + 0.5 * dt, dt)
        wg, wgd = ff.discrete_gust_inputs(model, trim, t, 3.6, 25.0, 18.0)
        prof = cProfile.Profile() if profile and dt == 0.005 else None
        t0 = time.perf_counter()
        if prof:
            prof.enable()
        simulate(model, [GustCase(lin, lqr, wg, wgd)], t)
        if prof:
            prof.disable()
        one = time.perf_counter() - t0
        t0 = time.perf_counter()
        simulate(model, [GustCase(lin, lqr if i % 2 else None, wg, wgd) for i in range(12)], t)
        twelve = time.perf_counter() - t0
        print(f"  ROS2 h = {dt * 1e3:g} ms, 10 s gust: one case {one:6.2f} s ({10 / one:.2f} sim-s per wall-s); "
              f"12 cases in a batch {twelve:6.2f} s ({120 / twelve:.2f} sim-s per wall-s)")
        if prof:
            stream = io.StringIO()
            pstats.Stats(prof, stream=stream).sort_stats("tottime").print_stats(12)
            print(stream.getvalue())
    # plain approach: scipy Radau on the same model (open loop: the servo state is ROS2's), constant Jacobian
    t = np.arange(0.0, 0.2 + 1e-9, 0.005)
    wg, wgd = ff.discrete_gust_inputs(model, trim, t, 3.6, 25.0, 18.0)
    calls = [0]

    def f(tt, x):
        calls[0] += 1
        k = min(int(tt / 0.005), len(t) - 1)
        return model.evaluate(x[None], trim.u, wg[k], wgd[k])[0][0]

    t0 = time.perf_counter()
    sol = integrate.solve_ivp(f, (0.0, 0.2), trim.x, method="Radau", jac=lin.A, rtol=1e-5, atol=1e-7)
    radau = time.perf_counter() - t0
    t0 = time.perf_counter()
    simulate(model, [GustCase(lin, None, wg, wgd)], t)
    ros2 = time.perf_counter() - t0
    print(f"  open loop, 0.2 s: Radau (rtol 1e-5, constant Jacobian) {radau:6.2f} s, {calls[0]} residual calls, "
          f"{sol.t.size - 1} steps; ROS2 h = 5 ms {ros2:6.2f} s, {2 * (len(t) - 1)} residual calls; "
          f"ratio {radau / ros2:.0f}x")


def bwb_model():
    """Notebook 09's headline model: data/09_bwb_lqr_model.yaml, wing EI_flat factor 3, 4 inflow states."""
    from pathlib import Path

    from aselib.aircraft.bwb import flight as ff

    path = Path(__file__).resolve().parent.parent / "data" / "09_bwb_lqr_model.yaml"
    return ff.SymmetricFlexibleAircraft.from_yaml(path, 6096.0, n_inflow=4, flat_bending_factor=3.0,
                                                  stiffness_damping=1e-4)


def quick(seconds: float = 2.0, profile: bool = False):
    """The headline: one closed-loop Dryden case at h = 2.5 ms, compiled residual against the numpy reference."""
    from aselib.aircraft.bwb import flight as ff
    from aselib.aircraft.bwb.compiled import CompiledResidual
    from aselib.aircraft.bwb.simulation import GustCase, simulate
    from aselib.dynamics.gusts import dryden_scales

    model = bwb_model()
    res = CompiledResidual(model)
    t0 = time.perf_counter()
    trim = model.trim(110.0)
    lin = ff.LinearModel(*res.jacobians(trim.x, trim.u), trim, dict(model.index))
    lqr = ff.strain_lqr(lin, 0.01, 0.1, np.radians(10.0))
    print(f"BWB ({model.nx} states): trim + linearisation (compiled Jacobians) at 110 m/s "
          f"{time.perf_counter() - t0:.2f} s")
    xb = trim.x.copy()
    xb[model.index["qd"]] += 0.01
    t_c = best_of(lambda: res.evaluate(xb, trim.u), repeat=5, number=20)
    t_n = best_of(lambda: model.evaluate(xb[None], trim.u), repeat=5, number=20)
    t_jc = best_of(lambda: res.jacobians(xb, trim.u, gust=False), repeat=2)
    t_jn = best_of(lambda: model.jacobians(xb, trim.u, gust=False), repeat=2)
    print(f"  residual, one state: compiled {t_c * 1e3:.3f} ms, numpy {t_n * 1e3:.3f} ms ({t_n / t_c:.1f}x); "
          f"Jacobian (A, B): compiled {t_jc * 1e3:.1f} ms, numpy {t_jn * 1e3:.1f} ms ({t_jn / t_jc:.1f}x)")
    t = np.arange(0.0, seconds + 1.25e-3, 0.0025)
    wg, wgd = ff.dryden_gust_inputs(model, trim, t, 6.0, dryden_scales(6096.0, severity="moderate").L_w, 9,
                                    smoothing_time=0.549 / 110.0)
    case = GustCase(lin, lqr, wg, wgd, name="dryden 110 m/s cl")
    wall, cpu, runs = {}, {}, {}
    for residual in ("numpy", "compiled"):        # load the kernels (numba's disk cache) before the clock starts
        simulate(model, [GustCase(lin, lqr)], t[:3], residual=residual)
    for residual in ("numpy", "compiled"):
        prof = cProfile.Profile() if profile and residual == "compiled" else None
        t0, c0 = time.perf_counter(), time.process_time()
        if prof:
            prof.enable()
        runs[residual] = simulate(model, [case], t, residual=residual)[0]
        if prof:
            prof.disable()
        wall[residual], cpu[residual] = time.perf_counter() - t0, time.process_time() - c0
        print(f"  {residual:8s} residual: {seconds:g} s of the Dryden case in {wall[residual]:.2f} s wall, "
              f"{cpu[residual]:.2f} s CPU ({runs[residual].jacobian_refreshes} Jacobian refreshes)")
        if prof:
            stream = io.StringIO()
            pstats.Stats(prof, stream=stream).sort_stats("tottime").print_stats(12)
            print(stream.getvalue())
    gap = max(float(np.max(np.abs(runs["compiled"].y[k] - runs["numpy"].y[k])) / np.max(np.abs(runs["numpy"].y[k])))
              for k in runs["numpy"].y)
    print(f"  outputs of the two runs: largest difference / peak {gap:.1e}; wall-clock {seconds / wall['compiled']:.2f}x "
          f"real time (numpy {seconds / wall['numpy']:.2f}x; load average {os.getloadavg()[0]:.1f} on "
          f"{os.cpu_count()} cores); the headline uses this process's CPU time, which other processes on a shared "
          "machine distort less")
    print(f"BWB one case at 2.5 ms: {seconds / cpu['compiled']:.2f}x real time "
          f"(numpy residual {seconds / cpu['numpy']:.2f}x, ratio {cpu['numpy'] / cpu['compiled']:.1f}x)")


if __name__ == "__main__":
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true",
                        help="only the headline: one closed-loop Dryden case, compiled against numpy (under 30 s)")
    parser.add_argument("--case-seconds", type=float, default=2.0,
                        help="simulated seconds of the headline case with --quick (default 2; 10 is notebook 09's "
                             "full case)")
    parser.add_argument("--profile", action="store_true", help="print the top functions by internal time")
    args = parser.parse_args()
    if args.quick:
        quick(args.case_seconds, profile=args.profile)
    else:
        main(profile=args.profile)
