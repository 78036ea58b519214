"""Benchmark (not a test): notebook 09's nonlinear runs split into parallel lockstep batches, against one batch.

Run:  OMP_NUM_THREADS=1 .venv/bin/python benchmarks/09_bwb_batches.py [--quick] [--workers N] [--batches N]

The notebook's headline cases at factor 3, 6096 m (1-cos and Dryden gusts at 90, 110, 120 m/s and the no-gust
runs at 120 and 125 m/s, open and closed loop: 16 runs, plus the 3 round-off twins of the Dryden closed loops; the
notebook adds 4 runs at scaled speeds), each over the first 2 s (0.5 s with --quick) at the notebook's 2.5 ms step,
are simulated
  * in one lockstep batch in this process (the notebook's previous way),
  * one case at a time in this process (the plain split: one task per case),
  * in the notebook's 4 batches, one after another in this process (the cost of the split alone),
  * in the same 4 batches over `--workers` processes (default 2) through aselib.pipeline.sweep.map_cases (the
    notebook's way now: aselib.aircraft.bwb.thesis_cases.simulate_parallel),
and the responses are checked identical to the last bit. Before that, the linearisations at the trims (the
stability sweeps' and trims' main cost) with the complex-step columns grouped by kind (the default) against the
plain order, checked identical and timed as process CPU time (best of 3). The last line is the headline ratio.
It means something
only on an otherwise idle machine: where other jobs keep the cores busy, more processes gain nothing (measured
on the shared 2-core machine, 2 s runs: 1.15x with 4 batches at a load average of 1.8, 0.89x with 2 batches at
2.1; quick runs 0.26-0.28x at 4-5, where the start of the worker processes, 3-5 s, dominates).
"""
from __future__ import annotations

import argparse
import os
import time

import numpy as np

from aselib.aircraft.bwb import flight as ff
from aselib.aircraft.bwb import simulation as fsim
from aselib.aircraft.bwb import thesis_cases as tc
from aselib.aircraft.bwb.variants import ModelSettings
from aselib.datafile import DATA_DIR
from aselib.dynamics.gusts import dryden_scales
from aselib.pipeline.sweep import map_cases


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="0.5 s runs instead of 2 s")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--batches", type=int, default=4, help="the split (notebook parameter simulation_batches)")
    args = parser.parse_args()
    duration = 0.5 if args.quick else 2.0
    data = ff.load_model_data(DATA_DIR / "09_bwb_lqr_model.yaml")
    model = ModelSettings(6096.0, n_inflow=4, stiffness_damping=1e-4).with_factor(3.0).build(data)
    t = np.arange(0.0, duration + 0.00125, 0.0025)
    lins, lqrs, trim = {}, {}, None
    for U in (90.0, 110.0, 120.0, 125.0):
        trim = model.trim(U, start=trim)
        lins[U] = model.linearize(trim)
        lqrs[U] = ff.strain_lqr(lins[U], 0.01, 0.1, np.radians(10.0))
    settings = tc.CaseSettings(dryden_scale=dryden_scales(6096.0, severity="moderate").L_w)
    cases, keys = tc.thesis_cases(model, lins, lqrs, t, settings, {})
    cases += [tc.twin_case(model, c, 1e-12) for (kind, _, loop), c in zip(keys, cases)
              if kind == "dryden" and loop == "cl"]
    options = dict(control_limit=np.radians(30.0), actuator_time=0.02, on_divergence="stop")

    def cpu_best(func, repeat=3):
        best = np.inf
        for _ in range(repeat):
            c0 = time.process_time()
            func()
            best = min(best, time.process_time() - c0)
        return best

    trims = [lin.trim for lin in lins.values()]
    for trim in trims:
        for a, b in zip(model.jacobians(trim.x, trim.u), model.jacobians(trim.x, trim.u, grouped=False)):
            if not np.array_equal(a, b):
                raise SystemExit("the grouped Jacobian columns differ from the plain order")
    t_grouped = cpu_best(lambda: [model.jacobians(tr.x, tr.u) for tr in trims])
    t_plain = cpu_best(lambda: [model.jacobians(tr.x, tr.u, grouped=False) for tr in trims])
    print(f"BWB linearisation at {len(trims)} trims: grouped columns {t_grouped:.2f} s CPU, plain order "
          f"{t_plain:.2f} s: {t_plain / t_grouped:.2f}x (identical)")

    c0 = time.perf_counter()
    one = fsim.simulate(model, cases, t, **options)
    t_one = time.perf_counter() - c0
    c0 = time.perf_counter()
    alone = tc.simulate_parallel(model, cases, t, **options)
    t_alone = time.perf_counter() - c0
    c0 = time.perf_counter()
    split = tc.simulate_parallel(model, cases, t, args.batches, **options)
    t_split = time.perf_counter() - c0
    c0 = time.perf_counter()
    par = tc.simulate_parallel(model, cases, t, args.batches, **options,
                               mapper=lambda f, xs: map_cases(f, xs, workers=args.workers))
    t_par = time.perf_counter() - c0
    same = all(np.array_equal(a.x, b.x) and np.array_equal(a.x, c.x) and np.array_equal(a.x, d.x)
               for a, b, c, d in zip(one, alone, split, par))
    if not same:
        raise SystemExit("the split changed a response: batch members interact")
    print(f"{len(cases)} cases of {duration:g} s at 2.5 ms: one batch {t_one:.1f} s, one case at a time "
          f"{t_alone:.1f} s, {args.batches} batches in this process {t_split:.1f} s, {args.batches} batches on "
          f"{args.workers} processes "
          f"{t_par:.1f} s (responses identical; load average {os.getloadavg()[0]:.1f})")
    print(f"BWB thesis runs: {t_one / t_par:.2f}x faster in {args.batches} parallel batches than in one batch")


if __name__ == "__main__":
    main()
