"""Benchmark of notebook 07 (not a timed test): LPV H2 grid synthesis, Clarabel against SCS in one run, and the cost
of the nonlinear ONERA time simulation per simulated second.

Run: .venv/bin/python benchmarks/07_lpv_synthesis.py [--quick]  (budget: the 6 x 3 grid synthesis under 2 s with
Clarabel). ``--quick``: a 3 x 2 grid (speeds 10, 12.5, 15 m/s; eps 1, 0.5), no ONERA simulation; the last line
prints the SCS / Clarabel ratio.
"""
from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from aselib.control import lpv
from aselib.aircraft.section import typical_section as ts

ROOT = Path(__file__).resolve().parent.parent
SCALING = lpv.ScaledPlant(np.array([0.01, 0.1, 0.1, 1.0, 0.1, 0.1]), 0.1)
SPEEDS = [10.0, 11.0, 12.0, 13.0, 14.0, 15.0]
EPS = [1.0, 0.8, 0.5]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="the grid synthesis only, no ONERA simulation")
    args = parser.parse_args()
    data = ts.load_section(ROOT / "data" / "07_flutter_onera_lpv_section.yaml")
    unsteady = ts.SectionDynamics(data.section, "unsteady")

    def plant(speed, eps):
        model = unsteady.linearize(speed)
        return model.A, model.B * eps

    speeds, eps = (SPEEDS, EPS) if not args.quick else ([10.0, 12.5, 15.0], [1.0, 0.5])
    runs = {}
    for solver, options in (("CLARABEL", {}), ("SCS", {"eps": 1e-6, "max_iters": 200000})):
        start = time.perf_counter()
        design = lpv.synthesize_lpv_h2(plant, speeds, eps, rate_bound=1.0, scaling=SCALING, input_weight=1.0,
                                       solver=solver, **options)
        wall = time.perf_counter() - start
        runs[solver] = (design, wall)
        print(f"{solver:9s} {design.n_lmis} LMIs: gamma = {design.gamma:.6f}, solver {design.solution.seconds:.3f} s, "
              f"wall (build + solve) {wall:.3f} s, status {design.solution.status}")
    ratio = runs["SCS"][1] / runs["CLARABEL"][1]
    print(f"SCS / Clarabel wall-time ratio: {ratio:.1f}; gamma difference "
          f"{abs(runs['SCS'][0].gamma / runs['CLARABEL'][0].gamma - 1):.2e} (relative)")
    print(f"budget (Clarabel under 2 s): {'met' if runs['CLARABEL'][1] < 2.0 else 'NOT met'}")

    if not args.quick:
        onera_simulations(data, runs["CLARABEL"][0])
    print(f"LPV H2 grid synthesis ({len(speeds)} x {len(eps)}): SCS takes {ratio:.1f}x Clarabel's wall time")


def onera_simulations(data, design):
    onera = ts.SectionDynamics(data.section, "onera", stall=data.stall, onera=data.onera)
    x0 = np.zeros(onera.n_states)
    x0[1] = 0.25
    for label, controller in (("open loop (LCO)", None),
                              ("LPV closed loop", lambda t, x, u, e: float((design.gain(u, e) @ x[:6])[0]))):
        start = time.perf_counter()
        run = onera.simulate(20.0, x0, 10.8, controller=controller, rtol=1e-5, atol=1e-7, max_step=0.05)
        wall = time.perf_counter() - start
        print(f"ONERA simulation, {label}: {wall / 20.0 * 1e3:.1f} ms per simulated second "
              f"({run.n_evaluations} right-hand sides, {wall / run.n_evaluations * 1e6:.1f} us each)")


if __name__ == "__main__":
    main()
