"""Benchmark (not a test): wall time of the full critical-damage bisection of notebook 06, per method,
Clarabel against SCS in the same run, printed as a ratio. Budget: all four bisections under 5 s with Clarabel.

Knob values are the notebook's fixed (calibrated, rounded) values. ``--quick``: the LQR and quadratic-stabilisation
bisections only, to a tolerance of 0.1 in mu instead of 1e-3 (SCS takes about 1 s of CPU a trial on the QS LMI);
the last line prints the SCS / Clarabel ratio.
Run: .venv/bin/python benchmarks/06_b747_bisection.py [--quick]
"""
from __future__ import annotations

import argparse
import time
import warnings
from pathlib import Path

import numpy as np

from aselib.aircraft.transport import linear_model as la
from aselib.control import robust_lmi as rl

ROOT = Path(__file__).resolve().parent.parent
X0_IMPERIAL = [10.0, 1.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.01]     # notebook 06 parameter x0_imperial
KNOBS = {"lqr_r": 12.74, "rho": 3.24e-4, "gcc_w": 24.16, "pp_alpha": 5.57e-3}   # notebook 06, calibrated (rounded)
TOL = 1e-3


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="the LQR and quadratic-stabilisation bisections only")
    args = parser.parse_args()
    warnings.simplefilter("ignore", UserWarning)      # cvxpy's 'may be inaccurate': statuses are handled
    ac = la.load_aircraft(ROOT / "data" / "06_b747_tail_loss_aircraft.yaml")
    scaling = la.StateScaling.by_speed(ac.u0)
    fam = la.damaged_family(ac).scaled(scaling)
    x0 = scaling.to_scaled(np.array(X0_IMPERIAL) * np.array([la.FT, la.FT, 1, 1, la.FT, 1, 1, 1]))
    w = KNOBS["gcc_w"]
    cases = {
        "lqr": dict(Qw=np.eye(8), Rw=KNOBS["lqr_r"] * np.eye(4)),
        "qs": dict(x0=x0, rho=KNOBS["rho"]),
        "gcc": dict(x0=x0, rho=KNOBS["rho"], Qw=w * np.eye(8), Rw=w * np.eye(4)),
        "gcc_pp": dict(x0=x0, rho=KNOBS["rho"], Qw=w * np.eye(8), Rw=w * np.eye(4),
                       regions=[rl.HalfPlane(KNOBS["pp_alpha"])]),
    }
    tol = 0.1 if args.quick else TOL
    if args.quick:
        cases = {k: cases[k] for k in ("lqr", "qs")}
    rl.critical_damage(fam, "qs", x0=x0, rho=1e-2, tol=0.1)           # warm-up: imports, cvxpy caches
    rl.critical_damage(fam, "lqr", tol=0.1, **cases["lqr"])
    totals, cpu = {}, {}
    print(f"{'method':8s} {'solver':9s} {'mu':>8s} {'trials':>6s} {'rejected(err)':>13s} {'wall [s]':>9s} "
          f"{'cpu [s]':>8s}")
    rows = {}
    for solver in ("CLARABEL", "SCS"):
        totals[solver] = cpu[solver] = 0.0
        for method, kwargs in cases.items():
            start, start_cpu = time.perf_counter(), time.process_time()
            cd = rl.critical_damage(fam, method, tol=tol, solver=solver, **kwargs)
            wall, used = time.perf_counter() - start, time.process_time() - start_cpu
            totals[solver] += wall
            cpu[solver] += used
            errors = sum("failure" in why for _, _, why in cd.bisection.trials)
            rows[(method, solver)] = (cd.mu, wall)
            print(f"{method:8s} {solver:9s} {cd.mu:8.4f} {len(cd.bisection.trials):6d} {errors:13d} {wall:9.2f} "
                  f"{used:8.2f}")
    print()
    for method in cases:
        (mc, tc), (ms, ts) = rows[(method, "CLARABEL")], rows[(method, "SCS")]
        print(f"{method:8s} SCS/Clarabel time ratio {ts / tc:7.1f}   |mu_SCS - mu_Clarabel| = {abs(ms - mc):.4f}")
    what = "all four bisections" if len(cases) == 4 else f"the {len(cases)} bisections {'/'.join(cases)}"
    print(f"{what}: Clarabel {totals['CLARABEL']:.2f} s wall, {cpu['CLARABEL']:.2f} s cpu (budget 5 s: "
          f"{'met' if totals['CLARABEL'] < 5 else 'NOT met'} on wall time); SCS {totals['SCS']:.2f} s wall; "
          f"ratio SCS/Clarabel {totals['SCS'] / totals['CLARABEL']:.1f}")
    print(f"B747 critical-damage bisections ({'/'.join(cases)}): SCS takes {totals['SCS'] / totals['CLARABEL']:.1f}x "
          f"Clarabel's wall time")


if __name__ == "__main__":
    main()
