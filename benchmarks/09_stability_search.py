"""Benchmark (not a test): notebook 09's stability sweeps by the compiled residual against the numpy reference, and
its sweeps on one pool of worker processes against a pool started per sweep.

Run:  OMP_NUM_THREADS=1 .venv/bin/python benchmarks/09_stability_search.py [--quick] [--workers N]

1. One instability search (aselib.aircraft.bwb.flight.instability_speed_search: a Newton trim with complex-step
   Jacobians and the eigenvalues of A at each grid point and Brent iterate) of the headline model (factor 5,
   6096 m, 4 inflow states, the notebook's grid and tolerance; --quick: three grid points, xtol 0.5 m/s), by the
   model's numpy residual (the reference) and by aselib.aircraft.bwb.compiled.CompiledResidual
   (``make_evaluator=CompiledResidual``, as the notebook's sweeps run), process CPU time; the two speeds must agree
   within 1e-6 m/s.
2. Three sweeps of two small BWB cases (a model build, a trim and the eigenvalues by the compiled residual) on
   `--workers` processes: through aselib.pipeline.sweep.map_cases (a pool started per sweep, the notebook's previous
   way) and through one aselib.pipeline.sweep.WorkerPool (the notebook's way now); CPU time of the worker processes
   (RUSAGE_CHILDREN) and wall time; results checked identical.

The last line is the headline ratio (the search's CPU time, numpy over compiled).
"""
from __future__ import annotations

import argparse
import os
import resource
import time

import numpy as np

from aselib.aircraft.bwb import flight as ff
from aselib.aircraft.bwb.compiled import CompiledResidual
from aselib.aircraft.bwb.variants import ModelSettings
from aselib.datafile import DATA_DIR
from aselib.pipeline.sweep import WorkerPool, map_cases

DATA = ff.load_model_data(DATA_DIR / "09_bwb_lqr_model.yaml")
HEADLINE = ModelSettings(6096.0, n_inflow=4, stiffness_damping=1e-4)


def small_case(factor: float):
    """A sweep case: the headline model at `factor`, trimmed at 120 m/s, its two largest growth rates."""
    model = HEADLINE.with_factor(factor).build(DATA)
    residual = CompiledResidual(model)
    roots = ff.open_loop_roots(model, model.trim(120.0, evaluator=residual), residual)
    return np.sort(roots.real)[-2:]


def children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="a coarser search grid and tolerance")
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    grid, xtol = ([135.0, 160.0, 185.0], 0.5) if args.quick else ([110.0, 135.0, 160.0, 185.0, 210.0], 0.2)
    model = HEADLINE.with_factor(5.0).build(DATA)
    small_case(5.0)                                          # load the kernels before timing
    c0 = time.process_time()
    plain = ff.instability_speed_search(model, grid, xtol=xtol)
    t_plain = time.process_time() - c0
    c0 = time.process_time()
    compiled = ff.instability_speed_search(model, grid, xtol=xtol, make_evaluator=CompiledResidual)
    t_compiled = time.process_time() - c0
    if not (abs(plain[0] - compiled[0]) < 1e-6 and abs(plain[1] - compiled[1]) < 1e-6):
        raise SystemExit(f"the compiled search found {compiled}, the numpy reference {plain}")
    print(f"instability search (factor 5, {len(grid)} grid speeds, xtol {xtol:g} m/s): numpy {t_plain:.2f} s CPU, "
          f"compiled {t_compiled:.2f} s; speeds {plain[0]:.9f} and {compiled[0]:.9f} m/s")

    sweeps = [[1.0, 2.0], [3.0, 4.0], [5.0, 6.0]]
    c0, w0 = children_cpu(), time.perf_counter()
    per_sweep = [map_cases(small_case, s, workers=args.workers) for s in sweeps]
    c_per, w_per = children_cpu() - c0, time.perf_counter() - w0
    with WorkerPool(args.workers) as pool:
        w0 = time.perf_counter()
        pooled = [pool.map(small_case, s) for s in sweeps]
        w_pool = time.perf_counter() - w0
    c_pool = children_cpu() - c0 - c_per                     # the children are counted once they have exited
    if not all(np.array_equal(a, b) for x, y in zip(per_sweep, pooled) for a, b in zip(x, y)):
        raise SystemExit("the pooled sweeps gave other results")
    print(f"{len(sweeps)} sweeps of 2 cases on {args.workers} processes: a pool per sweep {c_per:.1f} s worker CPU "
          f"({w_per:.1f} s wall), one pool {c_pool:.1f} s ({w_pool:.1f} s wall), results identical; load average "
          f"{os.getloadavg()[0]:.1f}")
    print(f"BWB instability search: {t_plain / t_compiled:.2f}x faster by the compiled residual than by numpy")


if __name__ == "__main__":
    main()
