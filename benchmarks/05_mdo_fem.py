"""Benchmark: notebook 05's aerostructural model with the spar stiffness factorised once per design
(``aselib.aircraft.hale.mdo_fem.CachedFEM``) against OpenAeroStruct's FEM, which assembles and factorises it at
every block Gauss-Seidel iteration.

Prints, for each variant (alternating, process CPU time, the median of the repeats): the notebook's OFF
optimisation (SLSQP from the slide-65 wing, 15 spanwise nodes) or, with ``--quick``, the trim of the slide-65 wing
and one gradient of the optimiser's responses; the time ratio; and whether the two results are the same bit for bit
(pickled). The runs alternate (upstream first in odd repeats, cached first in even ones); an untimed trim and
gradient first warms the process up. Not a timed test. Run: .venv/bin/python benchmarks/05_mdo_fem.py [--quick] [--repeat N]
"""
import argparse
import pickle
import statistics
import time

import numpy as np

from aselib.aircraft.hale import mdo


def optimisation(cache_fem):
    """The OFF optimisation of notebook 05 (its settings), built with or without the cached factors."""
    cfg = mdo.MDOConfig.from_file(load_alleviation_reduction=0.0, objective="power", num_y=15)
    build = mdo.build_problem
    mdo.build_problem = lambda c, **kw: build(c, cache_fem=cache_fem, **kw)
    try:
        res = mdo.optimise(cfg)
    finally:
        mdo.build_problem = build
    return res


def trim_and_gradient(cache_fem):
    """Trim of the slide-65 wing at the three points and one gradient of the objective and constraints."""
    cfg = mdo.MDOConfig.from_file(load_alleviation_reduction=0.0, objective="power", num_y=15)
    wp = mdo.build_problem(cfg, driver=True, cache_fem=cache_fem)
    wp.set_design(mdo.baseline_design(cfg))
    mdo.trim_alphas(wp)
    totals = wp.prob.compute_totals()
    return mdo.collect_state(wp), {k: np.asarray(v) for k, v in totals.items()}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="trim + one gradient instead of the optimisation")
    ap.add_argument("--repeat", type=int, default=None, help="runs of each variant (default 3, quick 3)")
    args = ap.parse_args()
    repeat = args.repeat or 3
    case = trim_and_gradient if args.quick else optimisation
    samples = {False: [], True: []}
    results = {}
    trim_and_gradient(True)               # warm-up, not timed: the first model of a process pays OpenMDAO's caches
    for k in range(repeat):
        for cache in ((False, True) if k % 2 == 0 else (True, False)):
            t0 = time.process_time()
            res = case(cache)
            samples[cache].append(time.process_time() - t0)
            results.setdefault(cache, pickle.dumps(res))
    what = "trim + gradient" if args.quick else "OFF optimisation"
    up, cached = statistics.median(samples[False]), statistics.median(samples[True])
    print(f"{what}: OpenAeroStruct FEM {up:.2f} s CPU ({', '.join(f'{s:.2f}' for s in samples[False])}), "
          f"factors cached {cached:.2f} s ({', '.join(f'{s:.2f}' for s in samples[True])})")
    print(f"results bitwise identical: {results[False] == results[True]}")
    print(f"{what}: factors cached {up / cached:.3f}x faster than factorised every Gauss-Seidel iteration "
          "(process CPU time)")


if __name__ == "__main__":
    main()
