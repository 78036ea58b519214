"""Benchmark (not a test): mixed H2 / generalised-H2 / H-infinity LMI synthesis time, Clarabel vs SCS.

Test plant: a chain of 10 masses with springs and light proportional damping (20 states, modal coordinates),
2 control forces, 2 disturbance forces; channels "perf" (H2: positions of the two end masses and both inputs),
"peak" (generalised H2: the two spring stretches next to the wall, a stand-in for stresses, and the inputs) and
"robust" (H-infinity: tip position and inputs). State feedback with one Lyapunov matrix, then the static output
feedback of slides 56-57 from the displacements and rates of the 6 lowest modes (with sparse physical sensors,
M C_y = C_y X was infeasible on this chain: it forces the Lyapunov matrix to decouple measured and unmeasured
states). Then the HALE designs of notebook 04 (17-state weighted plant, quasi-steady aero, 4 modes, in the notebook's
Riccati coordinates): the nominal H2 design by state and by output feedback and the mixed H2 + generalised-H2
design at the fitted plants of 66, 80, 96 m/s, Clarabel vs SCS in the same run (SCS may stop at its iteration limit or fail the closed-loop verification: reported, not hidden).
``--quick``: one run, the mass chain's state feedback only; the last line prints the SCS / Clarabel ratio.
Run: .venv/bin/python benchmarks/04_norm_lmi.py [--quick] [--repeats N] [--no-hale]
"""
from __future__ import annotations

import argparse
import time

import numpy as np

from aselib.control import norm_lmi as nl
from aselib.control.generalized_plant import GeneralizedPlant


def chain_plant(n_mass: int = 10, k: float = 1.0, c: float = 0.02, n_sensed_modes: int = 6) -> GeneralizedPlant:
    """The mass chain in modal coordinates (proportional damping c I + 0.01 K, so the modes decouple in A)."""
    n = 2 * n_mass
    K = np.zeros((n_mass, n_mass))
    for i in range(n_mass):
        K[i, i] = 2 * k if i < n_mass - 1 else k
        if i > 0:
            K[i, i - 1] = K[i - 1, i] = -k
    lam, phi = np.linalg.eigh(K)
    A = np.block([[np.zeros((n_mass, n_mass)), np.eye(n_mass)], [-np.diag(lam), -np.diag(c + 0.01 * lam)]])
    force_u = np.zeros((n_mass, 2)); force_u[2, 0] = force_u[n_mass - 1, 1] = 1.0
    force_w = np.zeros((n_mass, 2)); force_w[5, 0] = force_w[n_mass - 2, 1] = 1.0
    Bu = np.vstack([np.zeros((n_mass, 2)), phi.T @ force_u])
    Bw = np.vstack([np.zeros((n_mass, 2)), phi.T @ force_w])
    pos = np.hstack([phi, np.zeros((n_mass, n_mass))])                 # physical positions from modal states
    Cperf = np.vstack([pos[[0, n_mass - 1]], np.zeros((2, n))])
    Cpeak = np.vstack([pos[[0]], pos[[1]] - pos[[0]], np.zeros((2, n))])   # wall spring stretches ~ "stresses"
    Crob = np.vstack([pos[[n_mass - 1]], np.zeros((2, n))])
    Du4 = np.vstack([np.zeros((2, 2)), 0.3 * np.eye(2)])
    Du3 = np.vstack([np.zeros((1, 2)), 0.3 * np.eye(2)])
    sensed = list(range(n_sensed_modes))
    C_y = np.eye(n)[sensed + [n_mass + i for i in sensed]]             # modal displacements and rates
    return GeneralizedPlant(A, Bw, Bu, {"perf": Cperf, "peak": Cpeak, "robust": Crob},
                            D_zu={"perf": Du4, "peak": Du4, "robust": Du3}, C_y=C_y)


def timed(plant, specs, solver, repeats, **kw):
    best = (np.inf, None)
    for _ in range(repeats):
        t0 = time.perf_counter()
        design = nl.synthesize(plant, specs, solver=solver, **kw)
        best = min(best, (time.perf_counter() - t0, design), key=lambda b: b[0])
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--no-hale", action="store_true", help="skip the HALE designs of notebook 04")
    parser.add_argument("--quick", action="store_true", help="one run, mass-chain state feedback only")
    args = parser.parse_args()
    if args.quick:
        args.repeats, args.no_hale = 1, True
    plant = chain_plant()
    specs = [nl.ChannelSpec("perf", "h2"), nl.ChannelSpec("peak", "hg", 0.5), nl.ChannelSpec("robust", "hinf", 0.1)]
    print(f"plant: {plant.n_states} states, {plant.B_w.shape[1]} disturbances, {plant.B_u.shape[1]} inputs, "
          f"{plant.C_y.shape[0]} measurements; best of {args.repeats} runs (synthesis + closed-loop verification)")
    headline = None
    cases = (("state feedback", {}), ("output feedback (joint N, M)", {"feedback": "output"}))
    for label, kw in cases[:1] if args.quick else cases:
        results = {}
        for solver in ("CLARABEL", "SCS"):
            seconds, design = timed(plant, specs, solver, args.repeats, **kw)
            results[solver] = (seconds, design)
            bounds = ", ".join(f"{k} {r.bound:.4g} (achieved {r.achieved:.4g})" for k, r in design.channels.items())
            print(f"  {label:30s} {solver:8s} total {seconds:7.3f} s (cvxpy + solver {design.solution.seconds:.3f} s,"
                  f" solver alone {design.solver_seconds:.3f} s)  objective {design.objective:.6g}\n"
                  f"  {'':39s} {bounds}")
        ratio = results["SCS"][0] / results["CLARABEL"][0]
        ratio_solver = results["SCS"][1].solver_seconds / results["CLARABEL"][1].solver_seconds
        rel = abs(results["SCS"][1].objective / results["CLARABEL"][1].objective - 1)
        print(f"  {label:30s} SCS / Clarabel wall-time ratio {ratio:.2f} (solver alone {ratio_solver:.2f}); "
              f"objectives differ by {rel:.1e} (relative)")
        headline = headline or (label, ratio)

    if not args.no_hale:
        hale(max(1, min(args.repeats, 2)))
    print(f"mixed H2/Hg/Hinf LMI synthesis, mass chain, {headline[0]}: SCS takes {headline[1]:.1f}x Clarabel's wall time")


def hale(repeats: int):
    """Notebook 04's three HALE designs (in its Riccati coordinates), Clarabel vs SCS."""
    from aselib.aircraft.hale import norm_design as hd
    from aselib.aircraft.hale.model import build_hale_model, make_hale_aircraft
    from aselib.control.lmi import LmiError

    ac = make_hale_aircraft(n_modes=4)
    weights = hd.HaleDesignWeights.from_file()

    def build(V):
        return hd.hale_design_plant(build_hale_model(V, 2000.0, 4, "unified", aircraft=ac, aero="quasi_steady",
                                                     gust_delay=False), weights)

    family = hd.fit_speed_family(build, np.linspace(66.0, 96.0, 5), 80.0, riccati_channel="tracking")
    plant_80 = family.to_coordinates(build(80.0))
    cases = (("HALE nominal H2", plant_80, hd.h2_specs(), "state"),
             ("HALE nominal H2, output fb", plant_80, hd.h2_specs(), "output"),
             ("HALE mixed H2+Hg, 3 vertices", [family.fitted_plant(V) for V in (66.0, 80.0, 96.0)],
              hd.mixed_specs(weights), "state"))
    print(f"HALE: {family.nominal.n_states} states; best of {repeats} run(s)")
    for label, plant, specs, feedback in cases:
        seconds = {}
        for solver in ("CLARABEL", "SCS"):
            t0 = time.perf_counter()
            try:
                t, design = timed(plant, specs, solver, repeats, accept_inaccurate=True, feedback=feedback)
            except LmiError as exc:
                print(f"  {label:30s} {solver:8s} failed after {time.perf_counter() - t0:.2f} s: {str(exc)[:200]}")
                continue
            seconds[solver] = t
            bounds = ", ".join(f"{k} {r.bound:.4g} (achieved {r.achieved:.4g})" for k, r in design.channels.items())
            print(f"  {label:30s} {solver:8s} total {t:7.2f} s (status {design.solution.status})  {bounds}")
        if len(seconds) == 2:
            print(f"  {label:30s} SCS / Clarabel wall-time ratio {seconds['SCS'] / seconds['CLARABEL']:.2f}")


if __name__ == "__main__":
    main()
